#pragma once
// IMLPG_R velocity interpolation (paper Eqs. 21-23): an inner particle moves to r_hat (modified
// pressure gradient) while its physical velocity u^{n+1} belongs at the data site r^n + u^{n+1} dt.
// The velocity at r_hat is the Gaussian-weighted Shepard average of the data-site velocities minus
// the SFDI gradient at the particle's own data site dotted with the Shepard mean offset R_0:
//   u(r_hat) = sum_j w_j u_j / sum_j w_j - grad u(r_I) . R_0,  R_0 = sum_j w_j (r_j - r_hat) / sum_j w_j.
// This is Eq. 23 with the full SFDI gradient (Eqs. 15-16, cross terms a_mk kept), so linear velocity
// fields are reproduced exactly. The Shepard average smooths the field over the support (an O(h^2 u'')
// change at every step, which damps waves: mlpgrSchemes interpolationSmoothing), so the result is
//   s u(r_hat) + (1 - s) [u_I + grad u(r_I) . (r_hat - r_I)],
// with s = 1 the paper's and s = 0 the first-order Taylor step from the particle's own data site,
// which moves the velocity without smoothing it. Every s reproduces linear fields. Units: m, m/s.
#include "mlpgr/SfdiGradient.hpp"

namespace mlpgr::method {

class VelocityInterpolation {
 public:
  VelocityInterpolation(double supportRadius, double alpha)
      : support_(supportRadius),
        alpha_(alpha),
        tail_(gaussianTail(alpha)),
        gradient_(supportRadius, SfdiWeight::Gaussian, alpha) {}

  /// Velocity at `target` from data sites [begin, end) (positions `sites`, velocities `u`), with
  /// `own` the index of the particle's own data site. `include(j)` filters data sites. `smoothing` is
  /// the share s of the smoothed estimate (1: the paper's Eq. 23; 0: the Taylor step).
  template <class Include>
  Vec2 interpolate(const Vec2& target, std::size_t own, const std::int32_t* begin, const std::int32_t* end,
                   const std::vector<Vec2>& sites, const std::vector<Vec2>& u, Include&& include,
                   double smoothing = 1.0) const {
    // The data sites within the support, their weights taken at once (Kernels.hpp), then summed in
    // the list's order (the sums of one site at a time, bit for bit).
    static thread_local SfdiStencil sitesInSupport;  // one per thread: called in OpenMP loops
    SfdiStencil& st = sitesInSupport;
    st.gather(target, begin, end, sites, include, support_ * support_, true);
    truncatedGaussiansOfSquaredDistances(st.d2.data(), st.count, support_, alpha_, tail_, st.weight.data());
    double sumW = 0.0;
    Vec2 sumU = Vec2::Zero(), sumD = Vec2::Zero();
    for (std::size_t k = 0; k < st.count; ++k) {
      const double w = st.weight[k];
      sumW += w;
      sumU += w * u[static_cast<std::size_t>(st.node[k])];
      sumD += w * Vec2(st.dx[k], st.dz[k]);
    }
    if (!(sumW > 0.0)) return u[own];
    Eigen::Matrix2d grad;
    if (!gradient_.vectorGradient(sites[own], u[own], begin, end, sites, u, include, grad)) return u[own];
    const Vec2 r0 = sumD / sumW;
    const Vec2 smoothed = sumU / sumW - grad.transpose() * r0;
    if (smoothing == 1.0) return smoothed;
    const Vec2 taylor = u[own] + grad.transpose() * (target - sites[own]);
    return smoothing * smoothed + (1.0 - smoothing) * taylor;
  }

 private:
  double support_;
  double alpha_;
  double tail_;  ///< exp(-alpha^2), once per interpolation object instead of once per neighbour
  SfdiGradient gradient_;
};

}  // namespace mlpgr::method
