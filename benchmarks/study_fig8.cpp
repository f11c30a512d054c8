// study_fig8: configurations to check against n (paper Fig. 8) for exhaustive search (2^n) and
// SubGroup (Σ 2^|G|) on scalable families of forms, plus, where n is small enough to run them,
// the configurations each pruned variant actually simulates along the suite's trajectory.
#include "study/app.hpp"
#include "study/csv.hpp"
#include "study/instances.hpp"

#include "modopt/search/search.hpp"
#include "modopt/subgroups.hpp"

#include <cmath>

namespace {

using namespace modopt;

double log2_of(const ConfigCount& c) { return c.fits ? std::log2(static_cast<double>(c.exact)) : c.log2; }

void run(const study::StudyContext& ctx) {
  const auto& suite = ctx.suite;
  const int max_simulated = suite.count("max_simulated_modules");
  const auto methods = suite.strings("simulated_methods");
  const auto trajectory = load_trajectory(suite.resolve(suite.string("trajectory")));
  const auto& families = suite.at("families");
  if (!families.is_array() || families.empty())
    throw std::invalid_argument(suite.path + ": \"families\" must be a non-empty list");
  for (const auto& fam : families) study::check_keys(fam, {"name", "forms"}, suite.path + " (a family)");
  study::CsvWriter csv(ctx.out, suite,
                       {"family", "instance", "n", "method", "configurations_to_check", "log2_to_check",
                        "configurations_simulated", "pruned_singular", "pruned_bound", "best_config", "wall_s"});
  for (const auto& fam : families) {
    const std::string where = suite.path + " (a family)";
    const std::string family = study::string_in(fam, "name", where);
    const auto forms = study::strings_in(fam, "forms", where);
    long done = 0;
    for (const auto& form : forms) {
      const Structure s = study::structure_from(suite, form);
      const ConfigCount ex = exhaustive_count(s.size()), sg = subgroup_count(create_subgroups(s));
      const std::string n = study::cell(s.size());
      csv.row({family, form, n, "exhaustive", ex.to_string(), study::cell(log2_of(ex)), "", "", "", "", ""});
      csv.row({family, form, n, "subgroup", sg.to_string(), study::cell(log2_of(sg)), "", "", "", "", ""});
      if (s.size() <= max_simulated) {
        const auto evaluator = search::make_simulate_evaluator(s, *trajectory, study::simulation_options_of(suite));
        for (const auto& method : methods) {
          search::Options o;
          o.method = search::parse_method(method);
          o.threads = suite.count("threads");
          const search::Result r = search::run_search(s, *evaluator, o);
          const ConfigCount& to_check = method.rfind("subgroup", 0) == 0 ? sg : ex;
          csv.row({family, form, n, method, to_check.to_string(), study::cell(log2_of(to_check)),
                   study::cell(r.configurations_simulated), study::cell(r.pruned_singular), study::cell(r.pruned_bound),
                   r.best_config, study::cell(r.wall_time_s)});
        }
      }
      ctx.progress(++done, static_cast<long>(forms.size()), family + " " + form);
    }
  }
}

}  // namespace

int main(int argc, char** argv) {
  const study::StudySpec spec{"study_fig8",
                              "Configurations to check and simulated against n (paper Fig. 8); writes long-format CSV.",
                              {"families", "max_simulated_modules", "simulated_methods", "threads", "trajectory"},
                              {}};
  return study::run_study(argc, argv, spec, run);
}
