#include "solvers/TimeSelection.hpp"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>

#include "core/Error.hpp"

namespace mlpgr::solvers {

namespace {
double tolerance(double t) { return 1e-9 * std::max(1.0, std::abs(t)); }

std::string trimmed(std::string_view text) {
  std::size_t begin = 0, end = text.size();
  while (begin < end && std::isspace(static_cast<unsigned char>(text[begin]))) ++begin;
  while (end > begin && std::isspace(static_cast<unsigned char>(text[end - 1]))) --end;
  return std::string(text.substr(begin, end - begin));
}

std::string badItem(const std::string& item, const std::string& why) {
  return "bad -time item '" + item + "': " + why + " (expected e.g. 0.5:1.5, 1,2,3, :1 or 2:)";
}

double parseTime(const std::string& text, const std::string& item) {
  const std::string value = trimmed(text);
  char* end = nullptr;
  errno = 0;
  const double t = std::strtod(value.c_str(), &end);
  if (value.empty() || errno != 0 || end != value.c_str() + value.size() || !std::isfinite(t))
    throw InputError(badItem(item, "'" + value + "' is not a time"));
  return t;
}

TimeRange parseItem(const std::string& item) {
  TimeRange range;
  range.text = item;
  const std::size_t colon = item.find(':');
  if (colon == std::string::npos) {
    range.lower = range.upper = parseTime(item, item);
    range.single = true;
    return range;
  }
  if (item.find(':', colon + 1) != std::string::npos) throw InputError(badItem(item, "more than one ':'"));
  const std::string lower = trimmed(item.substr(0, colon)), upper = trimmed(item.substr(colon + 1));
  if (!lower.empty()) range.lower = parseTime(lower, item);
  if (!upper.empty()) range.upper = parseTime(upper, item);
  if (range.lower > range.upper) throw InputError(badItem(item, "the lower bound is above the upper bound"));
  return range;
}

std::string availableTimes(const std::vector<io::TimeDirectory>& all) {
  std::string names;
  for (const auto& dir : all) names += (names.empty() ? "" : " ") + dir.name;
  return names;
}
}  // namespace

bool TimeRange::contains(double t) const {
  return t >= lower - tolerance(lower) && t <= upper + tolerance(upper);
}

std::vector<TimeRange> parseTimeRanges(std::string_view text) {
  const std::string all = trimmed(text);
  if (all.empty()) throw InputError("empty -time selection (expected e.g. 0.5:1.5, 1,2,3, :1 or 2:)");
  std::vector<TimeRange> ranges;
  std::size_t begin = 0;
  while (true) {
    const std::size_t comma = all.find(',', begin);
    const std::string item =
        trimmed(all.substr(begin, comma == std::string::npos ? std::string::npos : comma - begin));
    if (item.empty())
      throw InputError("empty item in -time '" + all + "' (expected e.g. 0.5:1.5, 1,2,3, :1 or 2:)");
    ranges.push_back(parseItem(item));
    if (comma == std::string::npos) break;
    begin = comma + 1;
  }
  return ranges;
}

std::vector<io::TimeDirectory> selectTimes(const std::vector<io::TimeDirectory>& all,
                                           const std::vector<TimeRange>& ranges, bool latest,
                                           const std::string& caseName) {
  if (all.empty()) throw InputError("no time directories in " + caseName);
  if (ranges.empty() && !latest) return all;
  for (const auto& range : ranges) {
    if (!range.single) continue;
    const bool found = std::any_of(all.begin(), all.end(),
                                   [&](const io::TimeDirectory& d) { return range.contains(d.time); });
    if (!found)
      throw InputError("-time " + range.text + ": no time directory at that time in " + caseName +
                       "; available times: " + availableTimes(all));
  }
  std::vector<io::TimeDirectory> selected;
  for (std::size_t i = 0; i < all.size(); ++i) {
    const bool inRange = std::any_of(ranges.begin(), ranges.end(),
                                     [&](const TimeRange& r) { return r.contains(all[i].time); });
    if (inRange || (latest && i + 1 == all.size())) selected.push_back(all[i]);
  }
  if (selected.empty()) {
    std::string given;
    for (const auto& range : ranges) given += (given.empty() ? "" : ",") + range.text;
    throw InputError("no time directory selected by -time " + given + " in " + caseName +
                     "; available times: " + availableTimes(all));
  }
  return selected;
}

}  // namespace mlpgr::solvers
