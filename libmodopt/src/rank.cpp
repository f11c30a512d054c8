#include "modopt/rank.hpp"

#include <Eigen/QR>
#include <Eigen/SVD>
#include <cmath>
#include <iomanip>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace modopt {
namespace {

// Entries below this (after normalising the largest to 1) are read as exact zeros in a diagnosis.
constexpr double kDiagnosisZero = 1e-9;

// Reduced row-echelon form of the rows of basis (d x 6), partial pivoting.
Eigen::MatrixXd rref(Eigen::MatrixXd m) {
  int row = 0;
  for (int col = 0; col < m.cols() && row < m.rows(); ++col) {
    Eigen::Index pivot;
    const double best = m.col(col).segment(row, m.rows() - row).cwiseAbs().maxCoeff(&pivot);
    if (best < kDiagnosisZero) continue;
    m.row(row).swap(m.row(row + pivot));
    m.row(row) /= m(row, col);
    for (int r = 0; r < m.rows(); ++r)
      if (r != row) m.row(r) -= m(r, col) * m.row(row);
    ++row;
  }
  return m.unaryExpr([](double x) { return std::abs(x) < kDiagnosisZero ? 0.0 : x; });
}

std::string join_names(const std::vector<int>& rows) {
  std::string s;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    if (i > 0) s += i + 1 == rows.size() ? " and " : ", ";
    s += wrench_name(rows[i]);
  }
  return s;
}

using Matrix6 = Eigen::Matrix<double, 6, 6>;

struct Svd6 {
  Vector6 singular_values;  // descending; zeros beyond the rank of a 6 x m matrix with m < 6
  Matrix6 v;                // the right singular vectors of A^T (left ones of A); zero unless asked for
};

// The SVD of A^T (m x 6) by a 6x6 Jacobi SVD of fixed size, which allocates nothing. Eigen's
// JacobiSVD of a dynamic non-square matrix is not exception-safe: its QR preconditioner destroys
// its QR and placement-news one of the new size, and when that allocation throws (std::bad_alloc
// in a search thread under ulimit -v) the SVD's destructor destroys that QR again, freeing its
// buffers twice. So the reduction is done here as the preconditioner does it: A^T P = Q R has the
// singular values of R and V = P V_R; fewer than 6 rows are padded with zero rows.
Svd6 svd_of_transpose(const Matrix6X& a, bool compute_v) {
  Matrix6 r = Matrix6::Zero(), p = Matrix6::Identity();
  if (a.cols() > 6) {
    const Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(a.transpose());
    r = qr.matrixQR().topRows<6>().triangularView<Eigen::Upper>();
    p = qr.colsPermutation();
  } else {
    r.topRows(a.cols()) = a.transpose();
  }
  const Eigen::JacobiSVD<Matrix6> svd(r, compute_v ? Eigen::ComputeFullV : 0);
  return {svd.singularValues(), compute_v ? Matrix6(p * svd.matrixV()) : Matrix6::Zero()};
}

}  // namespace

void RankOptions::validate() const {
  if (!std::isfinite(rel_tol) || rel_tol <= 0 || rel_tol >= 1)
    throw std::invalid_argument("rank tolerance must lie in (0, 1), got " + format_number(rel_tol));
}

std::string describe_lost_wrench(const Vector6& v) {
  std::vector<int> nz;
  for (int i = 0; i < 6; ++i)
    if (std::abs(v[i]) > kDiagnosisZero * v.cwiseAbs().maxCoeff()) nz.push_back(i);
  if (nz.size() == 1) return std::string("cannot produce ") + wrench_name(nz[0]);
  // Solve for a moment component when there is one (moments are the "tied" quantity), else the last.
  int lhs = nz.back();
  for (int i : nz)
    if (i >= 3) {
      lhs = i;
      break;
    }
  std::vector<int> rest;
  for (int i : nz)
    if (i != lhs) rest.push_back(i);
  std::ostringstream out;
  out << wrench_name(lhs) << " is tied to " << join_names(rest) << ": " << wrench_name(lhs) << " =";
  bool first = true;
  for (int i : rest) {
    const double c = -v[i] / v[lhs];
    const bool mixed = (lhs >= 3) != (i >= 3);  // moment in terms of force: metres
    out << (first ? " " : (c < 0 ? " - " : " + ")) << std::setprecision(4) << (first ? c : std::abs(c))
        << (mixed ? (lhs >= 3 ? " m·" : " /m·") : "·") << wrench_name(i);
    first = false;
  }
  return out.str();
}

int structure_rank(const Matrix6X& a, double rel_tol) {
  const Vector6 s = svd_of_transpose(a, false).singular_values;
  int rank = 0;
  for (int i = 0; i < s.size(); ++i)
    if (s[i] > rel_tol * s[0]) ++rank;
  return rank;
}

RankReport analyze_rank(const Matrix6X& a, const RankOptions& options) {
  options.validate();
  // Full U of A (6x6) from the SVD of A^T (2n x 6): V of A^T = U of A.
  const Svd6 svd = svd_of_transpose(a, true);
  RankReport r;
  r.tolerance = options.rel_tol;
  r.singular_values = svd.singular_values;
  const double smax = r.singular_values[0];
  for (int i = 0; i < 6; ++i)
    if (r.singular_values[i] > options.rel_tol * smax && smax > 0) ++r.rank;
  r.singular = r.rank < 6;
  r.condition_number = r.singular ? std::numeric_limits<double>::infinity() : smax / r.singular_values[5];
  if (r.rank < 6) {
    const Eigen::MatrixXd null = svd.v.rightCols(6 - r.rank).transpose();
    const Eigen::MatrixXd basis = rref(null);
    for (int i = 0; i < basis.rows(); ++i) {
      Vector6 v = basis.row(i).transpose();
      v /= v.cwiseAbs().maxCoeff();
      r.lost_basis.push_back(v);
      r.lost.push_back(describe_lost_wrench(v));
    }
  }
  return r;
}

RankReport analyze_rank(const Structure& s, const Config& k, const RankOptions& options) {
  return analyze_rank(allocation_matrix(s, k), options);
}

}  // namespace modopt
