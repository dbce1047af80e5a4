#include "vtkQuadFromCubeMap.h"

#include "CubeMapQuads.h"
#include "MeshValidation.h"
#include "SphericalConformalMap.h"
#include "cmMeshConversion.h"
#include "vtkQuadScaledJacobian.h"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkIntArray.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>

#include <chrono>
#include <cmath>

vtkStandardNewMacro(vtkQuadFromCubeMap);

vtkQuadFromCubeMap::vtkQuadFromCubeMap() = default;
vtkQuadFromCubeMap::~vtkQuadFromCubeMap() = default;

int vtkQuadFromCubeMap::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0]);
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  this->Result.reset();
  this->InvalidInput = true; // until the input has passed every check

  cm::SurfaceMesh mesh;
  cm::ValidationReport report;
  std::string error;
  cm::NormalizedFrame frame; // mesh is in its normalized frame until the quads are made
  if (!cm::ToValidSurface(input, cm::ValidationOptions(), mesh, report, error, &frame))
  {
    vtkErrorMacro(<< "vtkQuadFromCubeMap: " << error);
    return 0;
  }
  const int genus = report.Summary.Genus();
  if (genus != 0)
  {
    vtkErrorMacro(<< "vtkQuadFromCubeMap: surface has genus " << genus
                  << ": the cube map needs genus 0; vtkQuadFromFoliation meshes genus >= 1 surfaces (from "
                     "vtkHolomorphicOneForm / vtkStrebelDifferential)");
    return 0;
  }

  // The spherical map: the input's, or computed here.
  const auto start = std::chrono::steady_clock::now();
  std::vector<Eigen::Vector3d> sphere;
  int bijective = -1, flipped = -1;
  vtkDataArray* given = this->UseInputSphere ? input->GetPointData()->GetArray("SphereCoordinates") : nullptr;
  if (given)
  {
    if (given->GetNumberOfComponents() != 3 || given->GetNumberOfTuples() != mesh.NumberOfPoints())
    {
      vtkErrorMacro(<< "vtkQuadFromCubeMap: the input's SphereCoordinates array has "
                    << given->GetNumberOfTuples() << " tuples of " << given->GetNumberOfComponents()
                    << " components; expected " << mesh.NumberOfPoints() << " of 3 (turn UseInputSphere off to "
                       "recompute the map)");
      return 0;
    }
    sphere.resize(mesh.NumberOfPoints());
    for (int i = 0; i < mesh.NumberOfPoints(); ++i)
    {
      sphere[i] = Eigen::Vector3d(given->GetTuple3(i)).normalized();
    }
  }
  else
  {
    cm::SphericalMap map;
    this->InvalidInput = false;
    if (!cm::ComputeSphericalConformalMap(mesh, *report.Topology, cm::SphericalMapOptions(), map, error))
    {
      vtkErrorMacro(<< "vtkQuadFromCubeMap: " << error);
      return 0;
    }
    bijective = map.Bijective ? 1 : 0;
    flipped = map.FlippedFaces;
    if (!map.Bijective)
    {
      vtkWarningMacro(<< "vtkQuadFromCubeMap: the spherical map flips " << map.FlippedFaces
                      << " triangles; quads there may fold");
    }
    sphere = std::move(map.Sphere);
  }
  this->InvalidInput = false;
  const double sphereMs = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  this->UpdateProgress(0.5);

  cm::CubeMapOptions options;
  options.TargetQuadCount = this->TargetQuadCount;
  options.Counts = { this->Counts[0], this->Counts[1], this->Counts[2] };
  options.AreaBalance = this->AreaBalance;
  options.AreaEqualizing = this->AreaEqualizing;
  options.SurfaceRelaxation = this->SurfaceRelaxation;
  auto result = std::make_unique<cm::CubeMapQuadMesh>();
  if (!cm::ComputeCubeMapQuads(mesh, sphere, options, *result, error))
  {
    vtkErrorMacro(<< "vtkQuadFromCubeMap: " << error);
    return 0;
  }
  // Quality and distances are measured in the normalized frame; the points go back to the input's units at the end.
  this->UpdateProgress(0.8);

  const int numPoints = static_cast<int>(result->Points.size());
  const int numQuads = static_cast<int>(result->Quads.size());
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(numPoints);
  vtkNew<vtkDoubleArray> spherePoints;
  spherePoints->SetName("SphereCoordinates");
  spherePoints->SetNumberOfComponents(3);
  spherePoints->SetNumberOfTuples(numPoints);
  vtkNew<vtkIntArray> valence, lattice, inputFace;
  valence->SetName("Valence");
  lattice->SetName("Lattice");
  lattice->SetNumberOfComponents(3);
  inputFace->SetName("InputFace");
  valence->SetNumberOfTuples(numPoints);
  lattice->SetNumberOfTuples(numPoints);
  inputFace->SetNumberOfTuples(numPoints);
  for (int p = 0; p < numPoints; ++p)
  {
    points->SetPoint(p, result->Points[p].data());
    spherePoints->SetTuple(p, result->SpherePoints[p].data());
    valence->SetValue(p, result->Valence[p]);
    lattice->SetTypedTuple(p, result->Lattice[p].data());
    inputFace->SetValue(p, result->PointFace[p]);
  }
  vtkNew<vtkCellArray> cells;
  vtkNew<vtkIntArray> patch;
  patch->SetName("Patch");
  patch->SetNumberOfTuples(numQuads);
  for (int q = 0; q < numQuads; ++q)
  {
    const vtkIdType ids[4] = { result->Quads[q][0], result->Quads[q][1], result->Quads[q][2], result->Quads[q][3] };
    cells->InsertNextCell(4, ids);
    patch->SetValue(q, result->QuadPatch[q]);
  }
  vtkNew<vtkPolyData> quads;
  quads->SetPoints(points);
  quads->SetPolys(cells);
  quads->GetPointData()->AddArray(valence);
  quads->GetPointData()->AddArray(spherePoints);
  quads->GetPointData()->AddArray(lattice);
  quads->GetPointData()->AddArray(inputFace);
  quads->GetCellData()->AddArray(patch);

  // Scaled Jacobian as vtkQuadFromFoliation reports it (vtkMeshQuality).
  double minJacobian = 1.0, meanJacobian = 0.0;
  cm::AddQuadScaledJacobian(quads, minJacobian, meanJacobian, &result->ScaledJacobian);

  double hausdorff = -1.0, forward = -1.0, backward = -1.0;
  if (this->ComputeHausdorff)
  {
    // Relative to the input's bounding-box diagonal, which is 1 in the normalized frame.
    cm::QuadSurfaceHausdorff(mesh, result->Points, result->Quads, forward, backward);
    hausdorff = std::max(forward, backward);
  }

  // Back to the input's units (the sphere, the lattice and the relative figures are scale-free).
  cm::ToWorld(frame, result->Points);
  result->Extents *= frame.Scale;
  for (int p = 0; p < numPoints; ++p)
  {
    points->SetPoint(p, result->Points[p].data());
  }
  output->ShallowCopy(quads);
  vtkFieldData* fd = output->GetFieldData();
  cm::SetFieldValue(fd, "Genus", 0);
  cm::SetFieldString(fd, "Method", "cube_map");
  cm::SetFieldValue(fd, "QuadCount", numQuads);
  cm::SetFieldArray(fd, "Counts", 3,
    { double(result->Counts[0]), double(result->Counts[1]), double(result->Counts[2]) });
  cm::SetFieldValue(fd, "IrregularVertices", result->IrregularVertices);
  cm::SetFieldValue(fd, "Valence3Vertices", result->Valence3Vertices);
  cm::SetFieldValue(fd, "ClosedManifold", result->ClosedManifold ? 1 : 0);
  cm::SetFieldValue(fd, "FoldedQuads", result->FoldedQuads);
  cm::SetFieldValue(fd, "MinScaledJacobian", minJacobian);
  cm::SetFieldValue(fd, "MeanScaledJacobian", meanJacobian);
  cm::SetFieldValue(fd, "PatchQuadAreaSpread", result->PatchQuadAreaSpread);
  cm::SetFieldValue(fd, "HausdorffRelative", hausdorff);
  cm::SetFieldValue(fd, "HausdorffQuadToInputRelative", forward);
  cm::SetFieldValue(fd, "HausdorffInputToQuadRelative", backward);
  cm::SetFieldValue(fd, "SphereMapBijective", bijective);
  cm::SetFieldValue(fd, "SphereMapFlippedFaces", flipped);
  cm::SetFieldValue(fd, "SphereMapMs", sphereMs);
  cm::SetFieldValue(fd, "QuadsMs", result->TotalMs);
  cm::SetFieldValue(fd, "AreaEqualized", result->AreaEqualized ? 1 : 0);
  cm::SetFieldValue(fd, "AreaEqualizingMs", result->AreaEqualizingMs);
  cm::SetFieldValue(fd, "MinAreaRatio", result->AreaEqualized ? result->MinAreaRatio : -1.0);
  cm::SetFieldValue(fd, "RelaxationIterations", result->RelaxationIterations);
  cm::SetFieldValue(fd, "FoldedQuadsBeforeRelaxation", result->FoldedQuadsBeforeRelaxation);
  cm::SetFieldValue(fd, "RelaxationMs", result->RelaxationMs);
  cm::SetFieldValue(fd, "QualitySweeps", result->QualitySweeps);
  cm::SetFieldValue(fd, "MinScaledJacobianBeforeQuality", result->MinScaledJacobianBeforeQuality);
  if (!result->ClosedManifold || result->FoldedQuads > 0)
  {
    vtkWarningMacro(<< "vtkQuadFromCubeMap: " << result->FoldedQuads << " quads fold against the surface"
                    << (result->ClosedManifold ? "" : " and the quads are not a closed manifold"));
  }
  this->Result = std::move(result);
  return 1;
}

void vtkQuadFromCubeMap::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "TargetQuadCount: " << this->TargetQuadCount << "\n";
  os << indent << "Counts: " << this->Counts[0] << " " << this->Counts[1] << " " << this->Counts[2] << "\n";
  os << indent << "AreaBalance: " << this->AreaBalance << "\n";
  os << indent << "AreaEqualizing: " << this->AreaEqualizing << "\n";
  os << indent << "SurfaceRelaxation: " << this->SurfaceRelaxation << "\n";
  os << indent << "UseInputSphere: " << this->UseInputSphere << "\n";
  os << indent << "ComputeHausdorff: " << this->ComputeHausdorff << "\n";
}
