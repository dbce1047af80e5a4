#include "GenusZero.h"

#include "CubeMapQuads.h"
#include "QuadMeshing.h"
#include "vtkQuadFromCubeMap.h"

#include "cmMeshIO.h"

#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>

#include <chrono>
#include <cmath>
#include <iostream>
#include <map>

namespace cmesh
{

namespace
{

double Field(vtkPolyData* data, const char* name, double fallback = 0.0)
{
  vtkDataArray* array = data->GetFieldData()->GetArray(name);
  return array && array->GetNumberOfTuples() > 0 ? array->GetComponent(0, 0) : fallback;
}

// Valence histogram and the non-regular vertices of the `Valence` point array.
void Valences(vtkPolyData* quads, std::map<int, int>& histogram, Json& singular)
{
  singular = Json::array();
  vtkDataArray* valence = quads->GetPointData()->GetArray("Valence");
  for (vtkIdType p = 0; valence && p < valence->GetNumberOfTuples(); ++p)
  {
    const int k = static_cast<int>(valence->GetComponent(p, 0));
    ++histogram[k];
    if (k != 4)
    {
      singular.push_back({ { "vertex", p }, { "valence", k } });
    }
  }
}

} // namespace

std::string CubeMapGateFailure(vtkPolyData* quads)
{
  const vtkIdType v = quads->GetNumberOfPoints(), f = quads->GetNumberOfCells();
  if (f == 0)
  {
    return "no quads";
  }
  if (Field(quads, "ClosedManifold") != 1.0)
  {
    return "the quads are not a closed oriented manifold";
  }
  if (v - f != 2)
  {
    return "the quads have Euler characteristic " + std::to_string(v - f) + " instead of 2";
  }
  std::map<int, int> histogram;
  Json singular;
  Valences(quads, histogram, singular);
  long long curvature = 0; // Σ (4 − valence) = 4χ = 8 by Gauss–Bonnet
  for (const auto& [k, n] : histogram)
  {
    curvature += static_cast<long long>(4 - k) * n;
  }
  if (curvature != 8 || histogram[3] != 8 || singular.size() != 8)
  {
    return "the quads have " + std::to_string(singular.size()) + " irregular vertices (" +
      std::to_string(histogram[3]) + " of valence 3; Gauss-Bonnet residual " + std::to_string(curvature - 8) +
      "), not exactly the 8 box corners";
  }
  const int folded = static_cast<int>(Field(quads, "FoldedQuads"));
  if (folded > 0)
  {
    return std::to_string(folded) + " quads have a corner folded against the surface (the spherical map " +
      "shrinks protrusions; Documentation/GenusZero.md says what is not met yet)";
  }
  return {};
}

vtkSmartPointer<vtkQuadFromCubeMap> CubeMapQuads(
  const SurfaceInput& input, const Arguments& args, int defaultTarget, const std::string& command)
{
  for (const char* option : { "--class", "--tree-cotree", "--even-leaves", "--sweepable" })
  {
    if (args.Has(option))
    {
      throw BadInput(std::string(option) + " applies to surfaces of genus >= 1 (the foliation quads); '" +
        args.Positional[0] + "' has genus 0 and gets box-type cube-map quads");
    }
  }
  auto filter = vtkSmartPointer<vtkQuadFromCubeMap>::New();
  const ProgressLines progress(filter, "cube-map quads");
  ErrorCapture errors(filter);
  filter->SetInputData(input.Surface);
  if (args.Has("--size"))
  {
    const double size = args.GetDouble("--size", 0.0);
    if (!(size > 0.0))
    {
      throw BadInput("--size must be positive");
    }
    const double quads = cm::SurfaceArea(input.Mesh) / (size * size);
    filter->SetTargetQuadCount(static_cast<int>(std::min(std::max(std::round(quads), 6.0), 1e9)));
  }
  else
  {
    const int n = args.GetInt("--target-quads", defaultTarget);
    if (n < 6)
    {
      throw BadInput("--target-quads must be at least 6 on a genus-0 surface (the six faces of the box)");
    }
    filter->SetTargetQuadCount(n);
  }
  if (args.Has("--area-balance"))
  {
    const double balance = args.GetDouble("--area-balance", 1.0);
    if (!(balance >= 0.0 && balance <= 1.0))
    {
      throw BadInput("--area-balance must be between 0 and 1");
    }
    filter->SetAreaBalance(balance);
  }
  filter->SetComputeHausdorff(!args.Has("--no-hausdorff"));
  filter->Update();
  vtkPolyData* quads = filter->GetOutput();
  if (!filter->GetResult() || quads->GetNumberOfCells() == 0)
  {
    ThrowFilterFailure(args.Positional[0], errors, filter->GetInvalidInput());
  }
  const std::string failure = CubeMapGateFailure(quads);
  if (!failure.empty())
  {
    throw Failure("'" + args.Positional[0] + "': the cube-map quads did not pass the validation gate: " + failure);
  }
  if (!errors.Text().empty())
  {
    std::cerr << "cmesh " << command << ": warning: " << errors.Text() << "\n";
  }
  return filter;
}

Json CubeMapQuadsJson(vtkQuadFromCubeMap* filter)
{
  vtkPolyData* quads = filter->GetOutput();
  std::map<int, int> histogram;
  Json singular;
  Valences(quads, histogram, singular);
  Json valences = Json::object();
  for (const auto& [k, n] : histogram)
  {
    valences[std::to_string(k)] = n;
  }
  const cm::CubeMapQuadMesh& result = *filter->GetResult();
  Json json = Json::object();
  json["method"] = "cube_map";
  json["quads"] = quads->GetNumberOfCells();
  json["vertices"] = quads->GetNumberOfPoints();
  json["counts"] = { result.Counts[0], result.Counts[1], result.Counts[2] };
  json["singular_vertices"] = singular;
  json["valence_histogram"] = valences;
  json["gauss_bonnet_residual"] = 0; // held to it by CubeMapGateFailure
  json["closed_manifold"] = Field(quads, "ClosedManifold") == 1.0;
  json["folded_quads"] = static_cast<int>(Field(quads, "FoldedQuads"));
  json["min_scaled_jacobian"] = Field(quads, "MinScaledJacobian");
  json["mean_scaled_jacobian"] = Field(quads, "MeanScaledJacobian");
  const double hausdorff = Field(quads, "HausdorffRelative", -1.0);
  json["hausdorff_relative"] = hausdorff >= 0.0 ? Json(hausdorff) : Json(nullptr);
  if (hausdorff >= 0.0)
  {
    json["hausdorff_quad_to_input"] = Field(quads, "HausdorffQuadToInputRelative");
    json["hausdorff_input_to_quad"] = Field(quads, "HausdorffInputToQuadRelative");
  }
  json["sphere_map_bijective"] = Field(quads, "SphereMapBijective") == 1.0;
  json["area_equalized"] = Field(quads, "AreaEqualized") == 1.0;
  json["timings_ms"] = { { "sphere_map", Field(quads, "SphereMapMs") }, { "quads", Field(quads, "QuadsMs") } };
  return json;
}

int RunGenusZeroQuad(const Arguments& args, const SurfaceInput& input, double readMs)
{
  const auto start = std::chrono::steady_clock::now();
  vtkSmartPointer<vtkQuadFromCubeMap> filter = CubeMapQuads(input, args, 1000, "quad");
  vtkPolyData* quads = filter->GetOutput();
  if (args.Has("-o"))
  {
    std::string error;
    if (!cm::WriteMeshFile(quads, args.Get("-o"), error))
    {
      throw BadInput(error);
    }
  }
  if (args.Has("--edges-out"))
  {
    throw BadInput("--edges-out: the red/blue edge colouring is that of a foliation (genus >= 1); cube-map quads "
                   "have none");
  }
  Json report = CubeMapQuadsJson(filter);
  const double totalMs = readMs + MillisecondsSince(start);
  if (args.Has("--json"))
  {
    Json json = input.SummaryJson();
    json.update(report);
    json["timings_ms"]["read"] = input.ReadMs;
    json["timings_ms"]["validation"] = input.ValidationMs;
    json["timings_ms"]["total"] = totalMs;
    PrintJson(json);
  }
  else
  {
    std::cout << args.Positional[0] << ": " << report["quads"] << " box-type quads (counts " << report["counts"][0]
              << " x " << report["counts"][1] << " x " << report["counts"][2] << "), " << report["vertices"]
              << " vertices, 8 of valence 3\n";
    std::cout << "scaled Jacobian min " << report["min_scaled_jacobian"] << " mean "
              << report["mean_scaled_jacobian"] << ", folded quads 0, Hausdorff/diagonal "
              << report["hausdorff_relative"] << "\n";
    std::cout << "time " << totalMs << " ms\n";
  }
  return ExitOk;
}

} // namespace cmesh
