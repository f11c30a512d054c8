#include "app.hpp"

#include <CLI/CLI.hpp>
#include <cstdio>
#include <exception>
#include <iostream>

namespace modopt::study {

void StudyContext::progress(long done, long total, const std::string& what) const {
  if (!quiet) std::fprintf(stderr, "[%ld/%ld] %s\n", done, total, what.c_str());
}

int run_study(int argc, char** argv, const std::string& study, const std::string& description,
              const std::function<void(const StudyContext&)>& body, const std::string& default_suite) {
  CLI::App app(description, study);
  std::string suite_path =
      std::string(MODOPT_DATA_DIR) + "/suites/" + (default_suite.empty() ? study : default_suite) + ".json";
  std::string mode = "full", out = study + ".csv";
  bool quiet = false;
  app.add_option("--suite", suite_path, "suite file (JSON)")->capture_default_str();
  app.add_option("--mode", mode, "full, quick (minutes on 2 cores) or tiny (seconds, for tests)")
      ->check(CLI::IsMember({"full", "quick", "tiny"}))
      ->capture_default_str();
  app.add_option("--out", out, "CSV file to write (replaced)")->capture_default_str();
  app.add_flag("--quiet", quiet, "no progress lines on stderr");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }
  try {
    StudyContext ctx{load_suite(suite_path, mode, study), out, quiet};
    body(ctx);
    if (!quiet) std::fprintf(stderr, "%s: wrote %s\n", study.c_str(), out.c_str());
    return 0;
  } catch (const std::exception& e) {
    std::cerr << study << ": error: " << e.what() << '\n';
    return 1;
  }
}

}  // namespace modopt::study
