// vtkMeshReader: choice of reader and output type by extension, and failures of VTK's own readers (which print
// and still return something) turned into a nonzero error code, a message and an empty output.
#include "IOTestUtilities.h"

#include "cmMeshIO.h"
#include "vtkMeshReader.h"

#include <vtkCellArray.h>
#include <vtkErrorCode.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkTetra.h>
#include <vtkUnstructuredGrid.h>

#include <gtest/gtest.h>

namespace
{

const char* const TetraOFF = "OFF\n4 4 6\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 1 2 3\n3 0 3 2\n";

vtkSmartPointer<vtkPolyData> TwoTriangles()
{
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->InsertNextPoint(0, 0, 0);
  points->InsertNextPoint(1, 0, 0);
  points->InsertNextPoint(1, 1, 0);
  points->InsertNextPoint(0, 1, 0);
  vtkNew<vtkCellArray> polys;
  const vtkIdType a[3] = { 0, 1, 2 }, b[3] = { 0, 2, 3 };
  polys->InsertNextCell(3, a);
  polys->InsertNextCell(3, b);
  auto poly = vtkSmartPointer<vtkPolyData>::New();
  poly->SetPoints(points);
  poly->SetPolys(polys);
  return poly;
}

vtkSmartPointer<vtkUnstructuredGrid> OneTetra()
{
  vtkNew<vtkPoints> points;
  points->InsertNextPoint(0, 0, 0);
  points->InsertNextPoint(1, 0, 0);
  points->InsertNextPoint(0, 1, 0);
  points->InsertNextPoint(0, 0, 1);
  auto grid = vtkSmartPointer<vtkUnstructuredGrid>::New();
  grid->SetPoints(points);
  const vtkIdType ids[4] = { 0, 1, 2, 3 };
  grid->InsertNextCell(VTK_TETRA, 4, ids);
  return grid;
}

const std::string Supported = "(supported: .vtp .vtu .vtk .stl .obj .ply .off .m)";

} // namespace

TEST(MeshReader, ChoosesTheReaderByExtensionCaseInsensitively)
{
  cmtest::TempDir dir;
  for (const char* name : { "tetra.off", "TETRA.OFF", "Tetra.Off" })
  {
    SCOPED_TRACE(name);
    const auto result = cmtest::RunReader<vtkMeshReader>(dir.Write(name, TetraOFF));
    ASSERT_EQ(result.ErrorCode, vtkErrorCode::NoError) << result.LastError;
    ASSERT_NE(result.Poly(), nullptr);
    EXPECT_EQ(result.Poly()->GetNumberOfPoints(), 4);
    EXPECT_EQ(result.Poly()->GetNumberOfPolys(), 4);
  }
  const auto gu = cmtest::RunReader<vtkMeshReader>(
    dir.Write("tri.M", "Vertex 1 0 0 0\nVertex 2 1 0 0\nVertex 3 0 1 0\nFace 1 1 2 3\n"));
  ASSERT_EQ(gu.ErrorCode, vtkErrorCode::NoError) << gu.LastError;
  EXPECT_EQ(gu.Poly()->GetNumberOfPolys(), 1);

  const auto obj = cmtest::RunReader<vtkMeshReader>(
    dir.Write("quad.obj", "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3 4\n"));
  ASSERT_EQ(obj.ErrorCode, vtkErrorCode::NoError) << obj.LastError;
  EXPECT_EQ(obj.Poly()->GetNumberOfPoints(), 4);
  EXPECT_EQ(obj.Poly()->GetNumberOfPolys(), 1);
  EXPECT_EQ(obj.Poly()->GetCell(0)->GetNumberOfPoints(), 4);

  const auto stl = cmtest::RunReader<vtkMeshReader>(dir.Write("tri.stl",
    "solid t\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 1 0\nendloop\nendfacet\n"
    "endsolid t\n"));
  ASSERT_EQ(stl.ErrorCode, vtkErrorCode::NoError) << stl.LastError;
  EXPECT_EQ(stl.Poly()->GetNumberOfPoints(), 3);
  EXPECT_EQ(stl.Poly()->GetNumberOfPolys(), 1);

  const auto ply = cmtest::RunReader<vtkMeshReader>(dir.Write("tri.ply",
    "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
    "element face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n"));
  ASSERT_EQ(ply.ErrorCode, vtkErrorCode::NoError) << ply.LastError;
  EXPECT_EQ(ply.Poly()->GetNumberOfPoints(), 3);
  EXPECT_EQ(ply.Poly()->GetNumberOfPolys(), 1);
}

TEST(MeshReader, OutputTypeFollowsTheFile)
{
  cmtest::TempDir dir;
  std::string error;
  ASSERT_TRUE(cm::WriteMeshFile(OneTetra(), dir.File("tet.vtu"), error)) << error;
  ASSERT_TRUE(cm::WriteMeshFile(OneTetra(), dir.File("tet.vtk"), error)) << error;
  ASSERT_TRUE(cm::WriteMeshFile(TwoTriangles(), dir.File("tris.vtk"), error)) << error;
  ASSERT_TRUE(cm::WriteMeshFile(TwoTriangles(), dir.File("tris.vtp"), error)) << error;

  vtkNew<vtkMeshReader> reader; // one reader across files of different types
  auto vtu = cmtest::RunReader(reader.Get(), dir.File("tet.vtu"));
  ASSERT_EQ(vtu.ErrorCode, vtkErrorCode::NoError) << vtu.LastError;
  ASSERT_TRUE(vtu.Output->IsA("vtkUnstructuredGrid"));
  EXPECT_EQ(vtkUnstructuredGrid::SafeDownCast(vtu.Output)->GetCellType(0), VTK_TETRA);

  auto vtkUG = cmtest::RunReader(reader.Get(), dir.File("tet.vtk"));
  ASSERT_EQ(vtkUG.ErrorCode, vtkErrorCode::NoError) << vtkUG.LastError;
  EXPECT_TRUE(vtkUG.Output->IsA("vtkUnstructuredGrid"));

  auto vtkPD = cmtest::RunReader(reader.Get(), dir.File("tris.vtk"));
  ASSERT_EQ(vtkPD.ErrorCode, vtkErrorCode::NoError) << vtkPD.LastError;
  ASSERT_NE(vtkPD.Poly(), nullptr);
  EXPECT_EQ(vtkPD.Poly()->GetNumberOfPolys(), 2);

  auto vtp = cmtest::RunReader(reader.Get(), dir.File("tris.vtp"));
  ASSERT_EQ(vtp.ErrorCode, vtkErrorCode::NoError) << vtp.LastError;
  ASSERT_NE(vtp.Poly(), nullptr);
  EXPECT_EQ(vtp.Poly()->GetNumberOfPoints(), 4);
  EXPECT_EQ(reader->GetOutput(), reader->GetOutputDataObject(0));
}

TEST(MeshReader, UnknownOrMissingExtensionMissingFileAndNoFileName)
{
  cmtest::TempDir dir;
  const std::string foo = dir.Write("mesh.foo", TetraOFF);
  auto result = cmtest::RunReader<vtkMeshReader>(foo);
  EXPECT_EQ(result.LastError, "cannot read '" + foo + "': unknown extension '.foo' " + Supported);
  EXPECT_EQ(result.ErrorCode, vtkErrorCode::UnrecognizedFileTypeError);
  ASSERT_NE(result.Poly(), nullptr); // an empty polydata, never a null output
  EXPECT_EQ(result.Poly()->GetNumberOfPoints(), 0);
  EXPECT_EQ(result.ErrorEvents.size(), 1u); // reported once

  const std::string bare = dir.Write("mesh", TetraOFF);
  result = cmtest::RunReader<vtkMeshReader>(bare);
  EXPECT_EQ(result.LastError, "cannot read '" + bare + "': the file name has no extension " + Supported);

  const std::string missing = dir.File("missing.vtp");
  result = cmtest::RunReader<vtkMeshReader>(missing);
  EXPECT_EQ(result.LastError, "cannot read '" + missing + "': file not found");
  EXPECT_EQ(result.ErrorCode, vtkErrorCode::FileNotFoundError);

  result = cmtest::RunReader<vtkMeshReader>("");
  EXPECT_EQ(result.LastError, "no file name given (call SetFileName)");
  EXPECT_EQ(result.ErrorCode, vtkErrorCode::NoFileNameError);

  EXPECT_TRUE(vtkMeshReader::IsSupportedFileName("a/b.VTU"));
  EXPECT_FALSE(vtkMeshReader::IsSupportedFileName("a/b.foo"));
  EXPECT_FALSE(vtkMeshReader::IsSupportedFileName(nullptr));
  EXPECT_STREQ(vtkMeshReader::GetSupportedExtensions(), ".vtp .vtu .vtk .stl .obj .ply .off .m");
}

TEST(MeshReader, ForwardsTheLineNumberedMessagesOfTheTextReaders)
{
  cmtest::TempDir dir;
  const std::string off = dir.Write("g.off", "OFF\n3 1 0\n0 0 0\n1 0\n0 1 0\n3 0 1 2\n");
  auto result = cmtest::RunReader<vtkMeshReader>(off);
  EXPECT_EQ(result.LastError, off + " line 4: expected 3 coordinates, found 2");
  EXPECT_EQ(result.ErrorCode, vtkErrorCode::FileFormatError);
  EXPECT_EQ(result.Poly()->GetNumberOfPoints(), 0);
  ASSERT_EQ(result.ErrorEvents.size(), 1u);

  const std::string m = dir.Write("g.m", "Vertex 1 0 0 0\nFace 1 1 1 2\n");
  result = cmtest::RunReader<vtkMeshReader>(m);
  EXPECT_EQ(result.LastError, m + " line 2: face 1 refers to unknown vertex id 2");
}

TEST(MeshReader, DetectsFailuresOfVTKReaders)
{
  cmtest::TempDir dir;
  struct Case
  {
    const char* Name;
    std::string Content;
  };
  const std::vector<Case> cases = {
    { "garbage.vtp", "this is not XML\n" },
    { "garbage.vtu", "<VTKFile type=\"UnstructuredGrid\" version=\"1.0\"><UnstructuredGrid><Piece" },
    { "empty.vtp", "" },
    { "garbage.vtk", "hello world\n" },
    { "empty.vtk", "" },
    { "garbage.stl", "\x01\x02\x03 not an stl" },
    { "empty.stl", "" },
    { "garbage.obj", "this is not an obj file\n" },
    { "empty.obj", "" },
    { "garbage.ply", "not a ply header\n" },
    { "empty.off", "" },
  };
  for (const Case& c : cases)
  {
    SCOPED_TRACE(c.Name);
    const std::string path = dir.Write(c.Name, c.Content);
    const auto result = cmtest::RunReader<vtkMeshReader>(path);
    EXPECT_NE(result.ErrorCode, vtkErrorCode::NoError);
    EXPECT_NE(result.LastError.find(path), std::string::npos) << result.LastError;
    EXPECT_EQ(result.ErrorEvents.size(), 1u);
    ASSERT_NE(result.Output, nullptr);
    if (auto* ds = vtkDataSet::SafeDownCast(result.Output))
    {
      EXPECT_EQ(ds->GetNumberOfPoints(), 0);
    }
  }

  // A polydata file named .vtu: the XML reader refuses it, and so do we.
  std::string error;
  ASSERT_TRUE(cm::WriteMeshFile(TwoTriangles(), dir.File("tris.vtp"), error)) << error;
  std::filesystem::copy_file(dir.File("tris.vtp"), dir.File("tris.vtu"));
  const auto wrongType = cmtest::RunReader<vtkMeshReader>(dir.File("tris.vtu"));
  EXPECT_NE(wrongType.ErrorCode, vtkErrorCode::NoError);
  EXPECT_EQ(wrongType.LastError.rfind("cannot read '" + dir.File("tris.vtu") + "': ", 0), 0u)
    << wrongType.LastError;

  // A legacy file without a mesh: no points.
  const std::string legacy = dir.Write("nothing.vtk", "# vtk DataFile Version 3.0\nempty\nASCII\nDATASET POLYDATA\n"
                                                      "POINTS 0 float\n");
  const auto noPoints = cmtest::RunReader<vtkMeshReader>(legacy);
  EXPECT_NE(noPoints.ErrorCode, vtkErrorCode::NoError);
  EXPECT_NE(noPoints.LastError.find("contains no points"), std::string::npos) << noPoints.LastError;
}

TEST(MeshReader, LegacyFileMessageSaysItIsNotAVTKFile)
{
  cmtest::TempDir dir;
  const std::string path = dir.Write("garbage.vtk", "hello world\n");
  const auto result = cmtest::RunReader<vtkMeshReader>(path);
  EXPECT_EQ(result.LastError.rfind("cannot read '" + path + "': not a VTK legacy data file", 0), 0u)
    << result.LastError;
  EXPECT_EQ(result.ErrorCode, vtkErrorCode::UnrecognizedFileTypeError);
}

TEST(MeshReader, RecoversAfterAFailure)
{
  cmtest::TempDir dir;
  vtkNew<vtkMeshReader> reader;
  auto bad = cmtest::RunReader(reader.Get(), dir.Write("x.foo", "abc"));
  EXPECT_NE(bad.ErrorCode, vtkErrorCode::NoError);
  auto good = cmtest::RunReader(reader.Get(), dir.Write("t.off", TetraOFF));
  EXPECT_EQ(good.ErrorCode, vtkErrorCode::NoError);
  EXPECT_EQ(good.LastError, "");
  EXPECT_EQ(good.Poly()->GetNumberOfPoints(), 4);
  bad = cmtest::RunReader(reader.Get(), dir.Write("t2.off", "OFF\n"));
  EXPECT_NE(bad.ErrorCode, vtkErrorCode::NoError);
  EXPECT_EQ(bad.Poly()->GetNumberOfPoints(), 0); // not the previous tetrahedron
}
