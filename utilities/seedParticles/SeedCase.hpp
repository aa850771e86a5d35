#pragma once
// seedParticles on a case directory: read system/seedParticlesDict, seed, write 0/particles.vtp.
#include <filesystem>

#include "io/vtk/VtkPolyData.hpp"
#include "seedParticles/Seeder.hpp"

namespace mlpgr::seeding {

struct SeedCaseOptions {
  std::filesystem::path caseDir{"."};
  std::filesystem::path dictionary;  ///< empty: <caseDir>/system/seedParticlesDict
  io::vtk::Format format = io::vtk::Format::Binary;
};

/// <caseDir>/0/particles.vtp
std::filesystem::path particleFileOf(const std::filesystem::path& caseDir);

/// Reads the dictionary, seeds, logs the summary and writes the particle file atomically (creating
/// 0/ if needed). On any error (InputError, DictionaryParseError, IoError) nothing is written.
SeedResult seedCase(const SeedCaseOptions& options);

}  // namespace mlpgr::seeding
