#include "cmMeshIO.h"

#include "cmGmshWriter.h"
#ifdef CM_HAVE_EXODUS
#include <vtkExodusIIWriter.h>
#endif

#include "cmIOSupport.h"
#include "vtkMeshReader.h"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkCellType.h>
#include <vtkCellTypes.h>
#include <vtkDataObject.h>
#include <vtkDataSet.h>
#include <vtkErrorCode.h>
#include <vtkExecutive.h>
#include <vtkFieldData.h>
#include <vtkGenericCell.h>
#include <vtkGenericDataObjectWriter.h>
#include <vtkIdList.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPointSet.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLPolyDataWriter.h>
#include <vtkXMLUnstructuredGridWriter.h>

#include <algorithm>
#include <filesystem>

namespace cm
{

namespace
{

std::string JoinExtensions(const std::vector<std::string>& extensions)
{
  std::string out;
  for (const std::string& ext : extensions)
  {
    out += (out.empty() ? "" : " ") + ext;
  }
  return out;
}

std::string CellTypeName(int type)
{
  const char* name = vtkCellTypes::GetClassNameFromTypeId(type);
  return name ? name : "cell type " + std::to_string(type);
}

vtkSmartPointer<vtkPoints> PointsOf(vtkDataSet* input)
{
  if (auto* pointSet = vtkPointSet::SafeDownCast(input))
  {
    if (pointSet->GetPoints())
    {
      return pointSet->GetPoints();
    }
  }
  auto points = vtkSmartPointer<vtkPoints>::New();
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(input->GetNumberOfPoints());
  for (vtkIdType i = 0; i < input->GetNumberOfPoints(); ++i)
  {
    double p[3];
    input->GetPoint(i, p);
    points->SetPoint(i, p);
  }
  return points;
}

} // namespace

std::vector<std::string> SupportedReadExtensions()
{
  return { ".vtp", ".vtu", ".vtk", ".stl", ".obj", ".ply", ".off", ".m" };
}

std::vector<std::string> SupportedWriteExtensions()
{
#ifdef CM_HAVE_EXODUS
  return { ".vtp", ".vtu", ".vtk", ".msh", ".exo", ".e" };
#else
  return { ".vtp", ".vtu", ".vtk", ".msh" };
#endif
}

vtkSmartPointer<vtkDataObject> ReadMeshFile(const std::string& path, std::string& error)
{
  error.clear();
  vtkNew<vtkMeshReader> reader;
  vtkNew<io::ErrorCollector> quiet; // the message is returned in `error`, not printed
  quiet->Watch(reader);
  quiet->Watch(reader->GetExecutive());
  reader->SetFileName(path.c_str());
  reader->Update();
  vtkDataObject* output = reader->GetOutputDataObject(0);
  if (reader->GetErrorCode() != vtkErrorCode::NoError || !output)
  {
    error = *reader->GetLastError() ? reader->GetLastError() : "cannot read '" + path + "'";
    return nullptr;
  }
  vtkSmartPointer<vtkDataObject> copy = vtk::TakeSmartPointer(output->NewInstance());
  copy->ShallowCopy(output);
  return copy;
}

vtkSmartPointer<vtkPolyData> SurfaceFromDataSet(vtkDataSet* input, const std::string& name, std::string& error)
{
  error.clear();
  if (!input)
  {
    error = name + ": no data";
    return nullptr;
  }
  if (auto* poly = vtkPolyData::SafeDownCast(input))
  {
    return poly;
  }
  const vtkIdType numCells = input->GetNumberOfCells();
  // Classify the cells first so that nothing is built for a volume mesh.
  vtkIdType volumeCells = 0, firstVolume = -1;
  for (vtkIdType c = 0; c < numCells; ++c)
  {
    const int type = input->GetCellType(c);
    if (type == VTK_EMPTY_CELL)
    {
      continue;
    }
    const int dimension = vtkCellTypes::GetDimension(static_cast<unsigned char>(type));
    if (dimension == 3)
    {
      firstVolume = volumeCells++ == 0 ? c : firstVolume;
      continue;
    }
    const bool linear = type == VTK_VERTEX || type == VTK_POLY_VERTEX || type == VTK_LINE ||
      type == VTK_POLY_LINE || type == VTK_TRIANGLE || type == VTK_TRIANGLE_STRIP || type == VTK_POLYGON ||
      type == VTK_PIXEL || type == VTK_QUAD;
    if (!linear)
    {
      error = name + ": cell " + std::to_string(c) + " is a " + CellTypeName(type) +
        "; only linear cells (triangles, quads, polygons) are supported as a surface";
      return nullptr;
    }
  }
  if (volumeCells > 0)
  {
    error = name + " is a volume mesh (" + std::to_string(volumeCells) + " of " +
      std::to_string(numCells) + " cells are 3D, first is cell " + std::to_string(firstVolume) + ", a " +
      CellTypeName(input->GetCellType(firstVolume)) +
      "), not a surface; extract its boundary first (e.g. vtkDataSetSurfaceFilter)";
    return nullptr;
  }

  auto output = vtkSmartPointer<vtkPolyData>::New();
  output->SetPoints(PointsOf(input));
  output->GetPointData()->ShallowCopy(input->GetPointData());
  output->GetFieldData()->ShallowCopy(input->GetFieldData());
  vtkNew<vtkCellArray> verts, lines, polys, strips;
  std::vector<vtkIdType> order[4]; // input cell ids in polydata order: verts, lines, polys, strips
  vtkNew<vtkIdList> ids;
  for (vtkIdType c = 0; c < numCells; ++c)
  {
    const int type = input->GetCellType(c);
    if (type == VTK_EMPTY_CELL)
    {
      continue;
    }
    input->GetCellPoints(c, ids);
    switch (type)
    {
      case VTK_VERTEX:
      case VTK_POLY_VERTEX:
        verts->InsertNextCell(ids);
        order[0].push_back(c);
        break;
      case VTK_LINE:
      case VTK_POLY_LINE:
        lines->InsertNextCell(ids);
        order[1].push_back(c);
        break;
      case VTK_PIXEL:
      {
        if (ids->GetNumberOfIds() != 4)
        {
          error = name + ": cell " + std::to_string(c) + " is a pixel with " + std::to_string(ids->GetNumberOfIds()) +
            " points, not 4";
          return nullptr;
        }
        const vtkIdType quad[4] = { ids->GetId(0), ids->GetId(1), ids->GetId(3), ids->GetId(2) };
        polys->InsertNextCell(4, quad);
        order[2].push_back(c);
        break;
      }
      case VTK_TRIANGLE_STRIP:
        strips->InsertNextCell(ids);
        order[3].push_back(c);
        break;
      default: // triangle, quad, polygon
        polys->InsertNextCell(ids);
        order[2].push_back(c);
        break;
    }
  }
  if (verts->GetNumberOfCells() > 0)
  {
    output->SetVerts(verts);
  }
  if (lines->GetNumberOfCells() > 0)
  {
    output->SetLines(lines);
  }
  if (polys->GetNumberOfCells() > 0)
  {
    output->SetPolys(polys);
  }
  if (strips->GetNumberOfCells() > 0)
  {
    output->SetStrips(strips);
  }
  vtkCellData* inCd = input->GetCellData();
  vtkCellData* outCd = output->GetCellData();
  outCd->CopyAllocate(inCd, output->GetNumberOfCells());
  vtkIdType next = 0;
  for (const auto& cells : order)
  {
    for (vtkIdType c : cells)
    {
      outCd->CopyData(inCd, c, next++);
    }
  }
  return output;
}

vtkSmartPointer<vtkUnstructuredGrid> UnstructuredGridFromDataSet(vtkDataSet* input)
{
  if (!input)
  {
    return nullptr;
  }
  if (auto* grid = vtkUnstructuredGrid::SafeDownCast(input))
  {
    return grid;
  }
  auto output = vtkSmartPointer<vtkUnstructuredGrid>::New();
  output->SetPoints(PointsOf(input));
  const vtkIdType numCells = input->GetNumberOfCells();
  output->Allocate(numCells);
  vtkNew<vtkIdList> ids;
  for (vtkIdType c = 0; c < numCells; ++c)
  {
    input->GetCellPoints(c, ids);
    output->InsertNextCell(input->GetCellType(c), ids);
  }
  output->GetPointData()->ShallowCopy(input->GetPointData());
  output->GetCellData()->ShallowCopy(input->GetCellData());
  output->GetFieldData()->ShallowCopy(input->GetFieldData());
  return output;
}

vtkSmartPointer<vtkPolyData> ReadSurfaceFile(const std::string& path, std::string& error)
{
  vtkSmartPointer<vtkDataObject> data = ReadMeshFile(path, error);
  if (!data)
  {
    return nullptr;
  }
  vtkDataSet* dataSet = vtkDataSet::SafeDownCast(data);
  if (!dataSet)
  {
    error = "cannot read '" + path + "': it holds a " + data->GetClassName() + ", not a surface mesh";
    return nullptr;
  }
  return SurfaceFromDataSet(dataSet, "'" + path + "'", error);
}

bool WriteMeshFile(vtkDataObject* data, const std::string& path, std::string& error)
{
  error.clear();
  const std::string ext = io::LowerExtension(path);
  const std::vector<std::string> supported = SupportedWriteExtensions();
  if (std::find(supported.begin(), supported.end(), ext) == supported.end())
  {
    error = "cannot write '" + path + "': " +
      (ext.empty() ? std::string("the file name has no extension") : "unknown extension '" + ext + "'") +
      " (supported: " + JoinExtensions(supported) + ")";
    return false;
  }
  vtkDataSet* dataSet = vtkDataSet::SafeDownCast(data);
  if (!dataSet)
  {
    error = "cannot write '" + path + "': " +
      (data ? std::string("a ") + data->GetClassName() + " is not a mesh (a vtkDataSet)" : "no data");
    return false;
  }
  const std::filesystem::path parent = std::filesystem::path(path).parent_path();
  std::error_code ec;
  if (!parent.empty() && !std::filesystem::is_directory(parent, ec))
  {
    error = "cannot write '" + path + "': directory '" + parent.string() + "' does not exist";
    return false;
  }

  if (ext == ".msh")
  {
    return WriteGmsh41(dataSet, path, error);
  }
  vtkNew<io::ErrorCollector> collector;
  int written = 0;
  unsigned long code = vtkErrorCode::NoError;
#ifdef CM_HAVE_EXODUS
  if (ext == ".exo" || ext == ".e")
  {
    vtkNew<vtkExodusIIWriter> writer;
    collector->Watch(writer);
    writer->SetFileName(path.c_str());
    writer->SetInputData(UnstructuredGridFromDataSet(dataSet));
    writer->WriteAllTimeStepsOff();
    written = writer->Write();
    code = writer->GetErrorCode();
  }
  else
#endif
  if (ext == ".vtp")
  {
    std::string conversionError;
    vtkSmartPointer<vtkPolyData> surface =
      SurfaceFromDataSet(dataSet, "cannot write '" + path + "': the data", conversionError);
    if (!surface)
    {
      error = conversionError + " (write it as .vtu instead)";
      return false;
    }
    vtkNew<vtkXMLPolyDataWriter> writer;
    collector->Watch(writer);
    writer->SetFileName(path.c_str());
    writer->SetInputData(surface);
    writer->SetDataModeToAppended();
    writer->EncodeAppendedDataOff();
    writer->SetCompressorTypeToZLib();
    written = writer->Write();
    code = writer->GetErrorCode();
  }
  else if (ext == ".vtu")
  {
    vtkNew<vtkXMLUnstructuredGridWriter> writer;
    collector->Watch(writer);
    writer->SetFileName(path.c_str());
    writer->SetInputData(UnstructuredGridFromDataSet(dataSet));
    writer->SetDataModeToAppended();
    writer->EncodeAppendedDataOff();
    writer->SetCompressorTypeToZLib();
    written = writer->Write();
    code = writer->GetErrorCode();
  }
  else
  {
    vtkNew<vtkGenericDataObjectWriter> writer;
    collector->Watch(writer);
    writer->SetFileName(path.c_str());
    writer->SetInputData(dataSet);
    writer->SetFileTypeToBinary();
    written = writer->Write();
    code = writer->GetErrorCode();
  }
  if (!written || code != vtkErrorCode::NoError || collector->HasError())
  {
    std::string reason = collector->HasError() ? collector->FirstError()
                                               : std::string(vtkErrorCode::GetStringFromErrorCode(code));
    if (reason.empty() || reason == "NoError")
    {
      reason = "the writer failed";
    }
    error = "cannot write '" + path + "': " + reason;
    return false;
  }
  return true;
}

} // namespace cm
