#include "coupling/Relaxation.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <Eigen/QR>

namespace mlpgr::coupling {

namespace {

void requireSameSize(const Eigen::VectorXd& input, const Eigen::VectorXd& output) {
  if (input.size() != output.size()) {
    throw std::invalid_argument("Relaxation::next: input has " + std::to_string(input.size()) +
                                " entries, output " + std::to_string(output.size()));
  }
}

}  // namespace

// ---------------------------------------------------------------------------------------------
// Explicit and constant

Eigen::VectorXd ExplicitRelaxation::next(const Eigen::VectorXd& input, const Eigen::VectorXd& output) {
  requireSameSize(input, output);
  return output;
}

Eigen::VectorXd ConstantRelaxation::next(const Eigen::VectorXd& input, const Eigen::VectorXd& output) {
  requireSameSize(input, output);
  return input + omega_ * (output - input);
}

// ---------------------------------------------------------------------------------------------
// Aitken (Irons-Tuck)

AitkenRelaxation::AitkenRelaxation(double omega0, double omegaMin, double omegaMax, bool fromLastStep)
    : omega0_(omega0),
      omegaMin_(omegaMin),
      omegaMax_(omegaMax),
      fromLastStep_(fromLastStep),
      omega_(omega0),
      lastStepOmega_(omega0) {
  if (!(omegaMin > 0.0) || omegaMin > omegaMax || !(omega0 > 0.0)) {
    throw std::invalid_argument("AitkenRelaxation: need 0 < omegaMin <= omegaMax and omega0 > 0");
  }
}

double AitkenRelaxation::clip(double omega) const {
  const double sign = omega < 0.0 ? -1.0 : 1.0;
  return sign * std::clamp(std::abs(omega), omegaMin_, omegaMax_);
}

void AitkenRelaxation::beginStep() {
  previousResidual_.resize(0);
  if (!fromLastStep_) {
    omega_ = omega0_;
    return;
  }
  const double first = clip(lastStepOmega_);
  omega_ = (first < 0.0 ? -1.0 : 1.0) * std::min(std::abs(first), omega0_);
}

Eigen::VectorXd AitkenRelaxation::next(const Eigen::VectorXd& input, const Eigen::VectorXd& output) {
  requireSameSize(input, output);
  Eigen::VectorXd residual = output - input;
  if (previousResidual_.size() == residual.size()) {
    const Eigen::VectorXd change = residual - previousResidual_;
    const double denominator = change.squaredNorm();
    // A zero change (exact repetition) carries no secant information: keep the last factor.
    if (denominator > 0.0) omega_ = clip(-omega_ * previousResidual_.dot(change) / denominator);
  }
  Eigen::VectorXd nextInput = input + omega_ * residual;
  previousResidual_ = std::move(residual);
  return nextInput;
}

void AitkenRelaxation::endStep() {
  lastStepOmega_ = omega_;
  previousResidual_.resize(0);
}

// ---------------------------------------------------------------------------------------------
// IQN-ILS

IqnIlsRelaxation::IqnIlsRelaxation(double omega0, int reuse, double qrFilter, QrFilterScale filterScale)
    : omega0_(omega0),
      reuse_(std::max(reuse, 0)),
      qrFilter_(qrFilter),
      filterScale_(filterScale),
      omega_(omega0) {
  if (!(omega0 > 0.0) || !(qrFilter >= 0.0)) {
    throw std::invalid_argument("IqnIlsRelaxation: need omega0 > 0 and qrFilter >= 0");
  }
}

void IqnIlsRelaxation::beginStep() {
  current_.clear();
  previousResidual_.resize(0);
  previousOutput_.resize(0);
}

void IqnIlsRelaxation::endStep() {
  if (reuse_ > 0 && !current_.empty()) {
    previousSteps_.push_front(std::move(current_));
    while (static_cast<int>(previousSteps_.size()) > reuse_) previousSteps_.pop_back();
  }
  beginStep();
}

int IqnIlsRelaxation::columnCount() const {
  std::size_t count = current_.size();
  for (const StepColumns& step : previousSteps_) count += step.size();
  return static_cast<int>(count);
}

std::vector<const IqnIlsRelaxation::Difference*> IqnIlsRelaxation::gatherColumns(Eigen::Index rows) const {
  std::vector<const Difference*> columns;
  const auto limit = static_cast<std::size_t>(rows);
  auto take = [&](const StepColumns& step) {
    for (auto it = step.rbegin(); it != step.rend() && columns.size() < limit; ++it) {
      if (it->dResidual.size() == rows) columns.push_back(&*it);
    }
  };
  take(current_);
  for (const StepColumns& step : previousSteps_) take(step);
  return columns;
}

Eigen::VectorXd IqnIlsRelaxation::solveFiltered(const std::vector<const Difference*>& columns,
                                                const Eigen::VectorXd& r, std::vector<bool>& kept) const {
  kept.assign(columns.size(), true);
  while (true) {
    std::vector<std::size_t> used;
    for (std::size_t j = 0; j < columns.size(); ++j) {
      if (kept[j]) used.push_back(j);
    }
    if (used.empty()) return {};
    Eigen::MatrixXd v(r.size(), static_cast<Eigen::Index>(used.size()));
    for (std::size_t k = 0; k < used.size(); ++k)
      v.col(static_cast<Eigen::Index>(k)) = columns[used[k]]->dResidual;
    const Eigen::HouseholderQR<Eigen::MatrixXd> qr(v);
    const Eigen::VectorXd diagonal = qr.matrixQR().diagonal().cwiseAbs();
    // Column scale: |R_jj| / |v_j| is the sine of the angle between v_j and the span of the newer
    // columns (pure dependence, independent of how large the differences are).
    const Eigen::VectorXd measure =
        filterScale_ == QrFilterScale::Column
            ? Eigen::VectorXd(diagonal.cwiseQuotient(v.colwise().norm().transpose()))
            : Eigen::VectorXd(diagonal / diagonal.maxCoeff());
    Eigen::Index weakest = 0;
    const double smallest = measure.minCoeff(&weakest);
    // Drop one (near-)dependent column at a time: removing it changes the others' R entries.
    if (!(smallest > qrFilter_)) {
      kept[used[static_cast<std::size_t>(weakest)]] = false;
      continue;
    }
    const Eigen::VectorXd reduced = qr.solve(Eigen::VectorXd(-r));
    Eigen::VectorXd c = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(columns.size()));
    for (std::size_t k = 0; k < used.size(); ++k)
      c(static_cast<Eigen::Index>(used[k])) = reduced(static_cast<Eigen::Index>(k));
    return c;
  }
}

Eigen::VectorXd IqnIlsRelaxation::next(const Eigen::VectorXd& input, const Eigen::VectorXd& output) {
  requireSameSize(input, output);
  const Eigen::VectorXd residual = output - input;
  if (previousResidual_.size() == residual.size()) {
    current_.push_back({residual - previousResidual_, output - previousOutput_});
  }
  previousResidual_ = residual;
  previousOutput_ = output;

  const auto columns = gatherColumns(residual.size());
  std::vector<bool> kept;
  const Eigen::VectorXd c = columns.empty() ? Eigen::VectorXd() : solveFiltered(columns, residual, kept);
  lastKept_ = static_cast<int>(std::count(kept.begin(), kept.end(), true));
  if (c.size() == 0) {
    omega_ = omega0_;
    return input + omega0_ * residual;
  }
  Eigen::VectorXd nextInput = output;
  for (std::size_t j = 0; j < columns.size(); ++j) {
    if (kept[j]) nextInput += c(static_cast<Eigen::Index>(j)) * columns[j]->dOutput;
  }
  const double r2 = residual.squaredNorm();
  omega_ = r2 > 0.0 ? (nextInput - input).dot(residual) / r2 : 1.0;
  return nextInput;
}

// ---------------------------------------------------------------------------------------------

std::unique_ptr<Relaxation> makeRelaxation(const CouplingConfig& config) {
  switch (config.relaxation) {
    case RelaxationKind::Explicit: return std::make_unique<ExplicitRelaxation>();
    case RelaxationKind::Constant: return std::make_unique<ConstantRelaxation>(config.omega0);
    case RelaxationKind::Aitken:
      return std::make_unique<AitkenRelaxation>(config.omega0, config.omegaMin, config.omegaMax,
                                                config.omegaFromLastStep);
    case RelaxationKind::IqnIls:
      return std::make_unique<IqnIlsRelaxation>(config.omega0, config.reuse, config.qrFilter,
                                                config.qrFilterScale);
  }
  throw std::logic_error("makeRelaxation: unknown relaxation kind");
}

}  // namespace mlpgr::coupling
