#include "app.hpp"

#include "child_process.hpp"
#include "csv.hpp"

#include <CLI/CLI.hpp>
#include <csignal>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <iostream>
#include <stdexcept>

namespace modopt::study {
namespace {

namespace fs = std::filesystem;

bool same_file(const std::string& a, const std::string& b) {
  std::error_code ec;
  return fs::exists(a, ec) && fs::exists(b, ec) && fs::equivalent(a, b, ec);
}

// Refuses what would destroy a file the user did not ask to replace; with --overwrite removes the
// companions, which a study may write only late (bench_scaling's projection) or not at all.
void claim_outputs(const StudySpec& spec, const std::string& out, const std::string& suite, bool overwrite) {
  std::vector<std::string> paths = {out};
  for (const auto& suffix : spec.companions) paths.push_back(companion_csv(out, suffix));
  for (const auto& p : paths) {
    if (same_file(p, suite)) throw std::invalid_argument(p + ": this is the suite file; choose another --out");
    if (fs::exists(p) && !overwrite)
      throw std::invalid_argument(p + ": exists (pass --overwrite to replace it and its companion CSVs)");
  }
  for (std::size_t i = 1; i < paths.size(); ++i) fs::remove(paths[i]);
}

}  // namespace

void StudyContext::progress(long done, long total, const std::string& what) const {
  if (!quiet) std::fprintf(stderr, "[%ld/%ld] %s\n", done, total, what.c_str());
}

int run_study(int argc, char** argv, const StudySpec& spec, const std::function<void(const StudyContext&)>& body) {
  CLI::App app(spec.description, spec.name);
  std::string suite_path = std::string(MODOPT_DATA_DIR) + "/suites/" +
                           (spec.default_suite.empty() ? spec.name : spec.default_suite) + ".json";
  std::string mode = "full", out = spec.name + ".csv";
  bool quiet = false, overwrite = false;
  app.add_option("--suite", suite_path, "suite file (JSON)")->capture_default_str();
  app.add_option("--mode", mode, "full, quick (minutes on 2 cores) or tiny (seconds, for tests)")
      ->check(CLI::IsMember({"full", "quick", "tiny"}))
      ->capture_default_str();
  app.add_option("--out", out, "CSV file to write")->capture_default_str();
  app.add_flag("--overwrite", overwrite, "replace an existing --out and its companion CSVs");
  app.add_flag("--quiet", quiet, "no progress lines on stderr");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;  // --help is a ParseError of code 0
  }
  try {
    StudyContext ctx{load_suite(suite_path, mode, spec.name, spec.keys), out, quiet};
    claim_outputs(spec, out, suite_path, overwrite);
    body(ctx);
    throw_if_interrupted();  // a signal after the last child
    if (!quiet) std::fprintf(stderr, "%s: wrote %s\n", spec.name.c_str(), out.c_str());
    return 0;
  } catch (const Interrupted& e) {
    std::cerr << spec.name << ": " << e.what() << '\n';
    std::signal(e.signal, SIG_DFL);
    std::raise(e.signal);
    return 128 + e.signal;
  } catch (const std::invalid_argument& e) {
    std::cerr << spec.name << ": error: " << e.what() << '\n';
    return 2;
  } catch (const std::exception& e) {
    std::cerr << spec.name << ": error: " << e.what() << '\n';
    return 1;
  }
}

}  // namespace modopt::study
