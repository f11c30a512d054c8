// study_fig9: the accumulated effort along the trajectory (paper Fig. 9) of the configuration
// each search method chooses, for each form of the suite. One row per (instance, method,
// sample): the running effort e(t) = ∫₀ᵗ‖u‖dτ of that method's e_min configuration.
#include "study/app.hpp"
#include "study/csv.hpp"
#include "study/instances.hpp"

#include "modopt/search/search.hpp"

namespace {

using namespace modopt;

void run(const study::StudyContext& ctx) {
  const auto& suite = ctx.suite;
  const auto forms = suite.strings("forms"), methods = suite.strings("methods");
  const std::string traj_name = suite.string("trajectory");
  const int every = suite.count("sample_every_steps"), threads = suite.count("threads");
  const auto trajectory = load_trajectory(suite.resolve(traj_name));
  const simulation::Options sim_options = study::simulation_options_of(suite);
  study::CsvWriter csv(ctx.out, suite,
                       {"instance", "n", "trajectory", "method", "best_config", "final_effort_n_s",
                        "configurations_simulated", "search_wall_s", "t_s", "effort_n_s"});
  long done = 0;
  const long total = static_cast<long>(forms.size() * methods.size());
  for (const auto& form : forms) {
    const Structure s = study::structure_from(suite, form);
    const auto evaluator = search::make_simulate_evaluator(s, *trajectory, sim_options);
    simulation::Simulator sim(s, *trajectory, sim_options);
    for (const auto& method : methods) {
      search::Options o;
      o.method = search::parse_method(method);
      o.threads = threads;
      const search::Result r = search::run_search(s, *evaluator, o);
      if (r.best_config.empty()) {  // kept in the data: no configuration completed
        csv.row({form, study::cell(s.size()), traj_name, method, "", "", study::cell(r.configurations_simulated),
                 study::cell(r.wall_time_s), "", ""});
      } else {
        std::vector<double> curve;
        const simulation::Result flight = sim.run(parse_config(r.best_config, s.size()), INFINITY, nullptr, &curve);
        const double dt = 1.0 / sim_options.control_rate_hz;
        for (std::size_t j = 0; j < curve.size(); ++j)
          if (j % every == 0 || j + 1 == curve.size())
            csv.row({form, study::cell(s.size()), traj_name, method, r.best_config, study::cell(flight.effort_n_s),
                     study::cell(r.configurations_simulated), study::cell(r.wall_time_s),
                     study::cell(std::min((j + 1) * dt, flight.time_reached_s)), study::cell(curve[j])});
      }
      ctx.progress(++done, total, form + " " + method + ": " + (r.best_config.empty() ? "none" : r.best_config));
    }
  }
}

}  // namespace

int main(int argc, char** argv) {
  const study::StudySpec spec{
      "study_fig9",
      "Accumulated effort of each method's e_min configuration (paper Fig. 9); writes long-format CSV.",
      {"forms", "methods", "sample_every_steps", "threads", "trajectory"},
      {}};
  return study::run_study(argc, argv, spec, run);
}
