#include "node_sweep.hpp"

#include <cstdlib>
#include <stdexcept>
#include <string>

namespace modopt::simulation::kernels {

// One per level, each in its own translation unit with its own target flags.
void node_sweep_portable(const NodeSweepInput& in, NodeSweepOutput& out);
void node_sweep_avx2(const NodeSweepInput& in, NodeSweepOutput& out);
void node_sweep_avx512(const NodeSweepInput& in, NodeSweepOutput& out);

const char* to_string(SimdLevel level) {
  switch (level) {
    case SimdLevel::scalar: return "scalar";
    case SimdLevel::portable: return "portable";
    case SimdLevel::avx2: return "avx2";
    case SimdLevel::avx512: return "avx512";
  }
  return "?";
}

SimdLevel parse_simd_level(const std::string& name) {
  for (SimdLevel l : {SimdLevel::scalar, SimdLevel::portable, SimdLevel::avx2, SimdLevel::avx512})
    if (name == to_string(l)) return l;
  throw std::invalid_argument("unknown SIMD level '" + name + "' (known: scalar, portable, avx2, avx512)");
}

bool supported(SimdLevel level) {
  switch (level) {
    case SimdLevel::scalar:
    case SimdLevel::portable: return true;
#if defined(__x86_64__) || defined(__i386__)
    case SimdLevel::avx2: return __builtin_cpu_supports("avx2");
    case SimdLevel::avx512: return __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512dq");
#else
    case SimdLevel::avx2:
    case SimdLevel::avx512: return false;
#endif
  }
  return false;
}

SimdLevel best_simd_level() {
  // Without AVX2 the scalar sweeps: the portable kernel (SSE2 pairs) measured 4 % slower.
  static const SimdLevel best = supported(SimdLevel::avx512) ? SimdLevel::avx512
                                : supported(SimdLevel::avx2) ? SimdLevel::avx2
                                                             : SimdLevel::scalar;
  return best;
}

SimdLevel default_simd_level() {
  const char* chosen = std::getenv("MODOPT_SIMD");
  if (!chosen || !*chosen) return best_simd_level();
  const SimdLevel level = parse_simd_level(chosen);
  if (!supported(level))
    throw std::invalid_argument(std::string("MODOPT_SIMD=") + chosen + ": this CPU does not run it");
  return level;
}

void node_sweep(SimdLevel level, const NodeSweepInput& in, NodeSweepOutput& out) {
  switch (level) {  // supported(level) was checked once, where the level was chosen (SplitStepper)
    case SimdLevel::scalar: throw std::logic_error("node sweep: the scalar level has no kernel");
    case SimdLevel::portable: return node_sweep_portable(in, out);
    case SimdLevel::avx2: return node_sweep_avx2(in, out);
    case SimdLevel::avx512: return node_sweep_avx512(in, out);
  }
}

}  // namespace modopt::simulation::kernels
