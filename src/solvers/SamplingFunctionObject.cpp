#include "solvers/SamplingFunctionObject.hpp"

#include <cmath>
#include <cstdio>
#include <limits>

#include "core/Error.hpp"
#include "solvers/SolverModule.hpp"

namespace mlpgr::solvers {

std::vector<io::KeyDecl> sampleControlKeys() {
  return {io::wordKey("writeControl", "timeStep", {"timeStep", "writeTime", "runTime"},
                      "When a row is written: every writeInterval steps, at every time directory write, "
                      "or every writeInterval seconds of simulated time."),
          io::scalarKey("writeInterval", "1", "steps or s",
                        "Steps between rows (timeStep, a whole number) or simulated time between rows "
                        "(runTime) [s]; not used with writeTime.",
                        0.0, std::numeric_limits<double>::infinity(), true)};
}

namespace {
SampleControl controlFromWord(const std::string& word) {
  if (word == "writeTime") return SampleControl::WriteTime;
  if (word == "runTime") return SampleControl::RunTime;
  return SampleControl::TimeStep;
}

/// Index of the runTime interval that time t lies in (t slightly below a multiple counts as on it).
long long runTimeIndex(double t, double interval) {
  return static_cast<long long>(std::floor(t / interval + PostProcessingFile::timeTolerance(t / interval)));
}
}  // namespace

SamplingFunctionObject::SamplingFunctionObject(std::string name, io::DictReader& reader,
                                               const FunctionObjectContext& context)
    : name_(std::move(name)), context_(context), lastTime_(context.startTime) {
  control_ = controlFromWord(reader.word("writeControl"));
  interval_ = reader.scalar("writeInterval");
  if (control_ == SampleControl::TimeStep && std::floor(interval_) != interval_) {
    reader.error("writeInterval",
                 "with writeControl timeStep, writeInterval counts steps: expected a whole "
                 "number >= 1, got " +
                     formatNumber(interval_));
    interval_ = 1.0;
  }
  if (!(interval_ > 0.0)) interval_ = 1.0;
  lastRunTimeIndex_ = runTimeIndex(context.startTime, interval_);
}

std::string formatNumber(double value, int precision) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*g", precision, value);
  return buffer;
}

std::string formatPoint(double x, double z, int precision) {
  return "(" + formatNumber(x, precision) + " " + formatNumber(z, precision) + ")";
}

const particles::ParticleSet* SamplingFunctionObject::particles() const {
  if (!context_.module) return nullptr;
  const particles::ParticleSet* set = context_.module->particleSet();
  return set && !set->empty() ? set : nullptr;
}

double SamplingFunctionObject::spacing() const {
  return context_.module ? context_.module->particleSpacing() : 0.0;
}

void SamplingFunctionObject::initialise(std::vector<SampleFileSpec> specs, bool sampleStart) {
  const int precision = context_.control ? context_.control->writePrecision : 6;
  const auto objectDir = context_.caseDir / "postProcessing" / name_;
  for (auto& spec : specs)
    files_.emplace_back(objectDir, spec.fileName, context_.startTimeName, context_.startTime,
                        std::move(spec.header), precision, PostProcessingFile::Mode::ContinueRun);
  const auto* set = particles();
  if (!sampleStart || !set) return;
  try {
    startRows_ = sample(*set, spacing());
  } catch (const InputError&) {  // reported again, with its reason, at the first sample of the run
    startRows_.reset();
  }
}

void SamplingFunctionObject::setPostProcessing() {
  for (auto& file : files_) file.setMode(PostProcessingFile::Mode::Overwrite);
  startRows_.reset();
}

void SamplingFunctionObject::appendRows(double time, const std::vector<std::vector<double>>& rows) {
  for (std::size_t f = 0; f < files_.size() && f < rows.size(); ++f) files_[f].append(time, rows[f]);
}

void SamplingFunctionObject::writeStartRows() {
  if (!startRows_) return;
  appendRows(context_.startTime, *startRows_);
  startRows_.reset();
}

void SamplingFunctionObject::sampleNow(double time) {
  const auto* set = particles();
  if (!set) throw InputError("function object '" + name_ + "': the solver module has no particles to sample");
  writeStartRows();
  appendRows(time, sample(*set, spacing()));
}

bool SamplingFunctionObject::due(const StepInfo& step) {
  switch (control_) {
    case SampleControl::TimeStep: return step.timeIndex % static_cast<long long>(interval_) == 0;
    case SampleControl::WriteTime: return false;
    case SampleControl::RunTime: {
      const long long index = runTimeIndex(step.time, interval_);
      if (index <= lastRunTimeIndex_) return false;
      lastRunTimeIndex_ = index;
      return true;
    }
  }
  return false;
}

void SamplingFunctionObject::execute(const StepInfo& step) {
  writeStartRows();
  lastTime_ = step.time;
  if (due(step)) sampleNow(step.time);
}

void SamplingFunctionObject::write(const std::string&) {
  if (control_ == SampleControl::WriteTime) sampleNow(lastTime_);
  flush();
}

void SamplingFunctionObject::end() {
  writeStartRows();
  flush();
}

void SamplingFunctionObject::flush() {
  for (auto& file : files_) file.flush();
}

}  // namespace mlpgr::solvers
