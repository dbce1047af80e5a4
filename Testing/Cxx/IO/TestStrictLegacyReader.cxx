// vtkStrictLegacyReader: polydata and unstructured grids written by VTK's legacy writers (ASCII and binary, the
// 4.2 layout and the 5.1 one) read back with the same points bit for bit, cells and arrays, as VTK's own reader
// reads them; every malformed kind fails with its exact line-numbered message and an empty output, also through
// vtkMeshReader (the kept fuzz finding included).
#include "IOTestUtilities.h"

#include "vtkMeshReader.h"
#include "vtkStrictLegacyReader.h"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkCellType.h>
#include <vtkDoubleArray.h>
#include <vtkErrorCode.h>
#include <vtkFieldData.h>
#include <vtkFloatArray.h>
#include <vtkIdList.h>
#include <vtkIdTypeArray.h>
#include <vtkIntArray.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataReader.h>
#include <vtkPolyDataWriter.h>
#include <vtkStringArray.h>
#include <vtkUnsignedCharArray.h>
#include <vtkUnstructuredGrid.h>
#include <vtkUnstructuredGridReader.h>
#include <vtkUnstructuredGridWriter.h>

#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace
{

template<class Array>
vtkSmartPointer<Array> MakeArray(const char* name, int components, vtkIdType tuples, double scale)
{
  auto array = vtkSmartPointer<Array>::New();
  array->SetName(name);
  array->SetNumberOfComponents(components);
  array->SetNumberOfTuples(tuples);
  for (vtkIdType i = 0; i < tuples * components; ++i)
  {
    array->SetValue(i, static_cast<typename Array::ValueType>(scale * static_cast<double>(i % 7) - 1.0));
  }
  return array;
}

// Points of exactly representable coordinates (ASCII round trips are exact) plus attributes of several kinds.
vtkSmartPointer<vtkPoints> Grid(int n, int type)
{
  auto points = vtkSmartPointer<vtkPoints>::New();
  points->SetDataType(type);
  for (int i = 0; i < n; ++i)
  {
    points->InsertNextPoint(0.25 * (i % 4), 0.5 * (i / 4), -1.5 * (i % 3));
  }
  return points;
}

void AddAttributes(vtkDataSet* data)
{
  const vtkIdType points = data->GetNumberOfPoints(), cells = data->GetNumberOfCells();
  data->GetPointData()->SetScalars(MakeArray<vtkFloatArray>("temperature", 1, points, 0.5));
  auto vectors = MakeArray<vtkDoubleArray>("wind speed", 3, points, 0.125); // a blank in the name
  vectors->SetComponentName(0, "u");                                        // written in a METADATA block
  data->GetPointData()->SetVectors(vectors);
  data->GetPointData()->SetNormals(MakeArray<vtkFloatArray>("normals", 3, points, 0.25));
  data->GetPointData()->SetTCoords(MakeArray<vtkFloatArray>("uv", 2, points, 0.5));
  data->GetPointData()->AddArray(MakeArray<vtkIntArray>("labels", 2, points, 3));
  data->GetPointData()->AddArray(MakeArray<vtkIdTypeArray>("ids", 1, points, 5));
  data->GetCellData()->SetScalars(MakeArray<vtkIntArray>("region", 1, cells, 2));
  data->GetCellData()->AddArray(MakeArray<vtkUnsignedCharArray>("flags", 3, cells, 1));
  auto note = vtkSmartPointer<vtkStringArray>::New();
  note->SetName("note");
  note->InsertNextValue("made by a test");
  note->InsertNextValue("");
  data->GetFieldData()->AddArray(note);
  data->GetFieldData()->AddArray(MakeArray<vtkDoubleArray>("tau", 2, 1, 0.5));
}

vtkSmartPointer<vtkPolyData> MixedPolyData(int pointType)
{
  auto poly = vtkSmartPointer<vtkPolyData>::New();
  poly->SetPoints(Grid(12, pointType));
  vtkNew<vtkCellArray> verts, lines, polys, strips;
  const vtkIdType v[] = { 11 }, l[] = { 0, 5, 9 }, t[] = { 0, 1, 5 }, q[] = { 1, 2, 6, 5 }, s[] = { 4, 8, 5, 9, 6 };
  verts->InsertNextCell(1, v);
  lines->InsertNextCell(3, l);
  polys->InsertNextCell(3, t);
  polys->InsertNextCell(4, q);
  strips->InsertNextCell(5, s);
  poly->SetVerts(verts);
  poly->SetLines(lines);
  poly->SetPolys(polys);
  poly->SetStrips(strips);
  AddAttributes(poly);
  return poly;
}

vtkSmartPointer<vtkUnstructuredGrid> MixedGrid(int pointType)
{
  auto grid = vtkSmartPointer<vtkUnstructuredGrid>::New();
  grid->SetPoints(Grid(12, pointType));
  const vtkIdType hex[] = { 0, 1, 5, 4, 2, 3, 7, 6 }, tet[] = { 8, 9, 10, 11 }, tri[] = { 0, 4, 8 },
                  quad[] = { 1, 5, 9, 10 }, wedge[] = { 0, 1, 2, 4, 5, 6 };
  grid->InsertNextCell(VTK_HEXAHEDRON, 8, hex);
  grid->InsertNextCell(VTK_TETRA, 4, tet);
  grid->InsertNextCell(VTK_TRIANGLE, 3, tri);
  grid->InsertNextCell(VTK_QUAD, 4, quad);
  grid->InsertNextCell(VTK_WEDGE, 6, wedge);
  AddAttributes(grid);
  return grid;
}

std::vector<std::vector<vtkIdType>> CellsOf(vtkDataSet* data)
{
  std::vector<std::vector<vtkIdType>> cells;
  vtkNew<vtkIdList> ids;
  for (vtkIdType c = 0; c < data->GetNumberOfCells(); ++c)
  {
    data->GetCellPoints(c, ids);
    std::vector<vtkIdType> cell(ids->begin(), ids->end());
    cell.insert(cell.begin(), data->GetCellType(c));
    cells.push_back(cell);
  }
  return cells;
}

// `actual` may hold `extra` arrays more (attributes VTK's reader drops, below).
void ExpectSameArrays(vtkFieldData* expected, vtkFieldData* actual, int extra = 0)
{
  ASSERT_EQ(actual->GetNumberOfArrays(), expected->GetNumberOfArrays() + extra);
  for (int a = 0; a < expected->GetNumberOfArrays(); ++a)
  {
    vtkAbstractArray* e = expected->GetAbstractArray(a);
    SCOPED_TRACE(e->GetName());
    vtkAbstractArray* r = actual->GetAbstractArray(e->GetName());
    ASSERT_NE(r, nullptr);
    EXPECT_EQ(r->GetDataType(), e->GetDataType());
    ASSERT_EQ(r->GetNumberOfComponents(), e->GetNumberOfComponents());
    ASSERT_EQ(r->GetNumberOfValues(), e->GetNumberOfValues());
    for (vtkIdType i = 0; i < e->GetNumberOfValues(); ++i)
    {
      EXPECT_EQ(r->GetVariantValue(i).ToString(), e->GetVariantValue(i).ToString()) << i;
    }
  }
}

void ExpectSameDataSet(vtkDataSet* expected, vtkDataSet* actual, int extraPointArrays = 0)
{
  ASSERT_NE(actual, nullptr);
  ASSERT_EQ(actual->GetDataObjectType(), expected->GetDataObjectType());
  auto* e = vtkPointSet::SafeDownCast(expected)->GetPoints()->GetData();
  auto* r = vtkPointSet::SafeDownCast(actual)->GetPoints()->GetData();
  ASSERT_EQ(r->GetDataType(), e->GetDataType());
  ASSERT_EQ(r->GetNumberOfTuples(), e->GetNumberOfTuples());
  EXPECT_EQ(std::memcmp(r->GetVoidPointer(0), e->GetVoidPointer(0),
              static_cast<size_t>(e->GetNumberOfValues() * e->GetDataTypeSize())),
    0);
  EXPECT_EQ(CellsOf(actual), CellsOf(expected));
  ExpectSameArrays(expected->GetPointData(), actual->GetPointData(), extraPointArrays);
  ExpectSameArrays(expected->GetCellData(), actual->GetCellData());
  ExpectSameArrays(expected->GetFieldData(), actual->GetFieldData());
  for (int kind : { vtkDataSetAttributes::SCALARS, vtkDataSetAttributes::VECTORS, vtkDataSetAttributes::NORMALS,
         vtkDataSetAttributes::TCOORDS })
  {
    vtkAbstractArray* attribute = expected->GetPointData()->GetAbstractAttribute(kind);
    if (!attribute)
    {
      continue;
    }
    ASSERT_NE(actual->GetPointData()->GetAbstractAttribute(kind), nullptr) << kind;
    EXPECT_STREQ(actual->GetPointData()->GetAbstractAttribute(kind)->GetName(), attribute->GetName());
  }
}

vtkSmartPointer<vtkDataSet> ReadStrict(const std::string& path)
{
  const auto result = cmtest::RunReader<vtkStrictLegacyReader>(path);
  EXPECT_EQ(result.ErrorCode, vtkErrorCode::NoError) << result.LastError;
  EXPECT_EQ(result.LastError, "");
  return vtkDataSet::SafeDownCast(result.Output);
}

std::string Slurp(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  std::stringstream content;
  content << in.rdbuf();
  return content.str();
}

} // namespace

TEST(StrictLegacyReader, RoundTripsPolyDataOfBothLayoutsInASCIIAndBinary)
{
  cmtest::TempDir dir;
  for (int pointType : { VTK_FLOAT, VTK_DOUBLE })
  {
    const vtkSmartPointer<vtkPolyData> poly = MixedPolyData(pointType);
    for (int fileType : { VTK_ASCII, VTK_BINARY })
    {
      for (int version : { 42, 51 })
      {
        SCOPED_TRACE(std::to_string(pointType) + " " + std::to_string(fileType) + " " + std::to_string(version));
        const std::string path = dir.File("p.vtk");
        vtkNew<vtkPolyDataWriter> writer;
        writer->SetInputData(poly);
        writer->SetFileName(path.c_str());
        writer->SetFileType(fileType);
        if (version == 42)
        {
          writer->SetFileVersion(42);
        }
        ASSERT_EQ(writer->Write(), 1);
        EXPECT_NE(Slurp(path).find(version == 42 ? "POLYGONS 2 9\n" : "OFFSETS "), std::string::npos);
        ExpectSameDataSet(poly, ReadStrict(path));
        // And the same as VTK's reader reads the file.
        vtkNew<vtkPolyDataReader> vtkReader;
        vtkReader->SetFileName(path.c_str());
        vtkReader->Update();
        ExpectSameDataSet(vtkReader->GetOutput(), ReadStrict(path));
      }
    }
  }
}

TEST(StrictLegacyReader, RoundTripsUnstructuredGridsOfBothLayoutsInASCIIAndBinary)
{
  cmtest::TempDir dir;
  const vtkSmartPointer<vtkUnstructuredGrid> grid = MixedGrid(VTK_FLOAT);
  for (int fileType : { VTK_ASCII, VTK_BINARY })
  {
    for (int version : { 42, 51 })
    {
      SCOPED_TRACE(std::to_string(fileType) + " " + std::to_string(version));
      const std::string path = dir.File("g.vtk");
      vtkNew<vtkUnstructuredGridWriter> writer;
      writer->SetInputData(grid);
      writer->SetFileName(path.c_str());
      writer->SetFileType(fileType);
      if (version == 42)
      {
        writer->SetFileVersion(42);
      }
      ASSERT_EQ(writer->Write(), 1);
      ExpectSameDataSet(grid, ReadStrict(path));
      vtkNew<vtkUnstructuredGridReader> vtkReader;
      vtkReader->SetFileName(path.c_str());
      vtkReader->Update();
      ExpectSameDataSet(vtkReader->GetOutput(), ReadStrict(path));
    }
  }
}

TEST(StrictLegacyReader, ReadsThroughMeshReaderAndKeepsTheDataSetType)
{
  cmtest::TempDir dir;
  const std::string path = dir.File("g.vtk");
  vtkNew<vtkUnstructuredGridWriter> writer;
  writer->SetInputData(MixedGrid(VTK_DOUBLE));
  writer->SetFileName(path.c_str());
  writer->SetFileType(VTK_BINARY);
  ASSERT_EQ(writer->Write(), 1);
  const auto result = cmtest::RunReader<vtkMeshReader>(path);
  ASSERT_EQ(result.ErrorCode, vtkErrorCode::NoError) << result.LastError;
  ASSERT_NE(vtkUnstructuredGrid::SafeDownCast(result.Output), nullptr);
  EXPECT_EQ(vtkUnstructuredGrid::SafeDownCast(result.Output)->GetNumberOfCells(), 5);
}

namespace
{

const std::string Header = "# vtk DataFile Version 3.0\nt\nASCII\nDATASET POLYDATA\n";
// Lines 5-10: four points, two triangles.
const std::string Square = Header + "POINTS 4 float\n0 0 0 1 0 0\n1 1 0 0 1 0\nPOLYGONS 2 8\n3 0 1 2\n3 0 2 3\n";

std::string Replace(std::string text, const std::string& from, const std::string& to)
{
  const size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return at == std::string::npos ? text : text.replace(at, from.size(), to);
}

// The message of reading `content` (which must fail, with an empty output and one error event).
std::string Failure(const cmtest::TempDir& dir, const std::string& content, std::string& path)
{
  path = dir.Write("bad.vtk", content);
  const auto result = cmtest::RunReader<vtkStrictLegacyReader>(path);
  EXPECT_NE(result.ErrorCode, vtkErrorCode::NoError);
  EXPECT_EQ(result.ErrorEvents.size(), 1u);
  auto* data = vtkDataSet::SafeDownCast(result.Output);
  EXPECT_TRUE(data == nullptr || data->GetNumberOfPoints() == 0);
  // vtkMeshReader passes the message on unchanged.
  EXPECT_EQ(cmtest::RunReader<vtkMeshReader>(path).LastError, result.LastError);
  return result.LastError;
}

} // namespace

TEST(StrictLegacyReader, ReadsTheHandWrittenSquare)
{
  cmtest::TempDir dir;
  vtkSmartPointer<vtkDataSet> read = ReadStrict(dir.Write("s.vtk", Square));
  auto* square = vtkPolyData::SafeDownCast(read);
  ASSERT_NE(square, nullptr);
  EXPECT_EQ(square->GetNumberOfPoints(), 4);
  EXPECT_EQ(square->GetNumberOfPolys(), 2);
  // Lower-case keywords, CRLF, a 5.x layout with 32-bit offsets.
  const std::string lower = "# vtk DataFile Version 5.1\r\nt\r\nascii\r\ndataset polydata\r\npoints 4 double\r\n"
                            "0 0 0 1 0 0 1 1 0 0 1 0\r\npolygons 3 6\r\noffsets int\r\n0 3 6\r\n"
                            "connectivity int\r\n0 1 2 0 2 3\r\n";
  read = ReadStrict(dir.Write("l.vtk", lower));
  square = vtkPolyData::SafeDownCast(read);
  ASSERT_NE(square, nullptr);
  EXPECT_EQ(square->GetNumberOfPolys(), 2);
}

TEST(StrictLegacyReader, ReadsEveryAttributeKindAsVTKDoes)
{
  cmtest::TempDir dir;
  // Version 2.0 SCALARS without a component count, a LOOKUP_TABLE data block (skipped), COLOR_SCALARS, TENSORS,
  // 3D texture coordinates, global and pedigree ids, a NULL_ARRAY in a FIELD block.
  const std::string text = Replace(Square, "Version 3.0", "Version 2.0") +
    "POINT_DATA 4\nSCALARS s int\nLOOKUP_TABLE mine\n1 2 3 4\nLOOKUP_TABLE mine 2\n0 0 0 1 1 1 1 1\n"
    "COLOR_SCALARS c 3\n0 0.5 1 1 1 1 0 0 0 0.25 0.25 0.25\nTENSORS t double\n" +
    "1 0 0 0 1 0 0 0 1\n2 0 0 0 2 0 0 0 2\n3 0 0 0 3 0 0 0 3\n4 0 0 0 4 0 0 0 4\n"
    "TEXTURE_COORDINATES uvw 3 float\n0 0 0 1 0 0 1 1 0 0 1 0\nGLOBAL_IDS g vtkIdType\n10 11 12 13\n"
    "FIELD more 2\nNULL_ARRAY\nw 2 4 short\n1 2 3 4 5 6 7 8\nCELL_DATA 2\nPEDIGREE_IDS p string\nfirst\nsecond\n";
  const std::string path = dir.Write("a.vtk", text);
  vtkSmartPointer<vtkDataSet> strict = ReadStrict(path);
  vtkNew<vtkPolyDataReader> vtkReader;
  vtkReader->SetFileName(path.c_str());
  vtkReader->Update();
  // VTK's reader reads the COLOR_SCALARS after SCALARS and drops them; ours keeps them as an array.
  ExpectSameDataSet(vtkReader->GetOutput(), strict, 1);
  EXPECT_EQ(vtkReader->GetOutput()->GetPointData()->GetArray("c"), nullptr);
  EXPECT_EQ(strict->GetPointData()->GetNumberOfArrays(), 6);
  EXPECT_STREQ(strict->GetPointData()->GetScalars()->GetName(), "s");
  EXPECT_EQ(strict->GetPointData()->GetTensors()->GetComponent(2, 4), 3.0);
  EXPECT_EQ(strict->GetPointData()->GetArray("c")->GetComponent(0, 1), 127.0); // 0.5 x 255, as VTK rounds it
  EXPECT_EQ(strict->GetPointData()->GetGlobalIds()->GetComponent(3, 0), 13.0);
  EXPECT_EQ(strict->GetCellData()->GetPedigreeIds()->GetVariantValue(1).ToString(), "second");
}

TEST(StrictLegacyReader, MalformedFilesFailWithTheLine)
{
  cmtest::TempDir dir;
  std::string path;
  auto prefix = [&path] { return "cannot read '" + path + "': "; };
  struct Case
  {
    std::string Content;
    std::string Message;
  };
  const std::vector<Case> cases = {
    { Replace(Square, "1 1 0 0 1 0\nPOLYGONS 2 8\n3 0 1 2\n3 0 2 3\n", "1 1"),
      "line 7: the file ends inside POINTS 4: 8 of 12 values read (truncated file)" },
    { Replace(Square, "0 0 0 1 0 0", "0 0 0 1 x 0"), "line 6: coordinate 'x' of point 1 (POINTS) is not a number" },
    { Replace(Square, "0 0 0 1 0 0", "0 0 0 1 0.5.5 0"),
      "line 6: coordinate '0.5.5' of point 1 (POINTS) is not a number" },
    { Replace(Square, "1 1 0 0 1 0", "1 1 0 0 nan 0"),
      "line 7: coordinate 'nan' of point 3 (POINTS) is not finite (NaN or infinity)" },
    { Replace(Square, "1 1 0 0 1 0", "1 1 0 0 -inf 0"),
      "line 7: coordinate '-inf' of point 3 (POINTS) is not finite (NaN or infinity)" },
    { Replace(Square, "1 1 0 0 1 0", "1 1 0 0 1e39 0"),
      "line 7: coordinate '1e39' of point 3 (POINTS) is too large (overflows a float)" },
    { Replace(Replace(Square, "float", "double"), "1 1 0 0 1 0", "1 1 0 0 1e400 0"),
      "line 7: coordinate '1e400' of point 3 (POINTS) is too large (overflows a double)" },
    { Replace(Square, "POINTS 4 float", "POINTS 4000 float"),
      "line 5: POINTS 4000 needs more values than the file's 123 bytes can hold (truncated file, or wrong "
      "counts)" },
    { Replace(Square, "POINTS 4 float", "POINTS 30 float"),
      "line 5: POINTS 30 needs more values than the 53 bytes after this line can hold (truncated file, or wrong "
      "counts)" },
    { Replace(Square, "POINTS 4 float", "POINTS -4 float"),
      "line 5: POINTS count '-4' is not a count (a non-negative integer)" },
    { Replace(Square, "POINTS 4 float", "POINTS 4 float3"), "line 5: 'float3' is not a VTK data type" },
    { Replace(Square, "POINTS 4 float", "POINTS 4 variant"),
      "line 5: 'variant' arrays are not supported by this reader" },
    { Replace(Square, "POINTS 4 float", "POINTSz 4 float"),
      "line 5: 'POINTSz' is not a legacy VTK keyword of this data set (or more values than declared precede it)" },
    { Replace(Square, "3 0 2 3", "3 0 2 9"),
      "line 8: POLYGONS 2 8: cell 1 refers to point id 9, but the file has 4 points" },
    { Replace(Square, "3 0 2 3", "3 0 -2 3"),
      "line 8: POLYGONS 2 8: cell 1 refers to point id -2, but the file has 4 points" },
    { Replace(Square, "3 0 2 3", "5 0 2 3"),
      "line 8: POLYGONS 2 8: cell 1 has 5 points, more than the rest of the list holds (3 values for it)" },
    // Within the list, but the next cell's count would be past it (a fuzz finding: a write past the connectivity).
    { Replace(Square, "3 0 1 2\n3 0 2 3", "7 0 1 2 3 0 2 3"),
      "line 8: POLYGONS 2 8: cell 0 has 7 points, more than the rest of the list holds (6 values for it)" },
    { Replace(Square, "POLYGONS 2 8\n3 0 1 2\n3 0 2 3", "POLYGONS 2 8\n2 0 1 4 0 1 2 3"),
      "line 8: POLYGONS 2 8: cell 0 has 2 points, fewer than the 3 this kind of cell needs" },
    { Replace(Square, "POLYGONS 2 8", "POLYGONS 2 9"),
      "line 10: the file ends inside POLYGONS 2 9: 8 of 9 values read (truncated file)" },
    { Replace(Square, "POLYGONS 2 8", "POLYGONS 1 8"),
      "line 8: POLYGONS 1 8: the 1 cells use 4 of the list's 8 values" },
    { Replace(Square, "3 0 2 3", "3 0 2 3.0"),
      "line 10: value 8 of POLYGONS 2 8 '3.0' is not an integer of its type's range" },
    { Replace(Square, "POLYGONS 2 8", "POLYGONS 2 8 3"),
      "line 8: expected 'POLYGONS n size', found 'POLYGONS 2 8 3'" },
    { Square + "POINT_DATA 5\n", "line 11: POINT_DATA 5 does not match the 4 points of the data set" },
    { Square + "CELL_DATA 2\nSCALARS s float\n1 2\n", "line 13: expected 'LOOKUP_TABLE name' after SCALARS 's'" },
    { Square + "CELL_DATA 2\nSCALARS s float\nLOOKUP_TABLE default\n1\n",
      "line 14: the file ends inside SCALARS 's': 1 of 2 values read (truncated file)" },
    { Square + "POINT_DATA 4\nVECTORS v string\na\nb\nc\nd\n",
      "line 12: VECTORS 'v' of type 'string': this attribute must be numeric" },
    { Square + "CELL_DATA 2\nFIELD f 1\na 1 3 int\n1 2 3\n",
      "line 13: field array 'a' has 3 tuples, the data has 2" },
    { Square + "CELL_DATA 2\nPOLYGONS 1 4\n3 0 1 2\n",
      "line 12: 'POLYGONS' is not a legacy VTK keyword of point or cell data (or more values than declared precede "
      "it)" },
    { Replace(Header, "POLYDATA", "STRUCTURED_POINTS") + "DIMENSIONS 2 2 2\n",
      "line 4: the file holds a STRUCTURED_POINTS data set, not a surface or a mesh: convert it to polydata or an "
      "unstructured grid" },
    { Replace(Header, "POLYDATA", "rectilinear_grid"),
      "line 4: the file holds a RECTILINEAR_GRID data set, not a surface or a mesh: convert it to polydata or an "
      "unstructured grid" },
    { Replace(Header, "POLYDATA", "BLOB"), "line 4: 'BLOB' is not a VTK data set type" },
    { Replace(Header, "ASCII", "TEXT"), "line 3: expected ASCII or BINARY, found 'TEXT'" },
    { Replace(Header, "Version 3.0", "Version x"), "line 1: file version 'x' is not one of 1.0 to 5.1" },
    { "# vtk DataFile Version 3.0\n", "line 1: the file ends after its first line (truncated file)" },
    { "hello\n", "not a VTK legacy data file (its first line is not '# vtk DataFile Version x.y')" },
  };
  for (const Case& c : cases)
  {
    SCOPED_TRACE(c.Content);
    const std::string message = Failure(dir, c.Content, path);
    EXPECT_EQ(message, prefix() + c.Message);
  }
}

TEST(StrictLegacyReader, MalformedGridsAndNewLayoutsFailWithTheLine)
{
  cmtest::TempDir dir;
  std::string path;
  const std::string grid = "# vtk DataFile Version 4.2\nt\nASCII\nDATASET UNSTRUCTURED_GRID\nPOINTS 4 float\n"
                           "0 0 0 1 0 0 0 1 0 0 0 1\nCELLS 1 5\n4 0 1 2 3\nCELL_TYPES 1\n10\n";
  ASSERT_NE(ReadStrict(dir.Write("ok.vtk", grid)), nullptr);
  const std::string modern = "# vtk DataFile Version 5.1\nt\nASCII\nDATASET POLYDATA\nPOINTS 4 float\n"
                             "0 0 0 1 0 0 1 1 0 0 1 0\nPOLYGONS 3 6\nOFFSETS vtktypeint64\n0 3 6\n"
                             "CONNECTIVITY vtktypeint64\n0 1 2 0 2 3\n";
  ASSERT_NE(ReadStrict(dir.Write("ok.vtk", modern)), nullptr);
  struct Case
  {
    std::string Content;
    std::string Message;
  };
  const std::vector<Case> cases = {
    { Replace(grid, "CELL_TYPES 1\n10", "CELL_TYPES 1\n99"),
      "line 9: cell 0 has type 99, which is not a VTK cell type" },
    { Replace(Replace(grid, "CELL_TYPES 1\n10", "CELL_TYPES 1\n8"), "CELLS 1 5\n4 0 1 2 3", "CELLS 1 4\n3 0 1 2"),
      "line 9: cell 0 of type 8 (vtkPixel) has 3 points, it needs 4" },
    { Replace(grid, "CELL_TYPES 1\n10", "CELL_TYPES 1\n12"),
      "line 9: cell 0 of type 12 (vtkHexahedron) has 4 points, it needs 8" },
    { Replace(grid, "CELL_TYPES 1\n10", "CELL_TYPES 1\n42"),
      "line 9: cell 0 is a polyhedron (type 42), whose legacy cell list holds faces: not supported by this "
      "reader" },
    { Replace(grid, "CELL_TYPES 1\n10", "CELL_TYPES 2\n10 10"),
      "line 9: CELL_TYPES 2 does not match the 1 cells of CELLS" },
    { Replace(grid, "CELL_TYPES 1\n10\n", ""), "line 7: CELLS 1 5 without CELL_TYPES" },
    { Replace(grid, "CELLS 1 5", "CELLS 1 5000000000"),
      "line 7: CELLS 1 5000000000 needs more values than the file's 145 bytes can hold (truncated file, or wrong "
      "counts)" },
    { Replace(modern, "0 3 6", "0 4 3"),
      "line 7: POLYGONS 3 6: the offsets must start at 0 and end at 6, they go from 0 to 3" },
    { Replace(modern, "0 3 6", "0 4 3 6"),
      "line 9: expected 'CONNECTIVITY type' for POLYGONS 3 6 (file version 5 layout), found '6'" },
    { Replace(modern, "0 3 6", "0 7 6"),
      "line 7: POLYGONS 3 6: offset 2 (6) is smaller than the one before it (7)" },
    { Replace(modern, "OFFSETS vtktypeint64", "OFFSETS float"),
      "line 8: OFFSETS of POLYGONS 3 6: point ids and offsets must have an integer type" },
    { Replace(modern, "0 1 2 0 2 3", "0 1 2 0 2 4"),
      "line 7: POLYGONS 3 6: cell 1 refers to point id 4, but the file has 4 points" },
    { Replace(modern, "POLYGONS 3 6\nOFFSETS", "POLYGONS 3 6\nOFFSET"),
      "line 8: expected 'OFFSETS type' for POLYGONS 3 6 (file version 5 layout), found 'OFFSET vtktypeint64'" },
  };
  for (const Case& c : cases)
  {
    SCOPED_TRACE(c.Content);
    const std::string message = Failure(dir, c.Content, path);
    EXPECT_EQ(message, "cannot read '" + path + "': " + c.Message);
  }
}

TEST(StrictLegacyReader, TruncatedBinaryFilesFail)
{
  cmtest::TempDir dir;
  const std::string path = dir.File("b.vtk");
  vtkNew<vtkPolyDataWriter> writer;
  writer->SetInputData(MixedPolyData(VTK_FLOAT));
  writer->SetFileName(path.c_str());
  writer->SetFileType(VTK_BINARY);
  ASSERT_EQ(writer->Write(), 1);
  const std::string content = Slurp(path);
  const size_t points = content.find("POINTS 12 float\n") + 16;
  std::string bad;
  const std::string truncated = Failure(dir, content.substr(0, points + 100), bad);
  // Line 10: the writer puts the data set's FIELD block first.
  EXPECT_EQ(truncated,
    "cannot read '" + bad +
      "': line 10: POINTS 12 needs 144 bytes of binary data, but 100 remain after this line "
      "(truncated file, or wrong counts)");
  // A NaN among binary coordinates.
  std::string nan = content;
  const unsigned char quietNaN[4] = { 0x7f, 0xc0, 0, 0 };
  std::memcpy(&nan[points + 16], quietNaN, 4);
  const std::string notFinite = Failure(dir, nan, bad);
  EXPECT_EQ(notFinite,
    "cannot read '" + bad + "': line 10: POINTS 12: coordinate 1 of point 1 is not finite (NaN or infinity)");
}

TEST(StrictLegacyReader, KeptFuzzFindingFailsCleanly)
{
  const std::string path =
    std::string(CM_SOURCE_DIR) + "/Testing/Cxx/IO/Data/fuzz_vtk_bad_point_then_field_keyword.vtk";
  const auto result = cmtest::RunReader<vtkMeshReader>(path);
  EXPECT_EQ(result.LastError,
    "cannot read '" + path + "': line 45: coordinate 'fieldb' of point 38 (POINTS) is not a number");
  EXPECT_EQ(result.ErrorEvents.size(), 1u);
}
