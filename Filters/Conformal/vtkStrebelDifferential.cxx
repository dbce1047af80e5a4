#include "vtkStrebelDifferential.h"

#include "CotanOperators.h"
#include "MeshValidation.h"
#include "StrebelDifferential.h"
#include "cmMeshConversion.h"

#include <vtkCellArray.h>
#include <vtkCellData.h>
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
#include <cmath>
#include <limits>

vtkStandardNewMacro(vtkStrebelDifferential);

vtkStrebelDifferential::vtkStrebelDifferential()
{
  this->SetNumberOfInputPorts(1);
  this->SetNumberOfOutputPorts(4);
}

vtkStrebelDifferential::~vtkStrebelDifferential() = default;

void vtkStrebelDifferential::SetNumberOfPeriods(int n)
{
  n = std::max(n, 0);
  if (n != static_cast<int>(this->Periods.size()))
  {
    this->Periods.resize(n, 0.0);
    this->Modified();
  }
}

void vtkStrebelDifferential::SetPeriod(int i, double value)
{
  if (i < 0)
  {
    vtkErrorMacro(<< "SetPeriod: index " << i << " is negative");
    return;
  }
  if (i >= static_cast<int>(this->Periods.size()))
  {
    this->Periods.resize(i + 1, 0.0);
  }
  // Compare bit for bit so that NaN is stored (and reported) like any other value.
  if (!(this->Periods[i] == value))
  {
    this->Periods[i] = value;
    this->Modified();
  }
}

double vtkStrebelDifferential::GetPeriod(int i) const
{
  return i >= 0 && i < static_cast<int>(this->Periods.size()) ? this->Periods[i]
                                                               : std::numeric_limits<double>::quiet_NaN();
}

namespace
{

vtkSmartPointer<vtkIntArray> IntArray(const char* name, int components = 1)
{
  auto array = vtkSmartPointer<vtkIntArray>::New();
  array->SetName(name);
  array->SetNumberOfComponents(components);
  return array;
}

vtkSmartPointer<vtkDoubleArray> DoubleArray(const char* name, int components = 1)
{
  auto array = vtkSmartPointer<vtkDoubleArray>::New();
  array->SetName(name);
  array->SetNumberOfComponents(components);
  return array;
}

// Appends polylines (closed ones repeat their first point id at the end) with their point LeafCoordinate.
void AppendPolylines(const std::vector<cm::FoliationPolyline>& lines, vtkPoints* points, vtkCellArray* cells,
  vtkDoubleArray* leafCoordinate)
{
  for (const cm::FoliationPolyline& line : lines)
  {
    const vtkIdType first = points->GetNumberOfPoints();
    const vtkIdType count = static_cast<vtkIdType>(line.Points.size());
    cells->InsertNextCell(count + (line.Closed ? 1 : 0));
    for (vtkIdType i = 0; i < count; ++i)
    {
      points->InsertNextPoint(line.Points[i].data());
      leafCoordinate->InsertNextValue(line.LeafCoordinate[i]);
      cells->InsertCellPoint(first + i);
    }
    if (line.Closed)
    {
      cells->InsertCellPoint(first);
    }
  }
}

} // namespace

int vtkStrebelDifferential::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0]);
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  vtkPolyData* criticalOutput = vtkPolyData::GetData(outputVector, 1);
  vtkPolyData* pictureOutput = vtkPolyData::GetData(outputVector, 2);
  vtkPolyData* cyclesOutput = vtkPolyData::GetData(outputVector, 3);
  this->Genus = -1;
  this->NumberOfCylinders = -1;
  this->FellBackToTreeCotree = false;
  this->InvalidInput = true; // until the input has passed every check
  this->Result.reset();
  this->Summary.reset();

  cm::SurfaceMesh mesh; // in its normalized frame
  cm::NormalizedFrame frame;
  cm::ValidationReport report;
  std::string error;
  if (!cm::ToValidSurface(input, cm::ValidationOptions(), mesh, report, error, &frame))
  {
    vtkErrorMacro(<< "vtkStrebelDifferential: " << error);
    return 0;
  }
  for (const cm::MeshProblem& warning : report.Problems)
  {
    vtkWarningMacro(<< warning.Message);
  }
  this->Summary = std::make_unique<cm::SurfaceSummary>(report.Summary);
  this->UpdateProgress(0.05);

  cm::StrebelOptions options;
  options.Mode = static_cast<cm::StrebelMode>(this->Mode);
  options.Class = this->CohomologyClass == MERIDIANS ? cm::StrebelClass::Meridians
    : this->CohomologyClass == LONGITUDES            ? cm::StrebelClass::Longitudes
                                                     : cm::StrebelClass::Explicit;
  if (options.Class == cm::StrebelClass::Explicit)
  {
    options.Periods = this->Periods;
  }
  options.Scale = this->Scale;
  options.HodgeStar = static_cast<cm::HodgeStarEstimate>(this->HodgeStar);
  options.Forms = this->PrecomputedForms;
  options.AdaptCyclesToSolid = this->AdaptCyclesToSolid != 0;
  options.LeavesPerUnit = this->LeavesPerUnit;
  options.CriticalLevelTolerance = this->CriticalLevelTolerance;
  options.Progress = [this](double fraction) { this->UpdateProgress(0.05 + 0.85 * fraction); };
  // The fallback without a solid: the class's periods as explicit periods on the adapted basis, which the core
  // takes on the solid-adapted basis when there is one (then exactly the meridians/longitudes class) and on the
  // tree-cotree canonical basis otherwise, in one run.
  const cm::StrebelClass requested = options.Class;
  const int genus = report.Summary.Genus();
  const bool fallback = this->FallBackToTreeCotree && requested != cm::StrebelClass::Explicit && genus >= 1;
  if (fallback)
  {
    options.Class = cm::StrebelClass::Explicit;
    options.AdaptCyclesToSolid = true;
    options.Periods.assign(2 * genus, 0.0);
    for (int i = 0; i < genus; ++i)
    {
      options.Periods[requested == cm::StrebelClass::Meridians ? genus + i : i] = 1.0;
    }
  }
  auto result = std::make_unique<cm::StrebelResult>();
  const cm::StrebelStatus status = cm::ComputeStrebelDifferential(mesh, *report.Topology, options, *result, error);
  // The curves back in the input's units (the differential, the cylinders' figures and the periods are scale-free).
  for (auto* family : { &result->CriticalGraph, &result->Leaves, &result->Trajectories })
  {
    for (cm::FoliationPolyline& line : *family)
    {
      cm::ToWorld(frame, line.Points);
    }
  }
  if (status == cm::StrebelStatus::Ok && fallback)
  {
    if (result->CycleBasis == "solid")
    {
      result->Class = requested;
    }
    else
    {
      // Say which class was asked for instead of the core's note about explicit periods.
      const bool meridians = requested == cm::StrebelClass::Meridians;
      auto& warnings = result->Warnings;
      warnings.erase(std::remove_if(warnings.begin(), warnings.end(),
                       [&](const std::string& w) {
                         return !result->SolidError.empty() && w.find(result->SolidError) != std::string::npos;
                       }),
        warnings.end());
      warnings.insert(warnings.begin(),
        "the surface does not bound a solid (" + result->SolidError + "), so there is no " +
          (meridians ? "meridians class: fell back to the periods 0 on a_i, 1 on b_i"
                     : "longitudes class: fell back to the periods 1 on a_i, 0 on b_i") +
          " of the tree-cotree canonical basis");
      this->FellBackToTreeCotree = true;
    }
  }
  if (status != cm::StrebelStatus::Ok)
  {
    this->InvalidInput = status == cm::StrebelStatus::InvalidInput;
    vtkErrorMacro(<< "vtkStrebelDifferential: " << error);
    return 0;
  }
  this->InvalidInput = false;
  for (const std::string& warning : result->Warnings)
  {
    vtkWarningMacro(<< "vtkStrebelDifferential: " << warning);
  }
  const cm::MeshTopology& topology = *report.Topology;
  const int g = result->Genus;
  const int numFaces = mesh.NumberOfFaces();
  const double scale = result->Scale;

  // Output 0: the surface with ω, the leaf coordinate, zeros and cylinders.
  output->ShallowCopy(input);
  auto real = DoubleArray("OmegaReal", 3), imag = DoubleArray("OmegaImag", 3);
  real->SetNumberOfTuples(numFaces);
  imag->SetNumberOfTuples(numFaces);
  const Eigen::VectorXd minusStar = -result->StarH;
  auto cylinder = IntArray("Cylinder");
  cylinder->SetNumberOfTuples(numFaces);
  for (int f = 0; f < numFaces; ++f)
  {
    // Gradients: 1 / length, so 1 / Scale of the normalized ones in the input's units.
    const Eigen::Vector3d re = cm::FaceVector(topology, mesh.Points, f, minusStar) / frame.Scale;
    const Eigen::Vector3d im = cm::FaceVector(topology, mesh.Points, f, result->H) / frame.Scale;
    real->SetTuple(f, re.data());
    imag->SetTuple(f, im.data());
    cylinder->SetValue(f, result->FaceCylinder[f]);
  }
  output->GetCellData()->AddArray(real);
  output->GetCellData()->AddArray(imag);
  output->GetCellData()->AddArray(cylinder);
  auto leaf = DoubleArray("LeafCoordinate");
  leaf->SetNumberOfTuples(mesh.NumberOfPoints());
  for (int v = 0; v < mesh.NumberOfPoints(); ++v)
  {
    leaf->SetValue(v, result->LeafCoordinate[v]);
  }
  output->GetPointData()->AddArray(leaf);
  auto zeroOrder = IntArray("ZeroOrder");
  zeroOrder->SetNumberOfTuples(mesh.NumberOfPoints());
  zeroOrder->FillValue(0);
  auto zeros = IntArray("Zeros", 3);
  for (const cm::Zero& z : result->Zeros)
  {
    zeroOrder->SetValue(z.Vertex, z.Order);
    const int tuple[3] = { z.Vertex, z.Order, 2 * z.Order };
    zeros->InsertNextTypedTuple(tuple);
  }
  output->GetPointData()->AddArray(zeroOrder);

  vtkFieldData* fd = output->GetFieldData();
  cm::SetFieldValue(fd, "Genus", g);
  cm::SetFieldString(fd, "StrebelMode", "orientable");
  cm::SetFieldString(fd, "StrebelClass", cm::StrebelClassName(result->Class));
  auto periods = IntArray("Periods");
  for (int i = 0; i < result->Periods.size(); ++i)
  {
    periods->InsertNextValue(result->Periods[i]);
  }
  fd->AddArray(periods);
  cm::SetFieldString(fd, "CycleBasis", result->CycleBasis);
  cm::SetFieldValue(fd, "BoundsSolid", result->BoundsSolid ? 1 : 0);
  cm::SetFieldValue(fd, "Scale", scale);
  cm::SetFieldValue(fd, "ZeroCount", static_cast<int>(result->Zeros.size()));
  fd->AddArray(zeros);
  cm::SetFieldArray(fd, "CriticalValues", 1, result->CriticalValues);
  cm::SetFieldValue(fd, "NumberOfCylinders", static_cast<int>(result->Cylinders.size()));
  std::vector<double> heights, circumferences, areas, starPeriods;
  for (const cm::StrebelCylinder& c : result->Cylinders)
  {
    heights.push_back(c.Height);
    circumferences.push_back(c.Circumference);
    areas.push_back(c.Area);
    starPeriods.push_back(c.StarPeriod);
  }
  cm::SetFieldArray(fd, "CylinderHeights", 1, heights);
  cm::SetFieldArray(fd, "CylinderCircumferences", 1, circumferences);
  cm::SetFieldArray(fd, "CylinderAreas", 1, areas);
  cm::SetFieldArray(fd, "CylinderStarPeriods", 1, starPeriods);
  auto crossings = IntArray("CylinderCoreCrossings", 2 * g);
  for (const cm::StrebelCylinder& c : result->Cylinders)
  {
    crossings->InsertNextTypedTuple(c.CoreCrossings.data());
  }
  fd->AddArray(crossings);
  cm::SetFieldValue(fd, "TotalArea", result->TotalArea);
  cm::SetFieldValue(fd, "MergedCriticalLevels", result->MergedLevels);
  cm::SetFieldValue(fd, "ContinuityError", result->ContinuityError);
  cm::SetFieldValue(fd, "PeriodError", result->PeriodError);
  cm::SetFieldValue(fd, "ClosednessError", result->ClosednessError);
  // The foliation itself, exactly: h and *h per edge of cm::MeshTopology (lexicographic (low, high) point ids,
  // oriented low → high), read by vtkQuadFromFoliation instead of recomputing the forms.
  const int numEdges = topology.NumberOfEdges();
  for (const auto& [name, cochain] : { std::make_pair("FoliationH", &result->H),
         std::make_pair("FoliationStarH", &result->StarH) })
  {
    auto array = DoubleArray(name);
    array->SetNumberOfTuples(cochain->size() == numEdges ? numEdges : 0);
    std::copy(cochain->data(), cochain->data() + array->GetNumberOfTuples(), array->GetPointer(0));
    fd->AddArray(array);
  }

  // Output 1: the critical graph.
  {
    vtkNew<vtkPoints> points;
    points->SetDataTypeToDouble();
    vtkNew<vtkCellArray> lines;
    auto coordinate = DoubleArray("LeafCoordinate");
    auto level = IntArray("Level"), start = IntArray("StartZero"), end = IntArray("EndZero");
    auto value = DoubleArray("CriticalValue");
    AppendPolylines(result->CriticalGraph, points, lines, coordinate);
    for (const cm::FoliationPolyline& line : result->CriticalGraph)
    {
      level->InsertNextValue(line.Level);
      value->InsertNextValue(line.Value);
      start->InsertNextValue(line.StartZero);
      end->InsertNextValue(line.EndZero);
    }
    criticalOutput->SetPoints(points);
    criticalOutput->SetLines(lines);
    criticalOutput->GetPointData()->AddArray(coordinate);
    criticalOutput->GetCellData()->AddArray(level);
    criticalOutput->GetCellData()->AddArray(value);
    criticalOutput->GetCellData()->AddArray(start);
    criticalOutput->GetCellData()->AddArray(end);
  }

  // Output 2: the foliation picture.
  {
    vtkNew<vtkPoints> points;
    points->SetDataTypeToDouble();
    vtkNew<vtkCellArray> lines;
    auto coordinate = DoubleArray("LeafCoordinate");
    auto kind = IntArray("Kind"), cylinderId = IntArray("Cylinder");
    auto value = DoubleArray("Value");
    for (const auto* family : { &result->Leaves, &result->Trajectories })
    {
      AppendPolylines(*family, points, lines, coordinate);
      for (const cm::FoliationPolyline& line : *family)
      {
        kind->InsertNextValue(line.Kind);
        cylinderId->InsertNextValue(line.Cylinder);
        value->InsertNextValue(line.Value);
      }
    }
    pictureOutput->SetPoints(points);
    pictureOutput->SetLines(lines);
    pictureOutput->GetPointData()->AddArray(coordinate);
    pictureOutput->GetCellData()->AddArray(kind);
    pictureOutput->GetCellData()->AddArray(cylinderId);
    pictureOutput->GetCellData()->AddArray(value);
  }

  // Output 3: the canonical cycles the class refers to.
  {
    vtkNew<vtkPoints> points;
    points->SetDataTypeToDouble();
    vtkNew<vtkCellArray> lines;
    auto vertexIds = IntArray("VertexId"), kinds = IntArray("CycleKind"), indices = IntArray("CycleIndex");
    auto bounds = IntArray("CycleBounds"), period = IntArray("Period");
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
        bounds->InsertNextValue(result->CycleBounds[kind * g + i]);
        period->InsertNextValue(result->Periods[kind * g + i]);
      }
    }
    cyclesOutput->SetPoints(points);
    cyclesOutput->SetLines(lines);
    cyclesOutput->GetPointData()->AddArray(vertexIds);
    cyclesOutput->GetCellData()->AddArray(kinds);
    cyclesOutput->GetCellData()->AddArray(indices);
    cyclesOutput->GetCellData()->AddArray(bounds);
    cyclesOutput->GetCellData()->AddArray(period);
  }

  this->Genus = g;
  this->NumberOfCylinders = static_cast<int>(result->Cylinders.size());
  this->Result = std::move(result);
  this->UpdateProgress(1.0);
  return 1;
}

void vtkStrebelDifferential::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  static const char* const classes[] = { "Meridians", "Longitudes", "ExplicitPeriods" };
  os << indent << "Mode: Orientable\n";
  os << indent << "CohomologyClass: " << classes[this->CohomologyClass] << "\n";
  os << indent << "Periods:";
  for (double p : this->Periods)
  {
    os << " " << p;
  }
  os << "\n";
  os << indent << "Scale: " << this->Scale << "\n";
  os << indent << "HodgeStar: " << (this->HodgeStar == GALERKIN ? "Galerkin" : "Symmetrized") << "\n";
  os << indent << "AdaptCyclesToSolid: " << (this->AdaptCyclesToSolid ? "On" : "Off") << "\n";
  os << indent << "FallBackToTreeCotree: " << (this->FallBackToTreeCotree ? "On" : "Off") << "\n";
  os << indent << "CriticalLevelTolerance: " << this->CriticalLevelTolerance << "\n";
  os << indent << "LeavesPerUnit: " << this->LeavesPerUnit << "\n";
  os << indent << "Genus: " << this->Genus << "\n";
  os << indent << "NumberOfCylinders: " << this->NumberOfCylinders << "\n";
}
