#pragma once
// One output file of a function object, OpenFOAM style:
// <case>/postProcessing/<name>/<startTime>/<file>, whitespace-separated columns, first column the
// time [s], header lines starting with '#'. Rows are buffered as whole lines and written at
// flush() (the function objects flush at every write time), so a killed run leaves whole lines.
//
// Restart rule (Mode::ContinueRun): when the run starts at time T, the latest start-time
// directory S <= T of this object that holds the file is continued: the file is rewritten
// atomically keeping its header and the rows with time <= T (within 1e-9 max(1, T)), then rows
// are appended, so a run interrupted and restarted any number of times gives one file without
// duplicated or out-of-order rows. If that file's header differs (the gauges moved, say), a new
// file is started under <T>/ instead, with a warning. With no such directory, the file is created
// under <T>/ (overwriting an old one). Mode::Overwrite (post-processing) always creates the file
// under <T>/. Rows at or before the last row already in the file are dropped.
#include <filesystem>
#include <fstream>
#include <optional>
#include <string>
#include <vector>

namespace mlpgr::solvers {

class PostProcessingFile {
 public:
  enum class Mode { ContinueRun, Overwrite };

  /// `objectDir` is <case>/postProcessing/<name>; `header` lines without the leading "# ".
  /// `precision`: significant digits of the values (times get 12).
  PostProcessingFile(std::filesystem::path objectDir, std::string fileName, std::string startTimeName,
                     double startTime, std::vector<std::string> header, int precision, Mode mode);

  /// Adds one row (opens the file on first use); rows not after the last row are dropped.
  /// Returns false when dropped.
  bool append(double time, const std::vector<double>& values);
  /// Writes the buffered rows and flushes the file.
  void flush();
  /// Changes the mode; only before the first append.
  void setMode(Mode mode) { mode_ = mode; }

  /// Whether the file was opened and it continues an earlier run's file.
  bool continued() const { return continued_; }
  bool isOpen() const { return out_.is_open(); }
  /// The file written (known after the first append).
  const std::filesystem::path& path() const { return path_; }
  /// Time [s] of the last row in the file (including buffered ones), if any.
  std::optional<double> lastTime() const { return lastTime_; }

  /// The formatted row "time v1 v2 ...\n" (12 digits for the time, `precision` for the values).
  static std::string formatRow(double time, const std::vector<double>& values, int precision);
  /// Tolerance of time comparisons at time t: 1e-9 max(1, |t|) [s].
  static double timeTolerance(double t);

 private:
  void open();
  std::string headerText() const;
  std::optional<std::filesystem::path> fileToContinue() const;
  /// Rewrites `file` keeping rows <= the start time; false (nothing changed) if its header differs.
  bool keepRowsUpToStart(const std::filesystem::path& file);

  std::filesystem::path objectDir_;
  std::string fileName_;
  std::string startTimeName_;
  double startTime_;
  std::vector<std::string> header_;
  int precision_;
  Mode mode_;
  std::filesystem::path path_;
  std::ofstream out_;
  std::string pending_;
  std::optional<double> lastTime_;
  bool continued_ = false;
};

}  // namespace mlpgr::solvers
