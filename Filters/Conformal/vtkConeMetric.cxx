#include "vtkConeMetric.h"

#include "ConeMetric.h"
#include "ConePlacement.h"
#include "MeshValidation.h"
#include "cmMeshConversion.h"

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
#include <vtkStringArray.h>

#include <cmath>
#include <map>
#include <sstream>

vtkStandardNewMacro(vtkConeMetric);

vtkConeMetric::vtkConeMetric()
{
  this->SetNumberOfOutputPorts(2);
  this->SetConeValenceArrayName("ConeValence");
}

vtkConeMetric::~vtkConeMetric()
{
  this->SetConeValenceArrayName(nullptr);
}

void vtkConeMetric::AddCone(vtkIdType pointId, int valence)
{
  this->Cones.emplace_back(pointId, valence);
  this->Modified();
}

void vtkConeMetric::RemoveAllCones()
{
  this->Cones.clear();
  this->Modified();
}

namespace
{

// The divisor from the valence array (0 and the regular valences are not cones) and the cones added by id.
bool CollectCones(vtkPolyData* input, const char* arrayName, const std::vector<std::pair<vtkIdType, int>>& added,
  const cm::MeshTopology& topology, std::vector<cm::Cone>& cones, std::string& error)
{
  std::map<vtkIdType, int> valence;
  std::vector<std::pair<int, int>> read;
  if (!cm::ReadValenceArray(input, arrayName, topology, read, error))
  {
    return false;
  }
  for (const auto& [id, k] : read)
  {
    valence[id] = k;
  }
  for (const auto& [id, k] : added)
  {
    if (id < 0 || id >= topology.NumberOfVertices())
    {
      error = "cone at point " + std::to_string(id) + ": the surface has " +
        std::to_string(topology.NumberOfVertices()) + " points";
      return false;
    }
    valence[id] = k;
  }
  for (const auto& [id, k] : valence)
  {
    cones.push_back({ static_cast<int>(id), k });
  }
  return true;
}

void WriteOutput(const cm::ConeMetric& metric, vtkPolyData* output)
{
  const vtkIdType n = static_cast<vtkIdType>(metric.U.size());
  vtkNew<vtkDoubleArray> factor, area;
  factor->SetName("ConformalFactor");
  area->SetName("AreaFactor");
  vtkNew<vtkIntArray> valence;
  valence->SetName("ConeValence");
  factor->SetNumberOfTuples(n);
  area->SetNumberOfTuples(n);
  valence->SetNumberOfTuples(n);
  for (vtkIdType i = 0; i < n; ++i)
  {
    factor->SetValue(i, metric.U[i]);
    area->SetValue(i, std::exp(2.0 * metric.U[i]));
    valence->SetValue(i, metric.Valence[i]);
  }
  output->GetPointData()->RemoveArray("ConeValence");
  output->GetPointData()->AddArray(factor);
  output->GetPointData()->AddArray(area);
  output->GetPointData()->AddArray(valence);
  vtkFieldData* fd = output->GetFieldData();
  cm::SetFieldValue(fd, "CurvatureError", metric.CurvatureError);
  cm::SetFieldValue(fd, "NewtonIterations", metric.Iterations);
  cm::SetFieldValue(fd, "PtolemyFlips", static_cast<double>(metric.Flips));
  cm::SetFieldValue(fd, "DivisorIndex", metric.DivisorIndex);
  cm::SetFieldValue(fd, "LogAreaFactorSpread", metric.LogAreaFactorSpread);
  if (!metric.Holonomy.empty())
  {
    std::vector<double> rotation;
    std::string names;
    for (const cm::LoopHolonomy& loop : metric.Holonomy)
    {
      rotation.push_back(loop.Rotation);
      names += (names.empty() ? "" : " ") + loop.Name;
    }
    cm::SetFieldArray(fd, "HolonomyRotation", 1, rotation);
    cm::SetFieldString(fd, "HolonomyLoops", names);
    cm::SetFieldValue(fd, "MaxHolonomyDeviation", metric.MaxHolonomyDeviation);
  }
  if (metric.AbelJacobiComputed)
  {
    cm::SetFieldValue(fd, "AbelJacobiResidual", metric.AbelJacobiResidual);
    if (!metric.Holonomy.empty())
    {
      cm::SetFieldValue(fd, "HolonomyResidual", metric.HolonomyResidual);
    }
    std::vector<double> value;
    for (Eigen::Index i = 0; i < metric.AbelJacobiValue.size(); ++i)
    {
      value.push_back(metric.AbelJacobiValue[i].real());
      value.push_back(metric.AbelJacobiValue[i].imag());
    }
    cm::SetFieldArray(fd, "AbelJacobiValue", 2, value);
  }
  else
  {
    cm::SetFieldString(fd, "AbelJacobiReason", metric.AbelJacobiReason);
  }
}

// The canonical loops as polylines of input points, with their names and rotations.
void WriteLoops(const cm::ConeMetric& metric, vtkPolyData* input, vtkPolyData* loops)
{
  vtkNew<vtkPoints> points;
  vtkNew<vtkCellArray> lines;
  vtkNew<vtkStringArray> names;
  names->SetName("LoopName");
  vtkNew<vtkIntArray> indices;
  indices->SetName("LoopIndex");
  vtkNew<vtkDoubleArray> rotations;
  rotations->SetName("HolonomyRotation");
  for (size_t i = 0; i < metric.Holonomy.size(); ++i)
  {
    const cm::LoopHolonomy& loop = metric.Holonomy[i];
    lines->InsertNextCell(static_cast<vtkIdType>(loop.Walk.size() + 1));
    for (size_t k = 0; k <= loop.Walk.size(); ++k)
    {
      lines->InsertCellPoint(points->InsertNextPoint(input->GetPoint(loop.Walk[k % loop.Walk.size()])));
    }
    names->InsertNextValue(loop.Name);
    indices->InsertNextValue(static_cast<int>(i));
    rotations->InsertNextValue(loop.Rotation);
  }
  loops->SetPoints(points);
  loops->SetLines(lines);
  loops->GetCellData()->AddArray(names);
  loops->GetCellData()->AddArray(indices);
  loops->GetCellData()->AddArray(rotations);
}

// "no quad mesh has these cones: ..." naming the loop that rotates most.
std::string HolonomyMessage(const cm::ConeMetric& metric)
{
  const cm::LoopHolonomy* worst = &metric.Holonomy.front();
  for (const cm::LoopHolonomy& loop : metric.Holonomy)
  {
    worst = std::abs(loop.Rotation) > std::abs(worst->Rotation) ? &loop : worst;
  }
  std::ostringstream message;
  message << "no quad mesh has these cones: parallel transport around the canonical loop " << worst->Name
          << " rotates by " << worst->Rotation << " rad away from a multiple of pi/2 (seed 001's holonomy "
          << "condition)";
  if (metric.AbelJacobiComputed)
  {
    message << "; the divisor's Abel-Jacobi residual is " << metric.HolonomyResidual
            << " (0 is needed; from the zeros of a form at vertices: " << metric.AbelJacobiResidual << ")";
  }
  return message.str();
}

} // namespace

int vtkConeMetric::RequestData(vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0]);
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  this->Result.reset();
  this->InvalidInput = true; // until the input and the divisor have passed every check

  cm::SurfaceMesh mesh;
  cm::NormalizedFrame frame; // u is scale free; the normalized frame keeps the numbers near 1
  cm::ValidationReport report;
  std::string error;
  cm::ValidationOptions validation;
  validation.RequireClosed = false; // boundary vertices take valences too (straight sides, corners)
  if (!cm::ToValidSurface(input, validation, mesh, report, error, &frame))
  {
    vtkErrorMacro(<< "vtkConeMetric: " << error);
    return 0;
  }
  for (const cm::MeshProblem& warning : report.Problems)
  {
    if (warning.Kind != cm::ProblemKind::OpenSurface) // a boundary is welcome here
    {
      vtkWarningMacro(<< warning.Message);
    }
  }
  auto metric = std::make_unique<cm::ConeMetric>();
  bool placed = false;
  if (!this->ComputeMetric(input, mesh, *report.Topology, *metric, placed, error))
  {
    vtkErrorMacro(<< "vtkConeMetric: " << error);
    return 0;
  }
  if (!metric->Holonomy.empty() && metric->MaxHolonomyDeviation > this->HolonomyTolerance)
  {
    if (this->RequireQuadHolonomy && !placed)
    {
      vtkErrorMacro(<< "vtkConeMetric: " << HolonomyMessage(*metric));
      return 0;
    }
    vtkWarningMacro(<< "vtkConeMetric: " << HolonomyMessage(*metric));
  }
  this->InvalidInput = false;
  output->ShallowCopy(input);
  WriteOutput(*metric, output);
  WriteLoops(*metric, input, vtkPolyData::GetData(outputVector, 1));
  if (placed)
  {
    cm::SetFieldValue(output->GetFieldData(), "AreaSpread", this->AreaSpread);
  }
  this->Result = std::move(metric);
  return 1;
}

bool vtkConeMetric::ComputeMetric(vtkPolyData* input, const cm::SurfaceMesh& mesh, const cm::MeshTopology& topology,
  cm::ConeMetric& metric, bool& placed, std::string& error)
{
  cm::ConeMetricOptions options;
  options.Tolerance = this->Tolerance;
  options.MaxIterations = this->MaxIterations;
  placed = this->PlaceCones;
  if (placed)
  {
    cm::ConePlacementOptions placement;
    placement.Metric = options;
    placement.MaxSingularities = this->MaxSingularities;
    placement.TargetAreaDistortion = this->TargetAreaDistortion;
    placement.HolonomyTolerance = this->HolonomyTolerance;
    cm::ConePlacement result;
    if (!cm::PlaceCones(mesh, topology, placement, result, error))
    {
      this->InvalidInput = !topology.BoundaryLoops().empty();
      return false;
    }
    this->AreaSpread = result.Spread;
    metric = std::move(result.Metric);
    return true;
  }
  std::vector<cm::Cone> cones;
  if (!CollectCones(input, this->ConeValenceArrayName, this->Cones, topology, cones, error))
  {
    return false;
  }
  if (!cm::ComputeConeMetric(mesh, topology, cones, options, metric, error))
  {
    this->InvalidInput = metric.InvalidInput;
    return false;
  }
  return true;
}

void vtkConeMetric::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Cones: " << this->Cones.size() << "\n";
  os << indent << "ConeValenceArrayName: " << (this->ConeValenceArrayName ? this->ConeValenceArrayName : "(none)")
     << "\n";
  os << indent << "Tolerance: " << this->Tolerance << "\n";
  os << indent << "MaxIterations: " << this->MaxIterations << "\n";
  os << indent << "RequireQuadHolonomy: " << this->RequireQuadHolonomy << "\n";
  os << indent << "HolonomyTolerance: " << this->HolonomyTolerance << "\n";
  os << indent << "PlaceCones: " << this->PlaceCones << "\n";
  os << indent << "MaxSingularities: " << this->MaxSingularities << "\n";
  os << indent << "TargetAreaDistortion: " << this->TargetAreaDistortion << "\n";
}
