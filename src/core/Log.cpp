#include "core/Log.hpp"

#include <atomic>
#include <iostream>
#include <mutex>

namespace mlpgr {
namespace {
std::mutex logMutex;
Log::Level currentLevel = Log::Level::Normal;
std::ostream* infoStream = nullptr;
std::ostream* warningStream = nullptr;
std::atomic<int> warnings{0};
}  // namespace

void Log::setLevel(Level level) { currentLevel = level; }
Log::Level Log::level() { return currentLevel; }
void Log::setInfoStream(std::ostream* stream) { infoStream = stream; }
void Log::setWarningStream(std::ostream* stream) { warningStream = stream; }

void Log::info(const std::string& line) {
  if (currentLevel == Level::Quiet) return;
  std::lock_guard lock(logMutex);
  (infoStream ? *infoStream : std::cout) << line << '\n';
}

void Log::verbose(const std::string& line) {
  if (currentLevel != Level::Verbose) return;
  info(line);
}

void Log::warning(const std::string& line) {
  ++warnings;
  std::lock_guard lock(logMutex);
  (warningStream ? *warningStream : std::cerr) << "--> Warning: " << line << '\n';
}

int Log::warningCount() { return warnings.load(); }

}  // namespace mlpgr
