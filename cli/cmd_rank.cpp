// `modopt rank`: rank, singular values and the lost wrenches of one or every configuration.
#include "commands.hpp"
#include "common.hpp"
#include "modopt/rank.hpp"

#include <iomanip>
#include <iostream>
#include <memory>

namespace modopt::cli {
namespace {

// Largest --max-modules: 2^20 configurations take seconds to list, and --json keeps every record
// in memory (about 2.5 kB each, so 2.7 GB at 2^20).
constexpr int kMaxEnumeratedModules = 20;

struct RankCliOptions {
  FormOptions form;
  ParamOptions params;
  std::string config;
  bool all = false;
  int max_modules = 16;
  double rel_tol = RankOptions{}.rel_tol;
};

nlohmann::json to_json(const RankReport& r) {
  std::vector<double> sv(r.singular_values.data(), r.singular_values.data() + 6);
  return {{"rank", r.rank},           {"singular", r.singular},
          {"singular_values", sv},    {"condition_number", number_or_null(r.condition_number)},
          {"tolerance", r.tolerance}, {"lost", r.lost}};
}

void print_text(const std::string& bits, const RankReport& r) {
  std::cout << bits << "  rank " << r.rank << (r.singular ? "  singular" : "  full rank");
  if (!r.singular) std::cout << "  cond " << std::setprecision(4) << r.condition_number;
  std::cout << '\n';
  for (const auto& s : r.lost) std::cout << "    " << s << '\n';
}

void run(const RankCliOptions& o) {
  const Structure s = load_structure(o.form, load_parameters(o.params), o.params);
  RankOptions ro;
  ro.rel_tol = o.rel_tol;
  ro.validate();
  const int n = s.size();
  if (!o.all) {
    const Config k = parse_config(o.config, n);
    const RankReport r = analyze_rank(s, k, ro);
    if (o.form.json) {
      auto j = to_json(r);
      j["config"] = o.config;
      print_json(j);
    } else {
      print_text(o.config, r);
    }
    return;
  }
  if (o.max_modules > kMaxEnumeratedModules)
    throw std::invalid_argument("--max-modules " + std::to_string(o.max_modules) + " exceeds the limit of " +
                                std::to_string(kMaxEnumeratedModules));
  if (n > o.max_modules)
    throw std::invalid_argument("--all on " + std::to_string(n) + " modules would list 2^" + std::to_string(n) +
                                " configurations; the limit is --max-modules " + std::to_string(o.max_modules));
  nlohmann::json records = nlohmann::json::array();
  int singular = 0;
  const std::uint64_t total = std::uint64_t{1} << n;
  for (std::uint64_t idx = 0; idx < total; ++idx) {
    const Config k = config_from_index(idx, n);
    const RankReport r = analyze_rank(s, k, ro);
    singular += r.singular;
    if (o.form.json) {
      auto j = to_json(r);
      j["config"] = to_string(k);
      records.push_back(j);
    } else {
      print_text(to_string(k), r);
    }
  }
  if (o.form.json) {
    print_json({{"form", s.form().name},
                {"modules", n},
                {"tolerance", ro.rel_tol},
                {"configurations", records},
                {"singular_count", singular},
                {"full_rank_count", static_cast<long long>(total) - singular}});
  } else {
    std::cout << singular << " singular, " << total - singular << " full rank of " << total
              << " configurations (rank tolerance " << ro.rel_tol << ")\n";
  }
}

}  // namespace

void register_rank(CLI::App& app) {
  auto opt = std::make_shared<RankCliOptions>();
  auto* cmd = app.add_subcommand("rank", "rank, singularity and lost wrenches of a configuration");
  add_form_options(*cmd, opt->form);
  add_param_options(*cmd, opt->params);
  auto* config = cmd->add_option("--config", opt->config, "configuration bit string, character i = k_i");
  auto* all = cmd->add_flag("--all", opt->all, "enumerate every configuration of the form");
  config->excludes(all);
  cmd->add_option("--max-modules", opt->max_modules,
                  "largest form --all will enumerate (at most " + std::to_string(kMaxEnumeratedModules) + ")")
      ->capture_default_str();
  cmd->add_option("--rank-tol", opt->rel_tol, "relative singular-value tolerance")->capture_default_str();
  cmd->callback([opt]() {
    if (!opt->all && opt->config.empty()) throw std::invalid_argument("rank needs --config BITS or --all");
    run(*opt);
  });
}

}  // namespace modopt::cli
