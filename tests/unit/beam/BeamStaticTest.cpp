// Static solves of BeamModel against Euler-Bernoulli closed forms. Hermite cubic elements with
// consistent (exactly integrated) loads give nodally exact deflections for any load the quadrature
// integrates exactly (the beam's Green's function is a piecewise cubic), so the tolerances are
// round-off: 1e-10 relative (K's condition number grows like N^4 = 1e4 here, times 1e-16).
#include <gtest/gtest.h>

#include <cmath>

#include "beam/BeamModel.hpp"
#include "core/Error.hpp"

namespace mlpgr::beam {
namespace {

constexpr double roundOff = 1e-10;

BeamModel cantilever(double L, double EI, int elements) {
  return BeamModel("cantilever", L, EI, 1.0, elements, {{SupportType::Clamped, 0.0}, {SupportType::Free, L}});
}

TEST(BeamStatic, CantileverUniformLoadIsNodallyExact) {
  const double L = 2.0, EI = 3.0, q = 5.0;
  const BeamModel beam = cantilever(L, EI, 8);
  const Vector w = beam.solveStatic(beam.loadFromFunction([&](double) { return q; }));
  const double tip = q * std::pow(L, 4) / (8.0 * EI);
  EXPECT_NEAR(beam.deflectionAt(w, L), tip, roundOff * tip);
  for (int node = 0; node < beam.nodeCount(); ++node) {
    const double s = beam.nodePosition(node);
    const double exact = q * s * s * (6.0 * L * L - 4.0 * L * s + s * s) / (24.0 * EI);
    const double slope = q * s * (3.0 * L * L - 3.0 * L * s + s * s) / (6.0 * EI);
    EXPECT_NEAR(beam.deflectionAt(w, s), exact, roundOff * tip) << "node " << node;
    EXPECT_NEAR(beam.rotationAt(w, s), slope, roundOff * tip / L) << "node " << node;
  }
}

TEST(BeamStatic, CantileverTriangularLoadTipDeflection) {
  // q = q0 (1 - s/L): largest at the clamp; tip deflection q0 L^4 / (30 EI). Four Gauss points
  // integrate the linear load times the cubic shape functions exactly.
  const double L = 1.5, EI = 0.7, q0 = 2.0;
  const BeamModel beam = cantilever(L, EI, 6);
  const Vector w = beam.solveStatic(beam.loadFromFunction([&](double s) { return q0 * (1.0 - s / L); }, 4));
  const double tip = q0 * std::pow(L, 4) / (30.0 * EI);
  EXPECT_NEAR(beam.deflectionAt(w, L), tip, roundOff * tip);
}

TEST(BeamStatic, ClampedClampedMidSpan) {
  const double L = 3.0, EI = 2.0, q = 1.5;
  const BeamModel beam("clampedClamped", L, EI, 1.0, 10,
                       {{SupportType::Clamped, 0.0}, {SupportType::Clamped, L}});
  const Vector w = beam.solveStatic(beam.loadFromFunction([&](double) { return q; }));
  const double mid = q * std::pow(L, 4) / (384.0 * EI);
  EXPECT_NEAR(beam.deflectionAt(w, 0.5 * L), mid, roundOff * mid);
}

TEST(BeamStatic, SimplySupportedMidSpan) {
  const double L = 1.0, EI = 1.0, q = 1.0;
  const BeamModel beam("pinnedPinned", L, EI, 1.0, 4, {{SupportType::Pinned, 0.0}, {SupportType::Pinned, L}});
  const Vector w = beam.solveStatic(beam.loadFromFunction([&](double) { return q; }));
  const double mid = 5.0 * q * std::pow(L, 4) / (384.0 * EI);
  EXPECT_NEAR(beam.deflectionAt(w, 0.5 * L), mid, roundOff * mid);
}

TEST(BeamStatic, TipPointLoadDeflectionAndBendingMoment) {
  // The exact solution w = P s^2 (3L - s) / (6 EI) is cubic, so the finite-element solution equals it
  // everywhere and the moment EI w'' = P (L - s) is exact at any s, not only at nodes.
  const double L = 1.2, EI = 4.0, P = 3.0;
  const BeamModel beam = cantilever(L, EI, 5);
  const Vector w = beam.solveStatic(beam.loadFromPointPressures({L}, {P}, {1.0}));
  EXPECT_NEAR(beam.deflectionAt(w, L), P * L * L * L / (3.0 * EI), roundOff * P * L * L * L / EI);
  for (double s : {0.0, 0.13, 0.5, 0.77, 1.2}) {
    EXPECT_NEAR(beam.bendingMomentAt(w, s), P * (L - s), roundOff * P * L) << "s = " << s;
    EXPECT_NEAR(beam.deflectionAt(w, s), P * s * s * (3.0 * L - s) / (6.0 * EI),
                roundOff * P * L * L * L / EI);
  }
}

TEST(BeamStatic, PointSamplesAtGaussPointsReproduceTheQuadratureLoad) {
  // Samples at the two Gauss points of every element with tributary length h/2 are the 2-point
  // Gauss rule itself: the two load vectors must agree to round-off (1e-12 of the total force).
  const double L = 2.0;
  const BeamModel beam("samples", L, 1.0, 1.0, 7, {{SupportType::Pinned, 0.0}, {SupportType::Pinned, L}});
  const auto q = [](double s) { return 1.0 + 3.0 * s - s * s; };
  const double h = beam.elementLength();
  std::vector<double> s, p, ds;
  for (int e = 0; e < beam.elementCount(); ++e) {
    for (double xi : {0.5 - 0.5 / std::sqrt(3.0), 0.5 + 0.5 / std::sqrt(3.0)}) {
      s.push_back((e + xi) * h);
      p.push_back(q(s.back()));
      ds.push_back(0.5 * h);
    }
  }
  const Vector fromSamples = beam.loadFromPointPressures(s, p, ds);
  const Vector fromFunction = beam.loadFromFunction(q, 2);
  EXPECT_LT((fromSamples - fromFunction).lpNorm<Eigen::Infinity>(), 1e-12 * 10.0);
}

TEST(BeamStatic, SupportsSnapToTheNearestNode) {
  // A pin at 0.88 m on a 1 m beam of 25 elements (h = 0.04 m) acts at node 22 (s = 0.88 m):
  // that dof is eliminated; with 24 elements it snaps to node 21 (s = 0.875 m).
  const BeamModel fine("snap", 1.0, 1.0, 1.0, 25, {{SupportType::Clamped, 0.0}, {SupportType::Pinned, 0.88}});
  EXPECT_EQ(fine.nearestNode(0.88), 22);
  EXPECT_EQ(fine.fullToFree(2 * 22), -1);
  EXPECT_GE(fine.fullToFree(2 * 22 + 1), 0);  // the rotation stays free at a pin
  EXPECT_EQ(fine.freeDofCount(), 2 * 26 - 3);
  const BeamModel coarse("snap", 1.0, 1.0, 1.0, 24,
                         {{SupportType::Clamped, 0.0}, {SupportType::Pinned, 0.88}});
  EXPECT_EQ(coarse.nearestNode(0.88), 21);
}

std::string inputErrorOf(const std::function<void()>& make) {
  try {
    make();
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no InputError)";
}

TEST(BeamStatic, UnsupportedBeamsThrowNamingThePlate) {
  const std::string allFree = inputErrorOf([] {
    BeamModel("leftWall", 1.0, 1.0, 1.0, 4, {{SupportType::Free, 0.0}, {SupportType::Free, 1.0}});
  });
  EXPECT_EQ(allFree,
            "plate 'leftWall': the supports (free at 0 m, free at 1 m) do not prevent rigid-body motion: the "
            "beam needs a clamped support or pinned supports at two different nodes");
  const std::string onePin = inputErrorOf([] {
    BeamModel("flap", 1.0, 1.0, 1.0, 4, {{SupportType::Pinned, 0.5}});
  });
  EXPECT_NE(onePin.find("plate 'flap': the supports (pinned at 0.5 m) do not prevent rigid-body motion"),
            std::string::npos)
      << onePin;
  // Two pins 0.1 m apart on elements of 0.5 m snap to the same node: still a mechanism, and said so.
  const std::string samePin = inputErrorOf([] {
    BeamModel("gate", 1.0, 1.0, 1.0, 2, {{SupportType::Pinned, 0.45}, {SupportType::Pinned, 0.55}});
  });
  EXPECT_NE(samePin.find("snap to the same node at s = 0.5 m with 2 elements"), std::string::npos) << samePin;
  const std::string outside = inputErrorOf([] {
    BeamModel("gate", 1.0, 1.0, 1.0, 2, {{SupportType::Clamped, 1.5}});
  });
  EXPECT_NE(outside.find("plate 'gate': a clamped support at s = 1.5 m lies outside the beam [0, 1] m"),
            std::string::npos)
      << outside;
}

}  // namespace
}  // namespace mlpgr::beam
