#include "solvers/PostProcess.hpp"

#include <boost/program_options.hpp>

#include "core/AtomicFile.hpp"
#include "core/Error.hpp"
#include "core/Log.hpp"
#include "io/case/TimeDirectory.hpp"
#include "particles/ParticleFile.hpp"
#include "solvers/CommandLine.hpp"
#include "solvers/FunctionObject.hpp"
#include "solvers/PostProcessingFile.hpp"
#include "solvers/RunLoop.hpp"
#include "solvers/Sampling.hpp"
#include "solvers/SamplingFunctionObject.hpp"
#include "solvers/TimeSelection.hpp"

namespace mlpgr::solvers {

namespace fs = std::filesystem;
namespace po = boost::program_options;

void ParticleSnapshotModule::readTimeDirectory(const fs::path& dir) {
  particles::ParticleFileHeader header;
  auto set = particles::readParticleFile(dir / "particles.vtp", header);
  if (!(header.spacing > 0.0))
    throw InputError((dir / "particles.vtp").string() + ": no particle spacing dx in the file");
  setState(std::move(set), header.spacing);
}

namespace {

std::vector<io::TimeDirectory> selectedTimes(const PostProcessOptions& options) {
  if (!fs::is_directory(options.caseDir))
    throw InputError("case directory '" + options.caseDir.string() + "' does not exist");
  const auto ranges = options.time ? parseTimeRanges(*options.time) : std::vector<TimeRange>{};
  return selectTimes(io::listTimeDirectories(options.caseDir), ranges, options.latestTime,
                     options.caseDir.string());
}

/// writePrecision of system/controlDict when it is there and says so, else 6.
int writePrecisionOf(const fs::path& caseDir) {
  const fs::path file = caseDir / "system" / "controlDict";
  if (!fs::exists(file)) return 6;
  const auto dict = io::Dictionary::fromFile(file);
  const io::Entry* entry = dict.findEntry("writePrecision");
  if (!entry || entry->tokens.size() != 1 || !entry->tokens.front().isNumber()) return 6;
  return static_cast<int>(entry->tokens.front().asNumber());
}

/// The dictionary holding the function objects: -dict FILE (its `functions`, or all of it) or
/// system/controlDict's `functions`.
struct FunctionsSource {
  io::Dictionary file;
  const io::Dictionary* functions = nullptr;
  std::string name;
};

void readFunctions(const PostProcessOptions& options, FunctionsSource& source) {
  const fs::path path = options.dict ? *options.dict : options.caseDir / "system" / "controlDict";
  if (!fs::exists(path)) throw InputError("cannot find " + path.string());
  source.file = io::Dictionary::fromFile(path);
  source.name = path.string();
  source.functions = source.file.findDict("functions");
  if (!source.functions && options.dict) source.functions = &source.file;
  if (!source.functions) throw InputError(path.string() + ": no 'functions' sub-dictionary");
}

void printWarnings(const io::Diagnostics& diagnostics) {
  for (const auto& warning : diagnostics.warnings()) Log::warning(warning.text);
}

/// The entries of `functions` whose type this program knows; the others (types of another module,
/// such as plateProbes of the FSI solver, which need its state) are skipped with a log line.
io::Dictionary knownFunctions(const io::Dictionary& functions) {
  io::Dictionary known(functions.name(), functions.position());
  for (const io::Entry& entry : functions.entries()) {
    const io::Dictionary* dict = entry.isDict() ? &entry.tokens.front().asDict() : nullptr;
    const io::Entry* type = dict ? dict->findEntry("type") : nullptr;
    if (type && type->tokens.size() == 1 && type->tokens.front().isWord() &&
        !FunctionObjectRegistry::instance().find(type->tokens.front().text())) {
      Log::info("Skipping function object '" + entry.key + "' (type " + type->tokens.front().text() +
                "): it needs the solver's state and is computed only during a run");
      continue;
    }
    known.set(entry);
  }
  return known;
}

std::vector<fs::path> writtenFiles(const std::vector<SamplingFunctionObject*>& samplers) {
  std::vector<fs::path> files;
  for (const auto* sampler : samplers)
    for (const auto& file : sampler->files())
      if (!file.path().empty()) files.push_back(file.path());
  return files;
}
}  // namespace

std::vector<fs::path> runProbes(const PostProcessOptions& options) {
  const auto times = selectedTimes(options);
  FunctionsSource source;
  readFunctions(options, source);
  ParticleSnapshotModule module;
  module.readTimeDirectory(times.front().path);
  io::ControlConfig control;
  control.writePrecision = writePrecisionOf(options.caseDir);
  const FunctionObjectContext context{options.caseDir, times.front().name, times.front().time, &control,
                                      &module};
  io::Diagnostics diagnostics;
  const io::Dictionary functions = knownFunctions(*source.functions);
  auto objects = createFunctionObjects(&functions, context, diagnostics);
  printWarnings(diagnostics);
  if (diagnostics.hasErrors()) throw InputError(diagnostics.format());

  std::vector<SamplingFunctionObject*> samplers;
  for (auto& object : objects) {
    if (auto* sampler = dynamic_cast<SamplingFunctionObject*>(object.get())) {
      sampler->setPostProcessing();
      samplers.push_back(sampler);
    } else {
      Log::info("Skipping function object '" + object->name() + "': it has nothing to compute afterwards");
    }
  }
  if (samplers.empty())
    throw InputError(source.name + ": no waveGauges, probes or forces function object in 'functions'");
  for (std::size_t t = 0; t < times.size(); ++t) {
    if (t > 0) module.readTimeDirectory(times[t].path);
    Log::info("Time = " + times[t].name);
    for (auto* sampler : samplers) sampler->sampleNow(times[t].time);
  }
  for (auto* sampler : samplers) sampler->flush();
  const auto files = writtenFiles(samplers);
  for (const auto& file : files) Log::info("Wrote " + file.string());
  return files;
}

std::vector<fs::path> runSampleFreeSurface(const PostProcessOptions& options) {
  const auto times = selectedTimes(options);
  const int precision = writePrecisionOf(options.caseDir);
  std::vector<fs::path> files;
  for (const auto& time : times) {
    ParticleSnapshotModule module;
    module.readTimeDirectory(time.path);
    std::string text = "# sampleFreeSurface: the FreeSurface particles of time " + time.name +
                       " s sorted by x\n# x[m]  z[m]  p[Pa]\n";
    for (const auto& point : freeSurfaceProfile(*module.particleSet()))
      text += formatNumber(point.x, precision) + ' ' + formatNumber(point.z, precision) + ' ' +
              formatNumber(point.p, precision) + '\n';
    const fs::path file =
        options.caseDir / "postProcessing" / "sampleFreeSurface" / time.name / "freeSurface.dat";
    fs::create_directories(file.parent_path());
    writeFileAtomic(file, text);
    Log::info("Time = " + time.name + ": wrote " + file.string());
    files.push_back(file);
  }
  return files;
}

namespace {

const char* const probesUsage =
    "Usage: mlpgrProbes [-case DIR] [-time RANGES] [-latestTime] [-dict FILE] [-help]\n"
    "Computes the waveGauges, probes and forces function objects of system/controlDict (or of FILE)\n"
    "from the written time directories, into postProcessing/<name>/<firstTime>/.\n"
    "  -case DIR      case directory (default: the current directory)\n"
    "  -time RANGES   times to process: 0.5:1.5, 1,2,3, :1, 2: or a comma-separated mix (default: all)\n"
    "  -latestTime    process the latest time (added to -time if both are given)\n"
    "  -dict FILE     read the function objects from FILE (its 'functions' sub-dictionary, or all of it)\n"
    "  -help          print this help\n";

const char* const freeSurfaceUsage =
    "Usage: sampleFreeSurface [-case DIR] [-time RANGES] [-latestTime] [-help]\n"
    "Writes postProcessing/sampleFreeSurface/<time>/freeSurface.dat: x z p of the free-surface\n"
    "particles sorted by x, for every selected time directory.\n"
    "  -case DIR      case directory (default: the current directory)\n"
    "  -time RANGES   times to process: 0.5:1.5, 1,2,3, :1, 2: or a comma-separated mix (default: all)\n"
    "  -latestTime    process the latest time (added to -time if both are given)\n"
    "  -help          print this help\n";

/// Parses the options; nullopt when the program is to exit with `exitCode` (help or an error).
std::optional<PostProcessOptions> parseOptions(int argc, char** argv, const std::string& program,
                                               bool withDict, const char* usage, int& exitCode) {
  po::options_description table("Options");
  table.add_options()("help", "help")("case", po::value<std::string>(), "case")(
      "time", po::value<std::string>(), "time")("latestTime", "latest");
  if (withDict) table.add_options()("dict", po::value<std::string>(), "dict");
  po::variables_map values;
  if (const std::string error = parseFoamStyleOptions(argc, argv, table, values); !error.empty()) {
    printError(program + ": " + error + "\n\n" + usage);
    exitCode = 1;
    return std::nullopt;
  }
  if (values.count("help")) {
    Log::info(usage);
    exitCode = 0;
    return std::nullopt;
  }
  PostProcessOptions options;
  if (values.count("case")) options.caseDir = values["case"].as<std::string>();
  if (values.count("time")) options.time = values["time"].as<std::string>();
  options.latestTime = values.count("latestTime") > 0;
  if (withDict && values.count("dict")) options.dict = fs::path(values["dict"].as<std::string>());
  return options;
}

template <class Run>
int runProgram(int argc, char** argv, const std::string& program, bool withDict, const char* usage, Run run) {
  int exitCode = 0;
  const auto options = parseOptions(argc, argv, program, withDict, usage, exitCode);
  if (!options) return exitCode;
  try {
    run(*options);
  } catch (const std::exception& error) {
    printError(program + ": " + error.what());
    return 1;
  }
  return 0;
}
}  // namespace

int mlpgrProbesMain(int argc, char** argv) {
  return runProgram(argc, argv, "mlpgrProbes", true, probesUsage,
                    [](const PostProcessOptions& options) { runProbes(options); });
}

int sampleFreeSurfaceMain(int argc, char** argv) {
  return runProgram(argc, argv, "sampleFreeSurface", false, freeSurfaceUsage,
                    [](const PostProcessOptions& options) { runSampleFreeSurface(options); });
}

}  // namespace mlpgr::solvers
