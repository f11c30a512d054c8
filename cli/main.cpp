// modopt command line: inspect structures, allocate forces, simulate and search configurations.
#include "commands.hpp"

#include <exception>
#include <iostream>

int main(int argc, char** argv) {
  CLI::App app{"modopt: structure configurations for flying modular robots (Gabrich et al., IROS 2021)"};
  app.require_subcommand(1);
  modopt::cli::register_form(app);
  modopt::cli::register_rank(app);
  modopt::cli::register_subgroups(app);
  modopt::cli::register_draw(app);
  modopt::cli::register_allocate(app);
  modopt::cli::register_simulate(app);
  modopt::cli::register_search(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  } catch (const std::exception& e) {
    std::cerr << "modopt: error: " << e.what() << '\n';
    return 1;
  }
  return 0;
}
