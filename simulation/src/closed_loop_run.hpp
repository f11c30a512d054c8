#pragma once
// One closed-loop run (paper Fig. 4) as a sequence of control steps, each in phases, so that the
// Simulator and the BatchSimulator run the same code: the batch runs the arithmetic of some
// phases for several runs at once (the controller, the allocation's fast path, the module
// commands, the split scheme's period) and the rest of each run here.
#include "attitude_bound.hpp"
#include "dock_meter.hpp"
#include "modopt/simulation/plant_ode.hpp"
#include "modopt/simulation/simulator.hpp"
#include "modopt/simulation/tabulated_trajectory.hpp"
#include "split_stepper.hpp"

#include <chrono>
#include <memory>
#include <string>
#include <vector>

namespace modopt::simulation {

class ClosedLoopRun {
 public:
  // Borrows the structure and trajectory: they must outlive the run. `options` must be valid.
  ClosedLoopRun(const Structure& s, const Trajectory& trajectory, const Options& options);
  ClosedLoopRun(const ClosedLoopRun&) = delete;
  ClosedLoopRun& operator=(const ClosedLoopRun&) = delete;

  // A new run of configuration k; the workspace is reused.
  void start(const Config& k, double effort_bound, Observer* observer, std::vector<double>* effort_curve);
  // The control update of the current step: tracking check, controller, allocation, module
  // commands. True when a hold period follows; false when the run has finished (result()).
  bool update();
  // update in its three phases, so that BatchSimulator can allocate several runs' wrenches
  // together: update_to_allocation (false when the run has finished), then allocate, or
  // LaneAllocation for several runs, then update_from_allocation (false when the
  // run has finished; it sets the module commands, then update_from_commands).
  bool update_to_allocation();
  // update_to_allocation in two phases, so that BatchSimulator can form several runs' tracking
  // checks and desired wrenches in one kernel call (LaneController): begin_update (false when
  // the run has finished), then, from the rigid state() and the reference(), the position
  // error, the attitude error's cosine (tracking_error's before its clamp) and the wrench into
  // update_to_allocation (false when the run has finished). Its acos is taken only where it can
  // change the check, the maximal attitude error or the observer's sample (attitude_bound.hpp).
  bool begin_update();
  const TrajectoryPoint& reference() const { return *ref_; }
  bool update_to_allocation(double position_error, double attitude_cosine, const Vector6& wrench);
  const Vector6& wrench() const { return wrench_; }  // the desired wrench W*, after update_to_allocation
  void allocate();
  allocation::Allocator& allocator() { return *allocator_; }
  // After LaneAllocation, a completed allocation's forces may be in its lanes instead
  // (LaneAllocation::forces_in_lanes); update_from_commands reads none.
  allocation::Result& allocation() { return alloc_; }
  bool update_from_allocation();
  // update_from_allocation after a completed allocation whose module commands (for_force's)
  // the caller has set, as LaneCommands does for several runs at once.
  std::vector<ModuleCommand>& commands() { return plant_.commands(); }
  bool reads_commands() const { return observer_ || docks_; }  // whether update_from_commands reads them
  bool update_from_commands();
  // The hold period: begin_hold, then the split scheme's node sweeps (sweep_nodes, or
  // SplitStepper::advance_together over several runs' split(), which begin_hold(true) leaves the
  // roll errors to), then end_hold, which may finish the run.
  void begin_hold(bool together = false);
  void sweep_nodes();
  void end_hold();
  // For SplitStepper::advance_together between begin_hold and end_hold: the run's state and
  // quadratures, and end_hold once it has taken (or declined) the period, with its finiteness.
  // Whether the run reads more of its state after this period than its angular velocity and
  // quadratures (the end's tracking check, an observer, the dock loads), which advance_together
  // otherwise leaves in its lanes; lane_peak_roll is then the largest |φ_i| at the period's end
  // (SplitStepper::LaneStates::peak_roll), and null where state() holds the rolls.
  double* state() { return y_.data(); }
  double* quadratures() { return q_.data(); }
  bool reads_state() const { return observer_ || docks_ || j_ + 1 == steps_; }
  void end_hold(bool split_taken, bool finite, const double* lane_peak_roll = nullptr);
  // The split scheme's stepper between begin_hold and end_hold, or null for another scheme.
  SplitStepper* split() { return split_ ? &split_->stepper() : nullptr; }

  bool finished() const { return finished_; }
  const Result& result() const { return r_; }
  long control_steps_total() const { return control_steps_total_; }

 private:
  using Clock = std::chrono::steady_clock;
  void finish(Outcome o, std::string reason);
  bool diverged();                              // finishes the run at a failed tracking check; false
  bool check_tracking(const TrackingError& e);  // within the divergence thresholds; the maxima and sample updated
  void count_rotor_use(const RotorUse& use);    // the rotor margins of one control update
  void after_hold(modopt::Outcome advanced);

  const Structure& s_;
  const Trajectory& trajectory_;
  const TabulatedTrajectory* table_;  // the trajectory when it is one (the split nodes' positions)
  const Options options_;             // a copy: the run does not depend on where its owner lives
  Plant plant_;
  PlantOde ode_;
  std::unique_ptr<allocation::Allocator> allocator_;
  SplitIntegrator* split_ = nullptr;  // set before `integrator_`, which owns it, when the scheme is split
  std::unique_ptr<integrators::Integrator> integrator_;
  std::vector<double> y_, q_;
  Matrix6X a_;
  allocation::Result alloc_;
  std::unique_ptr<DockMeter> docks_;  // when Options::measures_docks
  long control_steps_total_ = 0;

  // The current run.
  Config k_;
  Clock::time_point start_, hold_start_;
  integrators::Stats stats_before_;
  double bound_ = 0, tf_ = 0, dt_ = 0, t_ = 0, t_next_ = 0;
  double effort_at_hold_ = 0;  // q_[0] at the hold's start: a failed hold's partial effort stops there
  long steps_ = 0, j_ = 0;     // control steps of the run; the current one
  Observer* observer_ = nullptr;
  std::vector<double>* curve_ = nullptr;
  Result r_;
  RigidBodyState x_;                      // the state at the current update
  const TrajectoryPoint* ref_ = nullptr;  // the reference there: the table's, or sampled_
  TrajectoryPoint sampled_;
  Vector6 wrench_;  // its desired wrench
  Sample sample_;
  AttitudeBound attitude_bound_;  // where update_to_allocation(position error, cosine, wrench) needs no acos
  bool finished_ = true;
  bool measured_ = false;  // the margins stay NaN until an update has allocated forces
  // After a period that advance_together took and left in its lanes: y_'s rolls are stale, and
  // the largest |φ_i| at the period's end.
  bool rolls_in_lanes_ = false;
  double lane_peak_roll_ = 0;
};

}  // namespace modopt::simulation
