// `modopt allocate`: one static force distribution (eq. 6) and the module-level commands.
#include "commands.hpp"
#include "common.hpp"
#include "modopt/allocation/allocator.hpp"
#include "modopt/roll_delivery.hpp"
#include "modopt/wrench_text.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <iostream>
#include <memory>
#include <sstream>
#include <vector>

namespace modopt::cli {
namespace {

struct AllocateOptions {
  FormOptions form;
  ParamOptions params;
  std::string config, wrench, allocator = allocation::to_string(allocation::kDefaultBackend);
};

std::string wrench_text(const Vector6& w) {
  std::ostringstream s;
  s << std::setprecision(6);
  for (int i = 0; i < 6; ++i) s << (i ? "," : "") << w[i];
  return s.str();
}

void print_delivery(const RollDelivery& d, double roll_limit_rad) {
  if (d.clamped.empty()) return;
  std::cout << "roll limit " << std::defaultfloat << std::setprecision(4) << roll_limit_rad * 180 / M_PI
            << " deg: " << d.clamped.size() << " of " << d.forces.size() / 2 << " modules clamped (";
  for (std::size_t j = 0; j < d.clamped.size(); ++j) std::cout << (j ? " " : "") << d.clamped[j];
  std::cout << "), whose thrust along the clamped roll is not their force\n"
            << "delivered wrench " << wrench_text(d.wrench) << " (N, N m)\n"
            << "shortfall        " << wrench_text(d.shortfall) << " (norm " << std::setprecision(6)
            << d.shortfall.norm() << ")\n";
}

nlohmann::json delivery_json(const RollDelivery& d) {
  auto list = [](const Vector6& w) { return std::vector<double>(w.data(), w.data() + 6); };
  return {{"clamped_modules", d.clamped},
          {"delivered_wrench", list(d.wrench)},
          {"shortfall", list(d.shortfall)},
          {"shortfall_norm", d.shortfall.norm()}};
}

void run(const AllocateOptions& o) {
  const Structure s = load_structure(o.form, load_parameters(o.params), o.params);
  const Config k = parse_config(o.config, s.size());
  const Vector6 w = parse_wrench(o.wrench);
  const auto limits = allocation::ForceLimits::from(s.params());
  auto alloc = allocation::make_allocator(allocation::parse_backend(o.allocator), limits);
  const Matrix6X a = allocation_matrix(s, k);
  alloc->set_matrix(a);
  allocation::Result r;
  alloc->solve(w, r);
  const bool ok = r.status == Outcome::completed;
  const double roll_limit = s.params().roll_limit_rad;
  const RollDelivery delivery = ok ? deliver_with_roll_limit(a, r.forces, w, roll_limit) : RollDelivery{};
  if (o.form.json) {
    nlohmann::json forces = nlohmann::json::array(), thrust = nlohmann::json::array(), roll = nlohmann::json::array(),
                   positions = nlohmann::json::array();
    for (int i = 0; i < s.size(); ++i) {
      forces.push_back(ok ? nlohmann::json{r.forces[2 * i], r.forces[2 * i + 1]} : nlohmann::json());
      thrust.push_back(ok ? nlohmann::json(delivery.thrust[i]) : nlohmann::json());
      roll.push_back(ok ? nlohmann::json(delivery.roll[i]) : nlohmann::json());
      positions.push_back({s.positions()[i].x(), s.positions()[i].y()});
    }
    nlohmann::json bounds =
        alloc->uses_cone()
            ? nlohmann::json{{"thrust_max", limits.thrust_max}, {"tan_roll_max", limits.tan_roll_max}, {"fz_min", 0.0}}
            : nlohmann::json{{"fy_max", limits.fy_max}, {"fz_min", limits.fz_min}, {"fz_max", limits.fz_max}};
    nlohmann::json result = {{"status", to_string(r.status)},
                             {"message", r.message},
                             {"forces", forces},
                             {"thrust", thrust},
                             {"roll", roll},
                             {"objective", number_or_null(r.objective)},
                             {"residual", number_or_null(r.residual)},
                             {"allocator", alloc->name()},
                             {"bounds", bounds},
                             {"positions_m", positions},
                             {"iterations", r.iterations},
                             {"config", o.config}};
    if (ok) result["roll_limit"] = delivery_json(delivery);
    print_json(result);
  } else {
    std::cout << "allocator " << alloc->name() << ": " << to_string(r.status);
    if (!ok) std::cout << " (" << r.message << ")";
    std::cout << '\n';
    if (ok) {
      std::cout << "module     Fy [N]     Fz [N]  thrust [N]  roll [deg]\n" << std::fixed;
      for (int i = 0; i < s.size(); ++i) {
        const bool clamped = std::find(delivery.clamped.begin(), delivery.clamped.end(), i) != delivery.clamped.end();
        std::cout << std::setw(6) << i << std::setprecision(5) << std::setw(11) << r.forces[2 * i] << std::setw(11)
                  << r.forces[2 * i + 1] << std::setw(12) << delivery.thrust[i] << std::setprecision(2) << std::setw(12)
                  << delivery.roll[i] * 180 / M_PI << (clamped ? "  clamped" : "") << '\n';
      }
      std::cout << std::setprecision(6) << "objective " << r.objective << ", residual " << std::scientific << r.residual
                << '\n';
      print_delivery(delivery, roll_limit);
    }
  }
  if (!ok) throw NegativeOutcome(std::string("allocation ") + to_string(r.status) + ": " + r.message);
}

}  // namespace

void register_allocate(CLI::App& app) {
  auto opt = std::make_shared<AllocateOptions>();
  auto* cmd = app.add_subcommand("allocate", "distribute a wrench over the modules (QP of eq. 6)");
  add_form_options(*cmd, opt->form);
  add_param_options(*cmd, opt->params);
  cmd->add_option("--config", opt->config, "configuration bit string, character i = k_i")->required();
  cmd->add_option("--wrench", opt->wrench, "desired wrench in S: fx,fy,fz,mx,my,mz (N, N m)")->required();
  cmd->add_option("--allocator", opt->allocator, "allocation backend: " + join_names(allocation::backend_names()))
      ->capture_default_str();
  cmd->callback([opt]() { run(*opt); });
}

}  // namespace modopt::cli
