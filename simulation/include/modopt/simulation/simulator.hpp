#pragma once
// Closed-loop simulation of one structure configuration along a trajectory (paper Fig. 4):
// at the control rate, the SE(3) controller gives W* (eq. 1-2), the allocator distributes it
// (eq. 6), each module gets (F_i*, φ_i*) held until the next update (zero-order hold); in between
// the plant (rigid body + roll PD + rotor mixing, eq. 7) is integrated continuously, with the
// effort e = ∫‖u‖₂ dt and ∫‖p − p*‖² dt as exact quadratures.
// A Simulator is a per-thread workspace: it owns its allocator, plant and integrator, and borrows
// the structure and trajectory it was built with (temporaries are refused at compile time).
#include "modopt/allocation/allocator.hpp"
#include "modopt/controller.hpp"
#include "modopt/dock_loads.hpp"
#include "modopt/integrators/integrator.hpp"
#include "modopt/module_control.hpp"
#include "modopt/outcome.hpp"
#include "modopt/simulation/integration.hpp"
#include "modopt/structure.hpp"
#include "modopt/trajectory.hpp"

#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace modopt::simulation {

// Beyond this many control steps a run is refused before it starts (memory and hours of wall time).
constexpr long kMaxControlSteps = 10'000'000;

struct Options {
  ControllerGains gains;
  RollGains roll_gains;
  double control_rate_hz = 200.0;
  allocation::Backend allocator = allocation::kDefaultBackend;
  allocation::Options allocation;
  IntegratorOptions integrator;         // scheme, tolerances and steps
  double max_position_error_m = 1.0;    // beyond this the run has diverged
  double max_attitude_error_rad = 1.0;  // ≈ 57°
  // Dock loads (dock_loads.hpp) at every control update cost about 1.7 times the rest of the
  // step (docs/dock_loads.md), so a run computes them only when asked or limited. Off: the
  // paper's runs and stamps. The magnets are the structure's (ModuleParams::dock).
  bool dock_loads = false;           // report each run's peak dock utilisation
  std::optional<double> dock_limit;  // a run whose dock utilisation exceeds it is dock-overload
  bool measures_docks() const { return dock_loads || dock_limit.has_value(); }
  // Clock reads around each step's allocation and integration, for Result's allocation_time_s
  // and integration_time_s. A search turns them off (they cost ~8 % of a step); wall_time_s is
  // always measured, once per run. Changes no number of a run, so describe() and
  // visit() leave it out (the evaluator sets it, not the experiment).
  bool time_phases = true;
  template <class V>
  void visit(V& v) {
    integrator.visit(v);
    v(field(control_rate_hz, "control_rate_hz", "Hz", "rate of the controller and the allocation (zero-order hold)",
            Range{0.0, 1e5, false, true}));
    v(choice(allocator, "allocator", "allocation backend of eq. (6)", &allocation::backend_names,
             &allocation::parse_backend));
    v(group(allocation, "allocation", "the allocation's tolerance and iterations"));
    v(group(gains, "gains", "structure controller gains of eq. (1)-(2)"));
    v(group(roll_gains, "roll_gains", "onboard roll loop gains"));
    v(field(max_position_error_m, "max_position_error_m", "m", "a run diverges beyond this position error",
            Range::positive()));
    v(field(max_attitude_error_rad, "max_attitude_error_rad", "rad", "a run diverges beyond this attitude error",
            Range::positive()));
    v(field(dock_loads, "dock_loads", "", "compute every run's peak dock utilisation (dock_limit implies it)"));
    v(field(dock_limit, "dock_limit", "",
            "a run whose dock utilisation exceeds this fails as dock-overload (unset: off)", Range::positive()));
  }
  // Throws std::invalid_argument naming the bad value.
  void validate() const;
  // Every setting that changes a run's numbers, at full precision (the results stamp).
  std::string describe() const;
};

// The summary (outcome, reason, time reached, effort ∫‖u‖₂dt in N s, control steps, margins)
// and the run's tracking and timing figures.
struct Result : RunSummary {
  // The RMS integrates ‖p − p*‖² between the control updates (the split scheme's quadrature),
  // bounded by the maximum; the maxima are over the control updates. The quadrature's stages are
  // off the flown path by about |a| h²/8 (3e-6 m along lissajous at h = 2.5 ms), so on a flight
  // that tracks closer than that (a few control periods) the bound is what is reported.
  double rms_position_error_m = 0;
  double max_position_error_m = 0;
  double max_attitude_error_rad = 0;
  double wall_time_s = 0;
  double allocation_time_s = 0;   // zero unless Options::time_phases
  double integration_time_s = 0;  // zero unless Options::time_phases
  integrators::Stats integrator_stats;
};

// One control update, for time series.
struct Sample {
  double t = 0;
  TrajectoryPoint reference;
  RigidBodyState state;
  double attitude_error_rad = 0;
  Vector6 wrench;
  std::vector<double> thrust, roll;              // per module: allocated thrust along the current roll, roll angle
  std::vector<double> roll_rate, roll_setpoint;  // per module: φ̇_i and the held φ_i*
  double effort = 0;
};

class Observer {
 public:
  virtual ~Observer() = default;
  virtual void on_sample(const Sample& s) = 0;
};

// Throws std::invalid_argument unless the task lasts more than one control period: otherwise the
// controller acts only at t = 0 and a flight "completes" whatever the task asks after it. The
// tools' entry points check the user's task with it; the reduced flights inside guided (previews)
// fly whatever their own rate makes of a task that passed.
void require_task_spans_a_control_period(const Trajectory& trajectory, const Options& options);

class Simulator {
 public:
  // Throws std::invalid_argument when the options are bad or the run would exceed kMaxControlSteps.
  Simulator(const Structure& s, const Trajectory& trajectory, const Options& options);
  Simulator(Structure&&, const Trajectory&, const Options&) = delete;
  Simulator(const Structure&, Trajectory&&, const Options&) = delete;
  ~Simulator();
  // effort_bound: stop as soon as the running effort exceeds it (branch and bound).
  // effort_curve, if given, receives the effort after every control step.
  Result run(const Config& k, double effort_bound = std::numeric_limits<double>::infinity(),
             Observer* observer = nullptr, std::vector<double>* effort_curve = nullptr);
  const Options& options() const { return options_; }
  long control_steps_total() const;

 private:
  class Workspace;
  const Structure& s_;
  const Trajectory& trajectory_;
  Options options_;
  std::unique_ptr<Workspace> ws_;
};

}  // namespace modopt::simulation
