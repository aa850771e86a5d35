// RunTime: the write-time decisions of OpenFOAM's writeControl modes, the adjustable time step,
// stopAt, and the re-reading of an edited controlDict. References are worked out by hand from
// the rules (comments give the arithmetic).
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <limits>
#include <sstream>

#include "CaseTestUtil.hpp"
#include "core/Log.hpp"
#include "io/case/RunTime.hpp"
#include "io/case/TimeDirectory.hpp"

namespace mlpgr::io {
namespace {

constexpr double noLimit = std::numeric_limits<double>::infinity();

ControlConfig config(double endTime, double deltaT, WriteControl control, double writeInterval) {
  ControlConfig c;
  c.endTime = endTime;
  c.deltaT = deltaT;
  c.writeControl = control;
  c.writeInterval = writeInterval;
  return c;
}

/// Runs to the end with a constant Courant limit; returns the step indices that were write times.
std::vector<long long> writeSteps(RunTime& time, double courantLimit = noLimit) {
  std::vector<long long> steps;
  while (time.running()) {
    time.setDeltaT(courantLimit);
    time.advance();
    if (time.writeTime()) steps.push_back(time.timeIndex());
  }
  return steps;
}

TEST(RunTime, TimeStepWritesEveryNSteps) {
  RunTime time(config(1.0, 0.1, WriteControl::TimeStep, 3), StartState{});
  EXPECT_EQ(writeSteps(time), (std::vector<long long>{3, 6, 9, 10}));  // 10: the end time
  EXPECT_EQ(time.timeIndex(), 10);
}

TEST(RunTime, TimeStepCountsFromTheRestoredIndex) {
  // Restart at step 4: OpenFOAM's timeStep control uses the absolute index (index % 3 == 0).
  RunTime time(config(1.0, 0.1, WriteControl::TimeStep, 3), StartState{0.4, "0.4", 4, {}, {}, {}});
  EXPECT_EQ(writeSteps(time), (std::vector<long long>{6, 9, 10}));
}

TEST(RunTime, RunTimeWritesAtFirstStepReachingEachInterval) {
  // writeInterval 0.3, dt 0.1: write index floor((t + dt/2)/0.3) rises at t = 0.3, 0.6, 0.9.
  RunTime time(config(1.0, 0.1, WriteControl::RunTime, 0.3), StartState{});
  EXPECT_EQ(writeSteps(time), (std::vector<long long>{3, 6, 9, 10}));  // 10: the end time
  // dt 0.1, interval 0.27 (not a multiple): the index rises once t + dt/2 >= 0.27 k, i.e. at
  // t >= 0.22, 0.49, 0.76 (1.03 is past the end): steps 3, 5, 8, as OpenFOAM, and the end time.
  RunTime other(config(1.0, 0.1, WriteControl::RunTime, 0.27), StartState{});
  EXPECT_EQ(writeSteps(other), (std::vector<long long>{3, 5, 8, 10}));
}

TEST(RunTime, WritesTheEndTimeOnceWhetherOrNotItIsOnTheSchedule) {
  // endTime 0.25 off the 0.1 schedule (dt 0.05): 0.1, 0.2 and the end, 0.25 (OpenFOAM would stop at
  // 0.25 with 0.2 as its last written time).
  RunTime off(config(0.25, 0.05, WriteControl::RunTime, 0.1), StartState{});
  EXPECT_EQ(writeSteps(off), (std::vector<long long>{2, 4, 5}));
  EXPECT_NEAR(off.value(), 0.25, 1e-12);
  // On the schedule, the end is written once, as any write time.
  RunTime on(config(0.2, 0.05, WriteControl::RunTime, 0.1), StartState{});
  EXPECT_EQ(writeSteps(on), (std::vector<long long>{2, 4}));
  // A run stopped by stopAt noWriteNow before its end time writes nothing.
  auto stopped = config(0.25, 0.05, WriteControl::RunTime, 0.1);
  stopped.stopAt = StopAt::NoWriteNow;
  RunTime noWrite(stopped, StartState{});
  EXPECT_TRUE(writeSteps(noWrite).empty());
}

TEST(RunTime, AContinuedRunKeepsTheWriteScheduleOfTheFirstRun) {
  // A run that ended at 0.25 (off the 0.1 schedule, written as its end time) continued to 0.5: with
  // the origin of its uniform/time (0) it writes 0.3, 0.4, 0.5, as the uninterrupted run; without
  // one (an older time directory) the schedule starts at 0.25 (0.35, 0.45, as OpenFOAM) and the end.
  RunTime kept(config(0.5, 0.05, WriteControl::RunTime, 0.1), StartState{0.25, "0.25", 5, {}, {}, 0.0});
  EXPECT_EQ(writeSteps(kept), (std::vector<long long>{6, 8, 10}));
  RunTime shifted(config(0.5, 0.05, WriteControl::RunTime, 0.1), StartState{0.25, "0.25", 5, {}, {}, {}});
  EXPECT_EQ(writeSteps(shifted), (std::vector<long long>{7, 9, 10}));
  // adjustableRunTime lands on the kept schedule: 0.25 -> 0.3 in two steps of 0.025 s (at most 0.04).
  auto adjustable = config(0.5, 0.04, WriteControl::AdjustableRunTime, 0.1);
  adjustable.adjustTimeStep = true;
  adjustable.maxDeltaT = 0.04;
  RunTime landing(adjustable, StartState{0.25, "0.25", 5, 0.04, 0.04, 0.0});
  std::vector<double> written;
  while (landing.running()) {
    landing.setDeltaT(0.04);
    landing.advance();
    if (landing.writeTime()) written.push_back(landing.value());
  }
  ASSERT_EQ(written.size(), 3u);
  EXPECT_NEAR(written[0], 0.3, 1e-12);
  EXPECT_NEAR(written[1], 0.4, 1e-12);
  EXPECT_NEAR(written[2], 0.5, 1e-12);
}

/// Runs to the end; at each step, stepsToNextWrite() (after setDeltaT) must equal the steps actually
/// made until the next writeTime(), this one included.
void expectStepsToNextWriteExact(RunTime& time, double courantLimit = noLimit) {
  std::vector<long long> predicted, actual;
  long long sinceLastWrite = 0;
  while (time.running()) {
    time.setDeltaT(courantLimit);
    predicted.push_back(time.stepsToNextWrite());
    time.advance();
    ++sinceLastWrite;
    if (time.writeTime()) {  // the steps since the last write counted down to 1 at this one
      for (long long k = 0; k < sinceLastWrite; ++k) actual.push_back(sinceLastWrite - k);
      sinceLastWrite = 0;
    }
  }
  EXPECT_EQ(predicted, actual);
}

// stepsToNextWrite(), which lets a kept LU skip a renewal that the next write would drop: exact for
// the schedules of a constant step (timeStep; runTime on and off a multiple of dt, where the write
// index rounds at dt/2; an end time off the schedule) and for adjustableRunTime.
TEST(RunTime, StepsToNextWriteCountsTheStepsUntilTheNextWrite) {
  RunTime everyThird(config(1.0, 0.1, WriteControl::TimeStep, 3), StartState{});
  expectStepsToNextWriteExact(everyThird);  // 3 2 1 3 2 1 3 2 1 1 (the end at step 10)
  RunTime restarted(config(1.0, 0.1, WriteControl::TimeStep, 3), StartState{0.4, "0.4", 4, {}, {}, {}});
  expectStepsToNextWriteExact(restarted);
  RunTime onMultiple(config(1.0, 0.01, WriteControl::RunTime, 0.25), StartState{});
  expectStepsToNextWriteExact(onMultiple);
  RunTime offMultiple(config(1.0, 0.1, WriteControl::RunTime, 0.27), StartState{});
  expectStepsToNextWriteExact(offMultiple);  // writes at steps 3, 5, 8 and the end, 10
  RunTime endOffSchedule(config(0.25, 0.05, WriteControl::RunTime, 0.1), StartState{});
  expectStepsToNextWriteExact(endOffSchedule);
  auto adjustable = config(0.5, 0.03, WriteControl::AdjustableRunTime, 0.1);
  adjustable.adjustTimeStep = true;
  adjustable.maxDeltaT = 1.0;
  RunTime landing(adjustable, StartState{});
  expectStepsToNextWriteExact(landing, 0.03);
  EXPECT_EQ(landing.timeIndex(), 20);
}

TEST(RunTime, AdjustableRunTimeHitsWriteTimesExactly) {
  // Courant limit 0.03, interval 0.1: 0.1/0.03 = 3.33 -> 4 equal steps of 0.025 per interval.
  auto c = config(0.5, 0.03, WriteControl::AdjustableRunTime, 0.1);
  c.adjustTimeStep = true;
  c.maxDeltaT = 1.0;
  RunTime time(c, StartState{});
  std::vector<std::string> names;
  std::vector<double> values;
  while (time.running()) {
    time.setDeltaT(0.03);
    EXPECT_LE(time.deltaT(), 0.03 * (1 + 1e-3));
    EXPECT_NEAR(time.deltaT(), 0.025, 1e-12);
    time.advance();
    if (time.writeTime()) {
      names.push_back(time.timeName());
      values.push_back(time.value());
    }
  }
  EXPECT_EQ(names, (std::vector<std::string>{"0.1", "0.2", "0.3", "0.4", "0.5"}));
  // The last step of each interval lands on start + k*interval exactly (same double).
  for (std::size_t k = 0; k < values.size(); ++k) EXPECT_EQ(values[k], static_cast<double>(k + 1) * 0.1);
  EXPECT_EQ(time.timeIndex(), 20);
}

TEST(RunTime, AdjustableRunTimeStretchesInsteadOfLeavingASliver) {
  // limit = (0.1/3)(1 - 2e-4): 3.0006 steps to the write time. Shortening would leave a sliver of
  // 6e-4 dt; the step is stretched by 2e-4 instead: three steps of exactly 0.1/3 per interval.
  const double limit = 0.1 / 3.0 * (1.0 - 2e-4);
  auto c = config(0.2, limit, WriteControl::AdjustableRunTime, 0.1);
  c.adjustTimeStep = true;
  RunTime time(c, StartState{});
  double smallest = noLimit, largest = 0.0;
  while (time.running()) {
    time.setDeltaT(limit);
    smallest = std::min(smallest, time.deltaT());
    largest = std::max(largest, time.deltaT());
    time.advance();
  }
  EXPECT_EQ(time.timeIndex(), 6);
  EXPECT_NEAR(smallest, 0.1 / 3.0, 1e-15);
  EXPECT_LE(largest, limit * (1.0 + 1e-3));
  EXPECT_EQ(time.value(), 0.2);
}

TEST(RunTime, AdjustableTimeStepGrowsAtMostTwentyPercent) {
  // First step: min(deltaT 0.001, Courant limit 1); then 1.2x per step until maxDeltaT 0.002.
  auto c = config(1.0, 0.001, WriteControl::RunTime, 1.0);
  c.adjustTimeStep = true;
  c.maxDeltaT = 0.002;
  RunTime time(c, StartState{});
  const std::vector<double> expected{0.001, 0.0012, 0.00144, 0.001728, 0.002, 0.002};
  for (double dt : expected) {
    time.setDeltaT(1.0);
    EXPECT_NEAR(time.deltaT(), dt, 1e-15);
    time.advance();
  }
  // A tighter Courant limit takes effect at once (no lower bound on the decrease).
  time.setDeltaT(0.0005);
  EXPECT_EQ(time.deltaT(), 0.0005);
  EXPECT_EQ(time.deltaT0(), 0.002);
}

TEST(RunTime, RestartContinuesWithTheSavedAdjustableTimeStep) {
  auto c = config(1.0, 0.001, WriteControl::RunTime, 1.0);
  c.adjustTimeStep = true;
  RunTime time(c, StartState{0.5, "0.5", 50, 0.004, 0.0035, {}});
  time.setDeltaT(1.0);
  EXPECT_NEAR(time.deltaT(), 1.2 * 0.004, 1e-15);  // grows from the saved step, not from deltaT
}

TEST(RunTime, StopAtWriteNowNoWriteNowNextWrite) {
  auto writeNow = config(1.0, 0.1, WriteControl::RunTime, 0.5);
  writeNow.stopAt = StopAt::WriteNow;
  RunTime a(writeNow, StartState{});
  EXPECT_EQ(writeSteps(a), (std::vector<long long>{1}));  // one step, written
  EXPECT_FALSE(a.running());

  auto noWrite = writeNow;
  noWrite.stopAt = StopAt::NoWriteNow;
  RunTime b(noWrite, StartState{});
  EXPECT_TRUE(writeSteps(b).empty());  // one step, not written
  EXPECT_EQ(b.timeIndex(), 1);

  auto next = writeNow;
  next.stopAt = StopAt::NextWrite;
  RunTime n(next, StartState{});
  EXPECT_EQ(writeSteps(n), (std::vector<long long>{5}));  // stops at the first write, t = 0.5
  EXPECT_EQ(n.timeName(), "0.5");
}

TEST(RunTime, RaisesTimePrecisionWhenNamesWouldNotResolveTheStep) {
  std::ostringstream warnings;
  Log::setWarningStream(&warnings);
  RunTime time(config(2.0, 1e-7, WriteControl::TimeStep, 1), StartState{1.0, "1", 0, {}, {}, {}});
  time.setDeltaT(noLimit);
  time.advance();
  Log::setWarningStream(nullptr);
  EXPECT_EQ(time.timeName(), "1.0000001");  // 6 digits would give "1", the start time's name
  EXPECT_NE(warnings.str().find("increased timePrecision from 6 to 8"), std::string::npos) << warnings.str();
}

class RunTimeModifiable : public ::testing::Test {
 protected:
  void SetUp() override {
    file_ = mlpgr::testing::scratchDir() / "system" / "controlDict";
    mlpgr::testing::writeText(file_, "endTime 1; deltaT 0.1; writeInterval 0.2;\n");
  }
  ControlConfig initial() {
    Diagnostics d;
    const Dictionary dict = Dictionary::fromFile(file_);
    auto c = ControlConfig::read(dict, d);
    c.functions = nullptr;
    EXPECT_FALSE(d.hasErrors()) << d.format();
    return c;
  }
  void edit(const std::string& text) {
    mlpgr::testing::writeText(file_, text);
    // A distinct time stamp whatever the file system's resolution.
    std::filesystem::last_write_time(file_,
                                     std::filesystem::file_time_type::clock::now() + std::chrono::seconds(5));
  }
  std::filesystem::path file_;
};

TEST_F(RunTimeModifiable, AppliesAnEditedControlDict) {
  RunTime time(initial(), StartState{}, file_);
  EXPECT_FALSE(time.readIfModified());  // unchanged file
  edit("endTime 3; deltaT 0.05; writeInterval 0.5; stopAt nextWrite; purgeWrite 2; maxCo 0.9;\n");
  EXPECT_TRUE(time.readIfModified());
  EXPECT_EQ(time.config().endTime, 3.0);
  EXPECT_EQ(time.config().stopAt, StopAt::NextWrite);
  EXPECT_EQ(time.config().writeInterval, 0.5);
  EXPECT_EQ(time.config().purgeWrite, 2);
  EXPECT_EQ(time.config().maxCo, 0.9);
  time.setDeltaT(noLimit);
  EXPECT_EQ(time.deltaT(), 0.05);
}

TEST_F(RunTimeModifiable, KeepsTheOldSettingsWhenTheEditIsBad) {
  RunTime time(initial(), StartState{}, file_);
  std::ostringstream warnings;
  Log::setWarningStream(&warnings);
  edit("endTime 3; deltaT 0.1; writeInterval 0.2; stopAt endTme;\n");
  EXPECT_FALSE(time.readIfModified());
  edit("endTime 3; deltaT 0.1; writeInterval 0.2; { broken\n");
  EXPECT_FALSE(time.readIfModified());
  Log::setWarningStream(nullptr);
  EXPECT_EQ(time.config().endTime, 1.0);
  EXPECT_EQ(time.config().stopAt, StopAt::EndTime);
  EXPECT_NE(warnings.str().find("keeping the previous settings"), std::string::npos) << warnings.str();
  EXPECT_NE(warnings.str().find("endTme"), std::string::npos) << warnings.str();
}

}  // namespace
}  // namespace mlpgr::io
