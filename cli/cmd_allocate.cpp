// `modopt allocate`: one static force distribution (eq. 6) and the module-level commands.
#include "commands.hpp"
#include "common.hpp"
#include "modopt/allocation/allocator.hpp"
#include "modopt/module_control.hpp"
#include "modopt/wrench_text.hpp"

#include <cmath>
#include <iomanip>
#include <iostream>
#include <memory>

namespace modopt::cli {
namespace {

struct AllocateOptions {
  FormOptions form;
  ParamOptions params;
  std::string config, wrench, allocator = allocation::to_string(allocation::kDefaultBackend);
};

void run(const AllocateOptions& o) {
  const Structure s = load_structure(o.form, load_parameters(o.params), o.params);
  const Config k = parse_config(o.config, s.size());
  const Vector6 w = parse_wrench(o.wrench);
  const auto limits = allocation::ForceLimits::from(s.params());
  auto alloc = allocation::make_allocator(allocation::parse_backend(o.allocator), limits);
  alloc->set_matrix(allocation_matrix(s, k));
  allocation::Result r;
  alloc->solve(w, r);
  const bool ok = r.status == Outcome::completed;
  if (o.form.json) {
    nlohmann::json forces = nlohmann::json::array(), positions = nlohmann::json::array();
    for (int i = 0; i < s.size(); ++i) {
      forces.push_back(ok ? nlohmann::json{r.forces[2 * i], r.forces[2 * i + 1]} : nlohmann::json());
      positions.push_back({s.positions()[i].x(), s.positions()[i].y()});
    }
    nlohmann::json bounds =
        alloc->uses_cone()
            ? nlohmann::json{{"thrust_max", limits.thrust_max}, {"tan_roll_max", limits.tan_roll_max}, {"fz_min", 0.0}}
            : nlohmann::json{{"fy_max", limits.fy_max}, {"fz_min", limits.fz_min}, {"fz_max", limits.fz_max}};
    print_json({{"status", to_string(r.status)},
                {"message", r.message},
                {"forces", forces},
                {"objective", number_or_null(r.objective)},
                {"residual", number_or_null(r.residual)},
                {"allocator", alloc->name()},
                {"bounds", bounds},
                {"positions_m", positions},
                {"iterations", r.iterations},
                {"config", o.config}});
  } else {
    std::cout << "allocator " << alloc->name() << ": " << to_string(r.status);
    if (!ok) std::cout << " (" << r.message << ")";
    std::cout << '\n';
    if (ok) {
      std::cout << "module     Fy [N]     Fz [N]  thrust [N]  roll [deg]\n" << std::fixed;
      for (int i = 0; i < s.size(); ++i) {
        const double fy = r.forces[2 * i], fz = r.forces[2 * i + 1];
        const double roll = desired_roll(fy, fz, s.params().roll_limit_rad);
        std::cout << std::setw(6) << i << std::setprecision(5) << std::setw(11) << fy << std::setw(11) << fz
                  << std::setw(12) << thrust_along_roll(fy, fz, roll) << std::setprecision(2) << std::setw(12)
                  << roll * 180 / M_PI << '\n';
      }
      std::cout << std::setprecision(6) << "objective " << r.objective << ", residual " << std::scientific << r.residual
                << '\n';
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
