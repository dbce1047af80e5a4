#include "cmMeshConversion.h"

#include <sstream>

#include <cmath>

#include <vtkCellArray.h>
#include <vtkCellArrayIterator.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkIdList.h>
#include <vtkIntArray.h>
#include <vtkPointData.h>
#include <vtkDataArray.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkStringArray.h>

namespace cm
{

bool FromPolyData(vtkPolyData* input, SurfaceMesh& mesh, std::string& error)
{
  mesh = SurfaceMesh();
  if (!input || !input->GetPoints() || input->GetNumberOfPoints() == 0)
  {
    error = "input is empty (no points)";
    return false;
  }
  if (input->GetNumberOfStrips() > 0)
  {
    error = "input has " + std::to_string(input->GetNumberOfStrips()) +
      " triangle strips; convert them to triangles first (vtkTriangleFilter)";
    return false;
  }
  if (input->GetNumberOfPolys() == 0)
  {
    error = "input has no polygons (" + std::to_string(input->GetNumberOfVerts()) + " vertex cells, " +
      std::to_string(input->GetNumberOfLines()) + " line cells)";
    return false;
  }
  if (input->GetNumberOfVerts() > 0 || input->GetNumberOfLines() > 0)
  {
    error = "input mixes polygons with " + std::to_string(input->GetNumberOfVerts()) + " vertex cells and " +
      std::to_string(input->GetNumberOfLines()) + " line cells; pass only the surface's polygons";
    return false;
  }
  const vtkIdType numPoints = input->GetNumberOfPoints();
  mesh.Points.resize(numPoints);
  vtkPoints* points = input->GetPoints();
  for (vtkIdType i = 0; i < numPoints; ++i)
  {
    double p[3];
    points->GetPoint(i, p);
    mesh.Points[i] = Eigen::Vector3d(p[0], p[1], p[2]);
  }
  vtkCellArray* polys = input->GetPolys();
  mesh.Faces.Offsets.reserve(polys->GetNumberOfCells() + 1);
  mesh.Faces.Indices.reserve(polys->GetNumberOfConnectivityIds());
  auto iter = vtk::TakeSmartPointer(polys->NewIterator());
  for (iter->GoToFirstCell(); !iter->IsDoneWithTraversal(); iter->GoToNextCell())
  {
    vtkIdType n;
    const vtkIdType* ids;
    iter->GetCurrentCell(n, ids);
    for (vtkIdType k = 0; k < n; ++k)
    {
      mesh.Faces.Indices.push_back(static_cast<int>(ids[k]));
    }
    mesh.Faces.Offsets.push_back(static_cast<int>(mesh.Faces.Indices.size()));
  }
  return true;
}

bool ToValidSurface(vtkPolyData* input, const ValidationOptions& options, SurfaceMesh& mesh,
  ValidationReport& report, std::string& error, NormalizedFrame* frame)
{
  report = ValidationReport();
  if (!FromPolyData(input, mesh, error))
  {
    return false;
  }
  report = ValidateSurface(mesh, options);
  if (report.HasErrors())
  {
    error = "invalid input surface: " + report.ErrorMessage();
    return false;
  }
  if (frame)
  {
    if (FrameOf(mesh.Points, *frame, error) != FrameStatus::Ok)
    {
      error = "invalid input surface: " + error;
      return false;
    }
    ToNormalized(*frame, mesh.Points);
  }
  return true;
}

bool ReadValenceArray(vtkPolyData* input, const char* arrayName, const MeshTopology& topology,
  std::vector<std::pair<int, int>>& cones, std::string& error)
{
  vtkDataArray* array = arrayName ? input->GetPointData()->GetArray(arrayName) : nullptr;
  if (array)
  {
    if (array->GetNumberOfComponents() != 1 || array->GetNumberOfTuples() != topology.NumberOfVertices())
    {
      error = std::string("point data ") + arrayName + " has " + std::to_string(array->GetNumberOfTuples()) +
        " tuples of " + std::to_string(array->GetNumberOfComponents()) + " components; it must have one value (the " +
        "valence) for each of the " + std::to_string(topology.NumberOfVertices()) + " points";
      return false;
    }
    std::vector<char> onBoundary(topology.NumberOfVertices(), 0);
    for (const auto& loop : topology.BoundaryLoops())
    {
      for (int v : loop)
      {
        onBoundary[v] = 1;
      }
    }
    for (vtkIdType i = 0; i < array->GetNumberOfTuples(); ++i)
    {
      const double value = array->GetComponent(i, 0);
      if (!std::isfinite(value) || value != std::round(value) || std::abs(value) > 1e6)
      {
        std::ostringstream message;
        message << "point data " << arrayName << " at point " << i << " is " << value
                << ": a valence must be an integer";
        error = message.str();
        return false;
      }
      const int k = static_cast<int>(value);
      if (k != 0 && k != (onBoundary[i] ? 2 : 4))
      {
        cones.push_back({ static_cast<int>(i), k });
      }
    }
  }
  return true;
}

vtkSmartPointer<vtkPolyData> ToPolyData(const SurfaceMesh& mesh)
{
  auto points = vtkSmartPointer<vtkPoints>::New();
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(mesh.NumberOfPoints());
  for (int i = 0; i < mesh.NumberOfPoints(); ++i)
  {
    points->SetPoint(i, mesh.Points[i].data());
  }
  auto polys = vtkSmartPointer<vtkCellArray>::New();
  polys->AllocateExact(mesh.NumberOfFaces(), static_cast<vtkIdType>(mesh.Faces.Indices.size()));
  std::vector<vtkIdType> ids;
  for (int f = 0; f < mesh.NumberOfFaces(); ++f)
  {
    ids.assign(mesh.Faces.Begin(f), mesh.Faces.Begin(f) + mesh.Faces.Degree(f));
    polys->InsertNextCell(static_cast<vtkIdType>(ids.size()), ids.data());
  }
  auto output = vtkSmartPointer<vtkPolyData>::New();
  output->SetPoints(points);
  output->SetPolys(polys);
  return output;
}

void SetFieldValue(vtkFieldData* fd, const char* name, double value)
{
  SetFieldArray(fd, name, 1, { value });
}

void SetFieldValue(vtkFieldData* fd, const char* name, int value)
{
  auto array = vtkSmartPointer<vtkIntArray>::New();
  array->SetName(name);
  array->InsertNextValue(value);
  fd->AddArray(array);
}

void SetFieldString(vtkFieldData* fd, const char* name, const std::string& value)
{
  auto array = vtkSmartPointer<vtkStringArray>::New();
  array->SetName(name);
  array->InsertNextValue(value);
  fd->AddArray(array);
}

void SetFieldArray(vtkFieldData* fd, const char* name, int components, const std::vector<double>& values)
{
  auto array = vtkSmartPointer<vtkDoubleArray>::New();
  array->SetName(name);
  array->SetNumberOfComponents(components);
  array->SetNumberOfTuples(static_cast<vtkIdType>(values.size()) / components);
  std::copy(values.begin(), values.end(), array->GetPointer(0));
  fd->AddArray(array);
}

} // namespace cm
