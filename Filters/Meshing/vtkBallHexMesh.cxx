#include "vtkBallHexMesh.h"

#include "BallHexMesh.h"
#include "CubeMapQuads.h"
#include "MeshValidation.h"
#include "SphericalConformalMap.h"
#include "Timing.h"
#include "cmMeshConversion.h"
#include "vtkQuadFromCubeMap.h"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkDoubleArray.h>
#include <vtkExecutive.h>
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
#include <vtkUnsignedCharArray.h>
#include <vtkUnstructuredGrid.h>

#include <algorithm>
#include <chrono>

vtkStandardNewMacro(vtkBallHexMesh);

vtkBallHexMesh::vtkBallHexMesh()
{
  this->SetNumberOfInputPorts(2);
  this->SetNumberOfOutputPorts(2);
  this->SetTetGenSwitches("pYq1.5Q");
}

vtkBallHexMesh::~vtkBallHexMesh()
{
  this->SetTetGenSwitches(nullptr);
}

void vtkBallHexMesh::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "TargetQuadCount: " << this->TargetQuadCount << "\n";
  os << indent << "Counts: " << this->Counts[0] << " " << this->Counts[1] << " " << this->Counts[2] << "\n";
  os << indent << "AreaBalance: " << this->AreaBalance << "\n";
  os << indent << "Padding: " << this->Padding << "\n";
  os << indent << "PaddingThickness: " << this->PaddingThickness << "\n";
  os << indent << "ParameterDomain: " << (this->ParameterDomain == BALL ? "ball" : "box") << "\n";
  os << indent << "TetGenSwitches: " << (this->TetGenSwitches ? this->TetGenSwitches : "(none)") << "\n";
  os << indent << "ImprovementSweeps: " << this->ImprovementSweeps << "\n";
  os << indent << "ImprovementTarget: " << this->ImprovementTarget << "\n";
  os << indent << "SmoothingIterations: " << this->SmoothingIterations << "\n";
  os << indent << "QuadsGiven: " << this->QuadsGiven << "\n";
  os << indent << "InvalidInput: " << this->InvalidInput << "\n";
}

int vtkBallHexMesh::FillInputPortInformation(int port, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  if (port == 1)
  {
    info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
  }
  return 1;
}

int vtkBallHexMesh::FillOutputPortInformation(int port, vtkInformation* info)
{
  info->Set(vtkDataObject::DATA_TYPE_NAME(), port == 1 ? "vtkPolyData" : "vtkUnstructuredGrid");
  return 1;
}

namespace
{

vtkSmartPointer<vtkPoints> ToVtkPoints(const std::vector<Eigen::Vector3d>& x)
{
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(static_cast<vtkIdType>(x.size()));
  for (size_t v = 0; v < x.size(); ++v)
  {
    points->SetPoint(static_cast<vtkIdType>(v), x[v].data());
  }
  return points;
}

// The quads as vtkPolyData (points in world coordinates) with their lattice coordinates.
vtkSmartPointer<vtkPolyData> QuadPolyData(const cm::CubeMapQuadMesh& quads, vtkPoints* points)
{
  vtkNew<vtkCellArray> cells;
  for (const auto& q : quads.Quads)
  {
    const vtkIdType ids[4] = { q[0], q[1], q[2], q[3] };
    cells->InsertNextCell(4, ids);
  }
  vtkNew<vtkIntArray> lattice;
  lattice->SetName("Lattice");
  lattice->SetNumberOfComponents(3);
  lattice->SetNumberOfTuples(static_cast<vtkIdType>(quads.Lattice.size()));
  for (size_t p = 0; p < quads.Lattice.size(); ++p)
  {
    lattice->SetTypedTuple(static_cast<vtkIdType>(p), quads.Lattice[p].data());
  }
  auto polyData = vtkSmartPointer<vtkPolyData>::New();
  polyData->SetPoints(points);
  polyData->SetPolys(cells);
  polyData->GetPointData()->AddArray(lattice);
  return polyData;
}

} // namespace

int vtkBallHexMesh::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0]);
  vtkUnstructuredGrid* output = vtkUnstructuredGrid::GetData(outputVector, 0);
  vtkPolyData* quadOutput = vtkPolyData::GetData(outputVector, 1);
  this->Result.reset();
  this->Quads.reset();
  this->InvalidInput = true; // until the input has passed every check

  cm::SurfaceMesh mesh;
  cm::ValidationReport report;
  std::string error;
  cm::NormalizedFrame frame; // everything is computed in the normalized frame and mapped back at the end
  if (!cm::ToValidSurface(input, cm::ValidationOptions(), mesh, report, error, &frame))
  {
    vtkErrorMacro(<< "vtkBallHexMesh: " << error);
    return 0;
  }
  const int genus = report.Summary.Genus();
  if (genus != 0)
  {
    vtkErrorMacro(<< "vtkBallHexMesh: surface has genus " << genus
                  << ": the ball hex mesh needs genus 0 (a solid ball); vtkHexSweep meshes genus-1 solid tori "
                     "(from vtkQuadFromFoliation's sweepable quads)");
    return 0;
  }

  // The quads: input 1's (vtkQuadFromCubeMap's result on this surface), or computed here.
  vtkPolyData* givenQuads = this->GetNumberOfInputConnections(1) > 0 ? vtkPolyData::GetData(inputVector[1]) : nullptr;
  double sphereMs = 0.0, quadsMs = 0.0;
  this->QuadsGiven = givenQuads != nullptr;
  const bool haveQuads =
    givenQuads ? this->GivenQuads(givenQuads, mesh, frame, error) : this->ComputeQuads(mesh, report, sphereMs, quadsMs);
  if (!haveQuads)
  {
    if (givenQuads)
    {
      vtkErrorMacro(<< "vtkBallHexMesh: " << error);
    }
    this->Quads.reset();
    return 0;
  }
  const cm::CubeMapQuadMesh* quads = this->Quads.get();
  this->UpdateProgress(0.3);

  cm::BallHexOptions options;
  options.Padding = this->Padding;
  options.PaddingThickness = this->PaddingThickness;
  options.Domain = this->ParameterDomain == BALL ? cm::BallParameterDomain::Ball : cm::BallParameterDomain::Box;
  if (this->TetGenSwitches)
  {
    options.TetGenSwitches = this->TetGenSwitches;
  }
  options.Improvement.Sweeps = this->ImprovementSweeps;
  options.Improvement.Target = this->ImprovementTarget;
  options.Improvement.SmoothingIterations = this->SmoothingIterations;
  auto result = std::make_unique<cm::BallHexResult>();
  const cm::BallHexStatus status = cm::BuildBallHexMesh(mesh, *quads, options, *result, error);
  this->InvalidInput = status == cm::BallHexStatus::InvalidInput;
  if (status != cm::BallHexStatus::Ok)
  {
    vtkErrorMacro(<< "vtkBallHexMesh: " << error);
    this->Quads.reset();
    return 0;
  }
  this->UpdateProgress(0.9);

  // Cells in the normalized frame first, for vtkMeshQuality (a hex of size 1e-150 has a volume that underflows).
  const cm::HexMesh& hexes = result->Mesh;
  const vtkIdType numHexes = static_cast<vtkIdType>(hexes.Hexes.size());
  vtkNew<vtkCellArray> cells;
  cells->AllocateExact(numHexes, 8 * numHexes);
  for (const auto& hex : hexes.Hexes)
  {
    const vtkIdType ids[8] = { hex[0], hex[1], hex[2], hex[3], hex[4], hex[5], hex[6], hex[7] };
    cells->InsertNextCell(8, ids);
  }
  vtkNew<vtkUnstructuredGrid> normalized;
  normalized->SetPoints(ToVtkPoints(hexes.Points));
  normalized->SetCells(VTK_HEXAHEDRON, cells);
  vtkNew<vtkMeshQuality> quality;
  quality->SetInputData(normalized);
  quality->SetHexQualityMeasureToScaledJacobian();
  quality->Update();
  vtkDataArray* measured = vtkDataSet::SafeDownCast(quality->GetOutput())->GetCellData()->GetArray("Quality");
  vtkNew<vtkDoubleArray> scaled;
  scaled->SetName("ScaledJacobian");
  scaled->SetNumberOfTuples(numHexes);
  vtkNew<vtkUnsignedCharArray> padding;
  padding->SetName("Padding");
  padding->SetNumberOfTuples(numHexes);
  double minimum = numHexes > 0 ? 1.0 : 0.0, sum = 0.0;
  int inverted = 0;
  for (vtkIdType h = 0; h < numHexes; ++h)
  {
    const double q = measured ? measured->GetTuple1(h) : cm::HexMinCornerScaledJacobian(hexes, static_cast<int>(h));
    scaled->SetValue(h, q);
    minimum = std::min(minimum, q);
    sum += q;
    inverted += q <= 0.0;
    // BuildBallHexMesh appends the padding layer after the lattice cells.
    padding->SetValue(h, h >= numHexes - result->PaddingHexes ? 1 : 0);
  }

  // Back to the input's units; the quad points are the same numbers in both outputs (input 1's own, when given).
  std::vector<Eigen::Vector3d> world = hexes.Points;
  cm::ToWorld(frame, world);
  for (int p = 0; givenQuads && p < result->QuadPoints; ++p)
  {
    givenQuads->GetPoint(p, world[p].data());
  }
  vtkSmartPointer<vtkPoints> points = ToVtkPoints(world);
  output->SetPoints(points);
  output->SetCells(VTK_HEXAHEDRON, cells);
  output->GetCellData()->AddArray(scaled);
  output->GetCellData()->AddArray(padding);
  vtkNew<vtkUnsignedCharArray> onBoundary;
  onBoundary->SetName("OnBoundary");
  onBoundary->SetNumberOfTuples(static_cast<vtkIdType>(world.size()));
  for (size_t v = 0; v < world.size(); ++v)
  {
    onBoundary->SetValue(static_cast<vtkIdType>(v), static_cast<int>(v) < result->QuadPoints ? 1 : 0);
  }
  output->GetPointData()->AddArray(onBoundary);
  vtkNew<vtkPoints> quadPoints;
  quadPoints->SetDataTypeToDouble();
  quadPoints->SetNumberOfPoints(result->QuadPoints);
  for (int p = 0; p < result->QuadPoints; ++p)
  {
    quadPoints->SetPoint(p, world[p].data());
  }
  if (givenQuads)
  {
    quadOutput->ShallowCopy(givenQuads);
  }
  else
  {
    quadOutput->ShallowCopy(QuadPolyData(*quads, quadPoints));
  }

  const double cube = frame.Scale * frame.Scale * frame.Scale;
  vtkFieldData* fd = output->GetFieldData();
  cm::SetFieldValue(fd, "Genus", 0);
  cm::SetFieldString(fd, "Method", "cube_map");
  cm::SetFieldValue(fd, "HexCount", static_cast<int>(numHexes));
  cm::SetFieldValue(fd, "QuadCount", static_cast<int>(quads->Quads.size()));
  cm::SetFieldValue(fd, "PaddingHexes", result->PaddingHexes);
  cm::SetFieldArray(fd, "Counts", 3,
    { double(result->Counts[0]), double(result->Counts[1]), double(result->Counts[2]) });
  cm::SetFieldValue(fd, "MinScaledJacobian", minimum);
  cm::SetFieldValue(fd, "MeanScaledJacobian", numHexes > 0 ? sum / static_cast<double>(numHexes) : 0.0);
  cm::SetFieldValue(fd, "InvertedHexes", inverted);
  cm::SetFieldValue(fd, "Volume", result->Volume * cube);
  cm::SetFieldValue(fd, "EnclosedVolume", result->QuadSurfaceVolume * cube);
  cm::SetFieldValue(fd, "BoundaryMatchesQuads", result->BoundaryMatchesQuads ? 1 : 0);
  // (valence, count) pairs: interior edges of valence ≠ 4, boundary edges of valence ≠ 2.
  cm::SetFieldArray(fd, "InteriorSingularEdges", 2, cm::HexSingularEdges::Pairs(result->SingularEdges.Interior));
  cm::SetFieldArray(fd, "BoundarySingularEdges", 2, cm::HexSingularEdges::Pairs(result->SingularEdges.Boundary));
  cm::SetFieldValue(fd, "FoldedQuads", quads->FoldedQuads);
  cm::SetFieldValue(fd, "InvertedBeforeImprovement", result->InvertedBeforeImprovement);
  cm::SetFieldValue(fd, "GlobalUntanglingFrom", result->Improvement.Global.InvertedBefore);
  cm::SetFieldValue(fd, "GlobalUntanglingLeft", result->Improvement.Global.InvertedAfter);
  cm::SetFieldValue(fd, "NotLocated", result->NotLocated);
  cm::SetFieldValue(fd, "ImprovementReverted", result->ImprovementReverted ? 1 : 0);
  cm::SetFieldValue(fd, "Tetrahedra", result->Tetrahedra);
  cm::SetFieldValue(fd, "TetPoints", result->TetPoints);
  cm::SetFieldValue(fd, "TetrahedralizedQuads", result->TetrahedralizedQuads ? 1 : 0);
  cm::SetFieldValue(fd, "QuadsGiven", givenQuads ? 1 : 0);
  cm::SetFieldValue(fd, "SphereMapMs", sphereMs);
  cm::SetFieldValue(fd, "QuadsMs", quadsMs);
  cm::SetFieldValue(fd, "HexMs", result->TotalMs);
  if (inverted > 0 || quads->FoldedQuads > 0)
  {
    vtkWarningMacro(<< "vtkBallHexMesh: " << inverted << " inverted hexes (" << quads->FoldedQuads
                    << " boundary quads fold against the surface)");
  }
  this->Result = std::move(result);
  return 1;
}

bool vtkBallHexMesh::ComputeQuads(
  const cm::SurfaceMesh& mesh, const cm::ValidationReport& report, double& sphereMs, double& quadsMs)
{
  std::string error;
  auto clock = std::chrono::steady_clock::now();
  cm::SphericalMap map;
  this->InvalidInput = false;
  if (!cm::ComputeSphericalConformalMap(mesh, *report.Topology, cm::SphericalMapOptions(), map, error))
  {
    vtkErrorMacro(<< "vtkBallHexMesh: " << error);
    return false;
  }
  if (!map.Bijective)
  {
    vtkWarningMacro(<< "vtkBallHexMesh: the spherical map flips " << map.FlippedFaces
                    << " triangles; quads and hexes there may fold");
  }
  sphereMs = cm::MillisecondsSince(clock);
  this->UpdateProgress(0.2);

  clock = std::chrono::steady_clock::now();
  cm::CubeMapOptions cubeOptions;
  cubeOptions.TargetQuadCount = this->TargetQuadCount;
  cubeOptions.Counts = { this->Counts[0], this->Counts[1], this->Counts[2] };
  cubeOptions.AreaBalance = this->AreaBalance;
  this->Quads = std::make_unique<cm::CubeMapQuadMesh>();
  if (!cm::ComputeCubeMapQuads(mesh, map.Sphere, cubeOptions, *this->Quads, error))
  {
    vtkErrorMacro(<< "vtkBallHexMesh: " << error);
    return false;
  }
  quadsMs = cm::MillisecondsSince(clock);
  return true;
}

bool vtkBallHexMesh::GivenQuads(
  vtkPolyData* quads, const cm::SurfaceMesh& surface, const cm::NormalizedFrame& frame, std::string& error)
{
  // The polydata has the points and quads but not the layout (frame on the sphere, grid angles): that is the
  // producing vtkQuadFromCubeMap's result, which must describe this very polydata.
  // ParaView puts a pass-through filter (vtkPVPostFilter) after every output port: look a few filters upstream.
  // Whatever lies between, the checks below compare the polydata with the cube map's result point by point.
  vtkAlgorithm* upstream = this->GetInputAlgorithm(1, 0);
  for (int depth = 0; depth < 4 && upstream && !vtkQuadFromCubeMap::SafeDownCast(upstream) &&
       upstream->GetNumberOfInputPorts() > 0 && upstream->GetNumberOfInputConnections(0) == 1;
       ++depth)
  {
    upstream = upstream->GetInputAlgorithm(0, 0);
  }
  vtkQuadFromCubeMap* producer = vtkQuadFromCubeMap::SafeDownCast(upstream);
  const cm::CubeMapQuadMesh* layout = producer ? producer->GetResult() : nullptr;
  if (!layout)
  {
    error = "input 1 must be the output port of a vtkQuadFromCubeMap (SetInputConnection(1, "
            "quadFromCubeMap->GetOutputPort())): the hexes need its layout, which the polydata alone does not carry";
    return false;
  }
  const vtkIdType numPoints = quads->GetNumberOfPoints();
  bool same = static_cast<size_t>(numPoints) == layout->Points.size() &&
    static_cast<size_t>(quads->GetNumberOfCells()) == layout->Quads.size() &&
    static_cast<int>(layout->VertexSphere.size()) == surface.NumberOfPoints() &&
    layout->PointFace.size() == layout->Points.size() && layout->PointBarycentric.size() == layout->Points.size();
  // The quads must be the polydata's cells and its points the result's: else they were edited after the cube map.
  for (vtkIdType c = 0; same && c < quads->GetNumberOfCells(); ++c)
  {
    vtkIdType count = 0;
    const vtkIdType* ids = nullptr;
    quads->GetPolys()->GetCellAtId(c, count, ids);
    const auto& q = layout->Quads[c];
    same = count == 4 && ids[0] == q[0] && ids[1] == q[1] && ids[2] == q[2] && ids[3] == q[3];
  }
  for (vtkIdType p = 0; same && p < numPoints; ++p)
  {
    Eigen::Vector3d world;
    quads->GetPoint(p, world.data());
    same = world == layout->Points[p]; // vtkQuadFromCubeMap's result is in the input's units, like its output
    // ... and on this surface: at its barycentric coordinates in its input triangle (normalized frame, diagonal 1).
    const int face = layout->PointFace[p];
    if (same && face >= 0 && face < surface.NumberOfFaces())
    {
      const auto corner = cm::Triangle(surface, face);
      const Eigen::Vector3d& b = layout->PointBarycentric[p];
      const Eigen::Vector3d onSurface =
        b[0] * surface.Points[corner[0]] + b[1] * surface.Points[corner[1]] + b[2] * surface.Points[corner[2]];
      same = (frame.ToNormalized(world) - onSurface).norm() <= 1e-9;
    }
    else
    {
      same = false;
    }
  }
  if (!same || quads->GetPolys()->GetNumberOfCells() != quads->GetNumberOfCells())
  {
    error = "the quads of input 1 are not vtkQuadFromCubeMap's quads of input 0 (points, quads or surface "
            "differ); connect the cube map of the same surface";
    return false;
  }
  // Into this filter's normalized frame, which is the cube map's too (both normalize the same input).
  this->Quads = std::make_unique<cm::CubeMapQuadMesh>(*layout);
  cm::ToNormalized(frame, this->Quads->Points);
  this->Quads->Extents /= frame.Scale;
  return true;
}
