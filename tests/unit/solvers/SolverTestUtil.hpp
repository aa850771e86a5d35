#pragma once
// Helpers of the application tests: a ballistic case folder, running a program on it, listing
// what is on disk, and the exact ballistic answer.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "core/Types.hpp"

namespace mlpgr::testing {

namespace fs = std::filesystem;

inline void writeText(const fs::path& file, const std::string& text) {
  fs::create_directories(file.parent_path());
  std::ofstream(file) << text;
}

inline std::string readText(const fs::path& file) {
  std::ifstream in(file);
  std::stringstream out;
  out << in.rdbuf();
  return out.str();
}

/// Initial state of the test particles: positions [m] and velocities [m/s]; gravity [m/s^2].
inline const std::vector<Vec2>& initialPositions() {
  static const std::vector<Vec2> p{Vec2(0, 0), Vec2(1, 2), Vec2(-1, 0.5)};
  return p;
}
inline const std::vector<Vec2>& initialVelocities() {
  static const std::vector<Vec2> u{Vec2(1, 5), Vec2(0, 0), Vec2(-2, 3)};
  return u;
}
inline Vec2 gravity() { return Vec2(0, -9.81); }

/// x(t) = x0 + u0 t + g t^2 / 2.
inline Vec2 exactPosition(std::size_t i, double t) {
  return initialPositions()[i] + initialVelocities()[i] * t + 0.5 * gravity() * t * t;
}

/// A ballistic case in build/tests/scratch/<suite>.<test>/<name>.
struct BallisticCase {
  fs::path dir;
  std::string control =
      "application ballisticFoam;\nstartFrom latestTime;\nendTime 1;\ndeltaT 0.01;\n"
      "writeControl runTime;\nwriteInterval 0.1;\n";
  std::string properties =
      "gravity (0 -9.81);\npositions ((0 0) (1 2) (-1 0.5));\nvelocities ((1 5) (0 0) (-2 3));\nspacing "
      "0.1;\n";

  explicit BallisticCase(const std::string& name = "ballistic") {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir = fs::path(MLPGR_BINARY_DIR) / "tests" / "scratch" /
          (std::string(info->test_suite_name()) + "." + info->name()) / name;
    fs::remove_all(dir);
    fs::create_directories(dir / "0");
  }
  void write() const {
    const std::string header = "FoamFile\n{\n    format ascii;\n    class dictionary;\n    object ";
    writeText(dir / "system" / "controlDict", header + "controlDict;\n}\n" + control);
    writeText(dir / "constant" / "ballisticProperties", header + "ballisticProperties;\n}\n" + properties);
  }
  /// Time directory names and other entries at the top of the case (sorted).
  std::vector<std::string> entries() const {
    std::vector<std::string> names;
    for (const auto& item : fs::directory_iterator(dir)) names.push_back(item.path().filename().string());
    std::sort(names.begin(), names.end());
    return names;
  }
  /// Every path under the case with its size (to show that nothing changed).
  std::string snapshot() const {
    std::vector<std::string> lines;
    for (const auto& item : fs::recursive_directory_iterator(dir))
      lines.push_back(fs::relative(item.path(), dir).string() +
                      (item.is_regular_file() ? " " + std::to_string(item.file_size()) : ""));
    std::sort(lines.begin(), lines.end());
    std::string out;
    for (const auto& l : lines) out += l + "\n";
    return out;
  }
  fs::path series() const { return dir / (dir.filename().string() + ".pvd"); }
};

struct RunResult {
  int exitCode = -1;
  std::string output;  ///< stdout and stderr
};

/// Runs `program args` in the case folder's parent with `-case <dir>`.
inline RunResult runProgram(const std::string& program, const fs::path& caseDir,
                            const std::string& args = "") {
  const fs::path log = caseDir.parent_path() / (caseDir.filename().string() + ".log");
  fs::create_directories(caseDir.parent_path());
  const std::string command =
      "'" + program + "' -case '" + caseDir.string() + "' " + args + " > '" + log.string() + "' 2>&1";
  const int status = std::system(command.c_str());
  RunResult result;
  result.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  result.output = readText(log);
  return result;
}

inline bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

}  // namespace mlpgr::testing
