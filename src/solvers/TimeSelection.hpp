#pragma once
// OpenFOAM-style selection of time directories for the post-processing utilities:
// `-time '0.5:1.5'` (a closed range), `-time '1,2,3'` (exact times), `-time ':1'` (up to 1),
// `-time '2:'` (from 2), or a comma-separated mix; `-latestTime` adds the last time. Times [s].
#include <limits>
#include <string>
#include <string_view>
#include <vector>

#include "io/case/TimeDirectory.hpp"

namespace mlpgr::solvers {

/// One item of a -time list: a single time (lower == upper, single) or a closed range.
struct TimeRange {
  double lower = -std::numeric_limits<double>::infinity();
  double upper = std::numeric_limits<double>::infinity();
  bool single = false;
  std::string text;  ///< the item as given
  /// Whether t lies in the range (within 1e-9 max(1, |bound|) of each bound).
  bool contains(double t) const;
};

/// Parses "a:b,c,:d,e:" (spaces around items allowed). Throws InputError with the bad item on an
/// empty list or item, a non-number, more than one ':' or a range whose lower bound exceeds the upper.
std::vector<TimeRange> parseTimeRanges(std::string_view text);

/// The directories of `all` (sorted by time) in any of `ranges`, plus the last one when `latest`;
/// `ranges` empty and not `latest`: all of them. Throws InputError when `all` is empty ("no time
/// directories in <case>"), when a single time matches no directory, or when nothing is selected;
/// the message lists the available times.
std::vector<io::TimeDirectory> selectTimes(const std::vector<io::TimeDirectory>& all,
                                           const std::vector<TimeRange>& ranges, bool latest,
                                           const std::string& caseName);

}  // namespace mlpgr::solvers
