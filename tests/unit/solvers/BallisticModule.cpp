#include "BallisticModule.hpp"

#include <chrono>
#include <cmath>
#include <csignal>
#include <fstream>
#include <limits>
#include <sstream>

#include "core/Error.hpp"

namespace mlpgr::testing {

namespace fs = std::filesystem;

const io::DictSchema& ballisticPropertiesSchema() {
  static const io::DictSchema schema = [] {
    io::DictSchema s;
    s.name = "ballisticProperties";
    s.file = "constant/ballisticProperties";
    s.doc = "Test module: particles thrown under gravity.";
    s.keys = {
        io::vectorKey("gravity", "(0 -9.81)", "m/s^2", "Gravitational acceleration."),
        io::typedKey("positions", io::KeyType::VectorList, std::nullopt, "m", "Initial positions."),
        io::typedKey("velocities", io::KeyType::VectorList, std::nullopt, "m/s", "Initial velocities."),
        io::scalarKey("spacing", "0.1", "m", "Length scale of the Courant number.", 0.0,
                      std::numeric_limits<double>::infinity(), true),
        io::integerKey("editControlDictAtStep", "-1", "Test hook: edit controlDict in this step of the run.",
                       -1, 1e9),
        io::stringKey("editControlDict", "\"\"",
                      "Test hook: entries appended to controlDict, e.g. \"stopAt writeNow;\"."),
        io::integerKey("raiseSignalAtStep", "-1", "Test hook: raise SIGTERM in this step of the run.", -1,
                       1e9),
        io::integerKey("numericalErrorAtStep", "-1", "Test hook: throw NumericalError in this step.", -1,
                       1e9),
        io::scalarKey("failWriteAtTime", "-1", "s", "Test hook: write() throws half-way from this time on."),
    };
    return s;
  }();
  return schema;
}

namespace {
const bool registered = (io::SchemaRegistry::instance().add(&ballisticPropertiesSchema()), true);
}

void BallisticModule::read(const solvers::CaseContext& context, io::Diagnostics& diagnostics) {
  (void)registered;
  caseDir_ = context.caseDir;
  const fs::path file = caseDir_ / "constant" / "ballisticProperties";
  try {
    properties_ = io::Dictionary::fromFile(file);
  } catch (const io::DictionaryParseError& error) {
    diagnostics.error(io::SourcePosition{}, error.what());  // what() has file:line
    return;
  } catch (const std::exception& error) {
    diagnostics.error(io::SourcePosition{}, file.string() + ": " + error.what());
    return;
  }
  io::DictReader reader(*properties_, ballisticPropertiesSchema(), diagnostics);
  gravity_ = reader.vector("gravity");
  positions_ = reader.vectorList("positions");
  velocities_ = reader.vectorList("velocities");
  spacing_ = reader.scalar("spacing");
  editControlDictAtStep_ = reader.integer("editControlDictAtStep");
  editControlDict_ = reader.string("editControlDict");
  raiseSignalAtStep_ = reader.integer("raiseSignalAtStep");
  numericalErrorAtStep_ = reader.integer("numericalErrorAtStep");
  failWriteAtTime_ = reader.scalar("failWriteAtTime");
  if (positions_.size() != velocities_.size())
    reader.error("velocities", "needs one velocity per position (" + std::to_string(positions_.size()) + ")");
  reader.finish();

  const fs::path saved = caseDir_ / context.startTimeName / "particles.vtp";
  if (!fs::exists(saved)) return;
  try {
    const io::vtk::PolyData data = io::vtk::readVtp(saved);
    positions_ = data.points;
    velocities_ = data.vectors.at("velocity");
  } catch (const std::exception& error) {
    diagnostics.error(io::SourcePosition{}, saved.string() + ": cannot restart: " + error.what());
  }
}

void BallisticModule::readState(const io::Dictionary& state) {
  if (const io::Entry* entry = state.findEntry("ballisticTotalSteps")) {
    entry->used = true;
    totalSteps_ = std::llround(entry->tokens.front().asNumber());
  }
}

double BallisticModule::maxSpeed() const {
  double speed = 0.0;
  for (const auto& u : velocities_) speed = std::max(speed, u.norm());
  return speed;
}

double BallisticModule::maxDeltaT(double maxCo) const {
  const double speed = maxSpeed();
  return speed > 0.0 ? maxCo * spacing_ / speed : std::numeric_limits<double>::infinity();
}

double BallisticModule::courantNumber(double dt) const { return maxSpeed() * dt / spacing_; }

void BallisticModule::solveStep(double, double dt) {
  ++runSteps_;
  ++totalSteps_;
  for (std::size_t i = 0; i < positions_.size(); ++i) {
    positions_[i] += velocities_[i] * dt + 0.5 * gravity_ * dt * dt;
    velocities_[i] += gravity_ * dt;
  }
  runTestHooks();
}

void BallisticModule::runTestHooks() {
  if (runSteps_ == editControlDictAtStep_) {
    const fs::path file = caseDir_ / "system" / "controlDict";
    std::ofstream(file, std::ios::app) << "\n" << editControlDict_ << "\n";
    // Make the change visible even on file systems with coarse time stamps.
    fs::last_write_time(file, fs::file_time_type::clock::now() + std::chrono::seconds(2));
  }
  if (runSteps_ == raiseSignalAtStep_) std::raise(SIGTERM);
  if (runSteps_ == numericalErrorAtStep_)
    throw NumericalError("ballistic test module: failure requested at step " + std::to_string(runSteps_));
}

std::vector<std::string> BallisticModule::write(const fs::path& dir, double time,
                                                io::vtk::Format format) const {
  io::vtk::PolyData data;
  data.points = positions_;
  data.vectors["velocity"] = velocities_;
  data.fieldData["time"] = time;
  io::vtk::writeVtp(dir / "particles.vtp", data, format);
  if (failWriteAtTime_ >= 0.0 && time >= failWriteAtTime_ - 1e-12)
    throw IoError("ballistic test module: write failed half-way at time " + std::to_string(time));
  return {"particles.vtp"};
}

void BallisticModule::writeState(io::Dictionary& state) const {
  state.setValue("ballisticTotalSteps", std::to_string(totalSteps_));
}

std::vector<std::string> BallisticModule::stepReport() const {
  std::ostringstream line;
  line << "Ballistic: " << positions_.size() << " particles, max speed " << maxSpeed() << " m/s";
  return {line.str()};
}

std::vector<const io::Dictionary*> BallisticModule::dictionaries() const {
  if (!properties_) return {};
  return {&*properties_};
}

std::unique_ptr<solvers::SolverModule> makeBallisticModule() { return std::make_unique<BallisticModule>(); }

}  // namespace mlpgr::testing
