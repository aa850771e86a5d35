#include "beam/BeamLine.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "core/Error.hpp"
#include "core/Types.hpp"

namespace mlpgr::beam::line {

namespace {

/// Legendre polynomial P_n(x) and its derivative (three-term recurrence).
std::pair<double, double> legendre(int n, double x) {
  double previous = 1.0;
  double value = x;
  for (int k = 2; k <= n; ++k) {
    const double next = ((2.0 * k - 1.0) * x * value - (k - 1.0) * previous) / k;
    previous = value;
    value = next;
  }
  return {value, n * (x * value - previous) / (x * x - 1.0)};
}

}  // namespace

void gaussLegendre(int n, std::vector<double>& points, std::vector<double>& weights) {
  points.assign(n, 0.0);
  weights.assign(n, 0.0);
  for (int i = 0; i < n; ++i) {
    double x = std::cos(pi * (i + 0.75) / (n + 0.5));
    for (int iteration = 0; iteration < 100; ++iteration) {
      const auto [p, dp] = legendre(n, x);
      const double dx = p / dp;
      x -= dx;
      if (std::fabs(dx) < 1e-15) break;
    }
    const double dp = legendre(n, x).second;
    points[i] = 0.5 * (1.0 - x);
    weights[i] = 1.0 / ((1.0 - x * x) * dp * dp);  // 2 / ((1 - x^2) P_n'^2) on [-1, 1], halved
  }
}

std::string formatNumber(double v) {
  std::ostringstream out;
  out << v;
  return out.str();
}

void requirePositive(const std::string& name, const std::string& what, const std::string& unit,
                     double value) {
  if (!(value > 0.0))
    throw InputError("plate '" + name + "': the " + what + " must be > 0 " + unit + ", got " +
                     formatNumber(value));
}

void checkLine(const std::string& name, double length, int elements) {
  requirePositive(name, "length", "m", length);
  if (elements < 1)
    throw InputError("plate '" + name + "': needs at least one element, got " + std::to_string(elements));
}

int nearestNode(double s, double length, int elements) {
  const long node = std::lround(s / (length / elements));
  return static_cast<int>(std::clamp<long>(node, 0, elements));
}

std::pair<int, double> locate(double s, double length, int elements) {
  const double h = length / elements;
  const double clamped = std::clamp(s, 0.0, length);
  const int e = std::min(static_cast<int>(clamped / h), elements - 1);
  return {e, (clamped - e * h) / h};
}

void checkSupports(const std::string& name, double length, int elements, const std::vector<Support>& supports,
                   bool allowRigidBody) {
  const std::string plate = "plate '" + name + "': ";
  const double slack = 1e-9 * length;
  bool clamped = false;
  std::vector<int> pinnedNodes;
  std::string list;
  for (const Support& support : supports) {
    if (support.position < -slack || support.position > length + slack) {
      throw InputError(plate + "a " + supportTypeName(support.type) +
                       " support at s = " + formatNumber(support.position) + " m lies outside the beam [0, " +
                       formatNumber(length) + "] m");
    }
    list += (list.empty() ? "" : ", ") + std::string(supportTypeName(support.type)) + " at " +
            formatNumber(support.position) + " m";
    if (support.type == SupportType::Clamped) clamped = true;
    if (support.type != SupportType::Free)
      pinnedNodes.push_back(nearestNode(support.position, length, elements));
  }
  std::sort(pinnedNodes.begin(), pinnedNodes.end());
  pinnedNodes.erase(std::unique(pinnedNodes.begin(), pinnedNodes.end()), pinnedNodes.end());
  if (allowRigidBody || clamped || pinnedNodes.size() >= 2) return;
  std::string message = plate + "the supports (" + (list.empty() ? "none" : list) +
                        ") do not prevent rigid-body motion: the beam needs a clamped support or pinned "
                        "supports at two different nodes";
  if (pinnedNodes.size() == 1 && supports.size() > 1) {
    message += " (the supports snap to the same node at s = " +
               formatNumber(pinnedNodes.front() * (length / elements)) + " m with " +
               std::to_string(elements) + " elements)";
  }
  throw InputError(message);
}

}  // namespace mlpgr::beam::line
