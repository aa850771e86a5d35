#pragma once
// Internal to src/beam: the line shared by the linear (BeamModel) and the co-rotational
// (CorotationalBeam) models, a length L [m] cut into N equal elements with nodes at s = n L / N,
// the checks of its size and supports, and Gauss-Legendre quadrature on an element. Messages name
// the plate ("plate 'name': ...").
#include <string>
#include <utility>
#include <vector>

#include "beam/BeamModel.hpp"

namespace mlpgr::beam::line {

/// Shortest decimal text of v, for messages.
std::string formatNumber(double v);

/// Gauss-Legendre points on [0, 1] and their weights (summing to 1), n >= 1, by Newton iteration on P_n.
void gaussLegendre(int n, std::vector<double>& points, std::vector<double>& weights);

/// Throws InputError unless `value` > 0: "plate 'name': the <what> must be > 0 <unit>, got v".
void requirePositive(const std::string& name, const std::string& what, const std::string& unit, double value);

/// Throws InputError unless L > 0 and N >= 1.
void checkLine(const std::string& name, double length, int elements);

/// The node nearest to s [m] (0 .. N).
int nearestNode(double s, double length, int elements);

/// The element holding s [m] (clamped to the beam) and the local coordinate xi in [0, 1].
std::pair<int, double> locate(double s, double length, int elements);

/// Throws InputError for a support outside [0, L] and, unless `allowRigidBody`, for supports that
/// leave a rigid-body motion (no clamp and fewer than two pinned nodes), listing the supports.
void checkSupports(const std::string& name, double length, int elements, const std::vector<Support>& supports,
                   bool allowRigidBody);

}  // namespace mlpgr::beam::line
