#pragma once
// VTK XML PolyData (.vtp) files for particles and structure polylines, and the ParaView .pvd
// time series. Points in the x-z plane are written as (x, 0, z) so ParaView shows the physical
// plane; on reading, (x, y, z) maps back to (x, z). Values are written in double precision
// whatever the format, so a restart from a .vtp continues bitwise.
#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "core/Types.hpp"

namespace mlpgr::io::vtk {

/// Binary = raw appended data, uncompressed (the default). Ascii is for inspection: VTK 9.1 cannot
/// read back its own ascii file when a vector field or the points hold a non-finite value or a norm
/// above ~1e154 (it writes an "inf" range key), so restart files should stay Binary.
enum class Format { Ascii, Binary };

/// Points with named per-point fields, optional polylines, and named field-data scalars.
struct PolyData {
  std::vector<Vec2> points;
  std::map<std::string, std::vector<double>> scalars;
  std::map<std::string, std::vector<Vec2>> vectors;
  std::map<std::string, std::vector<std::int64_t>> integers;
  /// Each polyline is a list of point indices (empty: points only, written as vertices).
  std::vector<std::vector<std::int64_t>> lines;
  /// Whole-data-set values (FieldData), e.g. "time".
  std::map<std::string, double> fieldData;
  /// Whole-data-set strings (FieldData string arrays of one value), e.g. "patchNames".
  std::map<std::string, std::string> fieldStrings;
};

/// Writes `data` to `file` atomically (temporary sibling, then rename). Throws IoError.
void writeVtp(const std::filesystem::path& file, const PolyData& data, Format format = Format::Binary);

/// Reads a .vtp with VTK's own reader. Throws IoError if it cannot be read or a field has the
/// wrong length. Float32 files are accepted (converted to double).
PolyData readVtp(const std::filesystem::path& file);

/// A ParaView .pvd collection: (time, relative file) entries, kept sorted by time.
class PvdSeries {
 public:
  explicit PvdSeries(std::filesystem::path file);
  /// Loads an existing series file (missing file = empty series). Throws IoError if unreadable.
  void load();
  /// Adds or replaces the entry at `time` for `relativeFile` (several files may share a time).
  void add(double time, const std::string& relativeFile);
  /// Drops every entry later than `time` (restart) and entries whose file does not exist.
  void truncateAfter(double time);
  void removeTime(double time);
  /// Writes the series atomically.
  void write() const;
  struct Item {
    double time;
    std::string file;
  };
  const std::vector<Item>& items() const { return items_; }
  const std::filesystem::path& file() const { return file_; }

 private:
  std::filesystem::path file_;
  std::vector<Item> items_;
};

}  // namespace mlpgr::io::vtk
