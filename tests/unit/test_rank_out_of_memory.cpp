#define BOOST_TEST_MODULE rank_out_of_memory
#include <boost/test/unit_test.hpp>

#include "modopt/rank.hpp"
#include "modopt/structure.hpp"

#include <atomic>
#include <cerrno>
#include <cstddef>
#include <new>

// Under a memory limit (ulimit -v) any allocation of a search thread may fail; the rank computation
// must then throw std::bad_alloc and leave the heap sound, so that the search stops with an error.
// This executable replaces malloc, forwarding to glibc's, so that from the k-th allocation on every
// one fails, for each k the computation reaches.
extern "C" void* __libc_malloc(std::size_t size);

namespace {
std::atomic<long> allocations_left{-1};  // before malloc fails; -1: malloc never fails
}  // namespace

extern "C" void* malloc(std::size_t size) {
  if (allocations_left.load() >= 0 && allocations_left.fetch_sub(1) <= 0) {
    allocations_left = 0;
    errno = ENOMEM;
    return nullptr;
  }
  return __libc_malloc(size);
}

using namespace modopt;

namespace {

// Runs f with malloc failing from its k-th allocation on, for k = 0, 1, ... until f completes;
// returns how many runs failed, each with std::bad_alloc and nothing worse.
template <class F>
int failed_runs_until_done(F f) {
  for (long k = 0; k < 10000; ++k) {
    bool failed = false;
    allocations_left = k;
    try {
      f();
    } catch (const std::bad_alloc&) {
      failed = true;
    }
    allocations_left = -1;
    if (!failed) return static_cast<int>(k);
  }
  BOOST_FAIL("the computation did not complete with 10000 allocations");
  return -1;
}

Matrix6X allocation_of(const char* form) {
  const Structure s(load_form(form), ModuleParams{});
  return allocation_matrix(s, config_from_index(1, s.size()));
}

// More modules than 3 (A^T has more rows than columns), and fewer.
const char* const kForms[] = {"rect:2x5", "line:2"};

}  // namespace

// The memory_limit ctest's search (rect:2x5) once crashed here with a double free.
BOOST_AUTO_TEST_CASE(structure_rank_survives_every_allocation_failure) {
  const Matrix6X a = allocation_of("rect:2x5");
  const int expected = structure_rank(a, kDefaultRankTol);
  int rank = -1;
  BOOST_TEST(failed_runs_until_done([&] { rank = structure_rank(a, kDefaultRankTol); }) > 0);
  BOOST_TEST(rank == expected);
}

BOOST_AUTO_TEST_CASE(analyze_rank_survives_every_allocation_failure) {
  for (const char* form : kForms) {
    BOOST_TEST_CONTEXT(form) {
      const Matrix6X a = allocation_of(form);
      const RankReport expected = analyze_rank(a);
      RankReport r;
      BOOST_TEST(failed_runs_until_done([&] { r = analyze_rank(a); }) > 0);
      BOOST_TEST(r.rank == expected.rank);
      BOOST_TEST(r.lost == expected.lost, boost::test_tools::per_element());
    }
  }
}
