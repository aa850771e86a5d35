#pragma once
// The logger: the only way library code prints. Info goes to stdout, warnings to stderr.
#include <iosfwd>
#include <sstream>
#include <string>

namespace mlpgr {

class Log {
 public:
  enum class Level { Quiet = 0, Normal = 1, Verbose = 2 };
  static void setLevel(Level level);
  static Level level();
  /// Redirect info output (tests); nullptr restores std::cout.
  static void setInfoStream(std::ostream* stream);
  static void setWarningStream(std::ostream* stream);
  static void info(const std::string& line);
  static void verbose(const std::string& line);
  static void warning(const std::string& line);
  static int warningCount();
};

}  // namespace mlpgr
