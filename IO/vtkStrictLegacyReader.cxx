#include "vtkStrictLegacyReader.h"

#include "cmIOSupport.h"
#include "cmLegacyVTKParsing.h"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkCellType.h>
#include <vtkCellTypes.h>
#include <vtkDataArray.h>
#include <vtkDataObjectTypes.h>
#include <vtkDataSetAttributes.h>
#include <vtkDemandDrivenPipeline.h>
#include <vtkErrorCode.h>
#include <vtkFieldData.h>
#include <vtkFloatArray.h>
#include <vtkIdTypeArray.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#include <vtkUnsignedCharArray.h>
#include <vtkUnstructuredGrid.h>

#include <algorithm>
#include <climits>
#include <fstream>
#include <string>
#include <string_view>
#include <vector>

vtkStandardNewMacro(vtkStrictLegacyReader);

namespace
{

using cm::io::ReadError;
using cm::io::legacy::Block;
using cm::io::legacy::Cursor;
using cm::io::legacy::Is;
using Words = std::vector<std::string_view>;

std::string Join(const Words& words)
{
  std::string line;
  for (std::string_view word : words)
  {
    line += (line.empty() ? "" : " ") + std::string(word);
  }
  return cm::io::Quote(line);
}

std::string Upper(std::string_view word)
{
  std::string upper(word.substr(0, 40));
  std::transform(upper.begin(), upper.end(), upper.begin(),
    [](char c) { return c >= 'a' && c <= 'z' ? static_cast<char>(c - 'a' + 'A') : c; });
  return upper;
}

struct Header
{
  int Type = -1;
  int Major = 0;
};

// The four header lines: "# vtk DataFile Version x.y", the title, ASCII|BINARY, "DATASET type".
Header ParseHeader(Cursor& cursor)
{
  const std::string notLegacy = "cannot read '" + cursor.FileName() + "': not a VTK legacy data file";
  std::string_view line;
  if (!cursor.RawLine(line))
  {
    throw ReadError{ vtkErrorCode::UnrecognizedFileTypeError, notLegacy + " (the file is empty)" };
  }
  const std::string_view magic = "# vtk datafile version";
  if (line.size() < magic.size() || !Is(line.substr(0, magic.size()), magic.data()))
  {
    throw ReadError{ vtkErrorCode::UnrecognizedFileTypeError,
      notLegacy + " (its first line is not '# vtk DataFile Version x.y')" };
  }
  Header header;
  std::string_view version = line.substr(magic.size());
  version.remove_prefix(std::min(version.find_first_not_of(" \t"), version.size()));
  version = version.substr(0, version.find_first_of(" \t"));
  long long major = 0, minor = 0;
  const size_t dot = version.find('.');
  if (dot == std::string_view::npos || !cm::io::ParseInteger(version.substr(0, dot), major) ||
    !cm::io::ParseInteger(version.substr(dot + 1), minor) || major < 1 || major > 5 || minor < 0)
  {
    cursor.Fail("file version " + cm::io::Quote(version) + " is not one of 1.0 to 5.1");
  }
  header.Major = static_cast<int>(major);
  if (!cursor.RawLine(line))
  {
    cursor.FailAt(cursor.ContentEnd(), "the file ends after its first line (truncated file)");
  }
  Words words;
  if (!cursor.NextLine(words))
  {
    cursor.FailAt(cursor.ContentEnd(), "the file ends after its title line (truncated file)");
  }
  if (words.size() != 1 || (!Is(words[0], "ascii") && !Is(words[0], "binary")))
  {
    cursor.Fail("expected ASCII or BINARY, found " + Join(words));
  }
  cursor.Binary = Is(words[0], "binary");
  if (!cursor.NextLine(words))
  {
    cursor.FailAt(cursor.ContentEnd(), "the file ends before its DATASET line (truncated file)");
  }
  if (Is(words[0], "field"))
  {
    cursor.Fail("the file holds only field data (a vtkDataObject), not a surface or a mesh",
      vtkErrorCode::UnrecognizedFileTypeError);
  }
  if (words.size() != 2 || !Is(words[0], "dataset"))
  {
    cursor.Fail("expected 'DATASET POLYDATA' or 'DATASET UNSTRUCTURED_GRID', found " + Join(words));
  }
  if (Is(words[1], "polydata"))
  {
    header.Type = VTK_POLY_DATA;
  }
  else if (Is(words[1], "unstructured_grid"))
  {
    header.Type = VTK_UNSTRUCTURED_GRID;
  }
  else if (Is(words[1], "structured_points") || Is(words[1], "structured_grid") || Is(words[1], "rectilinear_grid"))
  {
    cursor.Fail("the file holds a " + Upper(words[1]) +
        " data set, not a surface or a mesh: convert it to polydata or an unstructured grid",
      vtkErrorCode::UnrecognizedFileTypeError);
  }
  else
  {
    cursor.Fail(cm::io::Quote(words[1]) + " is not a VTK data set type", vtkErrorCode::UnrecognizedFileTypeError);
  }
  return header;
}

// A cell list as vtkCellArray stores it, with where it was declared.
struct CellList
{
  vtkSmartPointer<vtkIdTypeArray> Offsets;
  vtkSmartPointer<vtkIdTypeArray> Connectivity;
  size_t Line = 0; // byte position of its keyword line
  std::string Keyword;

  bool Present() const { return this->Offsets != nullptr; }
  vtkIdType Size() const { return this->Present() ? this->Offsets->GetNumberOfValues() - 1 : 0; }
  vtkIdType CellSize(vtkIdType cell) const
  {
    return this->Offsets->GetValue(cell + 1) - this->Offsets->GetValue(cell);
  }
  vtkSmartPointer<vtkCellArray> Make() const
  {
    auto cells = vtkSmartPointer<vtkCellArray>::New();
    cells->SetData(this->Offsets, this->Connectivity);
    return cells;
  }
};

class LegacyParser
{
public:
  LegacyParser(Cursor& cursor, const Header& header)
    : C(cursor)
    , H(header)
  {
  }

  void Parse();
  vtkSmartPointer<vtkDataSet> Make() const;

private:
  bool ParseGeometry(const Words& words);
  void ReadPoints(const Words& words);
  void ReadCells(const Words& words, CellList& list, int minimum);
  void ReadLegacyLayout(CellList& list, long long cells, long long values);
  void ReadOffsetsLayout(CellList& list, long long offsets, long long values);
  void CheckCells(const CellList& list, int minimum) const;
  void ReadCellTypes(const Words& words);
  void CheckCellTypes();
  void ReadField(const Words& words, vtkFieldData* into, long long tuples);
  bool ReadAttribute(const Words& words, vtkDataSetAttributes* into, long long tuples);
  vtkIdType NumberOfCells() const;
  void Expect(const Words& words, size_t count, const char* form) const
  {
    if (words.size() != count)
    {
      this->C.Fail("expected '" + std::string(form) + "', found " + Join(words));
    }
  }
  int ComponentCount(std::string_view token, int maximum) const
  {
    long long n = 0;
    if (!cm::io::ParseInteger(token, n) || n < 1 || n > maximum)
    {
      this->C.Fail("the number of components " + cm::io::Quote(token) + " is not in 1.." + std::to_string(maximum));
    }
    return static_cast<int>(n);
  }
  int DataType(std::string_view name) const
  {
    const int type = cm::io::legacy::TypeFromName(name);
    if (type < 0)
    {
      this->C.Fail(cm::io::Quote(name) +
        (Is(name, "variant") ? " arrays are not supported by this reader" : " is not a VTK data type"));
    }
    return type;
  }

  Cursor& C;
  Header H;
  vtkSmartPointer<vtkPoints> Points;
  CellList Verts, Lines, Polys, Strips, Cells;
  vtkSmartPointer<vtkIdTypeArray> Types;
  size_t TypesLine = 0;
  bool TypesChecked = false; // once, though every POINT_DATA and CELL_DATA line asks
  vtkSmartPointer<vtkFieldData> Field;
  vtkSmartPointer<vtkPointData> PointData = vtkSmartPointer<vtkPointData>::New();
  vtkSmartPointer<vtkCellData> CellData = vtkSmartPointer<vtkCellData>::New();
};

void LegacyParser::Parse()
{
  Words words;
  vtkDataSetAttributes* section = nullptr; // POINT_DATA or CELL_DATA, once one started
  long long sectionTuples = 0;
  while (this->C.NextLine(words))
  {
    const std::string_view keyword = words[0];
    const bool pointData = Is(keyword, "point_data");
    if (pointData || Is(keyword, "cell_data"))
    {
      this->Expect(words, 2, pointData ? "POINT_DATA n" : "CELL_DATA n");
      this->CheckCellTypes();
      sectionTuples = cm::io::legacy::ParseCount(this->C, words[1], Upper(keyword) + " count");
      const long long expected =
        pointData ? (this->Points ? this->Points->GetNumberOfPoints() : 0) : this->NumberOfCells();
      if (sectionTuples != expected)
      {
        this->C.Fail(Upper(keyword) + " " + std::to_string(sectionTuples) + " does not match the " +
          std::to_string(expected) + (pointData ? " points" : " cells") + " of the data set");
      }
      section = pointData ? static_cast<vtkDataSetAttributes*>(this->PointData) : this->CellData;
    }
    else if (section ? !this->ReadAttribute(words, section, sectionTuples) : !this->ParseGeometry(words))
    {
      this->C.Fail(cm::io::Quote(keyword) + " is not a legacy VTK keyword " +
        (section ? "of point or cell data" : "of this data set") + " (or more values than declared precede it)");
    }
  }
  this->CheckCellTypes();
}

bool LegacyParser::ParseGeometry(const Words& words)
{
  const std::string_view keyword = words[0];
  const bool poly = this->H.Type == VTK_POLY_DATA;
  if (Is(keyword, "points"))
  {
    this->ReadPoints(words);
  }
  else if (Is(keyword, "field"))
  {
    if (this->Field)
    {
      this->C.Fail("a second FIELD block at data set level");
    }
    this->Field = vtkSmartPointer<vtkFieldData>::New();
    this->ReadField(words, this->Field, -1);
  }
  else if (poly && Is(keyword, "vertices"))
  {
    this->ReadCells(words, this->Verts, 1);
  }
  else if (poly && Is(keyword, "lines"))
  {
    this->ReadCells(words, this->Lines, 2);
  }
  else if (poly && Is(keyword, "polygons"))
  {
    this->ReadCells(words, this->Polys, 3);
  }
  else if (poly && Is(keyword, "triangle_strips"))
  {
    this->ReadCells(words, this->Strips, 3);
  }
  else if (!poly && Is(keyword, "cells"))
  {
    this->ReadCells(words, this->Cells, 0);
  }
  else if (!poly && Is(keyword, "cell_types"))
  {
    this->ReadCellTypes(words);
  }
  else
  {
    return false;
  }
  return true;
}

void LegacyParser::ReadPoints(const Words& words)
{
  this->Expect(words, 3, "POINTS n type");
  if (this->Points)
  {
    this->C.Fail("a second POINTS block");
  }
  const long long n = cm::io::legacy::ParseCount(this->C, words[1], "POINTS count");
  const int type = this->DataType(words[2]);
  if (type == VTK_BIT || type == VTK_STRING)
  {
    this->C.Fail("POINTS of type " + cm::io::Quote(words[2]) + ": coordinates must be numbers");
  }
  Block block{ "POINTS " + std::string(words[1]), true };
  auto data = cm::io::legacy::ReadArray(this->C, block, type, n, 3, "");
  cm::io::legacy::SkipMetadata(this->C);
  this->Points = vtkSmartPointer<vtkPoints>::New();
  this->Points->SetData(vtkDataArray::SafeDownCast(data));
}

void LegacyParser::ReadCells(const Words& words, CellList& list, int minimum)
{
  const std::string keyword = Upper(words[0]);
  this->Expect(words, 3, (keyword + " n size").c_str());
  if (list.Present())
  {
    this->C.Fail("a second " + keyword + " list");
  }
  if (!this->Points)
  {
    this->C.Fail(keyword + " before POINTS: the point ids cannot be checked");
  }
  const long long n = cm::io::legacy::ParseCount(this->C, words[1], keyword + " count");
  const long long size = cm::io::legacy::ParseCount(this->C, words[2], keyword + " size");
  list.Line = this->C.LastLineStart();
  list.Keyword = keyword + " " + std::string(words[1]) + " " + std::string(words[2]);
  if (this->H.Major >= 5)
  {
    this->ReadOffsetsLayout(list, n, size);
  }
  else
  {
    this->ReadLegacyLayout(list, n, size);
  }
  this->CheckCells(list, minimum);
}

// Before version 5: `cells` cells, each its point count and its point ids, `values` numbers in all.
void LegacyParser::ReadLegacyLayout(CellList& list, long long cells, long long values)
{
  const Block block{ list.Keyword, false };
  if (cells > values)
  {
    this->C.Fail(list.Keyword + ": " + std::to_string(cells) + " cells need at least as many values in the list");
  }
  vtkSmartPointer<vtkIdTypeArray> values_ = cm::io::legacy::ReadIds(this->C, block, VTK_INT, values);
  const vtkIdType* v = values_->GetPointer(0);
  list.Offsets = vtkSmartPointer<vtkIdTypeArray>::New();
  list.Offsets->SetNumberOfValues(cells + 1);
  list.Connectivity = vtkSmartPointer<vtkIdTypeArray>::New();
  list.Connectivity->SetNumberOfValues(values - cells);
  vtkIdType* offsets = list.Offsets->GetPointer(0);
  vtkIdType* connectivity = list.Connectivity->GetPointer(0);
  offsets[0] = 0;
  long long at = 0;
  for (long long cell = 0; cell < cells; ++cell)
  {
    // Every later cell needs its count at least: what this one may use.
    const long long room = values - at - 1 - (cells - cell - 1);
    const long long n = v[at];
    if (n < 0 || n > room)
    {
      this->C.FailAt(list.Line,
        list.Keyword + ": cell " + std::to_string(cell) + " has " + std::to_string(n) +
          " points, more than the rest of the list holds (" + std::to_string(room) + " values for it)");
    }
    std::copy(v + at + 1, v + at + 1 + n, connectivity + offsets[cell]);
    offsets[cell + 1] = offsets[cell] + n;
    at += n + 1;
  }
  if (at != values)
  {
    this->C.FailAt(list.Line,
      list.Keyword + ": the " + std::to_string(cells) + " cells use " + std::to_string(at) + " of the list's " +
        std::to_string(values) + " values");
  }
}

// Version 5: "OFFSETS type" with `offsets` values (one more than the cells), "CONNECTIVITY type" with `values`.
void LegacyParser::ReadOffsetsLayout(CellList& list, long long offsets, long long values)
{
  Words words;
  const char* names[2] = { "offsets", "connectivity" };
  vtkSmartPointer<vtkIdTypeArray> arrays[2];
  for (int k = 0; k < 2; ++k)
  {
    if (!this->C.NextLine(words))
    {
      this->C.FailAt(this->C.ContentEnd(),
        "the file ends before the " + Upper(names[k]) + " of " + list.Keyword + " (truncated file)");
    }
    if (words.size() != 2 || !Is(words[0], names[k]))
    {
      this->C.Fail("expected '" + Upper(names[k]) + " type' for " + list.Keyword +
        " (file version 5 layout), found " + Join(words));
    }
    const Block block{ Upper(names[k]) + " of " + list.Keyword, false };
    arrays[k] = cm::io::legacy::ReadIds(this->C, block, this->DataType(words[1]), k == 0 ? offsets : values);
    cm::io::legacy::SkipMetadata(this->C);
  }
  list.Offsets = arrays[0];
  list.Connectivity = arrays[1];
  if (offsets == 0)
  {
    if (values != 0)
    {
      this->C.FailAt(list.Line, list.Keyword + ": no offsets for " + std::to_string(values) + " point ids");
    }
    list.Offsets->InsertNextValue(0);
    return;
  }
  const vtkIdType* o = list.Offsets->GetPointer(0);
  if (o[0] != 0 || o[offsets - 1] != values)
  {
    this->C.FailAt(list.Line,
      list.Keyword + ": the offsets must start at 0 and end at " + std::to_string(values) + ", they go from " +
        std::to_string(o[0]) + " to " + std::to_string(o[offsets - 1]));
  }
  for (long long i = 1; i < offsets; ++i)
  {
    if (o[i] < o[i - 1])
    {
      this->C.FailAt(list.Line,
        list.Keyword + ": offset " + std::to_string(i) + " (" + std::to_string(o[i]) +
          ") is smaller than the one before it (" + std::to_string(o[i - 1]) + ")");
    }
  }
}

void LegacyParser::CheckCells(const CellList& list, int minimum) const
{
  const vtkIdType points = this->Points->GetNumberOfPoints();
  const vtkIdType* ids = list.Connectivity->GetPointer(0);
  const vtkIdType count = list.Connectivity->GetNumberOfValues();
  for (vtkIdType i = 0; i < count; ++i)
  {
    if (ids[i] < 0 || ids[i] >= points)
    {
      const vtkIdType* o = list.Offsets->GetPointer(0);
      const vtkIdType cell = std::upper_bound(o, o + list.Offsets->GetNumberOfValues(), i) - o - 1;
      this->C.FailAt(list.Line,
        list.Keyword + ": cell " + std::to_string(cell) + " refers to point id " + std::to_string(ids[i]) +
          ", but the file has " + std::to_string(points) + " points");
    }
  }
  for (vtkIdType cell = 0; minimum > 0 && cell < list.Size(); ++cell)
  {
    if (list.CellSize(cell) < minimum)
    {
      this->C.FailAt(list.Line,
        list.Keyword + ": cell " + std::to_string(cell) + " has " + std::to_string(list.CellSize(cell)) +
          " points, fewer than the " + std::to_string(minimum) + " this kind of cell needs");
    }
  }
}

void LegacyParser::ReadCellTypes(const Words& words)
{
  this->Expect(words, 2, "CELL_TYPES n");
  if (this->Types)
  {
    this->C.Fail("a second CELL_TYPES list");
  }
  const long long n = cm::io::legacy::ParseCount(this->C, words[1], "CELL_TYPES count");
  this->TypesLine = this->C.LastLineStart();
  this->Types = cm::io::legacy::ReadIds(this->C, Block{ "CELL_TYPES " + std::string(words[1]), false }, VTK_INT, n);
}

// The cell types against the cells (once both are read, or when the data starts or the file ends).
void LegacyParser::CheckCellTypes()
{
  if (this->TypesChecked)
  {
    return;
  }
  this->TypesChecked = true;
  if (this->H.Type != VTK_UNSTRUCTURED_GRID || this->Types == nullptr || !this->Cells.Present())
  {
    if (this->Types == nullptr && this->Cells.Present())
    {
      this->C.FailAt(this->Cells.Line, this->Cells.Keyword + " without CELL_TYPES");
    }
    if (this->Types != nullptr && !this->Cells.Present())
    {
      this->C.FailAt(this->TypesLine, "CELL_TYPES without CELLS");
    }
    return;
  }
  const vtkIdType n = this->Types->GetNumberOfValues();
  if (n != this->Cells.Size())
  {
    this->C.FailAt(this->TypesLine,
      "CELL_TYPES " + std::to_string(n) + " does not match the " + std::to_string(this->Cells.Size()) +
        " cells of CELLS");
  }
  for (vtkIdType cell = 0; cell < n; ++cell)
  {
    const vtkIdType type = this->Types->GetValue(cell);
    if (type == VTK_POLYHEDRON)
    {
      this->C.FailAt(this->TypesLine,
        "cell " + std::to_string(cell) +
          " is a polyhedron (type 42), whose legacy cell list holds faces: not supported by this reader");
    }
    const auto [minimum, maximum] = cm::io::legacy::CellArity(type);
    if (minimum < 0)
    {
      this->C.FailAt(this->TypesLine,
        "cell " + std::to_string(cell) + " has type " + std::to_string(type) + ", which is not a VTK cell type");
    }
    const vtkIdType size = this->Cells.CellSize(cell);
    if (size < minimum || size > maximum)
    {
      const char* name = vtkCellTypes::GetClassNameFromTypeId(static_cast<int>(type));
      this->C.FailAt(this->TypesLine,
        "cell " + std::to_string(cell) + " of type " + std::to_string(type) + " (" + (name ? name : "?") +
          ") has " + std::to_string(size) + " points, it needs " +
          (minimum == maximum ? std::to_string(minimum) : "at least " + std::to_string(minimum)));
    }
  }
}

vtkIdType LegacyParser::NumberOfCells() const
{
  return this->Verts.Size() + this->Lines.Size() + this->Polys.Size() + this->Strips.Size() + this->Cells.Size();
}

void LegacyParser::ReadField(const Words& words, vtkFieldData* into, long long tuples)
{
  this->Expect(words, 3, "FIELD name n");
  const long long arrays = cm::io::legacy::ParseCount(this->C, words[2], "FIELD array count");
  // Every array takes a line at least.
  cm::io::legacy::CheckFits(
    this->C, Block{ "FIELD " + std::string(words[1]) + " " + std::string(words[2]) }, arrays, 1, VTK_CHAR);
  Words array;
  for (long long i = 0; i < arrays; ++i)
  {
    if (!this->C.NextLine(array))
    {
      this->C.FailAt(this->C.ContentEnd(),
        "the file ends after " + std::to_string(i) + " of the " + std::to_string(arrays) + " arrays of FIELD " +
          std::string(words[1]) + " (truncated file)");
    }
    if (array.size() == 1 && Is(array[0], "null_array"))
    {
      continue;
    }
    this->Expect(array, 4, "name components tuples type");
    const int components = this->ComponentCount(array[1], INT_MAX);
    const long long n = cm::io::legacy::ParseCount(this->C, array[2], "tuple count");
    if (tuples >= 0 && n != tuples)
    {
      this->C.Fail("field array " + cm::io::Quote(array[0]) + " has " + std::to_string(n) +
        " tuples, the data has " + std::to_string(tuples));
    }
    const Block block{ "field array " + cm::io::Quote(array[0]), false };
    into->AddArray(cm::io::legacy::ReadArray(
      this->C, block, this->DataType(array[3]), n, components, cm::io::legacy::DecodeName(array[0])));
    cm::io::legacy::SkipMetadata(this->C);
  }
}

// Makes `array` the attribute `kind` of `into` unless it has one already (then it is just added), as VTK does.
void Attach(vtkDataSetAttributes* into, vtkAbstractArray* array, int kind)
{
  if (kind < 0 || into->GetAbstractAttribute(kind) || into->SetAttribute(array, kind) < 0)
  {
    into->AddArray(array);
  }
}

bool LegacyParser::ReadAttribute(const Words& words, vtkDataSetAttributes* into, long long tuples)
{
  const std::string_view keyword = words[0];
  const std::string name = words.size() > 1 ? cm::io::legacy::DecodeName(words[1]) : std::string();
  const Block block{ Upper(keyword) + " " + cm::io::Quote(name), false };
  // Strings only as pedigree ids (and in FIELD arrays): VTK's other attributes are numeric.
  auto numeric = [&](std::string_view typeName) {
    const int type = this->DataType(typeName);
    if (type == VTK_STRING && !Is(keyword, "pedigree_ids"))
    {
      this->C.Fail(block.Keyword + " of type " + cm::io::Quote(typeName) + ": this attribute must be numeric");
    }
    return type;
  };
  if (Is(keyword, "field"))
  {
    this->ReadField(words, into, tuples);
    return true;
  }
  if (Is(keyword, "scalars"))
  {
    if (words.size() != 4)
    {
      this->Expect(words, 3, "SCALARS name type [components]");
    }
    const int type = numeric(words[2]);
    const int components = words.size() == 4 ? this->ComponentCount(words[3], 4) : 1;
    Words table;
    if (!this->C.NextLine(table) || table.size() != 2 || !Is(table[0], "lookup_table"))
    {
      this->C.Fail("expected 'LOOKUP_TABLE name' after SCALARS " + cm::io::Quote(name));
    }
    Attach(into, cm::io::legacy::ReadArray(this->C, block, type, tuples, components, name),
      vtkDataSetAttributes::SCALARS);
  }
  else if (Is(keyword, "color_scalars"))
  {
    this->Expect(words, 3, "COLOR_SCALARS name components");
    const int components = this->ComponentCount(words[2], 4);
    // Bytes in binary files, numbers in [0, 1] in ASCII ones: unsigned chars either way, as VTK stores them.
    auto colors = cm::io::legacy::ReadArray(
      this->C, block, this->C.Binary ? VTK_UNSIGNED_CHAR : VTK_FLOAT, tuples, components, name);
    if (auto* floats = vtkFloatArray::SafeDownCast(colors))
    {
      auto bytes = vtkSmartPointer<vtkUnsignedCharArray>::New();
      bytes->SetName(name.c_str());
      bytes->SetNumberOfComponents(components);
      bytes->SetNumberOfValues(floats->GetNumberOfValues());
      for (vtkIdType i = 0; i < floats->GetNumberOfValues(); ++i)
      {
        bytes->SetValue(i, static_cast<unsigned char>(std::clamp(floats->GetValue(i), 0.0f, 1.0f) * 255.0f));
      }
      colors = bytes;
    }
    Attach(into, colors, vtkDataSetAttributes::SCALARS);
  }
  else if (Is(keyword, "lookup_table"))
  {
    this->Expect(words, 3, "LOOKUP_TABLE name size");
    const long long size = cm::io::legacy::ParseCount(this->C, words[2], "LOOKUP_TABLE size");
    // Colours for the scalars: not part of the mesh, read for the checks and dropped.
    cm::io::legacy::ReadArray(this->C, block, this->C.Binary ? VTK_UNSIGNED_CHAR : VTK_FLOAT, size, 4, name);
  }
  else
  {
    // "KEYWORD name type" with a fixed number of components, or TEXTURE_COORDINATES with its dimension.
    static const struct
    {
      const char* Keyword;
      int Components;
      int Kind;
    } kinds[] = { { "vectors", 3, vtkDataSetAttributes::VECTORS }, { "normals", 3, vtkDataSetAttributes::NORMALS },
      { "tensors", 9, vtkDataSetAttributes::TENSORS }, { "tensors6", 6, vtkDataSetAttributes::TENSORS },
      { "global_ids", 1, vtkDataSetAttributes::GLOBALIDS },
      { "pedigree_ids", 1, vtkDataSetAttributes::PEDIGREEIDS }, { "edge_flags", 1, vtkDataSetAttributes::EDGEFLAG },
      { "texture_coordinates", 0, vtkDataSetAttributes::TCOORDS } };
    for (const auto& kind : kinds)
    {
      if (Is(keyword, kind.Keyword))
      {
        int components = kind.Components;
        if (components == 0)
        {
          this->Expect(words, 4, "TEXTURE_COORDINATES name dimension type");
          components = this->ComponentCount(words[2], 3);
        }
        else
        {
          this->Expect(words, 3, (Upper(keyword) + " name type").c_str());
        }
        Attach(into,
          cm::io::legacy::ReadArray(this->C, block, numeric(words.back()), tuples, components, name),
          kind.Kind);
        cm::io::legacy::SkipMetadata(this->C);
        return true;
      }
    }
    return false;
  }
  cm::io::legacy::SkipMetadata(this->C);
  return true;
}

vtkSmartPointer<vtkDataSet> LegacyParser::Make() const
{
  vtkSmartPointer<vtkDataSet> output;
  vtkSmartPointer<vtkPoints> points = this->Points ? this->Points : vtkSmartPointer<vtkPoints>::New();
  if (this->H.Type == VTK_POLY_DATA)
  {
    auto poly = vtkSmartPointer<vtkPolyData>::New();
    poly->SetPoints(points);
    const std::pair<const CellList*, void (vtkPolyData::*)(vtkCellArray*)> lists[] = {
      { &this->Verts, &vtkPolyData::SetVerts }, { &this->Lines, &vtkPolyData::SetLines },
      { &this->Polys, &vtkPolyData::SetPolys }, { &this->Strips, &vtkPolyData::SetStrips }
    };
    for (const auto& [list, set] : lists)
    {
      if (list->Present())
      {
        (poly->*set)(list->Make());
      }
    }
    output = poly;
  }
  else
  {
    auto grid = vtkSmartPointer<vtkUnstructuredGrid>::New();
    grid->SetPoints(points);
    if (this->Cells.Present())
    {
      auto types = vtkSmartPointer<vtkUnsignedCharArray>::New();
      types->SetNumberOfValues(this->Types->GetNumberOfValues());
      for (vtkIdType i = 0; i < this->Types->GetNumberOfValues(); ++i)
      {
        types->SetValue(i, static_cast<unsigned char>(this->Types->GetValue(i)));
      }
      grid->SetCells(types, this->Cells.Make());
    }
    output = grid;
  }
  output->GetPointData()->ShallowCopy(this->PointData);
  output->GetCellData()->ShallowCopy(this->CellData);
  if (this->Field)
  {
    output->SetFieldData(this->Field);
  }
  return output;
}

} // namespace

vtkStrictLegacyReader::vtkStrictLegacyReader()
{
  this->SetNumberOfInputPorts(0);
  this->SetNumberOfOutputPorts(1);
}

vtkStrictLegacyReader::~vtkStrictLegacyReader()
{
  this->SetFileName(nullptr);
}

vtkDataSet* vtkStrictLegacyReader::GetOutput()
{
  return vtkDataSet::SafeDownCast(this->GetOutputDataObject(0));
}

int vtkStrictLegacyReader::ReadDataSetType(const std::string& fileName, std::string& error, unsigned long& code)
{
  try
  {
    // The header is four short lines: a prefix of the file is enough.
    std::ifstream stream = cm::io::OpenForReading(fileName.c_str());
    std::string head(65536, '\0');
    stream.read(&head[0], static_cast<std::streamsize>(head.size()));
    head.resize(static_cast<size_t>(stream.gcount()));
    Cursor cursor(fileName, head);
    return ParseHeader(cursor).Type;
  }
  catch (const ReadError& failure)
  {
    error = failure.Message;
    code = failure.Code;
    return -1;
  }
}

int vtkStrictLegacyReader::FillOutputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkDataObject::DATA_TYPE_NAME(), "vtkDataSet");
  return 1;
}

vtkTypeBool vtkStrictLegacyReader::ProcessRequest(
  vtkInformation* request, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  if (request->Has(vtkDemandDrivenPipeline::REQUEST_DATA_OBJECT()))
  {
    return this->RequestDataObject(request, inputVector, outputVector);
  }
  if (request->Has(vtkDemandDrivenPipeline::REQUEST_DATA()))
  {
    return this->RequestData(request, inputVector, outputVector);
  }
  return this->Superclass::ProcessRequest(request, inputVector, outputVector);
}

int vtkStrictLegacyReader::RequestDataObject(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  // An unreadable header gives a polydata output here; RequestData reports the failure.
  std::string error;
  unsigned long code = 0;
  int type = this->FileName ? ReadDataSetType(this->FileName, error, code) : -1;
  type = type < 0 ? VTK_POLY_DATA : type;
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  vtkDataObject* current = outInfo->Get(vtkDataObject::DATA_OBJECT());
  if (!current || current->GetDataObjectType() != type)
  {
    outInfo->Set(vtkDataObject::DATA_OBJECT(), vtk::TakeSmartPointer(vtkDataObjectTypes::NewDataObject(type)));
  }
  return 1;
}

int vtkStrictLegacyReader::RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkDataObject* output = vtkDataObject::GetData(outputVector, 0);
  this->LastError.clear();
  this->SetErrorCode(vtkErrorCode::NoError);
  const std::string fileName = this->FileName ? this->FileName : "";
  const auto failure = cm::io::ReadCatchingErrors(output, fileName, [&] {
    if (fileName.empty())
    {
      throw ReadError{ vtkErrorCode::NoFileNameError, "no file name given (call SetFileName)" };
    }
    const cm::io::legacy::FileBytes file = cm::io::legacy::ReadFileBytes(fileName);
    Cursor cursor(fileName, file.View());
    const Header header = ParseHeader(cursor);
    if (header.Type != output->GetDataObjectType())
    {
      throw ReadError{ vtkErrorCode::FileFormatError,
        "cannot read '" + fileName + "': the file holds a " +
          vtkDataObjectTypes::GetClassNameFromTypeId(header.Type) + ", expected a " + output->GetClassName() +
          " (did the file change while it was read?)" };
    }
    LegacyParser parser(cursor, header);
    parser.Parse();
    output->ShallowCopy(parser.Make());
  });
  if (failure)
  {
    this->LastError = failure->Message;
    this->SetErrorCode(failure->Code);
    vtkErrorMacro(<< this->LastError);
    return 0;
  }
  return 1;
}

void vtkStrictLegacyReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << (this->FileName ? this->FileName : "(none)") << "\n";
  os << indent << "LastError: " << (this->LastError.empty() ? "(none)" : this->LastError) << "\n";
}
