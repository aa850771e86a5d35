#include "solvers/Sampling.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <limits>

#include "core/Error.hpp"
#include "io/dictionary/KeySchema.hpp"
#include "mlpgr/Kernels.hpp"

namespace mlpgr::solvers {

using particles::Kind;
using particles::ParticleSet;

namespace {
constexpr double nan = std::numeric_limits<double>::quiet_NaN();

/// Topmost fluid particle of one side of a gauge line.
struct Top {
  double x = 0.0;
  double z = -std::numeric_limits<double>::infinity();
  bool found = false;
};

/// Fluid particles (indices into the set) around one gauge line: `left` and `right` of it within the
/// window, `nearby` within the window plus the attachment radius (where their neighbours can be).
struct GaugeParticles {
  std::vector<std::size_t> left, right, nearby;
  std::vector<std::size_t> leftSurface, rightSurface;  ///< flagged FreeSurface, within twice the window
};

/// True when particle i has at least two other fluid particles of `nearby` within `radius`: a jet or
/// a tongue, even one particle thick, has them along it; a detached drop or pair of drops does not.
bool attachedToWater(const ParticleSet& set, std::size_t i, const std::vector<std::size_t>& nearby,
                     double radius) {
  const double r2 = radius * radius;
  int near = 0;
  for (std::size_t j : nearby) {
    if (j != i && (set.position[j] - set.position[i]).squaredNorm() < r2) ++near;
    if (near == 2) return true;
  }
  return false;
}

/// The highest particle of `side` that is attached to the water (drops thrown above the gauge do
/// not count) and passes `accept`; none when there is no such particle.
template <class Accept>
Top topOf(const ParticleSet& set, std::vector<std::size_t>& side, const std::vector<std::size_t>& nearby,
          double radius, Accept&& accept) {
  std::sort(side.begin(), side.end(),
            [&](std::size_t a, std::size_t b) { return set.position[a].y() > set.position[b].y(); });
  for (std::size_t i : side)
    if (accept(i) && attachedToWater(set, i, nearby, radius))
      return {set.position[i].x(), set.position[i].y(), true};
  return {};
}

/// The top of one side of a gauge (surfaceElevation()): with SurfaceFirst the highest attached
/// FreeSurface particle of the window, else of the doubled window, else the topmost fluid particle.
Top sideTop(const ParticleSet& set, std::vector<std::size_t>& side, std::vector<std::size_t>& wideSurface,
            const std::vector<std::size_t>& nearby, double radius, SideTops tops) {
  const auto any = [](std::size_t) { return true; };
  if (tops == SideTops::SurfaceFirst) {
    const auto flagged = [&](std::size_t i) { return set.kind[i] == Kind::FreeSurface; };
    if (const Top inWindow = topOf(set, side, nearby, radius, flagged); inWindow.found) return inWindow;
    if (const Top wide = topOf(set, wideSurface, nearby, radius, any); wide.found) return wide;
  }
  return topOf(set, side, nearby, radius, any);
}
}  // namespace

namespace {
double interpolated(const Top& left, const Top& right, double x, double halfWidth) {
  if (!left.found && !right.found) return nan;
  if (!right.found) return left.z;
  if (!left.found) return right.z;
  // A side whose top lies far below the other's is not at the surface (the surface column of that
  // side is just outside the window and an interior particle drifted in): take the higher top.
  if (std::abs(right.z - left.z) > 1.5 * halfWidth) return std::max(left.z, right.z);
  const double t = (x - left.x) / (right.x - left.x);  // right.x > x >= left.x
  return left.z + t * (right.z - left.z);
}
}  // namespace

std::vector<double> surfaceElevations(const ParticleSet& set, const std::vector<double>& xs,
                                      double halfWidth, SideTops tops) {
  std::vector<std::size_t> order(xs.size());
  for (std::size_t g = 0; g < xs.size(); ++g) order[g] = g;
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return xs[a] < xs[b]; });
  std::vector<double> sorted;
  for (std::size_t g : order) sorted.push_back(xs[g]);
  std::vector<GaugeParticles> gauges(xs.size());
  const double window = halfWidth * (1.0 - 1e-9);  // a column exactly halfWidth away stays out
  // Neighbours are looked for within 1.5 spacings (the default half-width is one spacing).
  const double attachRadius = 1.5 * halfWidth / gaugeHalfWidthFactor;
  const double surfaceWindow = tops == SideTops::SurfaceFirst ? 2.0 * window : 0.0;
  const double reach = std::max(window, surfaceWindow) + attachRadius;
  for (std::size_t i = 0; i < set.size(); ++i) {
    if (!particles::isFluid(set.kind[i])) continue;
    const Vec2& r = set.position[i];
    // The gauges with |x_g - x_i| < reach: those in (x_i - reach, x_i + reach).
    auto first = std::upper_bound(sorted.begin(), sorted.end(), r.x() - reach);
    for (auto it = first; it != sorted.end() && *it < r.x() + reach; ++it) {
      const std::size_t g = order[static_cast<std::size_t>(it - sorted.begin())];
      const double distance = std::abs(r.x() - xs[g]);
      if (!(distance < reach)) continue;
      gauges[g].nearby.push_back(i);
      if (distance < window) (r.x() <= xs[g] ? gauges[g].left : gauges[g].right).push_back(i);
      if (distance < surfaceWindow && set.kind[i] == Kind::FreeSurface)
        (r.x() <= xs[g] ? gauges[g].leftSurface : gauges[g].rightSurface).push_back(i);
    }
  }
  std::vector<double> heights(xs.size());
  for (std::size_t g = 0; g < xs.size(); ++g) {
    GaugeParticles& p = gauges[g];
    heights[g] = interpolated(sideTop(set, p.left, p.leftSurface, p.nearby, attachRadius, tops),
                              sideTop(set, p.right, p.rightSurface, p.nearby, attachRadius, tops), xs[g],
                              halfWidth);
  }
  return heights;
}

double surfaceElevation(const ParticleSet& set, double x, double halfWidth, SideTops tops) {
  return surfaceElevations(set, {x}, halfWidth, tops).front();
}

ProbeSampler::ProbeSampler(const ParticleSet& set, double radius) : set_(set), radius_(radius) {
  if (!(radius > 0.0) || !std::isfinite(radius))
    throw InputError("probe interpolation radius must be > 0 m (is the particle spacing known?), got " +
                     std::to_string(radius));
  for (std::size_t i = 0; i < set.size(); ++i) {
    if (set.kind[i] == Kind::Dummy) continue;
    points_.push_back(set.position[i]);
    indices_.push_back(i);
  }
  if (!points_.empty()) cells_.build(points_, radius_);
}

namespace {
/// Weighted sums of one probe: the linear MLS moment matrix and right-hand sides, and the
/// Shepard sums. Coordinates are relative to the probe and scaled by the radius.
struct ProbeSums {
  Eigen::Matrix3d moment = Eigen::Matrix3d::Zero();
  Eigen::Vector3d rhsP = Eigen::Vector3d::Zero();
  Eigen::Vector3d rhsUx = Eigen::Vector3d::Zero();
  Eigen::Vector3d rhsUz = Eigen::Vector3d::Zero();
  double weight = 0.0;
  double p = 0.0;
  Vec2 U = Vec2::Zero();
  std::size_t count = 0;

  void add(double w, double sx, double sz, double pj, const Vec2& uj) {
    const Eigen::Vector3d basis(1.0, sx, sz);
    moment += w * basis * basis.transpose();
    rhsP += w * pj * basis;
    rhsUx += w * uj.x() * basis;
    rhsUz += w * uj.y() * basis;
    weight += w;
    p += w * pj;
    U += w * uj;
    ++count;
  }
};

/// True when the moment matrix is well enough conditioned for the linear fit.
bool linearFitPossible(const Eigen::Matrix3d& moment) {
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(moment, Eigen::EigenvaluesOnly);
  const auto& values = eigen.eigenvalues();  // ascending
  return values(2) > 0.0 && values(0) > 1e-6 * values(2);
}
}  // namespace

ProbeValue ProbeSampler::at(const Vec2& point) const {
  ProbeValue value;
  if (points_.empty()) {
    value.p = nan;
    value.U = Vec2(nan, nan);
    return value;
  }
  ProbeSums sums;
  cells_.forEachWithin(point, radius_, [&](std::int32_t j, double dx, double dz, double d2) {
    const double w = method::quarticSpline(std::sqrt(d2) / radius_);
    if (!(w > 0.0)) return;
    const std::size_t i = indices_[static_cast<std::size_t>(j)];
    sums.add(w, dx / radius_, dz / radius_, set_.pressure[i], set_.velocity[i]);
  });
  value.neighbours = sums.count;
  if (sums.count == 0) {
    value.p = nan;
    value.U = Vec2(nan, nan);
    return value;
  }
  if (sums.count >= 3 && linearFitPossible(sums.moment)) {
    const Eigen::LDLT<Eigen::Matrix3d> fit(sums.moment);
    value.p = fit.solve(sums.rhsP)(0);
    value.U = Vec2(fit.solve(sums.rhsUx)(0), fit.solve(sums.rhsUz)(0));
    value.linear = true;
    return value;
  }
  value.p = sums.p / sums.weight;
  value.U = sums.U / sums.weight;
  return value;
}

PatchLoad patchLoad(const ParticleSet& set, const std::vector<int>& patches, double ds,
                    const Vec2& centreOfRotation, double pRef) {
  PatchLoad load;
  for (std::size_t i = 0; i < set.size(); ++i) {
    if (!particles::isBoundary(set.kind[i])) continue;
    if (std::find(patches.begin(), patches.end(), set.patch[i]) == patches.end()) continue;
    const Vec2 f = (set.pressure[i] - pRef) * ds * set.normal[i];
    const Vec2 arm = set.position[i] - centreOfRotation;
    load.force += f;
    load.moment += arm.y() * f.x() - arm.x() * f.y();
    ++load.particles;
  }
  return load;
}

int findPatchOrExplain(const ParticleSet& set, const std::string& name, std::string* message) {
  const int index = set.findPatch(name);
  if (index >= 0 || !message) return index;
  std::vector<std::string> names;
  for (const auto& patch : set.patches) names.push_back(patch.name);
  std::string valid;
  for (const auto& n : names) valid += (valid.empty() ? "" : ", ") + n;
  *message = "patch '" + name + "' not found; valid patches: " + (valid.empty() ? "(none)" : valid);
  if (const std::string near = io::nearestKey(name, names); !near.empty())
    *message += "; did you mean '" + near + "'?";
  return index;
}

std::vector<SurfacePoint> freeSurfaceProfile(const ParticleSet& set) {
  std::vector<SurfacePoint> profile;
  for (std::size_t i = 0; i < set.size(); ++i)
    if (set.kind[i] == Kind::FreeSurface)
      profile.push_back({set.position[i].x(), set.position[i].y(), set.pressure[i]});
  std::sort(profile.begin(), profile.end(), [](const SurfacePoint& a, const SurfacePoint& b) {
    return a.x < b.x || (a.x == b.x && a.z < b.z);
  });
  return profile;
}

BoundingBox boundingBox(const ParticleSet& set) {
  BoundingBox box;
  for (const Vec2& r : set.position) {
    if (!box.valid) {
      box.lower = box.upper = r;
      box.valid = true;
      continue;
    }
    box.lower = box.lower.cwiseMin(r);
    box.upper = box.upper.cwiseMax(r);
  }
  return box;
}

}  // namespace mlpgr::solvers
