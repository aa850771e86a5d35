// The static deflection of a plate under still water (src/beam/StillWaterStatics): the linear beam
// against the closed form of a cantilever wet to part of its height on one face or on both, and the
// co-rotational beam against the extensible elastica under a follower hydrostatic pressure that
// depends on the depth the plate has moved to, integrated here by shooting its ODE (Boost.Odeint RK4,
// Newton on the clamp's force and moment).
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <array>
#include <boost/numeric/odeint.hpp>
#include <cmath>

#include "beam/StillWaterStatics.hpp"

using namespace mlpgr;
using namespace mlpgr::beam;

namespace {

constexpr double kRho = 1000.0;  // water [kg/m^3]
constexpr double kG = 9.81;      // [m/s^2]

PlateConfig verticalCantilever(int elements, BeamTheory theory) {
  PlateConfig plate;
  plate.name = "wall";
  plate.patch = "wall";
  plate.base = Vec2(0.0, 0.0);
  plate.direction = Vec2(0.0, 1.0);
  plate.length = 1.0;
  plate.thickness = 0.01;
  plate.youngsModulus = 1.2e10;  // EI = 1000 N m
  plate.density = 2000.0;
  plate.elements = elements;
  plate.supports = {{SupportType::Clamped, 0.0}};
  plate.theory = theory;
  return plate;
}

/// The rubber gate of Antoci et al. (2007): clamped at its top, hanging down, water on its upstream
/// (-e_n = -x) face. EI = 0.125 N m, EA = 6e4 N/m, m = 5.5 kg/m^2.
PlateConfig gate(int elements) {
  PlateConfig plate;
  plate.name = "gate";
  plate.patch = "gate";
  plate.base = Vec2(0.1, 0.079);
  plate.direction = Vec2(0.0, -1.0);
  plate.length = 0.079;
  plate.thickness = 0.005;
  plate.youngsModulus = 12e6;
  plate.density = 1100.0;
  plate.elements = elements;
  plate.supports = {{SupportType::Clamped, 0.0}};
  plate.theory = BeamTheory::Corotational;
  return plate;
}

using ElasticaState = std::array<double, 6>;  // x, z, theta, Fx, Fz, M along s

/// Extensible elastica of a plate clamped at s = 0 (position `base`, tangent angle theta0), loaded by
/// the hydrostatic pressure of water to z = level on the side opposite its normal n = (-sin, cos)
/// theta (force p (1 + eps) n per reference length) and its weight m g. With F(s), M(s) the force and
/// the moment about r(s) of the loads on [s, L]: r' = (1 + eps) t, eps = F.t / EA, theta' = M / EI,
/// F' = -f, M' = -(r' x F); F(L) = M(L) = 0. Shooting on (F(0), M(0)) by Newton's method with a
/// finite-difference Jacobian, the load raised in 8 steps; RK4 with 4000 steps. Returns r(L) - r0(L).
class HydrostaticElastica {
 public:
  HydrostaticElastica(const PlateConfig& plate, double level)
      : plate_(plate),
        level_(level),
        ei_(plate.bendingStiffness()),
        ea_(plate.axialStiffness()),
        mass_(plate.massPerLength()),
        theta0_(std::atan2(plate.direction.y(), plate.direction.x())) {}

  Vec2 tipDisplacement() {
    Eigen::Vector3d unknowns = Eigen::Vector3d::Zero();
    for (int step = 1; step <= 8; ++step) {
      scale_ = step / 8.0;
      for (int iteration = 0; iteration < 50; ++iteration) {
        const Eigen::Vector3d r = residual(unknowns);
        if (r.norm() < 1e-13) break;
        Eigen::Matrix3d jacobian;
        for (int k = 0; k < 3; ++k) {
          Eigen::Vector3d shifted = unknowns;
          const double h = 1e-7 * std::max(1.0, std::fabs(unknowns[k]));
          shifted[k] += h;
          jacobian.col(k) = (residual(shifted) - r) / h;
        }
        unknowns -= jacobian.partialPivLu().solve(r);
      }
    }
    EXPECT_LT(residual(unknowns).norm(), 1e-10) << "the elastica's shooting did not converge";
    const ElasticaState tip = shoot(unknowns);
    const Vec2 rest = plate_.base + plate_.length * plate_.direction;
    return {tip[0] - rest.x(), tip[1] - rest.y()};
  }

 private:
  ElasticaState shoot(const Eigen::Vector3d& atClamp) const {
    auto rhs = [this](const ElasticaState& y, ElasticaState& dy, double) {
      const double c = std::cos(y[2]), s = std::sin(y[2]);
      const double eps = (y[3] * c + y[4] * s) / ea_;
      const double p = scale_ * kRho * kG * std::max(0.0, level_ - y[1]);
      const double fx = -p * (1.0 + eps) * s, fz = p * (1.0 + eps) * c - scale_ * mass_ * kG;
      dy[0] = (1.0 + eps) * c;
      dy[1] = (1.0 + eps) * s;
      dy[2] = y[5] / ei_;
      dy[3] = -fx;
      dy[4] = -fz;
      dy[5] = -(dy[0] * y[4] - dy[1] * y[3]);
    };
    ElasticaState y{plate_.base.x(), plate_.base.y(), theta0_, atClamp[0], atClamp[1], atClamp[2]};
    boost::numeric::odeint::runge_kutta4<ElasticaState> stepper;
    boost::numeric::odeint::integrate_n_steps(stepper, rhs, y, 0.0, plate_.length / 4000, 4000);
    return y;
  }

  Eigen::Vector3d residual(const Eigen::Vector3d& atClamp) const {
    const ElasticaState tip = shoot(atClamp);
    return {tip[3], tip[4], tip[5] / plate_.length};
  }

  PlateConfig plate_;
  double level_, ei_, ea_, mass_, theta0_;
  double scale_ = 1.0;  ///< share of the water's density and the weight applied
};

StillWater waterTo(double level) {
  StillWater water;
  water.level = level;
  water.density = kRho;
  water.gravity = Vec2(0.0, -kG);
  return water;
}

}  // namespace

TEST(StillWaterStatics, LinearCantileverWetToPartOfItsHeightMatchesTheClosedForm) {
  // q(s) = rho g (H - s) on [0, H], 0 above: w(H) = q0 H^4 / (30 EI), w'(H) = q0 H^3 / (24 EI) and the
  // dry part straight, so w(L) = w(H) + w'(H) (L - H). Hermite elements with consistent loads are
  // nodally exact for this (H = 0.6 m on a node); 1e-10 relative covers the round-off of the solve.
  const double level = 0.6, ei = 1000.0, q0 = kRho * kG * level;
  const double exact = q0 * std::pow(level, 4) / (30.0 * ei) + q0 * std::pow(level, 3) / (24.0 * ei) * 0.4;
  const PlateConfig plate = verticalCantilever(20, BeamTheory::Linear);
  for (const bool positiveSide : {false, true}) {
    StillWater water = waterTo(level);
    water.onPositiveSide = positiveSide;
    const StillWaterDeflection d = deflectionUnderStillWater(plate, 0.0, water);
    ASSERT_EQ(d.arc.size(), 21u);
    // e_n = (0 1) turned +90 degrees = (-1 0); water on the -e_n side pushes along +e_n.
    const double alongNormal = -d.displacement.back().x();
    EXPECT_NEAR(alongNormal, positiveSide ? -exact : exact, 1e-10 * exact);
    EXPECT_DOUBLE_EQ(d.displacement.back().y(), 0.0);  // linear: along e_n only
    EXPECT_EQ(d.passes, 1);
    EXPECT_NEAR(d.netLoad.front(), positiveSide ? -q0 : q0, 1e-12 * q0);  // the clamp does not move
    EXPECT_DOUBLE_EQ(d.netLoad.back(), 0.0);                              // the top is dry
  }
}

TEST(StillWaterStatics, LinearCantileverBetweenTwoWaterLevelsTakesTheNetLoad) {
  // Water to 0.6 m on the -e_n face and to 0.3 m on the +e_n face: the net load is the difference of
  // the two partial-height loads, so the tip deflection is the difference of their closed forms
  // (w(L) = q0 H^4 / (30 EI) + q0 H^3 / (24 EI) (L - H) each; both levels on nodes); 1e-10 relative.
  const double ei = 1000.0;
  const auto tip = [ei](double level) {
    const double q0 = kRho * kG * level;
    return q0 * std::pow(level, 4) / (30.0 * ei) + q0 * std::pow(level, 3) / (24.0 * ei) * (1.0 - level);
  };
  StillWater water = waterTo(0.6);
  water.otherSideLevel = 0.3;
  const StillWaterDeflection d =
      deflectionUnderStillWater(verticalCantilever(20, BeamTheory::Linear), 0.0, water);
  const double exact = tip(0.6) - tip(0.3);
  EXPECT_NEAR(-d.displacement.back().x(), exact, 1e-10 * exact);
  EXPECT_NEAR(d.netLoad.front(), kRho * kG * 0.3, 1e-9);  // 0.6 m against 0.3 m of water at the clamp
  // The same water on both faces: no lateral load, so the co-rotational plate stays straight and only
  // its weight shortens it, by m g L^2 / (2 EA) = 8.175e-7 m (m = 20 kg/m^2, EA = 1.2e8 N/m; linear
  // bar elements with the lumped uniform load are nodally exact, the chord's nonlinearity ~1e-8 of it).
  water.otherSideLevel = 0.6;
  const StillWaterDeflection none =
      deflectionUnderStillWater(verticalCantilever(20, BeamTheory::Corotational), 0.0, water);
  const double shortening = 20.0 * kG / (2.0 * 1.2e8);
  EXPECT_EQ(none.displacement.back().x(), 0.0);
  EXPECT_NEAR(none.displacement.back().y(), -shortening, 1e-6 * shortening);
}

TEST(StillWaterStatics, CorotationalGateMatchesTheExtensibleElastica) {
  // The gate under still water to z = 0.14 m (the water column of the experiment): tip rotation about
  // 0.7 rad. The element is second-order in h (as in CorotationalBeamTest); observed errors 3.9e-5 L
  // with 32 elements and about 1/4 of that with 64. Tolerance 3e-4 L, and halving h must cut the error
  // by at least 3.
  const double level = 0.14;
  const Vec2 exact = HydrostaticElastica(gate(32), level).tipDisplacement();
  // The ODE itself against a separate integration (outside the tree: a fixed-point iteration on the
  // inextensible, weightless elastica, trapezoidal sums on 1600 intervals: tip (0.039193, 0.012320) m),
  // here weightless too; the stretching (strain ~1e-3) moves the tip by ~1e-4 m: tolerance 2e-4 m. The
  // linear beam gives 0.0455 m; the weight (a tension of 4.3 N/m at the clamp) brings 0.0392 to 0.0385 m.
  PlateConfig weightless = gate(32);
  weightless.density = 1e-9;
  const Vec2 weightlessTip = HydrostaticElastica(weightless, level).tipDisplacement();
  EXPECT_NEAR(weightlessTip.x(), 0.039193, 2e-4);
  EXPECT_NEAR(weightlessTip.y(), 0.012320, 2e-4);
  double error[2];
  for (int k = 0; k < 2; ++k) {
    const StillWaterDeflection d = deflectionUnderStillWater(gate(32 << k), 0.0, waterTo(level));
    error[k] = (d.displacement.back() - exact).norm();
    EXPECT_GT(d.passes, 2);  // the pressure does follow the plate's motion
  }
  EXPECT_LT(error[0], 3e-4 * 0.079) << error[0];
  EXPECT_GT(error[0] / error[1], 3.0) << error[0] << " " << error[1];
}
