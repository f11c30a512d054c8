// `modopt subgroups`: CreateSubGroups (Alg. 2) in search order, with configuration counts.
#include "commands.hpp"
#include "common.hpp"
#include "modopt/subgroups.hpp"

#include <iostream>
#include <memory>

namespace modopt::cli {

namespace {

struct SubgroupsOptions {
  FormOptions form;
  ParamOptions params;  // the module mass and the payload place S, about which the rings lie
};

}  // namespace

void register_subgroups(CLI::App& app) {
  auto opt = std::make_shared<SubgroupsOptions>();
  auto* cmd = app.add_subcommand("subgroups", "subgroups of Alg. 2 in search order, and configuration counts");
  add_form_options(*cmd, opt->form);
  add_param_options(*cmd, opt->params);
  cmd->callback([opt]() {
    const Structure s = load_structure(opt->form, load_parameters(opt->params), opt->params);
    const Form& form = s.form();
    const Subgroups groups = create_subgroups(s);
    const ConfigCount sub = subgroup_count(groups), exh = exhaustive_count(form.size());
    if (opt->form.json) {
      nlohmann::json ex = exh.fits ? nlohmann::json(exh.exact) : nlohmann::json(exh.to_string());
      print_json({{"form", form.name},
                  {"modules", form.size()},
                  {"subgroups", groups},
                  {"subgroup_configurations", sub.exact},
                  {"exhaustive_configurations", ex},
                  {"exhaustive_log2", exh.log2}});
      return;
    }
    std::cout << "form " << form.name << ": " << form.size() << " modules, " << groups.size() << " subgroups\n";
    for (std::size_t g = 0; g < groups.size(); ++g) {
      std::cout << "  G" << groups.size() - g << " (" << groups[g].size() << "):";
      for (int i : groups[g]) std::cout << ' ' << i;
      std::cout << '\n';
    }
    std::cout << "SubGroup search: " << sub.to_string() << " configurations; exhaustive: " << exh.to_string() << '\n';
  });
}

}  // namespace modopt::cli
