#pragma once
// Helpers of the VTK I/O tests: a fresh scratch folder per test under the test working directory.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

namespace mlpgr::io::vtk::test {

/// An empty folder "vtkTestsScratch/<suite>.<test>" (removed and recreated).
inline std::filesystem::path scratchFolder() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  std::string name = std::string(info->test_suite_name()) + "." + info->name();
  for (char& c : name) {
    if (c == '/') c = '_';
  }
  const auto folder = std::filesystem::absolute("vtkTestsScratch") / name;
  std::filesystem::remove_all(folder);
  std::filesystem::create_directories(folder);
  return folder;
}

}  // namespace mlpgr::io::vtk::test
