#include "vtkQuadFromConeMetric.h"

#include "ConeQuads.h"
#include "CubeMapQuads.h"
#include "MeshValidation.h"
#include "Timing.h"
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

vtkStandardNewMacro(vtkQuadFromConeMetric);

vtkQuadFromConeMetric::vtkQuadFromConeMetric()
{
  this->SetNumberOfOutputPorts(3);
}

vtkQuadFromConeMetric::~vtkQuadFromConeMetric() = default;

namespace
{

vtkSmartPointer<vtkIntArray> IntArray(const char* name, vtkIdType tuples)
{
  auto array = vtkSmartPointer<vtkIntArray>::New();
  array->SetName(name);
  array->SetNumberOfTuples(tuples);
  return array;
}

// The quads as polydata (points in the normalized frame), with Valence, Cone, InputFace and ScaledJacobian.
vtkSmartPointer<vtkPolyData> QuadPolyData(const cm::QuadMesh& quads, double& minJacobian, double& meanJacobian)
{
  const vtkIdType numPoints = static_cast<vtkIdType>(quads.Points.size());
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(numPoints);
  auto valence = IntArray("Valence", numPoints), cone = IntArray("Cone", numPoints);
  auto inputFace = IntArray("InputFace", numPoints);
  for (vtkIdType p = 0; p < numPoints; ++p)
  {
    points->SetPoint(p, quads.Points[p].data());
    valence->SetValue(p, quads.Valence[p]);
    cone->SetValue(p, quads.PointZero[p]);
    inputFace->SetValue(p, quads.PointFace[p]);
  }
  vtkNew<vtkCellArray> cells;
  for (const auto& q : quads.Quads)
  {
    const vtkIdType ids[4] = { q[0], q[1], q[2], q[3] };
    cells->InsertNextCell(4, ids);
  }
  auto result = vtkSmartPointer<vtkPolyData>::New();
  result->SetPoints(points);
  result->SetPolys(cells);
  result->GetPointData()->AddArray(valence);
  result->GetPointData()->AddArray(cone);
  result->GetPointData()->AddArray(inputFace);
  cm::AddQuadScaledJacobian(result, minJacobian, meanJacobian);
  return result;
}

// The motorcycle graph as polylines through the quad points (cell data Trace, TraceEnd) and the quads' PatchId.
void WriteLayout(const cm::QuadLayout& layout, vtkPolyData* quads, vtkPolyData* traces)
{
  auto patch = IntArray("PatchId", static_cast<vtkIdType>(layout.QuadPatch.size()));
  for (size_t q = 0; q < layout.QuadPatch.size(); ++q)
  {
    patch->SetValue(static_cast<vtkIdType>(q), layout.QuadPatch[q]);
  }
  quads->GetCellData()->AddArray(patch);
  vtkNew<vtkCellArray> lines;
  auto id = IntArray("Trace", 0), end = IntArray("TraceEnd", 0);
  for (size_t t = 0; t < layout.Traces.size(); ++t)
  {
    const std::vector<int>& points = layout.Traces[t].Points;
    lines->InsertNextCell(static_cast<vtkIdType>(points.size()));
    for (int p : points)
    {
      lines->InsertCellPoint(p);
    }
    id->InsertNextValue(static_cast<int>(t));
    end->InsertNextValue(static_cast<int>(layout.Traces[t].End));
  }
  traces->SetPoints(quads->GetPoints());
  traces->SetLines(lines);
  traces->GetCellData()->AddArray(id);
  traces->GetCellData()->AddArray(end);
  vtkFieldData* fd = quads->GetFieldData();
  cm::SetFieldValue(fd, "Patches", layout.Patches);
  cm::SetFieldValue(fd, "RectangularPatches", layout.RectangularPatches);
  cm::SetFieldValue(fd, "TJunctions", layout.Junctions);
  cm::SetFieldValue(fd, "LayoutTraces", static_cast<int>(layout.Traces.size()));
}

} // namespace

int vtkQuadFromConeMetric::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0]);
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  vtkPolyData* conesOutput = vtkPolyData::GetData(outputVector, 1);
  this->Result.reset();
  this->InvalidInput = true; // until the input has passed every check

  cm::SurfaceMesh mesh;
  cm::ValidationReport report;
  std::string error;
  cm::NormalizedFrame frame; // the mesh is in its normalized frame until the quads are made
  if (!cm::ToValidSurface(input, cm::ValidationOptions(), mesh, report, error, &frame))
  {
    vtkErrorMacro(<< "vtkQuadFromConeMetric: " << error);
    return 0;
  }
  const cm::MeshTopology& topology = *report.Topology;
  cm::ConeQuadsOptions options;
  options.TargetQuadCount = this->TargetQuadCount;
  options.Placement.MaxSingularities = this->MaxSingularities;
  options.Placement.TargetAreaDistortion = this->TargetAreaDistortion;
  options.SeparationInTargetEdges = this->ConeSeparation;
  options.AreaBalance = this->AreaBalance;
  // ParaView's progress bar, and its abort button (AbortExecute) between the placements and the grid maps.
  options.Progress = [this](double fraction) {
    this->UpdateProgress(0.9 * fraction);
    return !this->GetAbortExecute();
  };
  std::vector<std::pair<int, int>> given;
  if (this->UseInputCones && !cm::ReadValenceArray(input, "ConeValence", topology, given, error))
  {
    vtkErrorMacro(<< "vtkQuadFromConeMetric: " << error);
    return 0;
  }
  int divisor = 0;
  for (const auto& [vertex, valence] : given)
  {
    if (valence < 1)
    {
      vtkErrorMacro(<< "vtkQuadFromConeMetric: ConeValence at point " << vertex << " is " << valence
                    << ": a cone's valence is at least 1");
      return 0;
    }
    options.Cones.push_back({ vertex, valence });
    divisor += 4 - valence;
  }
  if (!given.empty() && divisor != 4 * topology.EulerCharacteristic())
  {
    vtkErrorMacro(<< "vtkQuadFromConeMetric: the ConeValence cones violate Gauss-Bonnet: sum of (4 - valence) is "
                  << divisor << ", 4 chi is " << 4 * topology.EulerCharacteristic());
    return 0;
  }
  this->InvalidInput = false;

  auto result = std::make_unique<cm::ConeQuadsResult>();
  if (!cm::QuadMeshFromCones(mesh, topology, options, *result, error))
  {
    vtkErrorMacro(<< "vtkQuadFromConeMetric: " << error);
    return 0;
  }
  double minJacobian = 0.0, meanJacobian = 0.0;
  vtkSmartPointer<vtkPolyData> quads = QuadPolyData(result->Quads, minJacobian, meanJacobian);
  double hausdorff = -1.0, forward = -1.0, backward = -1.0, hausdorffMs = 0.0;
  if (this->ComputeHausdorff)
  {
    // Relative to the input's bounding-box diagonal, which is 1 in the normalized frame.
    const auto start = std::chrono::steady_clock::now();
    cm::QuadSurfaceHausdorff(mesh, result->Quads.Points, result->Quads.Quads, forward, backward);
    hausdorff = std::max(forward, backward);
    hausdorffMs = cm::MillisecondsSince(start);
  }
  // Back to the input's units.
  cm::ToWorld(frame, result->Quads.Points);
  for (size_t p = 0; p < result->Quads.Points.size(); ++p)
  {
    quads->GetPoints()->SetPoint(static_cast<vtkIdType>(p), result->Quads.Points[p].data());
  }
  output->ShallowCopy(quads);
  int irregular = 0;
  for (int k : result->Quads.Valence)
  {
    irregular += k != 4;
  }
  vtkFieldData* fd = output->GetFieldData();
  cm::SetFieldString(fd, "Method", "cone_metric");
  cm::SetFieldValue(fd, "QuadCount", static_cast<int>(result->Quads.Quads.size()));
  cm::SetFieldValue(fd, "Cones", static_cast<int>(result->Cones.size()));
  cm::SetFieldValue(fd, "IrregularVertices", irregular);
  cm::SetFieldValue(fd, "ClosedManifold", result->Check.ClosedManifold ? 1 : 0);
  cm::SetFieldValue(fd, "GaussBonnetResidual", result->Check.GaussBonnetResidual);
  cm::SetFieldValue(fd, "FoldedQuads", result->Gate.FoldedQuads);
  cm::SetFieldValue(fd, "MinScaledJacobian", minJacobian);
  cm::SetFieldValue(fd, "MeanScaledJacobian", meanJacobian);
  cm::SetFieldValue(fd, "HausdorffRelative", hausdorff);
  cm::SetFieldValue(fd, "HausdorffQuadToInputRelative", forward);
  cm::SetFieldValue(fd, "HausdorffInputToQuadRelative", backward);
  cm::SetFieldValue(fd, "ConesPlaced", result->Placed ? 1 : 0);
  cm::SetFieldValue(fd, "MaxHolonomyDeviation", result->Placed ? result->Placement.Metric.MaxHolonomyDeviation : -1.0);
  cm::SetFieldValue(fd, "AreaSpread", result->Placed ? result->Placement.Spread : -1.0);
  cm::SetFieldValue(fd, "ConeSeparation", result->Separation);
  cm::SetFieldValue(fd, "AreaBalance", this->AreaBalance);
  cm::SetFieldValue(fd, "FitResidual", result->Map.FitResidual);
  cm::SetFieldValue(fd, "RoundedFitResidual", result->Map.RoundedFitResidual);
  cm::SetFieldValue(fd, "RefinedFaces", result->RefinedFaces);
  cm::SetFieldValue(fd, "StiffeningIterations", result->Map.StiffeningIterations);
  cm::SetFieldValue(fd, "GridMapAttempts", result->Attempts);
  cm::SetFieldValue(fd, "WorkUsed", static_cast<double>(result->WorkUsed));
  cm::SetFieldValue(fd, "MinScaledJacobianBeforeQuality", result->MinScaledJacobianBeforeQuality);
  cm::SetFieldValue(fd, "QualitySweeps", result->QualitySweeps);
  cm::SetFieldValue(fd, "QualityMovedPoints", result->QualityMovedPoints);
  cm::SetFieldValue(fd, "PlacementMs", result->PlacementMs);
  cm::SetFieldValue(fd, "GridMapMs", result->GridMapMs);
  cm::SetFieldValue(fd, "ExtractionMs", result->ExtractionMs);
  cm::SetFieldValue(fd, "HausdorffMs", hausdorffMs);
  WriteLayout(result->Layout, output, vtkPolyData::GetData(outputVector, 2));

  // Output 1: the cones.
  vtkNew<vtkPoints> conePoints;
  conePoints->SetDataTypeToDouble();
  vtkNew<vtkCellArray> vertices;
  auto valence = IntArray("Valence", 0), inputPoint = IntArray("InputPoint", 0);
  for (const cm::Cone& cone : result->Cones)
  {
    const vtkIdType id = conePoints->InsertNextPoint(input->GetPoint(cone.Vertex));
    vertices->InsertNextCell(1, &id);
    valence->InsertNextValue(cone.Valence);
    inputPoint->InsertNextValue(cone.Vertex);
  }
  conesOutput->SetPoints(conePoints);
  conesOutput->SetVerts(vertices);
  conesOutput->GetPointData()->AddArray(valence);
  conesOutput->GetPointData()->AddArray(inputPoint);
  this->Result = std::move(result);
  this->UpdateProgress(1.0);
  return 1;
}

void vtkQuadFromConeMetric::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "TargetQuadCount: " << this->TargetQuadCount << "\n";
  os << indent << "MaxSingularities: " << this->MaxSingularities << "\n";
  os << indent << "TargetAreaDistortion: " << this->TargetAreaDistortion << "\n";
  os << indent << "ConeSeparation: " << this->ConeSeparation << "\n";
  os << indent << "AreaBalance: " << this->AreaBalance << "\n";
  os << indent << "UseInputCones: " << this->UseInputCones << "\n";
  os << indent << "ComputeHausdorff: " << this->ComputeHausdorff << "\n";
}
