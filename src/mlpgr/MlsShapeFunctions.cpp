#include "mlpgr/MlsShapeFunctions.hpp"

#include <Eigen/Cholesky>
#include <algorithm>
#include <array>
#include <cmath>

#include "mlpgr/Kernels.hpp"

namespace mlpgr::method {

namespace {

using Moment6 = Eigen::Matrix<double, 6, 6>;
using Basis6 = Eigen::Matrix<double, 6, 1>;

/// Grows `v` to at least `n` entries (never shrinks: no allocation once the largest size is seen).
template <typename T>
void growTo(std::vector<T>& v, std::size_t n) {
  if (v.size() < n) v.resize(n);
}

void quadraticBasisAt(double qx, double qz, Basis6& p) { p << 1.0, qx, qz, qx * qx, qx * qz, qz * qz; }

/// dw/ds of the quartic spline.
double quarticSplineSlope(double s) { return s >= 1.0 ? 0.0 : -12.0 * s + 24.0 * s * s - 12.0 * s * s * s; }

/// LDL^T of a symmetric 3x3 matrix with diagonal pivoting: the pivot of step k is the largest
/// remaining diagonal entry (ties: the first), as in Eigen's LDLT, so that the pivots D and hence
/// the pivot-ratio test are the same as with Eigen::LDLT.
class Ldlt3 {
 public:
  /// `a` holds the lower triangle a00, a10, a11, a20, a21, a22.
  explicit Ldlt3(const std::array<double, 6>& a) {
    const auto at = [&a](int r, int c) {
      const int hi = std::max(r, c), lo = std::min(r, c);
      return a[static_cast<std::size_t>(hi * (hi + 1) / 2 + lo)];
    };
    std::array<double, 3> diag{a[0], a[2], a[5]};
    for (int k = 0; k < 2; ++k) {  // selection with swaps, as the transpositions of Eigen's LDLT
      int best = k;
      for (int i = k + 1; i < 3; ++i)
        if (std::abs(diag[static_cast<std::size_t>(i)]) > std::abs(diag[static_cast<std::size_t>(best)]))
          best = i;
      std::swap(diag[static_cast<std::size_t>(k)], diag[static_cast<std::size_t>(best)]);
      std::swap(order_[static_cast<std::size_t>(k)], order_[static_cast<std::size_t>(best)]);
    }
    const auto b = [&](int r, int c) {
      return at(order_[static_cast<std::size_t>(r)], order_[static_cast<std::size_t>(c)]);
    };
    d0_ = b(0, 0);
    l10_ = b(1, 0) / d0_;
    l20_ = b(2, 0) / d0_;
    const double t0 = d0_ * l10_;
    d1_ = b(1, 1) - l10_ * t0;
    l21_ = (b(2, 1) - l20_ * t0) / d1_;
    const double u0 = d0_ * l20_, u1 = d1_ * l21_;
    d2_ = b(2, 2) - (l20_ * u0 + l21_ * u1);
  }

  /// Smallest pivot above `ratio` times the largest (false on zero, negative or NaN pivots).
  bool wellConditioned(double ratio) const {
    const double limit = ratio * std::max({d0_, d1_, d2_});
    return d0_ > limit && d1_ > limit && d2_ > limit;
  }

  /// Column `r` of the inverse: the solution of M c = e_r.
  std::array<double, 3> inverseColumn(int r) const {
    std::array<double, 3> y{};
    for (std::size_t a = 0; a < 3; ++a) y[a] = order_[a] == r ? 1.0 : 0.0;
    y[1] -= l10_ * y[0];
    y[2] -= l20_ * y[0] + l21_ * y[1];
    y[0] /= d0_;
    y[1] /= d1_;
    y[2] /= d2_;
    y[1] -= l21_ * y[2];
    y[0] -= l10_ * y[1] + l20_ * y[2];
    std::array<double, 3> c{};
    for (std::size_t a = 0; a < 3; ++a) c[static_cast<std::size_t>(order_[a])] = y[a];
    return c;
  }

 private:
  std::array<int, 3> order_{0, 1, 2};
  double d0_ = 0.0, d1_ = 0.0, d2_ = 0.0, l10_ = 0.0, l20_ = 0.0, l21_ = 0.0;
};

void shepard(double rw, bool gradients, MlsResult& out) {
  const std::size_t n = out.nodes.size();
  double sum = 0.0, sumX = 0.0, sumZ = 0.0;
  for (std::size_t k = 0; k < n; ++k) sum += out.weight[k];
  if (gradients) {
    out.dphiX.resize(n);
    out.dphiZ.resize(n);
    for (std::size_t k = 0; k < n; ++k) {
      // d w(|x - x_j| / rw) / dx = w'(s) (x - x_j) / (rw |x - x_j|), x - x_j = -rw q.
      const double s = out.s[k];
      const double slope = s > 0.0 ? -quarticSplineSlope(s) / (rw * s) : 0.0;
      out.dphiX[k] = slope * out.qx[k];
      out.dphiZ[k] = slope * out.qz[k];
      sumX += out.dphiX[k];
      sumZ += out.dphiZ[k];
    }
    for (std::size_t k = 0; k < n; ++k) {
      out.dphiX[k] = (out.dphiX[k] * sum - out.weight[k] * sumX) / (sum * sum);
      out.dphiZ[k] = (out.dphiZ[k] * sum - out.weight[k] * sumZ) / (sum * sum);
    }
  }
  for (std::size_t k = 0; k < n; ++k) out.phi[k] = out.weight[k] / sum;
  out.order = MlsOrder::Shepard;
}

}  // namespace

void MlsShapeFunctions::gather(const Vec2& centre, const std::int32_t* candidatesBegin,
                               const std::int32_t* candidatesEnd, const std::vector<Vec2>& positions,
                               MlsCandidates& out, const std::uint8_t* active) {
  const auto capacity = static_cast<std::size_t>(candidatesEnd - candidatesBegin);
  growTo(out.offsetX, capacity);
  growTo(out.offsetZ, capacity);
  growTo(out.nodes, capacity);
  growTo(out.local, capacity);
  out.centre = centre;
  std::size_t m = 0;
  for (const std::int32_t* c = candidatesBegin; c != candidatesEnd; ++c) {
    if (active && !active[*c]) continue;
    const Vec2& r = positions[static_cast<std::size_t>(*c)];
    out.offsetX[m] = r.x() - centre.x();
    out.offsetZ[m] = r.y() - centre.y();
    out.nodes[m] = *c;
    out.local[m] = static_cast<std::int32_t>(c - candidatesBegin);
    ++m;
  }
  out.count = m;
}

void MlsShapeFunctions::evaluate(const Vec2& x, double rw, const std::int32_t* candidatesBegin,
                                 const std::int32_t* candidatesEnd, const std::vector<Vec2>& positions,
                                 bool gradients, MlsResult& out, const std::uint8_t* active) const {
  gather(x, candidatesBegin, candidatesEnd, positions, out.gathered, active);
  evaluate(out.gathered, Vec2::Zero(), rw, gradients, out);
}

void MlsShapeFunctions::evaluate(const MlsCandidates& candidates, const Vec2& offset, double rw,
                                 bool gradients, MlsResult& out) const {
  const std::size_t m = candidates.count;
  growTo(out.inSupport, m);
  growTo(out.qx, m);
  growTo(out.qz, m);
  growTo(out.s, m);
  growTo(out.weight, m);
  const double invRw = 1.0 / rw;
  std::size_t n = 0;
  for (std::size_t j = 0; j < m; ++j) {
    const double qx = (candidates.offsetX[j] - offset.x()) * invRw;
    const double qz = (candidates.offsetZ[j] - offset.y()) * invRw;
    const double s2 = qx * qx + qz * qz;
    if (s2 >= 1.0) continue;
    const double s = std::sqrt(s2);
    out.inSupport[n] = static_cast<std::int32_t>(j);
    out.qx[n] = qx;
    out.qz[n] = qz;
    out.s[n] = s;
    out.weight[n] = quarticSpline(s);
    ++n;
  }
  out.nodes.resize(n);
  out.local.resize(n);
  out.phi.resize(n);
  out.dphiX.clear();
  out.dphiZ.clear();
  for (std::size_t k = 0; k < n; ++k) {
    const auto j = static_cast<std::size_t>(out.inSupport[k]);
    out.nodes[k] = candidates.nodes[j];
    out.local[k] = candidates.local[j];
  }
  out.order = MlsOrder::None;
  if (n == 0) return;
  if (basis_ == MlsBasis::Quadratic && fitQuadratic(rw, gradients, out)) return;
  if (fitLinear(rw, gradients, out)) return;
  shepard(rw, gradients, out);
}

bool MlsShapeFunctions::fitLinear(double rw, bool gradients, MlsResult& out) const {
  const std::size_t n = out.nodes.size();
  if (n < 3) return false;
  // Lower triangle of sum_j w_j p_j p_j^T, p = [1, qx, qz].
  std::array<double, 6> moment{};
  for (std::size_t k = 0; k < n; ++k) {
    const double w = out.weight[k], qx = out.qx[k], qz = out.qz[k];
    const double wx = w * qx, wz = w * qz;
    moment[0] += w;
    moment[1] += wx;
    moment[2] += wx * qx;
    moment[3] += wz;
    moment[4] += wz * qx;
    moment[5] += wz * qz;
  }
  const Ldlt3 ldlt(moment);
  // Pivot ratio of the LDL^T factors: a near-singular moment matrix (too few or collinear nodes)
  // has a vanishing pivot.
  if (!ldlt.wellConditioned(rcondLimit_)) return false;
  const std::array<double, 3> c0 = ldlt.inverseColumn(0);
  for (std::size_t k = 0; k < n; ++k)
    out.phi[k] = out.weight[k] * (c0[0] + out.qx[k] * c0[1] + out.qz[k] * c0[2]);
  if (gradients) {
    const std::array<double, 3> c1 = ldlt.inverseColumn(1), c2 = ldlt.inverseColumn(2);
    out.dphiX.resize(n);
    out.dphiZ.resize(n);
    for (std::size_t k = 0; k < n; ++k) {
      const double w = out.weight[k], qx = out.qx[k], qz = out.qz[k];
      out.dphiX[k] = w * (c1[0] + qx * c1[1] + qz * c1[2]) / rw;
      out.dphiZ[k] = w * (c2[0] + qx * c2[1] + qz * c2[2]) / rw;
    }
  }
  out.order = MlsOrder::Linear;
  return true;
}

namespace {

/// Lane p of the P-point fits: the scaled offsets, weights and the 6 moment sums of every candidate
/// (the same operations as evaluate() and fitLinear(), weight 0 outside the support).
inline __attribute__((always_inline)) void accumulateCircleMoments(const MlsCandidates& candidates, double rw,
                                                                    MlsPointFits& out) {
  const std::size_t P = out.points;
  const double invRw = 1.0 / rw;
  const double* const offX = out.offsetX.data();
  const double* const offZ = out.offsetZ.data();
  double* const inSupport = out.inSupport.data();
  double* const m0 = out.moment.data();
  double* const m1 = m0 + P;
  double* const m2 = m1 + P;
  double* const m3 = m2 + P;
  double* const m4 = m3 + P;
  double* const m5 = m4 + P;
  for (std::size_t j = 0; j < out.count; ++j) {
    const double ox = candidates.offsetX[j], oz = candidates.offsetZ[j];
    double* const qxj = out.qx.data() + j * P;
    double* const qzj = out.qz.data() + j * P;
    double* const wj = out.weight.data() + j * P;
#pragma omp simd
    for (std::size_t p = 0; p < P; ++p) {
      const double qx = (ox - offX[p]) * invRw;
      const double qz = (oz - offZ[p]) * invRw;
      const double s2 = qx * qx + qz * qz;
      const double polynomial = quarticSplinePolynomial(std::sqrt(s2));  // computed everywhere, kept inside
      const double w = s2 < 1.0 ? polynomial : 0.0;
      qxj[p] = qx;
      qzj[p] = qz;
      wj[p] = w;
      inSupport[p] += s2 < 1.0 ? 1.0 : 0.0;
      const double wx = w * qx, wz = w * qz;
      m0[p] += w;
      m1[p] += wx;
      m2[p] += wx * qx;
      m3[p] += wz;
      m4[p] += wz * qx;
      m5[p] += wz * qz;
    }
  }
}

/// Lane p's first column of the inverse moment matrix (c0, c1, c2), by the operations of Ldlt3 and
/// its inverseColumn(0) in every lane: true when every lane's fit is the linear one (at least 3
/// candidates in support, pivots well conditioned). Ldlt3's first pivot is the weight sum m0, as
/// sum w qx^2 and sum w qz^2 lie below it (|q| < 1 in the support); its second step swaps qx and qz
/// where sum w qz^2 is the larger. A lane whose first pivot would be another entry refuses (it takes
/// evaluate()'s path), so the results stay those of fitLinear() bit for bit.
inline __attribute__((always_inline)) bool invertCircleMoments(double conditionLimit, MlsPointFits& out) {
  const std::size_t P = out.points;
  const double* const m = out.moment.data();
  const double* const inSupport = out.inSupport.data();
  double* const c0 = out.c0.data();
  double* const c1 = out.c1.data();
  double* const c2 = out.c2.data();
  double refused = 0.0;  // a count, in the lanes' type
#pragma omp simd reduction(+ : refused)
  for (std::size_t p = 0; p < P; ++p) {
    const double a00 = m[p], a10 = m[P + p], a11 = m[2 * P + p], a20 = m[3 * P + p], a21 = m[4 * P + p],
                 a22 = m[5 * P + p];
    // Ldlt3's pivot choice: no swap in its first step, a swap of qx and qz in its second where
    // sum w qz^2 is the larger.
    const double firstPivotElsewhere =
        std::abs(a11) > std::abs(a00) || std::abs(a22) > std::abs(a00) ? 1.0 : 0.0;
    const bool swap = std::abs(a22) > std::abs(a11);
    const double b10 = swap ? a20 : a10, b20 = swap ? a10 : a20;
    const double b11 = swap ? a22 : a11, b22 = swap ? a11 : a22;
    const double d0 = a00;
    const double l10 = b10 / d0, l20 = b20 / d0;
    const double t0 = d0 * l10;
    const double d1 = b11 - l10 * t0;
    const double l21 = (a21 - l20 * t0) / d1;
    const double u0 = d0 * l20, u1 = d1 * l21;
    const double d2 = b22 - (l20 * u0 + l21 * u1);
    double largest = d0;  // std::max({d0, d1, d2}): the first largest
    largest = largest < d1 ? d1 : largest;
    largest = largest < d2 ? d2 : largest;
    const double limit = conditionLimit * largest;
    refused += firstPivotElsewhere + (inSupport[p] < 3.0 ? 1.0 : 0.0) + (d0 > limit ? 0.0 : 1.0) +
               (d1 > limit ? 0.0 : 1.0) + (d2 > limit ? 0.0 : 1.0);
    double y0 = 1.0, y1 = 0.0, y2 = 0.0;  // Ldlt3::inverseColumn(0): e_0 in the pivot order
    y1 -= l10 * y0;
    y2 -= l20 * y0 + l21 * y1;
    y0 /= d0;
    y1 /= d1;
    y2 /= d2;
    y1 -= l21 * y2;
    y0 -= l10 * y1 + l20 * y2;
    c0[p] = y0;
    c1[p] = swap ? y2 : y1;
    c2[p] = swap ? y1 : y2;
  }
  return refused == 0.0;
}

/// phi[j P + p] = w (c0 + qx c1 + qz c2) with lane p's column of the inverse moment matrix.
inline __attribute__((always_inline)) void circleShapeFunctions(MlsPointFits& out) {
  const std::size_t P = out.points;
  for (std::size_t j = 0; j < out.count; ++j) {
    const double* const qxj = out.qx.data() + j * P;
    const double* const qzj = out.qz.data() + j * P;
    const double* const wj = out.weight.data() + j * P;
    double* const phij = out.phi.data() + j * P;
    for (std::size_t p = 0; p < P; ++p) phij[p] = wj[p] * (out.c0[p] + qxj[p] * out.c1[p] + qzj[p] * out.c2[p]);
  }
}

}  // namespace

MLPGR_SIMD_CLONES bool MlsShapeFunctions::fitLinearAt(const MlsCandidates& candidates, const Vec2* offsets,
                                                      std::size_t points, double rw, MlsPointFits& out) const {
  if (basis_ != MlsBasis::Linear) return false;
  const std::size_t P = points, m = candidates.count;
  out.points = P;
  out.count = m;
  for (auto* v : {&out.phi, &out.qx, &out.qz, &out.weight}) growTo(*v, P * m);
  for (auto* v : {&out.offsetX, &out.offsetZ, &out.inSupport, &out.c0, &out.c1, &out.c2}) growTo(*v, P);
  growTo(out.moment, 6 * P);
  for (std::size_t p = 0; p < P; ++p) {
    out.offsetX[p] = offsets[p].x();
    out.offsetZ[p] = offsets[p].y();
  }
  std::fill_n(out.inSupport.begin(), P, 0.0);
  std::fill_n(out.moment.begin(), 6 * P, 0.0);
  accumulateCircleMoments(candidates, rw, out);
  if (!invertCircleMoments(rcondLimit_, out)) return false;
  circleShapeFunctions(out);
  return true;
}

bool MlsShapeFunctions::fitQuadratic(double rw, bool gradients, MlsResult& out) const {
  const std::size_t n = out.nodes.size();
  if (n < 6) return false;
  Moment6 moment = Moment6::Zero();
  Basis6 p;
  for (std::size_t k = 0; k < n; ++k) {
    quadraticBasisAt(out.qx[k], out.qz[k], p);
    moment.noalias() += out.weight[k] * p * p.transpose();
  }
  Eigen::LDLT<Moment6> ldlt(moment);
  if (ldlt.info() != Eigen::Success) return false;
  // Pivot ratio of the LDL^T factors (LDLT::rcond() is not reliable here: it solves with zero pivots
  // skipped).
  const auto& pivots = ldlt.vectorD();
  if (!(pivots.minCoeff() > rcondLimit_ * pivots.maxCoeff())) return false;
  const Basis6 c0 = ldlt.solve(Basis6::Unit(0));
  Basis6 c1, c2;
  if (gradients) {
    c1 = ldlt.solve(Basis6::Unit(1));
    c2 = ldlt.solve(Basis6::Unit(2));
    out.dphiX.resize(n);
    out.dphiZ.resize(n);
  }
  for (std::size_t k = 0; k < n; ++k) {
    quadraticBasisAt(out.qx[k], out.qz[k], p);
    const double w = out.weight[k];
    if (gradients) {
      out.dphiX[k] = w * p.dot(c1) / rw;
      out.dphiZ[k] = w * p.dot(c2) / rw;
    }
    out.phi[k] = w * p.dot(c0);
  }
  out.order = MlsOrder::Quadratic;
  return true;
}

}  // namespace mlpgr::method
