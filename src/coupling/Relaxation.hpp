#pragma once
// Interface update rules of the partitioned coupling iteration. A Relaxation sees the participants
// only through interface vectors: the input D_i given to the coupled operator (fluid re-solve +
// structure step) and its output D~_{i+1}; it returns the next input D_{i+1}. Vectors hold
// interface displacements [m] (any consistent unit works: the rules are unit-free); omega is [-].
//
// Per time step: beginStep(), then next() once per operator call, then endStep().
#include <deque>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "coupling/CouplingConfig.hpp"

namespace mlpgr::coupling {

class Relaxation {
 public:
  virtual ~Relaxation() = default;
  /// Starts a time step (resets per-step state; keeps what the rule reuses across steps).
  virtual void beginStep() = 0;
  /// Next interface input from the last input `input` (D_i) and the operator output `output` (D~).
  virtual Eigen::VectorXd next(const Eigen::VectorXd& input, const Eigen::VectorXd& output) = 0;
  /// Ends the time step (archives what later steps reuse).
  virtual void endStep() = 0;
  /// Factor of the last update, for logging: omega of D_{i+1} = D_i + omega r_i (IQN-ILS: the
  /// effective factor (D_{i+1} - D_i).r_i / |r_i|^2).
  virtual double omega() const = 0;
  /// False for the explicit (one-pass, non-iterating) scheme.
  virtual bool iterates() const { return true; }
  virtual std::string name() const = 0;
};

/// Explicit (weakly coupled) scheme: D_{i+1} = D~. CouplingLoop calls the operator once per step.
class ExplicitRelaxation final : public Relaxation {
 public:
  void beginStep() override {}
  Eigen::VectorXd next(const Eigen::VectorXd& input, const Eigen::VectorXd& output) override;
  void endStep() override {}
  double omega() const override { return 1.0; }
  bool iterates() const override { return false; }
  std::string name() const override { return "explicit"; }
};

/// Constant under-relaxation: D_{i+1} = D_i + omega r_i, r_i = D~_{i+1} - D_i.
class ConstantRelaxation final : public Relaxation {
 public:
  explicit ConstantRelaxation(double omega) : omega_(omega) {}
  void beginStep() override {}
  Eigen::VectorXd next(const Eigen::VectorXd& input, const Eigen::VectorXd& output) override;
  void endStep() override {}
  double omega() const override { return omega_; }
  std::string name() const override { return "constant"; }

 private:
  double omega_;
};

/// Aitken dynamic relaxation in the Irons-Tuck form:
///   omega_i = -omega_{i-1} r_{i-1}.(r_i - r_{i-1}) / |r_i - r_{i-1}|^2,
/// |omega_i| clipped to [omegaMin, omegaMax] (sign kept). The first factor of a step is omega0, or
/// with `fromLastStep` the last step's final factor with |omega| clipped to at most omega0.
/// For a linear scalar map the second factor is the exact secant 1/(1 - dD~/dD).
class AitkenRelaxation final : public Relaxation {
 public:
  AitkenRelaxation(double omega0, double omegaMin, double omegaMax, bool fromLastStep);
  void beginStep() override;
  Eigen::VectorXd next(const Eigen::VectorXd& input, const Eigen::VectorXd& output) override;
  void endStep() override;
  double omega() const override { return omega_; }
  std::string name() const override { return "aitken"; }

 private:
  double clip(double omega) const;
  double omega0_, omegaMin_, omegaMax_;
  bool fromLastStep_;
  double omega_;
  double lastStepOmega_;
  Eigen::VectorXd previousResidual_;  ///< r_{i-1}; empty at the first iteration of a step
};

/// Interface quasi-Newton with an inverse Jacobian approximated by least squares (IQN-ILS,
/// Degroote, Bruggeman, Haelterman & Vierendeels 2009). Columns of V are differences of successive
/// residuals r = D~ - D, columns of W the matching differences of outputs D~, newest first: this
/// step's iterations, then those of up to `reuse` previous steps, at most as many as unknowns.
/// Each update solves min_c |V c + r_i| by Householder QR and sets D_{i+1} = D~_{i+1} + W c.
/// (Near-)dependent columns are dropped one at a time, weakest first, until every column passes:
/// scale Column: |R_jj| > qrFilter |v_j| (v_j at least qrFilter in sine away from the span of the
/// newer columns); scale Largest: |R_jj| > qrFilter max_k |R_kk|. Without any column (first call
/// of the first step, or reuse = 0) it relaxes with the constant omega0. On a linear map with n
/// unknowns it is exact after at most n + 1 updates (n + 2 operator calls, the last confirming).
class IqnIlsRelaxation final : public Relaxation {
 public:
  IqnIlsRelaxation(double omega0, int reuse, double qrFilter,
                   QrFilterScale filterScale = QrFilterScale::Column);
  void beginStep() override;
  Eigen::VectorXd next(const Eigen::VectorXd& input, const Eigen::VectorXd& output) override;
  void endStep() override;
  double omega() const override { return omega_; }
  std::string name() const override { return "IQN-ILS"; }
  /// Columns available to the next update (after dropping none), for tests and logging.
  int columnCount() const;
  /// Columns the last least-squares solve kept after filtering.
  int lastKeptColumns() const { return lastKept_; }

 private:
  struct Difference {
    Eigen::VectorXd dResidual;  ///< column of V
    Eigen::VectorXd dOutput;    ///< column of W
  };
  using StepColumns = std::vector<Difference>;  ///< oldest first within one step
  /// Newest-first columns of this step and the reused steps, at most `rows` of them.
  std::vector<const Difference*> gatherColumns(Eigen::Index rows) const;
  /// Least-squares coefficients c of min |V c + r| after filtering; `kept` flags used columns.
  Eigen::VectorXd solveFiltered(const std::vector<const Difference*>& columns, const Eigen::VectorXd& r,
                                std::vector<bool>& kept) const;
  double omega0_;
  int reuse_;
  double qrFilter_;
  QrFilterScale filterScale_;
  double omega_;
  int lastKept_ = 0;
  StepColumns current_;
  std::deque<StepColumns> previousSteps_;              ///< newest first
  Eigen::VectorXd previousResidual_, previousOutput_;  ///< empty at the first call of a step
};

/// The rule selected by config.relaxation, with its parameters from `config`.
std::unique_ptr<Relaxation> makeRelaxation(const CouplingConfig& config);

}  // namespace mlpgr::coupling
