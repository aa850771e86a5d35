#include "mlpgr/MlsShapeFunctions.hpp"

#include <Eigen/Cholesky>
#include <cmath>

#include "mlpgr/Kernels.hpp"

namespace mlpgr::method {

namespace {

constexpr int maxTerms = 6;
using MomentMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, maxTerms, maxTerms>;
using BasisVector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, maxTerms, 1>;

int termCount(int order) { return order == 2 ? 6 : 3; }

void basisAt(double qx, double qz, int terms, BasisVector& p) {
  p.resize(terms);
  p(0) = 1.0;
  p(1) = qx;
  p(2) = qz;
  if (terms == 6) {
    p(3) = qx * qx;
    p(4) = qx * qz;
    p(5) = qz * qz;
  }
}

/// dw/ds of the quartic spline.
double quarticSplineSlope(double s) { return s >= 1.0 ? 0.0 : -12.0 * s + 24.0 * s * s - 12.0 * s * s * s; }

void shepard(const Vec2& x, double rw, const std::vector<Vec2>& positions, bool gradients, MlsResult& out) {
  const std::size_t n = out.nodes.size();
  double sum = 0.0, sumX = 0.0, sumZ = 0.0;
  for (std::size_t k = 0; k < n; ++k) {
    sum += out.phi[k];  // phi holds the weights on entry
  }
  if (gradients) {
    out.dphiX.resize(n);
    out.dphiZ.resize(n);
    for (std::size_t k = 0; k < n; ++k) {
      const Vec2 d = x - positions[static_cast<std::size_t>(out.nodes[k])];
      const double dist = d.norm();
      const double slope = dist > 0.0 ? quarticSplineSlope(dist / rw) / (rw * dist) : 0.0;
      out.dphiX[k] = slope * d.x();
      out.dphiZ[k] = slope * d.y();
      sumX += out.dphiX[k];
      sumZ += out.dphiZ[k];
    }
    for (std::size_t k = 0; k < n; ++k) {
      out.dphiX[k] = (out.dphiX[k] * sum - out.phi[k] * sumX) / (sum * sum);
      out.dphiZ[k] = (out.dphiZ[k] * sum - out.phi[k] * sumZ) / (sum * sum);
    }
  }
  for (std::size_t k = 0; k < n; ++k) out.phi[k] /= sum;
  out.order = MlsOrder::Shepard;
}

}  // namespace

void MlsShapeFunctions::evaluate(const Vec2& x, double rw, const std::int32_t* candidatesBegin,
                                 const std::int32_t* candidatesEnd, const std::vector<Vec2>& positions,
                                 bool gradients, MlsResult& out, const std::uint8_t* active) const {
  out.nodes.clear();
  out.local.clear();
  out.phi.clear();
  out.dphiX.clear();
  out.dphiZ.clear();
  out.order = MlsOrder::None;
  const double rw2 = rw * rw;
  for (const std::int32_t* c = candidatesBegin; c != candidatesEnd; ++c) {
    if (active && !active[*c]) continue;
    const Vec2 d = positions[static_cast<std::size_t>(*c)] - x;
    const double d2 = d.squaredNorm();
    if (d2 >= rw2) continue;
    out.nodes.push_back(*c);
    out.local.push_back(static_cast<std::int32_t>(c - candidatesBegin));
    out.phi.push_back(quarticSpline(std::sqrt(d2) / rw));  // weights until the fit replaces them
  }
  if (out.nodes.empty()) return;
  for (int order = static_cast<int>(basis_); order >= 1; --order)
    if (fit(order, x, rw, positions, gradients, out)) return;
  shepard(x, rw, positions, gradients, out);
}

bool MlsShapeFunctions::fit(int order, const Vec2& x, double rw, const std::vector<Vec2>& positions,
                            bool gradients, MlsResult& out) const {
  const int terms = termCount(order);
  const std::size_t n = out.nodes.size();
  if (n < static_cast<std::size_t>(terms)) return false;
  MomentMatrix moment = MomentMatrix::Zero(terms, terms);
  BasisVector p;
  for (std::size_t k = 0; k < n; ++k) {
    const Vec2 q = (positions[static_cast<std::size_t>(out.nodes[k])] - x) / rw;
    basisAt(q.x(), q.y(), terms, p);
    moment.noalias() += out.phi[k] * p * p.transpose();
  }
  Eigen::LDLT<MomentMatrix> ldlt(moment);
  if (ldlt.info() != Eigen::Success) return false;
  // Pivot ratio of the LDL^T factors: a near-singular moment matrix (too few or collinear nodes)
  // has a vanishing pivot. (LDLT::rcond() is not reliable here: it solves with zero pivots skipped.)
  const auto& pivots = ldlt.vectorD();
  if (!(pivots.minCoeff() > rcondLimit_ * pivots.maxCoeff())) return false;
  BasisVector e = BasisVector::Zero(terms);
  e(0) = 1.0;
  const BasisVector c0 = ldlt.solve(e);
  BasisVector c1, c2;
  if (gradients) {
    e.setZero();
    e(1) = 1.0;
    c1 = ldlt.solve(e);
    e.setZero();
    e(2) = 1.0;
    c2 = ldlt.solve(e);
    out.dphiX.resize(n);
    out.dphiZ.resize(n);
  }
  for (std::size_t k = 0; k < n; ++k) {
    const Vec2 q = (positions[static_cast<std::size_t>(out.nodes[k])] - x) / rw;
    basisAt(q.x(), q.y(), terms, p);
    const double w = out.phi[k];
    if (gradients) {
      out.dphiX[k] = w * p.dot(c1) / rw;
      out.dphiZ[k] = w * p.dot(c2) / rw;
    }
    out.phi[k] = w * p.dot(c0);
  }
  out.order = static_cast<MlsOrder>(order);
  return true;
}

}  // namespace mlpgr::method
