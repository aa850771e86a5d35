#include "solvers/PostProcessingFile.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>

#include "core/AtomicFile.hpp"
#include "core/Error.hpp"
#include "core/Log.hpp"
#include "io/case/TimeDirectory.hpp"

namespace mlpgr::solvers {

namespace fs = std::filesystem;

namespace {
/// Row times carry 12 significant digits, finer than any time directory name.
constexpr int timeDigits = 12;
/// Rows buffered beyond this many bytes are written before the next flush().
constexpr std::size_t pendingLimit = 1 << 16;

std::string formatted(double value, int precision) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*g", precision, value);
  return buffer;
}

std::string readWhole(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

/// The complete lines of `text` (a last line without '\n', cut by a kill, is dropped).
std::vector<std::string> completeLines(const std::string& text) {
  std::vector<std::string> lines;
  std::size_t begin = 0;
  for (std::size_t end = text.find('\n'); end != std::string::npos; end = text.find('\n', begin)) {
    lines.push_back(text.substr(begin, end - begin));
    begin = end + 1;
  }
  return lines;
}
}  // namespace

PostProcessingFile::PostProcessingFile(fs::path objectDir, std::string fileName, std::string startTimeName,
                                       double startTime, std::vector<std::string> header, int precision,
                                       Mode mode)
    : objectDir_(std::move(objectDir)),
      fileName_(std::move(fileName)),
      startTimeName_(std::move(startTimeName)),
      startTime_(startTime),
      header_(std::move(header)),
      precision_(precision),
      mode_(mode) {}

double PostProcessingFile::timeTolerance(double t) { return 1e-9 * std::max(1.0, std::abs(t)); }

std::string PostProcessingFile::formatRow(double time, const std::vector<double>& values, int precision) {
  std::string row = formatted(time, timeDigits);
  for (double v : values) row += ' ' + formatted(v, precision);
  return row + '\n';
}

std::string PostProcessingFile::headerText() const {
  std::string text;
  for (const auto& line : header_) text += "# " + line + '\n';
  return text;
}

std::optional<fs::path> PostProcessingFile::fileToContinue() const {
  if (mode_ != Mode::ContinueRun || !fs::is_directory(objectDir_)) return std::nullopt;
  const auto directories = io::listTimeDirectories(objectDir_);  // sorted by time
  for (auto it = directories.rbegin(); it != directories.rend(); ++it)
    if (it->time <= startTime_ + timeTolerance(startTime_) && fs::is_regular_file(it->path / fileName_))
      return it->path / fileName_;
  return std::nullopt;
}

bool PostProcessingFile::keepRowsUpToStart(const fs::path& file) {
  const auto lines = completeLines(readWhole(file));
  std::string header, rows;
  std::optional<double> last;
  for (const auto& line : lines) {
    if (line.empty()) continue;
    if (line.front() == '#') {
      header += line + '\n';
      continue;
    }
    char* end = nullptr;
    const double t = std::strtod(line.c_str(), &end);
    if (end == line.c_str() || t > startTime_ + timeTolerance(startTime_)) continue;
    if (last && t <= *last + timeTolerance(*last)) continue;  // out of order: drop
    rows += line + '\n';
    last = t;
  }
  if (header != headerText()) return false;
  writeFileAtomic(file, header + rows);
  lastTime_ = last;
  return true;
}

void PostProcessingFile::open() {
  path_ = objectDir_ / startTimeName_ / fileName_;
  if (const auto previous = fileToContinue()) {
    if (keepRowsUpToStart(*previous)) {
      path_ = *previous;
      continued_ = true;
    } else {
      Log::warning("The header of " + previous->string() + " differs from this run's (positions or fields " +
                   "changed); starting a new file " + path_.string());
    }
  }
  fs::create_directories(path_.parent_path());
  out_.open(path_, continued_ ? std::ios::app : std::ios::trunc);
  if (!out_) throw IoError("cannot open '" + path_.string() + "' for writing");
  if (!continued_) {
    out_ << headerText();
    out_.flush();
  }
}

bool PostProcessingFile::append(double time, const std::vector<double>& values) {
  if (!out_.is_open()) open();
  if (lastTime_ && time <= *lastTime_ + timeTolerance(*lastTime_)) return false;
  pending_ += formatRow(time, values, precision_);
  lastTime_ = time;
  if (pending_.size() > pendingLimit) flush();
  return true;
}

void PostProcessingFile::flush() {
  if (!out_.is_open()) return;
  out_ << pending_;
  out_.flush();
  pending_.clear();
  if (!out_) throw IoError("cannot write '" + path_.string() + "'");
}

}  // namespace mlpgr::solvers
