#include "modopt/simulation/simulator.hpp"

#include "closed_loop_run.hpp"
#include "control_grid.hpp"
#include "modopt/params.hpp"

#include <cmath>
#include <stdexcept>

namespace modopt::simulation {

void Options::validate() const {
  check_ranges(*this);
  integrator.refuse_unresolvable(roll_gains);
}

// The layout of results files written before the field lists; the values come from them.
std::string Options::describe() const {
  // The RK4 step the roll loop allows (IntegratorOptions::full_rhs), not only the one asked: with
  // stiff roll gains the step taken is shorter, and a file flown with the longer step must not
  // resume. At the defaults and presets the two are the same, so those stamps stay as they were.
  IntegratorOptions taken = integrator;
  taken.settings.rk4_step_s = integrator.full_rhs(roll_gains).rk4_step_s;
  return "rate_hz=" + full_precision(control_rate_hz) + " gains=" + values_tuple(gains) +
         " roll_gains=" + values_tuple(roll_gains) + " allocator=" + allocation::to_string(allocator) + " [" +
         allocation.describe() + "] integrator=[" + taken.describe() + "] divergence=(" +
         full_precision(max_position_error_m) + " m," + full_precision(max_attitude_error_rad) + " rad)" +
         // Only when dock loads are computed, so that the stamps of every other run stay as they were.
         (measures_docks() ? " docks=(loads=" + fields_detail::value_text(dock_loads) +
                                 " limit=" + fields_detail::value_text(dock_limit) + ")"
                           : "");
}

// The run's workspace, reused by every run.
class Simulator::Workspace : public ClosedLoopRun {
 public:
  using ClosedLoopRun::ClosedLoopRun;
};

void require_task_spans_a_control_period(const Trajectory& trajectory, const Options& options) {
  options.validate();
  const double duration = trajectory.duration_s(), rate = options.control_rate_hz;
  if (control_steps_for(duration, rate) >= 2) return;
  throw std::invalid_argument("the trajectory lasts " + format_number(duration) +
                              " s, not more than one control period (" + format_number(1.0 / rate) + " s at " +
                              format_number(rate) +
                              " Hz): the controller would act only at t = 0 and the flight would say nothing "
                              "of the rest of the task; lengthen the task or raise the control rate");
}

Simulator::Simulator(const Structure& s, const Trajectory& trajectory, const Options& options)
    : s_(s), trajectory_(trajectory), options_(options) {
  options_.validate();
  control_steps_for(trajectory.duration_s(), options_.control_rate_hz);
  ws_ = std::make_unique<Workspace>(s, trajectory, options_);
}

Simulator::~Simulator() = default;

long Simulator::control_steps_total() const { return ws_->control_steps_total(); }

Result Simulator::run(const Config& k, double effort_bound, Observer* observer, std::vector<double>* effort_curve) {
  Workspace& w = *ws_;
  w.start(k, effort_bound, observer, effort_curve);
  while (w.update()) {
    w.begin_hold();
    w.sweep_nodes();
    w.end_hold();
    if (w.finished()) break;
  }
  return w.result();
}

}  // namespace modopt::simulation
