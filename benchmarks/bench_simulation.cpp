// bench_simulation: wall time per simulated second of the closed loop (paper Fig. 4) against n,
// by integrator and allocator, with the shares spent in allocation and in the integrator.
// A suite's "runs" each expand forms × integrators × allocators along one trajectory; the same
// rows give the box-versus-cone comparison (effort and tracking with each allocator).
#include "study/app.hpp"
#include "study/csv.hpp"
#include "study/instances.hpp"

#include "modopt/simulation/simulator.hpp"

#include <cmath>

namespace {

using namespace modopt;

void run(const study::StudyContext& ctx) {
  const auto& suite = ctx.suite;
  const auto runs = study::runs_of(suite, {"integrators", "allocators"});
  const int repeats = suite.count("repeats");
  const double rate_hz = suite.number("rate_hz");
  long total = 0, done = 0;  // also checks every run before the CSV is created
  for (const auto& r : runs)
    total += static_cast<long>(r.forms.size() * study::strings_in(r.entry, "integrators", r.where).size() *
                               study::strings_in(r.entry, "allocators", r.where).size()) *
             repeats;
  study::CsvWriter csv(ctx.out, suite,
                       {"run",
                        "instance",
                        "n",
                        "config",
                        "trajectory",
                        "integrator",
                        "allocator",
                        "repeat",
                        "outcome",
                        "sim_time_s",
                        "wall_s",
                        "wall_per_sim_s",
                        "allocation_share",
                        "integrator_share",
                        "control_steps",
                        "rhs_evals",
                        "jacobian_evals",
                        "effort_n_s",
                        "rms_position_error_m",
                        "max_position_error_m",
                        "max_attitude_error_deg",
                        "saturated_rotor_updates"});
  for (const auto& r : runs) {
    const auto trajectory = load_trajectory(suite.resolve(r.trajectory));
    for (const auto& form : r.forms) {
      const Structure s = study::structure_from(suite, form);
      const Config k = study::reference_config(s);
      for (const auto& integrator : study::strings_in(r.entry, "integrators", r.where))
        for (const auto& allocator : study::strings_in(r.entry, "allocators", r.where)) {
          simulation::Options o;
          o.control_rate_hz = rate_hz;
          o.allocator = allocation::parse_backend(allocator);
          o.integrator.scheme = simulation::parse_scheme(integrator);
          simulation::Simulator sim(s, *trajectory, o);
          for (int rep = 0; rep < repeats; ++rep) {
            const simulation::Result res = sim.run(k);
            const double sim_t = res.time_reached_s;
            csv.row({r.name,
                     form,
                     study::cell(s.size()),
                     to_string(k),
                     r.trajectory,
                     integrator,
                     allocator,
                     study::cell(rep),
                     to_string(res.outcome),
                     study::cell(sim_t),
                     study::cell(res.wall_time_s),
                     study::cell(sim_t > 0 ? res.wall_time_s / sim_t : NAN),
                     study::cell(res.allocation_time_s / res.wall_time_s),
                     study::cell(res.integration_time_s / res.wall_time_s),
                     study::cell(res.steps),
                     study::cell(res.integrator_stats.rhs_evals),
                     study::cell(res.integrator_stats.jacobian_evals),
                     study::cell(res.effort_n_s),
                     study::cell(res.rms_position_error_m),
                     study::cell(res.max_position_error_m),
                     study::cell(res.max_attitude_error_rad * 180 / M_PI),
                     study::cell(res.saturated_rotor_updates)});
            ctx.progress(++done, total,
                         r.name + " " + form + " " + integrator + " " + allocator + ": " + to_string(res.outcome) +
                             ", " + study::cell(res.wall_time_s * 1e3) + " ms");
          }
        }
    }
  }
}

}  // namespace

int main(int argc, char** argv) {
  const study::StudySpec spec{
      "bench_simulation",
      "Closed-loop simulation cost against n by integrator and allocator; writes long-format CSV.",
      {"rate_hz", "repeats", "runs"},
      {}};
  return study::run_study(argc, argv, spec, run);
}
