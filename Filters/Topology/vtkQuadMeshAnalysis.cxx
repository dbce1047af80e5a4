#include "vtkQuadMeshAnalysis.h"

#include "QuadMeshAnalysis.h"
#include "cmMeshConversion.h"

#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkIntArray.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>

#include <exception>

vtkStandardNewMacro(vtkQuadMeshAnalysis);

vtkQuadMeshAnalysis::vtkQuadMeshAnalysis() = default;
vtkQuadMeshAnalysis::~vtkQuadMeshAnalysis() = default;

void vtkQuadMeshAnalysis::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "ComputeAbelJacobi: " << (this->ComputeAbelJacobi ? "On" : "Off") << "\n";
  os << indent << "Form: " << this->Form << "\n";
  os << indent << "RefineZeros: " << (this->RefineZeros ? "On" : "Off") << "\n";
  os << indent << "ChartRings: " << this->ChartRings << "\n";
  os << indent << "FitDegree: " << this->FitDegree << "\n";
  os << indent << "Subdivision: " << this->Subdivision << "\n";
  os << indent << "GradeCones: " << (this->GradeCones ? "On" : "Off") << "\n";
  os << indent << "GradingRadius: " << this->GradingRadius << "\n";
  os << indent << "GradingMinimumSize: " << this->GradingMinimumSize << "\n";
  os << indent << "GaussBonnetResidual: " << this->GaussBonnetResidual << "\n";
  os << indent << "Colorable: " << this->Colorable << "\n";
  os << indent << "Bipartite: " << this->Bipartite << "\n";
  os << indent << "AbelJacobiResidual: " << this->AbelJacobiResidual << "\n";
  os << indent << "InputWasInvalid: " << this->InputWasInvalid << "\n";
}

namespace
{

template <typename T>
void AddPointArray(vtkPointData* pd, const char* name, const std::vector<T>& values)
{
  if constexpr (std::is_floating_point_v<T>)
  {
    vtkNew<vtkDoubleArray> array;
    array->SetName(name);
    array->SetNumberOfTuples(static_cast<vtkIdType>(values.size()));
    for (size_t i = 0; i < values.size(); ++i)
    {
      array->SetValue(static_cast<vtkIdType>(i), values[i]);
    }
    pd->AddArray(array);
  }
  else
  {
    vtkNew<vtkIntArray> array;
    array->SetName(name);
    array->SetNumberOfTuples(static_cast<vtkIdType>(values.size()));
    for (size_t i = 0; i < values.size(); ++i)
    {
      array->SetValue(static_cast<vtkIdType>(i), static_cast<int>(values[i]));
    }
    pd->AddArray(array);
  }
}

} // namespace

int vtkQuadMeshAnalysis::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0]);
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  this->InputWasInvalid = 1;
  this->AbelJacobiResidual = -1.0;
  this->Result.reset();

  cm::SurfaceMesh mesh;
  std::string error;
  if (!cm::FromPolyData(input, mesh, error))
  {
    vtkErrorMacro(<< "vtkQuadMeshAnalysis: " << error);
    return 0;
  }
  cm::QuadAnalysisOptions options;
  options.ComputeAbelJacobi = this->ComputeAbelJacobi != 0;
  options.Form = this->Form;
  options.RefineZeros = this->RefineZeros != 0;
  options.ChartRings = this->ChartRings;
  options.FitDegree = this->FitDegree;
  options.Subdivision = this->Subdivision;
  options.GradeCones = this->GradeCones != 0;
  options.GradingRadius = this->GradingRadius;
  options.GradingMinimumSize = this->GradingMinimumSize;
  auto result = std::make_unique<cm::QuadMeshAnalysisResult>();
  try
  {
    if (!cm::AnalyzeQuadMesh(mesh, options, *result, error))
    {
      vtkErrorMacro(<< "vtkQuadMeshAnalysis: not a valid quad mesh: " << error);
      return 0;
    }
  }
  catch (const std::exception& failure)
  {
    this->InputWasInvalid = 0;
    vtkErrorMacro(<< "vtkQuadMeshAnalysis: internal error: " << failure.what());
    return 0;
  }
  this->UpdateProgress(0.9);

  output->ShallowCopy(input);
  vtkPointData* pd = output->GetPointData();
  AddPointArray(pd, "Valence", result->Valence);
  AddPointArray(pd, "IncidentQuads", result->IncidentQuads);
  AddPointArray(pd, "Curvature", result->Curvature);
  AddPointArray(pd, "Singular", result->Index);
  AddPointArray(pd, "CornerType", result->CornerType);
  AddPointArray(pd, "VertexColor", result->VertexColor);

  vtkFieldData* fd = output->GetFieldData();
  cm::SetFieldValue(fd, "GaussBonnetResidual", result->GaussBonnetResidual);
  cm::SetFieldValue(fd, "Colorable", result->Colorable ? 1 : 0);
  cm::SetFieldValue(fd, "Bipartite", result->Bipartite ? 1 : 0);
  cm::SetFieldValue(fd, "EulerCharacteristic", result->EulerCharacteristic);
  cm::SetFieldValue(fd, "Genus", result->Genus);
  std::vector<double> histogram;
  for (const auto& [valence, count] : result->ValenceHistogram)
  {
    histogram.push_back(valence);
    histogram.push_back(count);
  }
  cm::SetFieldArray(fd, "ValenceHistogram", 2, histogram);
  std::vector<double> regions;
  for (const cm::BoundaryRegionResult& r : result->BoundaryRegions)
  {
    regions.insert(regions.end(),
      { double(r.Component), double(r.EulerCharacteristic), double(r.BoundaryLoops), double(r.Predicted),
        double(r.Found), double(r.BoundaryIndexSum), r.Holds() ? 1.0 : 0.0 });
  }
  cm::SetFieldArray(fd, "BoundaryFormula", 7, regions);
  if (auto* array = vtkDoubleArray::SafeDownCast(fd->GetAbstractArray("BoundaryFormula")))
  {
    const char* names[7] = { "Component", "EulerCharacteristic", "BoundaryLoops", "Predicted", "Found",
      "BoundaryIndexSum", "Holds" };
    for (int c = 0; c < 7; ++c)
    {
      array->SetComponentName(c, names[c]);
    }
  }
  const cm::AbelJacobiResult& aj = result->AbelJacobi;
  if (aj.Computed)
  {
    cm::SetFieldValue(fd, "AbelJacobiResidual", aj.Residual);
    cm::SetFieldValue(fd, "AbelJacobiVertexResidual", aj.VertexResidual);
    cm::SetFieldString(fd, "AbelJacobiForm", aj.FormName);
    std::vector<double> reduced;
    for (int i = 0; i < aj.Reduced.size(); ++i)
    {
      reduced.push_back(aj.Reduced(i).real());
      reduced.push_back(aj.Reduced(i).imag());
    }
    cm::SetFieldArray(fd, "AbelJacobiReduced", 2, reduced);
    cm::SetFieldValue(fd, "AbelJacobiSolverVertices", aj.SolverVertices);
    cm::SetFieldValue(fd, "AbelJacobiTranslationSurface", aj.TranslationSurface ? 1 : 0);
    cm::SetFieldString(fd, "AbelJacobiStatus", "computed");
    this->AbelJacobiResidual = aj.Residual;
  }
  else
  {
    cm::SetFieldString(fd, "AbelJacobiStatus", aj.Reason);
  }
  this->GaussBonnetResidual = result->GaussBonnetResidual;
  this->Colorable = result->Colorable ? 1 : 0;
  this->Bipartite = result->Bipartite ? 1 : 0;
  this->InputWasInvalid = -1;
  this->Result = std::move(result);
  this->UpdateProgress(1.0);
  return 1;
}
