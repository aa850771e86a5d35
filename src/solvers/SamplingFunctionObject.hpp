#pragma once
// Base of the function objects that sample the particles (waveGauges, probes, forces): the
// OpenFOAM write control (`writeControl timeStep|writeTime|runTime; writeInterval N;`), the
// start-time row, and the output files under postProcessing/<name>/<startTime>/ (see
// PostProcessingFile). A subclass says what its files are and computes one row per file from the
// particle set. The post-processing utilities drive the same objects through sampleNow().
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "io/dictionary/KeySchema.hpp"
#include "particles/ParticleSet.hpp"
#include "solvers/FunctionObject.hpp"
#include "solvers/PostProcessingFile.hpp"

namespace mlpgr::solvers {

/// When a sampling function object writes a row.
enum class SampleControl {
  TimeStep,   ///< every writeInterval steps (timeIndex a multiple of it)
  WriteTime,  ///< at every time directory write
  RunTime     ///< when the time passes a multiple of writeInterval [s]
};

/// The keys `writeControl` and `writeInterval` every sampling function object declares.
std::vector<io::KeyDecl> sampleControlKeys();

/// One output file of a sampling function object: its name and header lines (without "# ").
struct SampleFileSpec {
  std::string fileName;
  std::vector<std::string> header;
};

class SamplingFunctionObject : public FunctionObject {
 public:
  /// Reads writeControl and writeInterval from `reader`.
  SamplingFunctionObject(std::string name, io::DictReader& reader, const FunctionObjectContext& context);

  std::string name() const override { return name_; }
  void execute(const StepInfo& step) override;
  void write(const std::string& timeName) override;
  void end() override;

  /// Samples the module's current particles as time `time` and appends the rows (whatever the
  /// write control says). Throws InputError when the module has no particles or the object's
  /// input does not fit them (an unknown patch).
  void sampleNow(double time);
  /// Post-processing: files are always created new under the start time (no restart rule), and
  /// the start-time row is not written by itself.
  void setPostProcessing();
  /// Writes buffered rows.
  void flush();
  /// The files (paths known once written).
  const std::vector<PostProcessingFile>& files() const { return files_; }

 protected:
  /// Called by the subclass constructor once its input is read: creates the files and, if the
  /// module already holds the start state and `sampleStart`, samples it for the start-time row.
  void initialise(std::vector<SampleFileSpec> specs, bool sampleStart = true);
  /// One row of values per file, in the order of the specs.
  virtual std::vector<std::vector<double>> sample(const particles::ParticleSet& set, double dx) const = 0;
  /// The particle set and spacing of the module; nullptr when there is none (or it is empty).
  const particles::ParticleSet* particles() const;
  double spacing() const;
  const FunctionObjectContext& context() const { return context_; }

 private:
  bool due(const StepInfo& step);
  /// Appends the start-time row sampled at construction, once.
  void writeStartRows();
  void appendRows(double time, const std::vector<std::vector<double>>& rows);

  std::string name_;
  FunctionObjectContext context_;
  SampleControl control_ = SampleControl::TimeStep;
  double interval_ = 1.0;
  long long lastRunTimeIndex_ = 0;
  double lastTime_ = 0.0;
  std::vector<PostProcessingFile> files_;
  std::optional<std::vector<std::vector<double>>> startRows_;
};

/// "(x z)" with `precision` significant digits, for header lines.
std::string formatPoint(double x, double z, int precision = 6);
std::string formatNumber(double value, int precision = 6);

}  // namespace mlpgr::solvers
