#include "vtkQuadFromFoliation.h"

#include "MeshValidation.h"
#include "QuadMeshing.h"
#include "SurfaceDistance.h"
#include "cmMeshConversion.h"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkIntArray.h>
#include <vtkMeshQuality.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>

vtkStandardNewMacro(vtkQuadFromFoliation);

vtkQuadFromFoliation::vtkQuadFromFoliation()
{
  this->SetNumberOfInputPorts(1);
  this->SetNumberOfOutputPorts(2);
}

vtkQuadFromFoliation::~vtkQuadFromFoliation() = default;

void vtkQuadFromFoliation::SetClassPeriods(const std::vector<int>& periods)
{
  if (periods != this->ClassPeriods)
  {
    this->ClassPeriods = periods;
    this->Modified();
  }
}

void vtkQuadFromFoliation::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "TargetEdgeLength: " << this->TargetEdgeLength << "\n";
  os << indent << "TargetQuadCount: " << this->TargetQuadCount << "\n";
  os << indent << "EvenLeaves: " << this->EvenLeaves << "\n";
  os << indent << "ComputeHausdorff: " << this->ComputeHausdorff << "\n";
  os << indent << "ClassPeriods:";
  for (int p : this->ClassPeriods)
  {
    os << " " << p;
  }
  os << (this->ClassPeriods.empty() ? " (default: 0 on a_i, 1 on b_i)\n" : "\n");
}

int vtkQuadFromFoliation::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  return 1;
}

namespace
{

double MillisecondsSince(std::chrono::steady_clock::time_point start)
{
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

vtkSmartPointer<vtkIntArray> IntArray(const char* name, vtkIdType tuples, int components = 1)
{
  auto array = vtkSmartPointer<vtkIntArray>::New();
  array->SetName(name);
  array->SetNumberOfComponents(components);
  array->SetNumberOfTuples(tuples);
  return array;
}

} // namespace

int vtkQuadFromFoliation::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0]);
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  vtkPolyData* edgesOutput = vtkPolyData::GetData(outputVector, 1);
  this->InvalidInput = true;
  this->Result.reset();

  cm::SurfaceMesh mesh;
  cm::ValidationReport report;
  std::string error;
  if (!cm::ToValidSurface(input, cm::ValidationOptions(), mesh, report, error))
  {
    vtkErrorMacro(<< "vtkQuadFromFoliation: " << error);
    return 0;
  }
  if (report.Summary.Genus() < 1)
  {
    vtkErrorMacro(<< "vtkQuadFromFoliation: surface has genus 0: it carries no holomorphic 1-form, hence no "
                     "orientable Strebel differential (genus 0 is not supported yet)");
    return 0;
  }
  if (!this->ClassPeriods.empty() && static_cast<int>(this->ClassPeriods.size()) != 2 * report.Summary.Genus())
  {
    vtkErrorMacro(<< "vtkQuadFromFoliation: ClassPeriods has " << this->ClassPeriods.size()
                  << " entries; a genus-" << report.Summary.Genus() << " surface needs "
                  << 2 * report.Summary.Genus());
    return 0;
  }
  this->InvalidInput = false;
  this->UpdateProgress(0.05);

  cm::QuadMeshingOptions options;
  options.TargetEdgeLength = this->TargetEdgeLength;
  options.TargetQuadCount = this->TargetQuadCount;
  options.EvenLeaves = this->EvenLeaves;
  options.ClassPeriods = this->ClassPeriods;
  auto result = std::make_unique<cm::QuadMeshingResult>();
  if (!cm::QuadMeshFromSurface(mesh, *report.Topology, options, *result, error))
  {
    vtkErrorMacro(<< "vtkQuadFromFoliation: " << error);
    return 0;
  }
  this->FormsMs = result->FormsMs;
  this->GridMapMs = result->GridMapMs;
  this->ExtractionMs = result->ExtractionMs;
  this->UpdateProgress(0.8);
  const auto qualityStart = std::chrono::steady_clock::now();
  const cm::QuadMesh& quads = result->Quads;
  const vtkIdType numPoints = static_cast<vtkIdType>(quads.Points.size());
  const vtkIdType numQuads = static_cast<vtkIdType>(quads.Quads.size());

  // Output 0: the quads.
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(numPoints);
  for (vtkIdType p = 0; p < numPoints; ++p)
  {
    points->SetPoint(p, quads.Points[p].data());
  }
  vtkNew<vtkCellArray> polys;
  polys->AllocateExact(numQuads, 4 * numQuads);
  for (const auto& q : quads.Quads)
  {
    const vtkIdType ids[4] = { q[0], q[1], q[2], q[3] };
    polys->InsertNextCell(4, ids);
  }
  auto quadMesh = vtkSmartPointer<vtkPolyData>::New();
  quadMesh->SetPoints(points);
  quadMesh->SetPolys(polys);
  auto valence = IntArray("Valence", numPoints), singular = IntArray("Singular", numPoints);
  std::map<int, int> singularCounts;
  for (vtkIdType p = 0; p < numPoints; ++p)
  {
    valence->SetValue(p, quads.Valence[p]);
    singular->SetValue(p, quads.Valence[p] != 4 ? 1 : 0);
    if (quads.Valence[p] != 4)
    {
      ++singularCounts[quads.Valence[p]];
    }
  }
  quadMesh->GetPointData()->AddArray(valence);
  quadMesh->GetPointData()->AddArray(singular);
  vtkDataArray* inputCylinder = input->GetCellData()->GetArray("CylinderId");
  if (!inputCylinder)
  {
    inputCylinder = input->GetCellData()->GetArray("Cylinder"); // vtkStrebelDifferential's name
  }
  auto cylinder = IntArray("CylinderId", numQuads);
  for (vtkIdType q = 0; q < numQuads; ++q)
  {
    const int f = quads.QuadFace[q];
    cylinder->SetValue(q, inputCylinder ? static_cast<int>(inputCylinder->GetComponent(f, 0)) : 0);
  }
  quadMesh->GetCellData()->AddArray(cylinder);

  // Scaled Jacobian (vtkMeshQuality).
  vtkNew<vtkMeshQuality> quality;
  quality->SetInputData(quadMesh);
  quality->SetQuadQualityMeasureToScaledJacobian();
  quality->Update();
  vtkDataArray* jacobian = quality->GetOutput()->GetCellData()->GetArray("Quality");
  double minJacobian = 1.0, sumJacobian = 0.0;
  int folded = 0;
  auto jacobianArray = vtkSmartPointer<vtkDoubleArray>::New();
  jacobianArray->SetName("ScaledJacobian");
  jacobianArray->SetNumberOfTuples(numQuads);
  for (vtkIdType q = 0; q < numQuads; ++q)
  {
    const double j = jacobian ? jacobian->GetComponent(q, 0) : 0.0;
    jacobianArray->SetValue(q, j);
    minJacobian = std::min(minJacobian, j);
    sumJacobian += j;
    if (!(j > 0.0))
    {
      ++folded;
    }
  }
  quadMesh->GetCellData()->AddArray(jacobianArray);
  const double meanJacobian = numQuads > 0 ? sumJacobian / numQuads : 0.0;

  // Bounding-box diagonal of the input (the unit of the relative figures).
  double bounds[6];
  input->GetBounds(bounds);
  const double diagonal =
    std::sqrt((bounds[1] - bounds[0]) * (bounds[1] - bounds[0]) + (bounds[3] - bounds[2]) * (bounds[3] - bounds[2]) +
      (bounds[5] - bounds[4]) * (bounds[5] - bounds[4]));
  // Quad sizes: the largest diagonal, and the quads whose larger diagonal exceeds 5 target edge lengths (the
  // grid map's quads are s / |ω| across, so they grow where |ω| is small).
  const double targetEdge = this->TargetEdgeLength > 0.0
    ? this->TargetEdgeLength
    : std::sqrt(result->SurfaceArea / std::max(1, this->TargetQuadCount));
  double maxQuadDiameter = 0.0;
  int oversized = 0;
  for (const auto& q : quads.Quads)
  {
    const double d = std::max(
      (quads.Points[q[0]] - quads.Points[q[2]]).norm(), (quads.Points[q[1]] - quads.Points[q[3]]).norm());
    maxQuadDiameter = std::max(maxQuadDiameter, d);
    oversized += d > 5.0 * targetEdge ? 1 : 0;
  }

  // Hausdorff distance, both directions: quad edge midpoints and centroids to the input surface (the quad
  // vertices lie on it by construction); input vertices to the quad mesh (its quads split into two triangles).
  double hausdorff = -1.0, forward = -1.0, backward = -1.0;
  Eigen::Vector3d forwardWhere = Eigen::Vector3d::Zero(), backwardWhere = Eigen::Vector3d::Zero();
  if (this->ComputeHausdorff && numQuads > 0)
  {
    std::vector<Eigen::Vector3d> samples;
    samples.reserve(quads.Edges.size() + quads.Quads.size());
    for (const auto& e : quads.Edges)
    {
      samples.push_back(0.5 * (quads.Points[e[0]] + quads.Points[e[1]]));
    }
    for (const auto& q : quads.Quads)
    {
      samples.push_back(
        0.25 * (quads.Points[q[0]] + quads.Points[q[1]] + quads.Points[q[2]] + quads.Points[q[3]]));
    }
    std::vector<std::array<int, 3>> inputTriangles(mesh.NumberOfFaces());
    for (int f = 0; f < mesh.NumberOfFaces(); ++f)
    {
      inputTriangles[f] = cm::Triangle(mesh, f);
    }
    int where = -1;
    const cm::TriangleGrid toInput(mesh.Points, inputTriangles);
    forward = cm::MaxDistance(toInput, samples, where);
    if (where >= 0)
    {
      forwardWhere = samples[where];
    }
    // The quads as two triangles each (a closest point on a non-planar quad is only approximate).
    std::vector<std::array<int, 3>> quadTriangles;
    quadTriangles.reserve(2 * quads.Quads.size());
    for (const auto& q : quads.Quads)
    {
      quadTriangles.push_back({ q[0], q[1], q[2] });
      quadTriangles.push_back({ q[0], q[2], q[3] });
    }
    const cm::TriangleGrid toQuads(quads.Points, quadTriangles);
    backward = cm::MaxDistance(toQuads, mesh.Points, where);
    if (where >= 0)
    {
      backwardWhere = mesh.Points[where];
    }
    if (diagonal > 0.0)
    {
      forward /= diagonal;
      backward /= diagonal;
    }
    hausdorff = std::max(forward, backward);
  }

  output->ShallowCopy(quadMesh);
  vtkFieldData* fd = output->GetFieldData();
  const cm::QuadMeshCheck& check = result->Check;
  cm::SetFieldValue(fd, "Genus", report.Summary.Genus());
  cm::SetFieldValue(fd, "QuadCount", static_cast<int>(numQuads));
  std::vector<double> counts;
  for (const auto& [k, n] : singularCounts)
  {
    counts.push_back(k);
    counts.push_back(n);
  }
  cm::SetFieldArray(fd, "SingularVertexCounts", 2, counts);
  cm::SetFieldValue(fd, "GaussBonnetResidual", check.GaussBonnetResidual);
  cm::SetFieldValue(fd, "ClosedManifold", check.ClosedManifold ? 1 : 0);
  cm::SetFieldValue(fd, "Colorable", check.Colorable ? 1 : 0);
  cm::SetFieldValue(fd, "MinScaledJacobian", minJacobian);
  cm::SetFieldValue(fd, "MeanScaledJacobian", meanJacobian);
  cm::SetFieldValue(fd, "FoldedQuads", folded);
  cm::SetFieldValue(fd, "HausdorffRelative", hausdorff);
  cm::SetFieldValue(fd, "HausdorffQuadToInputRelative", forward);
  cm::SetFieldValue(fd, "HausdorffInputToQuadRelative", backward);
  cm::SetFieldArray(fd, "HausdorffQuadToInputPoint", 3, { forwardWhere[0], forwardWhere[1], forwardWhere[2] });
  cm::SetFieldArray(fd, "HausdorffInputToQuadPoint", 3, { backwardWhere[0], backwardWhere[1], backwardWhere[2] });
  cm::SetFieldValue(fd, "MaxQuadDiameterRelative", diagonal > 0.0 ? maxQuadDiameter / diagonal : 0.0);
  cm::SetFieldValue(fd, "OversizedQuads", oversized);
  cm::SetFieldArray(fd, "GridScale", 2, { result->Map.ScaleU, result->Map.ScaleV });
  std::vector<double> classPeriods;
  const int g = report.Summary.Genus();
  for (int i = 0; i < 2 * g; ++i)
  {
    classPeriods.push_back(result->ClassPeriods.empty() ? (i < g ? 0.0 : 1.0) : result->ClassPeriods[i]);
  }
  cm::SetFieldArray(fd, "ClassPeriods", 1, classPeriods);

  // Output 1: the edges with their colour.
  vtkNew<vtkCellArray> lines;
  lines->AllocateExact(static_cast<vtkIdType>(quads.Edges.size()), 2 * static_cast<vtkIdType>(quads.Edges.size()));
  auto color = IntArray("Color", static_cast<vtkIdType>(quads.Edges.size()));
  for (size_t e = 0; e < quads.Edges.size(); ++e)
  {
    const vtkIdType ids[2] = { quads.Edges[e][0], quads.Edges[e][1] };
    lines->InsertNextCell(2, ids);
    color->SetValue(static_cast<vtkIdType>(e), quads.EdgeColor[e]);
  }
  edgesOutput->SetPoints(points);
  edgesOutput->SetLines(lines);
  edgesOutput->GetCellData()->AddArray(color);
  this->QualityMs = MillisecondsSince(qualityStart);
  this->Result = std::move(result);
  this->UpdateProgress(1.0);
  return 1;
}
