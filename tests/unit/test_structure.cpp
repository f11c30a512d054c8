#define BOOST_TEST_MODULE structure
#include <boost/test/unit_test.hpp>

#include "modopt/rank.hpp"
#include "modopt/structure.hpp"
#include "test_support.hpp"

#include <Eigen/Geometry>
#include <Eigen/SVD>
#include <random>

using namespace modopt;

namespace {

Structure make(const std::string& spec) { return Structure(load_form(spec), ModuleParams{}); }

// Independent construction of eq. (5): P̄ R̄ Ī_c with explicit block matrices and cross products.
Eigen::MatrixXd paper_product(const Structure& s, const Config& k) {
  const int n = s.size();
  Eigen::MatrixXd p = Eigen::MatrixXd::Zero(6, 3 * n), r = Eigen::MatrixXd::Zero(3 * n, 3 * n),
                  ic = Eigen::MatrixXd::Zero(3 * n, 3 * n);
  for (int i = 0; i < n; ++i) {
    p.block(0, 3 * i, 3, 3).setIdentity();
    for (int c = 0; c < 3; ++c) p.block(3, 3 * i + c, 3, 1) = s.positions()[i].cross(Eigen::Vector3d::Unit(c));
    const double a = k[i] ? M_PI / 2 : 0.0;
    r.block(3 * i, 3 * i, 3, 3) << std::cos(a), -std::sin(a), 0, std::sin(a), std::cos(a), 0, 0, 0, 1;
    ic(3 * i + 1, 3 * i + 1) = ic(3 * i + 2, 3 * i + 2) = 1.0;
  }
  return p * r * ic;
}

Config random_config(int n, std::mt19937& rng) {
  Config k(n);
  for (auto& b : k) b = rng() & 1U;
  return k;
}

}  // namespace

BOOST_AUTO_TEST_CASE(structure_matrix_matches_paper_product) {
  std::mt19937 rng(7);
  for (const char* spec : {"corner:3", "rect:2x5", "ring:6", "square:4"}) {
    const Structure s = make(spec);
    for (int trial = 0; trial < 5; ++trial) {
      const Config k = random_config(s.size(), rng);
      const Eigen::MatrixXd expected = paper_product(s, k);
      BOOST_TEST((structure_matrix(s, k) - expected).cwiseAbs().maxCoeff() < 1e-12);
      // A(k) is S(k) with the (all-zero) x-force columns dropped.
      const Matrix6X a = allocation_matrix(s, k);
      for (int i = 0; i < s.size(); ++i) {
        BOOST_TEST(expected.col(3 * i).norm() < 1e-12);
        BOOST_TEST((a.col(2 * i) - expected.col(3 * i + 1)).norm() < 1e-12);
        BOOST_TEST((a.col(2 * i + 1) - expected.col(3 * i + 2)).norm() < 1e-12);
      }
    }
  }
}

BOOST_AUTO_TEST_CASE(positions_about_centre_and_inertia_direct_sum) {
  const Structure s = make("rect:2x5");
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (const auto& r : s.positions()) sum += r;
  BOOST_TEST(sum.norm() < 1e-12);
  // Parallel-axis theorem summed module by module, as r·r I - r r^T for planar r.
  Eigen::Matrix3d direct = Eigen::Matrix3d::Zero();
  for (const auto& r : s.positions())
    direct += s.params().inertia_kg_m2.asDiagonal().toDenseMatrix() +
              s.params().mass_kg * (r.squaredNorm() * Eigen::Matrix3d::Identity() - r * r.transpose());
  BOOST_TEST((s.inertia() - direct).cwiseAbs().maxCoeff() < 1e-15);
  BOOST_TEST(std::abs(s.positions()[0].x() + 2 * 0.115) < 1e-12);  // 5 columns: x = -2 s .. 2 s
}

BOOST_AUTO_TEST_CASE(fig3_corner_has_four_singular_configurations) {
  const Structure s(load_form(test::data_path("forms/corner-3.json")), ModuleParams{});
  int singular = 0;
  for (std::uint64_t idx = 0; idx < 8; ++idx) {
    const Config k = config_from_index(idx, 3);
    const RankReport r = analyze_rank(s, k);
    // Oracle: an independent SVD of the full 6x3n S(k).
    Eigen::JacobiSVD<Eigen::MatrixXd> svd(structure_matrix(s, k));
    int rank = 0;
    for (int i = 0; i < svd.singularValues().size(); ++i)
      rank += svd.singularValues()[i] > 1e-9 * svd.singularValues()[0];
    BOOST_TEST(r.rank == rank);
    BOOST_TEST(r.singular == (rank < 6));
    BOOST_TEST(static_cast<int>(r.lost.size()) == 6 - rank);
    singular += r.singular;
    // Every lost wrench is truly unreachable: v^T S = 0.
    for (const auto& v : r.lost_basis) BOOST_TEST((v.transpose() * structure_matrix(s, k)).norm() < 1e-9);
  }
  BOOST_TEST(singular == 4);
  const RankReport parallel = analyze_rank(s, parse_config("000", 3));
  BOOST_REQUIRE(parallel.lost.size() == 1u);
  BOOST_TEST(parallel.lost[0] == "cannot produce Fx");
  const RankReport perpendicular = analyze_rank(s, parse_config("111", 3));
  BOOST_REQUIRE(perpendicular.lost.size() == 1u);
  BOOST_TEST(perpendicular.lost[0] == "cannot produce Fy");
  int couplings = 0;
  for (const char* bits : {"001", "010", "011", "100", "101", "110"}) {
    const RankReport r = analyze_rank(s, parse_config(bits, 3));
    if (r.singular) {
      BOOST_REQUIRE(r.lost.size() == 1u);
      BOOST_TEST(test::contains(r.lost[0], "Mz is tied to"), r.lost[0]);
      ++couplings;
    }
  }
  BOOST_TEST(couplings == 2);
}

BOOST_AUTO_TEST_CASE(collinear_forms_are_never_full_rank) {
  for (const char* spec : {"line:3", "line:6", "rect:4x1"}) {
    const Structure s = make(spec);
    for (std::uint64_t idx = 0; idx < (1u << s.size()); ++idx) {
      const RankReport r = analyze_rank(s, config_from_index(idx, s.size()));
      BOOST_TEST(r.singular);
      BOOST_TEST(std::isinf(r.condition_number));
    }
  }
  // A line along x has no moment about x: Mx is always lost.
  const RankReport r = analyze_rank(make("line:3"), parse_config("101", 3));
  BOOST_TEST((std::find(r.lost.begin(), r.lost.end(), "cannot produce Mx") != r.lost.end()));
}

BOOST_AUTO_TEST_CASE(rank_invariant_under_translation_and_rotation_with_flipped_bits) {
  std::mt19937 rng(11);
  const Form base = load_form("rect:2x3");
  Form shifted = base, rotated = base;
  for (auto& c : shifted.cells) c.col += 17, c.row -= 5;
  for (auto& c : rotated.cells) c = Cell{-c.row, c.col};  // 90° about z
  const Structure sb(base, {}), ss(shifted, {}), sr(rotated, {});
  for (std::uint64_t idx = 0; idx < 64; ++idx) {
    const Config k = config_from_index(idx, 6);
    Config flipped = k;
    for (auto& b : flipped) b ^= 1U;
    const int rank = analyze_rank(sb, k).rank;
    BOOST_TEST(analyze_rank(ss, k).rank == rank);
    BOOST_TEST(analyze_rank(sr, flipped).rank == rank);
    BOOST_TEST(structure_rank(allocation_matrix(sb, k), 1e-9) == rank);
  }
}

BOOST_AUTO_TEST_CASE(rank_tolerance_is_reported_and_validated) {
  RankOptions o;
  o.rel_tol = 1e-6;
  BOOST_TEST(analyze_rank(make("corner:3"), parse_config("010", 3), o).tolerance == 1e-6);
  o.rel_tol = -1;
  BOOST_CHECK_THROW(o.validate(), std::invalid_argument);
  BOOST_CHECK_THROW(parse_config("01", 3), std::invalid_argument);
  BOOST_CHECK_THROW(parse_config("01x", 3), std::invalid_argument);
}

BOOST_AUTO_TEST_CASE(config_strings_round_trip) {
  for (std::uint64_t idx : {0ull, 1ull, 5ull, 1023ull}) {
    const Config k = config_from_index(idx, 10);
    BOOST_TEST(config_index(k) == idx);
    BOOST_TEST(to_string(parse_config(to_string(k), 10)) == to_string(k));
  }
  BOOST_TEST(to_string(config_from_index(1, 4)) == "0001");  // k_0 is the most significant bit
}
