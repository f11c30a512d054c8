// Ipopt adapter. The TNLP holds the sparse triplets of A(k) (at most 5 nonzeros per module:
// Fy touches 2 rows, Fz 3) and, for the cone variant, 3 inequalities per module. The
// application is created once and reused; the previous solution is the next initial point.
// Debian's Ipopt uses the sequential MUMPS, which keeps global state: two threads inside Ipopt at
// once crash or abort. Every Ipopt call (creation, solve, destruction) holds one process-wide
// lock, so Ipopt backends are safe under any thread count (and serialised).
#include "ipopt_backend.hpp"

#include "active_set.hpp"
#include "modopt/allocation/cone_certificate.hpp"
#include "modopt/allocation/dock_active_set.hpp"
#include "solver_units.hpp"

#include <IpIpoptApplication.hpp>
#include <IpSolveStatistics.hpp>
#include <IpTNLP.hpp>

#include <Eigen/QR>
#include <algorithm>
#include <cmath>
#include <limits>
#include <mutex>
#include <stdexcept>
#include <vector>

namespace modopt::allocation {
namespace {

using Ipopt::Index;
using Ipopt::Number;

std::mutex& ipopt_mutex() {
  static std::mutex m;
  return m;
}

struct Triplet {
  Index row, col;
  Number value;
};

// The rows of A x = W* that Ipopt gets: all six, except with fewer than six forces (one or two
// modules), where Ipopt refuses more equalities than unknowns (Not_Enough_Degrees_Of_Freedom) and
// gets a largest independent subset of the rows instead. The others are combinations of those on
// the range of A, and the residual check on all six rows refuses a W* outside it.
std::vector<Index> equality_rows(const Matrix6X& a) {
  std::vector<Index> rows;
  if (a.cols() >= 6) {
    for (Index r = 0; r < 6; ++r) rows.push_back(r);
    return rows;
  }
  const Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(a.transpose());  // pivots: independent rows of A
  for (Eigen::Index j = 0; j < qr.rank(); ++j) rows.push_back(static_cast<Index>(qr.colsPermutation().indices()[j]));
  std::sort(rows.begin(), rows.end());
  return rows;
}

class QpTnlp final : public Ipopt::TNLP {
 public:
  QpTnlp(const ForceLimits& limits, bool cone, const DockConstraints* docks)
      : limits_(limits), cone_(cone), docks_(docks) {}

  // With docks, after their own set_matrix. The moment rows go to Ipopt divided by the longest
  // moment arm (moment_arm), so that they weigh as the force rows.
  void set_matrix(const Matrix6X& a) {
    n_ = static_cast<Index>(a.cols() / 2);
    wrench_rows_ = equality_rows(a);
    arm_ = moment_arm(a);
    triplets_.clear();
    for (Index c = 0; c < a.cols(); ++c)
      for (Index e = 0; e < equalities(); ++e)
        if (a(wrench_rows_[e], c) != 0.0)
          triplets_.push_back({e, c, a(wrench_rows_[e], c) / row_unit(wrench_rows_[e])});
    dock_triplets_.clear();
    const Index first = equalities() + (cone_ ? 3 * n_ : 0);
    for (Index r = 0; docks_ && r < docks_->rows().rows(); ++r)
      for (Index c = 0; c < a.cols(); ++c)
        if (docks_->rows()(r, c) != 0.0) dock_triplets_.push_back({first + r, c, docks_->rows()(r, c)});
    x0_.assign(2 * n_, 0.0);
    for (Index i = 0; i < n_; ++i) x0_[2 * i + 1] = 0.5 * (limits_.fz_min + limits_.fz_max);
  }
  // Ipopt's tolerances are absolute, the residual limit relative to the wrench: the problem goes
  // to Ipopt in units of scale newtons (forces, wrench, limits divided by it; the QP is
  // homogeneous), so that its tol means the same relative accuracy at every size
  // (solver_units.hpp). At 1e-10 N in newtons it stopped at forces near 0, 1e-10 N off the wrench.
  // The warm start stays in Ipopt's units.
  void set_wrench(const Vector6& w, const Eigen::Vector3d& angular_velocity, double scale) {
    scale_ = scale;
    for (int r = 0; r < 6; ++r) w_[r] = w[r] / scale / row_unit(r);
    x_.clear();
    if (docks_) {
      docks_->bounds(angular_velocity, dock_bounds_);
      dock_bounds_ /= scale;
    }
  }
  // In newtons (the scale undone).
  const std::vector<Number>& solution() const { return x_; }
  Ipopt::SolverReturn solver_status() const { return status_; }

  bool get_nlp_info(Index& n, Index& m, Index& nnz_jac, Index& nnz_h, IndexStyleEnum& style) override {
    n = 2 * n_;
    m = equalities() + (cone_ ? 3 * n_ : 0) + (docks_ ? static_cast<Index>(docks_->rows().rows()) : 0);
    nnz_jac = static_cast<Index>(triplets_.size()) + (cone_ ? 6 * n_ : 0) + static_cast<Index>(dock_triplets_.size());
    nnz_h = 2 * n_;  // diagonal
    style = C_STYLE;
    return true;
  }

  bool get_bounds_info(Index n, Number* xl, Number* xu, Index m, Number* gl, Number* gu) override {
    const double thrust_max = limits_.thrust_max / scale_;
    for (Index i = 0; i < n / 2; ++i) {
      if (cone_) {
        xl[2 * i] = -thrust_max, xu[2 * i] = thrust_max;
        xl[2 * i + 1] = 0.0, xu[2 * i + 1] = thrust_max;
      } else {
        xl[2 * i] = -limits_.fy_max / scale_, xu[2 * i] = limits_.fy_max / scale_;
        xl[2 * i + 1] = limits_.fz_min / scale_, xu[2 * i + 1] = limits_.fz_max / scale_;
      }
    }
    const Index eq = equalities();
    for (Index e = 0; e < eq; ++e) gl[e] = gu[e] = w_[wrench_rows_[e]];
    const Index docks_from = m - static_cast<Index>(dock_bounds_.size() * (docks_ != nullptr));
    for (Index c = eq; c < m; ++c) {
      gl[c] = -1e19;  // Ipopt's -infinity
      gu[c] = c >= docks_from ? dock_bounds_[c - docks_from] : (c - eq) % 3 == 0 ? thrust_max * thrust_max : 0.0;
    }
    return true;
  }

  bool get_starting_point(Index n, bool init_x, Number* x, bool, Number*, Number*, Index, bool, Number*) override {
    if (init_x)
      for (Index i = 0; i < n; ++i) x[i] = x0_[i];
    return true;
  }

  bool eval_f(Index n, const Number* x, bool, Number& f) override {
    f = 0;
    for (Index i = 0; i < n; ++i) f += 0.5 * x[i] * x[i];
    return true;
  }
  bool eval_grad_f(Index n, const Number* x, bool, Number* g) override {
    for (Index i = 0; i < n; ++i) g[i] = x[i];
    return true;
  }
  bool eval_g(Index, const Number* x, bool, Index m, Number* g) override {
    for (Index r = 0; r < m; ++r) g[r] = 0.0;
    for (const auto& t : triplets_) g[t.row] += t.value * x[t.col];
    for (const auto& t : dock_triplets_) g[t.row] += t.value * x[t.col];
    for (Index i = 0; cone_ && i < n_; ++i) {
      const Number fy = x[2 * i], fz = x[2 * i + 1];
      const Index c = equalities() + 3 * i;
      g[c] = fy * fy + fz * fz;                    // ‖F_i‖² ≤ T²
      g[c + 1] = fy - limits_.tan_roll_max * fz;   // Fy ≤ tanφ Fz
      g[c + 2] = -fy - limits_.tan_roll_max * fz;  // −Fy ≤ tanφ Fz
    }
    return true;
  }
  bool eval_jac_g(Index, const Number* x, bool, Index, Index, Index* rows, Index* cols, Number* values) override {
    const Index nt = static_cast<Index>(triplets_.size());
    if (values == nullptr) {
      for (Index k = 0; k < nt; ++k) rows[k] = triplets_[k].row, cols[k] = triplets_[k].col;
      for (Index i = 0, k = nt; cone_ && i < n_; ++i)
        for (Index c = 0; c < 3; ++c)
          for (Index v = 0; v < 2; ++v, ++k) rows[k] = equalities() + 3 * i + c, cols[k] = 2 * i + v;
      for (Index k = 0; k < static_cast<Index>(dock_triplets_.size()); ++k)
        rows[nt + (cone_ ? 6 * n_ : 0) + k] = dock_triplets_[k].row,
                                         cols[nt + (cone_ ? 6 * n_ : 0) + k] = dock_triplets_[k].col;
      return true;
    }
    for (Index k = 0; k < nt; ++k) values[k] = triplets_[k].value;
    for (Index i = 0, k = nt; cone_ && i < n_; ++i) {
      values[k++] = 2 * x[2 * i];
      values[k++] = 2 * x[2 * i + 1];
      values[k++] = 1.0;
      values[k++] = -limits_.tan_roll_max;
      values[k++] = -1.0;
      values[k++] = -limits_.tan_roll_max;
    }
    for (Index k = 0; k < static_cast<Index>(dock_triplets_.size()); ++k)
      values[nt + (cone_ ? 6 * n_ : 0) + k] = dock_triplets_[k].value;
    return true;
  }
  bool eval_h(Index n, const Number*, bool, Number obj_factor, Index, const Number* lambda, bool, Index, Index* rows,
              Index* cols, Number* values) override {
    if (values == nullptr) {
      for (Index i = 0; i < n; ++i) rows[i] = cols[i] = i;
      return true;
    }
    for (Index i = 0; i < n; ++i) values[i] = obj_factor + (cone_ ? 2.0 * lambda[equalities() + 3 * (i / 2)] : 0.0);
    return true;
  }
  void finalize_solution(Ipopt::SolverReturn status, Index n, const Number* x, const Number*, const Number*, Index,
                         const Number*, const Number*, Number, const Ipopt::IpoptData*,
                         Ipopt::IpoptCalculatedQuantities*) override {
    status_ = status;
    if (status == Ipopt::SUCCESS || status == Ipopt::STOP_AT_ACCEPTABLE_POINT) x0_.assign(x, x + n);
    x_.resize(n);
    for (Index i = 0; i < n; ++i) x_[i] = x[i] * scale_;
  }

 private:
  Index equalities() const { return static_cast<Index>(wrench_rows_.size()); }
  double row_unit(Index row) const { return row >= 3 ? arm_ : 1.0; }  // metres per unit of a moment row

  ForceLimits limits_;
  bool cone_;
  const DockConstraints* docks_;  // the allocator's, or none
  Index n_ = 0;
  std::vector<Index> wrench_rows_;  // the rows of A x = W* given to Ipopt (equality_rows)
  std::vector<Triplet> triplets_, dock_triplets_;
  Eigen::VectorXd dock_bounds_;
  Vector6 w_ = Vector6::Zero();  // in Ipopt's units
  double scale_ = 1;             // newtons per unit of Ipopt's problem
  double arm_ = 1;               // moment_arm(A)
  std::vector<Number> x0_, x_;   // the warm start in Ipopt's units; the solution in newtons
  Ipopt::SolverReturn status_ = Ipopt::UNASSIGNED;
};

class IpoptAllocator final : public Allocator {
 public:
  IpoptAllocator(const ForceLimits& limits, const Options& options, bool cone, std::optional<DockConstraints> docks)
      : limits_(limits), options_(options), cone_(cone), docks_(std::move(docks)) {
    // The exact solver of the same box (and docks) certifies infeasibility.
    if (docks_) certifier_ = std::make_unique<DockActiveSetAllocator>(limits, options, *docks_);
    else certifier_ = std::make_unique<ActiveSetAllocator>(limits, options);
    std::lock_guard<std::mutex> lock(ipopt_mutex());
    tnlp_ = new QpTnlp(limits, cone, docks_ ? &*docks_ : nullptr);
    app_ = IpoptApplicationFactory();
    auto& o = *app_->Options();
    o.SetIntegerValue("print_level", options.verbose ? 5 : 0);
    o.SetStringValue("sb", "yes");
    o.SetStringValue("linear_solver", "mumps");  // the only one Debian's Ipopt has
    o.SetNumericValue("tol", options.tolerance);
    o.SetNumericValue("mu_target", options.ipopt_mu_target);
    o.SetNumericValue("bound_relax_factor", 0.0);  // the box exactly, not a relaxed one
    o.SetStringValue("honor_original_bounds", "yes");
    o.SetIntegerValue("max_iter", options.max_iterations);
    o.SetIntegerValue("mumps_mem_percent", 10);  // speed only: 30-40 % less time per solve
    o.SetStringValue("jac_c_constant", "yes");
    o.SetStringValue("jac_d_constant", cone ? "no" : "yes");
    o.SetStringValue("hessian_constant", cone ? "no" : "yes");
    // No mehrotra_algorithm: with it Ipopt 3.11.9 segfaults in the restoration phase that an
    // infeasible wrench triggers.
    if (app_->Initialize() != Ipopt::Solve_Succeeded) throw std::runtime_error("Ipopt failed to initialise");
  }
  ~IpoptAllocator() override {
    std::lock_guard<std::mutex> lock(ipopt_mutex());
    app_ = nullptr;
    tnlp_ = nullptr;
  }
  std::string name() const override { return to_string(cone_ ? Backend::ipopt_cone : Backend::ipopt); }
  bool uses_cone() const override { return cone_; }
  void set_matrix(const Matrix6X& a) override {
    if (a.rows() != 6 || a.cols() % 2 != 0 || a.cols() == 0)
      throw std::invalid_argument("allocation matrix must be 6 x 2n");
    certifier_->set_matrix(a);
    if (docks_) docks_->set_matrix(a);
    a_ = a;
    qp()->set_matrix(a);
  }
  void set_angular_velocity(const Eigen::Vector3d& w) override {
    omega_ = w;
    certifier_->set_angular_velocity(w);
  }
  void solve(const Vector6& w, Result& out) override {
    if (a_.cols() == 0) throw std::logic_error("ipopt allocator: set_matrix() was not called");
    if (!w.allFinite()) throw std::invalid_argument("desired wrench is not finite");
    QpTnlp* qp = this->qp();
    qp->set_wrench(w, omega_, solver_force_unit(limits_, a_, w));
    if (!options_.warm_start) qp->set_matrix(a_);
    Ipopt::ApplicationReturnStatus rs;
    {
      std::lock_guard<std::mutex> lock(ipopt_mutex());
      rs = app_->OptimizeTNLP(tnlp_);
      const auto stats = app_->Statistics();
      out.iterations = Ipopt::IsValid(stats) ? stats->IterationCount() : 0;
    }
    out.message.clear();
    out.dock_utilisation = 0, out.worst_dock = -1;
    const bool have_point = static_cast<Eigen::Index>(qp->solution().size()) == a_.cols();
    if (have_point) {
      out.forces = Eigen::Map<const Eigen::VectorXd>(qp->solution().data(), a_.cols());
      out.objective = 0.5 * out.forces.squaredNorm();
      out.residual = (a_ * out.forces - w).norm();
    } else {
      out.forces.setConstant(a_.cols(), std::numeric_limits<double>::quiet_NaN());
      out.objective = out.residual = std::numeric_limits<double>::infinity();
    }
    if (have_point && (rs == Ipopt::Solve_Succeeded || rs == Ipopt::Solved_To_Acceptable_Level)) {
      const double limit = residual_limit(options_, limits_, a_, w, out.forces);
      const double violation = (a_ * out.forces - w).cwiseAbs().maxCoeff();
      out.status = violation <= limit ? Outcome::completed : Outcome::solver_failure;
      if (out.status != Outcome::completed) {
        out.message = "Ipopt converged to a point whose wrench misses W* by " + format_number(violation) + " (limit " +
                      format_number(limit) + ")";
        certify_infeasible(w, out);
      }
      out.dock_utilisation = docks_ ? docks_->peak_utilisation(out.forces, omega_, &out.worst_dock) : 0.0;
      if (docks_ && out.status == Outcome::completed && out.dock_utilisation > docks_->utilisation_max()) {
        out.status = Outcome::solver_failure;
        out.message = "Ipopt converged to a point whose dock " + std::to_string(out.worst_dock) +
                      " is at utilisation " + format_number(out.dock_utilisation) + " (limit " +
                      format_number(docks_->utilisation_max()) + ")";
      }
    } else if (rs == Ipopt::Maximum_Iterations_Exceeded || rs == Ipopt::Maximum_CpuTime_Exceeded) {
      out.status = Outcome::iteration_limit;
      out.message = "Ipopt: " + describe(rs);
    } else {
      classify_failure(rs, w, out);
    }
  }

 private:
  QpTnlp* qp() const { return static_cast<QpTnlp*>(Ipopt::GetRawPtr(tnlp_)); }

  // Ipopt's infeasibility is local, not a proof. The exact box solver's Farkas direction is one:
  // the cone lies inside the box (|Fy| ≤ T sin φ_max = fy_max, 0 ≤ Fz ≤ T = fz_max), so a wrench
  // the box cannot produce the cone cannot either. Anything else is a solver failure.
  void classify_failure(Ipopt::ApplicationReturnStatus rs, const Vector6& w, Result& out) {
    out.status = Outcome::solver_failure;
    out.message = "Ipopt: " + describe(rs);
    certify_infeasible(w, out);
  }
  // A solver failure in out becomes infeasible when the exact solver proves it, and says so.
  void certify_infeasible(const Vector6& w, Result& out) {
    Result exact;
    certifier_->solve(w, exact);
    if (exact.status == Outcome::infeasible) {
      out.status = Outcome::infeasible;
      out.message += (docks_ ? "; certified by the exact solver's Farkas direction"
                             : "; certified by the box's Farkas direction") +
                     std::string(cone_ ? " (the cone lies in the box)" : "") + ": " + exact.message;
    } else if (exact.status == Outcome::completed && cone_) {
      certify_outside_cone(w, out);
    } else if (exact.status == Outcome::completed) {
      out.message += " (the wrench is reachable: the exact solver found a distribution)";
    }
  }
  // The box can produce the wrench; the polyhedron around the cone and tangent cuts of the
  // thrust circle (cone_certificate.hpp) may not.
  void certify_outside_cone(const Vector6& w, Result& out) const {
    const ConeProof proof = prove_outside_cone(a_, w, limits_, options_.max_iterations);
    const std::string cuts =
        std::to_string(proof.cuts.size()) + (proof.cuts.size() == 1 ? " tangent cut" : " tangent cuts");
    if (proof.result.status == Outcome::infeasible) {
      out.status = Outcome::infeasible;
      out.message +=
          "; certified by the Farkas direction of the polyhedron around the cone (|Fy_i| <= tan(roll "
          "limit) Fz_i, Fz_i <= T, |Fy_i| <= T sin(roll limit)" +
          (proof.cuts.empty() ? std::string() : ", and " + cuts + " of the thrust circle") +
          "): " + proof.result.message;
    } else if (proof.in_cone) {
      out.message += " (the wrench is reachable: the least-norm distribution over the polyhedron around the cone and " +
                     cuts + " of the thrust circle lies in the cone)";
    } else {
      out.message += " (no certificate: the polyhedron around the cone and " + cuts +
                     " of the thrust circle can produce the wrench)";
    }
  }

  static std::string describe(Ipopt::ApplicationReturnStatus rs) {
    switch (rs) {
      case Ipopt::Infeasible_Problem_Detected: return "infeasible problem detected";
      case Ipopt::Restoration_Failed: return "restoration failed (no feasible point found)";
      case Ipopt::Search_Direction_Becomes_Too_Small: return "search direction became too small";
      case Ipopt::Maximum_Iterations_Exceeded: return "maximum iterations exceeded";
      case Ipopt::Maximum_CpuTime_Exceeded: return "maximum CPU time exceeded";
      case Ipopt::Error_In_Step_Computation: return "error in step computation";
      case Ipopt::Not_Enough_Degrees_Of_Freedom: return "not enough degrees of freedom";
      case Ipopt::Invalid_Number_Detected: return "invalid number detected";
      default: return "return status " + std::to_string(static_cast<int>(rs));
    }
  }

  ForceLimits limits_;
  Options options_;
  bool cone_;
  std::optional<DockConstraints> docks_;
  Eigen::Vector3d omega_ = Eigen::Vector3d::Zero();
  std::unique_ptr<Allocator> certifier_;
  Matrix6X a_;
  Ipopt::SmartPtr<Ipopt::TNLP> tnlp_;
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app_;
};

}  // namespace

std::unique_ptr<Allocator> make_ipopt_allocator(const ForceLimits& limits, const Options& options, bool cone,
                                                std::optional<DockConstraints> docks) {
  return std::make_unique<IpoptAllocator>(limits, options, cone, std::move(docks));
}

}  // namespace modopt::allocation
