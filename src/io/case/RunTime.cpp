#include "io/case/RunTime.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "core/Error.hpp"
#include "core/Log.hpp"
#include "io/case/TimeDirectory.hpp"

namespace mlpgr::io {

namespace {
/// A remainder to the next write time below this fraction of dt is absorbed by stretching.
constexpr double sliverFraction = 1e-3;
/// Largest growth of an adjustable time step from one step to the next (as OpenFOAM solvers).
constexpr double maxGrowth = 1.2;

std::string str(double v) {
  std::ostringstream out;
  out.precision(12);
  out << v;
  return out.str();
}
}  // namespace

RunTime::RunTime(ControlConfig config, const StartState& start, std::filesystem::path controlDict)
    : config_(std::move(config)),
      controlDict_(std::move(controlDict)),
      value_(start.time),
      startTime_(start.time),
      writeOrigin_(start.writeOrigin.value_or(start.time)),
      timeIndex_(start.index),
      startTimeIndex_(start.index),
      deltaT_(config_.deltaT),
      deltaT0_(config_.deltaT),
      deltaTFromRestart_(config_.adjustTimeStep && start.deltaT.has_value()),
      precision_(config_.timePrecision) {
  if (deltaTFromRestart_) {
    deltaT_ = *start.deltaT;
    deltaT0_ = start.deltaT0.value_or(deltaT_);
  }
  if (config_.writeControl != WriteControl::TimeStep) writeTimeIndex_ = writeIndexAt(value_);
  std::error_code ec;
  if (!controlDict_.empty()) controlDictStamp_ = std::filesystem::last_write_time(controlDict_, ec);
}

double RunTime::endTime() const {
  return config_.stopAt == StopAt::EndTime ? config_.endTime : std::numeric_limits<double>::infinity();
}

std::string RunTime::timeName() const { return io::timeName(value_, precision_); }

bool RunTime::reachedEndTime() const { return !(value_ < endTime() - 0.5 * deltaT_); }

bool RunTime::running() const { return !stopRequested_ && !reachedEndTime(); }

void RunTime::setDeltaT(double courantLimit) {
  const bool firstStep = timeIndex_ == startTimeIndex_;
  double dt = config_.deltaT;
  if (config_.adjustTimeStep) {
    if (!(courantLimit > 0.0))
      throw NumericalError("the Courant time step limit is not positive (" + str(courantLimit) +
                           " s) at time " + str(value_));
    const double limit = std::min(config_.maxDeltaT, courantLimit);
    dt = (firstStep && !deltaTFromRestart_) ? std::min(config_.deltaT, limit)
                                            : std::min(limit, maxGrowth * deltaT_);
  }
  deltaT0_ = (firstStep && !deltaTFromRestart_) ? dt : deltaT_;
  deltaT_ = dt;
  landOn_.reset();
  if (config_.writeControl == WriteControl::AdjustableRunTime) adjustToWriteTimes();
}

double RunTime::nextWriteTime() const {
  return writeOrigin_ + static_cast<double>(writeTimeIndex_ + 1) * config_.writeInterval;
}

void RunTime::adjustToWriteTimes() {
  double target = nextWriteTime();
  // A write time closer than a sliver was already counted as reached (writeIndexAt rounds).
  if (target - value_ < sliverFraction * deltaT_) target += config_.writeInterval;
  target = std::min(target, endTime());
  const double remaining = target - value_;
  if (!(remaining > 0.0)) return;
  const double steps = remaining / deltaT_;
  if (steps > 1e15) return;
  const double n = std::max(1.0, std::ceil(steps - sliverFraction));
  deltaT_ = remaining / n;
  if (n == 1.0) landOn_ = target;
}

long long RunTime::stepsToNextWrite() const {
  // A time t is reached (written, or the end) by the first step with t_step >= t - dt/2, as in
  // writeIndexAt() and reachedEndTime().
  const auto stepsTo = [this](double target) -> long long {
    const double steps = (target - value_) / deltaT_ - 0.5;
    if (!(steps < 1e15)) return std::numeric_limits<long long>::max();
    return std::max(1LL, static_cast<long long>(std::ceil(steps)));
  };
  const long long toEnd = stepsTo(endTime());
  if (config_.writeControl == WriteControl::TimeStep) {
    const long long every = std::max(1LL, std::llround(config_.writeInterval));
    return std::min(toEnd, every - timeIndex_ % every);
  }
  return std::min(toEnd, stepsTo(nextWriteTime()));
}

long long RunTime::writeIndexAt(double time) const {
  return static_cast<long long>(std::floor((time - writeOrigin_ + 0.5 * deltaT_) / config_.writeInterval));
}

void RunTime::advance() {
  value_ = landOn_ ? *landOn_ : value_ + deltaT_;
  landOn_.reset();
  ++timeIndex_;
  writeTime_ = false;
  if (config_.writeControl == WriteControl::TimeStep) {
    const long long every = std::max(1LL, std::llround(config_.writeInterval));
    writeTime_ = timeIndex_ % every == 0;
  } else {
    const long long index = writeIndexAt(value_);
    if (index > writeTimeIndex_) {
      writeTime_ = true;
      writeTimeIndex_ = index;
    }
  }
  switch (config_.stopAt) {
    case StopAt::EndTime: break;
    case StopAt::WriteNow:
      writeTime_ = true;
      stopRequested_ = true;
      break;
    case StopAt::NoWriteNow: stopRequested_ = true; break;
    case StopAt::NextWrite: stopRequested_ = stopRequested_ || writeTime_; break;
  }
  // The end time is written even when it is off the write schedule, so that the run's last state
  // is on disk and a later run with a larger endTime continues from it (endTime() is infinite
  // unless stopAt is endTime).
  if (reachedEndTime()) writeTime_ = true;
  if (writeTime_) raisePrecisionIfNeeded();
}

void RunTime::writeAndStop() {
  writeTime_ = true;
  stopRequested_ = true;
}

void RunTime::raisePrecisionIfNeeded() {
  const int before = precision_;
  while (precision_ < 17) {
    const auto named = parseTimeName(io::timeName(value_, precision_));
    if (named && std::abs(*named - value_) <= 0.01 * deltaT_) break;
    ++precision_;
  }
  if (precision_ != before)
    Log::warning("increased timePrecision from " + std::to_string(before) + " to " +
                 std::to_string(precision_) + " so that the time directory name " + timeName() +
                 " resolves the time step");
}

bool RunTime::readIfModified() {
  if (!config_.runTimeModifiable || controlDict_.empty()) return false;
  std::error_code ec;
  const auto stamp = std::filesystem::last_write_time(controlDict_, ec);
  if (ec || stamp == controlDictStamp_) return false;
  controlDictStamp_ = stamp;
  try {
    const Dictionary dict = Dictionary::fromFile(controlDict_);
    Diagnostics diagnostics;
    ControlConfig modified = ControlConfig::read(dict, diagnostics);
    if (modified.functions) modified.functions->markAllUsed();  // function objects are not re-read
    for (const Entry* entry : dict.unusedEntries())
      diagnostics.error(entry->position, "entry '" + entry->key + "' is not used");
    if (diagnostics.hasErrors()) {
      Log::warning(controlDict_.string() + " was modified but has errors; keeping the previous settings:\n" +
                   diagnostics.format());
      return false;
    }
    modified.functions = config_.functions;
    applyModified(modified);
    return true;
  } catch (const std::exception& error) {
    Log::warning(controlDict_.string() +
                 " was modified but cannot be read; keeping the previous settings: " + error.what());
    return false;
  }
}

void RunTime::applyModified(const ControlConfig& modified) {
  auto note = [](const std::string& key, const std::string& from, const std::string& to) {
    if (from != to) Log::info("controlDict modified: " + key + " " + from + " -> " + to);
  };
  note("endTime", str(config_.endTime), str(modified.endTime));
  note("stopAt", toString(config_.stopAt), toString(modified.stopAt));
  note("writeControl", toString(config_.writeControl), toString(modified.writeControl));
  note("writeInterval", str(config_.writeInterval), str(modified.writeInterval));
  note("deltaT", str(config_.deltaT), str(modified.deltaT));
  note("adjustTimeStep", config_.adjustTimeStep ? "yes" : "no", modified.adjustTimeStep ? "yes" : "no");
  note("maxCo", str(config_.maxCo), str(modified.maxCo));
  note("maxDeltaT", str(config_.maxDeltaT), str(modified.maxDeltaT));
  note("purgeWrite", std::to_string(config_.purgeWrite), std::to_string(modified.purgeWrite));

  const bool scheduleChanged =
      modified.writeInterval != config_.writeInterval || modified.writeControl != config_.writeControl;
  if (modified.deltaT != config_.deltaT) deltaT_ = modified.deltaT;
  config_.endTime = modified.endTime;
  config_.stopAt = modified.stopAt;
  config_.writeControl = modified.writeControl;
  config_.writeInterval = modified.writeInterval;
  config_.deltaT = modified.deltaT;
  config_.adjustTimeStep = modified.adjustTimeStep;
  config_.maxCo = modified.maxCo;
  config_.maxDeltaT = modified.maxDeltaT;
  config_.purgeWrite = modified.purgeWrite;
  if (scheduleChanged && config_.writeControl != WriteControl::TimeStep)
    writeTimeIndex_ = writeIndexAt(value_);
}

}  // namespace mlpgr::io
