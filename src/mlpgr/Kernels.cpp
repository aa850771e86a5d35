#include "mlpgr/Kernels.hpp"

#include <cmath>

namespace mlpgr::method {

// The lane loops compute each entry with the operations of the one-at-a-time functions of
// Kernels.hpp, in the same order (this file is compiled without contraction), and take the branches
// of those functions as selects: the values are theirs bit for bit.

MLPGR_SIMD_CLONES void cubicSplinesOfSquaredDistances(const double* d2, std::size_t n, double radius,
                                                      double* w) {
#pragma omp simd
  for (std::size_t k = 0; k < n; ++k) {
    const double s = std::sqrt(d2[k]) / radius;
    const double inner = 2.0 / 3.0 - 4.0 * s * s + 4.0 * s * s * s;
    const double outer = 4.0 / 3.0 - 4.0 * s + 4.0 * s * s - 4.0 / 3.0 * s * s * s;
    w[k] = s >= 1.0 ? 0.0 : (s <= 0.5 ? inner : outer);
  }
}

MLPGR_SIMD_CLONES void truncatedGaussiansOfSquaredDistances(const double* d2, std::size_t n, double radius,
                                                            double alpha, double tail, double* w) {
#pragma omp simd
  for (std::size_t k = 0; k < n; ++k) {
    const double s = std::sqrt(d2[k]) / radius;
    w[k] = -(alpha * s) * (alpha * s);
  }
  for (std::size_t k = 0; k < n; ++k) w[k] = std::exp(w[k]);
#pragma omp simd
  for (std::size_t k = 0; k < n; ++k) {
    const double s = std::sqrt(d2[k]) / radius;
    w[k] = s >= 1.0 ? 0.0 : (w[k] - tail) / (1.0 - tail);
  }
}

}  // namespace mlpgr::method
