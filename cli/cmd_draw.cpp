// `modopt draw`: a top view of the structure in SVG, to a file or stdout.
#include "commands.hpp"
#include "common.hpp"
#include "modopt/draw.hpp"
#include "modopt/experiment/dock_flight.hpp"
#include "modopt/output_file.hpp"

#include <iostream>
#include <memory>
#include <optional>
#include <stdexcept>

namespace modopt::cli {
namespace {

struct DrawCliOptions {
  FormOptions form;
  ParamOptions params;  // the module parameters (and with --loads the gains and magnets), the payload
  std::string loads;    // a trajectory to fly the configuration along, colouring the docks
  std::string config, out;
  bool has_config = false;  // --config given, even as an empty (and then refused) string
  bool overwrite = false;
  bool no_axes = false;
  DrawOptions draw;
};

void run(const DrawCliOptions& o) {
  // The structure of every other subcommand: the module mass and the payload place S (its axes and the
  // subgroups about it), and --loads flies it as `modopt loads` does, with the gains of --params.
  const experiment::Experiment e = cli_experiment({}, o.form, o.params, SimulationCliOptions{});
  const Structure s = experiment::make_structure(e);
  std::optional<Config> k;
  if (o.has_config) k = parse_config(o.config, s.size());
  DrawOptions draw = o.draw;
  experiment::DrawnLoads loads;
  if (!o.loads.empty()) {
    if (!k) throw std::invalid_argument("--loads needs --config: the configuration to fly");
    loads = experiment::loads_for_drawing(s, *k, *load_trajectory(o.loads), e.simulation);
    draw.dock_utilisation = loads.dock_utilisation;
  }
  const std::string svg = draw_svg(s, k ? &*k : nullptr, draw);
  if (!o.out.empty()) {
    AtomicFile file(o.out, o.overwrite);  // refuses an existing file (unless --overwrite) and FIFOs
    file.stream() << svg;
    file.commit();
  }
  if (o.form.json) {
    nlohmann::json j = {{"form", s.form().name},
                        {"modules", s.size()},
                        {"config", o.config},
                        {"subgroups", o.draw.show_subgroups},
                        {"axes", o.draw.show_axes}};
    if (!o.loads.empty()) j["loads"] = loads.summary;
    if (o.out.empty()) j["svg"] = svg;
    else j["out"] = o.out;
    print_json(j);
  } else if (o.out.empty()) {
    std::cout << svg;
  }
  if (!std::cout.flush()) throw std::runtime_error("writing to stdout failed");
  if (!loads.failure.empty()) throw NegativeOutcome(loads.failure);
}

}  // namespace

void register_draw(CLI::App& app) {
  auto opt = std::make_shared<DrawCliOptions>();
  auto* cmd = app.add_subcommand("draw", "top view of the structure in SVG: cages, force planes, indices, axes of S");
  add_form_options(*cmd, opt->form);
  auto* config = cmd->add_option("--config", opt->config,
                                 "configuration bit string, character i = k_i; without it no force planes are drawn");
  cmd->add_flag("--subgroups", opt->draw.show_subgroups,
                "colour the subgroups of Alg. 2 and number them in search order, with a legend");
  cmd->add_flag("--no-axes", opt->no_axes, "leave out the x and y axes of S (they cover the central modules' arrows)");
  cmd->add_option("--loads", opt->loads,
                  "fly --config along this trajectory (default simulation settings) and colour every dock by its peak "
                  "utilisation, the worst ringed (docs/dock_loads.md)");
  add_param_options(*cmd, opt->params);
  cmd->add_option("--cage-px", opt->draw.cage_px, "side of one cage in pixels")
      ->capture_default_str()
      ->check(CLI::Range(kMinCagePx, kMaxCagePx));
  auto* out = cmd->add_option("--out", opt->out, "write the SVG to this file instead of stdout");
  cmd->add_flag("--overwrite", opt->overwrite, "let --out replace an existing file")->needs(out);
  cmd->callback([opt, config]() {
    opt->has_config = config->count() > 0;
    opt->draw.show_axes = !opt->no_axes;
    run(*opt);
  });
}

}  // namespace modopt::cli
