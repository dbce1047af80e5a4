#include "vtkHexExistenceCheck.h"

#include "HexExistence.h"
#include "MeshTopology.h"
#include "cmMeshConversion.h"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkFieldData.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkIntArray.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>

#include <exception>

vtkStandardNewMacro(vtkHexExistenceCheck);

vtkHexExistenceCheck::vtkHexExistenceCheck()
{
  this->SetNumberOfInputPorts(1);
  this->SetNumberOfOutputPorts(2);
  this->SetTetGenSwitches("pYQ");
}

vtkHexExistenceCheck::~vtkHexExistenceCheck()
{
  this->SetTetGenSwitches(nullptr);
}

const char* vtkHexExistenceCheck::GetMethodAsString()
{
  switch (this->Method)
  {
    case Homology: return "homology";
    case Both: return "both";
    default: return "linking";
  }
}

void vtkHexExistenceCheck::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Method: " << this->GetMethodAsString() << "\n";
  os << indent << "DetectSelfIntersections: " << (this->DetectSelfIntersections ? "On" : "Off") << "\n";
  os << indent << "TetGenSelfIntersectionCheck: " << (this->TetGenSelfIntersectionCheck ? "On" : "Off") << "\n";
  os << indent << "TetGenSwitches: " << (this->TetGenSwitches ? this->TetGenSwitches : "(none)") << "\n";
  os << indent << "PushOffFraction: " << this->PushOffFraction << "\n";
  os << indent << "ShortenWitness: " << (this->ShortenWitness ? "On" : "Off") << "\n";
  os << indent << "AdmitsHexMesh: " << this->AdmitsHexMesh << "\n";
  os << indent << "Reason: " << this->Reason << "\n";
  os << indent << "InputWasInvalid: " << this->InputWasInvalid << "\n";
}

namespace
{

vtkSmartPointer<vtkIntArray> IntArray(const char* name, vtkIdType tuples, int value = 0)
{
  auto array = vtkSmartPointer<vtkIntArray>::New();
  array->SetName(name);
  array->SetNumberOfTuples(tuples);
  array->FillValue(value);
  return array;
}

} // namespace

int vtkHexExistenceCheck::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0]);
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  vtkPolyData* loopsOutput = vtkPolyData::GetData(outputVector, 1);
  this->AdmitsHexMesh = -1;
  this->InputWasInvalid = 1;
  this->Reason.clear();
  this->Result.reset();

  cm::SurfaceMesh mesh;
  std::string error;
  if (!cm::FromPolyData(input, mesh, error))
  {
    vtkErrorMacro(<< "vtkHexExistenceCheck: " << error);
    return 0;
  }
  cm::HexCheckOptions options;
  options.Method = static_cast<cm::HexCheckMethod>(this->Method);
  options.DetectSelfIntersections = this->DetectSelfIntersections != 0;
  options.TetGenSelfIntersectionCheck = this->TetGenSelfIntersectionCheck != 0;
  options.TetGenSwitches = this->TetGenSwitches ? this->TetGenSwitches : "pYQ";
  options.PushOffFraction = this->PushOffFraction;
  options.ShortenWitness = this->ShortenWitness != 0;
  options.Progress = [this](double done) { this->UpdateProgress(0.95 * done); };
  auto result = std::make_unique<cm::HexCheckResult>();
  try
  {
    *result = cm::CheckHexExistence(mesh, options);
  }
  catch (const cm::HexInputError& bad)
  {
    vtkErrorMacro(<< "vtkHexExistenceCheck: " << bad.what());
    return 0;
  }
  catch (const std::exception& failure)
  {
    this->InputWasInvalid = 0;
    vtkErrorMacro(<< "vtkHexExistenceCheck: internal error: " << failure.what());
    return 0;
  }
  for (const std::string& warning : result->Warnings)
  {
    vtkWarningMacro(<< "vtkHexExistenceCheck: " << warning);
  }

  // Output 0: the input with the verdict and helpers.
  output->ShallowCopy(input);
  vtkFieldData* fd = output->GetFieldData();
  cm::SetFieldValue(fd, "AdmitsHexMesh", result->AdmitsHexMesh ? 1 : 0);
  cm::SetFieldValue(fd, "QuadCount", result->Quads);
  cm::SetFieldString(fd, "Reason", result->Reason);
  cm::SetFieldValue(fd, "EvenQuadCount", result->EvenQuadCount ? 1 : 0);
  cm::SetFieldValue(fd, "Bipartite", result->Bipartite ? 1 : 0);
  cm::SetFieldValue(fd, "Colorable", result->Colorable ? 1 : 0);
  cm::SetFieldValue(fd, "BoundaryComponents", result->BoundaryComponents);
  cm::SetFieldValue(fd, "DomainComponents", result->Domain.DomainComponents);
  std::vector<double> genus(result->ComponentGenus.begin(), result->ComponentGenus.end());
  int totalGenus = 0;
  for (int g : result->ComponentGenus)
  {
    totalGenus += g;
  }
  cm::SetFieldArray(fd, "Genus", 1, genus);
  cm::SetFieldValue(fd, "TotalGenus", totalGenus);
  cm::SetFieldValue(fd, "HandleLoopCount", static_cast<int>(result->HandleCycles.size()));
  cm::SetFieldValue(fd, "WitnessLoop", result->Witness);
  cm::SetFieldString(fd, "Method", result->Method);
  if (result->LinkingMatrix.size() > 0)
  {
    std::vector<double> values;
    for (int i = 0; i < result->LinkingMatrix.rows(); ++i)
    {
      for (int j = 0; j < result->LinkingMatrix.cols(); ++j)
      {
        values.push_back(static_cast<double>(result->LinkingMatrix(i, j)));
      }
    }
    cm::SetFieldArray(fd, "LinkingMatrix", static_cast<int>(result->LinkingMatrix.cols()), values);
  }

  const vtkIdType numPoints = input->GetNumberOfPoints();
  const vtkIdType numCells = input->GetNumberOfCells();
  auto valence = IntArray("Valence", numPoints);
  auto color = IntArray("VertexColor", numPoints, -1);
  auto pointComponent = IntArray("BoundaryComponent", numPoints, -1);
  auto onWitness = IntArray("OnWitness", numPoints, 0);
  for (vtkIdType v = 0; v < numPoints; ++v)
  {
    valence->SetValue(v, result->Valence[v]);
    color->SetValue(v, result->VertexColor[v]);
  }
  auto cellComponent = IntArray("BoundaryComponent", numCells);
  auto cellDomain = IntArray("DomainComponent", numCells);
  {
    // FromPolyData keeps the order of the polygons, and the input holds polygons only: face f is cell f.
    const cm::MeshTopology topology(mesh.NumberOfPoints(), mesh.Faces);
    for (int f = 0; f < mesh.NumberOfFaces(); ++f)
    {
      const int c = topology.FaceComponent(f);
      cellComponent->SetValue(f, c);
      cellDomain->SetValue(f, result->Domain.ComponentDomain[c]);
      for (int k = 0; k < mesh.Faces.Degree(f); ++k)
      {
        pointComponent->SetValue(mesh.Faces.Vertex(f, k), c);
      }
    }
  }
  if (result->Witness >= 0)
  {
    for (const auto& walk : result->HandleCycles[result->Witness].Walks)
    {
      for (int v : walk)
      {
        onWitness->SetValue(v, 1);
      }
    }
  }
  output->GetPointData()->AddArray(valence);
  output->GetPointData()->AddArray(color);
  output->GetPointData()->AddArray(pointComponent);
  output->GetPointData()->AddArray(onWitness);
  output->GetCellData()->AddArray(cellComponent);
  output->GetCellData()->AddArray(cellDomain);

  // Output 1: the handle basis as closed polylines.
  loopsOutput->SetPoints(input->GetPoints());
  vtkNew<vtkCellArray> lines;
  auto handleIndex = IntArray("HandleLoop", 0);
  auto edgeCount = IntArray("EdgeCount", 0);
  auto odd = IntArray("Odd", 0);
  auto witness = IntArray("Witness", 0);
  for (int i = 0; i < static_cast<int>(result->HandleCycles.size()); ++i)
  {
    const cm::HandleCycle& cycle = result->HandleCycles[i];
    for (const auto& walk : cycle.Walks)
    {
      lines->InsertNextCell(static_cast<vtkIdType>(walk.size() + 1));
      for (int v : walk)
      {
        lines->InsertCellPoint(v);
      }
      lines->InsertCellPoint(walk.front());
      handleIndex->InsertNextValue(i);
      edgeCount->InsertNextValue(cycle.Edges);
      odd->InsertNextValue(cycle.Odd ? 1 : 0);
      witness->InsertNextValue(i == result->Witness ? 1 : 0);
    }
  }
  loopsOutput->SetLines(lines);
  loopsOutput->GetCellData()->AddArray(handleIndex);
  loopsOutput->GetCellData()->AddArray(edgeCount);
  loopsOutput->GetCellData()->AddArray(odd);
  loopsOutput->GetCellData()->AddArray(witness);
  cm::SetFieldValue(loopsOutput->GetFieldData(), "AdmitsHexMesh", result->AdmitsHexMesh ? 1 : 0);
  cm::SetFieldString(loopsOutput->GetFieldData(), "Reason", result->Reason);

  this->AdmitsHexMesh = result->AdmitsHexMesh ? 1 : 0;
  this->InputWasInvalid = -1;
  this->Reason = result->Reason;
  this->Result = std::move(result);
  this->UpdateProgress(1.0);
  return 1;
}
