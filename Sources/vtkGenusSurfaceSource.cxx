#include "vtkGenusSurfaceSource.h"

#include <vtkDoubleArray.h>
#include <vtkFlyingEdges3D.h>
#include <vtkImageData.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkReverseSense.h>

#include <cmath>
#include <vector>

vtkStandardNewMacro(vtkGenusSurfaceSource);

vtkGenusSurfaceSource::vtkGenusSurfaceSource()
{
  this->SetNumberOfInputPorts(0);
}

int vtkGenusSurfaceSource::RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  const int g = this->Genus;
  const double t = this->Thickness;
  // q(x, y) = y² + p(x); q / |∇q| approximates the signed distance to the chain of loops (and stays bounded
  // at the crossings, where ∇q = 0), so |q / |∇q|| ≤ t is a band of width 2t around the chain.
  auto p = [g](double x, double& derivative) {
    double value = x * (x - g);
    double d = 2.0 * x - g;
    for (int k = 1; k < g; ++k)
    {
      const double f = (x - k) * (x - k);
      d = d * f + value * 2.0 * (x - k);
      value *= f;
    }
    derivative = d;
    return value;
  };
  auto chainDistance = [&](double x, double y) {
    double dp = 0.0;
    const double q = y * y + p(x, dp);
    return q / std::sqrt(dp * dp + 4.0 * y * y + 1e-12);
  };
  // Bounding box: the loops lie in 0 <= x <= g and below the largest |y| with q = 0.
  double yMax = 0.0;
  for (int i = 0; i <= 1000; ++i)
  {
    double dp = 0.0;
    yMax = std::max(yMax, std::sqrt(std::max(0.0, -p(g * i / 1000.0, dp))));
  }
  // d underestimates the distance away from the chain (d ≈ |y|/2 for large |y|): leave room for that.
  const double pad = 2.0 / this->Resolution;
  const double bounds[6] = { -3.0 * t - pad, g + 3.0 * t + pad, -(yMax + 3.0 * t + pad), yMax + 3.0 * t + pad,
    -(this->Flatness * t + pad), this->Flatness * t + pad };
  const double h = 1.0 / this->Resolution;
  int dims[3];
  for (int a = 0; a < 3; ++a)
  {
    dims[a] = static_cast<int>(std::ceil((bounds[2 * a + 1] - bounds[2 * a]) / h)) + 1;
  }
  vtkNew<vtkImageData> grid;
  grid->SetDimensions(dims);
  grid->SetOrigin(bounds[0], bounds[2], bounds[4]);
  grid->SetSpacing(h, h, h);
  vtkNew<vtkDoubleArray> values;
  values->SetName("F");
  values->SetNumberOfTuples(static_cast<vtkIdType>(dims[0]) * dims[1] * dims[2]);
  std::vector<double> planar(static_cast<size_t>(dims[0]) * dims[1]);
  for (int j = 0; j < dims[1]; ++j)
  {
    for (int i = 0; i < dims[0]; ++i)
    {
      planar[static_cast<size_t>(j) * dims[0] + i] = chainDistance(bounds[0] + i * h, bounds[2] + j * h);
    }
  }
  vtkIdType id = 0;
  for (int k = 0; k < dims[2]; ++k)
  {
    const double zz = (bounds[4] + k * h) / this->Flatness;
    for (size_t ij = 0; ij < planar.size(); ++ij, ++id)
    {
      // Negative inside the tube of radius t around the chain (an ellipse of axes t, Flatness·t in section).
      double value = std::sqrt(planar[ij] * planar[ij] + zz * zz) - t;
      // Keep samples away from the level: a contour through a grid point makes zero-area triangles.
      if (std::abs(value) < 1e-3 * h)
      {
        value = value < 0.0 ? -1e-3 * h : 1e-3 * h;
      }
      const int i = static_cast<int>(ij % dims[0]), j = static_cast<int>(ij / dims[0]);
      if (i == 0 || j == 0 || k == 0 || i == dims[0] - 1 || j == dims[1] - 1 || k == dims[2] - 1)
      {
        value = std::max(value, h); // outside on the grid's faces, so the contour is always closed
      }
      values->SetValue(id, value);
    }
    this->UpdateProgress(0.8 * (k + 1) / dims[2]);
  }
  grid->GetPointData()->SetScalars(values);
  vtkNew<vtkFlyingEdges3D> contour;
  contour->SetInputData(grid);
  contour->SetValue(0, 0.0);
  contour->ComputeNormalsOff();
  contour->ComputeGradientsOff();
  contour->ComputeScalarsOff();
  // vtkFlyingEdges3D orients the triangles towards decreasing values, i.e. into the solid (F < 0 inside):
  // reverse them so the surface is outward oriented.
  vtkNew<vtkReverseSense> outward;
  outward->SetInputConnection(contour->GetOutputPort());
  outward->ReverseCellsOn();
  outward->ReverseNormalsOff();
  outward->Update();
  output->ShallowCopy(outward->GetOutput());
  return 1;
}

void vtkGenusSurfaceSource::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Genus: " << this->Genus << "\n";
  os << indent << "Resolution: " << this->Resolution << "\n";
  os << indent << "Thickness: " << this->Thickness << "\n";
  os << indent << "Flatness: " << this->Flatness << "\n";
}
