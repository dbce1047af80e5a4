// cmMeshIO: ReadMeshFile / ReadSurfaceFile (2D unstructured grids become polydata with the same point ids,
// volume meshes are refused) and WriteMeshFile round trips through .vtp, .vtu and .vtk.
#include "IOTestUtilities.h"

#include "cmMeshIO.h"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkIdList.h>
#include <vtkIntArray.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkUnstructuredGrid.h>

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

namespace
{

std::vector<vtkIdType> CellPoints(vtkDataSet* data, vtkIdType cell)
{
  vtkNew<vtkIdList> ids;
  data->GetCellPoints(cell, ids);
  return std::vector<vtkIdType>(ids->begin(), ids->end());
}

std::string Slurp(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// A triangle and a quad with non-representable coordinates, a point array, a cell array and a field value.
vtkSmartPointer<vtkPolyData> MixedSurface()
{
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->InsertNextPoint(0.1, 0.2, 0.3);
  points->InsertNextPoint(1.0 / 3.0, 0.0, -2.5);
  points->InsertNextPoint(1.0, 1.0, 1e-17);
  points->InsertNextPoint(0.0, 1.0, 3.14159265358979);
  points->InsertNextPoint(-1.0, 0.5, 0.0);
  vtkNew<vtkCellArray> polys;
  const vtkIdType tri[3] = { 0, 1, 2 }, quad[4] = { 0, 2, 3, 4 };
  polys->InsertNextCell(3, tri);
  polys->InsertNextCell(4, quad);
  auto poly = vtkSmartPointer<vtkPolyData>::New();
  poly->SetPoints(points);
  poly->SetPolys(polys);
  vtkNew<vtkDoubleArray> height;
  height->SetName("Height");
  for (vtkIdType i = 0; i < 5; ++i)
  {
    height->InsertNextValue(0.5 * static_cast<double>(i) + 0.125);
  }
  poly->GetPointData()->AddArray(height);
  vtkNew<vtkIntArray> label;
  label->SetName("Label");
  label->InsertNextValue(7);
  label->InsertNextValue(-3);
  poly->GetCellData()->AddArray(label);
  vtkNew<vtkIntArray> genus;
  genus->SetName("Genus");
  genus->InsertNextValue(2);
  poly->GetFieldData()->AddArray(genus);
  return poly;
}

void ExpectSameSurface(vtkDataSet* expected, vtkDataSet* actual)
{
  ASSERT_NE(actual, nullptr);
  ASSERT_EQ(actual->GetNumberOfPoints(), expected->GetNumberOfPoints());
  ASSERT_EQ(actual->GetNumberOfCells(), expected->GetNumberOfCells());
  for (vtkIdType i = 0; i < expected->GetNumberOfPoints(); ++i)
  {
    double a[3], b[3];
    expected->GetPoint(i, a);
    actual->GetPoint(i, b);
    EXPECT_EQ(a[0], b[0]) << "point " << i;
    EXPECT_EQ(a[1], b[1]) << "point " << i;
    EXPECT_EQ(a[2], b[2]) << "point " << i;
  }
  for (vtkIdType c = 0; c < expected->GetNumberOfCells(); ++c)
  {
    EXPECT_EQ(CellPoints(actual, c), CellPoints(expected, c)) << "cell " << c;
  }
  auto* height = actual->GetPointData()->GetArray("Height");
  ASSERT_NE(height, nullptr);
  EXPECT_EQ(height->GetTuple1(4), 2.125);
  auto* label = actual->GetCellData()->GetArray("Label");
  ASSERT_NE(label, nullptr);
  EXPECT_EQ(label->GetTuple1(0), 7);
  EXPECT_EQ(label->GetTuple1(1), -3);
  auto* genus = actual->GetFieldData()->GetArray("Genus");
  ASSERT_NE(genus, nullptr);
  EXPECT_EQ(genus->GetTuple1(0), 2);
}

} // namespace

TEST(MeshIO, SupportedExtensions)
{
  EXPECT_EQ(cm::SupportedReadExtensions(),
    (std::vector<std::string>{ ".vtp", ".vtu", ".vtk", ".stl", ".obj", ".ply", ".off", ".m" }));
  // ParaView's VTK has the Exodus writer, so .exo/.e are there too.
  EXPECT_EQ(cm::SupportedWriteExtensions(),
    (std::vector<std::string>{ ".vtp", ".vtu", ".vtk", ".msh", ".exo", ".e" }));
}

TEST(MeshIO, RoundTripsThroughVTPVTUAndLegacyVTK)
{
  cmtest::TempDir dir;
  const vtkSmartPointer<vtkPolyData> surface = MixedSurface();
  for (const char* name : { "s.vtp", "s.vtu", "s.vtk", "S.VTP" })
  {
    SCOPED_TRACE(name);
    const std::string path = dir.File(name);
    std::string error;
    ASSERT_TRUE(cm::WriteMeshFile(surface, path, error)) << error;
    EXPECT_EQ(error, "");

    vtkSmartPointer<vtkDataObject> data = cm::ReadMeshFile(path, error);
    ASSERT_NE(data, nullptr) << error;
    const bool isVTU = std::string(name) == "s.vtu";
    EXPECT_STREQ(data->GetClassName(), isVTU ? "vtkUnstructuredGrid" : "vtkPolyData");
    ExpectSameSurface(surface, vtkDataSet::SafeDownCast(data));
    if (isVTU)
    {
      auto* grid = vtkUnstructuredGrid::SafeDownCast(data);
      EXPECT_EQ(grid->GetCellType(0), VTK_TRIANGLE);
      EXPECT_EQ(grid->GetCellType(1), VTK_QUAD);
    }

    // ReadSurfaceFile gives polydata with the same ids for all three.
    vtkSmartPointer<vtkPolyData> again = cm::ReadSurfaceFile(path, error);
    ASSERT_NE(again, nullptr) << error;
    EXPECT_EQ(again->GetNumberOfPolys(), 2);
    ExpectSameSurface(surface, again);
  }
  // XML files are binary, appended and raw; the legacy file is binary.
  const std::string vtp = Slurp(dir.File("s.vtp"));
  EXPECT_NE(vtp.find("format=\"appended\""), std::string::npos);
  EXPECT_NE(vtp.find("<AppendedData encoding=\"raw\">"), std::string::npos);
  EXPECT_NE(vtp.find("compressor=\"vtkZLibDataCompressor\""), std::string::npos);
  const std::string legacy = Slurp(dir.File("s.vtk"));
  EXPECT_EQ(legacy.rfind("# vtk DataFile Version", 0), 0u);
  EXPECT_NE(legacy.find("\nBINARY\n"), std::string::npos);
}

TEST(MeshIO, ReadSurfaceFileConvertsTwoDimensionalGridsKeepingPointIds)
{
  cmtest::TempDir dir;
  // A line, a triangle, a pixel and a vertex, in that order, with cell data naming each cell.
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  for (int i = 0; i < 6; ++i)
  {
    points->InsertNextPoint(i, i * i, 0.5 * i);
  }
  vtkNew<vtkUnstructuredGrid> grid;
  grid->SetPoints(points);
  const vtkIdType line[2] = { 5, 4 }, tri[3] = { 0, 1, 2 }, pixel[4] = { 1, 2, 3, 4 }, vertex[1] = { 5 };
  grid->InsertNextCell(VTK_LINE, 2, line);
  grid->InsertNextCell(VTK_TRIANGLE, 3, tri);
  grid->InsertNextCell(VTK_PIXEL, 4, pixel);
  grid->InsertNextCell(VTK_VERTEX, 1, vertex);
  vtkNew<vtkIntArray> which;
  which->SetName("Which");
  for (int v : { 10, 20, 30, 40 })
  {
    which->InsertNextValue(v);
  }
  grid->GetCellData()->AddArray(which);
  std::string error;
  const std::string path = dir.File("mixed.vtu");
  ASSERT_TRUE(cm::WriteMeshFile(grid, path, error)) << error;

  vtkSmartPointer<vtkPolyData> surface = cm::ReadSurfaceFile(path, error);
  ASSERT_NE(surface, nullptr) << error;
  ASSERT_EQ(surface->GetNumberOfPoints(), 6);
  for (vtkIdType i = 0; i < 6; ++i)
  {
    double p[3];
    surface->GetPoint(i, p);
    EXPECT_EQ(p[0], static_cast<double>(i));
    EXPECT_EQ(p[1], static_cast<double>(i * i));
  }
  EXPECT_EQ(surface->GetNumberOfVerts(), 1);
  EXPECT_EQ(surface->GetNumberOfLines(), 1);
  EXPECT_EQ(surface->GetNumberOfPolys(), 2);
  // Polydata order: verts, lines, polys; the cell data follows the cells.
  EXPECT_EQ(CellPoints(surface, 0), (std::vector<vtkIdType>{ 5 }));
  EXPECT_EQ(CellPoints(surface, 1), (std::vector<vtkIdType>{ 5, 4 }));
  EXPECT_EQ(CellPoints(surface, 2), (std::vector<vtkIdType>{ 0, 1, 2 }));
  EXPECT_EQ(CellPoints(surface, 3), (std::vector<vtkIdType>{ 1, 2, 4, 3 })); // pixel as a quad
  auto* whichOut = surface->GetCellData()->GetArray("Which");
  ASSERT_NE(whichOut, nullptr);
  EXPECT_EQ(whichOut->GetTuple1(0), 40);
  EXPECT_EQ(whichOut->GetTuple1(1), 10);
  EXPECT_EQ(whichOut->GetTuple1(2), 20);
  EXPECT_EQ(whichOut->GetTuple1(3), 30);
}

TEST(MeshIO, ReadSurfaceFileRefusesVolumeAndNonlinearMeshes)
{
  cmtest::TempDir dir;
  vtkNew<vtkPoints> points;
  for (int i = 0; i < 6; ++i)
  {
    points->InsertNextPoint(i % 2, (i / 2) % 2, i / 4);
  }
  vtkNew<vtkUnstructuredGrid> volume;
  volume->SetPoints(points);
  const vtkIdType tri[3] = { 0, 1, 2 }, tet[4] = { 0, 1, 2, 4 };
  volume->InsertNextCell(VTK_TRIANGLE, 3, tri);
  volume->InsertNextCell(VTK_TETRA, 4, tet);
  volume->InsertNextCell(VTK_TETRA, 4, tet);
  std::string error;
  for (const char* name : { "volume.vtu", "volume.vtk" })
  {
    const std::string path = dir.File(name);
    ASSERT_TRUE(cm::WriteMeshFile(volume, path, error)) << error;
    EXPECT_EQ(cm::ReadSurfaceFile(path, error), nullptr);
    EXPECT_EQ(error, "'" + path + "' is a volume mesh (2 of 3 cells are 3D, first is cell 1, a vtkTetra), not a "
                     "surface; extract its boundary first (e.g. vtkDataSetSurfaceFilter)");
    // ReadMeshFile itself reads it.
    vtkSmartPointer<vtkDataObject> data = cm::ReadMeshFile(path, error);
    ASSERT_NE(data, nullptr) << error;
    EXPECT_EQ(vtkDataSet::SafeDownCast(data)->GetNumberOfCells(), 3);
  }
  // A volume mesh cannot be written as .vtp.
  EXPECT_FALSE(cm::WriteMeshFile(volume, dir.File("volume.vtp"), error));
  EXPECT_EQ(error, "cannot write '" + dir.File("volume.vtp") +
      "': the data is a volume mesh (2 of 3 cells are 3D, first is cell 1, a vtkTetra), not a surface; extract "
      "its boundary first (e.g. vtkDataSetSurfaceFilter) (write it as .vtu instead)");

  vtkNew<vtkUnstructuredGrid> quadratic;
  quadratic->SetPoints(points);
  const vtkIdType six[6] = { 0, 1, 2, 3, 4, 5 };
  quadratic->InsertNextCell(VTK_QUADRATIC_TRIANGLE, 6, six);
  const std::string path = dir.File("quadratic.vtu");
  ASSERT_TRUE(cm::WriteMeshFile(quadratic, path, error)) << error;
  EXPECT_EQ(cm::ReadSurfaceFile(path, error), nullptr);
  EXPECT_EQ(error, "'" + path + "': cell 0 is a vtkQuadraticTriangle; only linear cells (triangles, quads, "
                   "polygons) are supported as a surface");
}

TEST(MeshIO, ReadErrorsNameTheFile)
{
  cmtest::TempDir dir;
  std::string error;
  const std::string foo = dir.Write("x.foo", "data");
  EXPECT_EQ(cm::ReadMeshFile(foo, error), nullptr);
  EXPECT_EQ(error,
    "cannot read '" + foo + "': unknown extension '.foo' (supported: .vtp .vtu .vtk .stl .obj .ply .off .m)");
  EXPECT_EQ(cm::ReadSurfaceFile(foo, error), nullptr);
  EXPECT_EQ(error,
    "cannot read '" + foo + "': unknown extension '.foo' (supported: .vtp .vtu .vtk .stl .obj .ply .off .m)");

  const std::string missing = dir.File("missing.off");
  EXPECT_EQ(cm::ReadSurfaceFile(missing, error), nullptr);
  EXPECT_EQ(error, "cannot read '" + missing + "': file not found");

  const std::string truncated = dir.Write("t.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1\n");
  EXPECT_EQ(cm::ReadSurfaceFile(truncated, error), nullptr);
  EXPECT_EQ(error, truncated + " line 6: face 0: expected 3 vertex indices, found 2");
}

TEST(MeshIO, WriteErrors)
{
  cmtest::TempDir dir;
  std::string error;
  const vtkSmartPointer<vtkPolyData> surface = MixedSurface();
  EXPECT_FALSE(cm::WriteMeshFile(surface, dir.File("s.foo"), error));
  EXPECT_EQ(error, "cannot write '" + dir.File("s.foo") + "': unknown extension '.foo' (supported: .vtp .vtu .vtk .msh .exo .e)");
  EXPECT_FALSE(cm::WriteMeshFile(surface, dir.File("noext"), error));
  EXPECT_EQ(error, "cannot write '" + dir.File("noext") + "': the file name has no extension (supported: .vtp .vtu .vtk .msh .exo .e)");
  const std::string nowhere = dir.File("no/such/folder/s.vtp");
  EXPECT_FALSE(cm::WriteMeshFile(surface, nowhere, error));
  EXPECT_EQ(error, "cannot write '" + nowhere + "': directory '" + dir.File("no/such/folder") + "' does not exist");
  EXPECT_FALSE(cm::WriteMeshFile(nullptr, dir.File("s.vtp"), error));
  EXPECT_EQ(error, "cannot write '" + dir.File("s.vtp") + "': no data");
  EXPECT_FALSE(std::filesystem::exists(dir.File("s.vtp")));
}
