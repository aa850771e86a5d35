#include "beam/BeamModel.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "beam/BeamLine.hpp"
#include "beam/HermiteElement.hpp"
#include "core/Error.hpp"
#include "core/Types.hpp"

namespace mlpgr::beam {

const char* supportTypeName(SupportType type) {
  switch (type) {
    case SupportType::Clamped: return "clamped";
    case SupportType::Pinned: return "pinned";
    case SupportType::Free: return "free";
  }
  return "?";
}

namespace {

using line::formatNumber;
using line::gaussLegendre;

}  // namespace

BeamModel::BeamModel(std::string name, double length, double bendingStiffness, double massPerLength,
                     int elements, std::vector<Support> supports)
    : name_(std::move(name)),
      length_(length),
      bendingStiffness_(bendingStiffness),
      massPerLength_(massPerLength),
      elements_(elements),
      supports_(std::move(supports)) {
  line::checkLine(name_, length_, elements_);
  line::requirePositive(name_, "bending stiffness EI", "N m", bendingStiffness_);
  line::requirePositive(name_, "mass per length", "kg/m^2", massPerLength_);
  checkSupports();
  buildDofMaps();
  assemble();
}

int BeamModel::nearestNode(double s) const { return line::nearestNode(s, length_, elements_); }

void BeamModel::checkSupports() const { line::checkSupports(name_, length_, elements_, supports_, false); }

void BeamModel::buildDofMaps() {
  std::vector<bool> constrained(fullDofCount(), false);
  for (const Support& support : supports_) {
    const int node = nearestNode(support.position);
    if (support.type != SupportType::Free) constrained[2 * node] = true;
    if (support.type == SupportType::Clamped) constrained[2 * node + 1] = true;
  }
  dofs_ = DofMap(constrained);
}

void BeamModel::assemble() {
  const double h = elementLength();
  const ElementMatrix k = hermiteStiffness(bendingStiffness_, h);
  const ElementMatrix m = hermiteMass(massPerLength_, h);
  std::vector<Eigen::Triplet<double>> kEntries;
  std::vector<Eigen::Triplet<double>> mEntries;
  for (int e = 0; e < elements_; ++e) {
    for (int i = 0; i < 4; ++i) {
      const int fi = dofs_.fullToFree(2 * e + i);
      if (fi < 0) continue;
      for (int j = 0; j < 4; ++j) {
        const int fj = dofs_.fullToFree(2 * e + j);
        if (fj < 0) continue;
        kEntries.emplace_back(fi, fj, k(i, j));
        mEntries.emplace_back(fi, fj, m(i, j));
      }
    }
  }
  const int n = freeDofCount();
  stiffness_.resize(n, n);
  mass_.resize(n, n);
  stiffness_.setFromTriplets(kEntries.begin(), kEntries.end());
  mass_.setFromTriplets(mEntries.begin(), mEntries.end());
  auto solver = std::make_shared<Eigen::SimplicialLDLT<SparseMatrix>>(stiffness_);
  if (solver->info() != Eigen::Success) {
    throw NumericalError("plate '" + name_ + "': the factorisation of the stiffness matrix failed");
  }
  staticSolver_ = solver;
}

std::pair<int, double> BeamModel::locate(double s) const { return line::locate(s, length_, elements_); }

void BeamModel::checkSize(const Vector& v, const char* what) const {
  if (v.size() != freeDofCount()) {
    throw std::invalid_argument(std::string("BeamModel '") + name_ + "': " + what + " has " +
                                std::to_string(v.size()) + " entries, the model " +
                                std::to_string(freeDofCount()) + " free dofs");
  }
}

Eigen::Matrix<double, 4, 1> BeamModel::elementValues(const Vector& free, int element) const {
  Eigen::Matrix<double, 4, 1> values;
  for (int i = 0; i < 4; ++i) {
    const int f = dofs_.fullToFree(2 * element + i);
    values[i] = f < 0 ? 0.0 : free[f];
  }
  return values;
}

void BeamModel::addElementLoad(Vector& full, int element, const Eigen::Matrix<double, 4, 1>& load) const {
  full.segment<4>(2 * element) += load;
}

Vector BeamModel::loadFromPointPressures(const std::vector<double>& s, const std::vector<double>& netPressure,
                                         const std::vector<double>& tributaryLength) const {
  if (s.size() != netPressure.size() || s.size() != tributaryLength.size()) {
    throw std::invalid_argument("BeamModel::loadFromPointPressures: " + std::to_string(s.size()) +
                                " positions, " + std::to_string(netPressure.size()) + " pressures and " +
                                std::to_string(tributaryLength.size()) + " tributary lengths");
  }
  const double slack = 1e-9 * length_;
  const double h = elementLength();
  Vector full = Vector::Zero(fullDofCount());
  for (std::size_t j = 0; j < s.size(); ++j) {
    if (!(s[j] >= -slack && s[j] <= length_ + slack)) {
      throw InputError("plate '" + name_ + "': a load sample at s = " + formatNumber(s[j]) +
                       " m lies outside the beam [0, " + formatNumber(length_) + "] m");
    }
    const auto [e, xi] = locate(s[j]);
    addElementLoad(full, e, hermiteShape(xi, h) * (netPressure[j] * tributaryLength[j]));
  }
  return restrictToFree(full);
}

Vector BeamModel::loadFromFunction(const std::function<double(double)>& q, int gaussPoints) const {
  if (gaussPoints < 1 || gaussPoints > 20) {
    throw std::invalid_argument("BeamModel::loadFromFunction: gaussPoints must be in [1, 20], got " +
                                std::to_string(gaussPoints));
  }
  std::vector<double> points;
  std::vector<double> weights;
  gaussLegendre(gaussPoints, points, weights);
  const double h = elementLength();
  Vector full = Vector::Zero(fullDofCount());
  for (int e = 0; e < elements_; ++e) {
    ElementVector load = ElementVector::Zero();
    for (int g = 0; g < gaussPoints; ++g) {
      load += hermiteShape(points[g], h) * (q((e + points[g]) * h) * weights[g] * h);
    }
    addElementLoad(full, e, load);
  }
  return restrictToFree(full);
}

Vector BeamModel::solveStatic(const Vector& load) const {
  checkSize(load, "the load");
  Vector w = staticSolver_->solve(load);
  if (staticSolver_->info() != Eigen::Success || !w.allFinite()) {
    throw NumericalError("plate '" + name_ + "': the static solve failed");
  }
  return w;
}

Modes BeamModel::modes(int count) const {
  if (count < 1) throw std::invalid_argument("BeamModel::modes: count must be >= 1");
  // Solved as M phi = mu K phi with mu = 1 / omega^2 (K is positive definite with the supports): the
  // dense solver's error is about eps * mu_max, i.e. relative to the lowest modes, which stay accurate
  // to round-off even on fine meshes (K phi = omega^2 M phi would lose eps * omega_max^2 instead).
  const Eigen::MatrixXd k(stiffness_);
  const Eigen::MatrixXd m(mass_);
  Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> solver(m, k);
  if (solver.info() != Eigen::Success) {
    throw NumericalError("plate '" + name_ + "': the generalized eigenvalue problem did not converge");
  }
  const int dofs = freeDofCount();
  const int n = std::min(count, dofs);
  Modes result;
  result.shapes.resize(dofs, n);
  for (int i = 0; i < n; ++i) {
    const int j = dofs - 1 - i;  // ascending mu: the lowest frequencies are last
    const double mu = solver.eigenvalues()[j];
    if (!(mu > 0.0)) throw NumericalError("plate '" + name_ + "': a non-positive mass eigenvalue");
    result.frequencies.push_back(1.0 / (2.0 * pi * std::sqrt(mu)));
    const Vector v = solver.eigenvectors().col(j);
    result.shapes.col(i) = v / std::sqrt(v.dot(mass_ * v));  // M-normalised
  }
  return result;
}

double BeamModel::interpolated(const Vector& field, double s, const char* what) const {
  checkSize(field, what);
  const auto [e, xi] = locate(s);
  return hermiteShape(xi, elementLength()).dot(elementValues(field, e));
}

double BeamModel::deflectionAt(const Vector& displacement, double s) const {
  return interpolated(displacement, s, "the displacement");
}

double BeamModel::rotationAt(const Vector& displacement, double s) const {
  checkSize(displacement, "the displacement");
  const auto [e, xi] = locate(s);
  return hermiteSlope(xi, elementLength()).dot(elementValues(displacement, e));
}

double BeamModel::velocityAt(const Vector& velocity, double s) const {
  return interpolated(velocity, s, "the velocity");
}

double BeamModel::bendingMomentAt(const Vector& displacement, double s) const {
  checkSize(displacement, "the displacement");
  const auto [e, xi] = locate(s);
  return bendingStiffness_ * hermiteCurvature(xi, elementLength()).dot(elementValues(displacement, e));
}

Vector BeamModel::expand(const Vector& free) const {
  checkSize(free, "the free-dof vector");
  return dofs_.expand(free);
}

Vector BeamModel::restrictToFree(const Vector& full) const { return dofs_.restrictToFree(full, "BeamModel"); }

double BeamModel::kineticEnergy(const Vector& velocity) const {
  checkSize(velocity, "the velocity");
  return 0.5 * velocity.dot(mass_ * velocity);
}

double BeamModel::strainEnergy(const Vector& displacement) const {
  checkSize(displacement, "the displacement");
  return 0.5 * displacement.dot(stiffness_ * displacement);
}

}  // namespace mlpgr::beam
