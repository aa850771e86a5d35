// Unit tests of the interpolation kernels: MLS reproduces the fields its basis spans, SFDI is exact
// for linear fields on a jittered cloud, and the IMLPG_R velocity interpolation reproduces linear
// velocity fields exactly (paper Eqs. 15-16, 21-23). Tolerances are round-off multiples: every
// operation is a small dense solve on O(1)-scaled quantities.
#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <cstdio>
#include <random>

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

/// Textbook MLS (the definition, written independently of MlsShapeFunctions): dynamic-size moment
/// matrix sum_j w_j p_j p_j^T of the nodes within rw, Eigen's LDLT, the order dropped while the
/// smallest pivot is not above 1e-8 times the largest, Shepard weights w_j / sum w at the end.
struct ReferenceMls {
  MlsOrder order = MlsOrder::None;
  std::vector<std::int32_t> nodes;
  std::vector<double> phi, dphiX, dphiZ;
  double pivotRatio = 1.0;     ///< smallest / largest LDL^T pivot of the accepted fit (1 for Shepard)
  double edgeSensitivity = 0;  ///< max_j 1 / (1 - s_j): relative sensitivity of w_j to a change of s_j

  /// Bound of the round-off difference of two evaluations of `value` that sum in different orders:
  /// 1e-13 (a few hundred eps over the ~20-term sums) relative, amplified by the condition of the
  /// fit (~1 / pivot ratio) and by the weights of nodes at the support edge, w ~ (1 - s)^3.
  double roundOff(double value) const {
    return 1e-13 * (1.0 + std::abs(value)) * (1.0 / pivotRatio + edgeSensitivity);
  }
};

Eigen::VectorXd basisVector(const Vec2& q, int terms) {
  Eigen::VectorXd p(terms);
  p(0) = 1.0;
  p(1) = q.x();
  p(2) = q.y();
  if (terms == 6) p.tail(3) << q.x() * q.x(), q.x() * q.y(), q.y() * q.y();
  return p;
}

ReferenceMls referenceMls(MlsBasis basis, const Vec2& x, double rw, const std::vector<Vec2>& points,
                          const std::vector<std::uint8_t>& active) {
  ReferenceMls r;
  std::vector<double> w;
  std::vector<Vec2> q;
  for (std::size_t j = 0; j < points.size(); ++j) {
    const Vec2 d = points[j] - x;
    if (!active[j] || d.norm() >= rw) continue;
    r.nodes.push_back(static_cast<std::int32_t>(j));
    q.push_back(d / rw);
    w.push_back(quarticSpline(d.norm() / rw));
    r.edgeSensitivity = std::max(r.edgeSensitivity, 1.0 / (1.0 - d.norm() / rw));
  }
  const std::size_t n = r.nodes.size();
  if (n == 0) return r;
  r.phi.assign(n, 0.0);
  r.dphiX.assign(n, 0.0);
  r.dphiZ.assign(n, 0.0);
  for (int order = static_cast<int>(basis); order >= 1; --order) {
    const int terms = order == 2 ? 6 : 3;
    if (n < static_cast<std::size_t>(terms)) continue;
    Eigen::MatrixXd moment = Eigen::MatrixXd::Zero(terms, terms);
    for (std::size_t k = 0; k < n; ++k)
      moment += w[k] * basisVector(q[k], terms) * basisVector(q[k], terms).transpose();
    const Eigen::LDLT<Eigen::MatrixXd> ldlt(moment);
    if (ldlt.info() != Eigen::Success || !(ldlt.vectorD().minCoeff() > 1e-8 * ldlt.vectorD().maxCoeff()))
      continue;
    r.pivotRatio = ldlt.vectorD().minCoeff() / ldlt.vectorD().maxCoeff();
    const Eigen::MatrixXd c = ldlt.solve(Eigen::MatrixXd::Identity(terms, 3));
    for (std::size_t k = 0; k < n; ++k) {
      const Eigen::VectorXd p = basisVector(q[k], terms);
      r.phi[k] = w[k] * p.dot(c.col(0));
      r.dphiX[k] = w[k] * p.dot(c.col(1)) / rw;
      r.dphiZ[k] = w[k] * p.dot(c.col(2)) / rw;
    }
    r.order = static_cast<MlsOrder>(order);
    return r;
  }
  // Shepard: d/dx of w_j / sum w, with dw_j/dx = w'(s) (x - x_j) / (rw |x - x_j|).
  double sum = 0.0;
  Vec2 sumGrad = Vec2::Zero();
  std::vector<Vec2> grad(n, Vec2::Zero());
  for (std::size_t k = 0; k < n; ++k) {
    const double s = q[k].norm();
    if (s > 0.0) grad[k] = (-12.0 * s + 24.0 * s * s - 12.0 * s * s * s) * (-q[k]) / (rw * s);
    sum += w[k];
    sumGrad += grad[k];
  }
  for (std::size_t k = 0; k < n; ++k) {
    r.phi[k] = w[k] / sum;
    r.dphiX[k] = (grad[k].x() * sum - w[k] * sumGrad.x()) / (sum * sum);
    r.dphiZ[k] = (grad[k].y() * sum - w[k] * sumGrad.y()) / (sum * sum);
  }
  r.order = MlsOrder::Shepard;
  return r;
}

/// A disordered cloud of `count` points: uniform in the unit square, or (with `lineNoise` >= 0)
/// on the line z = 0.5 + 0.3 (x - 0.5) moved by up to lineNoise across it (0: exactly collinear).
std::vector<Vec2> randomCloud(std::mt19937& rng, int count, double lineNoise) {
  std::uniform_real_distribution<double> u(0.0, 1.0), v(-1.0, 1.0);
  std::vector<Vec2> points;
  for (int k = 0; k < count; ++k) {
    const double x = u(rng);
    points.push_back(lineNoise < 0.0 ? Vec2(x, u(rng)) : Vec2(x, 0.5 + 0.3 * (x - 0.5) + lineNoise * v(rng)));
  }
  return points;
}

/// Compares MlsShapeFunctions with the reference at `x` (all nodes as candidates); returns the order.
MlsOrder expectMatchesReference(MlsBasis basis, const Vec2& x, double rw, const std::vector<Vec2>& points,
                                const std::vector<std::uint8_t>& active) {
  std::vector<std::int32_t> all(points.size());
  for (std::size_t j = 0; j < all.size(); ++j) all[j] = static_cast<std::int32_t>(j);
  MlsShapeFunctions mls(basis);
  MlsResult r;
  mls.evaluate(x, rw, all.data(), all.data() + all.size(), points, true, r, active.data());
  const ReferenceMls ref = referenceMls(basis, x, rw, points, active);
  EXPECT_EQ(r.order, ref.order) << "at " << x.transpose();
  EXPECT_EQ(r.nodes, ref.nodes) << "at " << x.transpose();
  if (r.order != ref.order || r.nodes != ref.nodes) return r.order;
  EXPECT_EQ(r.local, r.nodes);  // all nodes are the candidates, in order
  for (std::size_t k = 0; k < r.nodes.size(); ++k) {
    EXPECT_NEAR(r.phi[k], ref.phi[k], ref.roundOff(ref.phi[k]));
    EXPECT_NEAR(r.dphiX[k] * rw, ref.dphiX[k] * rw, ref.roundOff(ref.dphiX[k] * rw));  // rw dPhi: O(1)
    EXPECT_NEAR(r.dphiZ[k] * rw, ref.dphiZ[k] * rw, ref.roundOff(ref.dphiZ[k] * rw));
  }
  return r.order;
}

}  // namespace

TEST(Kernels, WeightsVanishAtTheSupportAndAreOneAtTheCentre) {
  EXPECT_DOUBLE_EQ(quarticSpline(0.0), 1.0);
  EXPECT_NEAR(quarticSpline(1.0 - 1e-12), 0.0, 1e-10);
  EXPECT_DOUBLE_EQ(cubicSpline(0.0), 2.0 / 3.0);
  EXPECT_NEAR(cubicSpline(0.5), 1.0 / 6.0, 1e-15);  // both branches meet at s = 1/2
  EXPECT_NEAR(truncatedGaussian(0.0, 2.0), 1.0, 1e-15);
  EXPECT_NEAR(truncatedGaussian(1.0 - 1e-12, 2.0), 0.0, 1e-10);
}

TEST(Kernels, StencilWeightsInLanesEqualTheOneAtATimeKernelsBitForBit) {
  // cubicSplinesOfSquaredDistances and truncatedGaussiansOfSquaredDistances (Kernels.cpp, SIMD
  // lanes) against cubicSpline(sqrt(d2) / r) and truncatedGaussian(sqrt(d2) / r, alpha): exactly
  // equal, over random distances and the points where the kernels branch (s = 0, 1/2, 1, beyond),
  // at lengths that leave lane remainders.
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(0.0, 1.2);
  const double radius = 0.105, alpha = 2.0, tail = gaussianTail(alpha);
  for (const std::size_t n : {std::size_t{1}, std::size_t{7}, std::size_t{21}, std::size_t{64}}) {
    std::vector<double> d2(n), spline(n), gaussian(n);
    for (double& v : d2) {
      const double s = u(rng);
      v = s * radius * s * radius;
    }
    const std::vector<double> special{0.0, 0.25 * radius * radius, radius * radius, 1.44 * radius * radius};
    for (std::size_t k = 0; k < std::min(n, special.size()); ++k) d2[k] = special[k];
    cubicSplinesOfSquaredDistances(d2.data(), n, radius, spline.data());
    truncatedGaussiansOfSquaredDistances(d2.data(), n, radius, alpha, tail, gaussian.data());
    for (std::size_t k = 0; k < n; ++k) {
      const double s = std::sqrt(d2[k]) / radius;
      ASSERT_EQ(spline[k], cubicSpline(s)) << "s = " << s;
      ASSERT_EQ(gaussian[k], truncatedGaussian(s, alpha, tail)) << "s = " << s;
    }
  }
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

TEST(Mls, MatchesTheTextbookReferenceOnRandomCloudsWithInactiveNodes) {
  // Disordered clouds of 12-60 points, a quarter of them inactive, supports holding 0 to ~30 nodes
  // (many truncated by the cloud's edge, some with pivot ratios near the 1e-8 limit): the order and
  // the nodes agree exactly, shape functions and gradients to round-off (ReferenceMls::roundOff:
  // ~1e-12 for a well-conditioned fit, more for the near-singular accepted ones).
  std::mt19937 rng(2024);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::bernoulli_distribution inactive(0.25);
  int counts[4] = {0, 0, 0, 0};  // None, Shepard, Linear, Quadratic
  for (int cloud = 0; cloud < 60; ++cloud) {
    const std::vector<Vec2> points = randomCloud(rng, 12 + cloud % 49, -1.0);
    std::vector<std::uint8_t> active(points.size());
    for (auto& a : active) a = inactive(rng) ? 0 : 1;
    for (int e = 0; e < 10; ++e) {
      const Vec2 x(u(rng), u(rng));
      const double rw = 0.1 + 0.3 * u(rng);
      for (MlsBasis basis : {MlsBasis::Linear, MlsBasis::Quadratic})
        ++counts[static_cast<int>(expectMatchesReference(basis, x, rw, points, active)) + 1];
    }
  }
  for (int c : counts) EXPECT_GT(c, 0);  // every order (and the empty support) was exercised
}

TEST(Mls, NearlyCollinearNodesFallBackToShepardLikeTheReference) {
  // Nodes on a line: exactly collinear or within 1e-9 of it, the linear moment matrix has a pivot
  // ratio of ~(1e-9 / rw)^2 << 1e-8 and both bases drop to Shepard; within 1e-2 of it (ratio
  // ~1e-3) the linear fit holds. The order and the values follow the reference (to round-off).
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (double noise : {0.0, 1e-9, 1e-2}) {
    const std::vector<Vec2> points = randomCloud(rng, 40, noise);
    const std::vector<std::uint8_t> active(points.size(), 1);
    for (int e = 0; e < 20; ++e) {
      const double t = 0.2 + 0.6 * u(rng);
      const Vec2 x(t, 0.5 + 0.3 * (t - 0.5));
      const MlsOrder linear = expectMatchesReference(MlsBasis::Linear, x, 0.2, points, active);
      const MlsOrder quadratic = expectMatchesReference(MlsBasis::Quadratic, x, 0.2, points, active);
      EXPECT_EQ(linear, noise < 1e-6 ? MlsOrder::Shepard : MlsOrder::Linear) << "noise " << noise;
      if (noise < 1e-6) {
        EXPECT_EQ(quadratic, MlsOrder::Shepard);
      }
    }
  }
}

TEST(Mls, LinearBasisReproducesLinearFieldsAndSumsToOneOnRandomClouds) {
  // Analytic reference: sum Phi_j = 1, sum Phi_j f_j = f(x) and sum dPhi_j f_j = grad f for linear
  // f wherever the linear fit holds (1e-11: round-off of O(1)-scaled small solves).
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const std::vector<Vec2> points = randomCloud(rng, 400, -1.0);
  std::vector<std::int32_t> all(points.size());
  for (std::size_t j = 0; j < all.size(); ++j) all[j] = static_cast<std::int32_t>(j);
  MlsShapeFunctions mls(MlsBasis::Linear);
  MlsResult r;
  int fits = 0;
  for (int e = 0; e < 200; ++e) {
    const Vec2 x(0.1 + 0.8 * u(rng), 0.1 + 0.8 * u(rng));
    mls.evaluate(x, 0.12, all.data(), all.data() + all.size(), points, true, r);
    if (r.order != MlsOrder::Linear) continue;
    ++fits;
    double sum = 0.0, value = 0.0, gx = 0.0, gz = 0.0;
    for (std::size_t k = 0; k < r.nodes.size(); ++k) {
      const double f = linearField(points[static_cast<std::size_t>(r.nodes[k])]);
      sum += r.phi[k];
      value += r.phi[k] * f;
      gx += r.dphiX[k] * f;
      gz += r.dphiZ[k] * f;
    }
    EXPECT_NEAR(sum, 1.0, 1e-11);
    EXPECT_NEAR(value, linearField(x), 1e-11);
    EXPECT_NEAR(gx, -2.0, 1e-9);  // dPhi ~ 1/rw: the gradient sums carry rw^-1 round-off
    EXPECT_NEAR(gz, 5.0, 1e-9);
  }
  EXPECT_GT(fits, 150);
}

TEST(Mls, GatheredCandidatesGiveTheSameShapeFunctionsAsSinglePointEvaluation) {
  // The Rankine-circle path: candidates gathered once at a centre, evaluated at centre + offset,
  // equal the direct evaluation at that point (offsets differ by round-off only), inactive nodes
  // left out of both (the reference's node list has active nodes only).
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const std::vector<Vec2> points = randomCloud(rng, 300, -1.0);
  std::vector<std::uint8_t> active(points.size());
  for (auto& a : active) a = u(rng) < 0.8 ? 1 : 0;
  std::vector<std::int32_t> all(points.size());
  for (std::size_t j = 0; j < all.size(); ++j) all[j] = static_cast<std::int32_t>(j);
  for (MlsBasis basis : {MlsBasis::Linear, MlsBasis::Quadratic}) {
    MlsShapeFunctions mls(basis);
    MlsCandidates gathered;
    MlsResult direct, shifted;
    for (int e = 0; e < 50; ++e) {
      const Vec2 centre(u(rng), u(rng));
      MlsShapeFunctions::gather(centre, all.data(), all.data() + all.size(), points, gathered, active.data());
      for (int k = 0; k < 8; ++k) {
        const Vec2 offset = 0.03 * Vec2(std::cos(0.25 * pi * k), std::sin(0.25 * pi * k));
        mls.evaluate(centre + offset, 0.13, all.data(), all.data() + all.size(), points, true, direct,
                     active.data());
        mls.evaluate(gathered, offset, 0.13, true, shifted);
        ASSERT_EQ(shifted.order, direct.order);
        ASSERT_EQ(shifted.nodes, direct.nodes);
        ASSERT_EQ(shifted.local, direct.local);
        const ReferenceMls ref = referenceMls(basis, centre + offset, 0.13, points, active);  // tolerances
        ASSERT_EQ(direct.nodes, ref.nodes);
        for (std::size_t m = 0; m < direct.nodes.size(); ++m) {
          EXPECT_NEAR(shifted.phi[m], direct.phi[m], ref.roundOff(direct.phi[m]));
          EXPECT_NEAR(0.13 * shifted.dphiX[m], 0.13 * direct.dphiX[m], ref.roundOff(0.13 * direct.dphiX[m]));
          EXPECT_NEAR(0.13 * shifted.dphiZ[m], 0.13 * direct.dphiZ[m], ref.roundOff(0.13 * direct.dphiZ[m]));
        }
      }
    }
  }
}

TEST(Mls, CircleFitsTogetherEqualTheSeparateEvaluationsBitForBit) {
  // fitLinearAt (the K circle points of a pressure row at once, every candidate in every lane)
  // against evaluate() at each point (its support compacted): the same shape functions, exactly,
  // and exact zeros for the candidates outside a point's support. The clouds are sparse enough
  // (about 2 to 9 nodes in a support) that some points fall back, where fitLinearAt must refuse.
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const MlsShapeFunctions mls(MlsBasis::Linear);
  MlsCandidates gathered;
  MlsResult single;
  MlsPointFits together;
  int compared = 0, refused = 0;
  for (int cloud = 0; cloud < 40; ++cloud) {
    const std::vector<Vec2> points = randomCloud(rng, 60 + 10 * (cloud % 8), -1.0);
    std::vector<std::int32_t> all(points.size());
    for (std::size_t j = 0; j < all.size(); ++j) all[j] = static_cast<std::int32_t>(j);
    const Vec2 centre(0.3 + 0.4 * u(rng), 0.3 + 0.4 * u(rng));
    MlsShapeFunctions::gather(centre, all.data(), all.data() + all.size(), points, gathered);
    const int K = 4 + 4 * (cloud % 2);
    std::vector<Vec2> offsets;
    for (int k = 0; k < K; ++k) offsets.push_back(0.05 * Vec2(std::cos(2.0 * pi * k / K), std::sin(2.0 * pi * k / K)));
    const double rw = 0.1 + 0.002 * cloud;
    bool allLinear = true;
    std::vector<std::vector<double>> phiOfPoint(offsets.size(), std::vector<double>(gathered.count, 0.0));
    for (std::size_t k = 0; k < offsets.size(); ++k) {
      mls.evaluate(gathered, offsets[k], rw, false, single);
      allLinear = allLinear && single.order == MlsOrder::Linear;
      for (std::size_t m = 0; m < single.nodes.size(); ++m)
        phiOfPoint[k][static_cast<std::size_t>(single.local[m])] = single.phi[m];
    }
    const bool accepted = mls.fitLinearAt(gathered, offsets.data(), offsets.size(), rw, together);
    ASSERT_EQ(accepted, allLinear) << "cloud " << cloud;
    if (!accepted) {
      ++refused;
      continue;
    }
    ASSERT_EQ(together.points, offsets.size());
    ASSERT_EQ(together.count, gathered.count);
    for (std::size_t k = 0; k < offsets.size(); ++k)
      for (std::size_t j = 0; j < gathered.count; ++j) {
        ASSERT_EQ(together.phi[j * offsets.size() + k], phiOfPoint[k][j]) << "cloud " << cloud << " point " << k;
        ++compared;
      }
  }
  EXPECT_GT(compared, 5000);  // most clouds fit linearly at every point ...
  EXPECT_GT(refused, 0);      // ... and some do not, so the refusal is exercised
  EXPECT_FALSE(MlsShapeFunctions(MlsBasis::Quadratic)
                   .fitLinearAt(gathered, std::vector<Vec2>(4, Vec2::Zero()).data(), 4, 0.2, together));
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

/// An SFDI stencil given as offsets from the particle at the origin, with values f_j, for the
/// conditioning tests.
struct OffsetStencil {
  std::vector<Vec2> points{Vec2::Zero()};  ///< the particle first
  std::vector<double> f{0.0};
  std::vector<std::int32_t> list{0};

  void add(const Vec2& d, double value) {
    list.push_back(static_cast<std::int32_t>(points.size()));
    points.push_back(d);
    f.push_back(value);
  }
  bool gradient(const SfdiGradient& sfdi, Vec2& g, bool& oneDirection) const {
    const auto all = [](std::size_t) { return true; };
    return sfdi.gradient(points[0], f[0], list.data(), list.data() + list.size(), points, f, all, g, nullptr,
                         &oneDirection);
  }
  /// The moment matrix sum_j w_j d d^T / |d|^2 (the definition, written out here).
  Eigen::Matrix2d moments(const SfdiGradient& sfdi) const {
    Eigen::Matrix2d m = Eigen::Matrix2d::Zero();
    for (std::size_t j = 1; j < points.size(); ++j) {
      const double r = points[j].norm();
      if (r < sfdi.radius()) m += sfdi.weight(r) / (r * r) * points[j] * points[j].transpose();
    }
    return m;
  }
};

TEST(Sfdi, LatticeSurfaceAndCornerStencilsAreSolvedInFull) {
  // A flat surface (only the rows below) and a corner (below and left) of a unit lattice at support
  // 2.1 dx: eigenvalue ratios 0.19 and 0.094, above the 0.02 threshold, so the full gradient of a
  // linear field is returned exactly (round-off of O(1) sums).
  const double dx = 0.05;
  const SfdiGradient sfdi(2.1 * dx);
  for (const bool corner : {false, true}) {
    OffsetStencil s;
    for (int i = -3; i <= 3; ++i)
      for (int j = -3; j < 0; ++j)
        if (!corner || i <= 0) s.add(Vec2(i * dx, j * dx), linearField(Vec2(i * dx, j * dx)) - 3.0);
    Vec2 g;
    bool oneDirection = true;
    ASSERT_TRUE(s.gradient(sfdi, g, oneDirection));
    EXPECT_FALSE(oneDirection) << (corner ? "corner" : "flat surface");
    EXPECT_NEAR(g.x(), -2.0, 1e-9);
    EXPECT_NEAR(g.y(), 5.0, 1e-9);
  }
}

TEST(Sfdi, NearlyCollinearStencilKeepsTheProjectionOfTheGradientOnItsPrincipalDirection) {
  // Neighbours along a line at 30 deg with offsets across it of at most 1e-3 dx (a thin sheet):
  // for a linear field c = M G, so the kept component is exactly v (v . G) with v M's principal
  // eigenvector, computed here independently by Eigen. The component across is dropped.
  const double dx = 0.05;
  const SfdiGradient sfdi(2.1 * dx);
  const Vec2 along(std::cos(pi / 6), std::sin(pi / 6)), across(-along.y(), along.x());
  OffsetStencil s;
  const double offsets[] = {-1.8, -1.0, -0.4, 0.7, 1.5};
  const double wobble[] = {1e-3, -5e-4, 8e-4, -1e-3, 2e-4};
  for (int k = 0; k < 5; ++k) {
    const Vec2 d = (offsets[k] * along + wobble[k] * across) * dx;
    s.add(d, linearField(d) - 3.0);
  }
  Vec2 g;
  bool oneDirection = false;
  ASSERT_TRUE(s.gradient(sfdi, g, oneDirection));
  EXPECT_TRUE(oneDirection);
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(s.moments(sfdi));
  const Vec2 v = eig.eigenvectors().col(1);
  const Vec2 expected = v * v.dot(Vec2(-2.0, 5.0));
  EXPECT_NEAR(g.x(), expected.x(), 1e-9);
  EXPECT_NEAR(g.y(), expected.y(), 1e-9);
  EXPECT_NEAR(g.dot(across), 0.0, 1e-2);  // v is within 1e-3 rad of the line
}

TEST(Sfdi, NearlyCollinearStencilDoesNotAmplifyValueDifferences) {
  // The thin-sheet kick: a surface particle (f = 0) with two particles below it whose directions
  // differ by 0.5 deg and whose pressures differ (1000 and 1200 Pa; eigenvalue ratio 9e-6). The
  // full 2 x 2 solve (a threshold of 1e-12) returns 4.6e5 Pa/m, nearly all of it sideways: 1.1 m/s
  // in one step of 2.5 ms. With one direction kept the gradient is bounded by the largest
  // difference over the nearest distance (2.4e4 Pa/m) and points down the two neighbours.
  const double dx = 0.05;
  const SfdiGradient sfdi(2.1 * dx);
  OffsetStencil s;
  const double a1 = -pi / 2 - 0.25 * pi / 180, a2 = -pi / 2 + 0.25 * pi / 180;
  s.add(Vec2(std::cos(a1), std::sin(a1)) * dx, 1000.0);
  s.add(Vec2(std::cos(a2), std::sin(a2)) * 1.5 * dx, 1200.0);
  Vec2 g;
  bool oneDirection = false;
  ASSERT_TRUE(s.gradient(sfdi, g, oneDirection));
  EXPECT_TRUE(oneDirection);
  EXPECT_LE(g.norm(), 1200.0 / dx);
  EXPECT_LT(g.y(), 0.0);  // pressure rises downwards: the gradient points down
  EXPECT_LT(std::abs(g.x()), 0.01 * std::abs(g.y()));
  const SfdiGradient fullSolve(2.1 * dx, SfdiWeight::CubicSpline, 2.0, 1e-12);
  ASSERT_TRUE(s.gradient(fullSolve, g, oneDirection));
  EXPECT_FALSE(oneDirection);
  EXPECT_GT(g.norm(), 10.0 * 1200.0 / dx);
}

TEST(Sfdi, ExactlyCollinearStencilGivesTheComponentAlongIt) {
  // All neighbours on the x axis: the x gradient is determined, z is not (it was dropped whole).
  const double dx = 0.05;
  const SfdiGradient sfdi(2.1 * dx);
  OffsetStencil s;
  for (const double x : {-2.0, -1.0, 1.0, 2.0}) s.add(Vec2(x * dx, 0.0), linearField(Vec2(x * dx, 0.0)) - 3.0);
  Vec2 g;
  bool oneDirection = false;
  ASSERT_TRUE(s.gradient(sfdi, g, oneDirection));
  EXPECT_TRUE(oneDirection);
  EXPECT_NEAR(g.x(), -2.0, 1e-9);
  EXPECT_EQ(g.y(), 0.0);
}

TEST(Sfdi, EmptyStencilIsDegenerate) {
  const SfdiGradient sfdi(0.1);
  OffsetStencil s;
  s.add(Vec2(0.5, 0.0), 1.0);  // outside the support
  Vec2 g(1.0, 1.0);
  bool oneDirection = false;
  EXPECT_FALSE(s.gradient(sfdi, g, oneDirection));
  EXPECT_EQ(g, Vec2::Zero());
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

TEST(VelocityInterpolation, EverySmoothingShareReproducesLinearFieldsExactly) {
  const double dx = 0.05;
  Cloud cloud(dx, 0.3, 3.0 * dx);
  const auto field = [](const Vec2& x) { return Vec2(-0.1 + 0.8 * x.x() + 0.6 * x.y(), 0.5 - 1.1 * x.x()); };
  std::vector<Vec2> u(cloud.points.size());
  for (std::size_t i = 0; i < u.size(); ++i) u[i] = field(cloud.points[i]);
  const auto all = [](std::size_t) { return true; };
  for (double smoothing : {0.0, 0.5}) {
    VelocityInterpolation interpolation(2.1 * dx, 2.0);
    for (std::size_t i = 0; i < cloud.points.size(); i += 3) {
      const Vec2 target = cloud.points[i] + Vec2(-0.04 * dx, 0.05 * dx);
      const Vec2 v = interpolation.interpolate(target, i, cloud.neighbours.begin(i), cloud.neighbours.end(i),
                                               cloud.points, u, all);
      EXPECT_NEAR((v - field(target)).norm(), 0.0, 1e-10)
          << "s = " << smoothing << " at " << target.transpose();
    }
  }
}

TEST(VelocityInterpolation, TheTaylorStepDoesNotSmoothACurvedField) {
  // u = (x^2, z^2) / L, displaced by a few hundredths of dx as in an IMLPG_R step: the Shepard average
  // of Eq. 23 errs by O(h^2 u'') (h = 2.1 dx), the Taylor step (smoothing 0) by O(|d| h u'') with
  // |d| = 0.05 dx. The ratio of their mean errors is about |d| / h ~ 0.02; 0.2 leaves room for the
  // jitter of the cloud, and the smoothed error must itself be of the expected size (not ~0).
  const double dx = 0.05;
  Cloud cloud(dx, 0.3, 3.0 * dx);
  const auto field = [](const Vec2& x) { return Vec2(x.x() * x.x(), x.y() * x.y()); };
  std::vector<Vec2> u(cloud.points.size());
  for (std::size_t i = 0; i < u.size(); ++i) u[i] = field(cloud.points[i]);
  const auto all = [](std::size_t) { return true; };
  const VelocityInterpolation interpolation(2.1 * dx, 2.0);
  double paperError = 0.0, taylorError = 0.0;
  int count = 0;
  for (std::size_t i = 0; i < cloud.points.size(); ++i) {
    const Vec2& r = cloud.points[i];
    if (r.x() < 0.25 || r.x() > 0.75 || r.y() < 0.25 || r.y() > 0.75) continue;  // full supports only
    const Vec2 target = r + Vec2(0.03 * dx, -0.04 * dx);
    const auto at = [&](double smoothing) {
      return interpolation.interpolate(target, i, cloud.neighbours.begin(i), cloud.neighbours.end(i),
                                       cloud.points, u, all, smoothing);
    };
    paperError += (at(1.0) - field(target)).norm();
    taylorError += (at(0.0) - field(target)).norm();
    ++count;
  }
  ASSERT_GT(count, 50);
  paperError /= count;
  taylorError /= count;
  EXPECT_GT(paperError, 0.1 * dx * dx);  // O(h^2): the smoothing is really there
  EXPECT_LT(taylorError, 0.2 * paperError);
  std::printf("mean error on u = (x^2, z^2): smoothed %.3g, Taylor %.3g\n", paperError, taylorError);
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
