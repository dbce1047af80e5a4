#include "AdaptiveQuads.h"

#include "ConeQuads.h"
#include "QuadMeshing.h"
#include "vtkQuadFromConeMetric.h"

#include "cmMeshIO.h"

#include <vtkNew.h>
#include <vtkPolyData.h>

#include <iostream>
#include <map>

namespace cmesh
{

int RunAdaptiveQuad(const Arguments& args, const SurfaceInput& input, double readMs)
{
  const auto start = std::chrono::steady_clock::now();
  if (input.Report.Summary.BoundaryLoops > 0)
  {
    throw BadInput("'" + args.Positional[0] + "': --singularities adaptive needs a closed surface (this one has " +
      std::to_string(input.Report.Summary.BoundaryLoops) + " boundary loops); surfaces with boundary get "
      "boundary-aligned quads without it");
  }
  for (const char* option : { "--class", "--tree-cotree", "--even-leaves", "--sweepable" })
  {
    if (args.Has(option))
    {
      throw BadInput(std::string(option) + " applies to the Strebel quads (--singularities zeros), not to adaptive ones");
    }
  }
  vtkNew<vtkQuadFromConeMetric> filter;
  const ProgressLines progress(filter, "cone quads");
  ErrorCapture errors(filter);
  filter->SetInputData(input.Surface);
  filter->SetTargetQuadCount(TargetQuadsArgument(args, cm::SurfaceArea(input.Mesh), 4000, 1));
  if (args.Has("--max-singularities"))
  {
    const int n = args.GetInt("--max-singularities", -1);
    if (n < 0)
    {
      throw BadInput("--max-singularities must be at least 0");
    }
    filter->SetMaxSingularities(n);
  }
  if (args.Has("--target-distortion"))
  {
    const double x = args.GetDouble("--target-distortion", 0.0);
    if (!(x > 0.0))
    {
      throw BadInput("--target-distortion must be positive");
    }
    filter->SetTargetAreaDistortion(x);
  }
  if (args.Has("--cone-separation"))
  {
    const double edges = args.GetDouble("--cone-separation", -1.0);
    if (!(edges >= 0.0))
    {
      throw BadInput("--cone-separation must be at least 0 (target quad edges)");
    }
    filter->SetConeSeparation(edges);
  }
  if (args.Has("--area-balance"))
  {
    const double balance = args.GetDouble("--area-balance", -1.0);
    if (!(balance >= 0.0 && balance <= 1.0))
    {
      throw BadInput("--area-balance must be between 0 and 1");
    }
    filter->SetAreaBalance(balance);
  }
  filter->SetComputeHausdorff(!args.Has("--no-hausdorff"));
  filter->Update();
  const cm::ConeQuadsResult* result = filter->GetResult();
  if (!result)
  {
    ThrowFilterFailure(args.Positional[0], errors, filter->GetInvalidInput());
  }
  vtkPolyData* quads = filter->GetOutput(0);
  const std::map<std::string, int> ports{ { "-o", 0 }, { "--cones-out", 1 }, { "--layout-out", 2 } };
  for (const auto& [option, port] : ports)
  {
    std::string error;
    if (args.Has(option) && !cm::WriteMeshFile(filter->GetOutput(port), args.Get(option), error))
    {
      throw BadInput(error);
    }
  }
  Json histogram, singular;
  ValenceCensus(quads, histogram, singular);
  Json cones = Json::array();
  for (const cm::Cone& cone : result->Cones)
  {
    cones.push_back({ { "vertex", cone.Vertex }, { "valence", cone.Valence } });
  }
  const double hausdorff = FieldNumber(quads, "HausdorffRelative", -1.0);
  if (args.Has("--json"))
  {
    Json json = input.SummaryJson();
    json["method"] = "cone_metric";
    json["singularities"] = "adaptive";
    json["quads"] = quads->GetNumberOfCells();
    json["vertices"] = quads->GetNumberOfPoints();
    json["cones"] = cones;
    json["cones_placed"] = result->Placed;
    json["singular_vertices"] = singular;
    json["valence_histogram"] = histogram;
    json["irregular_vertices"] = static_cast<int>(FieldNumber(quads, "IrregularVertices"));
    json["gauss_bonnet_residual"] = result->Check.GaussBonnetResidual;
    json["closed_manifold"] = result->Check.ClosedManifold;
    json["folded_quads"] = result->Gate.FoldedQuads;
    json["min_scaled_jacobian"] = FieldNumber(quads, "MinScaledJacobian");
    json["mean_scaled_jacobian"] = FieldNumber(quads, "MeanScaledJacobian");
    json["hausdorff_relative"] = hausdorff >= 0.0 ? Json(hausdorff) : Json(nullptr);
    if (hausdorff >= 0.0)
    {
      json["hausdorff_quad_to_input"] = FieldNumber(quads, "HausdorffQuadToInputRelative");
      json["hausdorff_input_to_quad"] = FieldNumber(quads, "HausdorffInputToQuadRelative");
    }
    if (result->Placed)
    {
      json["max_holonomy_deviation"] = result->Placement.Metric.MaxHolonomyDeviation;
      json["area_spread"] = result->Placement.Spread;
      if (!result->Placement.GaussBonnetSpreads.empty())
      {
        json["gauss_bonnet_spreads"] = result->Placement.GaussBonnetSpreads;
      }
      if (result->Placement.GaussBonnetForm >= 0)
      {
        json["gauss_bonnet_form"] = result->Placement.GaussBonnetForm;
      }
      json["cone_separation"] = result->Separation;
    }
    json["fit_residual"] = result->Map.FitResidual;
    json["rounded_fit_residual"] = result->Map.RoundedFitResidual;
    json["refined_faces"] = result->RefinedFaces;
    json["stiffening_iterations"] = result->Map.StiffeningIterations;
    json["grid_map_attempts"] = result->Attempts;
    json["work_used"] = result->WorkUsed;
    json["area_balance"] = filter->GetAreaBalance();
    json["min_scaled_jacobian_before_quality"] = result->MinScaledJacobianBeforeQuality;
    json["quality_sweeps"] = result->QualitySweeps;
    json["quality_moved_points"] = result->QualityMovedPoints;
    json["layout"] = { { "patches", result->Layout.Patches },
      { "rectangular_patches", result->Layout.RectangularPatches }, { "t_junctions", result->Layout.Junctions },
      { "traces", static_cast<int>(result->Layout.Traces.size()) } };
    json["timings_ms"] = { { "read", readMs }, { "placement", result->PlacementMs },
      { "grid_map", result->GridMapMs }, { "extraction", result->ExtractionMs },
      { "hausdorff", FieldNumber(quads, "HausdorffMs", 0.0) },
      { "total", readMs + MillisecondsSince(start) } };
    PrintJson(json);
  }
  else
  {
    std::cout << args.Positional[0] << ": " << quads->GetNumberOfCells() << " quads, " << result->Cones.size()
              << " cones (" << (result->Placed ? "placed" : "given") << "), "
              << static_cast<int>(FieldNumber(quads, "IrregularVertices")) << " irregular vertices";
    if (hausdorff >= 0.0)
    {
      std::cout << ", Hausdorff " << 100.0 * hausdorff << "% of the diagonal";
    }
    std::cout << "\n";
  }
  return 0;
}

} // namespace cmesh
