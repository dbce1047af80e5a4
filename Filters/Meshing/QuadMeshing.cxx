#include "QuadMeshing.h"

#include <Eigen/LU>

#include <chrono>
#include <cmath>

namespace cm
{

namespace
{
double MillisecondsSince(std::chrono::steady_clock::time_point start)
{
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}
} // namespace

double SurfaceArea(const SurfaceMesh& mesh)
{
  double area = 0.0;
  for (int f = 0; f < mesh.NumberOfFaces(); ++f)
  {
    const auto t = Triangle(mesh, f);
    area += 0.5 * (mesh.Points[t[1]] - mesh.Points[t[0]]).cross(mesh.Points[t[2]] - mesh.Points[t[0]]).norm();
  }
  return area;
}

bool FoliationForms(const HolomorphicForms& forms, const std::vector<int>& classPeriods, Eigen::VectorXd& h,
  Eigen::VectorXd& starH, std::string& error)
{
  const int g = forms.Genus;
  Eigen::VectorXd c(2 * g);
  if (classPeriods.empty())
  {
    for (int i = 0; i < g; ++i)
    {
      c[i] = 0.0;
      c[g + i] = 1.0;
    }
  }
  else if (static_cast<int>(classPeriods.size()) == 2 * g)
  {
    for (int i = 0; i < 2 * g; ++i)
    {
      c[i] = classPeriods[i];
    }
  }
  else
  {
    error = "the class needs 2g = " + std::to_string(2 * g) + " integer periods, got " +
      std::to_string(classPeriods.size());
    return false;
  }
  if (c.isZero())
  {
    error = "the class must not be zero";
    return false;
  }
  // Canonical cycle i = Σ_j CycleCoordinates(i, j) γ_j and ∮_{γ_j} Harmonic_k = δ_jk: h = Σ y_k Harmonic_k
  // with CycleCoordinates · y = c (an integer solution: the matrix is unimodular).
  const Eigen::MatrixXd coordinates = forms.CycleCoordinates.cast<double>();
  if (coordinates.rows() != 2 * g || coordinates.cols() != 2 * g)
  {
    error = "the holomorphic forms carry no canonical cycle coordinates";
    return false;
  }
  Eigen::VectorXd y = coordinates.fullPivLu().solve(c);
  for (int k = 0; k < y.size(); ++k)
  {
    y[k] = std::round(y[k]);
  }
  h = forms.Harmonic * y;
  starH = forms.Conjugate * y;
  return true;
}

std::array<double, 2> GridScales(const QuadMeshingOptions& options, double surfaceArea, double formArea)
{
  const double target = options.TargetEdgeLength > 0.0
    ? surfaceArea / (options.TargetEdgeLength * options.TargetEdgeLength)
    : options.TargetQuadCount;
  return GridScalesForQuadCount(formArea, target);
}

bool QuadMeshFromForms(const SurfaceMesh& mesh, const MeshTopology& topology, const Eigen::VectorXd& du,
  const Eigen::VectorXd& dv, const std::vector<Zero>& zeros, const QuadMeshingOptions& options,
  QuadMeshingResult& result, std::string& error)
{
  if (!(options.TargetEdgeLength > 0.0) && !(options.TargetQuadCount >= 1.0))
  {
    error = "give a positive target edge length or a target quad count of at least 1";
    return false;
  }
  auto start = std::chrono::steady_clock::now();
  result.Zeros = zeros;
  result.SurfaceArea = SurfaceArea(mesh);
  result.FormArea = FormWedgeArea(topology, du, dv);
  if (!(result.FormArea > 0.0))
  {
    error = "the foliation forms have no positive area (∫ du ∧ dv = " + std::to_string(result.FormArea) + ")";
    return false;
  }
  const auto scales = GridScales(options, result.SurfaceArea, result.FormArea);
  IntegerGridMapOptions mapOptions;
  mapOptions.ScaleU = scales[0];
  mapOptions.ScaleV = scales[1];
  mapOptions.EvenLeaves = options.EvenLeaves;
  if (!ComputeIntegerGridMap(mesh, topology, du, dv, zeros, mapOptions, result.Map, error))
  {
    return false;
  }
  result.GridMapMs = MillisecondsSince(start);
  start = std::chrono::steady_clock::now();
  if (!ExtractQuads(mesh, topology, result.Map, result.Quads, error))
  {
    return false;
  }
  result.Check = CheckQuadMesh(result.Quads);
  result.ExtractionMs = MillisecondsSince(start);
  return true;
}

bool QuadMeshFromSurface(const SurfaceMesh& mesh, const MeshTopology& topology, const QuadMeshingOptions& options,
  QuadMeshingResult& result, std::string& error)
{
  const auto start = std::chrono::steady_clock::now();
  HolomorphicFormsOptions formOptions;
  formOptions.HodgeStar = options.HodgeStar;
  if (!ComputeHolomorphicForms(mesh, topology, formOptions, result.Forms, error))
  {
    return false;
  }
  if (!FoliationForms(result.Forms, options.ClassPeriods, result.H, result.StarH, error))
  {
    return false;
  }
  result.ClassPeriods = options.ClassPeriods;
  result.FormsMs = MillisecondsSince(start);
  const std::vector<Zero> zeros = ZerosOfForm(topology, result.H);
  return QuadMeshFromForms(mesh, topology, -result.StarH, result.H, zeros, options, result, error);
}

} // namespace cm
