#pragma once
// The split scheme, the default integrator of the plant (paper Sec. II with the roll PD and
// eq. 7) between control updates. Within a hold period the set points are constant and, while
// no rotor saturates, each roll loop is linear, so (φ_i − φ_i*, φ̇_i) advances exactly by
// exp(A τ), A = [[0, 1], [−kp, −kd]]; the module forces are then known functions of time. The
// rigid body takes RK4 steps driven by them at each step's start, middle and end, and the
// effort and error quadratures use the same nodes (Simpson). A period in which a rotor
// saturates or a roll error exceeds 0.25 rad is integrated with the full right-hand side by RK4.
#include "control_grid.hpp"
#include "kernels/node_sweep.hpp"
#include "kernels/rigid_body.hpp"
#include "kernels/roll_errors.hpp"
#include "modopt/integrators/integrator.hpp"
#include "modopt/plant.hpp"
#include "modopt/simulation/plant_ode.hpp"

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

namespace modopt::simulation {

// One hold period by the split scheme, from the plant's commands, geometry, gains and rigid
// right-hand side.
class SplitStepper {
 public:
  // Borrows the plant, which must outlive the stepper: temporaries are refused. `level` sweeps
  // a period's nodes together in SIMD lanes (kernels/node_sweep.hpp), or one at a time
  // (SimdLevel::scalar, the reference); the results are the same bit for bit. Throws
  // std::invalid_argument when the CPU does not run the level.
  SplitStepper(const Plant& plant, int substeps, kernels::SimdLevel level = kernels::default_simd_level());
  SplitStepper(Plant&&, int, kernels::SimdLevel = kernels::SimdLevel::scalar) = delete;
  // [t, t + h]: true with y and q advanced, or false, with y and q untouched, when a rotor
  // saturates or a roll error exceeds 0.25 rad at a node.
  bool advance(double t, double h, double* y, double* q) {
    begin(t, h, y);
    sweep_nodes();
    return end(y, q);
  }
  // advance in its three phases, so that BatchSimulator can sweep the nodes of many steppers
  // together (advance_together) between begin and end.
  // The propagators and the roll errors at the substeps' starts. node_references, when given,
  // holds the plant's reference_position at the period's 2·substeps + 1 node times
  // (TabulatedTrajectory::node_positions), so that the period need not look them up.
  // together: advance_together follows, which forms the roll errors at the substeps' starts
  // itself, in its lanes, so begin does not.
  void begin(double t, double h, const double* y, const Eigen::Vector3d* node_references = nullptr,
             bool together = false) {
    const double hs = h / substeps_;
    t_ = t, hs_ = hs;
    references_ = node_references;
    // Hold periods differ only by rounding ((j+1)·dt − j·dt): the propagators are reused then.
    if (std::abs(hs - h_) > 1e-12 * hs) set_propagators(hs);
    if (!together) form_roll_errors(y);
  }
  void sweep_nodes();              // this stepper's nodes, by its level
  bool end(double* y, double* q);  // the rigid body and quadratures from the nodes
  // The commands of advance_together's lanes: module i of lane l at [i * kernels::kLanes + l]
  // (LaneCommands), for_force's values.
  struct LaneCommandArrays {
    const double *fy, *fz, *roll, *sin_roll, *cos_roll;
  };
  // sweep_nodes and end of every stepper, after each one's begin, as the lanes of one kernel
  // call per node and one for the rigid body's period (lanes that are configurations), bit for
  // bit the same, from the commands in `commands` instead of the plants': steppers[k] in lane
  // lanes[k] (increasing), taken[k] is what end would return for it, and y[k], q[k] are left as
  // it leaves them; finite[k] says whether y[k] and q[k] are all finite after a taken period
  // (false for a declined one). The steppers share the level (not scalar), the plant's
  // structure, reference and gains, and the substeps; at most kernels::kLanes of them.
  // The lanes' geometry stays in the first stepper's lanes between calls; a stepper whose plant
  // changed configuration (Plant::set_config) must say so by configuration_changed first.
  // The states of advance_together's lanes when the caller keeps them between calls
  // (LaneController): rigid state j of lane l at [j * kernels::kLanes + l], module i's roll and
  // roll rate at [i * kernels::kLanes + l], and loaded[l] true when lane l holds its stepper's y
  // already, which the call then does not copy in. After the call a lane holds its period's end
  // state where the period was taken, anything elsewhere. Then y[k] of a taken period is
  // written whole only where whole[k] (or whole is null); elsewhere only its angular velocity,
  // and peak_roll[k] (when given) is the largest |φ_i| at the period's end, as a run's peak roll
  // takes it from y. A declined period's y[k] holds the period's start, from the lane if it was
  // loaded, for the full-RHS fallback.
  struct LaneStates {
    double *rigid, *roll, *roll_rate;
    const bool* loaded;
    const bool* whole = nullptr;
    double* peak_roll = nullptr;
    // Lane `lane`'s state into y (modules roll states), for a caller that advances y itself.
    void write_state(int lane, int modules, double* y) const;
  };
  static void advance_together(SplitStepper* const* steppers, const int* lanes, int count,
                               const LaneCommandArrays& commands, double* const* y, double* const* q, bool* taken,
                               bool* finite, const LaneStates* states = nullptr);
  void configuration_changed();
  int substeps() const { return substeps_; }
  const Plant& plant() const { return plant_; }
  // Plant::rotor_use at the start of the last advance, or saturated = -1 when a roll error there
  // exceeded 0.25 rad (the series of roll_trig.hpp is not what the plant uses then).
  RotorUse rotor_use_at_start() const { return rotor_use_at_start_; }

 private:
  struct NodeSums {
    Eigen::Vector3d force, moment;  // in S
    double u_norm = 0;              // ‖u‖₂ over all rotors
    bool rolls_near = false;        // every roll error within 0.25 rad
    int saturated = 0;              // rotors commanded outside [0, f_max]
    double peak_rotor = 0;          // the largest commanded rotor force
    bool ok() const { return rolls_near && saturated == 0; }
  };
  // The module sums with every roll error at propagator · (e0, e1), per module, one node.
  NodeSums node(const Eigen::Matrix2d& propagator, const double* e0, const double* e1) const;
  // exp(A τ) of node m: the identity at the period's start, then the substeps' middles and ends.
  const Eigen::Matrix2d& propagator_of(int node) const { return node == 0 ? identity_ : node % 2 ? half_ : full_; }
  static NodeSums sums_of_lane(const kernels::NodeSweepOutput& out, int lane);
  void set_propagators(double hs);         // half_ and full_ for substeps of hs
  void form_roll_errors(const double* y);  // starts_ from the period's start y
  // rotor_use_at_start_ from the first node; whether every node lets the split scheme take the period.
  bool nodes_ok();
  // The roll states at the period's end into y, and the quadratures into q.
  void write_end(double* y, double* q, double effort, double error) const;
  // The plant's reference position at node m of the period.
  Eigen::Vector3d reference_at(int m) const {
    return references_ ? references_[m] : plant_.reference_position(split_node_time(t_, hs_, m));
  }
  // The roll errors node m starts from: those at its substep's start.
  static int start_of(int m) { return m == 0 ? 0 : (m - 1) / 2; }
  const double* start_of_node(int m) const { return starts_.data() + 2 * plant_.modules() * start_of(m); }

  const Plant& plant_;
  int substeps_;
  double t_ = 0, hs_ = 0;                        // the period's start and substep length, from begin
  const Eigen::Vector3d* references_ = nullptr;  // begin's node_references
  double h_ = -1;                                // substep length of the propagators below (within 1e-12 of hs_)
  RotorUse rotor_use_at_start_{-1, 0};
  kernels::SimdLevel level_;
  Eigen::Matrix2d half_, full_;  // exp(A h/2), exp(A h)
  const Eigen::Matrix2d identity_ = Eigen::Matrix2d::Identity();
  // Per substep s = 0 .. substeps: φ_i − φ_i* at [2 n s + i] and φ̇_i at [2 n s + n + i], at its start.
  std::vector<double> starts_;
  std::vector<NodeSums> nodes_;                  // node m = 0 .. 2·substeps of the period
  std::vector<double> shared_, lanes_;           // the kernel's per-module and per-lane inputs
  std::vector<double> batch_;                    // advance_together's lanes, kept by the first stepper
  std::vector<kernels::NodeSweepOutput> swept_;  // its node sums, per node
  kernels::RigidBodyConstants body_;             // the structure's, for advance_together
  // The plant's geometry, named by a number no other stepper's geometry has, and for each lane
  // of batch_ the geometry it holds (0: none).
  unsigned long long geometry_id_ = 0;
  unsigned long long lane_geometry_[kernels::kLanes] = {};
};

// The split scheme behind the integrator interface, with RK4 of the full right-hand side for
// the periods it cannot take.
class SplitIntegrator final : public integrators::Integrator {
 public:
  // Borrows ode and its plant: temporaries are refused.
  SplitIntegrator(PlantOde& ode, const integrators::Options& fallback, int substeps,
                  kernels::SimdLevel level = kernels::default_simd_level());
  SplitIntegrator(PlantOde&&, const integrators::Options&, int,
                  kernels::SimdLevel = kernels::SimdLevel::scalar) = delete;
  void reset(double t0, const double* y0, const double* q0) override;
  // reset when the caller's y and q keep the start until conclude, as advance_together leaves
  // a declined period's: conclude copies them for the fallback then.
  void reset_in_place(double t0) { t0_ = t0, start_in_y_ = true; }
  modopt::Outcome advance(double t_out, double* y, double* q) override {
    std::copy(y0_.begin(), y0_.end(), y);
    std::copy(q0_.begin(), q0_.end(), q);
    begin(t_out, y);
    split_.sweep_nodes();
    return end(y, q);
  }
  // advance in phases: begin, then stepper().sweep_nodes() and end, or SplitStepper::advance_together and conclude.
  // y must hold the state of the last reset (as a ClosedLoopRun's does), which advance copies there first.
  void begin(double t_out, const double* y, const Eigen::Vector3d* node_references = nullptr, bool together = false) {
    t_out_ = t_out;
    split_.begin(t0_, t_out - t0_, y, node_references, together);
  }
  modopt::Outcome end(double* y, double* q) { return conclude(split_.end(y, q), y, q); }
  // end after the stepper's end, or SplitStepper::advance_together, returned `taken`: the full-RHS
  // fallback for a period it declined, the finiteness check for one it took.
  modopt::Outcome conclude(bool taken, double* y, double* q);
  // conclude when the caller has checked whether a taken period's y and q are all finite
  // (advance_together's `finite`).
  modopt::Outcome conclude(bool taken, bool finite, double* y, double* q) {
    if (!taken) return fall_back(y, q);
    split_steps_ += split_.substeps();
    split_nodes_ += 2L * split_.substeps() + 1;
    if (!finite) return refuse_non_finite();
    message_.clear();
    return modopt::Outcome::completed;
  }
  SplitStepper& stepper() { return split_; }
  const std::string& message() const override { return message_; }
  integrators::Stats stats() const override;
  // Plant::rotor_use at the state of the last reset, from the split scheme's first node sweep
  // when it could tell (no extra sweep), else from the plant.
  RotorUse rotor_use_at_start() const {
    const RotorUse swept = split_.rotor_use_at_start();
    return swept.saturated >= 0 ? swept : split_.plant().rotor_use(y0_.data());
  }

 private:
  modopt::Outcome fall_back(double* y, double* q);  // the full-RHS fallback over the period
  modopt::Outcome refuse_non_finite();              // integrator_failure, with the message why
  SplitStepper split_;
  std::unique_ptr<integrators::Integrator> fallback_;
  double t0_ = 0, t_out_ = 0;
  bool start_in_y_ = false;  // reset_in_place's
  std::vector<double> y0_, q0_;
  std::string message_;
  long split_steps_ = 0, split_nodes_ = 0;
};

}  // namespace modopt::simulation
