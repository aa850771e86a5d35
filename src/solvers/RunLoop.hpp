#pragma once
// The time loop of a solver application (as OpenFOAM's foamRun): set dt, advance, solve the step,
// run the function objects, write at write times; re-reads controlDict between steps; stops
// cleanly (writing the current time) on SIGINT/SIGTERM.
#include <string>

#include "solvers/CaseSetup.hpp"

namespace mlpgr::solvers {

/// Runs the loop on a complete setup (readCase without errors). Returns the process exit code:
/// 0 when the run ended (endTime, stopAt, or a signal after writing), 1 on NumericalError,
/// InputError or IoError (printed; a failed step writes nothing).
int runTimeLoop(CaseSetup& setup);

/// Prints a fatal error of the application to stderr ("--> Error: ..." then the text). Only the
/// application layer (runApplication, runTimeLoop, runCheckCase) reports errors this way; the
/// libraries throw.
void printError(const std::string& text);

/// "HH:MM:SS" of a duration [s] (hours grow past 99 as needed).
std::string formatClock(double seconds);

/// The per-step cost line: "ExecutionTime = 12.3 s  step 0.12 s  3.4 us/particle-step  45.0 %  ETA 00:01:07".
/// `fraction` is the part of the run done (negative when unknown: no percent and ETA "-").
std::string executionTimeLine(double wallSeconds, double stepSeconds, std::size_t particles, double fraction);

}  // namespace mlpgr::solvers
