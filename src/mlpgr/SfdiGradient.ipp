#pragma once
// Inline implementation of SfdiGradient (included from SfdiGradient.hpp).
#include <algorithm>
#include <cmath>

#include "mlpgr/Kernels.hpp"

namespace mlpgr::method {

inline double SfdiGradient::weight(double distance) const {
  const double s = distance / radius_;
  return weight_ == SfdiWeight::CubicSpline ? cubicSpline(s) : truncatedGaussian(s, alpha_, gaussianTail_);
}

template <class Include>
void SfdiStencil::gather(const Vec2& centre, const std::int32_t* begin, const std::int32_t* end,
                         const std::vector<Vec2>& positions, Include&& include, double r2max,
                         bool withCentre) {
  const auto capacity = static_cast<std::size_t>(end - begin);
  if (node.size() < capacity) {
    node.resize(capacity);
    for (auto* v : {&dx, &dz, &d2, &weight}) v->resize(capacity);
  }
  count = 0;
  for (const std::int32_t* jp = begin; jp != end; ++jp) {
    const auto j = static_cast<std::size_t>(*jp);
    if (!include(j)) continue;
    const Vec2 d = positions[j] - centre;
    const double squared = d.squaredNorm();
    if (withCentre ? !(squared < r2max) : (squared >= r2max || squared <= 0.0)) continue;
    node[count] = *jp;
    dx[count] = d.x();
    dz[count] = d.y();
    d2[count] = squared;
    ++count;
  }
}

template <class Include>
const SfdiStencil& SfdiGradient::stencil(const Vec2& xi, const std::int32_t* begin, const std::int32_t* end,
                                         const std::vector<Vec2>& positions, Include&& include) const {
  static thread_local SfdiStencil scratch;  // one per thread: the gradients run in OpenMP loops
  scratch.gather(xi, begin, end, positions, include, radius_ * radius_, false);
  double* const w = scratch.weight.data();
  if (weight_ == SfdiWeight::CubicSpline)
    cubicSplinesOfSquaredDistances(scratch.d2.data(), scratch.count, radius_, w);
  else
    truncatedGaussiansOfSquaredDistances(scratch.d2.data(), scratch.count, radius_, alpha_, gaussianTail_, w);
  for (std::size_t k = 0; k < scratch.count; ++k) w[k] /= scratch.d2[k];
  return scratch;
}

namespace detail {
/// The 2 x 2 SFDI system M g = c, M = [[n1, a12], [a12, n2]] from the raw sums, analysed once for
/// the right-hand sides c = (c1, c2) of one stencil (plain and MPG, or the two velocity components).
/// Where the smaller eigenvalue of M is below minEigenRatio times the larger (the neighbours'
/// directions nearly collinear), only the gradient along the principal direction v is determined:
/// g = (v . c / lambda_max) v, the other component zero. Not valid where M vanishes or is not finite.
class SfdiSystem {
 public:
  SfdiSystem(double n1, double n2, double a12, double minEigenRatio) : n1_(n1), n2_(n2), a12_(a12) {
    const double half = 0.5 * (n1 + n2);
    const double spread = std::hypot(0.5 * (n1 - n2), a12);
    largest_ = half + spread;
    valid_ = largest_ > 0.0 && std::isfinite(largest_);
    collinear_ = valid_ && !(half - spread >= minEigenRatio * largest_);
    if (!collinear_) return;
    const Vec2 v = n1 >= n2 ? Vec2(largest_ - n2, a12) : Vec2(a12, largest_ - n1);
    const double norm = v.norm();
    principal_ = norm > 0.0 ? Vec2(v / norm) : Vec2(n1 >= n2 ? Vec2(1.0, 0.0) : Vec2(0.0, 1.0));
  }
  bool valid() const { return valid_; }
  bool oneDirection() const { return collinear_; }
  /// The gradient for the raw sums (c1, c2); valid() must hold.
  Vec2 solve(double c1, double c2) const {
    if (collinear_) return (principal_.x() * c1 + principal_.y() * c2) / largest_ * principal_;
    // The paper's Eq. 16 in the normalised form a_mk = (sum dx_m dx_k w) / n_m.
    const double a12n = a12_ / n1_, a21n = a12_ / n2_;
    const double det = 1.0 - a12n * a21n;
    const double c1n = c1 / n1_, c2n = c2 / n2_;
    return Vec2((c1n - a12n * c2n) / det, (c2n - a21n * c1n) / det);
  }

 private:
  double n1_, n2_, a12_, largest_ = 0.0;
  bool valid_ = false, collinear_ = false;
  Vec2 principal_ = Vec2::Zero();
};
}  // namespace detail

template <class Include>
bool SfdiGradient::gradient(const Vec2& xi, double fi, const std::int32_t* begin, const std::int32_t* end,
                            const std::vector<Vec2>& positions, const std::vector<double>& f,
                            Include&& include, Vec2& plain, Vec2* mpg, bool* oneDirection) const {
  const SfdiStencil& st = stencil(xi, begin, end, positions, include);
  double n1 = 0.0, n2 = 0.0, a12 = 0.0, c1 = 0.0, c2 = 0.0, s1 = 0.0, s2 = 0.0;
  double fmin = fi;
  for (std::size_t k = 0; k < st.count; ++k) {
    const double dx = st.dx[k], dz = st.dz[k], w = st.weight[k];
    const double fj = f[static_cast<std::size_t>(st.node[k])];
    n1 += dx * dx * w;
    n2 += dz * dz * w;
    a12 += dx * dz * w;
    const double df = fj - fi;
    c1 += df * dx * w;
    c2 += df * dz * w;
    s1 += dx * w;
    s2 += dz * w;
    fmin = std::min(fmin, fj);
  }
  plain = Vec2::Zero();
  if (mpg) *mpg = Vec2::Zero();
  const detail::SfdiSystem system(n1, n2, a12, minEigenRatio_);
  if (!system.valid()) return false;
  if (oneDirection) *oneDirection = system.oneDirection();
  plain = system.solve(c1, c2);
  if (mpg) {
    // C_m with f_min in place of f_i: C_m + (f_i - f_min) sum_j dx_m w / |r|^2.
    const double shift = fi - fmin;
    *mpg = system.solve(c1 + shift * s1, c2 + shift * s2);
  }
  return true;
}

template <class Include>
bool SfdiGradient::vectorGradient(const Vec2& xi, const Vec2& ui, const std::int32_t* begin,
                                  const std::int32_t* end, const std::vector<Vec2>& positions,
                                  const std::vector<Vec2>& u, Include&& include,
                                  Eigen::Matrix2d& grad) const {
  const SfdiStencil& st = stencil(xi, begin, end, positions, include);
  double n1 = 0.0, n2 = 0.0, a12 = 0.0;
  Vec2 c1 = Vec2::Zero(), c2 = Vec2::Zero();
  for (std::size_t k = 0; k < st.count; ++k) {
    const double dx = st.dx[k], dz = st.dz[k], w = st.weight[k];
    n1 += dx * dx * w;
    n2 += dz * dz * w;
    a12 += dx * dz * w;
    const Vec2 du = u[static_cast<std::size_t>(st.node[k])] - ui;
    c1 += du * (dx * w);
    c2 += du * (dz * w);
  }
  grad.setZero();
  const detail::SfdiSystem system(n1, n2, a12, minEigenRatio_);
  if (!system.valid()) return false;
  const Vec2 gx = system.solve(c1.x(), c2.x()), gz = system.solve(c1.y(), c2.y());
  grad << gx.x(), gz.x(), gx.y(), gz.y();  // grad(r, c) = d u_c / d x_r
  return true;
}

}  // namespace mlpgr::method
