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
#include <stdexcept>
#include <vector>

namespace modopt::integrators {
namespace {

class CvodeIntegrator final : public Integrator {
 public:
  CvodeIntegrator(OdeSystem& system, const Options& options) : sys_(system) {
    n_ = system.size();
    nq_ = system.quadrature_size();
    system.jacobian_pattern(colptr_, rowind_);
    jac_values_.resize(rowind_.size());
    sparse_ = options.linear_solver == LinearSolver::klu ||
              (options.linear_solver == LinearSolver::automatic && n_ >= options.klu_from_states);
    check(SUNContext_Create(nullptr, &ctx_), "SUNContext_Create");
    y_ = N_VNew_Serial(n_, ctx_);
    q_ = N_VNew_Serial(std::max(nq_, 1), ctx_);
    N_VConst(0.0, y_);
    N_VConst(0.0, q_);
    mem_ = CVodeCreate(options.method == Method::adams ? CV_ADAMS : CV_BDF, ctx_);
    if (!mem_) throw std::runtime_error("CVodeCreate failed");
    check(CVodeSetErrHandlerFn(mem_, &CvodeIntegrator::on_error, this), "CVodeSetErrHandlerFn");
    check(CVodeInit(mem_, &CvodeIntegrator::f, 0.0, y_), "CVodeInit");
    check(CVodeSetUserData(mem_, this), "CVodeSetUserData");
    check(CVodeSStolerances(mem_, options.rel_tol, options.abs_tol), "CVodeSStolerances");
    check(CVodeSetMaxNumSteps(mem_, options.max_steps), "CVodeSetMaxNumSteps");
    if (options.method == Method::adams && options.adams_fixed_point) {
      // Non-stiff plant: Adams with functional iteration needs no Jacobian or factorisation.
      nls_ = SUNNonlinSol_FixedPoint(y_, 0, ctx_);
      check(CVodeSetNonlinearSolver(mem_, nls_), "CVodeSetNonlinearSolver");
    } else if (sparse_) {
      a_ = SUNSparseMatrix(n_, n_, static_cast<sunindextype>(rowind_.size()), CSC_MAT, ctx_);
      ls_ = SUNLinSol_KLU(y_, a_, ctx_);
    } else {
      a_ = SUNDenseMatrix(n_, n_, ctx_);
      ls_ = SUNLinSol_Dense(y_, a_, ctx_);
    }
    if (!nls_) {
      if (!a_ || !ls_) throw std::runtime_error("CVODE linear solver creation failed");
      check(CVodeSetLinearSolver(mem_, ls_, a_), "CVodeSetLinearSolver");
      check(CVodeSetJacFn(mem_, &CvodeIntegrator::jac), "CVodeSetJacFn");
    }
    if (options.initial_step_s > 0) check(CVodeSetInitStep(mem_, options.initial_step_s), "CVodeSetInitStep");
    if (nq_ > 0) check(CVodeQuadInit(mem_, &CvodeIntegrator::fq, q_), "CVodeQuadInit");
  }

  ~CvodeIntegrator() override {
    CVodeFree(&mem_);
    if (ls_) SUNLinSolFree(ls_);
    if (nls_) SUNNonlinSolFree(nls_);
    if (a_) SUNMatDestroy(a_);
    N_VDestroy(y_);
    N_VDestroy(q_);
    SUNContext_Free(&ctx_);
  }

  void reset(double t0, const double* y0, const double* q0) override {
    // CVodeReInit zeroes CVODE's counters; keep the totals across control updates.
    total_ += current_stats();
    std::copy(y0, y0 + n_, N_VGetArrayPointer(y_));
    std::copy(q0, q0 + nq_, N_VGetArrayPointer(q_));
    check(CVodeReInit(mem_, t0, y_), "CVodeReInit");
    if (nq_ > 0) check(CVodeQuadReInit(mem_, q_), "CVodeQuadReInit");
  }

  bool advance(double t_out, double* y, double* q) override {
    message_.clear();
    check(CVodeSetStopTime(mem_, t_out), "CVodeSetStopTime");
    double t = 0;
    const int flag = CVode(mem_, t_out, y_, &t, CV_NORMAL);
    if (flag < 0) {
      if (message_.empty()) message_ = std::string("CVODE: ") + CVodeGetReturnFlagName(flag);
      return false;
    }
    std::copy(N_VGetArrayPointer(y_), N_VGetArrayPointer(y_) + n_, y);
    if (nq_ > 0) {
      check(CVodeGetQuad(mem_, &t, q_), "CVodeGetQuad");
      std::copy(N_VGetArrayPointer(q_), N_VGetArrayPointer(q_) + nq_, q);
    }
    return true;
  }

  const std::string& message() const override { return message_; }

  Stats stats() const override {
    Stats s = current_stats();
    return s += total_;
  }

 private:
  Stats current_stats() const {
    Stats s;
    long v = 0;
    CVodeGetNumSteps(mem_, &v), s.steps = v;
    CVodeGetNumRhsEvals(mem_, &v), s.rhs_evals = v;
    CVodeGetNumJacEvals(mem_, &v), s.jacobian_evals = v;
    CVodeGetNumErrTestFails(mem_, &v), s.error_test_failures = v;
    CVodeGetNumNonlinSolvConvFails(mem_, &v), s.convergence_failures = v;
    return s;
  }

  static void check(int flag, const char* what) {
    if (flag < 0) throw std::runtime_error(std::string("CVODE: ") + what + " failed (" + std::to_string(flag) + ")");
  }
  static int f(sunrealtype t, N_Vector y, N_Vector ydot, void* self) {
    static_cast<CvodeIntegrator*>(self)->sys_.rhs(t, N_VGetArrayPointer(y), N_VGetArrayPointer(ydot));
    return 0;
  }
  static int fq(sunrealtype t, N_Vector y, N_Vector qdot, void* self) {
    static_cast<CvodeIntegrator*>(self)->sys_.quadratures(t, N_VGetArrayPointer(y), N_VGetArrayPointer(qdot));
    return 0;
  }
  static int jac(sunrealtype t, N_Vector y, N_Vector, SUNMatrix j, void* self_ptr, N_Vector, N_Vector, N_Vector) {
    auto* self = static_cast<CvodeIntegrator*>(self_ptr);
    self->sys_.jacobian_values(t, N_VGetArrayPointer(y), self->jac_values_.data());
    if (self->sparse_) {
      sunindextype* cp = SUNSparseMatrix_IndexPointers(j);
      sunindextype* ri = SUNSparseMatrix_IndexValues(j);
      sunrealtype* data = SUNSparseMatrix_Data(j);
      std::copy(self->colptr_.begin(), self->colptr_.end(), cp);
      std::copy(self->rowind_.begin(), self->rowind_.end(), ri);
      std::copy(self->jac_values_.begin(), self->jac_values_.end(), data);
    } else {
      SUNMatZero(j);
      for (int c = 0; c < self->n_; ++c) {
        sunrealtype* col = SUNDenseMatrix_Column(j, c);
        for (int k = self->colptr_[c]; k < self->colptr_[c + 1]; ++k) col[self->rowind_[k]] = self->jac_values_[k];
      }
    }
    return 0;
  }
  static void on_error(int code, const char* module, const char* function, char* msg, void* self) {
    if (code >= 0) return;  // warnings are not failures
    static_cast<CvodeIntegrator*>(self)->message_ =
        std::string(module) + " " + function + ": " + msg;
  }

  OdeSystem& sys_;
  int n_ = 0, nq_ = 0;
  bool sparse_ = false;
  std::vector<int> colptr_, rowind_;
  std::vector<double> jac_values_;
  SUNContext ctx_ = nullptr;
  N_Vector y_ = nullptr, q_ = nullptr;
  void* mem_ = nullptr;
  SUNMatrix a_ = nullptr;
  SUNLinearSolver ls_ = nullptr;
  SUNNonlinearSolver nls_ = nullptr;
  std::string message_;
  Stats total_;
};

}  // namespace

std::unique_ptr<Integrator> make_cvode_integrator(OdeSystem& system, const Options& options) {
  return std::make_unique<CvodeIntegrator>(system, options);
}

}  // namespace modopt::integrators
