#pragma once
// Hermite cubic beam element of length h [m] along s (Euler-Bernoulli, paper Eqs. 24-25): two nodes,
// two dofs each (deflection w [m], rotation dw/ds [-]), local order (w0, w0', w1, w1'). The shape
// functions interpolate w exactly for cubics; w'' is linear in the element.
#include <Eigen/Core>

namespace mlpgr::beam {

using ElementVector = Eigen::Matrix<double, 4, 1>;
using ElementMatrix = Eigen::Matrix<double, 4, 4>;

/// Shape functions N_i(xi) at xi = (s - s0)/h in [0, 1]; w(s) = N . (w0, w0', w1, w1').
inline ElementVector hermiteShape(double xi, double h) {
  const double xi2 = xi * xi;
  const double xi3 = xi2 * xi;
  return {1.0 - 3.0 * xi2 + 2.0 * xi3, h * (xi - 2.0 * xi2 + xi3), 3.0 * xi2 - 2.0 * xi3, h * (xi3 - xi2)};
}

/// dN_i/ds [1/m] (rotation interpolation).
inline ElementVector hermiteSlope(double xi, double h) {
  const double xi2 = xi * xi;
  return {6.0 * (xi2 - xi) / h, 1.0 - 4.0 * xi + 3.0 * xi2, 6.0 * (xi - xi2) / h, 3.0 * xi2 - 2.0 * xi};
}

/// d2N_i/ds2 [1/m^2] (curvature interpolation, bending moment EI w'').
inline ElementVector hermiteCurvature(double xi, double h) {
  return {(12.0 * xi - 6.0) / (h * h), (6.0 * xi - 4.0) / h, (6.0 - 12.0 * xi) / (h * h),
          (6.0 * xi - 2.0) / h};
}

/// Element stiffness int EI N'' N''^T ds [N/m per metre width, mixed units per dof].
inline ElementMatrix hermiteStiffness(double EI, double h) {
  ElementMatrix k;
  const double h2 = h * h;
  k << 12.0, 6.0 * h, -12.0, 6.0 * h,         //
      6.0 * h, 4.0 * h2, -6.0 * h, 2.0 * h2,  //
      -12.0, -6.0 * h, 12.0, -6.0 * h,        //
      6.0 * h, 2.0 * h2, -6.0 * h, 4.0 * h2;
  return k * (EI / (h2 * h));
}

/// Consistent element mass int m N N^T ds [kg per metre width, mixed units per dof].
inline ElementMatrix hermiteMass(double massPerLength, double h) {
  ElementMatrix m;
  const double h2 = h * h;
  m << 156.0, 22.0 * h, 54.0, -13.0 * h,        //
      22.0 * h, 4.0 * h2, 13.0 * h, -3.0 * h2,  //
      54.0, 13.0 * h, 156.0, -22.0 * h,         //
      -13.0 * h, -3.0 * h2, -22.0 * h, 4.0 * h2;
  return m * (massPerLength * h / 420.0);
}

}  // namespace mlpgr::beam
