#include "linalg/LinearSolver.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <utility>

#include "core/Error.hpp"
#include "linalg/SolverBackends.hpp"

namespace mlpgr::linalg {

namespace {

const std::vector<std::pair<std::string, SolverKind>>& solverWords() {
  static const std::vector<std::pair<std::string, SolverKind>> words = {
      {"UMFPACK", SolverKind::UmfPack},     {"KLU", SolverKind::Klu},
      {"BiCGSTAB", SolverKind::BiCgStab},   {"GMRES", SolverKind::Gmres},
      {"BoomerAMG", SolverKind::BoomerAmg},
  };
  return words;
}

void validate(const LinearSolverConfig& config) {
  if (!(config.tolerance > 0.0 && config.tolerance < 1.0)) {
    throw InputError("linear solver tolerance must be in (0, 1), got " + std::to_string(config.tolerance));
  }
  if (config.maxIterations < 1) {
    throw InputError("linear solver maxIterations must be >= 1, got " + std::to_string(config.maxIterations));
  }
  if (!(config.ilutDropTolerance >= 0.0)) {
    throw InputError("ILUT drop tolerance must be >= 0, got " + std::to_string(config.ilutDropTolerance));
  }
  if (config.ilutFillFactor < 1) {
    throw InputError("ILUT fill factor must be >= 1, got " + std::to_string(config.ilutFillFactor));
  }
  if (config.gmresRestart < 1) {
    throw InputError("GMRES restart must be >= 1, got " + std::to_string(config.gmresRestart));
  }
}

}  // namespace

std::unique_ptr<LinearSolver> makeLinearSolver(const LinearSolverConfig& config) {
  validate(config);
  switch (config.kind) {
    case SolverKind::UmfPack: return detail::makeUmfPackSolver();
    case SolverKind::Klu: return detail::makeKluSolver();
    case SolverKind::BiCgStab: return detail::makeBiCgStabSolver(config);
    case SolverKind::Gmres: return detail::makeGmresSolver(config);
    case SolverKind::BoomerAmg: return detail::makeBoomerAmgSolver(config);
  }
  throw InputError("unknown linear solver kind");
}

SolverKind solverKindFromWord(const std::string& word) {
  for (const auto& [name, kind] : solverWords()) {
    if (name == word) return kind;
  }
  std::string choices;
  for (const auto& name : solverKindWords()) choices += (choices.empty() ? "" : ", ") + name;
  throw InputError("unknown linear solver '" + word + "'; valid choices: " + choices);
}

std::vector<std::string> solverKindWords() {
  std::vector<std::string> words;
  for (const auto& entry : solverWords()) words.push_back(entry.first);
  return words;
}

namespace detail {

double relativeResidual(const SparseMatrix& A, const Vector& x, const Vector& b) {
  const double residual = (A * x - b).norm();
  const double bNorm = b.norm();
  return bNorm > 0.0 ? residual / bNorm : residual;
}

NumericalError krylovNotConverged(const std::string& solverName, const LinearSolverConfig& config,
                                  const SolveStats& stats, const std::string& what) {
  std::ostringstream message;
  message << solverName << ": " << what << " after " << stats.iterations << " iterations (maxIterations "
          << config.maxIterations << "), relative residual " << stats.relativeResidual << " > tolerance "
          << config.tolerance;
  return NumericalError(message.str());
}

void requireSquare(const SparseMatrix& A, const std::string& solverName) {
  if (A.rows() != A.cols() || A.rows() == 0) {
    throw NumericalError(solverName + ": the matrix must be square and non-empty, got " +
                         std::to_string(A.rows()) + " x " + std::to_string(A.cols()));
  }
}

void requireComputed(const SparseMatrix* A, const Vector& b, const std::string& solverName) {
  if (A == nullptr) throw NumericalError(solverName + ": solve() called without a successful compute()");
  if (b.size() != A->rows()) {
    throw NumericalError(solverName + ": right-hand side has " + std::to_string(b.size()) +
                         " entries for a matrix of " + std::to_string(A->rows()) + " rows");
  }
}

std::string singularMessage(const std::string& solverName, const std::string& reason) {
  return "pressure matrix is singular (" + solverName + ": " + reason + ")";
}

bool SparsityPattern::matches(const SparseMatrix& A) const {
  if (!A.isCompressed() || A.rows() != rows_) return false;
  const auto outerSize = static_cast<std::size_t>(A.outerSize()) + 1;
  const auto nonZeros = static_cast<std::size_t>(A.nonZeros());
  if (outer_.size() != outerSize || inner_.size() != nonZeros) return false;
  return std::equal(outer_.begin(), outer_.end(), A.outerIndexPtr()) &&
         std::equal(inner_.begin(), inner_.end(), A.innerIndexPtr());
}

void SparsityPattern::assign(const SparseMatrix& A) {
  if (!A.isCompressed()) {
    clear();
    return;
  }
  rows_ = A.rows();
  outer_.assign(A.outerIndexPtr(), A.outerIndexPtr() + A.outerSize() + 1);
  inner_.assign(A.innerIndexPtr(), A.innerIndexPtr() + A.nonZeros());
}

void SparsityPattern::clear() {
  rows_ = -1;
  outer_.clear();
  inner_.clear();
}

const SparseMatrix& compressedView(const SparseMatrix& A, SparseMatrix& storage) {
  if (A.isCompressed()) return A;
  storage = A;
  storage.makeCompressed();
  return storage;
}

}  // namespace detail
}  // namespace mlpgr::linalg
