#pragma once
// Basic numeric types of mlpgrFsi. Everything is 2D in the x-z plane, z up, SI units.
#include <Eigen/Core>
#include <cstdint>

namespace mlpgr {

using Scalar = double;
/// A point or vector in the x-z plane: (x, z) [m] or [m/s].
using Vec2 = Eigen::Matrix<double, 2, 1, Eigen::DontAlign>;
using Index = std::int64_t;

inline constexpr double pi = 3.14159265358979323846;

}  // namespace mlpgr
