#pragma once
// Time directories of a case (OpenFOAM layout): names written with `timePrecision` significant
// digits in general format ("0", "0.05", "1.25", "1e-05"), listing, latest time, and removal of
// temporary directories left behind by a killed run. Times in [s].
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace mlpgr::io {

/// Name of the time directory for time `t` [s]: `precision` significant digits, general format.
std::string timeName(double t, int precision = 6);

/// The time a directory name stands for, or nothing when the name is not a time directory name
/// (non-numeric, not finite, starts with '.', or contains ".tmp").
std::optional<double> parseTimeName(std::string_view name);

/// One complete time directory on disk.
struct TimeDirectory {
  double time = 0.0;  ///< the value of the name [s]
  std::string name;
  std::filesystem::path path;
};

/// The complete time directories of `caseDir`, sorted by time (earliest first).
std::vector<TimeDirectory> listTimeDirectories(const std::filesystem::path& caseDir);
/// The latest complete time directory, if any.
std::optional<TimeDirectory> latestTimeDirectory(const std::filesystem::path& caseDir);
/// The time directory whose name has the value nearest to `time` (as OpenFOAM's startTime), if any.
std::optional<TimeDirectory> nearestTimeDirectory(const std::filesystem::path& caseDir, double time);

/// Temporary names used while writing time directory `name`: the new one and the old one set aside.
std::string temporaryTimeDirectoryName(const std::string& name);
std::string setAsideTimeDirectoryName(const std::string& name);

/// Removes `.*.tmp` directories left by a killed run (one log line each). A set-aside old
/// directory whose replacement never arrived is renamed back instead. Returns how many were handled.
int cleanStaleTemporaries(const std::filesystem::path& caseDir);

}  // namespace mlpgr::io
