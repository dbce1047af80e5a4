#include "vtkHolomorphicOneForm.h"

#include "DoubleCover.h"

#include "CotanOperators.h"
#include "HolomorphicForms.h"
#include "MeshValidation.h"
#include "cmMeshConversion.h"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkIdList.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkIntArray.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkTrivialProducer.h>

#include <algorithm>
#include <map>
#include <memory>

vtkStandardNewMacro(vtkHolomorphicOneForm);

vtkHolomorphicOneForm::vtkHolomorphicOneForm()
{
  this->SetNumberOfInputPorts(2);
  this->SetNumberOfOutputPorts(2);
}

vtkHolomorphicOneForm::~vtkHolomorphicOneForm() = default;

void vtkHolomorphicOneForm::SetCyclesData(vtkPolyData* cycles)
{
  this->SetInputData(1, cycles);
}

int vtkHolomorphicOneForm::FillInputPortInformation(int port, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  if (port == 1)
  {
    info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
  }
  return 1;
}

namespace
{

// Reads canonical cycles from closed polylines with VertexId / CycleKind / CycleIndex arrays.
bool ReadCycles(vtkPolyData* cycles, int numberOfPoints, std::vector<std::vector<int>>& out, std::string& error)
{
  vtkDataArray* vertexIds = cycles->GetPointData()->GetArray("VertexId");
  vtkDataArray* kinds = cycles->GetCellData()->GetArray("CycleKind");
  vtkDataArray* indices = cycles->GetCellData()->GetArray("CycleIndex");
  if (!vertexIds || !kinds || !indices)
  {
    error = "the cycles input needs point array VertexId and cell arrays CycleKind and CycleIndex (as written "
            "by output 1 of vtkHolomorphicOneForm)";
    return false;
  }
  std::map<std::pair<int, int>, std::vector<int>> byKey;
  vtkCellArray* lines = cycles->GetLines();
  vtkNew<vtkIdList> ids;
  lines->InitTraversal();
  for (vtkIdType cell = 0; lines->GetNextCell(ids); ++cell)
  {
    const vtkIdType cellId = cycles->GetNumberOfVerts() + cell;
    const int kind = static_cast<int>(kinds->GetComponent(cellId, 0));
    const int index = static_cast<int>(indices->GetComponent(cellId, 0));
    std::vector<int> walk;
    for (vtkIdType k = 0; k < ids->GetNumberOfIds(); ++k)
    {
      const int v = static_cast<int>(vertexIds->GetComponent(ids->GetId(k), 0));
      if (v < 0 || v >= numberOfPoints)
      {
        error = "cycle polyline " + std::to_string(cell) + " refers to vertex " + std::to_string(v) +
          ", outside the surface's " + std::to_string(numberOfPoints) + " points";
        return false;
      }
      walk.push_back(v);
    }
    if (walk.size() > 1 && walk.front() == walk.back())
    {
      walk.pop_back();
    }
    if (kind != 0 && kind != 1)
    {
      error = "cycle polyline " + std::to_string(cell) + " has CycleKind " + std::to_string(kind) +
        " (0 = a, 1 = b)";
      return false;
    }
    byKey[{ kind, index }] = walk;
  }
  const int g = static_cast<int>(byKey.size()) / 2;
  for (int kind = 0; kind < 2; ++kind)
  {
    for (int i = 0; i < g; ++i)
    {
      const auto it = byKey.find({ kind, i });
      if (it == byKey.end())
      {
        error = std::string("the cycles input lacks cycle ") + (kind == 0 ? "a" : "b") + std::to_string(i + 1);
        return false;
      }
      out.push_back(it->second);
    }
  }
  return true;
}

std::vector<double> ComplexRowMajor(const Eigen::MatrixXcd& m)
{
  std::vector<double> values;
  for (int r = 0; r < m.rows(); ++r)
  {
    for (int c = 0; c < m.cols(); ++c)
    {
      values.push_back(m(r, c).real());
      values.push_back(m(r, c).imag());
    }
  }
  return values;
}

} // namespace

int vtkHolomorphicOneForm::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0]);
  vtkPolyData* cyclesInput = vtkPolyData::GetData(inputVector[1]);
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  vtkPolyData* cyclesOutput = vtkPolyData::GetData(outputVector, 1);
  this->Genus = -1;
  this->InvalidInput = true; // until the input has passed every check
  this->Result.reset();
  this->Symmetric.reset();
  this->Summary.reset();

  cm::SurfaceMesh mesh; // in its normalized frame
  cm::NormalizedFrame frame;
  cm::ValidationReport report;
  std::string error;
  cm::ValidationOptions validation;
  validation.RequireClosed = false; // a surface with boundary gets the forms of its double
  if (!cm::ToValidSurface(input, validation, mesh, report, error, &frame))
  {
    vtkErrorMacro(<< "vtkHolomorphicOneForm: " << error);
    return 0;
  }
  for (const cm::MeshProblem& warning : report.Problems)
  {
    if (warning.Kind != cm::ProblemKind::OpenSurface)
    {
      vtkWarningMacro(<< warning.Message);
    }
  }
  this->Summary = std::make_unique<cm::SurfaceSummary>(report.Summary);
  // With boundary: the Schottky double (genus 2g + b − 1), on which the forms are computed; the surface is its
  // first sheet.
  const int loops = report.Summary.BoundaryLoops;
  std::unique_ptr<cm::DoubleCover> doubled;
  std::unique_ptr<cm::MeshTopology> doubledTopology;
  if (loops > 0)
  {
    doubled = std::make_unique<cm::DoubleCover>(cm::BuildDoubleCover(mesh, *report.Topology));
    doubledTopology = std::make_unique<cm::MeshTopology>(doubled->Mesh.NumberOfPoints(), doubled->Mesh.Faces);
  }
  const cm::SurfaceMesh& work = doubled ? doubled->Mesh : mesh;
  const cm::MeshTopology& workTopology = doubled ? *doubledTopology : *report.Topology;
  const int genus = workTopology.Genus();
  if (genus < 1)
  {
    vtkErrorMacro(<< (loops == 0
                         ? "vtkHolomorphicOneForm: surface has genus 0: a sphere carries no holomorphic 1-forms"
                         : "vtkHolomorphicOneForm: the surface is a disk (genus 0, 1 boundary loop): its double is a "
                           "sphere, which carries no holomorphic 1-forms"));
    return 0;
  }
  this->UpdateProgress(0.1);

  cm::HolomorphicFormsOptions options;
  options.HodgeStar = static_cast<cm::HodgeStarEstimate>(this->HodgeStar);
  if (cyclesInput && cyclesInput->GetNumberOfCells() > 0)
  {
    if (doubled)
    {
      vtkErrorMacro(<< "vtkHolomorphicOneForm: given cycles are not supported on a surface with boundary (the "
                       "forms live on its double)");
      return 0;
    }
    if (!ReadCycles(cyclesInput, mesh.NumberOfPoints(), options.CanonicalCycles, error))
    {
      vtkErrorMacro(<< "vtkHolomorphicOneForm: " << error);
      return 0;
    }
  }
  if (this->SelectedForm >= genus)
  {
    vtkErrorMacro(<< "vtkHolomorphicOneForm: SelectedForm " << this->SelectedForm << " is out of range: genus "
                  << genus << (doubled ? " (of the double)" : "") << " has forms 0.." << genus - 1);
    return 0;
  }
  // Failures from here on are bad given cycles or numerical trouble.
  this->InvalidInput = !options.CanonicalCycles.empty();
  auto result = std::make_unique<cm::HolomorphicForms>();
  if (!cm::ComputeHolomorphicForms(work, workTopology, options, *result, error))
  {
    vtkErrorMacro(<< "vtkHolomorphicOneForm: " << error);
    return 0;
  }
  std::unique_ptr<cm::SymmetricForms> symmetric;
  if (doubled && this->BoundaryAlignment != CANONICAL)
  {
    symmetric = std::make_unique<cm::SymmetricForms>();
    if (!cm::ComputeSymmetricForms(
          *doubled, workTopology, *result, report.Topology->BoundaryLoops(), *symmetric, error))
    {
      vtkErrorMacro(<< "vtkHolomorphicOneForm: " << error);
      return 0;
    }
    if (this->BoundaryAlignment == ORTHOGONAL)
    {
      const Eigen::MatrixXd re = symmetric->Real;
      symmetric->Real = -symmetric->Imag; // i (α + i *α) = −*α + i α
      symmetric->Imag = re;
    }
  }
  if (doubled)
  {
    // Cycles as walks on the input's vertices (the mirror sheet folded onto the first); the zeros on the surface.
    // Chord midpoints (InputVertex −1) are left out of the walks: their neighbours on the walk are the chord's ends.
    for (auto* cycles : { &result->ACycles, &result->BCycles })
    {
      for (std::vector<int>& walk : *cycles)
      {
        std::vector<int> folded;
        for (int v : walk)
        {
          if (doubled->InputVertex[v] >= 0)
          {
            folded.push_back(doubled->InputVertex[v]);
          }
        }
        walk = std::move(folded);
      }
    }
    auto foldZeros = [&](std::vector<std::vector<cm::Zero>>& perForm) {
      for (std::vector<cm::Zero>& zeros : perForm)
      {
        std::vector<cm::Zero> onSurface;
        for (cm::Zero z : zeros)
        {
          if (z.Vertex < doubled->FirstSheetVertices && doubled->InputVertex[z.Vertex] >= 0)
          {
            z.Vertex = doubled->InputVertex[z.Vertex];
            onSurface.push_back(z);
          }
        }
        zeros = std::move(onSurface);
      }
    };
    foldZeros(result->Zeros);
    if (symmetric)
    {
      foldZeros(symmetric->Zeros);
    }
  }
  this->InvalidInput = false;
  const int g = result->Genus;
  this->UpdateProgress(0.9);

  output->ShallowCopy(input);
  const int numFaces = mesh.NumberOfFaces();
  vtkNew<vtkDoubleArray> real, imag;
  real->SetName("HolomorphicFormReal");
  imag->SetName("HolomorphicFormImag");
  real->SetNumberOfComponents(3);
  imag->SetNumberOfComponents(3);
  real->SetNumberOfTuples(numFaces);
  imag->SetNumberOfTuples(numFaces);
  const Eigen::VectorXd re = (symmetric ? symmetric->Real : result->HolomorphicReal).col(this->SelectedForm);
  const Eigen::VectorXd im = (symmetric ? symmetric->Imag : result->HolomorphicImag).col(this->SelectedForm);
  const std::vector<std::vector<cm::Zero>>& formZeros = symmetric ? symmetric->Zeros : result->Zeros;
  // Per input face: the form's vector there (with boundary: the area-weighted mean over the first sheet's faces in
  // it, which differ from the input's only where a chord was split). A form's vector is a gradient: 1 / length,
  // so 1 / Scale of the normalized one in the input's units.
  const int sheetFaces = doubled ? doubled->FirstSheetFaces : numFaces;
  std::vector<Eigen::Vector3d> sumReal(numFaces, Eigen::Vector3d::Zero()), sumImag(numFaces, Eigen::Vector3d::Zero());
  std::vector<double> area(numFaces, 0.0);
  for (int f = 0; f < sheetFaces; ++f)
  {
    const int* t = work.Faces.Begin(f);
    const double a = 0.5 * (work.Points[t[1]] - work.Points[t[0]]).cross(work.Points[t[2]] - work.Points[t[0]]).norm();
    const int parent = doubled ? doubled->InputFace[f] : f;
    sumReal[parent] += a * cm::FaceVector(workTopology, work.Points, f, re);
    sumImag[parent] += a * cm::FaceVector(workTopology, work.Points, f, im);
    area[parent] += a;
  }
  for (int f = 0; f < numFaces; ++f)
  {
    const double scale = area[f] > 0.0 ? 1.0 / (area[f] * frame.Scale) : 0.0;
    const Eigen::Vector3d vr = scale * sumReal[f], vi = scale * sumImag[f];
    real->SetTuple(f, vr.data());
    imag->SetTuple(f, vi.data());
  }
  output->GetCellData()->AddArray(real);
  output->GetCellData()->AddArray(imag);
  vtkNew<vtkIntArray> zeroOrder;
  zeroOrder->SetName("ZeroOrder");
  zeroOrder->SetNumberOfTuples(mesh.NumberOfPoints());
  zeroOrder->FillValue(0);
  for (const cm::Zero& z : formZeros[this->SelectedForm])
  {
    zeroOrder->SetValue(z.Vertex, z.Order);
  }
  output->GetPointData()->AddArray(zeroOrder);

  vtkFieldData* fd = output->GetFieldData();
  cm::SetFieldValue(fd, "Genus", g);
  cm::SetFieldValue(fd, "DoubleCover", doubled ? 1 : 0);
  cm::SetFieldValue(fd, "BoundaryLoops", loops);
  cm::SetFieldArray(fd, "PeriodMatrixA", 2, ComplexRowMajor(result->PeriodsA));
  cm::SetFieldArray(fd, "PeriodMatrixB", 2, ComplexRowMajor(result->PeriodsB));
  cm::SetFieldArray(fd, "RiemannMatrix", 2, ComplexRowMajor(result->PeriodsB));
  if (g == 1)
  {
    cm::SetFieldArray(fd, "Tau", 2, { result->Tau.real(), result->Tau.imag() });
  }
  cm::SetFieldValue(fd, "SymmetryError", result->SymmetryError);
  cm::SetFieldValue(fd, "ImagMinEigenvalue", result->ImagMinEigenvalue);
  cm::SetFieldValue(fd, "ClosednessError", result->ClosednessError);
  cm::SetFieldValue(fd, "CoclosednessError", result->CoclosednessError);
  if (doubled)
  {
    static const char* const names[] = { "canonical", "leaf", "orthogonal" };
    cm::SetFieldString(fd, "BoundaryAlignment", names[symmetric ? this->BoundaryAlignment : CANONICAL]);
  }
  if (symmetric)
  {
    cm::SetFieldValue(fd, "FormSymmetryResidual", symmetric->SymmetryResidual);
    cm::SetFieldValue(fd, "BoundaryLeafResidual", symmetric->BoundaryLeafResidual);
  }
  vtkNew<vtkIntArray> zeros;
  zeros->SetName("Zeros");
  zeros->SetNumberOfComponents(3);
  for (int k = 0; k < g; ++k)
  {
    for (const cm::Zero& z : formZeros[k])
    {
      const int tuple[3] = { k, z.Vertex, z.Order };
      zeros->InsertNextTypedTuple(tuple);
    }
  }
  fd->AddArray(zeros);

  // Output 1: the canonical cycles as closed polylines.
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  vtkNew<vtkCellArray> lines;
  vtkNew<vtkIntArray> vertexIds, kinds, indices;
  vertexIds->SetName("VertexId");
  kinds->SetName("CycleKind");
  indices->SetName("CycleIndex");
  for (int kind = 0; kind < 2; ++kind)
  {
    const auto& cycles = kind == 0 ? result->ACycles : result->BCycles;
    for (int i = 0; i < g; ++i)
    {
      const std::vector<int>& walk = cycles[i];
      lines->InsertNextCell(static_cast<vtkIdType>(walk.size() + 1));
      const vtkIdType first = points->GetNumberOfPoints();
      for (int v : walk)
      {
        lines->InsertCellPoint(points->InsertNextPoint(input->GetPoint(v))); // exactly the input's vertex
        vertexIds->InsertNextValue(v);
      }
      lines->InsertCellPoint(first);
      kinds->InsertNextValue(kind);
      indices->InsertNextValue(i);
    }
  }
  cyclesOutput->SetPoints(points);
  cyclesOutput->SetLines(lines);
  cyclesOutput->GetPointData()->AddArray(vertexIds);
  cyclesOutput->GetCellData()->AddArray(kinds);
  cyclesOutput->GetCellData()->AddArray(indices);

  this->Genus = g;
  this->Result = std::move(result);
  this->Symmetric = std::move(symmetric);
  return 1;
}

void vtkHolomorphicOneForm::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "SelectedForm: " << this->SelectedForm << "\n";
  os << indent << "HodgeStar: " << (this->HodgeStar == GALERKIN ? "Galerkin" : "Symmetrized") << "\n";
  os << indent << "BoundaryAlignment: " << this->BoundaryAlignment << "\n";
  os << indent << "Genus: " << this->Genus << "\n";
}
