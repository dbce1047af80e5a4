// vtkStrictPLYReader: ASCII and binary (both byte orders) files with extra properties and elements, and the
// malformed kinds, among them the two that broke vtkPLYReader (Data/ply_*.ply: a segmentation fault, and a
// header declaring 10^9 vertices over no data), each failing at once with a message naming the file.
#include "IOTestUtilities.h"

#include "cmMeshIO.h"
#include "vtkStrictPLYReader.h"

#include <vtkCellArray.h>
#include <vtkErrorCode.h>
#include <vtkIdList.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>

#include <gtest/gtest.h>

#include <chrono>
#include <cstring>

namespace
{

std::vector<vtkIdType> Cell(vtkPolyData* poly, vtkIdType cell)
{
  vtkNew<vtkIdList> ids;
  poly->GetPolys()->GetCellAtId(cell, ids);
  return std::vector<vtkIdType>(ids->begin(), ids->end());
}

const std::string Header = "ply\nformat %s 1.0\ncomment made by hand\nelement vertex 4\nproperty float x\n"
                           "property uchar red\nproperty double y\nproperty float z\nelement face 2\n"
                           "property list uchar int vertex_indices\nproperty int flags\nelement edge 1\n"
                           "property int vertex1\nproperty int vertex2\nend_header\n";

std::string WithFormat(const char* format)
{
  std::string header = Header;
  header.replace(header.find("%s"), 2, format);
  return header;
}

template <typename T>
void Put(std::string& out, T value, bool bigEndian)
{
  char bytes[sizeof(T)];
  std::memcpy(bytes, &value, sizeof(T));
  if (bigEndian)
  {
    std::reverse(bytes, bytes + sizeof(T));
  }
  out.append(bytes, sizeof(T));
}

std::string Binary(bool bigEndian)
{
  std::string out = WithFormat(bigEndian ? "binary_big_endian" : "binary_little_endian");
  const double p[4][3] = { { 0, 0, 0 }, { 1, 0, 0 }, { 1, 1, 0 }, { 0.5, 1.25, -3 } };
  for (const auto& q : p)
  {
    Put<float>(out, static_cast<float>(q[0]), bigEndian);
    Put<uint8_t>(out, 200, bigEndian);
    Put<double>(out, q[1], bigEndian);
    Put<float>(out, static_cast<float>(q[2]), bigEndian);
  }
  Put<uint8_t>(out, 3, bigEndian);
  for (int i : { 0, 1, 2 })
  {
    Put<int32_t>(out, i, bigEndian);
  }
  Put<int32_t>(out, 7, bigEndian);
  Put<uint8_t>(out, 4, bigEndian);
  for (int i : { 0, 2, 3, 1 })
  {
    Put<int32_t>(out, i, bigEndian);
  }
  Put<int32_t>(out, 7, bigEndian);
  Put<int32_t>(out, 0, bigEndian);
  Put<int32_t>(out, 1, bigEndian);
  return out;
}

void ExpectTheFourPoints(vtkPolyData* poly)
{
  ASSERT_EQ(poly->GetNumberOfPoints(), 4);
  EXPECT_EQ(poly->GetPoints()->GetDataType(), VTK_DOUBLE);
  double p[3];
  poly->GetPoint(3, p);
  EXPECT_EQ(p[0], 0.5);
  EXPECT_EQ(p[1], 1.25);
  EXPECT_EQ(p[2], -3.0);
  ASSERT_EQ(poly->GetNumberOfPolys(), 2);
  EXPECT_EQ(Cell(poly, 0), (std::vector<vtkIdType>{ 0, 1, 2 }));
  EXPECT_EQ(Cell(poly, 1), (std::vector<vtkIdType>{ 0, 2, 3, 1 }));
}

} // namespace

TEST(StrictPLYReader, ReadsAsciiAndBinaryOfBothByteOrders)
{
  cmtest::TempDir dir;
  const std::string ascii = WithFormat("ascii") + "0 200 0 0\n1 200 0 0\n1 200 1 0\n0.5 200 1.25 -3\n" +
    "3 0 1 2 7\n4 0 2 3 1 7\r\n0 1\n";
  for (const auto& [name, content] : std::vector<std::pair<std::string, std::string>>{
         { "ascii.ply", ascii }, { "le.ply", Binary(false) }, { "be.ply", Binary(true) } })
  {
    SCOPED_TRACE(name);
    const auto result = cmtest::RunReader<vtkStrictPLYReader>(dir.Write(name, content));
    ASSERT_EQ(result.ErrorCode, vtkErrorCode::NoError) << result.LastError;
    EXPECT_TRUE(result.ErrorEvents.empty());
    ExpectTheFourPoints(result.Poly());
  }
}

TEST(StrictPLYReader, TheFilesThatBrokeVTKsReaderFailAtOnce)
{
  // CM_SOURCE_DIR/Testing/CLI/Data holds them for the cmesh tests too.
  const std::string data = std::string(CM_SOURCE_DIR) + "/Testing/CLI/Data/";
  const auto start = std::chrono::steady_clock::now();
  std::string error;
  EXPECT_EQ(cm::ReadSurfaceFile(data + "ply_one_property_short_body.ply", error), nullptr);
  EXPECT_EQ(error, data + "ply_one_property_short_body.ply line 3: the vertex element has no property y "
                          "(x, y and z are required)");
  EXPECT_EQ(cm::ReadSurfaceFile(data + "ply_billion_vertices_no_data.ply", error), nullptr);
  EXPECT_EQ(error, data + "ply_billion_vertices_no_data.ply: the header declares 1000000000 vertices, 0 faces; "
                          "their values need at least 12000000000 bytes but the file has 0 bytes after the header "
                          "(truncated file, or wrong counts)");
  EXPECT_EQ(cm::ReadSurfaceFile(data + "ply_xyz_short_body.ply", error), nullptr);
  EXPECT_EQ(error, data + "ply_xyz_short_body.ply: the header declares 3 vertices, 0 faces; their values need at "
                          "least 17 bytes but the file has 4 bytes after the header (truncated file, or wrong "
                          "counts)");
  // Failing fast is the point: far below a second even on a loaded machine (not a benchmark, a hang guard).
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 5.0);
}

TEST(StrictPLYReader, RejectsMalformedFilesNamingTheLineOrByte)
{
  cmtest::TempDir dir;
  const std::string tri = "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                          "property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n";
  struct Case
  {
    std::string Content;
    std::string Message; // after the path
  };
  const std::vector<Case> cases = {
    { "", ": the file is empty (expected a 'ply' header)" },
    { "plyx\n", ": not a PLY file (the first line is not 'ply')" },
    { "ply\nformat ascii 2.0\n", " line 2: expected 'format ascii|binary_little_endian|binary_big_endian 1.0'" },
    { "ply\nformat text 1.0\n", " line 2: unknown format 'text' (expected ascii, binary_little_endian or binary_big_endian)" },
    { "ply\nformat ascii 1.0\nelement vertex 3\n", " line 4: unexpected end of file in the header (no 'end_header' line)" },
    { "ply\nformat ascii 1.0\nelement vertex -3\nend_header\n", " line 3: element 'vertex' has count -3 (supported: 0..2147483647)" },
    { "ply\nformat ascii 1.0\nproperty float x\nend_header\n", " line 3: a property before any element" },
    { "ply\nformat ascii 1.0\nelement vertex 1\nproperty quad x\nend_header\n", " line 4: unknown property type 'quad'" },
    { "ply\nformat ascii 1.0\nelement vertex 1\nproperty list float int x\nend_header\n",
      " line 4: the length of list 'x' must have an integer type, not float" },
    { "ply\nformat ascii 1.0\nbogus\nend_header\n", " line 3: unknown header keyword 'bogus'" },
    { "ply\nelement vertex 0\nend_header\n", ": the header has no 'format' line" },
    { "ply\nformat ascii 1.0\nelement face 0\nend_header\n", ": the header declares no vertex element" },
    { tri + "0 0 0\n1 0 0\n0 1 nan\n3 0 1 2\n", " line 12: property z of vertex 2: 'nan' is not finite (NaN or infinity)" },
    { tri + "0 0 0\n1 0 0\n0 1 1e999\n3 0 1 2\n", " line 12: property z of vertex 2: '1e999' is too large (overflows a double)" },
    { tri + "0 0 0\n1 0 0\n0 1 x\n3 0 1 2\n", " line 12: property z of vertex 2: 'x' is not a number" },
    { tri + "0 0 0\n1 0 0\n0 1 0\n3 0 1 3\n", " line 13: face 0: vertex index 3 is out of range 0..2" },
    { tri + "0 0 0\n1 0 0\n0 1 0\n2 0 1   \n", " line 13: face 0 has 2 vertices (a face needs at least 3)" },
    { tri + "0 0 0\n1 0 0\n0 1 0\n300 0 1\n", " line 13: property vertex_indices (list length) of face 0: '300' is not an integer of the declared type" },
    { tri + "0 0 0\n1 0 0\n0 1 0\n200 0 1\n", " line 13: list vertex_indices of face 0 has 200 values, more than the rest of the file can hold" },
    { tri + "0 0 0\n1 0 0\n0 1 0\n3 0 1\n", " line 14: unexpected end of file: expected property vertex_indices of face 0" },
  };
  for (const Case& c : cases)
  {
    SCOPED_TRACE(c.Content);
    const std::string path = dir.Write("bad.ply", c.Content);
    const auto result = cmtest::RunReader<vtkStrictPLYReader>(path);
    EXPECT_NE(result.ErrorCode, vtkErrorCode::NoError);
    EXPECT_EQ(result.LastError, path + c.Message);
    EXPECT_EQ(result.Poly()->GetNumberOfPoints(), 0);
  }

  // Binary: a list longer than the rest of the file, and a NaN coordinate; positions are byte offsets.
  std::string binary = "ply\nformat binary_little_endian 1.0\nelement vertex 1\nproperty float x\n"
                       "property float y\nproperty float z\nelement face 1\nproperty list uint int vertex_indices\n"
                       "end_header\n";
  const size_t body = binary.size();
  std::string nan = binary;
  Put<float>(nan, 0.f, false);
  Put<float>(nan, std::numeric_limits<float>::quiet_NaN(), false);
  Put<float>(nan, 0.f, false);
  Put<uint32_t>(nan, 0, false);
  const std::string nanPath = dir.Write("nan.ply", nan);
  auto result = cmtest::RunReader<vtkStrictPLYReader>(nanPath);
  EXPECT_EQ(result.LastError,
    nanPath + " byte " + std::to_string(body + 8) + ": coordinate y of vertex 0 is not finite (NaN or infinity)");
  Put<float>(binary, 0.f, false);
  Put<float>(binary, 0.f, false);
  Put<float>(binary, 0.f, false);
  Put<uint32_t>(binary, 4000000000u, false);
  const std::string longPath = dir.Write("long.ply", binary);
  result = cmtest::RunReader<vtkStrictPLYReader>(longPath);
  EXPECT_EQ(result.LastError, longPath + " byte " + std::to_string(body + 16) +
      ": list vertex_indices of face 0 has 4000000000 values, more than the rest of the file holds");
}
