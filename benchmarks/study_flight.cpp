// study_flight: a structure flying the suite's trajectory with the configuration SubGroup search
// finds (paper Figs. 10-11): reference and actual position, attitude error and effort at every
// control update, plus the run's summary on every row's leading columns.
#include "study/app.hpp"
#include "study/csv.hpp"
#include "study/instances.hpp"

#include "modopt/search/search.hpp"

#include <cmath>

namespace {

using namespace modopt;

class Recorder : public simulation::Observer {
 public:
  explicit Recorder(int every) : every_(every) {}
  void on_sample(const simulation::Sample& s) override {
    if (count_++ % every_ == 0) samples.push_back(s);
  }
  std::vector<simulation::Sample> samples;

 private:
  int every_;
  long count_ = 0;
};

void run(const study::StudyContext& ctx) {
  const auto& suite = ctx.suite;
  const auto forms = suite.strings("forms");
  const std::string method = suite.string("method"), traj_name = suite.string("trajectory"),
                    search_traj_name = suite.string("search_trajectory");
  const int every = suite.count("sample_every_steps"), threads = suite.count("threads");
  const auto trajectory = load_trajectory(suite.resolve(traj_name));
  const auto search_trajectory = load_trajectory(suite.resolve(search_traj_name));
  const simulation::Options sim_options = study::simulation_options_of(suite);
  study::CsvWriter csv(ctx.out, suite,
                       {"instance", "n", "trajectory", "method", "search_trajectory", "config", "outcome",
                        "rms_position_error_m", "max_attitude_error_deg", "t_s", "ref_x_m", "ref_y_m", "ref_z_m", "x_m",
                        "y_m", "z_m", "attitude_error_deg", "effort_n_s"});
  long done = 0;
  for (const auto& form : forms) {
    const Structure s = study::structure_from(suite, form);
    search::Options o;
    o.method = search::parse_method(method);
    o.threads = threads;
    const search::Result r =
        search::run_search(s, *search::make_simulate_evaluator(s, *search_trajectory, sim_options), o);
    if (r.best_config.empty())
      throw std::runtime_error(form + ": " + method + " found no configuration that completes " + search_traj_name);
    Recorder rec(every);
    simulation::Simulator sim(s, *trajectory, sim_options);
    const simulation::Result flight = sim.run(parse_config(r.best_config, s.size()), INFINITY, &rec);
    for (const auto& p : rec.samples) {
      const Eigen::Vector3d& ref = p.reference.position;
      const Eigen::Vector3d& x = p.state.position;
      csv.row({form, study::cell(s.size()), traj_name, method, search_traj_name, r.best_config,
               to_string(flight.outcome), study::cell(flight.rms_position_error_m),
               study::cell(flight.max_attitude_error_rad * 180 / M_PI), study::cell(p.t), study::cell(ref.x()),
               study::cell(ref.y()), study::cell(ref.z()), study::cell(x.x()), study::cell(x.y()), study::cell(x.z()),
               study::cell(p.attitude_error_rad * 180 / M_PI), study::cell(p.effort)});
    }
    ctx.progress(++done, static_cast<long>(forms.size()),
                 form + ": " + r.best_config + ", " + to_string(flight.outcome) + ", rms " +
                     study::cell(flight.rms_position_error_m * 100) + " cm");
  }
}

}  // namespace

int main(int argc, char** argv) {
  const study::StudySpec spec{"study_flight",
                              "A structure flying its SubGroup configuration (paper Figs. 10-11; the suites fig10 and "
                              "fig11); writes long-format CSV.",
                              {"forms", "method", "sample_every_steps", "search_trajectory", "threads", "trajectory"},
                              {},
                              "fig10"};
  return study::run_study(argc, argv, spec, run);
}
