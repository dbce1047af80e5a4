#include "vtkQuadFromBoundaryMap.h"

#include "BoundaryQuads.h"
#include "CubeMapQuads.h"
#include "MeshValidation.h"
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

#include <algorithm>

vtkStandardNewMacro(vtkQuadFromBoundaryMap);

vtkQuadFromBoundaryMap::vtkQuadFromBoundaryMap() = default;
vtkQuadFromBoundaryMap::~vtkQuadFromBoundaryMap() = default;

namespace
{

vtkSmartPointer<vtkPolyData> QuadPolyData(const cm::BoundaryQuadMesh& result)
{
  const int numPoints = static_cast<int>(result.Points.size());
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(numPoints);
  vtkNew<vtkIntArray> valence, corner, lattice, inputFace, loop;
  valence->SetName("Valence");
  corner->SetName("Corner");
  lattice->SetName("Lattice");
  lattice->SetNumberOfComponents(2);
  inputFace->SetName("InputFace");
  loop->SetName("BoundaryLoop");
  for (vtkIntArray* a : { valence.Get(), corner.Get(), lattice.Get(), inputFace.Get(), loop.Get() })
  {
    a->SetNumberOfTuples(numPoints);
  }
  for (int p = 0; p < numPoints; ++p)
  {
    points->SetPoint(p, result.Points[p].data());
    valence->SetValue(p, result.Valence[p]);
    corner->SetValue(p, result.IsCorner[p]);
    lattice->SetTypedTuple(p, result.Lattice[p].data());
    inputFace->SetValue(p, result.PointFace[p]);
    loop->SetValue(p, result.PointLoop[p]);
  }
  vtkNew<vtkCellArray> cells;
  for (const auto& q : result.Quads)
  {
    const vtkIdType ids[4] = { q[0], q[1], q[2], q[3] };
    cells->InsertNextCell(4, ids);
  }
  auto quads = vtkSmartPointer<vtkPolyData>::New();
  quads->SetPoints(points);
  quads->SetPolys(cells);
  for (vtkIntArray* a : { valence.Get(), corner.Get(), lattice.Get(), inputFace.Get(), loop.Get() })
  {
    quads->GetPointData()->AddArray(a);
  }
  return quads;
}

} // namespace

int vtkQuadFromBoundaryMap::RequestData(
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
  cm::ValidationOptions validation;
  validation.RequireClosed = false;
  if (!cm::ToValidSurface(input, validation, mesh, report, error, &frame))
  {
    vtkErrorMacro(<< "vtkQuadFromBoundaryMap: " << error);
    return 0;
  }
  const int loops = report.Summary.BoundaryLoops;
  if (loops == 0)
  {
    vtkErrorMacro(<< "vtkQuadFromBoundaryMap: the surface is closed (no boundary loop); closed surfaces are "
                     "meshed by vtkQuadFromFoliation (genus >= 1) or vtkQuadFromCubeMap (genus 0)");
    return 0;
  }
  this->InvalidInput = false;

  cm::BoundaryQuadOptions options;
  options.TargetQuadCount = this->TargetQuadCount;
  options.AreaBalance = this->AreaBalance;
  options.Counts = { this->Counts[0], this->Counts[1] };
  options.SharpTolerance = this->SharpToleranceDegrees * 3.14159265358979323846 / 180.0;
  auto result = std::make_unique<cm::BoundaryQuadMesh>();
  if (!cm::ComputeBoundaryQuads(mesh, *report.Topology, options, *result, error))
  {
    vtkErrorMacro(<< "vtkQuadFromBoundaryMap: " << error);
    return 0;
  }
  this->UpdateProgress(0.8);
  // Quality and distances in the normalized frame (unit diagonal: relative figures), then back to world units.
  vtkSmartPointer<vtkPolyData> quads = QuadPolyData(*result);
  const int numQuads = static_cast<int>(result->Quads.size());
  double minJacobian = 1.0, meanJacobian = 0.0;
  cm::AddQuadScaledJacobian(quads, minJacobian, meanJacobian);
  double hausdorff = -1.0;
  if (this->ComputeHausdorff)
  {
    double forward = 0.0, backward = 0.0;
    cm::QuadSurfaceHausdorff(mesh, result->Points, result->Quads, forward, backward);
    hausdorff = std::max(forward, backward);
  }
  cm::ToWorld(frame, result->Points);
  for (int p = 0; p < static_cast<int>(result->Points.size()); ++p)
  {
    quads->GetPoints()->SetPoint(p, result->Points[p].data());
  }
  output->ShallowCopy(quads);

  vtkFieldData* fd = output->GetFieldData();
  const bool disk = result->Domain == cm::BoundaryDomain::Disk;
  cm::SetFieldString(fd, "Method", "boundary_map");
  cm::SetFieldString(fd, "Domain",
    disk                                              ? "disk"
      : result->Domain == cm::BoundaryDomain::Annulus ? "annulus"
      : result->Domain == cm::BoundaryDomain::Planar  ? "planar"
                                                      : "general");
  const bool general = result->Domain == cm::BoundaryDomain::General;
  cm::SetFieldString(fd, "Map",
    general ? "symmetric_form" : result->PolygonMap ? "polygon" : disk ? "rectangle" : "cylinder");
  if (general)
  {
    cm::SetFieldValue(fd, "FormsGenus", result->FormsGenus);
    cm::SetFieldValue(fd, "CornerCones", result->CornerCones ? 1 : 0);
    cm::SetFieldString(fd, "CornerConeFallback", result->CornerConeFallback);
    cm::SetFieldValue(fd, "SymmetricForm", result->SymmetricForm);
    cm::SetFieldValue(fd, "BoundarySnapRelative", result->BoundarySnap);
    std::vector<double> zeros;
    for (const cm::Zero& z : result->FormZeros)
    {
      zeros.insert(zeros.end(), { double(z.Vertex), double(z.Order) });
    }
    cm::SetFieldArray(fd, "FormZeros", 2, zeros);
    cm::SetFieldValue(fd, "SingularAtZeros", result->SingularAtZeros ? 1 : 0);
    cm::SetFieldArray(fd, "SharpTurns", 2, { double(result->SharpCandidates), double(result->ReflexCandidates) });
  }
  cm::SetFieldValue(fd, "HoleRotationResidual", result->HoleRotationResidual);
  cm::SetFieldValue(fd, "BoundaryLoops", result->BoundaryLoops);
  std::vector<double> corners;
  for (size_t c = 0; c < result->Corners.size(); ++c)
  {
    // Edge valence: one more than the quads at the corner (2 convex, 4 reflex).
    corners.insert(corners.end(), { double(result->Corners[c]), double(result->CornerQuads[c] + 1) });
  }
  cm::SetFieldArray(fd, "Corners", 2, corners);
  cm::SetFieldValue(fd, "SharpCorners", result->SharpCorners ? 1 : 0);
  cm::SetFieldValue(fd, "ConformalModulus", result->Modulus);
  cm::SetFieldValue(fd, "QuadCount", numQuads);
  cm::SetFieldArray(fd, "Counts", 2, { double(result->NU), double(result->NV) });
  cm::SetFieldValue(fd, "ClosedBoundaryLoops", result->ClosedBoundaryLoops ? 1 : 0);
  cm::SetFieldValue(fd, "FoldedQuads", result->FoldedQuads);
  cm::SetFieldValue(fd, "MapFlippedTriangles", result->MapFlippedTriangles);
  cm::SetFieldValue(fd, "AreaBalance", result->PolygonMap ? 0.0 : this->AreaBalance);
  cm::SetFieldValue(fd, "AreaBalanceIterations", result->AreaBalanceIterations);
  cm::SetFieldValue(fd, "FoldedQuadsBeforeRelaxation", result->FoldedQuadsBeforeRelaxation);
  cm::SetFieldValue(fd, "RelaxationIterations", result->RelaxationIterations);
  cm::SetFieldValue(fd, "InteriorSingularVertices", result->InteriorSingular);
  cm::SetFieldValue(fd, "BoundaryFormulaSum", result->FormulaSum);
  cm::SetFieldValue(fd, "EulerCharacteristic", result->EulerCharacteristic);
  cm::SetFieldValue(fd, "BoundaryFormula", result->FormulaHolds ? 1 : 0);
  cm::SetFieldValue(fd, "MinScaledJacobian", minJacobian);
  cm::SetFieldValue(fd, "MeanScaledJacobian", meanJacobian);
  cm::SetFieldValue(fd, "MaxBoundaryDistanceRelative", result->MaxBoundaryDistance);
  cm::SetFieldValue(fd, "HausdorffRelative", hausdorff);
  cm::SetFieldValue(fd, "QuadsMs", result->TotalMs);
  if (this->AreaBalance > 0.0 && result->PolygonMap)
  {
    vtkWarningMacro(<< "vtkQuadFromBoundaryMap: AreaBalance does not apply to a rectilinear polygon's map; it is "
                       "not balanced");
  }
  if (result->FoldedQuads > 0 || result->MapFlippedTriangles > 0 || !result->ClosedBoundaryLoops)
  {
    vtkWarningMacro(<< "vtkQuadFromBoundaryMap: " << result->FoldedQuads << " quads fold against the surface, "
                    << result->MapFlippedTriangles << " triangles flip in the map"
                    << (result->ClosedBoundaryLoops ? "" : ", and the quad boundary loops do not match the input's"));
  }
  if (disk && result->Corners.size() == 4 && (result->SharpCandidates > 4 || result->ReflexCandidates > 0))
  {
    vtkWarningMacro(<< "vtkQuadFromBoundaryMap: the boundary has " << result->SharpCandidates
                    << " convex and " << result->ReflexCandidates << " reflex right-angle turns, but only 4 corners "
                    << "are represented: "
                    << (result->PolygonFallback.empty() ? "they do not make a rectilinear polygon (#convex − #reflex "
                                                          "= 4)"
                                                        : result->PolygonFallback));
  }
  if (general && !result->CornerCones && result->SharpCandidates + result->ReflexCandidates > 0)
  {
    vtkWarningMacro(<< "vtkQuadFromBoundaryMap: the boundary turns sharply at " << result->SharpCandidates
                    << " convex and " << result->ReflexCandidates << " reflex vertices, which the quads of a symmetric "
                    << "form do not make corners (only its zeros are; Documentation/BoundaryQuads.md)");
  }
  this->Result = std::move(result);
  return 1;
}

void vtkQuadFromBoundaryMap::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "TargetQuadCount: " << this->TargetQuadCount << "\n";
  os << indent << "AreaBalance: " << this->AreaBalance << "\n";
  os << indent << "Counts: " << this->Counts[0] << " " << this->Counts[1] << "\n";
  os << indent << "SharpToleranceDegrees: " << this->SharpToleranceDegrees << "\n";
  os << indent << "ComputeHausdorff: " << this->ComputeHausdorff << "\n";
}
