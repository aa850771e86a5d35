#pragma once
// Weight functions of the MLPG_R method, of s = distance / support radius (dimensionless, 0 at
// s >= 1): the quartic spline of the MLS interpolation (METHOD.md Sec. 4), the cubic spline of the
// SFDI gradient (paper Eqs. 15-16, Ma 2005) and the truncated Gaussian of the IMLPG_R velocity
// interpolation (paper Eq. 21). The weights of a whole stencil can be taken at once from its squared
// distances (Kernels.cpp): the square roots, divisions and branches then run in SIMD lanes, with the
// values of the one-at-a-time functions bit for bit.
#include <cmath>
#include <cstddef>

// x86-64 builds carry AVX-512, AVX2 and baseline versions of a function's lane loops, picked at run
// time.
#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
#define MLPGR_SIMD_CLONES __attribute__((target_clones("avx512f", "avx2", "default")))
#else
#define MLPGR_SIMD_CLONES
#endif

namespace mlpgr::method {

/// The quartic spline's polynomial 1 - 6 s^2 + 8 s^3 - 3 s^4, without the test s < 1 (callers that
/// select on s < 1 themselves: it is 0 at s = 1).
inline double quarticSplinePolynomial(double s) {
  const double s2 = s * s;
  return 1.0 - 6.0 * s2 + 8.0 * s2 * s - 3.0 * s2 * s2;
}

/// w(s) = 1 - 6 s^2 + 8 s^3 - 3 s^4 for s <= 1.
inline double quarticSpline(double s) { return s >= 1.0 ? 0.0 : quarticSplinePolynomial(s); }

/// w(s) = 2/3 - 4 s^2 + 4 s^3 (s <= 1/2), 4/3 - 4 s + 4 s^2 - 4/3 s^3 (1/2 < s <= 1).
inline double cubicSpline(double s) {
  if (s >= 1.0) return 0.0;
  if (s <= 0.5) return 2.0 / 3.0 - 4.0 * s * s + 4.0 * s * s * s;
  return 4.0 / 3.0 - 4.0 * s + 4.0 * s * s - 4.0 / 3.0 * s * s * s;
}

/// exp(-alpha^2): the value the truncated Gaussian subtracts; callers in loops keep it.
inline double gaussianTail(double alpha) { return std::exp(-alpha * alpha); }

/// Paper Eq. 21: (exp(-(alpha s)^2) - tail) / (1 - tail) for s <= 1, tail = gaussianTail(alpha).
inline double truncatedGaussian(double s, double alpha, double tail) {
  if (s >= 1.0) return 0.0;
  return (std::exp(-(alpha * s) * (alpha * s)) - tail) / (1.0 - tail);
}

inline double truncatedGaussian(double s, double alpha) {
  return truncatedGaussian(s, alpha, gaussianTail(alpha));
}

/// w[k] = cubicSpline(std::sqrt(d2[k]) / radius) for k < n (d2 [m^2], radius [m]).
void cubicSplinesOfSquaredDistances(const double* d2, std::size_t n, double radius, double* w);

/// w[k] = truncatedGaussian(std::sqrt(d2[k]) / radius, alpha, tail) for k < n (d2 [m^2], radius [m]);
/// the exponentials are libm's, one per entry.
void truncatedGaussiansOfSquaredDistances(const double* d2, std::size_t n, double radius, double alpha,
                                          double tail, double* w);

}  // namespace mlpgr::method
