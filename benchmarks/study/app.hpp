#pragma once
// The command line every study executable shares:
//   NAME [--suite FILE] [--mode full|quick|tiny] [--out FILE.csv] [--quiet]
// The default suite is data/suites/NAME.json of the source tree, or default_suite.json when the
// study names one (study_flight: fig10); progress goes to stderr.
#include "suite.hpp"

#include <functional>
#include <string>

namespace modopt::study {

struct StudyContext {
  Suite suite;
  std::string out;
  bool quiet = false;
  // One line on stderr ("[3/20] ..."), unless --quiet.
  void progress(long done, long total, const std::string& what) const;
};

// Parses the arguments, loads the suite and runs `body`; prints errors (bad arguments, bad
// suite, failures inside the study) on stderr and returns the process exit code.
int run_study(int argc, char** argv, const std::string& study, const std::string& description,
              const std::function<void(const StudyContext&)>& body, const std::string& default_suite = "");

}  // namespace modopt::study
