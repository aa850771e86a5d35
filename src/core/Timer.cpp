#include "core/Timer.hpp"

#include <numeric>

namespace mlpgr {

int TimingBreakdown::phase(const std::string& name) {
  for (size_t i = 0; i < names_.size(); ++i)
    if (names_[i] == name) return static_cast<int>(i);
  names_.push_back(name);
  seconds_.push_back(0.0);
  return static_cast<int>(names_.size() - 1);
}

double TimingBreakdown::total() const { return std::accumulate(seconds_.begin(), seconds_.end(), 0.0); }

void TimingBreakdown::reset() {
  for (double& s : seconds_) s = 0.0;
}

double wallClockSeconds() {
  static const auto start = std::chrono::steady_clock::now();
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace mlpgr
