#include "seedParticles/SeedCase.hpp"

#include "core/Error.hpp"
#include "core/Log.hpp"
#include "io/dictionary/Dictionary.hpp"
#include "io/dictionary/KeySchema.hpp"
#include "particles/ParticleFile.hpp"

namespace mlpgr::seeding {

std::filesystem::path particleFileOf(const std::filesystem::path& caseDir) {
  return caseDir / "0" / "particles.vtp";
}

SeedResult seedCase(const SeedCaseOptions& options) {
  const std::filesystem::path dictFile =
      options.dictionary.empty() ? options.caseDir / "system" / "seedParticlesDict" : options.dictionary;
  if (!std::filesystem::is_regular_file(dictFile))
    throw InputError("cannot find the dictionary " + dictFile.string() +
                     (options.dictionary.empty() ? " (is -case pointing at a case directory?)" : ""));
  const io::Dictionary dict = io::Dictionary::fromFile(dictFile);
  io::Diagnostics diagnostics;
  const SeedConfig config = readSeedConfig(dict, diagnostics);
  diagnostics.throwIfErrors();

  SeedResult result = seedParticles(config);
  for (const std::string& line : summaryLines(config, result)) Log::info(line);

  const std::filesystem::path target = particleFileOf(options.caseDir);
  std::filesystem::create_directories(target.parent_path());
  particles::ParticleFileHeader header;
  header.time = 0.0;
  header.spacing = config.dx;
  particles::writeParticleFile(target, result.particles, header, options.format);
  Log::info("  wrote " + target.string());
  return result;
}

}  // namespace mlpgr::seeding
