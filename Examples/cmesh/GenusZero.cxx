#include "GenusZero.h"

#include "BallHexMesh.h"
#include "cmMeshConversion.h"
#include "CubeMapQuads.h"
#include "HexMesh.h"
#include "QuadMeshing.h"
#include "HexExistence.h"
#include "vtkBallHexMesh.h"
#include "vtkHexExistenceCheck.h"
#include "vtkQuadFromCubeMap.h"
#ifdef CM_HAVE_RENDERING
#include "Pictures.h"
#endif

#include "cmMeshIO.h"

#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkUnstructuredGrid.h>

#include <chrono>
#include <cmath>
#include <iostream>

namespace cmesh
{

std::string CubeMapGateFailure(vtkPolyData* quads)
{
  const vtkIdType v = quads->GetNumberOfPoints(), f = quads->GetNumberOfCells();
  if (f == 0)
  {
    return "no quads";
  }
  if (FieldNumber(quads, "ClosedManifold") != 1.0)
  {
    return "the quads are not a closed oriented manifold";
  }
  if (v - f != 2)
  {
    return "the quads have Euler characteristic " + std::to_string(v - f) + " instead of 2";
  }
  Json histogram, singular;
  ValenceCensus(quads, histogram, singular);
  long long curvature = 0; // Σ (4 − valence) = 4χ = 8 by Gauss–Bonnet
  for (const auto& [k, n] : histogram.items())
  {
    curvature += static_cast<long long>(4 - std::stoi(k)) * n.get<long long>();
  }
  const long long valence3 = histogram.contains("3") ? histogram["3"].get<long long>() : 0;
  if (curvature != 8 || valence3 != 8 || singular.size() != 8)
  {
    return "the quads have " + std::to_string(singular.size()) + " irregular vertices (" +
      std::to_string(valence3) + " of valence 3; Gauss-Bonnet residual " + std::to_string(curvature - 8) +
      "), not exactly the 8 box corners";
  }
  const int folded = static_cast<int>(FieldNumber(quads, "FoldedQuads"));
  if (folded > 0)
  {
    return std::to_string(folded) + " quads have a corner folded against the surface (the spherical map " +
      "shrinks protrusions; Documentation/GenusZero.md says what is not met yet)";
  }
  return {};
}

vtkSmartPointer<vtkQuadFromCubeMap> GatedCubeMapQuads(
  vtkPolyData* surface, int targetQuads, double areaBalance, bool hausdorff, std::string& failure, bool& invalidInput)
{
  auto filter = vtkSmartPointer<vtkQuadFromCubeMap>::New();
  const ProgressLines progress(filter, "cube-map quads");
  ErrorCapture errors(filter);
  filter->SetInputData(surface);
  filter->SetTargetQuadCount(targetQuads);
  if (areaBalance >= 0.0)
  {
    filter->SetAreaBalance(areaBalance);
  }
  filter->SetComputeHausdorff(hausdorff);
  filter->Update();
  invalidInput = filter->GetInvalidInput();
  if (!filter->GetResult() || filter->GetOutput()->GetNumberOfCells() == 0)
  {
    failure = errors.Text();
    return nullptr;
  }
  failure = CubeMapGateFailure(filter->GetOutput());
  if (!failure.empty())
  {
    failure = "the cube-map quads did not pass the validation gate: " + failure;
    return nullptr;
  }
  if (!errors.Text().empty())
  {
    std::cerr << "cmesh: warning: " << errors.Text() << "\n";
  }
  return filter;
}

vtkSmartPointer<vtkQuadFromCubeMap> CubeMapQuads(
  const SurfaceInput& input, const Arguments& args, int defaultTarget, const std::string& command)
{
  for (const char* option : { "--class", "--tree-cotree", "--even-leaves", "--sweepable" })
  {
    if (args.Has(option))
    {
      throw BadInput(std::string(option) + " applies to surfaces of genus >= 1 (the foliation quads); '" +
        args.Positional[0] + "' has genus 0 and gets box-type cube-map quads (cmesh " + command + ")");
    }
  }
  // At least the six faces of the box.
  const int target = TargetQuadsArgument(args, cm::SurfaceArea(input.Mesh), defaultTarget, 6);
  double balance = -1.0; // the filter's default
  if (args.Has("--area-balance"))
  {
    balance = args.GetDouble("--area-balance", 1.0);
    if (!(balance >= 0.0 && balance <= 1.0))
    {
      throw BadInput("--area-balance must be between 0 and 1");
    }
  }
  std::string failure;
  bool invalidInput = false;
  auto filter = GatedCubeMapQuads(input.Surface, target, balance, !args.Has("--no-hausdorff"), failure, invalidInput);
  if (!filter)
  {
    const std::string message = "'" + args.Positional[0] + "': " + failure;
    if (invalidInput)
    {
      throw BadInput(message);
    }
    throw Failure(message);
  }
  return filter;
}

Json CubeMapQuadsJson(vtkQuadFromCubeMap* filter)
{
  vtkPolyData* quads = filter->GetOutput();
  Json valences, singular;
  ValenceCensus(quads, valences, singular);
  const cm::CubeMapQuadMesh& result = *filter->GetResult();
  Json json = Json::object();
  json["method"] = "cube_map";
  json["quads"] = quads->GetNumberOfCells();
  json["vertices"] = quads->GetNumberOfPoints();
  json["counts"] = { result.Counts[0], result.Counts[1], result.Counts[2] };
  json["singular_vertices"] = singular;
  json["valence_histogram"] = valences;
  json["gauss_bonnet_residual"] = 0; // held to it by CubeMapGateFailure
  json["closed_manifold"] = FieldNumber(quads, "ClosedManifold") == 1.0;
  json["folded_quads"] = static_cast<int>(FieldNumber(quads, "FoldedQuads"));
  json["min_scaled_jacobian"] = FieldNumber(quads, "MinScaledJacobian");
  json["mean_scaled_jacobian"] = FieldNumber(quads, "MeanScaledJacobian");
  json["quality_sweeps"] = result.QualitySweeps;
  json["min_scaled_jacobian_before_quality"] = result.MinScaledJacobianBeforeQuality;
  const double hausdorff = FieldNumber(quads, "HausdorffRelative", -1.0);
  json["hausdorff_relative"] = hausdorff >= 0.0 ? Json(hausdorff) : Json(nullptr);
  if (hausdorff >= 0.0)
  {
    json["hausdorff_quad_to_input"] = FieldNumber(quads, "HausdorffQuadToInputRelative");
    json["hausdorff_input_to_quad"] = FieldNumber(quads, "HausdorffInputToQuadRelative");
  }
  json["sphere_map_bijective"] = FieldNumber(quads, "SphereMapBijective") == 1.0;
  json["area_equalized"] = FieldNumber(quads, "AreaEqualized") == 1.0;
  json["timings_ms"] = { { "sphere_map", FieldNumber(quads, "SphereMapMs") }, { "quads", FieldNumber(quads, "QuadsMs") } };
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

int RunGenusZeroHex(const Arguments& args, const SurfaceInput& input, double readMs)
{
  const auto start = std::chrono::steady_clock::now();
  const std::string& name = args.Positional[0];
  for (const char* option : { "--rings", "--placement" })
  {
    if (args.Has(option))
    {
      throw BadInput(std::string(option) + " applies to the sweep of solid tori; '" + name +
        "' has genus 0 and gets the padded O-grid of the ball");
    }
  }
  std::array<int, 2> pictureSize{};
  const bool picture = PictureRequested(args, pictureSize);
  // The quads first, held to the gate: a hex mesh is only worth building on quads that pass it.
  vtkSmartPointer<vtkQuadFromCubeMap> quadFilter = CubeMapQuads(input, args, 2000, "hex");
  const double quadsMs = MillisecondsSince(start);

  const auto hexStart = std::chrono::steady_clock::now();
  vtkNew<vtkBallHexMesh> ball;
  const ProgressLines progress(ball, "ball hex mesh");
  ErrorCapture errors(ball);
  ball->SetInputData(input.Surface);
  ball->SetQuadsConnection(quadFilter->GetOutputPort()); // the gated quads themselves: not computed a second time
  if (args.Has("--tetgen"))
  {
    ball->SetTetGenSwitches(args.Get("--tetgen").c_str());
  }
  ball->Update();
  const cm::BallHexResult* result = ball->GetResult();
  if (!result)
  {
    ThrowFilterFailure(name, errors, ball->GetInvalidInput());
  }
  vtkUnstructuredGrid* hexes = ball->GetOutput(0);
  vtkPolyData* quads = vtkPolyData::SafeDownCast(ball->GetOutputDataObject(1));
  if (result->Inverted > 0 || !result->BoundaryMatchesQuads || hexes->GetNumberOfCells() == 0)
  {
    throw Failure("'" + name + "': the ball hex mesh did not pass its checks: " + std::to_string(result->Inverted) +
      " inverted hexes (min scaled Jacobian " + std::to_string(FieldNumber(hexes, "MinScaledJacobian")) + ")" +
      (result->BoundaryMatchesQuads ? "" : ", boundary differs from the quads"));
  }
  const double hexMs = MillisecondsSince(hexStart);
  for (const auto& [option, data] : { std::pair<const char*, vtkDataObject*>{ "-o", hexes },
         std::pair<const char*, vtkDataObject*>{ "--quads-out", quads } })
  {
    if (args.Has(option))
    {
      std::string error;
      if (!cm::WriteMeshFile(data, args.Get(option), error))
      {
        throw BadInput(error);
      }
    }
  }
  if (picture)
  {
#ifdef CM_HAVE_RENDERING
    RenderHexPicture(hexes, args.Get("--png"), pictureSize[0], pictureSize[1]);
#endif
  }
  const double surfaceVolume = cm::EnclosedVolume(input.Mesh);
  const double volume = FieldNumber(hexes, "Volume"); // in input units (the result's is in the normalized frame)
  const double totalMs = readMs + MillisecondsSince(start);
  if (args.Has("--json"))
  {
    Json json = input.SummaryJson();
    json["method"] = "cube_map";
    json["input_kind"] = "triangles";
    json["hexes"] = hexes->GetNumberOfCells();
    json["vertices"] = hexes->GetNumberOfPoints();
    json["boundary_quads"] = quads ? quads->GetNumberOfCells() : 0;
    json["boundary_matches_input"] = result->BoundaryMatchesQuads;
    json["counts"] = { result->Counts[0], result->Counts[1], result->Counts[2] };
    json["padding_hexes"] = result->PaddingHexes;
    json["inverted"] = result->Inverted;
    json["min_scaled_jacobian"] = FieldNumber(hexes, "MinScaledJacobian"); // vtkMeshQuality's
    json["mean_scaled_jacobian"] = FieldNumber(hexes, "MeanScaledJacobian");
    json["tets"] = result->Tetrahedra;
    json["tet_points"] = result->TetPoints;
    json["not_located"] = result->NotLocated;
    json["inverted_before_untangling"] = result->InvertedBeforeImprovement;
    const cm::HexUntanglingStatistics& global = result->Improvement.Global;
    json["global_untangling"] =
      GlobalUntanglingJson(global.InvertedBefore, global.InvertedAfter, global.OuterIterations, global.Ms);
    json["singular_edges"] = SingularEdgesJson(result->SingularEdges.Interior, result->SingularEdges.Boundary);
    json["volume"] = volume;
    json["surface_volume"] = surfaceVolume;
    json["volume_relative_error"] = surfaceVolume != 0.0 ? (volume - surfaceVolume) / surfaceVolume : 0.0;
    json["quads"] = CubeMapQuadsJson(quadFilter);
    json["timings_ms"] = { { "read", input.ReadMs }, { "validation", input.ValidationMs }, { "quads", quadsMs },
      { "hexes", hexMs }, { "total", totalMs } };
    PrintJson(json);
  }
  else
  {
    std::cout << name << ": " << hexes->GetNumberOfCells() << " hexes (" << result->PaddingHexes
              << " padding), boundary " << (quads ? quads->GetNumberOfCells() : 0)
              << " box-type quads, 0 inverted, scaled Jacobian min " << FieldNumber(hexes, "MinScaledJacobian") << " mean "
              << FieldNumber(hexes, "MeanScaledJacobian") << ", volume " << volume << " (surface " << surfaceVolume
              << ")\n";
    std::cout << "time " << totalMs << " ms\n";
  }
  return ExitOk;
}

namespace
{

// The pipeline's pictures of a genus-0 surface: the box-type quads with their 8 valence-3 corners marked, and the
// ball's hexes clipped through the centre (the core cube and its padding shell), or why none were drawn.
void DrawGenusZeroPictures(vtkPolyData* quads, vtkUnstructuredGrid* hexes, const std::string& prefix, int width,
  int height, Json& report)
{
#ifdef CM_HAVE_RENDERING
  if (!HaveDisplay())
  {
    report["pictures_skipped"] = "no X display (run under xvfb-run -a, or pass --no-pictures)";
    return;
  }
  if (quads)
  {
    std::vector<vtkIdType> corners;
    vtkDataArray* valence = quads->GetPointData()->GetArray("Valence");
    for (vtkIdType p = 0; valence && p < quads->GetNumberOfPoints(); ++p)
    {
      if (valence->GetTuple1(p) == 3)
      {
        corners.push_back(p);
      }
    }
    RenderQuadPicture(quads, corners, prefix + "-quads.png", width, height);
    report["pictures"].push_back(prefix + "-quads.png");
  }
  if (hexes)
  {
    RenderHexPicture(hexes, prefix + "-hex.png", width, height);
    report["pictures"].push_back(prefix + "-hex.png");
  }
#else
  (void)quads;
  (void)hexes;
  (void)prefix;
  (void)width;
  (void)height;
  report["pictures_skipped"] = "cmesh was built without VTK rendering";
#endif
}

} // namespace

Json RunGenusZeroPipelineSteps(vtkPolyData* surface, const std::string& prefix, int targetQuads, bool targetGiven,
  double areaBalance, bool pictures, int pictureWidth, int pictureHeight, bool progress)
{
  Json report;
  Json files = Json::array();
  auto write = [&files](vtkDataObject* data, const std::string& path) {
    std::string error;
    if (!cm::WriteMeshFile(data, path, error))
    {
      throw std::runtime_error(error);
    }
    files.push_back(path);
  };
  auto step = [progress](const char* name) {
    if (progress)
    {
      std::cerr << "cmesh pipeline: " << name << "\n";
    }
  };

  // 1. Cube-map quads (the spherical map inside); the default target is raised when the quads fail the gate.
  step("spherical map and cube-map quads");
  auto clock = std::chrono::steady_clock::now();
  std::string failure;
  bool invalidInput = false;
  vtkSmartPointer<vtkQuadFromCubeMap> quadFilter =
    GatedCubeMapQuads(surface, targetQuads, areaBalance > 0.0 ? areaBalance : -1.0, true, failure, invalidInput);
  for (int raise = 0; raise < 2 && !quadFilter && !invalidInput && !targetGiven; ++raise)
  {
    targetQuads *= 2;
    quadFilter =
      GatedCubeMapQuads(surface, targetQuads, areaBalance > 0.0 ? areaBalance : -1.0, true, failure, invalidInput);
  }
  if (!quadFilter)
  {
    if (invalidInput)
    {
      throw BadInput(failure);
    }
    throw Failure("quad mesh: " + failure);
  }
  vtkPolyData* quads = quadFilter->GetOutput();
  report["steps"]["quad"] = CubeMapQuadsJson(quadFilter);
  report["steps"]["quad"]["target_quads"] = targetQuads;
  report["timings_ms"]["quad"] = MillisecondsSince(clock);
  write(quads, prefix + "-quads.vtu");
  write(quads, prefix + "-quads.vtp");

  // 2. Does a hex mesh with this quad boundary exist? (Genus 0 with an even number of quads: yes.)
  step("hex-mesh existence of the quad mesh");
  clock = std::chrono::steady_clock::now();
  vtkNew<vtkHexExistenceCheck> hexCheck;
  ErrorCapture hexCheckErrors(hexCheck);
  hexCheck->SetInputData(quads);
  hexCheck->Update();
  if (const cm::HexCheckResult* verdict = hexCheck->GetResult())
  {
    report["steps"]["hexcheck"] = { { "admits_hex_mesh", verdict->AdmitsHexMesh }, { "reason", verdict->Reason },
      { "quads", verdict->Quads }, { "bipartite", verdict->Bipartite }, { "colorable", verdict->Colorable },
      { "method", verdict->Method } };
  }
  else
  {
    report["steps"]["hexcheck"] = { { "error", hexCheckErrors.Text() } };
  }
  report["timings_ms"]["hexcheck"] = MillisecondsSince(clock);

  // 3. The padded O-grid of the ball on the same quads (input 1 of vtkBallHexMesh: they are not computed again).
  step("ball hex mesh");
  clock = std::chrono::steady_clock::now();
  vtkNew<vtkBallHexMesh> ball;
  ErrorCapture ballErrors(ball);
  ball->SetInputData(surface);
  ball->SetQuadsConnection(quadFilter->GetOutputPort());
  ball->Update();
  Json hexStep = { { "made", false } };
  const cm::BallHexResult* result = ball->GetResult();
  vtkUnstructuredGrid* hexes = ball->GetOutput(0);
  if (!result)
  {
    hexStep["reason"] = "the ball hex mesh failed";
    hexStep["detail"] = ballErrors.Text();
  }
  else if (result->Inverted > 0 || !result->BoundaryMatchesQuads)
  {
    hexStep["reason"] = "the ball hex mesh has inverted hexes";
    hexStep["inverted"] = result->Inverted;
  }
  else
  {
    cm::SurfaceMesh mesh;
    std::string error;
    const double surfaceVolume = cm::FromPolyData(surface, mesh, error) ? cm::EnclosedVolume(mesh) : 0.0;
    const double volume = FieldNumber(hexes, "Volume");
    hexStep = { { "made", true }, { "method", "cube_map" }, { "hexes", hexes->GetNumberOfCells() },
      { "vertices", hexes->GetNumberOfPoints() }, { "boundary_quads", quads->GetNumberOfCells() },
      { "boundary_matches_input", result->BoundaryMatchesQuads }, { "padding_hexes", result->PaddingHexes },
      { "inverted", result->Inverted }, { "min_scaled_jacobian", FieldNumber(hexes, "MinScaledJacobian") },
      { "mean_scaled_jacobian", FieldNumber(hexes, "MeanScaledJacobian") }, { "tets", result->Tetrahedra },
      { "volume", volume }, { "surface_volume", surfaceVolume },
      { "volume_relative_error", surfaceVolume != 0.0 ? (volume - surfaceVolume) / surfaceVolume : 0.0 },
      { "singular_edges", SingularEdgesJson(result->SingularEdges.Interior, result->SingularEdges.Boundary) },
      { "global_untangling",
        GlobalUntanglingJson(result->Improvement.Global.InvertedBefore, result->Improvement.Global.InvertedAfter,
          result->Improvement.Global.OuterIterations, result->Improvement.Global.Ms) } };
    write(hexes, prefix + "-hex.vtu");
  }
  report["steps"]["hex"] = hexStep;
  report["timings_ms"]["hex"] = MillisecondsSince(clock);
  report["files"] = files;
  report["pictures"] = Json::array();
  if (pictures)
  {
    DrawGenusZeroPictures(quads, hexStep["made"].get<bool>() ? hexes : nullptr, prefix, pictureWidth,
      pictureHeight, report);
  }
  return report;
}

} // namespace cmesh
