#include "mlpgr/ParticleShifting.hpp"

#include <algorithm>
#include <cmath>

#include "mlpgr/Kernels.hpp"
#include "mlpgr/SfdiGradient.hpp"

namespace mlpgr::method {

namespace {

using particles::Kind;

/// d/ds of cubicSpline(s) (Kernels.hpp).
double cubicSplineSlope(double s) {
  if (s >= 1.0) return 0.0;
  if (s <= 0.5) return -8.0 * s + 12.0 * s * s;
  return -4.0 * (1.0 - s) * (1.0 - s);
}

/// The cubic spline normalised to unit integral over the disc of radius R: 60 / (7 pi R^2)
/// cubicSpline(s) (the M4 spline of smoothing length R / 2) [1/m^2].
double kernelScale(double radius) { return 60.0 / (7.0 * 3.14159265358979323846 * radius * radius); }

Vec2 withoutComponent(const Vec2& v, const Vec2& direction) { return v - v.dot(direction) * direction; }

/// Calls visit(j) for every fluid neighbour j != i of particle i closer than `reach` [m].
template <class Visit>
void forFluidNeighbours(const particles::ParticleSet& set, const particles::NeighbourList& neighbours,
                        std::size_t i, double reach, Visit&& visit) {
  const double reach2 = reach * reach;
  for (const std::int32_t* jp = neighbours.begin(i); jp != neighbours.end(i); ++jp) {
    const auto j = static_cast<std::size_t>(*jp);
    if (j != i && particles::isFluid(set.kind[j]) && (set.position[j] - set.position[i]).squaredNorm() < reach2)
      visit(j);
  }
}

}  // namespace

void ParticleShifting::concentrationGradients(const particles::ParticleSet& set,
                                              const particles::NeighbourList& neighbours,
                                              const std::vector<std::uint8_t>& active, double dx) {
  const std::size_t n = set.size();
  const double radius = settings_.support * dx, volume = dx * dx;
  const double scale = kernelScale(radius) * volume / radius;
  gradC_.assign(n, Vec2::Zero());
#pragma omp parallel for schedule(dynamic, 256)
  for (std::size_t i = 0; i < n; ++i) {
    if (!particles::isFluid(set.kind[i])) continue;
    Vec2 g = Vec2::Zero();
    for (const std::int32_t* jp = neighbours.begin(i); jp != neighbours.end(i); ++jp) {
      const auto j = static_cast<std::size_t>(*jp);
      if (j == i || !active[j]) continue;
      const Vec2 d = set.position[i] - set.position[j];
      const double r = d.norm();
      if (r >= radius || r <= 0.0) continue;
      g += scale * cubicSplineSlope(r / radius) * (d / r);
    }
    gradC_[i] = g;
  }
}

void ParticleShifting::surfaceNormals(const particles::ParticleSet& set,
                                      const particles::NeighbourList& neighbours, double dx) {
  // Outward normal of a surface particle: -grad C (the missing neighbours outside dominate it),
  // smoothed over the surface particles within the support, for every fluid particle that has one.
  const std::size_t n = set.size();
  const double radius = settings_.support * dx;
  normal_.assign(n, Vec2::Zero());
#pragma omp parallel for schedule(dynamic, 256)
  for (std::size_t i = 0; i < n; ++i) {
    if (!particles::isFluid(set.kind[i])) continue;
    Vec2 sum = Vec2::Zero();
    for (const std::int32_t* jp = neighbours.begin(i); jp != neighbours.end(i); ++jp) {
      const auto j = static_cast<std::size_t>(*jp);
      if (set.kind[j] != Kind::FreeSurface) continue;
      const double r = (set.position[j] - set.position[i]).norm();
      const double g = gradC_[j].norm();
      if (r >= radius || !(g > 0.0)) continue;
      sum -= cubicSpline(r / radius) * gradC_[j] / g;
    }
    const double length = sum.norm();
    if (length > 0.0) normal_[i] = sum / length;
  }
}

bool ParticleShifting::isSpray(const particles::ParticleSet& set, const particles::NeighbourList& neighbours,
                               std::size_t i, double dx) const {
  int fluid = 0;
  forFluidNeighbours(set, neighbours, i, settings_.support * dx, [&fluid](std::size_t) { ++fluid; });
  return fluid < settings_.minNeighbours;
}

Vec2 ParticleShifting::shiftOf(const particles::ParticleSet& set, const particles::NeighbourList& neighbours,
                               std::size_t i, double dx, double dt) const {
  if (isSpray(set, neighbours, i, dx)) return Vec2::Zero();
  const double h = 0.5 * settings_.support * dx;
  const double diffusion = settings_.coefficient * h * set.velocity[i].norm() * dt;  // D [m^2]
  Vec2 shift = -diffusion * gradC_[i];
  if (normal_[i].squaredNorm() > 0.0) shift = withoutComponent(shift, normal_[i]);
  // No shift into or away from a wall: the wall layer has no dummy particles behind it in every
  // case, so C falls towards it as it does towards the surface.
  const double wallReach2 = std::pow(settings_.support * dx, 2);
  for (const std::int32_t* jp = neighbours.begin(i); jp != neighbours.end(i); ++jp) {
    const auto b = static_cast<std::size_t>(*jp);
    if (!particles::isBoundary(set.kind[b])) continue;
    if ((set.position[b] - set.position[i]).squaredNorm() < wallReach2)
      shift = withoutComponent(shift, set.normal[b]);
  }
  const double limit = settings_.maxShift * dx, length = shift.norm();
  return length > limit ? Vec2(shift * (limit / length)) : shift;
}

Vec2 ParticleShifting::boundedChange(const particles::ParticleSet& set, const particles::NeighbourList& neighbours,
                                     std::size_t i, double dx, const Vec2& change) const {
  Vec2 low = set.velocity[i], high = set.velocity[i];
  forFluidNeighbours(set, neighbours, i, settings_.support * dx, [&](std::size_t j) {
    low = low.cwiseMin(set.velocity[j]);
    high = high.cwiseMax(set.velocity[j]);
  });
  return (set.velocity[i] + change).cwiseMax(low).cwiseMin(high) - set.velocity[i];
}

ShiftingStats ParticleShifting::apply(particles::ParticleSet& set, const particles::NeighbourList& neighbours,
                                      const std::vector<std::uint8_t>& active, double dx, double dt) {
  ShiftingStats stats;
  if (!(settings_.coefficient > 0.0)) return stats;
  const std::size_t n = set.size();
  concentrationGradients(set, neighbours, active, dx);
  surfaceNormals(set, neighbours, dx);
  shift_.assign(n, Vec2::Zero());
  const SfdiGradient sfdi(settings_.support * dx);
  const auto fluidOnly = [&set](std::size_t j) { return particles::isFluid(set.kind[j]); };
  std::size_t shifted = 0;
  double largest = 0.0;
#pragma omp parallel for schedule(dynamic, 256) reduction(+ : shifted) reduction(max : largest)
  for (std::size_t i = 0; i < n; ++i) {
    if (!particles::isFluid(set.kind[i])) continue;
    shift_[i] = shiftOf(set, neighbours, i, dx, dt);
    const double length = shift_[i].norm() / dx;
    largest = std::max(largest, length);
    shifted += length > 1e-3 ? 1 : 0;
  }
  // Velocities to the shifted positions (first-order Taylor), all from the unshifted field.
  std::vector<Vec2>& velocityChange = gradC_;  // reused: grad C is not needed any more
#pragma omp parallel for schedule(dynamic, 256)
  for (std::size_t i = 0; i < n; ++i) {
    velocityChange[i] = Vec2::Zero();
    if (!particles::isFluid(set.kind[i]) || shift_[i].squaredNorm() == 0.0) continue;
    Eigen::Matrix2d grad;
    if (sfdi.vectorGradient(set.position[i], set.velocity[i], neighbours.begin(i), neighbours.end(i),
                            set.position, set.velocity, fluidOnly, grad))
      velocityChange[i] = boundedChange(set, neighbours, i, dx, grad.transpose() * shift_[i]);
  }
  for (std::size_t i = 0; i < n; ++i) {
    set.position[i] += shift_[i];
    set.velocity[i] += velocityChange[i];
  }
  stats.shifted = shifted;
  stats.maxShift = largest;
  return stats;
}

}  // namespace mlpgr::method
