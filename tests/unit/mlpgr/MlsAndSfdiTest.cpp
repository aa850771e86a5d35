// Unit tests of the interpolation kernels: MLS reproduces the fields its basis spans, SFDI is exact
// for linear fields on a jittered cloud, and the IMLPG_R velocity interpolation reproduces linear
// velocity fields exactly (paper Eqs. 15-16, 21-23). Tolerances are round-off multiples: every
// operation is a small dense solve on O(1)-scaled quantities.
#include <gtest/gtest.h>

#include "CloudFixtures.hpp"
#include "mlpgr/Kernels.hpp"
#include "mlpgr/MlsShapeFunctions.hpp"
#include "mlpgr/PressureEquation.hpp"
#include "mlpgr/SfdiGradient.hpp"
#include "mlpgr/VelocityInterpolation.hpp"
#include "particles/CellList.hpp"

using namespace mlpgr;
using namespace mlpgr::method;

namespace {

double linearField(const Vec2& x) { return 3.0 - 2.0 * x.x() + 5.0 * x.y(); }
double quadraticField(const Vec2& x) {
  return 1.0 + x.x() - x.y() + 2.0 * x.x() * x.x() - 3.0 * x.x() * x.y() + 0.5 * x.y() * x.y();
}

struct Cloud {
  std::vector<Vec2> points;
  particles::CellList cells;
  particles::NeighbourList neighbours;
  Cloud(double dx, double jitter, double radius) : points(testclouds::jitteredSquare(dx, jitter, 11)) {
    cells.build(points, radius);
    neighbours.build(cells, radius);
  }
};

}  // namespace

TEST(Kernels, WeightsVanishAtTheSupportAndAreOneAtTheCentre) {
  EXPECT_DOUBLE_EQ(quarticSpline(0.0), 1.0);
  EXPECT_NEAR(quarticSpline(1.0 - 1e-12), 0.0, 1e-10);
  EXPECT_DOUBLE_EQ(cubicSpline(0.0), 2.0 / 3.0);
  EXPECT_NEAR(cubicSpline(0.5), 1.0 / 6.0, 1e-15);  // both branches meet at s = 1/2
  EXPECT_NEAR(truncatedGaussian(0.0, 2.0), 1.0, 1e-15);
  EXPECT_NEAR(truncatedGaussian(1.0 - 1e-12, 2.0), 0.0, 1e-10);
}

TEST(Mls, ReproducesLinearFieldsWithBothBasesOnAJitteredCloud) {
  const double dx = 0.05;
  Cloud cloud(dx, 0.3, 3.0 * dx);
  std::vector<double> f(cloud.points.size());
  for (std::size_t i = 0; i < f.size(); ++i) f[i] = linearField(cloud.points[i]);
  for (MlsBasis basis : {MlsBasis::Linear, MlsBasis::Quadratic}) {
    MlsShapeFunctions mls(basis);
    MlsResult r;
    for (std::size_t i = 0; i < cloud.points.size(); i += 7) {
      const Vec2 x = cloud.points[i] + Vec2(0.2 * dx, -0.1 * dx);
      mls.evaluate(x, 2.6 * dx, cloud.neighbours.begin(i), cloud.neighbours.end(i), cloud.points, true, r);
      ASSERT_NE(r.order, MlsOrder::None);
      double value = 0.0, gx = 0.0, gz = 0.0, sum = 0.0;
      for (std::size_t k = 0; k < r.nodes.size(); ++k) {
        value += r.phi[k] * f[static_cast<std::size_t>(r.nodes[k])];
        gx += r.dphiX[k] * f[static_cast<std::size_t>(r.nodes[k])];
        gz += r.dphiZ[k] * f[static_cast<std::size_t>(r.nodes[k])];
        sum += r.phi[k];
      }
      EXPECT_NEAR(sum, 1.0, 1e-11);
      EXPECT_NEAR(value, linearField(x), 1e-10);
      if (r.order != MlsOrder::Shepard) {
        EXPECT_NEAR(gx, -2.0, 1e-8);
        EXPECT_NEAR(gz, 5.0, 1e-8);
      }
    }
  }
}

TEST(Mls, QuadraticBasisReproducesQuadraticFields) {
  const double dx = 0.05;
  Cloud cloud(dx, 0.2, 3.0 * dx);
  MlsShapeFunctions mls(MlsBasis::Quadratic);
  MlsResult r;
  for (std::size_t i = 0; i < cloud.points.size(); i += 5) {
    const Vec2 x = cloud.points[i];
    mls.evaluate(x, 2.6 * dx, cloud.neighbours.begin(i), cloud.neighbours.end(i), cloud.points, false, r);
    ASSERT_EQ(r.order, MlsOrder::Quadratic) << "at " << x.transpose();
    double value = 0.0;
    for (std::size_t k = 0; k < r.nodes.size(); ++k)
      value += r.phi[k] * quadraticField(cloud.points[static_cast<std::size_t>(r.nodes[k])]);
    EXPECT_NEAR(value, quadraticField(x), 1e-10);
  }
}

TEST(Mls, FallsBackToShepardOnCollinearNodes) {
  std::vector<Vec2> line;
  for (int i = 0; i < 10; ++i) line.push_back(Vec2(0.1 * i, 0.0));
  std::vector<std::int32_t> all(10);
  for (int i = 0; i < 10; ++i) all[static_cast<std::size_t>(i)] = i;
  MlsShapeFunctions mls(MlsBasis::Quadratic);
  MlsResult r;
  mls.evaluate(Vec2(0.45, 0.0), 0.26, all.data(), all.data() + all.size(), line, false, r);
  EXPECT_EQ(r.order, MlsOrder::Shepard);
  double sum = 0.0;
  for (double p : r.phi) sum += p;
  EXPECT_NEAR(sum, 1.0, 1e-14);
}

TEST(Sfdi, ExactForLinearFieldsOnAJitteredCloudAndMpgZeroForConstants) {
  const double dx = 0.05;
  Cloud cloud(dx, 0.3, 3.0 * dx);
  std::vector<double> f(cloud.points.size()), c(cloud.points.size(), 4.0);
  for (std::size_t i = 0; i < f.size(); ++i) f[i] = linearField(cloud.points[i]);
  SfdiGradient sfdi(2.1 * dx);
  const auto all = [](std::size_t) { return true; };
  for (std::size_t i = 0; i < cloud.points.size(); ++i) {
    Vec2 g, gm;
    ASSERT_TRUE(sfdi.gradient(cloud.points[i], f[i], cloud.neighbours.begin(i), cloud.neighbours.end(i),
                              cloud.points, f, all, g, &gm));
    EXPECT_NEAR(g.x(), -2.0, 1e-9);
    EXPECT_NEAR(g.y(), 5.0, 1e-9);
    sfdi.gradient(cloud.points[i], c[i], cloud.neighbours.begin(i), cloud.neighbours.end(i), cloud.points, c,
                  all, g, &gm);
    EXPECT_NEAR(gm.norm(), 0.0, 1e-12);  // min over neighbours of a constant is the constant
  }
}

TEST(VelocityInterpolation, ReproducesLinearVelocityFieldsExactly) {
  const double dx = 0.05;
  Cloud cloud(dx, 0.3, 3.0 * dx);
  const auto field = [](const Vec2& x) {
    return Vec2(0.3 + 1.5 * x.x() - 0.7 * x.y(), -0.2 + 0.4 * x.x() + 2.0 * x.y());
  };
  std::vector<Vec2> u(cloud.points.size());
  for (std::size_t i = 0; i < u.size(); ++i) u[i] = field(cloud.points[i]);
  VelocityInterpolation interpolation(2.1 * dx, 2.0);
  const auto all = [](std::size_t) { return true; };
  for (std::size_t i = 0; i < cloud.points.size(); i += 3) {
    const Vec2 target = cloud.points[i] + Vec2(0.03 * dx, -0.02 * dx);
    const Vec2 v = interpolation.interpolate(target, i, cloud.neighbours.begin(i), cloud.neighbours.end(i),
                                             cloud.points, u, all);
    EXPECT_NEAR((v - field(target)).norm(), 0.0, 1e-10) << "at " << target.transpose();
  }
}

TEST(ViscousLaplacian, CircleAverageLaplacianIsExactForQuadraticFieldsWithTheQuadraticBasis) {
  // The viscous term nu lap u (Eq. 7) uses the pressure row's operator (4/R^2)[(1/K) sum_k u(x_k) -
  // u(x_i)]: with an MLS basis that reproduces quadratics, exact for u = (x^2 + z, x z) (lap = (2, 0)).
  const double dx = 0.05;
  Cloud cloud(dx, 0.2, 3.2 * dx);
  particles::ParticleSet set;
  for (const Vec2& p : cloud.points) set.add(p, particles::Kind::Inner);
  std::vector<Vec2> u(set.size());
  for (std::size_t i = 0; i < u.size(); ++i)
    u[i] = Vec2(set.position[i].x() * set.position[i].x() + set.position[i].y(),
                set.position[i].x() * set.position[i].y());
  PressureEquationSettings settings;
  settings.basis = MlsBasis::Quadratic;
  settings.mlsSupport = 2.6;
  PressureEquation equation(settings);
  std::vector<Vec2> lap;
  equation.laplacian(set, set.position, u, cloud.neighbours, dx, lap);
  int checked = 0;
  for (std::size_t i = 0; i < set.size(); ++i) {
    const Vec2& r = set.position[i];
    if (r.x() < 0.2 || r.x() > 0.8 || r.y() < 0.2 || r.y() > 0.8) continue;  // full supports only
    EXPECT_NEAR(lap[i].x(), 2.0, 1e-6) << "at " << r.transpose();
    EXPECT_NEAR(lap[i].y(), 0.0, 1e-6) << "at " << r.transpose();
    ++checked;
  }
  EXPECT_GT(checked, 100);
}
