#include "io/case/TimeDirectory.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <sstream>

#include "core/Error.hpp"
#include "core/Log.hpp"

namespace mlpgr::io {

namespace fs = std::filesystem;

std::string timeName(double t, int precision) {
  std::ostringstream out;
  out.precision(precision);     // default floatfield = general format, like OpenFOAM's timeName
  out << (t == 0.0 ? 0.0 : t);  // no "-0"
  return out.str();
}

std::optional<double> parseTimeName(std::string_view name) {
  if (name.empty() || name.front() == '.' || name.find(".tmp") != std::string_view::npos) return std::nullopt;
  const std::string text(name);
  if (text.find_first_not_of("0123456789.eE+-") != std::string::npos) return std::nullopt;
  char* end = nullptr;
  errno = 0;
  const double value = std::strtod(text.c_str(), &end);
  if (errno != 0 || end != text.c_str() + text.size() || !std::isfinite(value)) return std::nullopt;
  return value;
}

std::vector<TimeDirectory> listTimeDirectories(const fs::path& caseDir) {
  std::vector<TimeDirectory> out;
  std::error_code ec;
  for (const auto& item : fs::directory_iterator(caseDir, ec)) {
    if (!item.is_directory()) continue;
    const std::string name = item.path().filename().string();
    if (const auto t = parseTimeName(name)) out.push_back({*t, name, item.path()});
  }
  if (ec) throw IoError("cannot list case directory '" + caseDir.string() + "': " + ec.message());
  std::sort(out.begin(), out.end(),
            [](const TimeDirectory& a, const TimeDirectory& b) { return a.time < b.time; });
  return out;
}

std::optional<TimeDirectory> latestTimeDirectory(const fs::path& caseDir) {
  auto all = listTimeDirectories(caseDir);
  if (all.empty()) return std::nullopt;
  return all.back();
}

std::optional<TimeDirectory> nearestTimeDirectory(const fs::path& caseDir, double time) {
  std::optional<TimeDirectory> best;
  for (auto& dir : listTimeDirectories(caseDir))
    if (!best || std::abs(dir.time - time) < std::abs(best->time - time)) best = dir;
  return best;
}

std::string temporaryTimeDirectoryName(const std::string& name) { return "." + name + ".tmp"; }
std::string setAsideTimeDirectoryName(const std::string& name) { return "." + name + ".old.tmp"; }

namespace {
/// "0.5" for ".0.5.old.tmp", else "".
std::string setAsideOriginal(const std::string& name) {
  const std::string suffix = ".old.tmp";
  if (name.size() <= suffix.size() + 1 || name.front() != '.' || !name.ends_with(suffix)) return "";
  const std::string original = name.substr(1, name.size() - suffix.size() - 1);
  return parseTimeName(original) ? original : "";
}
}  // namespace

int cleanStaleTemporaries(const fs::path& caseDir) {
  std::vector<fs::path> stale;
  std::error_code ec;
  for (const auto& item : fs::directory_iterator(caseDir, ec)) {
    const std::string name = item.path().filename().string();
    if (item.is_directory() && name.front() == '.' && name.find(".tmp") != std::string::npos)
      stale.push_back(item.path());
  }
  int handled = 0;
  for (const auto& path : stale) {
    const std::string original = setAsideOriginal(path.filename().string());
    if (!original.empty() && !fs::exists(caseDir / original)) {
      fs::rename(path, caseDir / original);
      Log::info("Restored time directory " + original + " set aside by an interrupted write");
    } else {
      fs::remove_all(path);
      Log::info("Removed stale temporary directory " + path.filename().string() + " of an interrupted run");
    }
    ++handled;
  }
  return handled;
}

}  // namespace mlpgr::io
