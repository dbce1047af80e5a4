#include "vtkQuadScaledJacobian.h"

#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkDoubleArray.h>
#include <vtkMeshQuality.h>
#include <vtkNew.h>
#include <vtkPolyData.h>

#include <algorithm>

namespace cm
{

void AddQuadScaledJacobian(vtkPolyData* quads, double& minimum, double& mean, const std::vector<double>* fallback)
{
  vtkNew<vtkMeshQuality> quality;
  quality->SetInputData(quads);
  quality->SetQuadQualityMeasureToScaledJacobian();
  quality->Update();
  vtkDataArray* measured = quality->GetOutput()->GetCellData()->GetArray("Quality");
  const vtkIdType numQuads = quads->GetNumberOfCells();
  vtkNew<vtkDoubleArray> jacobian;
  jacobian->SetName("ScaledJacobian");
  jacobian->SetNumberOfTuples(numQuads);
  minimum = 1.0;
  double sum = 0.0;
  for (vtkIdType q = 0; q < numQuads; ++q)
  {
    const double j = measured ? measured->GetComponent(q, 0) : (fallback ? (*fallback)[q] : 0.0);
    jacobian->SetValue(q, j);
    minimum = std::min(minimum, j);
    sum += j;
  }
  mean = numQuads > 0 ? sum / static_cast<double>(numQuads) : 0.0;
  quads->GetCellData()->AddArray(jacobian);
}

} // namespace cm
