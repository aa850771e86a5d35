#include "solvers/Application.hpp"

#include <unistd.h>

#include <algorithm>
#include <boost/program_options.hpp>
#include <chrono>
#include <ctime>
#include <filesystem>
#include <optional>
#include <sstream>

#include "core/Error.hpp"
#include "core/Log.hpp"
#include "core/Threads.hpp"
#include "io/case/TimeDirectory.hpp"
#include "solvers/CaseSetup.hpp"
#include "solvers/RunLoop.hpp"

#ifndef MLPGR_VERSION
#define MLPGR_VERSION "unknown"
#endif

namespace mlpgr::solvers {

namespace fs = std::filesystem;
namespace po = boost::program_options;

namespace {

struct Options {
  fs::path caseDir = ".";
  bool help = false;
};

po::options_description optionTable() {
  po::options_description table("Options");
  table.add_options()("case", po::value<std::string>()->value_name("DIR"), "case directory (default: .)")(
      "help", "print this usage and exit");
  return table;
}

std::string usage(const ApplicationInfo& info) {
  return "Usage: " + info.name + " [OPTIONS]\n" + info.description +
         "\n\nOptions:\n"
         "  -case DIR   case directory (default: the current directory)\n"
         "  -help       print this usage and exit\n";
}

/// OpenFOAM-style single-dash long options ("-case DIR"); "--case" works too.
std::optional<Options> parseOptions(int argc, char** argv, const ApplicationInfo& info) {
  namespace style = po::command_line_style;
  po::variables_map values;
  const po::options_description table = optionTable();  // the parsed options point to it
  try {
    const auto parsed = po::command_line_parser(argc, argv)
                            .options(table)
                            .style(style::allow_long | style::long_allow_next | style::long_allow_adjacent |
                                   style::allow_long_disguise)
                            .allow_unregistered()
                            .run();
    const auto unknown = po::collect_unrecognized(parsed.options, po::include_positional);
    if (!unknown.empty()) {
      const bool isOption = unknown.front().starts_with("-");
      printError(std::string(isOption ? "unknown option '" : "unexpected argument '") + unknown.front() +
                 "'\n\n" + usage(info));
      return std::nullopt;
    }
    po::store(parsed, values);
    po::notify(values);
  } catch (const po::error& error) {
    printError(std::string(error.what()) + "\n\n" + usage(info));
    return std::nullopt;
  }
  Options options;
  options.help = values.count("help") > 0;
  if (values.count("case")) options.caseDir = values["case"].as<std::string>();
  return options;
}

std::string hostName() {
  char buffer[256] = {};
  if (::gethostname(buffer, sizeof buffer - 1) != 0) return "unknown";
  return buffer;
}

std::string nowText() {
  const std::time_t now = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  std::tm local{};
  ::localtime_r(&now, &local);
  char buffer[64];
  std::strftime(buffer, sizeof buffer, "%b %d %Y  %H:%M:%S", &local);
  return buffer;
}

void printBanner(const ApplicationInfo& info, int argc, char** argv, const fs::path& caseDir) {
  const std::string rule(79, '-');
  std::string exec;
  for (int i = 0; i < argc; ++i) exec += (i ? " " : "") + std::string(argv[i]);
  Log::info(rule);
  Log::info("  " + info.name + "  (mlpgrFsi " MLPGR_VERSION ")  " + info.description);
  Log::info(rule);
  Log::info("Build    : mlpgrFsi " MLPGR_VERSION);
  Log::info("Exec     : " + exec);
  Log::info("Date     : " + nowText());
  Log::info("Host     : " + hostName());
  Log::info("PID      : " + std::to_string(static_cast<long>(::getpid())));
  Log::info("Case     : " + caseDir.string());
  Log::info("nThreads : " + std::to_string(threadCount()) + " (OpenMP)");
  Log::info(rule + "\n");
}

fs::path absoluteCase(const fs::path& caseDir) {
  std::error_code ec;
  fs::path p = fs::weakly_canonical(fs::absolute(caseDir), ec);
  return ec ? caseDir : p;
}

void printSettings(const CaseSetup& setup) {
  Log::info("Run control (system/controlDict; defaults marked):");
  for (const auto& line : formatSettings(setup.settings)) Log::info(line);
  if (setup.start)
    Log::info("Starting from time directory " + setup.start->directory.name + " (time " +
              io::timeName(setup.start->state.time, 17) + " s, step " +
              std::to_string(setup.start->state.index) + ")");
}

/// Texts of `messages`, each once (checkCase parses some files twice), in order.
std::vector<std::string> uniqueTexts(const std::vector<io::Diagnostics::Message>& messages) {
  std::vector<std::string> texts;
  for (const auto& m : messages)
    if (std::find(texts.begin(), texts.end(), m.text) == texts.end()) texts.push_back(m.text);
  return texts;
}

void printDiagnostics(const io::Diagnostics& diagnostics) {
  for (const auto& text : uniqueTexts(diagnostics.warnings())) Log::warning(text);
  if (!diagnostics.hasErrors()) return;
  const auto errors = uniqueTexts(diagnostics.errors());
  std::string text = std::to_string(errors.size()) + " error(s) in the case:";
  for (const auto& error : errors) text += "\n" + error;
  printError(text);
}

/// Parses the options and prints the banner; returns the case or an exit code.
struct Startup {
  std::optional<fs::path> caseDir;
  int exitCode = 0;
};

Startup start(int argc, char** argv, const ApplicationInfo& info) {
  const auto options = parseOptions(argc, argv, info);
  if (!options) return {std::nullopt, 1};
  if (options->help) {
    Log::info(usage(info));
    return {std::nullopt, 0};
  }
  const fs::path caseDir = absoluteCase(options->caseDir);
  printBanner(info, argc, argv, caseDir);
  if (!fs::is_directory(caseDir)) {
    printError("case directory '" + caseDir.string() + "' does not exist");
    return {std::nullopt, 1};
  }
  return {caseDir, 0};
}

}  // namespace

int runApplication(int argc, char** argv, const ApplicationInfo& info, SolverModuleFactory factory) {
  const Startup startup = start(argc, argv, info);
  if (!startup.caseDir) return startup.exitCode;
  try {
    io::Diagnostics diagnostics;
    auto setup = readCase(*startup.caseDir, factory, diagnostics);
    printDiagnostics(diagnostics);
    if (diagnostics.hasErrors()) {
      printError("Nothing was run or written.");
      return 1;
    }
    if (setup->control.application != info.name)
      Log::warning("controlDict names application '" + setup->control.application + "' but this is " +
                   info.name);
    io::cleanStaleTemporaries(*startup.caseDir);
    printSettings(*setup);
    return runTimeLoop(*setup);
  } catch (const std::exception& error) {
    printError(error.what());
    return 1;
  }
}

int runCheckCase(int argc, char** argv, const ApplicationInfo& info, SolverModuleFactory factory) {
  const Startup startup = start(argc, argv, info);
  if (!startup.caseDir) return startup.exitCode;
  try {
    io::Diagnostics diagnostics;
    const int parsed = parseCaseDictionaries(*startup.caseDir, diagnostics);
    Log::info("Parsed " + std::to_string(parsed) + " dictionaries under system/ and constant/");
    const auto setup = readCase(*startup.caseDir, factory, diagnostics);
    printSettings(*setup);
    printDiagnostics(diagnostics);
    if (diagnostics.hasErrors()) return 1;
    Log::info("\nThe case is consistent: no errors, " +
              std::to_string(uniqueTexts(diagnostics.warnings()).size()) + " warning(s).");
    return 0;
  } catch (const std::exception& error) {
    printError(error.what());
    return 1;
  }
}

}  // namespace mlpgr::solvers
