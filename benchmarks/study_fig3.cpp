// study_fig3: every configuration of small forms (paper Fig. 3: the 3-module corner) with its
// rank, singular values, condition number and the wrenches it cannot produce.
#include "study/app.hpp"
#include "study/csv.hpp"
#include "study/instances.hpp"

#include "modopt/rank.hpp"

namespace {

using namespace modopt;

void run(const study::StudyContext& ctx) {
  const auto& suite = ctx.suite;
  RankOptions ro;
  ro.rel_tol = suite.number("rank_tol");
  ro.validate();
  const int max_n = suite.count("max_modules");
  std::vector<std::string> columns = {"instance", "n", "cells", "config", "rank", "singular"};
  for (int i = 1; i <= 6; ++i) columns.push_back("sigma" + std::to_string(i));
  columns.insert(columns.end(), {"condition_number", "rank_tol", "lost_wrenches"});
  study::CsvWriter csv(ctx.out, suite, columns);
  const auto forms = suite.strings("forms");
  long done = 0;
  for (const auto& form : forms) {
    const Structure s = study::structure_from(suite, form);
    if (s.size() > max_n)
      throw std::invalid_argument(form + ": " + std::to_string(s.size()) +
                                  " modules exceeds max_modules = " + std::to_string(max_n));
    std::string cells;  // "col:row" per module, module order, for drawing the form
    for (const auto& c : s.form().cells)
      cells += (cells.empty() ? "" : " ") + std::to_string(c.col) + ":" + std::to_string(c.row);
    for (std::uint64_t i = 0; i < (std::uint64_t{1} << s.size()); ++i) {
      const Config k = config_from_index(i, s.size());
      const RankReport r = analyze_rank(s, k, ro);
      std::vector<std::string> row = {form,         study::cell(s.size()), cells,
                                      to_string(k), study::cell(r.rank),   r.singular ? "1" : "0"};
      for (int j = 0; j < 6; ++j) row.push_back(study::cell(r.singular_values[j]));
      std::string lost;
      for (const auto& l : r.lost) lost += (lost.empty() ? "" : "; ") + l;
      row.insert(row.end(), {study::cell(r.condition_number), study::cell(ro.rel_tol), lost});
      csv.row(row);
    }
    ctx.progress(++done, static_cast<long>(forms.size()), form);
  }
}

}  // namespace

int main(int argc, char** argv) {
  const study::StudySpec spec{"study_fig3",
                              "Rank and singularity of every configuration (paper Fig. 3); writes long-format CSV.",
                              {"forms", "max_modules", "rank_tol"},
                              {}};
  return study::run_study(argc, argv, spec, run);
}
