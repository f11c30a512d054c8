#pragma once
// The command line every study executable shares:
//   NAME [--suite FILE] [--mode full|quick|tiny] [--out FILE.csv] [--overwrite] [--quiet]
// The default suite is data/suites/NAME.json of the source tree, or default_suite.json when the
// study names one (study_flight: fig10); progress goes to stderr.
// Exit codes: 0 done, 2 bad input (command line or suite, found before or during the study),
// 1 a failure inside the study; a study ended by SIGINT or SIGTERM dies of that signal.
#include "suite.hpp"

#include <functional>
#include <string>
#include <vector>

namespace modopt::study {

struct StudySpec {
  std::string name, description;
  std::vector<std::string> keys;        // the parameters its suites may hold ("parameters" is always allowed)
  std::vector<std::string> companions;  // the suffixes of the CSVs it writes beside --out ("_surrogate")
  std::string default_suite = "";       // empty: NAME
};

struct StudyContext {
  Suite suite;
  std::string out;
  bool quiet = false;
  // One line on stderr ("[3/20] ..."), unless --quiet.
  void progress(long done, long total, const std::string& what) const;
};

// Parses the arguments, loads the suite and runs `body`; prints errors (bad arguments, bad
// suite, failures inside the study) on stderr and returns the process exit code. An existing
// --out or companion CSV is refused unless --overwrite, and then the companions are removed
// before the study starts, so that a failed run leaves no older CSV beside the new one; --out
// may not name the suite.
int run_study(int argc, char** argv, const StudySpec& spec, const std::function<void(const StudyContext&)>& body);

}  // namespace modopt::study
