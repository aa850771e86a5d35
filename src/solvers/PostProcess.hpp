#pragma once
// The post-processing utilities mlpgrProbes and sampleFreeSurface: they compute, from the written
// time directories (<time>/particles.vtp), the same quantities as the in-run function objects,
// through the same objects (SamplingFunctionObject::sampleNow) and the same file format.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "particles/ParticleSet.hpp"
#include "solvers/SolverModule.hpp"

namespace mlpgr::solvers {

/// A solver module that only holds one particle state read from a file, so that function objects
/// can sample written time directories (and tests can feed them chosen states).
class ParticleSnapshotModule : public SolverModule {
 public:
  std::string name() const override { return "particleSnapshot"; }
  void read(const CaseContext&, io::Diagnostics&) override {}
  void readState(const io::Dictionary&) override {}
  double maxDeltaT(double) const override { return 0.0; }
  double courantNumber(double) const override { return 0.0; }
  void solveStep(double, double) override {}
  std::vector<std::string> write(const std::filesystem::path&, double, io::vtk::Format) const override {
    return {};
  }
  void writeState(io::Dictionary&) const override {}
  std::vector<std::string> stepReport() const override { return {}; }
  std::size_t particleCount() const override { return set_.size(); }
  const particles::ParticleSet* particleSet() const override { return &set_; }
  double particleSpacing() const override { return dx_; }

  /// Sets the state: the particles and their spacing dx [m].
  void setState(particles::ParticleSet set, double dx) {
    set_ = std::move(set);
    dx_ = dx;
  }
  /// Reads <dir>/particles.vtp (IoError naming the file if missing); dx from the file (> 0 or InputError).
  void readTimeDirectory(const std::filesystem::path& dir);

 private:
  particles::ParticleSet set_;
  double dx_ = 0.0;
};

/// Options shared by the two utilities (OpenFOAM names: -case, -time, -latestTime, -dict).
struct PostProcessOptions {
  std::filesystem::path caseDir = ".";
  std::optional<std::string> time;  ///< -time RANGES
  bool latestTime = false;
  std::optional<std::filesystem::path> dict;  ///< mlpgrProbes only: the functions dictionary
};

/// mlpgrProbes: runs the waveGauges, probes and forces entries of `functions` in
/// system/controlDict (or of the -dict file: its `functions` sub-dictionary, or the whole file)
/// over the selected time directories, writing postProcessing/<name>/<firstTime>/ (files replaced).
/// Other function object types are skipped with a log line. Returns the files written. Throws
/// InputError (bad selection, dictionary errors, no sampling function object) or IoError.
std::vector<std::filesystem::path> runProbes(const PostProcessOptions& options);

/// sampleFreeSurface: for every selected time, postProcessing/sampleFreeSurface/<time>/freeSurface.dat
/// with the columns x [m], z [m], p [Pa] of the FreeSurface particles sorted by x. Returns the files.
std::vector<std::filesystem::path> runSampleFreeSurface(const PostProcessOptions& options);

/// main() of the two programs: options, -help, errors printed with a non-zero exit code.
int mlpgrProbesMain(int argc, char** argv);
int sampleFreeSurfaceMain(int argc, char** argv);

}  // namespace mlpgr::solvers
