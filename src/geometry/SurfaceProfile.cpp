#include "geometry/SurfaceProfile.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "core/Error.hpp"
#include "core/Types.hpp"

namespace mlpgr::geometry {

namespace {
std::string format(const char* prefix, std::initializer_list<std::pair<const char*, double>> values) {
  std::ostringstream out;
  out << prefix;
  const char* separator = " ";
  for (const auto& [name, value] : values) {
    out << separator << name << " = " << value << " m";
    separator = ", ";
  }
  return out.str();
}
}  // namespace

CosineHumpProfile::CosineHumpProfile(double amplitude, double x0, double halfWidth)
    : amplitude_(amplitude), x0_(x0), halfWidth_(halfWidth) {
  if (!(halfWidth > 0.0)) throw InputError("cosineHump: halfWidth must be positive");
}

double CosineHumpProfile::evaluate(double x) const {
  const double s = x - x0_;
  if (std::abs(s) > halfWidth_) return 0.0;
  return 0.5 * amplitude_ * (1.0 + std::cos(pi * s / halfWidth_));
}

std::string CosineHumpProfile::describe() const {
  return format("cosineHump", {{"amplitude", amplitude_}, {"x0", x0_}, {"halfWidth", halfWidth_}});
}

CosineProfile::CosineProfile(double amplitude, double x0, double wavelength)
    : amplitude_(amplitude), x0_(x0), wavelength_(wavelength) {
  if (!(wavelength > 0.0)) throw InputError("cosine: wavelength must be positive");
}

double CosineProfile::evaluate(double x) const {
  return amplitude_ * std::cos(2.0 * pi * (x - x0_) / wavelength_);
}

std::string CosineProfile::describe() const {
  return format("cosine", {{"amplitude", amplitude_}, {"x0", x0_}, {"wavelength", wavelength_}});
}

SolitaryProfile::SolitaryProfile(double height, double depth, double x0)
    : height_(height), depth_(depth), x0_(x0), k_(0.0) {
  if (!(depth > 0.0)) throw InputError("solitary: depth must be positive");
  if (!(height >= 0.0)) throw InputError("solitary: height must not be negative");
  k_ = std::sqrt(3.0 * height / (4.0 * depth * depth * depth));
}

double SolitaryProfile::evaluate(double x) const {
  const double sech = 1.0 / std::cosh(k_ * (x - x0_));
  return height_ * sech * sech;
}

std::string SolitaryProfile::describe() const {
  return format("solitary", {{"height", height_}, {"depth", depth_}, {"x0", x0_}});
}

TableProfile::TableProfile(std::vector<std::pair<double, double>> rows) : rows_(std::move(rows)) {
  if (rows_.empty()) throw InputError("table: needs at least one (x value) row");
  for (std::size_t i = 1; i < rows_.size(); ++i)
    if (!(rows_[i].first > rows_[i - 1].first))
      throw InputError("table: x must increase strictly (row " + std::to_string(i + 1) + ")");
}

double TableProfile::evaluate(double x) const {
  if (x <= rows_.front().first) return rows_.front().second;
  if (x >= rows_.back().first) return rows_.back().second;
  const auto upper = std::upper_bound(rows_.begin(), rows_.end(), x,
                                      [](double value, const auto& row) { return value < row.first; });
  const auto lower = upper - 1;
  const double t = (x - lower->first) / (upper->first - lower->first);
  return lower->second + t * (upper->second - lower->second);
}

std::string TableProfile::describe() const {
  std::ostringstream out;
  out << "table of " << rows_.size() << " rows, x from " << xMin() << " to " << xMax() << " m";
  return out.str();
}

}  // namespace mlpgr::geometry
