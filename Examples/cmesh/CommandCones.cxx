// cmesh cones: the flat metric with cone angles k pi/2 of a given or placed cone divisor, with its quad-mesh
// checks (Gauss-Bonnet, holonomy, Abel-Jacobi residual) (vtkConeMetric).
#include "CommandLine.h"
#include "SurfaceInput.h"

#include "ConeMetric.h"
#include "vtkConeMetric.h"

#include "cmMeshIO.h"

#include <vtkDataArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>

#include <iostream>
#include <sstream>

namespace
{

const char* const Usage = R"(usage: cmesh cones IN [--cones V:K,V:K,...] [--place] [--max-singularities N]
                  [--target-distortion X] [--allow-any-holonomy] [-o OUT.vtp] [--json]

Computes the flat metric with cone angles K*pi/2 at the given vertices (a quad-mesh metric: K quads meet at a
cone) in the conformal class of a surface, and checks whether a quad mesh with these singularities can exist:
Gauss-Bonnet (sum of (4 - K) inside and (2 - K) on the boundary = 4 chi), the holonomy around every canonical
loop (a multiple of pi/2) and the Abel-Jacobi residual of the divisor (0).

  IN                      surface (.vtp .vtu .vtk .stl .obj .ply .off .m)
  --cones V:K,...         cones: point id V gets valence K (default: the point data ConeValence of IN, else
                          --place)
  --place                 choose the cones (closed surfaces): those Gauss-Bonnet needs, valence-3/5 pairs where
                          the area factor spreads most, then moves towards the Abel-Jacobi condition
  --max-singularities N   at most N placed cones (default: the Gauss-Bonnet ones and 12 more)
  --target-distortion X   stop adding pairs when ln(area factor at the 95th / 5th area percentile) <= X
                          (default ln 4 = 1.386)
  --allow-any-holonomy    write the metric even when its holonomy is not in quarter turns (no quad mesh has
                          these cones); otherwise that is an error (exit 2) naming the loop
  -o OUT.vtp              write the surface with point data ConformalFactor, AreaFactor and ConeValence
  --json                  print one JSON object with every figure on stdout

Exit codes: 0 success, 2 bad input (surface or divisor), 1 no valid result or internal error.)";

// "12:3,40:5" as (point, valence) pairs.
std::vector<std::pair<vtkIdType, int>> ParseCones(const std::string& text)
{
  std::vector<std::pair<vtkIdType, int>> cones;
  std::stringstream items(text);
  std::string item;
  while (std::getline(items, item, ','))
  {
    const size_t colon = item.find(':');
    try
    {
      size_t used = 0, usedValence = 0;
      if (colon == std::string::npos)
      {
        throw std::invalid_argument("no colon");
      }
      const long long id = std::stoll(item.substr(0, colon), &used);
      const int valence = std::stoi(item.substr(colon + 1), &usedValence);
      if (used != colon || usedValence != item.size() - colon - 1)
      {
        throw std::invalid_argument("trailing characters");
      }
      cones.emplace_back(static_cast<vtkIdType>(id), valence);
    }
    catch (const std::exception&)
    {
      throw cmesh::BadInput("--cones: '" + item + "' is not POINT:VALENCE (e.g. --cones 12:3,40:5)");
    }
  }
  if (cones.empty())
  {
    throw cmesh::BadInput("--cones needs at least one POINT:VALENCE");
  }
  return cones;
}

cmesh::Json MetricJson(const cm::ConeMetric& metric, bool placed, double areaSpread)
{
  cmesh::Json cones = cmesh::Json::array();
  for (size_t v = 0; v < metric.Valence.size(); ++v)
  {
    // The regular valences (4 inside, 2 on the boundary) are not listed; a boundary vertex with valence 4 is
    // rare enough that the flag below tells them apart.
    if (metric.Valence[v] != 4 && metric.Valence[v] != 2)
    {
      cones.push_back({ { "vertex", v }, { "valence", metric.Valence[v] } });
    }
  }
  cmesh::Json json;
  json["method"] = placed ? "placed" : "given";
  json["cones"] = cones;
  json["divisor_index"] = metric.DivisorIndex;
  json["four_chi"] = metric.FourChi;
  json["curvature_error"] = metric.CurvatureError;
  json["newton_iterations"] = metric.Iterations;
  json["ptolemy_flips"] = metric.Flips;
  json["log_area_factor_spread"] = metric.LogAreaFactorSpread;
  if (placed)
  {
    json["area_spread"] = areaSpread;
  }
  cmesh::Json holonomy = cmesh::Json::array();
  for (const cm::LoopHolonomy& loop : metric.Holonomy)
  {
    holonomy.push_back({ { "loop", loop.Name }, { "rotation", loop.Rotation } });
  }
  json["holonomy"] = holonomy;
  json["max_holonomy_deviation"] = metric.MaxHolonomyDeviation;
  if (metric.AbelJacobiComputed)
  {
    json["abel_jacobi_residual"] = metric.AbelJacobiResidual;
    json["holonomy_residual"] = metric.HolonomyResidual;
  }
  else
  {
    json["abel_jacobi_residual"] = nullptr;
    json["abel_jacobi_reason"] = metric.AbelJacobiReason;
  }
  return json;
}

int RunCones(const cmesh::Arguments& args)
{
  const auto start = std::chrono::steady_clock::now();
  if (args.Positional.size() != 1)
  {
    throw cmesh::BadInput("expected one input surface (see cmesh cones --help)");
  }
  // Validated here too (cheap), so that the JSON summary has the surface's figures.
  cm::ValidationOptions validation;
  validation.RequireClosed = false;
  cmesh::SurfaceInput input = cmesh::ReadValidSurface(args.Positional[0], validation);
  vtkNew<vtkConeMetric> filter;
  const cmesh::ProgressLines progress(filter, "cone metric");
  cmesh::ErrorCapture errors(filter);
  filter->SetInputData(input.Surface);
  const bool given = args.Has("--cones");
  const bool place = args.Has("--place") ||
    (!given && !input.Surface->GetPointData()->GetArray(filter->GetConeValenceArrayName()));
  if (given && args.Has("--place"))
  {
    throw cmesh::BadInput("--cones and --place exclude each other");
  }
  if (given)
  {
    filter->SetConeValenceArrayName(nullptr);
    for (const auto& [id, valence] : ParseCones(args.Get("--cones")))
    {
      filter->AddCone(id, valence);
    }
  }
  filter->SetPlaceCones(place);
  filter->SetMaxSingularities(args.GetInt("--max-singularities", -1));
  filter->SetTargetAreaDistortion(args.GetDouble("--target-distortion", filter->GetTargetAreaDistortion()));
  filter->SetRequireQuadHolonomy(!args.Has("--allow-any-holonomy"));
  filter->Update();
  const cm::ConeMetric* metric = filter->GetResult();
  if (!metric)
  {
    cmesh::ThrowFilterFailure(args.Positional[0], errors, filter->GetInvalidInput());
  }
  if (!errors.Text().empty())
  {
    std::cerr << "cmesh cones: warning: " << errors.Text() << "\n";
  }
  if (args.Has("-o"))
  {
    std::string error;
    if (!cm::WriteMeshFile(filter->GetOutput(), args.Get("-o"), error))
    {
      throw cmesh::BadInput(error);
    }
  }
  const double areaSpread = cmesh::FieldNumber(filter->GetOutput(), "AreaSpread", 0.0);
  cmesh::Json json = MetricJson(*metric, place, areaSpread);
  const double totalMs = cmesh::MillisecondsSince(start);
  if (args.Has("--json"))
  {
    cmesh::Json report = input.SummaryJson();
    report.update(json);
    report["timings_ms"] = { { "read", input.ReadMs }, { "solve", metric->SolveMs }, { "forms", metric->FormsMs },
      { "total", totalMs } };
    cmesh::PrintJson(report);
    return cmesh::ExitOk;
  }
  std::cout << args.Positional[0] << ": " << json["cones"].size() << " cones (" << json["method"].get<std::string>()
            << "), Gauss-Bonnet " << metric->DivisorIndex << " = 4 chi, angle error " << metric->CurvatureError
            << " rad after " << metric->Iterations << " Newton iterations\n";
  std::cout << "area factor spread ln(max/min) " << metric->LogAreaFactorSpread << "\n";
  for (const cm::LoopHolonomy& loop : metric->Holonomy)
  {
    std::cout << "holonomy " << loop.Name << ": " << loop.Rotation << " rad from a quarter turn\n";
  }
  if (metric->AbelJacobiComputed)
  {
    std::cout << "Abel-Jacobi residual " << metric->HolonomyResidual << " (measured by the holonomy; "
              << metric->AbelJacobiResidual << " from the zeros of a form at vertices)\n";
  }
  std::cout << "time " << totalMs << " ms\n";
  return cmesh::ExitOk;
}

const cmesh::CommandRegistrar registrar({ "cones", "flat cone metric of a divisor: holonomy, Abel-Jacobi, placement",
  Usage, { "-o", "--cones", "--max-singularities", "--target-distortion" }, { "--json", "--place", "--allow-any-holonomy" },
  RunCones });

} // namespace
