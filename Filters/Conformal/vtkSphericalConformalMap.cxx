#include "vtkSphericalConformalMap.h"

#include "MeshValidation.h"
#include "SphericalConformalMap.h"
#include "cmMeshConversion.h"

#include <vtkCellData.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>

vtkStandardNewMacro(vtkSphericalConformalMap);

vtkSphericalConformalMap::vtkSphericalConformalMap() = default;
vtkSphericalConformalMap::~vtkSphericalConformalMap() = default;

int vtkSphericalConformalMap::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0]);
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  this->Genus = -1;
  this->Result.reset();
  this->InvalidInput = true; // until the input has passed every check

  cm::SurfaceMesh mesh; // in its normalized frame (the map and its distortions are scale-free)
  cm::NormalizedFrame frame;
  cm::ValidationReport report;
  std::string error;
  if (!cm::ToValidSurface(input, cm::ValidationOptions(), mesh, report, error, &frame))
  {
    vtkErrorMacro(<< "vtkSphericalConformalMap: " << error);
    return 0;
  }
  for (const cm::MeshProblem& warning : report.Problems)
  {
    vtkWarningMacro(<< warning.Message);
  }
  this->Genus = report.Summary.Genus();
  if (this->Genus != 0)
  {
    vtkErrorMacro(<< "vtkSphericalConformalMap: surface has genus " << this->Genus
                  << ": only a genus-0 surface maps onto the sphere; use vtkHolomorphicOneForm (conformal "
                     "structure) and vtkQuadFromFoliation (quads) for genus >= 1");
    return 0;
  }
  this->UpdateProgress(0.1);
  this->InvalidInput = false; // failures from here on are numerical

  cm::SphericalMapOptions options;
  options.ClampWeightsOnFlips = this->ClampWeightsOnFlips;
  options.CentringTolerance = this->CentringTolerance;
  auto result = std::make_unique<cm::SphericalMap>();
  if (!cm::ComputeSphericalConformalMap(mesh, *report.Topology, options, *result, error))
  {
    vtkErrorMacro(<< "vtkSphericalConformalMap: " << error);
    return 0;
  }
  if (!result->Bijective)
  {
    vtkWarningMacro(<< "vtkSphericalConformalMap: the map is not bijective: " << result->FlippedFaces
                    << " triangles are flipped on the sphere (degree " << result->Degree << ")");
  }
  this->UpdateProgress(0.9);

  output->ShallowCopy(input);
  vtkNew<vtkDoubleArray> sphere;
  sphere->SetName("SphereCoordinates");
  sphere->SetNumberOfComponents(3);
  sphere->SetNumberOfTuples(mesh.NumberOfPoints());
  for (int i = 0; i < mesh.NumberOfPoints(); ++i)
  {
    sphere->SetTuple(i, result->Sphere[i].data());
  }
  output->GetPointData()->AddArray(sphere);
  vtkNew<vtkDoubleArray> distortion, areaRatio;
  distortion->SetName("ConformalDistortion");
  areaRatio->SetName("AreaRatio");
  distortion->SetNumberOfTuples(mesh.NumberOfFaces());
  areaRatio->SetNumberOfTuples(mesh.NumberOfFaces());
  for (int f = 0; f < mesh.NumberOfFaces(); ++f)
  {
    distortion->SetValue(f, result->Distortion[f]);
    areaRatio->SetValue(f, result->AreaRatio[f]);
  }
  output->GetCellData()->AddArray(distortion);
  output->GetCellData()->AddArray(areaRatio);

  vtkFieldData* fd = output->GetFieldData();
  cm::SetFieldValue(fd, "Genus", 0);
  cm::SetFieldValue(fd, "Bijective", result->Bijective ? 1 : 0);
  cm::SetFieldValue(fd, "FlippedFaces", result->FlippedFaces);
  cm::SetFieldValue(fd, "Degree", result->Degree);
  cm::SetFieldValue(fd, "MeanConformalDistortion", result->MeanDistortion);
  cm::SetFieldValue(fd, "MaxConformalDistortion", result->MaxDistortion);
  cm::SetFieldValue(fd, "MinAreaRatio", result->MinAreaRatio);
  cm::SetFieldValue(fd, "MaxAreaRatio", result->MaxAreaRatio);
  cm::SetFieldValue(fd, "CentroidNorm", result->CentroidNorm);
  cm::SetFieldValue(fd, "CentringIterations", result->CentringIterations);
  cm::SetFieldValue(fd, "NegativeCotanWeights", result->NegativeWeights);
  cm::SetFieldValue(fd, "WeightFloor", result->WeightFloor);
  cm::SetFieldValue(fd, "PunctureFace", result->PunctureFace);
  cm::SetFieldValue(fd, "AnchorFace", result->AnchorFace);
  this->Result = std::move(result);
  return 1;
}

void vtkSphericalConformalMap::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "ClampWeightsOnFlips: " << this->ClampWeightsOnFlips << "\n";
  os << indent << "CentringTolerance: " << this->CentringTolerance << "\n";
  os << indent << "Genus: " << this->Genus << "\n";
}
