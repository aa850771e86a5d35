#include "solvers/RunStatistics.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>

#include "core/AtomicFile.hpp"
#include "core/Error.hpp"

namespace mlpgr::solvers {

namespace fs = std::filesystem;

namespace {
constexpr const char* header =
    "# runStatistics: one row per time step\n"
    "# time[s]  deltaT[s]  CourantMax[-]  stepWallTime[s]  executionTime[s]  particles  "
    "cost[us/particle-step]\n";

/// Row times are written with 12 significant digits, finer than any time directory name.
constexpr int timeDigits = 12;

std::string formatted(double value, int precision) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*g", precision, value);
  return buffer;
}
}  // namespace

RunStatistics::RunStatistics(std::string name, const FunctionObjectContext& context)
    : name_(std::move(name)),
      file_(context.caseDir / "postProcessing" / name_ / context.startTimeName / "runStatistics.dat"),
      startTime_(context.startTime),
      precision_(context.control ? context.control->writePrecision : 6) {}

void RunStatistics::keepRowsUpTo(double startTime) {
  std::ifstream in(file_);
  std::string kept, line;
  const double tolerance = 1e-11 * std::max(1.0, std::abs(startTime));  // rows carry 12 digits
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    if (line.front() != '#' && std::strtod(line.c_str(), nullptr) > startTime + tolerance) continue;
    kept += line + '\n';
  }
  writeFileAtomic(file_, kept);
}

void RunStatistics::execute(const StepInfo& step) {
  if (!out_.is_open()) {
    fs::create_directories(file_.parent_path());
    const bool exists = fs::exists(file_);
    if (exists) keepRowsUpTo(startTime_);
    out_.open(file_, std::ios::app);
    if (!out_) throw IoError("cannot open '" + file_.string() + "' for writing");
    if (!exists) out_ << header;
  }
  const double cost =
      step.particleCount > 0 ? 1e6 * step.stepWallSeconds / static_cast<double>(step.particleCount) : 0.0;
  out_ << formatted(step.time, timeDigits) << ' ' << formatted(step.deltaT, precision_) << ' '
       << formatted(step.courantNumber, precision_) << ' ' << formatted(step.stepWallSeconds, precision_)
       << ' ' << formatted(step.wallSeconds, precision_) << ' ' << step.particleCount << ' '
       << formatted(cost, precision_) << '\n';
}

void RunStatistics::write(const std::string&) { out_.flush(); }

void RunStatistics::end() {
  if (out_.is_open()) out_.flush();
}

FunctionObjectType runStatisticsType() {
  static const io::DictSchema schema = [] {
    io::DictSchema s;
    s.name = "functionObject::runStatistics";
    s.doc = "Per-step wall time, time step and Courant number, in postProcessing/<name>/<startTime>/.";
    s.keys = {functionObjectTypeKey()};
    return s;
  }();
  FunctionObjectType type;
  type.type = "runStatistics";
  type.schema = &schema;
  type.create = [](const std::string& name, io::DictReader&, const FunctionObjectContext& context) {
    return std::make_unique<RunStatistics>(name, context);
  };
  return type;
}

}  // namespace mlpgr::solvers
