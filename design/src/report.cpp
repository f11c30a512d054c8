#include "modopt/design/report.hpp"

#include "modopt/experiment/report.hpp"

namespace modopt::design {

nlohmann::json to_json(const Design& d) {
  nlohmann::json j = experiment::to_json(d.best);
  nlohmann::json cells = nlohmann::json::array();
  for (const Cell& c : d.cells) cells.push_back({c.col, c.row});
  Form f;
  f.cells = d.cells;
  j["form_index"] = d.form_index;
  j["cells"] = cells;
  j["picture"] = draw_form(f);
  j["surrogate"] = experiment::number_or_null(d.surrogate);
  j["score"] = experiment::number_or_null(d.score);
  j["configurations_considered"] = d.configurations_considered;
  j["configurations_simulated"] = d.configurations_simulated;
  j["search_wall_time_s"] = d.wall_time_s;
  return j;
}

nlohmann::json to_json(const Summary& s, const Options& o) {
  nlohmann::json designs = nlohmann::json::array();
  for (const Design& d : s.ranked) designs.push_back(to_json(d));
  const bool found = !s.ranked.empty() && s.ranked.front().completed();
  return {{"mode", to_string(o.mode)},
          {"modules", o.modules},
          {"constraints", o.constraints.describe()},
          {"forms_candidate", s.forms_candidate},
          {"forms_screened", s.forms_screened},
          {"forms_probed", s.forms_probed},
          {"configurations_probed", s.configurations_probed},
          {"local_moves", s.local_moves},
          {"seed_forms_screened", s.seed_forms_screened},
          {"local_stop_reason", s.local_stop_reason.empty() ? nlohmann::json() : nlohmann::json(s.local_stop_reason)},
          {"forms_searched", s.forms_searched},
          {"forms_resumed", s.forms_resumed},
          {"configurations_simulated", s.configurations_simulated},
          {"stop_reason", s.stop_reason.empty() ? nlohmann::json() : nlohmann::json(s.stop_reason)},
          {"screen_wall_time_s", s.screen_wall_time_s},
          {"wall_time_s", s.wall_time_s},
          {"best", found ? designs.front() : nlohmann::json()},
          {"designs", designs},
          {"static_reasons", experiment::to_json(s.static_reasons)},
          {"static_reasons_form_index",
           s.static_reasons_form_index < 0 ? nlohmann::json() : nlohmann::json(s.static_reasons_form_index)}};
}

}  // namespace modopt::design
