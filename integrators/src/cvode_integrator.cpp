#include "cvode_integrator.hpp"

#include <cvodes/cvodes.h>  // CVODES: CVODE plus quadratures
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunlinsol/sunlinsol_klu.h>
#include <sunmatrix/sunmatrix_dense.h>
#include <sunmatrix/sunmatrix_sparse.h>
#include <sunnonlinsol/sunnonlinsol_fixedpoint.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <memory>
#include <stdexcept>
#include <type_traits>
#include <vector>

namespace modopt::integrators {
namespace {

// Owning handles: a constructor that throws midway frees what it had built.
struct FreeContext {
  void operator()(SUNContext c) const { SUNContext_Free(&c); }
};
struct FreeVector {
  void operator()(N_Vector v) const { N_VDestroy(v); }
};
struct FreeMatrix {
  void operator()(SUNMatrix a) const { SUNMatDestroy(a); }
};
struct FreeLinearSolver {
  void operator()(SUNLinearSolver s) const { SUNLinSolFree(s); }
};
struct FreeNonlinearSolver {
  void operator()(SUNNonlinearSolver s) const { SUNNonlinSolFree(s); }
};
struct FreeCvode {
  void operator()(void* mem) const { CVodeFree(&mem); }
};
template <class T, class Free>
using Handle = std::unique_ptr<std::remove_pointer_t<T>, Free>;

// SUNDIALS allocates the names of its return flags; the caller frees them.
std::string owned_name(char* name) {
  std::string text = name ? name : "an unknown flag";
  std::free(name);
  return text;
}
std::string flag_name(int flag) { return owned_name(CVodeGetReturnFlagName(flag)); }
std::string linear_flag_name(int flag) { return owned_name(CVodeGetLinReturnFlagName(flag)); }

// SUNDIALS constructors report failure by returning null.
template <class T>
T created(T object, const char* what) {
  if (!object) throw std::runtime_error(std::string("cvode: ") + what + " returned null");
  return object;
}

bool all_finite(N_Vector v, int size) {
  const double* x = N_VGetArrayPointer(v);
  return std::all_of(x, x + size, [](double value) { return std::isfinite(value); });
}

class CvodeIntegrator final : public Integrator {
 public:
  CvodeIntegrator(OdeSystem& system, const Options& options) : sys_(system) {
    n_ = system.size();
    nq_ = system.quadrature_size();
    system.jacobian_pattern(colptr_, rowind_);
    jac_values_.resize(rowind_.size());
    sparse_ = options.linear_solver == LinearSolver::klu ||
              (options.linear_solver == LinearSolver::automatic && n_ >= options.klu_from_states);
    SUNContext ctx = nullptr;
    if (SUNContext_Create(nullptr, &ctx) != 0) throw std::runtime_error("cvode: SUNContext_Create failed");
    ctx_.reset(created(ctx, "SUNContext_Create"));
    y_.reset(created(N_VNew_Serial(n_, ctx), "N_VNew_Serial"));
    q_.reset(created(N_VNew_Serial(std::max(nq_, 1), ctx), "N_VNew_Serial"));
    N_VConst(0.0, y_.get());
    N_VConst(0.0, q_.get());
    mem_.reset(created(CVodeCreate(options.method == Method::adams ? CV_ADAMS : CV_BDF, ctx), "CVodeCreate"));
    void* mem = mem_.get();
    check(CVodeSetErrHandlerFn(mem, &CvodeIntegrator::on_error, this), "CVodeSetErrHandlerFn");
    check(CVodeInit(mem, &CvodeIntegrator::f, 0.0, y_.get()), "CVodeInit");
    check(CVodeSetUserData(mem, this), "CVodeSetUserData");
    check(CVodeSStolerances(mem, options.rel_tol, options.abs_tol), "CVodeSStolerances");
    check(CVodeSetMaxNumSteps(mem, options.max_steps), "CVodeSetMaxNumSteps");
    if (options.method == Method::adams && options.adams_fixed_point) {
      // Non-stiff plant: Adams with functional iteration needs no Jacobian or factorisation.
      nls_.reset(created(SUNNonlinSol_FixedPoint(y_.get(), 0, ctx), "SUNNonlinSol_FixedPoint"));
      check(CVodeSetNonlinearSolver(mem, nls_.get()), "CVodeSetNonlinearSolver");
    } else {
      if (sparse_) {
        a_.reset(created(SUNSparseMatrix(n_, n_, static_cast<sunindextype>(rowind_.size()), CSC_MAT, ctx),
                         "SUNSparseMatrix"));
        ls_.reset(created(SUNLinSol_KLU(y_.get(), a_.get(), ctx), "SUNLinSol_KLU"));
      } else {
        a_.reset(created(SUNDenseMatrix(n_, n_, ctx), "SUNDenseMatrix"));
        ls_.reset(created(SUNLinSol_Dense(y_.get(), a_.get(), ctx), "SUNLinSol_Dense"));
      }
      check_linear(CVodeSetLinearSolver(mem, ls_.get(), a_.get()), "CVodeSetLinearSolver");
      check_linear(CVodeSetJacFn(mem, &CvodeIntegrator::jac), "CVodeSetJacFn");
    }
    if (options.initial_step_s) check(CVodeSetInitStep(mem, *options.initial_step_s), "CVodeSetInitStep");
    if (nq_ > 0) check(CVodeQuadInit(mem, &CvodeIntegrator::fq, q_.get()), "CVodeQuadInit");
  }

  void reset(double t0, const double* y0, const double* q0) override {
    // CVodeReInit zeroes CVODE's counters; keep the totals across control updates.
    total_ += current_stats();
    std::copy(y0, y0 + n_, N_VGetArrayPointer(y_.get()));
    std::copy(q0, q0 + nq_, N_VGetArrayPointer(q_.get()));
    reset_failure_.clear();
    error_text_.clear();
    callback_failure_.clear();
    const int flag = CVodeReInit(mem_.get(), t0, y_.get());
    if (flag < 0) reset_failure_ = failure("CVodeReInit", flag);
    const int quad_flag = nq_ > 0 && flag >= 0 ? CVodeQuadReInit(mem_.get(), q_.get()) : CV_SUCCESS;
    if (quad_flag < 0) reset_failure_ = failure("CVodeQuadReInit", quad_flag);
  }

  Outcome advance(double t_out, double* y, double* q) override {
    if (!reset_failure_.empty()) return fail(reset_failure_);
    error_text_.clear();
    callback_failure_.clear();
    void* mem = mem_.get();
    int flag = CVodeSetStopTime(mem, t_out);
    if (flag < 0) return fail(failure("CVodeSetStopTime", flag));
    double t = 0;
    flag = CVode(mem, t_out, y_.get(), &t, CV_NORMAL);
    if (flag < 0) return fail(failure("CVode", flag));
    if (nq_ > 0) {
      flag = CVodeGetQuad(mem, &t, q_.get());
      if (flag < 0) return fail(failure("CVodeGetQuad", flag));
    }
    std::copy(N_VGetArrayPointer(y_.get()), N_VGetArrayPointer(y_.get()) + n_, y);
    std::copy(N_VGetArrayPointer(q_.get()), N_VGetArrayPointer(q_.get()) + nq_, q);
    message_.clear();
    return Outcome::completed;
  }

  const std::string& message() const override { return message_; }

  Stats stats() const override {
    Stats s = current_stats();
    return s += total_;
  }

 private:
  // The counters cannot fail once the solver is built (they need only its memory and, for the
  // Jacobian count, a linear solver): a failure is a broken invariant.
  long counter(int (*get)(void*, long*), const char* what) const {
    long value = 0;
    const int flag = get(mem_.get(), &value);
    if (flag < 0) throw std::logic_error(std::string("cvode: ") + what + " returned " + flag_name(flag));
    return value;
  }
  Stats current_stats() const {
    Stats s;
    s.steps = counter(CVodeGetNumSteps, "CVodeGetNumSteps");
    s.rhs_evals = counter(CVodeGetNumRhsEvals, "CVodeGetNumRhsEvals");
    if (ls_) s.jacobian_evals = counter(CVodeGetNumJacEvals, "CVodeGetNumJacEvals");
    s.error_test_failures = counter(CVodeGetNumErrTestFails, "CVodeGetNumErrTestFails");
    s.convergence_failures = counter(CVodeGetNumNonlinSolvConvFails, "CVodeGetNumNonlinSolvConvFails");
    return s;
  }

  // "CVode returned CV_TOO_MUCH_WORK (CVODE's own message; the right-hand side's failure)".
  std::string failure(const char* what, int flag) const {
    std::string text = std::string("cvode: ") + what + " returned " + flag_name(flag);
    std::string detail = error_text_;
    if (!callback_failure_.empty()) detail += (detail.empty() ? "" : "; ") + callback_failure_;
    return detail.empty() ? text : text + " (" + detail + ")";
  }
  Outcome fail(std::string message) {
    message_ = std::move(message);
    return Outcome::integrator_failure;
  }
  void check(int flag, const char* what) const {
    if (flag < 0) throw std::runtime_error(failure(what, flag));
  }
  void check_linear(int flag, const char* what) const {
    if (flag < 0) throw std::runtime_error(std::string("cvode: ") + what + " returned " + linear_flag_name(flag));
  }

  // Callbacks: 0 on success; 1, recoverable, for a non-finite result (CVODE retries with a
  // smaller step and fails if that keeps happening); -1, unrecoverable, for an exception,
  // which must not cross SUNDIALS' C frames.
  template <class Evaluate>
  int evaluate(const char* what, double t, Evaluate&& run) {
    try {
      if (run()) return 0;
      callback_failure_ = std::string(what) + " non-finite at t = " + std::to_string(t) + " s";
      return 1;
    } catch (const std::exception& e) {
      callback_failure_ = std::string(what) + " threw at t = " + std::to_string(t) + " s: " + e.what();
      return -1;
    }
  }
  static int f(sunrealtype t, N_Vector y, N_Vector ydot, void* self_ptr) {
    auto* self = static_cast<CvodeIntegrator*>(self_ptr);
    return self->evaluate("right-hand side", t, [&] {
      self->sys_.rhs(t, N_VGetArrayPointer(y), N_VGetArrayPointer(ydot));
      return all_finite(ydot, self->n_);
    });
  }
  static int fq(sunrealtype t, N_Vector y, N_Vector qdot, void* self_ptr) {
    auto* self = static_cast<CvodeIntegrator*>(self_ptr);
    return self->evaluate("quadrature right-hand side", t, [&] {
      self->sys_.quadratures(t, N_VGetArrayPointer(y), N_VGetArrayPointer(qdot));
      return all_finite(qdot, self->nq_);
    });
  }
  static int jac(sunrealtype t, N_Vector y, N_Vector, SUNMatrix j, void* self_ptr, N_Vector, N_Vector, N_Vector) {
    auto* self = static_cast<CvodeIntegrator*>(self_ptr);
    return self->evaluate("Jacobian", t, [&] {
      std::vector<double>& values = self->jac_values_;
      self->sys_.jacobian_values(t, N_VGetArrayPointer(y), values.data());
      if (!std::all_of(values.begin(), values.end(), [](double v) { return std::isfinite(v); })) return false;
      self->fill(values, j);
      return true;
    });
  }
  void fill(const std::vector<double>& values, SUNMatrix j) const {
    if (sparse_) {
      std::copy(colptr_.begin(), colptr_.end(), SUNSparseMatrix_IndexPointers(j));
      std::copy(rowind_.begin(), rowind_.end(), SUNSparseMatrix_IndexValues(j));
      std::copy(values.begin(), values.end(), SUNSparseMatrix_Data(j));
      return;
    }
    SUNMatZero(j);  // cannot fail on a dense matrix
    for (int c = 0; c < n_; ++c) {
      sunrealtype* col = SUNDenseMatrix_Column(j, c);
      for (int k = colptr_[c]; k < colptr_[c + 1]; ++k) col[rowind_[k]] = values[k];
    }
  }
  // CVODE reports its errors here instead of printing them.
  static void on_error(int code, const char*, const char*, char* msg, void* self) {
    if (code >= 0) return;  // warnings are not failures
    static_cast<CvodeIntegrator*>(self)->error_text_ = msg;
  }

  OdeSystem& sys_;
  int n_ = 0, nq_ = 0;
  bool sparse_ = false;
  std::vector<int> colptr_, rowind_;
  std::vector<double> jac_values_;
  // Destroyed in reverse order of declaration, as the SUNDIALS examples free them: CVODE's
  // memory first, the context last.
  Handle<SUNContext, FreeContext> ctx_;
  Handle<N_Vector, FreeVector> y_, q_;
  Handle<SUNMatrix, FreeMatrix> a_;
  Handle<SUNLinearSolver, FreeLinearSolver> ls_;
  Handle<SUNNonlinearSolver, FreeNonlinearSolver> nls_;
  std::unique_ptr<void, FreeCvode> mem_;
  std::string message_, error_text_, callback_failure_, reset_failure_;
  Stats total_;
};

}  // namespace

std::unique_ptr<Integrator> make_cvode_integrator(OdeSystem& system, const Options& options) {
  return std::make_unique<CvodeIntegrator>(system, options);
}

}  // namespace modopt::integrators
