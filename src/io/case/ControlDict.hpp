#pragma once
// Run control read from system/controlDict (OpenFOAM keywords): start, stop, time step, writing.
// Times and intervals are in seconds of simulated time, except writeInterval under
// `writeControl timeStep`, which counts steps.
#include <string>
#include <vector>

#include "io/dictionary/Dictionary.hpp"
#include "io/dictionary/KeySchema.hpp"
#include "io/vtk/VtkPolyData.hpp"

namespace mlpgr::io {

enum class StartFrom { FirstTime, StartTime, LatestTime };
enum class StopAt { EndTime, WriteNow, NoWriteNow, NextWrite };
enum class WriteControl { TimeStep, RunTime, AdjustableRunTime };

std::string toString(StartFrom value);
std::string toString(StopAt value);
std::string toString(WriteControl value);

/// The declared keys of system/controlDict (registered in SchemaRegistry).
const DictSchema& controlDictSchema();

/// The settings of system/controlDict, filled once by read(). Times in [s].
struct ControlConfig {
  std::string application = "mlpgrFsiFoam";
  StartFrom startFrom = StartFrom::LatestTime;
  double startTime = 0.0;
  StopAt stopAt = StopAt::EndTime;
  double endTime = 0.0;
  double deltaT = 0.0;
  WriteControl writeControl = WriteControl::RunTime;
  double writeInterval = 0.0;  ///< [s], or [steps] for WriteControl::TimeStep
  int purgeWrite = 0;          ///< keep this many newest time directories (0 = all)
  vtk::Format writeFormat = vtk::Format::Binary;
  int writePrecision = 6;  ///< significant digits of ascii output of function objects
  int timePrecision = 6;   ///< significant digits of time directory names
  bool adjustTimeStep = false;
  double maxCo = 0.5;      ///< [-]
  double maxDeltaT = 1.0;  ///< [s]
  bool runTimeModifiable = true;
  /// The `functions {}` sub-dictionary (points into the dictionary given to read(); valid while
  /// that dictionary lives), or nullptr.
  const Dictionary* functions = nullptr;

  /// Every key as it took effect (for the start-up listing; defaults marked).
  std::vector<EffectiveSetting> settings;

  /// Reads and validates `dict` against controlDictSchema(); every problem goes to `diagnostics`
  /// (undeclared keys included, with "did you mean"). Values of bad entries fall back to defaults.
  static ControlConfig read(const Dictionary& dict, Diagnostics& diagnostics);
};

}  // namespace mlpgr::io
