// trajectory_from_json: an accepted trajectory has a bounded duration and finite samples throughout.
#include "fuzz_support.hpp"
#include "modopt/trajectory_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return modopt::fuzz::run(data, size, [](const std::string& text) {
    const auto t = modopt::trajectory_from_json(text, "fuzz.json");
    const double tf = t->duration_s();
    modopt::fuzz::require(tf > 0 && tf <= modopt::kMaxTrajectoryDurationS, "0 < duration <= the limit");
    for (const double s : {0.0, 0.37, 0.5, 1.0}) {
      const modopt::TrajectoryPoint p = t->sample(s * tf);
      modopt::fuzz::require(p.position.allFinite() && p.velocity.allFinite() && p.acceleration.allFinite() &&
                                p.attitude.allFinite() && p.angular_velocity.allFinite() &&
                                p.angular_acceleration.allFinite(),
                            "finite samples");
      modopt::fuzz::require(t->position(s * tf).allFinite(), "finite positions");
    }
  });
}
