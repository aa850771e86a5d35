// .vtp writing and reading through VTK's XML PolyData writer and reader (see VtkPolyData.hpp).
#include "io/vtk/VtkPolyData.hpp"

#include <vtkCellArray.h>
#include <vtkCommand.h>
#include <vtkDataArray.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkLogger.h>
#include <vtkNew.h>
#include <vtkOutputWindow.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#include <vtkStringArray.h>
#include <vtkTypeInt64Array.h>
#include <vtkXMLPolyDataReader.h>
#include <vtkXMLPolyDataWriter.h>

#include <algorithm>
#include <cctype>
#include <fstream>
#include <mutex>
#include <string>

#include "core/AtomicFile.hpp"
#include "core/Error.hpp"
#include "core/Log.hpp"

namespace mlpgr::io::vtk {

namespace {

/// VTK's "ERROR: In file.cxx, line 375\nvtkXMLDataParser (0x5578): Error parsing XML ..." as
/// "Error parsing XML ...".
std::string plainVtkMessage(const char* text) {
  std::string line = text != nullptr ? text : "(no message)";
  if (line.starts_with("ERROR: In ") || line.starts_with("Warning: In ")) {
    const std::size_t newline = line.find('\n');
    line = newline == std::string::npos ? line : line.substr(newline + 1);
  }
  if (const std::size_t object = line.find(" (0x"); object != std::string::npos) {
    const std::size_t colon = line.find("): ", object);
    if (colon != std::string::npos && line.find(' ') == object) line = line.substr(colon + 3);
  }
  std::replace(line.begin(), line.end(), '\n', ' ');
  while (!line.empty() && line.back() == ' ') line.pop_back();
  return line;
}

/// Error and warning text raised by VTK while one of our read or write calls runs. The first
/// error names the cause; the ones after it are the pipeline reporting the same failure.
struct VtkMessages {
  std::string errors;
  std::string warnings;
  int errorCount = 0;
  void addError(const char* text) {
    if (errorCount++ == 0) errors = plainVtkMessage(text);
  }
  void addWarning(const char* text) { warnings += (warnings.empty() ? "" : "; ") + plainVtkMessage(text); }
};

thread_local VtkMessages* activeMessages = nullptr;

/// VTK's global output window replaced by one that never prints: during our calls it collects
/// the messages (they become an IoError), otherwise it hands them to mlpgr::Log.
class CapturingOutputWindow final : public vtkOutputWindow {
 public:
  static CapturingOutputWindow* New() {
    auto* window = new CapturingOutputWindow;
    window->InitializeObjectBase();
    return window;
  }
  void DisplayText(const char* text) override { warning(text); }
  void DisplayErrorText(const char* text) override { error(text); }
  void DisplayWarningText(const char* text) override { warning(text); }
  void DisplayGenericWarningText(const char* text) override { warning(text); }
  void DisplayDebugText(const char* text) override {
    Log::verbose(std::string("VTK: ") + (text ? text : ""));
  }

 private:
  static void error(const char* text) {
    if (activeMessages != nullptr) {
      activeMessages->addError(text);
    } else {
      Log::warning(std::string("VTK error: ") + (text ? text : ""));
    }
  }
  static void warning(const char* text) {
    if (activeMessages != nullptr) {
      activeMessages->addWarning(text);
    } else {
      Log::warning(std::string("VTK: ") + (text ? text : ""));
    }
  }
};

void installOutputWindow() {
  static std::once_flag once;
  std::call_once(once, [] {
    // VTK 9 logs errors to stderr through vtkLogger before the output window sees them.
    vtkLogger::SetStderrVerbosity(vtkLogger::VERBOSITY_OFF);
    vtkNew<CapturingOutputWindow> window;
    vtkOutputWindow::SetInstance(window);
  });
}

/// Observer turning the error and warning events of one VTK object into VtkMessages.
class MessageObserver final : public vtkCommand {
 public:
  static MessageObserver* New() {
    auto* observer = new MessageObserver;
    observer->InitializeObjectBase();
    return observer;
  }
  void Execute(vtkObject*, unsigned long event, void* callData) override {
    if (messages == nullptr) return;
    const char* text = static_cast<const char*>(callData);
    if (event == vtkCommand::ErrorEvent) {
      messages->addError(text);
    } else {
      messages->addWarning(text);
    }
  }
  VtkMessages* messages = nullptr;
};

/// While alive, every VTK message of `object` (observer) and of the pipeline objects it drives
/// (output window) is collected in messages() instead of being printed.
class ScopedVtkCapture {
 public:
  explicit ScopedVtkCapture(vtkObject* object) : previous_(activeMessages) {
    installOutputWindow();
    activeMessages = &messages_;
    observer_->messages = &messages_;
    object->AddObserver(vtkCommand::ErrorEvent, observer_);
    object->AddObserver(vtkCommand::WarningEvent, observer_);
  }
  ~ScopedVtkCapture() {
    observer_->messages = nullptr;
    activeMessages = previous_;
  }
  ScopedVtkCapture(const ScopedVtkCapture&) = delete;
  ScopedVtkCapture& operator=(const ScopedVtkCapture&) = delete;
  const VtkMessages& messages() const { return messages_; }

 private:
  VtkMessages* previous_;
  VtkMessages messages_;
  vtkNew<MessageObserver> observer_;
};

std::string quoted(const std::filesystem::path& file) {
  std::string text(1, '\'');  // appended piecewise: GCC 12 -Wrestrict misfires on "'" + string
  text += file.string();
  text += '\'';
  return text;
}

void requireLength(std::size_t length, std::size_t points, const std::string& field,
                   const std::filesystem::path& file) {
  if (length != points) {
    throw IoError("cannot write " + quoted(file) + ": field '" + field + "' has " + std::to_string(length) +
                  " values for " + std::to_string(points) + " points");
  }
}

// ---------------------------------------------------------------- PolyData -> vtkPolyData

vtkSmartPointer<vtkPoints> makePoints(const std::vector<Vec2>& points) {
  auto vtkPointsOut = vtkSmartPointer<vtkPoints>::New();
  vtkPointsOut->SetDataTypeToDouble();
  vtkPointsOut->SetNumberOfPoints(static_cast<vtkIdType>(points.size()));
  for (std::size_t i = 0; i < points.size(); ++i) {
    vtkPointsOut->SetPoint(static_cast<vtkIdType>(i), points[i].x(), 0.0, points[i].y());
  }
  return vtkPointsOut;
}

void addPointFields(const PolyData& data, const std::filesystem::path& file, vtkPointData* pointData) {
  const std::size_t n = data.points.size();
  for (const auto& [name, values] : data.scalars) {
    requireLength(values.size(), n, name, file);
    vtkNew<vtkDoubleArray> array;
    array->SetName(name.c_str());
    array->SetNumberOfComponents(1);
    array->SetNumberOfTuples(static_cast<vtkIdType>(n));
    for (std::size_t i = 0; i < n; ++i) array->SetValue(static_cast<vtkIdType>(i), values[i]);
    pointData->AddArray(array);
  }
  for (const auto& [name, values] : data.vectors) {
    requireLength(values.size(), n, name, file);
    vtkNew<vtkDoubleArray> array;
    array->SetName(name.c_str());
    array->SetNumberOfComponents(3);
    array->SetNumberOfTuples(static_cast<vtkIdType>(n));
    for (std::size_t i = 0; i < n; ++i) {
      const double tuple[3] = {values[i].x(), 0.0, values[i].y()};
      array->SetTypedTuple(static_cast<vtkIdType>(i), tuple);
    }
    pointData->AddArray(array);
  }
  for (const auto& [name, values] : data.integers) {
    requireLength(values.size(), n, name, file);
    vtkNew<vtkTypeInt64Array> array;
    array->SetName(name.c_str());
    array->SetNumberOfComponents(1);
    array->SetNumberOfTuples(static_cast<vtkIdType>(n));
    for (std::size_t i = 0; i < n; ++i) array->SetValue(static_cast<vtkIdType>(i), values[i]);
    pointData->AddArray(array);
  }
}

vtkSmartPointer<vtkCellArray> makeLines(const PolyData& data, const std::filesystem::path& file) {
  auto cells = vtkSmartPointer<vtkCellArray>::New();
  const auto n = static_cast<std::int64_t>(data.points.size());
  for (std::size_t l = 0; l < data.lines.size(); ++l) {
    const auto& line = data.lines[l];
    cells->InsertNextCell(static_cast<vtkIdType>(line.size()));
    for (const std::int64_t index : line) {
      if (index < 0 || index >= n) {
        throw IoError("cannot write " + quoted(file) + ": polyline " + std::to_string(l) +
                      " refers to point " + std::to_string(index) + " of " + std::to_string(n));
      }
      cells->InsertCellPoint(static_cast<vtkIdType>(index));
    }
  }
  return cells;
}

vtkSmartPointer<vtkCellArray> makeVertices(std::size_t count) {
  auto cells = vtkSmartPointer<vtkCellArray>::New();
  cells->AllocateExact(static_cast<vtkIdType>(count), static_cast<vtkIdType>(count));
  for (vtkIdType i = 0; i < static_cast<vtkIdType>(count); ++i) cells->InsertNextCell(1, &i);
  return cells;
}

void addFieldData(const PolyData& data, vtkFieldData* fieldData) {
  for (const auto& [name, value] : data.fieldData) {
    vtkNew<vtkDoubleArray> array;
    array->SetName(name.c_str());
    array->SetNumberOfComponents(1);
    array->InsertNextValue(value);
    fieldData->AddArray(array);
  }
  for (const auto& [name, value] : data.fieldStrings) {
    vtkNew<vtkStringArray> array;
    array->SetName(name.c_str());
    array->InsertNextValue(value);
    fieldData->AddArray(array);
  }
}

vtkSmartPointer<vtkPolyData> toVtk(const PolyData& data, const std::filesystem::path& file) {
  auto poly = vtkSmartPointer<vtkPolyData>::New();
  poly->SetPoints(makePoints(data.points));
  addPointFields(data, file, poly->GetPointData());
  if (data.lines.empty()) {
    poly->SetVerts(makeVertices(data.points.size()));
  } else {
    poly->SetLines(makeLines(data, file));
  }
  addFieldData(data, poly->GetFieldData());
  return poly;
}

void writeWithVtk(vtkPolyData* poly, const std::filesystem::path& tmp, const std::filesystem::path& file,
                  Format format) {
  vtkNew<vtkXMLPolyDataWriter> writer;
  ScopedVtkCapture capture(writer);
  writer->SetFileName(tmp.c_str());
  writer->SetInputData(poly);
  writer->SetCompressorTypeToNone();
  writer->SetHeaderTypeToUInt64();
  writer->SetIdTypeToInt64();
  if (format == Format::Ascii) {
    writer->SetDataModeToAscii();
  } else {
    writer->SetDataModeToAppended();
    writer->EncodeAppendedDataOff();
  }
  if (writer->Write() != 1 || capture.messages().errorCount > 0) {
    throw IoError("cannot write " + quoted(file) + ": " +
                  (capture.messages().errors.empty() ? "VTK writer failed" : capture.messages().errors));
  }
}

// ---------------------------------------------------------------- vtkPolyData -> PolyData

void readPoints(vtkPolyData* poly, PolyData& data) {
  vtkPoints* points = poly->GetPoints();
  const vtkIdType n = points != nullptr ? points->GetNumberOfPoints() : 0;
  data.points.resize(static_cast<std::size_t>(n));
  for (vtkIdType i = 0; i < n; ++i) {
    double p[3];
    points->GetPoint(i, p);
    data.points[static_cast<std::size_t>(i)] = Vec2(p[0], p[2]);
  }
}

bool isIntegerArray(vtkDataArray* array) {
  const int type = array->GetDataType();
  return type != VTK_FLOAT && type != VTK_DOUBLE;
}

void readPointArray(vtkDataArray* array, const std::filesystem::path& file, PolyData& data) {
  const std::string name = array->GetName() != nullptr ? array->GetName() : "";
  const auto n = static_cast<vtkIdType>(data.points.size());
  if (array->GetNumberOfTuples() != n) {
    throw IoError("cannot read " + quoted(file) + ": point field '" + name + "' has " +
                  std::to_string(array->GetNumberOfTuples()) + " values for " + std::to_string(n) +
                  " points");
  }
  const int components = array->GetNumberOfComponents();
  if (components == 1 && isIntegerArray(array)) {
    auto& values = data.integers[name];
    values.resize(static_cast<std::size_t>(n));
    for (vtkIdType i = 0; i < n; ++i) {
      values[static_cast<std::size_t>(i)] = array->GetVariantValue(i).ToTypeInt64();
    }
  } else if (components == 1) {
    auto& values = data.scalars[name];
    values.resize(static_cast<std::size_t>(n));
    for (vtkIdType i = 0; i < n; ++i) values[static_cast<std::size_t>(i)] = array->GetComponent(i, 0);
  } else if (components == 2 || components == 3) {
    const int zComponent = components - 1;  // (x, z) or (x, y, z)
    auto& values = data.vectors[name];
    values.resize(static_cast<std::size_t>(n));
    for (vtkIdType i = 0; i < n; ++i) {
      const double x = array->GetComponent(i, 0);
      values[static_cast<std::size_t>(i)] = Vec2(x, array->GetComponent(i, zComponent));
    }
  } else {
    Log::warning("ignoring point field '" + name + "' with " + std::to_string(components) +
                 " components in " + quoted(file));
  }
}

void readLines(vtkPolyData* poly, const std::filesystem::path& file, PolyData& data) {
  vtkCellArray* lines = poly->GetLines();
  if (lines == nullptr) return;
  const auto n = static_cast<vtkIdType>(data.points.size());
  vtkIdType count = 0;
  const vtkIdType* ids = nullptr;
  for (lines->InitTraversal(); lines->GetNextCell(count, ids) != 0;) {
    std::vector<std::int64_t> line(static_cast<std::size_t>(count));
    for (vtkIdType k = 0; k < count; ++k) {
      if (ids[k] < 0 || ids[k] >= n) {
        throw IoError("cannot read " + quoted(file) + ": a polyline refers to point " +
                      std::to_string(ids[k]) + " of " + std::to_string(n));
      }
      line[static_cast<std::size_t>(k)] = ids[k];
    }
    data.lines.push_back(std::move(line));
  }
}

void readFieldData(vtkFieldData* fieldData, const std::filesystem::path& file, PolyData& data) {
  if (fieldData == nullptr) return;
  for (int a = 0; a < fieldData->GetNumberOfArrays(); ++a) {
    vtkAbstractArray* array = fieldData->GetAbstractArray(a);
    const std::string name = array->GetName() != nullptr ? array->GetName() : "";
    auto* strings = vtkStringArray::SafeDownCast(array);
    if (strings != nullptr && strings->GetNumberOfValues() == 1) {
      data.fieldStrings[name] = strings->GetValue(0);
    } else if (auto* numbers = vtkDataArray::SafeDownCast(array);
               numbers != nullptr && numbers->GetNumberOfValues() == 1) {
      data.fieldData[name] = numbers->GetComponent(0, 0);
    } else {
      Log::warning("ignoring field data '" + name + "' (not a single value) in " + quoted(file));
    }
  }
}

PolyData fromVtk(vtkPolyData* poly, const std::filesystem::path& file) {
  PolyData data;
  readPoints(poly, data);
  vtkPointData* pointData = poly->GetPointData();
  for (int a = 0; pointData != nullptr && a < pointData->GetNumberOfArrays(); ++a) {
    if (vtkDataArray* array = pointData->GetArray(a); array != nullptr) readPointArray(array, file, data);
  }
  readLines(poly, file, data);
  readFieldData(poly->GetFieldData(), file, data);
  return data;
}

/// A file cut short (interrupted copy, full disk) lacks the closing tag. VTK's reader does not
/// notice when the cut falls in the last bytes of the raw appended data, so check it here.
void requireClosingTag(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  in.seekg(0, std::ios::end);
  const std::streamoff size = in.tellg();
  const std::streamoff tailSize = std::min<std::streamoff>(size, 64);
  std::string tail(static_cast<std::size_t>(tailSize), '\0');
  in.seekg(size - tailSize);
  in.read(tail.data(), tailSize);
  while (!tail.empty() && std::isspace(static_cast<unsigned char>(tail.back())) != 0) tail.pop_back();
  if (!in || !tail.ends_with("</VTKFile>")) {
    throw IoError("cannot read " + quoted(file) + ": the file is truncated (no closing </VTKFile>)");
  }
}

}  // namespace

void writeVtp(const std::filesystem::path& file, const PolyData& data, Format format) {
  const vtkSmartPointer<vtkPolyData> poly = toVtk(data, file);
  try {
    replaceFileAtomic(file, [&](const std::filesystem::path& tmp) { writeWithVtk(poly, tmp, file, format); });
  } catch (const std::filesystem::filesystem_error& error) {
    throw IoError("cannot write " + quoted(file) + ": " + error.what());
  }
}

PolyData readVtp(const std::filesystem::path& file) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec)) {
    throw IoError("cannot read " + quoted(file) + ": no such file");
  }
  requireClosingTag(file);
  vtkNew<vtkXMLPolyDataReader> reader;
  ScopedVtkCapture capture(reader);
  if (reader->CanReadFile(file.c_str()) == 0) {
    throw IoError("cannot read " + quoted(file) + ": not a VTK XML PolyData file");
  }
  reader->SetFileName(file.c_str());
  reader->Update();
  vtkPolyData* poly = reader->GetOutput();
  if (capture.messages().errorCount > 0 || poly == nullptr) {
    throw IoError("cannot read " + quoted(file) + ": " +
                  (capture.messages().errors.empty() ? "VTK reader failed" : capture.messages().errors));
  }
  return fromVtk(poly, file);
}

}  // namespace mlpgr::io::vtk
