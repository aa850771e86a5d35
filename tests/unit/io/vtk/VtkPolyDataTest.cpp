// Unit tests of .vtp writing and reading (VtkPolyData.hpp), checked against VTK's own reader.
#include "io/vtk/VtkPolyData.hpp"

#include <gtest/gtest.h>
#include <vtkCellArray.h>
#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkStringArray.h>
#include <vtkXMLPolyDataReader.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>

#include "VtkTestSupport.hpp"
#include "core/AtomicFile.hpp"
#include "core/Error.hpp"

namespace mlpgr::io::vtk {
namespace {

using test::scratchFolder;

/// Values chosen to expose any loss of precision: non-terminating binary fractions, extremes
/// of the double range, a subnormal and integers beyond 2^53 (not representable as double).
PolyData sampleParticles() {
  PolyData data;
  data.points = {Vec2(1.0 / 3.0, -2.0 / 7.0), Vec2(M_PI, 1e-300), Vec2(-1.7976931348623157e308, 0.1),
                 Vec2(4.9e-324, std::nextafter(1.0, 2.0))};
  data.scalars["pressure"] = {1.0 / 3.0, -std::sqrt(2.0), 6.02214076e23, -1e-310};
  data.scalars["density"] = {1000.0, 999.9999999999999, 1000.0 + 1e-12, 1025.0};
  data.vectors["velocity"] = {Vec2(0.1, -0.2), Vec2(1.0 / 9.0, 2.0 / 9.0), Vec2(0.0, -9.81),
                              Vec2(1e-17, 1e17)};
  data.integers["id"] = {0, -1, (std::int64_t{1} << 53) + 1, std::numeric_limits<std::int64_t>::max()};
  data.fieldData["time"] = 0.1 + 0.2;
  data.fieldData["step"] = 42.0;
  data.fieldStrings["patchNames"] = "walls inlet";
  return data;
}

std::uint64_t bits(double value) { return std::bit_cast<std::uint64_t>(value); }

std::string fileText(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

/// Bitwise equality of everything written: the format promises double precision, so a restart
/// from the file continues bit for bit (exact comparison is the property under test).
void expectIdentical(const PolyData& expected, const PolyData& actual) {
  ASSERT_EQ(expected.points.size(), actual.points.size());
  for (std::size_t i = 0; i < expected.points.size(); ++i) {
    EXPECT_EQ(bits(expected.points[i].x()), bits(actual.points[i].x())) << "point " << i;
    EXPECT_EQ(bits(expected.points[i].y()), bits(actual.points[i].y())) << "point " << i;
  }
  ASSERT_EQ(expected.scalars.size(), actual.scalars.size());
  for (const auto& [name, values] : expected.scalars) {
    ASSERT_EQ(actual.scalars.count(name), 1U) << name;
    for (std::size_t i = 0; i < values.size(); ++i) {
      EXPECT_EQ(bits(values[i]), bits(actual.scalars.at(name)[i])) << name << "[" << i << "]";
    }
  }
  ASSERT_EQ(expected.vectors.size(), actual.vectors.size());
  for (const auto& [name, values] : expected.vectors) {
    ASSERT_EQ(actual.vectors.count(name), 1U) << name;
    for (std::size_t i = 0; i < values.size(); ++i) {
      EXPECT_EQ(bits(values[i].x()), bits(actual.vectors.at(name)[i].x())) << name << "[" << i << "]";
      EXPECT_EQ(bits(values[i].y()), bits(actual.vectors.at(name)[i].y())) << name << "[" << i << "]";
    }
  }
  EXPECT_EQ(expected.integers, actual.integers);
  EXPECT_EQ(expected.lines, actual.lines);
  ASSERT_EQ(expected.fieldData.size(), actual.fieldData.size());
  for (const auto& [name, value] : expected.fieldData) {
    ASSERT_EQ(actual.fieldData.count(name), 1U) << name;
    EXPECT_EQ(bits(value), bits(actual.fieldData.at(name))) << name;
  }
  EXPECT_EQ(expected.fieldStrings, actual.fieldStrings);
}

TEST(VtpFile, BinaryRoundTripIsBitForBit) {
  const auto file = scratchFolder() / "particles.vtp";
  PolyData data = sampleParticles();
  data.scalars["signedZero"] = {-0.0, 0.0, -0.0, 0.0};  // binary keeps the sign (VTK's ascii prints 0)
  writeVtp(file, data);
  const std::string text = fileText(file);
  EXPECT_NE(text.find("format=\"appended\""), std::string::npos);
  EXPECT_NE(text.find("<AppendedData encoding=\"raw\">"), std::string::npos);
  EXPECT_EQ(text.find("compressor="), std::string::npos);  // uncompressed for speed
  expectIdentical(data, readVtp(file));
}

TEST(VtpFile, AsciiRoundTripIsBitForBit) {
  const auto file = scratchFolder() / "particles.vtp";
  PolyData data = sampleParticles();
  // VTK 9.1's reader rejects its own ascii file when a 3-component array's cached L2-norm range is
  // infinite (it writes "inf"): keep |point| below sqrt(DBL_MAX) here; binary takes DBL_MAX.
  data.points[2] = Vec2(-1.7976931348623157e150, 0.1);
  writeVtp(file, data, Format::Ascii);
  const std::string text = fileText(file);
  EXPECT_NE(text.find("format=\"ascii\""), std::string::npos);
  EXPECT_EQ(text.find("AppendedData"), std::string::npos);
  expectIdentical(data, readVtp(file));
}

TEST(VtpFile, BinaryKeepsNonFiniteValues) {
  // A blown-up run must still be inspectable: NaN and infinities survive a binary round trip.
  const auto file = scratchFolder() / "blownUp.vtp";
  PolyData data;
  data.points = {Vec2(0.0, std::numeric_limits<double>::quiet_NaN()), Vec2(1.0, 2.0)};
  data.vectors["velocity"] = {Vec2(std::numeric_limits<double>::infinity(), 0.0), Vec2(1.0, -1.0)};
  data.scalars["pressure"] = {-std::numeric_limits<double>::infinity(), 1.0};
  writeVtp(file, data);
  const PolyData back = readVtp(file);
  ASSERT_EQ(back.points.size(), 2U);
  EXPECT_TRUE(std::isnan(back.points[0].y()));
  EXPECT_EQ(back.vectors.at("velocity")[0].x(), std::numeric_limits<double>::infinity());
  EXPECT_EQ(back.scalars.at("pressure")[0], -std::numeric_limits<double>::infinity());
}

TEST(VtpFile, VtkReaderSeesTheXzPlaneAndTypedArrays) {
  const auto file = scratchFolder() / "particles.vtp";
  const PolyData data = sampleParticles();
  writeVtp(file, data);

  vtkNew<vtkXMLPolyDataReader> reader;
  reader->SetFileName(file.c_str());
  reader->Update();
  vtkPolyData* poly = reader->GetOutput();
  ASSERT_NE(poly, nullptr);
  ASSERT_EQ(poly->GetNumberOfPoints(), 4);
  EXPECT_EQ(poly->GetPoints()->GetDataType(), VTK_DOUBLE);
  for (vtkIdType i = 0; i < 4; ++i) {
    double p[3];
    poly->GetPoint(i, p);
    const auto& expected = data.points[static_cast<std::size_t>(i)];
    EXPECT_EQ(bits(p[0]), bits(expected.x()));
    EXPECT_EQ(p[1], 0.0);  // the 2D plane is y = 0
    EXPECT_EQ(bits(p[2]), bits(expected.y()));
  }
  // Points only: one vertex cell per point so that ParaView draws them.
  EXPECT_EQ(poly->GetNumberOfVerts(), 4);
  EXPECT_EQ(poly->GetNumberOfLines(), 0);

  vtkPointData* pointData = poly->GetPointData();
  vtkDataArray* pressure = pointData->GetArray("pressure");
  ASSERT_NE(pressure, nullptr);
  EXPECT_EQ(pressure->GetDataType(), VTK_DOUBLE);
  EXPECT_EQ(pressure->GetNumberOfComponents(), 1);
  vtkDataArray* velocity = pointData->GetArray("velocity");
  ASSERT_NE(velocity, nullptr);
  EXPECT_EQ(velocity->GetDataType(), VTK_DOUBLE);
  ASSERT_EQ(velocity->GetNumberOfComponents(), 3);
  EXPECT_EQ(velocity->GetComponent(2, 0), 0.0);
  EXPECT_EQ(velocity->GetComponent(2, 1), 0.0);
  EXPECT_EQ(velocity->GetComponent(2, 2), -9.81);
  vtkDataArray* id = pointData->GetArray("id");
  ASSERT_NE(id, nullptr);
  EXPECT_EQ(id->GetDataTypeSize(), 8);
  EXPECT_TRUE(id->GetDataType() == VTK_LONG || id->GetDataType() == VTK_LONG_LONG);  // Int64 in the file
  EXPECT_NE(fileText(file).find("type=\"Int64\" Name=\"id\""), std::string::npos);

  vtkFieldData* fieldData = poly->GetFieldData();
  vtkDataArray* time = fieldData->GetArray("time");
  ASSERT_NE(time, nullptr);
  EXPECT_EQ(time->GetDataType(), VTK_DOUBLE);
  EXPECT_EQ(time->GetNumberOfTuples(), 1);
  auto* names = vtkStringArray::SafeDownCast(fieldData->GetAbstractArray("patchNames"));
  ASSERT_NE(names, nullptr);
  EXPECT_EQ(names->GetValue(0), "walls inlet");
}

TEST(VtpFile, PolylinesRoundTrip) {
  const auto file = scratchFolder() / "structure.vtp";
  PolyData data;
  for (int i = 0; i < 6; ++i) data.points.emplace_back(0.1 * i, 0.5 - 0.05 * i);
  data.lines = {{0, 1, 2, 3}, {3, 4, 5, 0}};
  data.scalars["deflection"] = {0.0, 1e-3, 2e-3, 3e-3, 2e-3, 1e-3};
  writeVtp(file, data, Format::Ascii);
  expectIdentical(data, readVtp(file));

  vtkNew<vtkXMLPolyDataReader> reader;
  reader->SetFileName(file.c_str());
  reader->Update();
  EXPECT_EQ(reader->GetOutput()->GetNumberOfLines(), 2);
  EXPECT_EQ(reader->GetOutput()->GetNumberOfVerts(), 0);
}

TEST(VtpFile, EmptyDataSetRoundTrips) {
  const auto file = scratchFolder() / "empty.vtp";
  PolyData data;
  data.fieldData["time"] = 0.0;
  writeVtp(file, data);
  const PolyData back = readVtp(file);
  EXPECT_TRUE(back.points.empty());
  EXPECT_TRUE(back.lines.empty());
  EXPECT_EQ(back.fieldData.at("time"), 0.0);
}

TEST(VtpFile, FieldOfWrongLengthIsRejectedBeforeWriting) {
  const auto file = scratchFolder() / "bad.vtp";
  PolyData data = sampleParticles();
  data.scalars["pressure"].pop_back();
  try {
    writeVtp(file, data);
    FAIL() << "expected IoError";
  } catch (const IoError& error) {
    EXPECT_NE(std::string(error.what()).find("field 'pressure' has 3 values for 4 points"), std::string::npos)
        << error.what();
  }
  EXPECT_FALSE(std::filesystem::exists(file));
}

TEST(VtpFile, PolylineIndexOutOfRangeIsRejected) {
  const auto file = scratchFolder() / "bad.vtp";
  PolyData data;
  data.points = {Vec2(0, 0), Vec2(1, 0)};
  data.lines = {{0, 2}};
  EXPECT_THROW(writeVtp(file, data), IoError);
  EXPECT_FALSE(std::filesystem::exists(file));
}

TEST(VtpFile, SuccessfulWriteLeavesNoTemporary) {
  const auto folder = scratchFolder();
  writeVtp(folder / "particles.vtp", sampleParticles());
  writeVtp(folder / "particles.vtp", sampleParticles());  // replacing an existing file
  int entries = 0;
  for ([[maybe_unused]] const auto& entry : std::filesystem::directory_iterator(folder)) ++entries;
  EXPECT_EQ(entries, 1);
}

TEST(VtpFile, InterruptedWriteKeepsThePreviousFile) {
  const auto folder = scratchFolder();
  const auto file = folder / "particles.vtp";
  const PolyData previous = sampleParticles();
  writeVtp(file, previous);
  // A directory squatting on the temporary name makes VTK's writer fail half-way through the
  // atomic replacement, as a full disk or a crash would.
  const auto blocker = temporarySibling(file);
  std::filesystem::create_directories(blocker / "occupied");
  PolyData next = previous;
  next.fieldData["time"] = 99.0;
  testing::internal::CaptureStderr();
  EXPECT_THROW(writeVtp(file, next), IoError);
  EXPECT_EQ(testing::internal::GetCapturedStderr(), "");  // VTK's complaint became the exception
  expectIdentical(previous, readVtp(file));
}

TEST(VtpFile, ThrowingWriterKeepsThePreviousFile) {
  const auto file = scratchFolder() / "particles.vtp";
  const PolyData previous = sampleParticles();
  writeVtp(file, previous);
  // Interrupt a replacement after half of a new file has been written to the temporary.
  EXPECT_THROW(replaceFileAtomic(file,
                                 [&](const std::filesystem::path& tmp) {
                                   writeVtp(tmp, PolyData{});
                                   std::filesystem::resize_file(tmp, std::filesystem::file_size(tmp) / 2);
                                   throw IoError("simulated crash");
                                 }),
               IoError);
  expectIdentical(previous, readVtp(file));
  EXPECT_FALSE(std::filesystem::exists(temporarySibling(file)));
}

TEST(VtpFile, MissingFileIsAnIoErrorNamingIt) {
  const auto file = scratchFolder() / "nothing.vtp";
  try {
    readVtp(file);
    FAIL() << "expected IoError";
  } catch (const IoError& error) {
    EXPECT_NE(std::string(error.what()).find(file.string()), std::string::npos) << error.what();
  }
}

TEST(VtpFile, TruncatedFileIsAnIoErrorAndSilent) {
  const auto file = scratchFolder() / "particles.vtp";
  writeVtp(file, sampleParticles());
  const auto fullSize = std::filesystem::file_size(file);
  // Cut inside the XML header, inside the raw appended data, and in the closing tags only.
  for (const auto size : {fullSize / 4, fullSize * 3 / 4, fullSize - 40, fullSize - 2}) {
    writeVtp(file, sampleParticles());
    std::filesystem::resize_file(file, size);
    testing::internal::CaptureStderr();
    try {
      readVtp(file);
      ADD_FAILURE() << "expected IoError for a file cut to " << size << " of " << fullSize << " bytes";
    } catch (const IoError& error) {
      EXPECT_NE(std::string(error.what()).find(file.string()), std::string::npos) << error.what();
    }
    EXPECT_EQ(testing::internal::GetCapturedStderr(), "");  // VTK's own messages are silenced
  }
}

TEST(VtpFile, GarbageFileIsAnIoError) {
  const auto file = scratchFolder() / "garbage.vtp";
  std::ofstream(file) << "<VTKFile type=\"PolyData\"><PolyData><Piece NumberOfPoints=\"3\"";
  testing::internal::CaptureStderr();
  EXPECT_THROW(readVtp(file), IoError);
  EXPECT_EQ(testing::internal::GetCapturedStderr(), "");
  std::ofstream(file, std::ios::trunc) << "not xml at all\n";
  EXPECT_THROW(readVtp(file), IoError);
}

}  // namespace
}  // namespace mlpgr::io::vtk
