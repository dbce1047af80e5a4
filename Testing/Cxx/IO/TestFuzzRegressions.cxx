// Inputs the fuzzers (Testing/Fuzz, scripts/fuzz.sh) found to crash, hang or exhaust memory in a reader, kept in
// Testing/Cxx/IO/Data/fuzz_* (guard_*: made by hand like a finding, for a format the finding's guard also covers)
// and Testing/CLI/Data/ply_* (from the issue): every one must now fail at once (well under the
// fuzzers' 1 s limit; checked here with a generous bound for loaded machines) with a message naming the file.
#include "cmMeshIO.h"

#include <vtkPolyData.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <string>
#include <vector>

namespace
{

std::vector<std::string> RegressionFiles()
{
  std::vector<std::string> files;
  for (const char* folder : { "/Testing/Cxx/IO/Data", "/Testing/CLI/Data" })
  {
    for (const auto& entry : std::filesystem::directory_iterator(std::string(CM_SOURCE_DIR) + folder))
    {
      const std::string name = entry.path().filename().string();
      if (name.rfind("fuzz_", 0) == 0 || name.rfind("guard_", 0) == 0 || name.rfind("ply_", 0) == 0)
      {
        files.push_back(entry.path().string());
      }
    }
  }
  std::sort(files.begin(), files.end());
  return files;
}

} // namespace

TEST(FuzzRegressions, EveryFoundInputFailsFastWithAMessage)
{
  const std::vector<std::string> files = RegressionFiles();
  ASSERT_GE(files.size(), 4u);
  for (const std::string& path : files)
  {
    SCOPED_TRACE(path);
    const auto start = std::chrono::steady_clock::now();
    std::string error;
    EXPECT_EQ(cm::ReadSurfaceFile(path, error), nullptr);
    EXPECT_NE(error.find(path), std::string::npos) << error;
    EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 5.0);
  }
}

TEST(FuzzRegressions, BinarySTLWhoseHeaderDeclaresMoreTrianglesThanTheFileHolds)
{
  const std::string path = std::string(CM_SOURCE_DIR) + "/Testing/Cxx/IO/Data/fuzz_stl_declares_171M_triangles.stl";
  std::string error;
  EXPECT_EQ(cm::ReadSurfaceFile(path, error), nullptr);
  EXPECT_EQ(error, "cannot read '" + path + "': the binary STL header declares 171455799 triangles, which need " +
      "8572790034 bytes, but the file has 2108 (truncated file, or not an STL file)");
}

TEST(FuzzRegressions, LegacyAndXMLFilesWhoseCountsExceedTheFile)
{
  const std::string data = std::string(CM_SOURCE_DIR) + "/Testing/Cxx/IO/Data/";
  std::string error;
  EXPECT_EQ(cm::ReadSurfaceFile(data + "fuzz_vtk_declares_4e9_points.vtk", error), nullptr);
  EXPECT_EQ(error, "cannot read '" + data + "fuzz_vtk_declares_4e9_points.vtk': line 5: POINTS 4000000000 needs " +
      "more values than the file's 159 bytes can hold (truncated file, or wrong counts)");
  EXPECT_EQ(cm::ReadSurfaceFile(data + "guard_vtp_declares_4e9_points.vtp", error), nullptr);
  EXPECT_EQ(error, "cannot read '" + data + "guard_vtp_declares_4e9_points.vtp': NumberOfPoints=\"4000000000\" is " +
      "more than a file of 469 bytes can hold (truncated file, or wrong counts)");
}
