// `modopt form`: validate a form and print it with module indices.
#include "commands.hpp"
#include "common.hpp"
#include "modopt/subgroups.hpp"

#include <iostream>
#include <memory>

namespace modopt::cli {

void register_form(CLI::App& app) {
  auto opt = std::make_shared<FormOptions>();
  auto* cmd = app.add_subcommand("form", "validate a form and print it (top view, module indices)");
  add_form_options(*cmd, *opt);
  cmd->callback([opt]() {
    const Form form = load_form(opt->form);
    const std::string limit = actuation_limit_reason(form);
    if (opt->json) {
      nlohmann::json cells = nlohmann::json::array();
      for (const auto& c : form.cells) cells.push_back({c.col, c.row});
      print_json({{"name", form.name},
                  {"modules", form.size()},
                  {"cells", cells},
                  {"never_fully_actuated", !limit.empty()},
                  {"reason", limit}});
      return;
    }
    std::cout << "form " << form.name << ": " << form.size() << (form.size() == 1 ? " module\n" : " modules\n")
              << draw_form(form);
    if (!limit.empty()) std::cout << "note: never fully actuated (" << limit << ")\n";
  });
}

}  // namespace modopt::cli
