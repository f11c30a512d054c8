#include "modopt/search/evaluator.hpp"

#include "static_cost.hpp"

#include "modopt/allocation/allocator.hpp"
#include "modopt/controller.hpp"
#include "modopt/fnv1a.hpp"
#include "modopt/simulation/batch_simulator.hpp"
#include "modopt/simulation/tabulated_trajectory.hpp"
#include "modopt/text_input.hpp"
#include "modopt/wrench_text.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <mutex>
#include <optional>
#include <sstream>
#include <stdexcept>

namespace modopt::search {

std::vector<Evaluation> Evaluator::evaluate_batch(const std::vector<Config>& ks, double bound) {
  std::vector<Evaluation> done;
  done.reserve(ks.size());
  for (const Config& k : ks) done.push_back(evaluate(k, bound));
  return done;
}

void Evaluator::evaluate_stream(const TakeItem& take, const ItemDone& done) {
  Config k;
  double bound = 0;
  std::uint64_t id = 0;
  while (take(k, bound, id)) done(id, evaluate(k, bound));
}

std::vector<double> Evaluator::preview_batch(const std::vector<Config>& ks) {
  std::vector<double> values;
  values.reserve(ks.size());
  for (const Config& k : ks) values.push_back(preview(k));
  return values;
}

namespace {

// MODOPT_BATCH: whether the simulate evaluator runs the engine's lockstep batches (exhaustive
// search) in lockstep; on unless set to off.
bool batched_from_environment() {
  const char* chosen = std::getenv("MODOPT_BATCH");
  if (chosen && std::strcmp(chosen, "off") == 0) return false;
  if (!chosen || !*chosen || std::strcmp(chosen, "on") == 0) return true;
  throw std::invalid_argument(std::string("MODOPT_BATCH=") + chosen + ": expected on or off");
}

// Configurations per evaluate_batch: enough for each lane to take several in turn, so that
// lanes whose runs end early are refilled while the others run.
constexpr int kRunsPerLane = 4;

// A search's runs read no clock per step.
simulation::Options untimed(simulation::Options o) {
  o.time_phases = false;
  return o;
}

// The preview's flight: the controller at half the paper's 200 Hz, and RK4 steps of 5 ms where
// the split scheme falls back to them (the roll loop, ω_n = 120 rad/s, then takes ω_n h = 0.6).
// The attitude (≈ 2.2 rad/s) and position (≈ 3.2 rad/s) loops, whose lag lets a structure lean,
// are still sampled 30 times per radian. On the benchmark's demanding tasks a preview costs
// about half a flight and ranks the optimum first where the surrogate ranks it 36th to 2000th
// (docs/guided.md).
constexpr double kPreviewRateHz = 100.0;
constexpr double kPreviewRk4StepS = 5e-3;
constexpr double kPreviewRollStepBound = 0.6;

simulation::Options preview_options(simulation::Options o) {
  o = untimed(o);
  o.control_rate_hz = std::min(o.control_rate_hz, kPreviewRateHz);
  o.integrator.settings.rk4_step_s = std::max(o.integrator.settings.rk4_step_s, kPreviewRk4StepS);
  o.integrator.roll_step_bound = std::max(o.integrator.roll_step_bound, kPreviewRollStepBound);
  return o;
}

// The coarse preview's flight (guided's broad sample, docs/guided.md fifth part): the preview
// with one rigid-body step per period instead of two. Of the cheaper flights measured it is the
// one whose least is the exhaustive optimum on the benchmark's misses (at 50 or 25 Hz, or with
// RK4 steps of 10 ms, the least is 0.08-0.25 % above it); it costs about 0.85 of a preview.
simulation::Options coarse_preview_options(simulation::Options o) {
  o = preview_options(o);
  o.integrator.split_substeps = 1;
  return o;
}

// A reduced flight's reference table, built once on the first run of any clone.
struct SharedTable {
  std::once_flag once;
  std::shared_ptr<const simulation::TabulatedTrajectory> table;
};

// A flight at reduced settings (a preview or a coarse preview): its reference table shared by
// the clones, its simulators built on the first run, so that a method that never previews
// builds neither.
class ReducedFlight {
 public:
  ReducedFlight(const Structure& s, const Trajectory& t, simulation::Options o, std::shared_ptr<SharedTable> table)
      : s_(s), t_(t), o_(std::move(o)), table_(std::move(table)) {}
  std::shared_ptr<SharedTable> table() const { return table_; }
  simulation::Result run(const Config& k) {
    if (!one_) one_.emplace(s_, reference(), o_);
    return one_->run(k);
  }
  // In lockstep (the values of one at a time), or one at a time.
  std::vector<simulation::Result> run(const std::vector<Config>& ks, bool lockstep) {
    if (!lockstep) {
      std::vector<simulation::Result> done;
      for (const Config& k : ks) done.push_back(run(k));
      return done;
    }
    if (!batch_) batch_ = std::make_unique<simulation::BatchSimulator>(s_, reference(), o_);
    return batch_->run(ks);
  }

 private:
  const simulation::TabulatedTrajectory& reference() {
    std::call_once(table_->once,
                   [&] { table_->table = std::make_shared<const simulation::TabulatedTrajectory>(t_, o_); });
    return *table_->table;
  }
  const Structure& s_;
  const Trajectory& t_;
  simulation::Options o_;
  std::shared_ptr<SharedTable> table_;
  std::optional<simulation::Simulator> one_;
  std::unique_ptr<simulation::BatchSimulator> batch_;
};

// A flight's row values, its effort curve and the curve's step.
Evaluation evaluation_of(const simulation::Result& r, std::vector<double>&& curve, double rate_hz) {
  Evaluation e;
  static_cast<RunSummary&>(e) = r;
  e.curve = std::move(curve);
  e.step = 1.0 / rate_hz;
  return e;
}

double effort_or_inf(const simulation::Result& r) {
  return r.outcome == Outcome::completed ? r.effort_n_s : std::numeric_limits<double>::infinity();
}

class SimulateEvaluator final : public Evaluator {
 public:
  SimulateEvaluator(const Structure& s, const Trajectory& t, const simulation::Options& o)
      : SimulateEvaluator(s, t, o, std::make_shared<const simulation::TabulatedTrajectory>(t, o),
                          std::make_shared<SharedTable>(), std::make_shared<SharedTable>()) {}
  // The clones share the prototype's reference tables.
  SimulateEvaluator(const Structure& s, const Trajectory& t, const simulation::Options& o,
                    std::shared_ptr<const simulation::TabulatedTrajectory> reference,
                    std::shared_ptr<SharedTable> preview_table, std::shared_ptr<SharedTable> coarse_table)
      : s_(s), t_(t), o_(o), reference_(std::move(reference)), sim_(s, *reference_, untimed(o)),
        batch_(batched_from_environment() ? std::make_unique<simulation::BatchSimulator>(s, *reference_, untimed(o))
                                          : nullptr),
        preview_(s, t, preview_options(o), std::move(preview_table)),
        coarse_(s, t, coarse_preview_options(o), std::move(coarse_table)),
        alloc_(allocation::make_allocator(o.allocator, allocation::ForceLimits::from(s.params()), o.allocation,
                                          {&s, s.params().dock})) {  // the surrogate's docks at ω = 0
    // Feed-forward wrenches (zero tracking error) at 64 points: the surrogate's task.
    const int samples = 64;
    for (int j = 0; j < samples; ++j) {
      const TrajectoryPoint ref = t.sample(t.duration_s() * j / samples);
      feed_forward_.push_back(
          desired_wrench(s, o.gains, {ref.position, ref.velocity, ref.attitude, ref.angular_velocity}, ref));
    }
  }
  std::unique_ptr<Evaluator> clone() const override {
    return std::make_unique<SimulateEvaluator>(s_, t_, o_, reference_, preview_.table(), coarse_.table());
  }
  std::string signature() const override { return "simulate " + t_.signature() + " " + o_.describe(); }
  Evaluation evaluate(const Config& k, double bound) override {
    std::vector<double> curve;
    const simulation::Result r = sim_.run(k, bound, nullptr, &curve);
    return evaluation_of(r, std::move(curve), o_.control_rate_hz);
  }
  int batch_size() const override { return batch_ ? kRunsPerLane * simulation::BatchSimulator::lanes() : 1; }
  std::vector<Evaluation> evaluate_batch(const std::vector<Config>& ks, double bound) override {
    if (!batch_) return Evaluator::evaluate_batch(ks, bound);
    std::vector<std::vector<double>> curves;
    std::vector<simulation::Result> runs = batch_->run(ks, bound, &curves);
    std::vector<Evaluation> done;
    done.reserve(ks.size());
    for (std::size_t i = 0; i < ks.size(); ++i)
      done.push_back(evaluation_of(runs[i], std::move(curves[i]), o_.control_rate_hz));
    return done;
  }
  bool streams() const override { return batch_ != nullptr; }
  void evaluate_stream(const TakeItem& take, const ItemDone& done) override {
    if (!batch_) return Evaluator::evaluate_stream(take, done);
    batch_->run_stream(
        [&](simulation::BatchSimulator::Item& item) { return take(item.config, item.effort_bound, item.id); },
        [&](std::uint64_t id, const simulation::Result& r, std::vector<double>& curve) {
          done(id, evaluation_of(r, std::move(curve), o_.control_rate_hz));
        },
        true);
  }
  double surrogate(const Config& k) override {
    return static_cost(s_, *alloc_, k, feed_forward_, t_.duration_s() / feed_forward_.size(), static_);
  }
  double preview(const Config& k) override { return effort_or_inf(preview_.run(k)); }
  std::vector<double> preview_batch(const std::vector<Config>& ks) override {
    std::vector<double> values;
    for (const simulation::Result& r : preview_.run(ks, batch_ != nullptr)) values.push_back(effort_or_inf(r));
    return values;
  }
  bool has_coarse_preview() const override { return true; }
  std::vector<CoarsePreview> coarse_preview_batch(const std::vector<Config>& ks) override {
    std::vector<CoarsePreview> values;
    for (const simulation::Result& r : coarse_.run(ks, batch_ != nullptr))
      values.push_back({effort_or_inf(r), std::min(1.0, r.time_reached_s / t_.duration_s())});
    return values;
  }
  std::vector<StaticShortfall> static_shortfalls() const override {
    return modopt::static_shortfalls(s_, feed_forward_wrenches(s_, o_.gains, t_, 1.0 / o_.control_rate_hz),
                                     DemandKind::trajectory);
  }

 private:
  const Structure& s_;
  const Trajectory& t_;
  simulation::Options o_;
  std::shared_ptr<const simulation::TabulatedTrajectory> reference_;
  simulation::Simulator sim_;
  std::unique_ptr<simulation::BatchSimulator> batch_;  // unless MODOPT_BATCH=off
  // Only guided previews: the other methods never build the previews' tables or simulators.
  ReducedFlight preview_;  // preview_options
  ReducedFlight coarse_;   // coarse_preview_options
  std::unique_ptr<allocation::Allocator> alloc_;
  std::vector<Vector6> feed_forward_;
  StaticCostBuffers static_;
};

class WrenchSetEvaluator final : public Evaluator {
 public:
  WrenchSetEvaluator(const Structure& s, std::vector<Vector6> ws, allocation::Backend allocator, std::string name,
                     const allocation::Options& options)
      : s_(s), ws_(std::move(ws)), allocator_(allocator), name_(std::move(name)), options_(options),
        alloc_(allocation::make_allocator(allocator, allocation::ForceLimits::from(s.params()), options,
                                          {&s, s.params().dock})) {  // static wrenches: ω = 0
    if (ws_.empty()) throw std::invalid_argument("wrench set '" + name_ + "' is empty");
    // A set, whatever the order of its rows: every result is computed in one canonical order
    // (lexicographic by value), so a permutation of the rows changes no effort, bound stop or
    // surrogate, only the row numbers in messages.
    order_.resize(ws_.size());
    for (std::size_t j = 0; j < order_.size(); ++j) order_[j] = j;
    std::stable_sort(order_.begin(), order_.end(), [this](std::size_t a, std::size_t b) {
      return std::lexicographical_compare(ws_[a].data(), ws_[a].data() + 6, ws_[b].data(), ws_[b].data() + 6);
    });
    for (std::size_t j : order_) canonical_.push_back(ws_[j]);
  }
  std::unique_ptr<Evaluator> clone() const override {
    return std::make_unique<WrenchSetEvaluator>(s_, ws_, allocator_, name_, options_);
  }
  // The wrenches by content (a hash of their exact binary values in file order), not by name;
  // order=sorted: results come from the canonical order (files written before it differ);
  // columns: what the flight's column names hold for this task.
  std::string signature() const override {
    Fnv1a hash;
    for (const auto& w : ws_)
      for (int i = 0; i < 6; ++i) hash.add(w[i]);
    return "wrench-set wrenches=" + std::to_string(ws_.size()) + " fnv1a64=" + hash.hex() + " order=sorted" +
           " columns=effort_n_s:sum_of_static_u_n,time_reached_s:wrenches_allocated" +
           " allocator=" + allocation::to_string(allocator_) + " [" + options_.describe() + "]";
  }
  Evaluation evaluate(const Config& k, double bound) override {
    Evaluation e;
    e.step = 1.0;
    double effort = 0;
    fill_allocation_matrix(s_, k, a_);
    alloc_->set_matrix(a_);
    for (std::size_t j = 0; j < canonical_.size(); ++j) {
      alloc_->solve(canonical_[j], r_);
      if (r_.status != Outcome::completed) {
        e.finish(r_.status, effort);
        e.reason = "wrench " + std::to_string(order_[j] + 1) + " " + to_string(r_.status) + ": " + r_.message;
        return e;
      }
      effort += static_rotor_norm(r_.forces);
      add_static_margins(r_.forces, s_.params(), e);
      if (options_.dock_utilisation_max)
        e.peak_dock_utilisation = std::fmax(e.peak_dock_utilisation, r_.dock_utilisation);
      e.curve.push_back(effort);
      ++e.steps;
      e.time_reached_s = static_cast<double>(e.steps);
      if (effort > bound) {
        e.finish(Outcome::stopped_at_bound, effort);
        e.reason = "effort exceeded the bound";
        return e;
      }
    }
    e.finish(Outcome::completed, effort);
    return e;
  }
  // Every wrench: +inf unless all can be allocated (the conjunction), else the sum of their
  // static ‖u‖, which is the effort evaluate() reports.
  double surrogate(const Config& k) override { return static_cost(s_, *alloc_, k, canonical_, 1.0, static_); }
  std::vector<StaticShortfall> static_shortfalls() const override {
    return modopt::static_shortfalls(
        s_, wrench_set_demand(ws_), DemandKind::wrench_set, nullptr,
        allocator_ == allocation::Backend::ipopt_cone ? Bounds::plant : Bounds::allocation_box);
  }

 private:
  const Structure& s_;
  std::vector<Vector6> ws_;         // file order (the signature)
  std::vector<std::size_t> order_;  // canonical position -> file row
  std::vector<Vector6> canonical_;  // ws_ in canonical order
  allocation::Backend allocator_;
  std::string name_;
  allocation::Options options_;
  std::unique_ptr<allocation::Allocator> alloc_;
  Matrix6X a_;
  allocation::Result r_;
  StaticCostBuffers static_;
};

}  // namespace

std::unique_ptr<Evaluator> make_simulate_evaluator(const Structure& s, const Trajectory& t,
                                                   const simulation::Options& o) {
  simulation::require_task_spans_a_control_period(t, o);
  return std::make_unique<SimulateEvaluator>(s, t, o);
}

std::unique_ptr<Evaluator> make_wrench_set_evaluator(const Structure& s, std::vector<Vector6> ws,
                                                     allocation::Backend allocator, std::string name,
                                                     const allocation::Options& options) {
  return std::make_unique<WrenchSetEvaluator>(s, std::move(ws), allocator, std::move(name), options);
}

// The format is wrench_set_from_csv's (wrench_text.hpp).
std::vector<Vector6> load_wrench_set(const std::string& path) {
  return wrench_set_from_csv(read_text_file(path, "wrench file"), path);
}

}  // namespace modopt::search
