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
#include <vtkUnsignedCharArray.h>
#include <vtkUnstructuredGrid.h>

#include <algorithm>

vtkStandardNewMacro(vtkHexSweep);

vtkHexSweep::vtkHexSweep()
{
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

int vtkHexSweep::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  return 1;
}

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
  auto result = std::make_unique<cm::HexSweepResult>();
  const cm::HexSweepStatus status = cm::SweepHexMesh(quads, options, *result, error);
  if (status != cm::HexSweepStatus::Ok)
  {
    this->InvalidInput = status == cm::HexSweepStatus::InvalidInput;
    vtkErrorMacro(<< "vtkHexSweep: " << error);
    return 0;
  }
  this->InvalidInput = false;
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

  // Scaled Jacobian (vtkMeshQuality, the Verdict definition).
  vtkNew<vtkUnstructuredGrid> copy;
  copy->ShallowCopy(output);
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
  cm::SetFieldValue(fd, "Volume", result->Volume);
  cm::SetFieldValue(fd, "QuadSurfaceVolume", result->QuadSurfaceVolume);
  cm::SetFieldValue(fd, "LeafEdges", result->Structure.LeafEdges);
  cm::SetFieldValue(fd, "Rows", result->Structure.Rows);
  cm::SetFieldValue(fd, "Twist", result->Structure.Twist);
  cm::SetFieldValue(fd, "BlockSize", result->BlockSize);
  cm::SetFieldValue(fd, "Rings", result->Rings);
  cm::SetFieldValue(fd, "InvertedBeforeUntangling", result->InvertedBeforeUntangling);
  cm::SetFieldValue(fd, "UntangledVertices", result->UntangledVertices);
  cm::SetFieldValue(fd, "Tetrahedra", result->Tetrahedra);
  cm::SetFieldValue(fd, "TetPoints", result->TetPoints);
  cm::SetFieldValue(fd, "NotLocated", result->NotLocated);
  this->Result = std::move(result);
  return 1;
}
