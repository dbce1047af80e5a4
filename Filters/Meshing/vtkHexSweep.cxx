#include "vtkHexSweep.h"

#include "HexSweep.h"
#include "cmMeshConversion.h"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkIdTypeArray.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkIntArray.h>
#include <vtkMeshQuality.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkMath.h>
#include <vtkStaticPointLocator.h>
#include <vtkUnsignedCharArray.h>
#include <vtkUnstructuredGrid.h>

#include <algorithm>
#include <cmath>
#include <array>
#include <map>

vtkStandardNewMacro(vtkHexSweep);

vtkHexSweep::vtkHexSweep()
{
  this->SetNumberOfInputPorts(2);
  this->SetTetGenSwitches("pYq1.5Q");
}

vtkHexSweep::~vtkHexSweep()
{
  this->SetTetGenSwitches(nullptr);
}

void vtkHexSweep::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Placement: " << (this->Placement == GRID_HARMONIC ? "grid harmonic" : "volumetric harmonic")
     << "\n";
  os << indent << "TetGenSwitches: " << (this->TetGenSwitches ? this->TetGenSwitches : "(none)") << "\n";
  os << indent << "SmoothingIterations: " << this->SmoothingIterations << "\n";
  os << indent << "Rings: " << this->Rings << "\n";
  os << indent << "UntangleTarget: " << this->UntangleTarget << "\n";
  os << indent << "UntangleSweeps: " << this->UntangleSweeps << "\n";
  os << indent << "InvalidInput: " << this->InvalidInput << "\n";
}

int vtkHexSweep::FillInputPortInformation(int port, vtkInformation* info)
{
  if (port == 1)
  {
    info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkUnstructuredGrid");
    info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
    return 1;
  }
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  return 1;
}

namespace
{

// The optional tetrahedral mesh as the core's TetrahedralMesh: tetrahedra only, and a point at exactly each quad
// vertex's coordinates.
bool ToTetrahedralMesh(vtkUnstructuredGrid* grid, const cm::SurfaceMesh& quads, cm::TetrahedralMesh& tets,
  std::string& error)
{
  const vtkIdType numPoints = grid->GetNumberOfPoints();
  if (numPoints == 0 || grid->GetNumberOfCells() == 0)
  {
    error = "the tetrahedral mesh (input 1) is empty";
    return false;
  }
  tets.Points.resize(numPoints);
  std::map<std::array<double, 3>, int> byCoordinates;
  for (vtkIdType i = 0; i < numPoints; ++i)
  {
    double x[3];
    grid->GetPoint(i, x);
    tets.Points[i] = Eigen::Vector3d(x[0], x[1], x[2]);
    byCoordinates.emplace(std::array<double, 3>{ x[0], x[1], x[2] }, static_cast<int>(i));
  }
  for (vtkIdType c = 0; c < grid->GetNumberOfCells(); ++c)
  {
    if (grid->GetCellType(c) != VTK_TETRA)
    {
      error = "cell " + std::to_string(c) + " of the tetrahedral mesh (input 1) is not a tetrahedron";
      return false;
    }
    const vtkIdType* ids = nullptr;
    vtkIdType n = 0;
    grid->GetCellPoints(c, n, ids);
    tets.Tetrahedra.push_back({ static_cast<int>(ids[0]), static_cast<int>(ids[1]), static_cast<int>(ids[2]),
      static_cast<int>(ids[3]) });
  }
  // Exact coordinates first; else the closest point within 1e-6 of the diagonal (a mesh stored in float).
  vtkNew<vtkStaticPointLocator> locator;
  locator->SetDataSet(grid);
  locator->BuildLocator();
  const double tolerance = 1e-6 * std::sqrt(grid->GetLength2());
  tets.SurfaceVertex.resize(quads.NumberOfPoints());
  for (int v = 0; v < quads.NumberOfPoints(); ++v)
  {
    const Eigen::Vector3d& p = quads.Points[v];
    auto it = byCoordinates.find({ p.x(), p.y(), p.z() });
    if (it == byCoordinates.end())
    {
      double x[3] = { p.x(), p.y(), p.z() }, y[3];
      const vtkIdType closest = locator->FindClosestPoint(x);
      if (closest >= 0)
      {
        grid->GetPoint(closest, y);
        if (std::sqrt(vtkMath::Distance2BetweenPoints(x, y)) <= tolerance)
        {
          tets.SurfaceVertex[v] = static_cast<int>(closest);
          continue;
        }
      }
      error = "the tetrahedral mesh (input 1) has no point at quad vertex " + std::to_string(v) + " (" +
        std::to_string(p.x()) + ", " + std::to_string(p.y()) + ", " + std::to_string(p.z()) + ")";
      return false;
    }
    tets.SurfaceVertex[v] = it->second;
  }
  return true;
}

} // namespace

int vtkHexSweep::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0]);
  vtkUnstructuredGrid* output = vtkUnstructuredGrid::GetData(outputVector, 0);
  this->InvalidInput = true;
  this->Result.reset();

  cm::SurfaceMesh quads;
  std::string error;
  if (!cm::FromPolyData(input, quads, error))
  {
    vtkErrorMacro(<< "vtkHexSweep: " << error);
    return 0;
  }
  cm::HexSweepOptions options;
  options.Placement = this->Placement == GRID_HARMONIC ? cm::HexSweepPlacement::GridHarmonic
                                                      : cm::HexSweepPlacement::VolumetricHarmonic;
  if (this->TetGenSwitches)
  {
    options.TetGenSwitches = this->TetGenSwitches;
  }
  options.SmoothingIterations = this->SmoothingIterations;
  options.Rings = this->Rings;
  options.UntangleTarget = this->UntangleTarget;
  options.UntangleSweeps = this->UntangleSweeps;
  cm::TetrahedralMesh given;
  if (vtkUnstructuredGrid* tetInput = vtkUnstructuredGrid::GetData(inputVector[1]))
  {
    if (!ToTetrahedralMesh(tetInput, quads, given, error))
    {
      vtkErrorMacro(<< "vtkHexSweep: " << error);
      return 0;
    }
    options.Tetrahedra = &given;
    options.Placement = cm::HexSweepPlacement::VolumetricHarmonic;
  }
  // The sweep runs in the quads' normalized frame (NormalizedFrame.h); the input's own points are kept to give
  // the hex mesh's boundary exactly the input's coordinates again.
  const std::vector<Eigen::Vector3d> inputPoints = quads.Points;
  cm::NormalizedFrame frame;
  if (cm::FrameOf(quads.Points, frame, error) == cm::FrameStatus::TooLarge)
  {
    this->InvalidInput = true;
    vtkErrorMacro(<< "vtkHexSweep: invalid input: " << error);
    return 0;
  }
  cm::ToNormalized(frame, quads.Points);
  cm::ToNormalized(frame, given.Points);
  auto result = std::make_unique<cm::HexSweepResult>();
  const cm::HexSweepStatus status = cm::SweepHexMesh(quads, options, *result, error);
  if (status != cm::HexSweepStatus::Ok)
  {
    this->InvalidInput = status == cm::HexSweepStatus::InvalidInput;
    vtkErrorMacro(<< "vtkHexSweep: " << error);
    return 0;
  }
  this->InvalidInput = false;
  const std::vector<Eigen::Vector3d> normalizedPoints = result->Mesh.Points; // for the quality measures below
  cm::ToWorld(frame, result->Mesh.Points);
  std::copy(inputPoints.begin(), inputPoints.end(), result->Mesh.Points.begin()); // the quads' points come first
  const double cube = frame.Scale * frame.Scale * frame.Scale;
  result->Volume *= cube;
  result->QuadSurfaceVolume *= cube;
  const cm::HexMesh& mesh = result->Mesh;

  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(static_cast<vtkIdType>(mesh.Points.size()));
  for (size_t v = 0; v < mesh.Points.size(); ++v)
  {
    points->SetPoint(static_cast<vtkIdType>(v), mesh.Points[v].data());
  }
  vtkNew<vtkCellArray> cells;
  cells->AllocateExact(static_cast<vtkIdType>(mesh.Hexes.size()), 8 * static_cast<vtkIdType>(mesh.Hexes.size()));
  for (const auto& hex : mesh.Hexes)
  {
    const vtkIdType ids[8] = { hex[0], hex[1], hex[2], hex[3], hex[4], hex[5], hex[6], hex[7] };
    cells->InsertNextCell(8, ids);
  }
  output->SetPoints(points);
  output->SetCells(VTK_HEXAHEDRON, cells);

  const vtkIdType numHexes = static_cast<vtkIdType>(mesh.Hexes.size());
  vtkNew<vtkIntArray> layer, diskQuad;
  layer->SetName("Layer");
  diskQuad->SetName("DiskQuad");
  layer->SetNumberOfTuples(numHexes);
  diskQuad->SetNumberOfTuples(numHexes);
  for (vtkIdType h = 0; h < numHexes; ++h)
  {
    // SweepHexMesh emits the hexes layer by layer, disk quad by disk quad.
    layer->SetValue(h, static_cast<int>(h / result->DiskQuads));
    diskQuad->SetValue(h, static_cast<int>(h % result->DiskQuads));
  }
  vtkNew<vtkUnsignedCharArray> onBoundary;
  onBoundary->SetName("OnBoundary");
  onBoundary->SetNumberOfTuples(static_cast<vtkIdType>(mesh.Points.size()));
  for (size_t v = 0; v < mesh.Points.size(); ++v)
  {
    onBoundary->SetValue(static_cast<vtkIdType>(v), v < quads.Points.size() ? 1 : 0);
  }

  // Scaled Jacobian (vtkMeshQuality, the Verdict definition), in the normalized frame: a hex of size 1e-150 has a
  // volume that underflows.
  vtkNew<vtkUnstructuredGrid> copy;
  copy->ShallowCopy(output);
  vtkNew<vtkPoints> normalized;
  normalized->SetDataTypeToDouble();
  normalized->SetNumberOfPoints(static_cast<vtkIdType>(normalizedPoints.size()));
  for (size_t v = 0; v < normalizedPoints.size(); ++v)
  {
    normalized->SetPoint(static_cast<vtkIdType>(v), normalizedPoints[v].data());
  }
  copy->SetPoints(normalized);
  vtkNew<vtkMeshQuality> quality;
  quality->SetInputData(copy);
  quality->SetHexQualityMeasureToScaledJacobian();
  quality->Update();
  vtkDataArray* jacobian = vtkDataSet::SafeDownCast(quality->GetOutput())->GetCellData()->GetArray("Quality");
  vtkNew<vtkDoubleArray> scaled;
  scaled->SetName("ScaledJacobian");
  scaled->SetNumberOfTuples(numHexes);
  double minimum = numHexes > 0 ? 1.0 : 0.0, sum = 0.0;
  int inverted = 0;
  for (vtkIdType h = 0; h < numHexes; ++h)
  {
    const double q = jacobian ? jacobian->GetTuple1(h) : cm::HexMinCornerScaledJacobian(mesh, static_cast<int>(h));
    scaled->SetValue(h, q);
    minimum = std::min(minimum, q);
    sum += q;
    inverted += q <= 0.0;
  }
  output->GetCellData()->AddArray(scaled);
  output->GetCellData()->AddArray(layer);
  output->GetCellData()->AddArray(diskQuad);
  output->GetPointData()->AddArray(onBoundary);

  vtkFieldData* fd = output->GetFieldData();
  cm::SetFieldValue(fd, "HexCount", static_cast<int>(numHexes));
  cm::SetFieldValue(fd, "MinScaledJacobian", minimum);
  cm::SetFieldValue(fd, "MeanScaledJacobian", numHexes > 0 ? sum / static_cast<double>(numHexes) : 0.0);
  cm::SetFieldValue(fd, "InvertedHexes", inverted);
  cm::SetFieldValue(fd, "BoundaryMatchesInput", result->BoundaryMatchesInput ? 1 : 0);
  // (valence, count) pairs: interior edges of valence ≠ 4, boundary edges of valence ≠ 2.
  cm::SetFieldArray(fd, "InteriorSingularEdges", 2, cm::HexSingularEdges::Pairs(result->SingularEdges.Interior));
  cm::SetFieldArray(fd, "BoundarySingularEdges", 2, cm::HexSingularEdges::Pairs(result->SingularEdges.Boundary));
  cm::SetFieldValue(fd, "Volume", result->Volume);
  cm::SetFieldValue(fd, "QuadSurfaceVolume", result->QuadSurfaceVolume);
  cm::SetFieldValue(fd, "LeafEdges", result->Structure.LeafEdges);
  cm::SetFieldValue(fd, "Rows", result->Structure.Rows);
  cm::SetFieldValue(fd, "Twist", result->Structure.Twist);
  cm::SetFieldValue(fd, "BlockSize", result->BlockSize);
  cm::SetFieldValue(fd, "Rings", result->Rings);
  cm::SetFieldValue(fd, "InvertedBeforeUntangling", result->InvertedBeforeUntangling);
  cm::SetFieldValue(fd, "UntangledVertices", result->UntangledVertices);
  cm::SetFieldValue(fd, "GlobalUntanglingFrom", result->GlobalUntangling.InvertedBefore);
  cm::SetFieldValue(fd, "GlobalUntanglingLeft", result->GlobalUntangling.InvertedAfter);
  cm::SetFieldValue(fd, "Tetrahedra", result->Tetrahedra);
  cm::SetFieldValue(fd, "TetPoints", result->TetPoints);
  cm::SetFieldValue(fd, "NotLocated", result->NotLocated);
  this->Result = std::move(result);
  return 1;
}
