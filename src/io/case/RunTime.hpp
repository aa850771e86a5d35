#pragma once
// Simulated time of a run, as OpenFOAM's Time: the time value, time step, step index, end time,
// the write-time decision (writeControl timeStep / runTime / adjustableRunTime), stopAt, and the
// re-reading of system/controlDict between steps (runTimeModifiable). Times in [s].
#include <filesystem>
#include <optional>
#include <string>

#include "io/case/ControlDict.hpp"

namespace mlpgr::io {

/// Where a run starts: the start time directory and what its `uniform/time` said.
struct StartState {
  double time = 0.0;       ///< [s]
  std::string name = "0";  ///< name of the start time directory
  long long index = 0;     ///< step index of the start time
  /// Time steps of the last two steps before the start (from uniform/time) [s].
  std::optional<double> deltaT;
  std::optional<double> deltaT0;
  /// Origin of the runTime write schedule (uniform/time writeOrigin: the start time of the first
  /// run) [s]; unset: this start time. A run continued from a time off the schedule (the end time,
  /// a signal) keeps writing at origin + k writeInterval, as the uninterrupted run would.
  std::optional<double> writeOrigin;
};

class RunTime {
 public:
  /// `controlDict` is the file re-read when runTimeModifiable is on (may be empty: never re-read).
  RunTime(ControlConfig config, const StartState& start, std::filesystem::path controlDict = {});

  double value() const { return value_; }
  double deltaT() const { return deltaT_; }
  double deltaT0() const { return deltaT0_; }
  long long timeIndex() const { return timeIndex_; }
  double startTime() const { return startTime_; }
  /// Origin of the runTime write schedule [s] (StartState::writeOrigin).
  double writeOrigin() const { return writeOrigin_; }
  long long startTimeIndex() const { return startTimeIndex_; }
  /// The end time in effect (+infinity when stopAt is not endTime).
  double endTime() const;
  const ControlConfig& config() const { return config_; }
  /// The name of the current time directory (with the precision raised if needed, see advance()).
  std::string timeName() const;

  /// True while another step is to be made (OpenFOAM: value < endTime - dt/2, and no stop request).
  bool running() const;

  /// Sets the next time step. `courantLimit` is the module's largest stable step for maxCo [s]
  /// (used when adjustTimeStep is on): dt = min(maxDeltaT, courantLimit, 1.2 dt_previous), the
  /// first step also at most deltaT. With adjustableRunTime the step is then shortened so that
  /// the next write time (and endTime) is hit exactly; a remainder under 1e-3 dt stretches the
  /// step instead of leaving a sliver.
  void setDeltaT(double courantLimit);
  /// Moves time by one step and decides whether this time is written (on the write schedule, and
  /// always at the end time, unlike OpenFOAM) and whether the run stops.
  void advance();

  /// Steps until the next write (on the schedule, or the end time), the coming one included, at the
  /// time step set by setDeltaT(): exact for a constant step and for adjustableRunTime, an estimate
  /// when the step varies. Very large (LLONG_MAX) when nothing is ever written.
  long long stepsToNextWrite() const;

  /// Whether the current time is to be written.
  bool writeTime() const { return writeTime_; }
  /// Requests a write of the current time and a stop (signals).
  void writeAndStop();

  /// If runTimeModifiable and the file changed since last read: re-reads it and applies endTime,
  /// stopAt, writeControl, writeInterval, deltaT, adjustTimeStep, maxCo, maxDeltaT and
  /// purgeWrite. A file that does not parse or validate gives a warning and changes nothing.
  /// Returns true when new settings were applied.
  bool readIfModified();
  /// Applies new settings (as readIfModified does after a successful read).
  void applyModified(const ControlConfig& modified);

 private:
  long long writeIndexAt(double time) const;
  /// value >= endTime - dt/2 (OpenFOAM's end test).
  bool reachedEndTime() const;
  double nextWriteTime() const;
  void adjustToWriteTimes();
  void raisePrecisionIfNeeded();

  ControlConfig config_;
  std::filesystem::path controlDict_;
  std::filesystem::file_time_type controlDictStamp_{};
  double value_;
  double startTime_;
  double writeOrigin_;
  long long timeIndex_;
  long long startTimeIndex_;
  double deltaT_;
  double deltaT0_;
  bool deltaTFromRestart_;
  long long writeTimeIndex_ = 0;
  bool writeTime_ = false;
  bool stopRequested_ = false;
  bool forceWrite_ = false;
  std::optional<double> landOn_;  ///< exact time the next advance() lands on (adjustableRunTime)
  int precision_;
};

}  // namespace mlpgr::io
