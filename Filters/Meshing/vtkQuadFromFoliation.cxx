#include "vtkQuadFromFoliation.h"

#include "CotanOperators.h"
#include "DomainGeometry.h"
#include "HomologyBasis.h"
#include "MeshValidation.h"
#include "QuadMeshing.h"
#include "SurfaceDistance.h"
#include "cmMeshConversion.h"
#include "Timing.h"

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
#include <vtkStringArray.h>

#include <Eigen/LU>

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
  os << indent << "Sweepable: " << this->Sweepable << "\n";
  os << indent << "AreaBalance: " << this->AreaBalance << "\n";
  os << indent << "FoldRelaxation: " << this->FoldRelaxation << "\n";
  os << indent << "UseInputFoliation: " << this->UseInputFoliation << "\n";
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


vtkSmartPointer<vtkIntArray> IntArray(const char* name, vtkIdType tuples, int components = 1)
{
  auto array = vtkSmartPointer<vtkIntArray>::New();
  array->SetName(name);
  array->SetNumberOfComponents(components);
  array->SetNumberOfTuples(tuples);
  return array;
}

// The foliation vtkStrebelDifferential puts on its output 0 (field data FoliationH, FoliationStarH, Zeros,
// Periods, CycleBasis).
struct InputFoliation
{
  Eigen::VectorXd H, StarH;
  std::vector<cm::Zero> Zeros;
  std::vector<int> Periods; // empty when the input has none
  std::string CycleBasis;
};

// True when `input` carries FoliationH and FoliationStarH that fit `topology`: one value per edge (canonical order:
// lexicographic (lower, higher) point ids, oriented low → high, as cm::MeshTopology numbers them) and closed on
// every face. False otherwise, with `why` set when the arrays are there but do not fit this mesh.
bool ReadInputFoliation(vtkPolyData* input, const cm::MeshTopology& topology, int genus, InputFoliation& foliation,
  std::string& why)
{
  vtkFieldData* fd = input->GetFieldData();
  vtkDataArray* h = fd ? fd->GetArray("FoliationH") : nullptr;
  vtkDataArray* star = fd ? fd->GetArray("FoliationStarH") : nullptr;
  if (!h && !star)
  {
    return false;
  }
  if (!h || !star)
  {
    why = std::string("the input has ") + (h ? "FoliationH but no FoliationStarH" : "FoliationStarH but no FoliationH");
    return false;
  }
  const int numEdges = topology.NumberOfEdges();
  if (h->GetNumberOfComponents() != 1 || star->GetNumberOfComponents() != 1 || h->GetNumberOfTuples() != numEdges ||
    star->GetNumberOfTuples() != numEdges)
  {
    why = "FoliationH and FoliationStarH have " + std::to_string(h->GetNumberOfValues()) + " and " +
      std::to_string(star->GetNumberOfValues()) + " values but the input has " + std::to_string(numEdges) +
      " edges";
    return false;
  }
  Eigen::MatrixXd forms(numEdges, 2);
  for (int e = 0; e < numEdges; ++e)
  {
    forms(e, 0) = h->GetComponent(e, 0);
    forms(e, 1) = star->GetComponent(e, 0);
  }
  const double scale = forms.cwiseAbs().maxCoeff();
  if (!forms.allFinite() || !(scale > 0.0))
  {
    why = "FoliationH or FoliationStarH is zero or not finite";
    return false;
  }
  // Same edge count but another connectivity (or order) would give forms that are not closed.
  const double circulation = cm::MaxFaceCirculation(topology, forms).maxCoeff() / scale;
  if (!(circulation <= 1e-8))
  {
    why = "FoliationH and FoliationStarH are not closed on the input's faces (relative circulation " +
      std::to_string(circulation) + "): they belong to another connectivity or edge order";
    return false;
  }
  foliation.H = forms.col(0);
  foliation.StarH = forms.col(1);
  const int numVertices = topology.NumberOfVertices();
  foliation.Zeros.clear();
  vtkDataArray* zeros = fd->GetArray("Zeros");
  vtkDataArray* zeroOrder = input->GetPointData()->GetArray("ZeroOrder");
  if (zeros && zeros->GetNumberOfComponents() >= 2)
  {
    for (vtkIdType i = 0; i < zeros->GetNumberOfTuples(); ++i)
    {
      foliation.Zeros.push_back(
        { static_cast<int>(zeros->GetComponent(i, 0)), static_cast<int>(zeros->GetComponent(i, 1)) });
    }
  }
  else if (zeroOrder && zeroOrder->GetNumberOfTuples() == numVertices)
  {
    for (int v = 0; v < numVertices; ++v)
    {
      const int order = static_cast<int>(zeroOrder->GetComponent(v, 0));
      if (order != 0)
      {
        foliation.Zeros.push_back({ v, order });
      }
    }
  }
  else
  {
    foliation.Zeros = cm::ZerosOfForm(topology, foliation.H);
  }
  for (const cm::Zero& z : foliation.Zeros)
  {
    if (z.Vertex < 0 || z.Vertex >= numVertices)
    {
      why = "the input's Zeros name vertex " + std::to_string(z.Vertex) + ", but it has " +
        std::to_string(numVertices) + " points";
      return false;
    }
  }
  foliation.Periods.clear();
  vtkDataArray* periods = fd->GetArray("Periods");
  if (periods && periods->GetNumberOfValues() == 2 * genus)
  {
    for (vtkIdType i = 0; i < periods->GetNumberOfValues(); ++i)
    {
      foliation.Periods.push_back(static_cast<int>(std::lround(periods->GetComponent(i, 0))));
    }
  }
  auto* basis = vtkStringArray::SafeDownCast(fd->GetAbstractArray("CycleBasis"));
  foliation.CycleBasis = basis && basis->GetNumberOfValues() > 0 ? basis->GetValue(0) : "unknown";
  return true;
}

// Genus 1: the discrete harmonic 1-forms are exactly the span of h and *h (*h is a combination of the harmonic
// basis of the forms h came from), so [du dv] P⁻¹, with P their periods on fresh tree-cotree generator loops, is the
// harmonic basis dual to those loops: given to the grid map it corrects the rounded periods without any Laplacian
// solve, as when the filter computes the forms itself. Returns false (and leaves `forms` alone) when it cannot.
bool TorusHarmonicBasis(const cm::SurfaceMesh& mesh, const cm::MeshTopology& topology, const Eigen::VectorXd& du,
  const Eigen::VectorXd& dv, cm::HolomorphicForms& forms)
{
  cm::HomologyGenerators generators = cm::TreeCotreeGenerators(topology, mesh.Points);
  if (generators.Loops.size() != 2)
  {
    return false;
  }
  Eigen::MatrixXd uv(du.size(), 2);
  uv.col(0) = du;
  uv.col(1) = dv;
  Eigen::Matrix2d periods;
  for (int k = 0; k < 2; ++k)
  {
    cm::Chain chain;
    std::string error;
    if (!cm::ChainOfClosedWalk(topology, generators.Loops[k], chain, error))
    {
      return false;
    }
    periods.row(k) = cm::Periods(chain, uv).transpose();
  }
  const double size = periods.cwiseAbs().maxCoeff();
  if (!(std::abs(periods.determinant()) > 1e-9 * size * size))
  {
    return false;
  }
  forms.Genus = 1;
  forms.Generators = std::move(generators);
  forms.Harmonic = uv * periods.inverse(); // ∮_{γ_j} column i = (P P⁻¹)_ji = δ_ji
  return true;
}

} // namespace

int vtkQuadFromFoliation::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0]);
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  vtkPolyData* edgesOutput = vtkPolyData::GetData(outputVector, 1);
  this->InvalidInput = true;
  this->UsedInputFoliation = false;
  this->Result.reset();

  cm::SurfaceMesh mesh; // in its normalized frame until the quads are made
  cm::NormalizedFrame frame;
  cm::ValidationReport report;
  std::string error;
  if (!cm::ToValidSurface(input, cm::ValidationOptions(), mesh, report, error, &frame))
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
  const int g = report.Summary.Genus();
  const cm::MeshTopology& topology = *report.Topology;
  const auto formsStart = std::chrono::steady_clock::now();
  InputFoliation foliation;
  std::string why;
  const bool fromInput = this->UseInputFoliation && ReadInputFoliation(input, topology, g, foliation, why);
  if (!why.empty())
  {
    vtkWarningMacro(<< "vtkQuadFromFoliation: " << why << "; computing the foliation instead");
  }
  if (!fromInput && !this->ClassPeriods.empty() && static_cast<int>(this->ClassPeriods.size()) != 2 * g)
  {
    vtkErrorMacro(<< "vtkQuadFromFoliation: ClassPeriods has " << this->ClassPeriods.size()
                  << " entries; a genus-" << g << " surface needs " << 2 * g);
    return 0;
  }
  if (this->Sweepable && g != 1)
  {
    vtkErrorMacro(<< "vtkQuadFromFoliation: Sweepable needs a genus-1 surface (a solid torus to sweep), this one "
                     "has genus "
                  << g);
    return 0;
  }
  if (fromInput && !this->ClassPeriods.empty())
  {
    vtkWarningMacro(<< "vtkQuadFromFoliation: ClassPeriods is ignored: the input carries the foliation of "
                       "vtkStrebelDifferential (turn UseInputFoliation off to compute the class instead)");
  }
  this->InvalidInput = false;
  this->UpdateProgress(0.05);

  cm::QuadMeshingOptions options;
  options.TargetEdgeLength = this->TargetEdgeLength / frame.Scale;
  options.TargetQuadCount = this->TargetQuadCount;
  options.EvenLeaves = this->EvenLeaves;
  options.Sweepable = this->Sweepable;
  options.AreaBalance = this->AreaBalance;
  options.FoldRelaxation = this->FoldRelaxation;
  options.ClassPeriods = this->ClassPeriods;
  // ParaView's progress bar, and its abort button (AbortExecute) between the grid-scale attempts.
  options.Progress = [this](double fraction) {
    this->UpdateProgress(0.05 + 0.75 * fraction);
    return !this->GetAbortExecute();
  };
  auto result = std::make_unique<cm::QuadMeshingResult>();
  if (fromInput)
  {
    // The grid map straight from du = −*h, dv = h and the zeros: no holomorphic forms, no factorization for them.
    const Eigen::VectorXd du = -foliation.StarH, dv = foliation.H;
    result->H = std::move(foliation.H);
    result->StarH = std::move(foliation.StarH);
    result->ClassPeriods = foliation.Periods;
    if (g == 1)
    {
      TorusHarmonicBasis(mesh, topology, du, dv, result->Forms);
    }
    result->FormsMs = cm::MillisecondsSince(formsStart);
    const bool ok = cm::QuadMeshFromForms(mesh, topology, du, dv, foliation.Zeros, options, *result, error);
    result->Forms = cm::HolomorphicForms(); // only a borrowed harmonic basis, not computed forms: keep none
    if (!ok)
    {
      vtkErrorMacro(<< "vtkQuadFromFoliation: " << error);
      return 0;
    }
  }
  else if (!cm::QuadMeshFromSurface(mesh, topology, options, *result, error))
  {
    vtkErrorMacro(<< "vtkQuadFromFoliation: " << error);
    return 0;
  }
  this->UsedInputFoliation = fromInput;
  this->FormsMs = result->FormsMs;
  this->GridMapMs = result->GridMapMs;
  this->ExtractionMs = result->ExtractionMs;
  this->UpdateProgress(0.8);
  const auto qualityStart = std::chrono::steady_clock::now();
  const cm::QuadMesh& quads = result->Quads;
  const vtkIdType numPoints = static_cast<vtkIdType>(quads.Points.size());
  const vtkIdType numQuads = static_cast<vtkIdType>(quads.Quads.size());

  // Output 0: the quads. Their quality and distances are measured in the normalized frame (a quad of size 1e-150
  // has a squared area that underflows); the points go back to the input's units at the end.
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
    // Folded: a non-positive scaled Jacobian, or a corner turned against the surface (the gate's count; a
    // twisted quad can have a positive Jacobian).
    const bool cornerFolded = static_cast<size_t>(q) < result->Gate.FoldedQuad.size() && result->Gate.FoldedQuad[q];
    if (!(j > 0.0) || cornerFolded)
    {
      ++folded;
    }
  }
  quadMesh->GetCellData()->AddArray(jacobianArray);
  const double meanJacobian = numQuads > 0 ? sumJacobian / numQuads : 0.0;

  // Lengths here are in the normalized frame, whose unit is the input's bounding-box diagonal: they are the
  // relative figures as they stand.
  // Quad sizes: the largest diagonal, and the quads whose larger diagonal exceeds 5 target edge lengths (the
  // grid map's quads are s / |ω| across, so they grow where |ω| is small).
  const double targetEdge = this->TargetEdgeLength > 0.0
    ? this->TargetEdgeLength / frame.Scale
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

  // Hausdorff distance, both directions, densely sampled; the quads are their bilinear patches.
  double hausdorff = -1.0, forward = -1.0, backward = -1.0;
  Eigen::Vector3d forwardWhere = Eigen::Vector3d::Zero(), backwardWhere = Eigen::Vector3d::Zero();
  if (this->ComputeHausdorff && numQuads > 0)
  {
    const cm::QuadSurfaceDistances distances =
      cm::MeasureQuadSurfaceDistances(mesh.Points, cm::TriangulateFaces(mesh), quads.Points, quads.Quads);
    forward = distances.QuadToSurface;
    backward = distances.SurfaceToQuads;
    forwardWhere = distances.QuadToSurfaceWhere;
    backwardWhere = distances.SurfaceToQuadsWhere;
    hausdorff = std::max(forward, backward);
  }

  // Back to the input's units: the quads' points, the places of the distances, the area (the forms, the grid and
  // the relative figures are scale-free).
  cm::ToWorld(frame, result->Quads.Points);
  for (vtkIdType p = 0; p < numPoints; ++p)
  {
    points->SetPoint(p, quads.Points[p].data());
  }
  forwardWhere = frame.ToWorld(forwardWhere);
  backwardWhere = frame.ToWorld(backwardWhere);
  result->SurfaceArea *= frame.Scale * frame.Scale;
  output->ShallowCopy(quadMesh);
  vtkFieldData* fd = output->GetFieldData();
  const cm::QuadMeshCheck& check = result->Check;
  cm::SetFieldValue(fd, "Genus", g);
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
  cm::SetFieldValue(fd, "ScaleFactor", result->ScaleFactor);
  cm::SetFieldValue(fd, "SeparatedZeros", result->SeparatedZeros ? 1 : 0);
  cm::SetFieldValue(fd, "CancelledZeroPairs", result->CancelledZeroPairs);
  cm::SetFieldValue(fd, "FoldedQuadsBeforeRelaxation", result->FoldedQuadsBeforeRelaxation);
  cm::SetFieldValue(fd, "RelaxationIterations", result->RelaxationIterations);
  cm::SetFieldValue(fd, "FoldedCorners", result->Gate.FoldedCorners);
  cm::SetFieldValue(fd, "Colorable", check.Colorable ? 1 : 0);
  cm::SetFieldValue(fd, "MinScaledJacobian", minJacobian);
  cm::SetFieldValue(fd, "MeanScaledJacobian", meanJacobian);
  cm::SetFieldValue(fd, "FoldedQuads", folded);
  cm::SetFieldValue(fd, "HausdorffRelative", hausdorff);
  cm::SetFieldValue(fd, "HausdorffQuadToInputRelative", forward);
  cm::SetFieldValue(fd, "HausdorffInputToQuadRelative", backward);
  cm::SetFieldArray(fd, "HausdorffQuadToInputPoint", 3, { forwardWhere[0], forwardWhere[1], forwardWhere[2] });
  cm::SetFieldArray(fd, "HausdorffInputToQuadPoint", 3, { backwardWhere[0], backwardWhere[1], backwardWhere[2] });
  cm::SetFieldValue(fd, "MaxQuadDiameterRelative", maxQuadDiameter);
  cm::SetFieldValue(fd, "OversizedQuads", oversized);
  cm::SetFieldArray(fd, "GridScale", 2, { result->Map.ScaleU, result->Map.ScaleV });
  cm::SetFieldArray(fd, "GridShift", 2, { result->GridShift[0], result->GridShift[1] });
  cm::SetFieldValue(fd, "WorkUsed", static_cast<double>(result->WorkUsed));
  std::vector<double> classPeriods;
  if (fromInput)
  {
    classPeriods.assign(result->ClassPeriods.begin(), result->ClassPeriods.end());
  }
  else
  {
    for (int i = 0; i < 2 * g; ++i)
    {
      classPeriods.push_back(result->ClassPeriods.empty() ? (i < g ? 0.0 : 1.0) : result->ClassPeriods[i]);
    }
  }
  cm::SetFieldArray(fd, "ClassPeriods", 1, classPeriods);
  cm::SetFieldString(fd, "CycleBasis", fromInput ? foliation.CycleBasis : std::string("tree-cotree"));
  cm::SetFieldString(fd, "FoliationSource", fromInput ? "strebel" : "computed");
  if (this->AreaBalance > 0.0)
  {
    cm::SetFieldValue(fd, "AreaBalance", this->AreaBalance);
    cm::SetFieldValue(fd, "AreaBalanceIterations", result->Map.AreaBalanceIterations);
    cm::SetFieldValue(fd, "AreaDistortionBefore", result->Map.AreaDistortionBefore);
    cm::SetFieldValue(fd, "AreaDistortionAfter", result->Map.AreaDistortionAfter);
  }
  if (this->Sweepable)
  {
    cm::SetFieldValue(fd, "LeafEdges", static_cast<int>(result->Map.LeafEdges));
    cm::SetFieldValue(fd, "Rows", static_cast<int>(result->Map.Rows));
    cm::SetFieldValue(fd, "Twist", static_cast<int>(result->Map.Twist));
  }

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
  this->QualityMs = cm::MillisecondsSince(qualityStart);
  this->Result = std::move(result);
  this->UpdateProgress(1.0);
  return 1;
}
