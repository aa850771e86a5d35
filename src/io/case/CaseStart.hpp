#pragma once
// Choosing the time directory a run starts from (startFrom firstTime | startTime | latestTime)
// and reading back its `uniform/time` (time value, step index, last time steps, module state).
#include <filesystem>
#include <optional>

#include "io/case/ControlDict.hpp"
#include "io/case/RunTime.hpp"
#include "io/case/TimeDirectory.hpp"
#include "io/dictionary/Dictionary.hpp"
#include "io/dictionary/KeySchema.hpp"

namespace mlpgr::io {

/// The start time directory chosen by `config.startFrom`; an error in `diagnostics` (at the
/// position of the startFrom / startTime entry of `controlDict`) when there is none.
std::optional<TimeDirectory> selectStartDirectory(const std::filesystem::path& caseDir,
                                                  const ControlConfig& config, const Dictionary& controlDict,
                                                  Diagnostics& diagnostics);

/// Declared keys of `uniform/time` written by TimeDirectoryWriter (the module adds its own).
const DictSchema& uniformTimeSchema();

/// The start of a run: the time directory, its StartState, and its `uniform/time` if it has one.
struct StartRecord {
  TimeDirectory directory;
  StartState state;
  std::optional<Dictionary> uniformTime;
};

/// Reads `<directory>/uniform/time` if present (errors into `diagnostics`). Without the file the
/// start is the directory's time with step index 0 (the initial conditions).
StartRecord readStartRecord(const TimeDirectory& directory, Diagnostics& diagnostics);

}  // namespace mlpgr::io
