#pragma once
// One registration function per subcommand; main() only calls these.
#include <CLI/CLI.hpp>

namespace modopt::cli {
void register_form(CLI::App& app);
void register_rank(CLI::App& app);
void register_subgroups(CLI::App& app);
void register_draw(CLI::App& app);
void register_allocate(CLI::App& app);
void register_simulate(CLI::App& app);
void register_search(CLI::App& app);
void register_loads(CLI::App& app);
void register_design(CLI::App& app);
}  // namespace modopt::cli
