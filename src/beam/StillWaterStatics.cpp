#include "beam/StillWaterStatics.hpp"

#include <algorithm>
#include <string>

#include "beam/BeamLine.hpp"
#include "core/Error.hpp"

namespace mlpgr::beam {

namespace {

constexpr int kGaussPoints = 3;  // per element: exact for a linear pressure times the cubic shapes; a
                                 // water line inside an element is only approximated
constexpr int kLoadSteps = 10;  // Newton load increments of each co-rotational pass
constexpr int kMaxPasses = 200;  // fixed-point passes on the pressure
constexpr double kPassTolerance = 1e-12;  // increment norm between passes (NewtonSettings' measure)

/// The plate's frame: global position of a point (X, Z) of the beam frame.
struct PlateFrame {
  Vec2 base, tangent, lateral;
  explicit PlateFrame(const PlateConfig& plate)
      : base(plate.base), tangent(plate.tangent()), lateral(plate.normal()) {}
  Vec2 toGlobal(const Vec2& local) const { return base + local.x() * tangent + local.y() * lateral; }
  Vec2 vectorToGlobal(const Vec2& local) const { return local.x() * tangent + local.y() * lateral; }
};

/// Hydrostatic pressure [Pa] at x under a free surface at z = level: rho g.(x - x_s), 0 above it.
double hydrostatic(const StillWater& water, double level, const Vec2& x) {
  return water.density * std::max(0.0, water.gravity.dot(x - Vec2(0.0, level)));
}

/// Net pressure [Pa] along e_n at x: water on the -e_n face pushes along +e_n.
double netLoadAt(const StillWater& water, const Vec2& x) {
  const double wet = hydrostatic(water, water.level, x);
  const double other = water.otherSideLevel ? hydrostatic(water, *water.otherSideLevel, x) : 0.0;
  return water.onPositiveSide ? other - wet : wet - other;
}

StillWaterDeflection linearDeflection(const PlateConfig& plate, double spacing, const StillWater& water,
                                      const PlateFrame& frame) {
  const BeamModel beam = makeBeamModel(plate, spacing);
  const double weight = plate.weightPerLength(water.gravity).y();
  const auto load = [&](double s) {
    return netLoadAt(water, frame.toGlobal(Vec2(s, 0.0))) + weight;
  };
  const Vector w = beam.solveStatic(beam.loadFromFunction(load, kGaussPoints));
  StillWaterDeflection out;
  for (int node = 0; node < beam.nodeCount(); ++node) {
    const double s = beam.nodePosition(node);
    const Vec2 displacement = beam.deflectionAt(w, s) * frame.lateral;
    out.arc.push_back(s);
    out.displacement.push_back(displacement);
    out.netLoad.push_back(netLoadAt(water, frame.toGlobal(Vec2(s, 0.0)) + displacement));
  }
  out.passes = 1;
  return out;
}

StillWaterDeflection corotationalDeflection(const PlateConfig& plate, double spacing, const StillWater& water,
                                            const PlateFrame& frame) {
  const CorotationalBeam beam = makeCorotationalBeam(plate, spacing);
  const Vector dead = beam.uniformDeadLoad(plate.weightPerLength(water.gravity));
  std::vector<double> points, weights, arc, q, ds;
  line::gaussLegendre(kGaussPoints, points, weights);
  const double h = beam.elementLength();
  for (int e = 0; e < beam.elementCount(); ++e) {
    for (int g = 0; g < kGaussPoints; ++g) {
      arc.push_back((e + points[g]) * h);
      ds.push_back(weights[g] * h);
    }
  }
  q.resize(arc.size());
  FollowerLoad follower;
  Vector u = Vector::Zero(beam.freeDofCount());
  StillWaterDeflection out;
  for (out.passes = 1; out.passes <= kMaxPasses; ++out.passes) {
    for (std::size_t k = 0; k < arc.size(); ++k)
      q[k] = netLoadAt(water, frame.toGlobal(beam.positionAt(u, arc[k])));
    beam.followerLoad(arc, q, ds, follower);
    const Vector next = beam.solveStatic(dead, follower, kLoadSteps);
    const double change = beam.incrementNorm(next - u);
    u = next;
    if (change <= kPassTolerance) break;
  }
  if (out.passes > kMaxPasses) {
    throw NumericalError("plate '" + plate.name + "': the still-water deflection did not settle in " +
                         std::to_string(kMaxPasses) +
                         " passes (the pressure's change with depth outweighs the plate's stiffness)");
  }
  for (int node = 0; node < beam.nodeCount(); ++node) {
    const double s = beam.nodePosition(node);
    out.arc.push_back(s);
    out.displacement.push_back(frame.vectorToGlobal(beam.displacementAt(u, s)));
    out.netLoad.push_back(netLoadAt(water, frame.toGlobal(beam.positionAt(u, s))));
  }
  return out;
}

}  // namespace

StillWaterDeflection deflectionUnderStillWater(const PlateConfig& plate, double particleSpacing,
                                               const StillWater& water) {
  const PlateFrame frame(plate);
  if (plate.theory == BeamTheory::Corotational)
    return corotationalDeflection(plate, particleSpacing, water, frame);
  return linearDeflection(plate, particleSpacing, water, frame);
}

}  // namespace mlpgr::beam
