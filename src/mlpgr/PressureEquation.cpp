#include "mlpgr/PressureEquation.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

#include "core/Error.hpp"

namespace mlpgr::method {

using particles::Kind;

struct PressureEquation::RowWork {
  MlsCandidates candidates;  ///< the row's candidates, gathered once for the K + 1 evaluations
  MlsResult mls;
  MlsPointFits circleFits;          ///< the K circle points' linear fits, computed together
  std::vector<Vec2> circlePoints;   ///< R e_k [m]
  std::vector<double> circleUx, circleUz;  ///< u* interpolated at the circle points [m/s]
  std::vector<double> coef;
  double rhs = 0.0;
  std::size_t lowerOrder = 0, shepard = 0, empty = 0;

  void count(const MlsResult& r, MlsBasis basis) {
    if (r.order == MlsOrder::None) {
      ++empty;
    } else if (r.order == MlsOrder::Shepard) {
      ++shepard;
    } else if (static_cast<int>(r.order) < static_cast<int>(basis)) {
      ++lowerOrder;
    }
  }
};

namespace {

/// The calling thread's row workspace, kept from one assembly to the next (its arrays grown only: no
/// allocation in the step loop after warm-up), with its fallback counts zeroed.
template <class Work>
Work& threadWork() {
  static thread_local Work work;
  work.lowerOrder = work.shepard = work.empty = 0;
  return work;
}

}  // namespace

PressureEquation::PressureEquation(PressureEquationSettings settings)
    : settings_(settings), mls_(settings.basis) {
  const int K = settings_.circlePoints;
  circle_.reserve(static_cast<std::size_t>(std::max(K, 0)));
  for (int k = 0; k < K; ++k) {
    const double theta = 2.0 * pi * k / K;
    circle_.emplace_back(std::cos(theta), std::sin(theta));
  }
}

void PressureEquation::classifyRows(const particles::ParticleSet& set, const std::vector<Vec2>& positions,
                                    const particles::NeighbourList& neighbours, double dx) {
  const std::size_t n = set.size();
  rowType_.resize(n);
  const double rw2 = std::pow(settings_.mlsSupport * dx, 2);
  // A wet boundary particle needs an inner fluid particle in its support: under a film of surface
  // particles only, its Neumann row would couple to nothing but p = 0 nodes (a singular block);
  // the pressure there is atmospheric to O(rho g dx), so it takes p = 0.
  const auto touchesInnerFluid = [&](std::size_t i) {
    for (const std::int32_t* j = neighbours.begin(i); j != neighbours.end(i); ++j)
      if (set.kind[static_cast<std::size_t>(*j)] == Kind::Inner &&
          (positions[static_cast<std::size_t>(*j)] - positions[i]).squaredNorm() < rw2)
        return true;
    return false;
  };
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    const Kind k = set.kind[i];
    if (!active_[i] || k == Kind::FreeSurface)
      rowType_[i] = RowType::Dirichlet;
    else if (k == Kind::Inner)
      rowType_[i] = RowType::Inner;
    else if (particles::isBoundary(k))
      rowType_[i] = touchesInnerFluid(i) ? RowType::Neumann : RowType::Dirichlet;
    else
      rowType_[i] = RowType::Dummy;
  }
  for (std::size_t i = 0; i < n; ++i)
    if (rowType_[i] == RowType::Dummy &&
        (set.parent[i] < 0 || rowType_[static_cast<std::size_t>(set.parent[i])] != RowType::Neumann))
      rowType_[i] = RowType::Dirichlet;
}

void PressureEquation::innerRow(std::size_t i, const std::vector<Vec2>& positions,
                                const std::vector<Vec2>& uStar, const particles::NeighbourList& neighbours,
                                double dx, double dt, const std::uint8_t* active, RowWork& w) const {
  const std::int32_t* cb = neighbours.begin(i);
  const std::int32_t* ce = neighbours.end(i);
  const double rw = settings_.mlsSupport * dx;
  const double R = settings_.rankineRadius * dx;
  const int K = settings_.circlePoints;
  const double perPoint = 1.0 / K;
  w.coef.assign(static_cast<std::size_t>(ce - cb), 0.0);
  w.rhs = 0.0;
  MlsShapeFunctions::gather(positions[i], cb, ce, positions, w.candidates, active);
  mls_.evaluate(w.candidates, Vec2::Zero(), rw, false, w.mls);
  w.count(w.mls, settings_.basis);
  for (std::size_t k = 0; k < w.mls.nodes.size(); ++k)
    w.coef[static_cast<std::size_t>(w.mls.local[k])] -= w.mls.phi[k];
  w.circlePoints.resize(circle_.size());
  for (std::size_t k = 0; k < circle_.size(); ++k) w.circlePoints[k] = R * circle_[k];
  const double flux = mls_.fitLinearAt(w.candidates, w.circlePoints.data(), circle_.size(), rw, w.circleFits)
                          ? circleFluxTogether(uStar, perPoint, w)
                          : circleFluxPointByPoint(uStar, rw, perPoint, w);
  const double scale = 4.0 / (R * R);
  for (double& c : w.coef) c *= scale;
  w.rhs = 2.0 * settings_.rho / (R * K * dt) * flux;
}

double PressureEquation::circleFluxPointByPoint(const std::vector<Vec2>& uStar, double rw, double perPoint,
                                                RowWork& w) const {
  double flux = 0.0;
  for (std::size_t k = 0; k < circle_.size(); ++k) {
    mls_.evaluate(w.candidates, w.circlePoints[k], rw, false, w.mls);
    w.count(w.mls, settings_.basis);
    Vec2 u = Vec2::Zero();
    for (std::size_t m = 0; m < w.mls.nodes.size(); ++m) {
      w.coef[static_cast<std::size_t>(w.mls.local[m])] += w.mls.phi[m] * perPoint;
      u += w.mls.phi[m] * uStar[static_cast<std::size_t>(w.mls.nodes[m])];
    }
    flux += u.dot(circle_[k]);
  }
  return flux;
}

double PressureEquation::circleFluxTogether(const std::vector<Vec2>& uStar, double perPoint, RowWork& w) const {
  // The same sums as circleFluxPointByPoint, in the same order for every coefficient and every
  // point: the candidates outside a point's support add exact zeros.
  // Accumulated through local copies and restrict pointers, so that the compiler keeps the sums
  // in registers (a coefficient of w.coef could alias the velocity sums as far as it knows).
  const MlsPointFits& fits = w.circleFits;
  const std::size_t P = fits.points;
  w.circleUx.assign(P, 0.0);
  w.circleUz.assign(P, 0.0);
  double* __restrict const ux = w.circleUx.data();
  double* __restrict const uz = w.circleUz.data();
  for (std::size_t j = 0; j < fits.count; ++j) {
    const double* __restrict const phi = fits.phi.data() + j * P;
    double& coefficient = w.coef[static_cast<std::size_t>(w.candidates.local[j])];
    double coef = coefficient;
    for (std::size_t p = 0; p < P; ++p) coef += phi[p] * perPoint;
    coefficient = coef;
    const Vec2 u = uStar[static_cast<std::size_t>(w.candidates.nodes[j])];
    const double uxj = u.x(), uzj = u.y();
    for (std::size_t p = 0; p < P; ++p) {
      ux[p] += phi[p] * uxj;
      uz[p] += phi[p] * uzj;
    }
  }
  double flux = 0.0;
  for (std::size_t p = 0; p < P; ++p) flux += Vec2(w.circleUx[p], w.circleUz[p]).dot(circle_[p]);
  return flux;
}

void PressureEquation::neumannRow(std::size_t i, const particles::ParticleSet& set,
                                  const std::vector<Vec2>& positions, const std::vector<Vec2>& uStar,
                                  const std::vector<Vec2>& boundaryVelocity,
                                  const particles::NeighbourList& neighbours, double dx, double dt,
                                  RowWork& w) const {
  const std::int32_t* cb = neighbours.begin(i);
  const std::int32_t* ce = neighbours.end(i);
  w.coef.assign(static_cast<std::size_t>(ce - cb), 0.0);
  mls_.evaluate(positions[i], settings_.mlsSupport * dx, cb, ce, positions, true, w.mls, active_);
  w.count(w.mls, settings_.basis);
  const Vec2& n = set.normal[i];
  for (std::size_t m = 0; m < w.mls.nodes.size(); ++m)
    w.coef[static_cast<std::size_t>(w.mls.local[m])] = n.x() * w.mls.dphiX[m] + n.y() * w.mls.dphiZ[m];
  w.rhs = neumannRhs(i, set, uStar, boundaryVelocity, dt);
}

double PressureEquation::neumannRhs(std::size_t i, const particles::ParticleSet& set,
                                    const std::vector<Vec2>& uStar, const std::vector<Vec2>& boundaryVelocity,
                                    double dt) const {
  return settings_.rho / dt * set.normal[i].dot(uStar[i] - boundaryVelocity[i]);
}

double PressureEquation::dummyRhs(std::size_t i, const particles::ParticleSet& set,
                                  const std::vector<Vec2>& positions, const std::vector<Vec2>& uStar,
                                  const std::vector<Vec2>& boundaryVelocity, double dt) const {
  const auto p = static_cast<std::size_t>(set.parent[i]);
  return (positions[i] - positions[p]).dot(set.normal[p]) * neumannRhs(p, set, uStar, boundaryVelocity, dt);
}

double PressureEquation::equilibrate(std::size_t row, const int* columns, double* values, std::int32_t count,
                                     double& rhs) const {
  if (!settings_.equilibrateRows) return 1.0;
  double squares = 0.0, diagonal = 0.0;
  for (std::int32_t k = 0; k < count; ++k) {
    squares += values[k] * values[k];
    if (columns[k] == static_cast<int>(row)) diagonal = values[k];
  }
  if (squares == 0.0) return 1.0;  // an all-zero row stays as it is (singular either way)
  const double scale = (diagonal < 0.0 ? -1.0 : 1.0) / std::sqrt(squares);
  for (std::int32_t k = 0; k < count; ++k) values[k] *= scale;
  rhs *= scale;
  return scale;
}

void PressureEquation::updateBoundaryRhs(const particles::ParticleSet& set,
                                         const std::vector<Vec2>& positions, const std::vector<Vec2>& uStar,
                                         const std::vector<Vec2>& boundaryVelocity, double dt) {
  for (std::size_t i = 0; i < set.size(); ++i) {
    const auto row = static_cast<Eigen::Index>(i);
    if (rowType_[i] == RowType::Neumann)
      rhs_[row] = rowScale_[i] * neumannRhs(i, set, uStar, boundaryVelocity, dt);
    else if (rowType_[i] == RowType::Dummy && matrix_.rowSize(i) > 0)
      rhs_[row] = rowScale_[i] * dummyRhs(i, set, positions, uStar, boundaryVelocity, dt);
  }
}

void PressureEquation::assemble(const particles::ParticleSet& set, const std::vector<Vec2>& positions,
                                const std::vector<Vec2>& uStar, const std::vector<Vec2>& boundaryVelocity,
                                const particles::NeighbourList& neighbours,
                                const std::vector<std::uint8_t>& active, double dx, double dt,
                                const std::vector<double>* compression) {
  const double alpha = compression ? settings_.densityWeight : 0.0;
  const std::size_t n = set.size();
  active_ = active.data();
  classifyRows(set, positions, neighbours, dx);
  // Row slots of the most entries each row can take: one per neighbour for inner and Neumann rows
  // (at least one: a row whose support is empty becomes p = 0), the particle and its parent for a
  // dummy row, the diagonal for a Dirichlet row.
  matrix_.beginRows(n, [&](std::size_t i) -> std::size_t {
    switch (rowType_[i]) {
      case RowType::Inner:
      case RowType::Neumann: return std::max<std::size_t>(neighbours.count(i), 1);
      case RowType::Dummy: return 2;
      case RowType::Dirichlet: return 1;
    }
    return std::max<std::size_t>(neighbours.count(i), 1);
  });
  rhs_.resize(static_cast<Eigen::Index>(n));
  rowScale_.resize(n);
  std::size_t lowerOrder = 0, shepard = 0, empty = 0;
#pragma omp parallel reduction(+ : lowerOrder, shepard, empty)
  {
    RowWork& w = threadWork<RowWork>();
#pragma omp for schedule(dynamic, 256)
    for (std::size_t i = 0; i < n; ++i) {
      int* col = matrix_.rowColumns(i);
      double* val = matrix_.rowValues(i);
      std::int32_t count = 0;
      double rhs = 0.0;
      const RowType type = rowType_[i];
      if (type == RowType::Inner || type == RowType::Neumann) {
        if (type == RowType::Inner) {
          innerRow(i, positions, uStar, neighbours, dx, dt, active_, w);
          if (alpha > 0.0)
            w.rhs = (1.0 - alpha) * w.rhs - alpha * settings_.rho * (*compression)[i] / (dt * dt);
        } else
          neumannRow(i, set, positions, uStar, boundaryVelocity, neighbours, dx, dt, w);
        const std::int32_t* cb = neighbours.begin(i);
        for (std::size_t m = 0; m < w.coef.size(); ++m)
          if (w.coef[m] != 0.0) {
            col[count] = cb[m];
            val[count++] = w.coef[m];
          }
        rhs = w.rhs;
      } else if (type == RowType::Dummy) {
        col[count] = static_cast<std::int32_t>(i);
        val[count++] = 1.0;
        col[count] = static_cast<std::int32_t>(set.parent[i]);
        val[count++] = -1.0;
        rhs = dummyRhs(i, set, positions, uStar, boundaryVelocity, dt);
      }
      if (count == 0) {  // Dirichlet p = 0, or a row whose support was empty
        col[count] = static_cast<std::int32_t>(i);
        val[count++] = 1.0;
        rhs = 0.0;
      }
      rowScale_[i] = equilibrate(i, col, val, count, rhs);
      matrix_.setRowSize(i, count);
      rhs_[static_cast<Eigen::Index>(i)] = rhs;
    }
    lowerOrder += w.lowerOrder;
    shepard += w.shepard;
    empty += w.empty;
  }
  stats_ = AssemblyStats{};
  for (std::size_t i = 0; i < n; ++i) switch (rowType_[i]) {
      case RowType::Inner: ++stats_.innerRows; break;
      case RowType::Neumann: ++stats_.neumannRows; break;
      case RowType::Dirichlet: ++stats_.dirichletRows; break;
      case RowType::Dummy: ++stats_.dummyRows; break;
    }
  stats_.lowerOrderFallbacks = lowerOrder;
  stats_.shepardFallbacks = shepard;
  stats_.emptySupports = empty;
  matrix_.finishRows();
}

void PressureEquation::laplacian(const particles::ParticleSet& set, const std::vector<Vec2>& positions,
                                 const std::vector<Vec2>& field, const particles::NeighbourList& neighbours,
                                 double dx, std::vector<Vec2>& out) const {
  const std::size_t n = set.size();
  out.assign(n, Vec2::Zero());
#pragma omp parallel
  {
    RowWork& w = threadWork<RowWork>();
#pragma omp for schedule(dynamic, 256)
    for (std::size_t i = 0; i < n; ++i) {
      if (set.kind[i] != Kind::Inner) continue;
      innerRow(i, positions, field, neighbours, dx, 1.0, nullptr, w);
      const std::int32_t* cb = neighbours.begin(i);
      Vec2 lap = Vec2::Zero();
      for (std::size_t m = 0; m < w.coef.size(); ++m)
        lap += w.coef[m] * field[static_cast<std::size_t>(cb[m])];
      out[i] = lap;
    }
  }
}

}  // namespace mlpgr::method
