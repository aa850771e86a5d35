#pragma once
// Free-surface (and bed) profiles z = f(x) used to seed water at rest under an initial elevation.
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace mlpgr::geometry {

/// A function eta(x) [m] of the horizontal coordinate x [m]: the elevation of the free surface above
/// the still-water level, or (TableProfile) any piecewise-linear height.
class SurfaceProfile {
 public:
  virtual ~SurfaceProfile() = default;
  virtual double evaluate(double x) const = 0;
  /// One line for logs, e.g. "cosineHump a = 0.05 m, x0 = 0.7 m, d1 = 0.5 m".
  virtual std::string describe() const = 0;
  double operator()(double x) const { return evaluate(x); }
};

/// eta = 0.
class FlatProfile final : public SurfaceProfile {
 public:
  double evaluate(double) const override { return 0.0; }
  std::string describe() const override { return "flat"; }
};

/// Cosine hump (Sriram & Ma 2012, Sec. 5.3): eta = a/2 (1 + cos(pi (x - x0)/d1)) for |x - x0| <= d1,
/// else 0. amplitude a [m], centre x0 [m], half width d1 > 0 [m].
class CosineHumpProfile final : public SurfaceProfile {
 public:
  CosineHumpProfile(double amplitude, double x0, double halfWidth);
  double evaluate(double x) const override;
  std::string describe() const override;

 private:
  double amplitude_, x0_, halfWidth_;
};

/// Cosine wave eta = a cos(2 pi (x - x0)/wavelength); amplitude a [m], x0 [m], wavelength > 0 [m].
class CosineProfile final : public SurfaceProfile {
 public:
  CosineProfile(double amplitude, double x0, double wavelength);
  double evaluate(double x) const override;
  std::string describe() const override;

 private:
  double amplitude_, x0_, wavelength_;
};

/// Solitary wave eta = H sech^2(sqrt(3H/(4h^3)) (x - x0)); height H >= 0 [m], depth h > 0 [m], crest x0 [m].
class SolitaryProfile final : public SurfaceProfile {
 public:
  SolitaryProfile(double height, double depth, double x0);
  double evaluate(double x) const override;
  std::string describe() const override;

 private:
  double height_, depth_, x0_, k_;
};

/// Piecewise-linear interpolation of (x, value) rows [m] with strictly increasing x; constant beyond
/// the first and last rows.
class TableProfile final : public SurfaceProfile {
 public:
  /// Throws InputError when empty or when x does not strictly increase.
  explicit TableProfile(std::vector<std::pair<double, double>> rows);
  double evaluate(double x) const override;
  std::string describe() const override;
  double xMin() const { return rows_.front().first; }
  double xMax() const { return rows_.back().first; }
  const std::vector<std::pair<double, double>>& rows() const { return rows_; }

 private:
  std::vector<std::pair<double, double>> rows_;
};

}  // namespace mlpgr::geometry
