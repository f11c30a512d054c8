#pragma once
// Every heap allocation of the test binary that includes this (in one file only: it replaces the
// global operator new) is counted in g_allocations, so that a test can show a call makes none.
#include <atomic>
#include <cstdlib>
#include <new>

// GCC cannot see that these delete operators pair with the operator new below.
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
static std::atomic<long> g_allocations{0};
void* operator new(std::size_t size) {
  ++g_allocations;
  if (void* p = std::malloc(size ? size : 1)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
