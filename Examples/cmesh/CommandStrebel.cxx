// cmesh strebel: the orientable Strebel differential Φ = ω² of a closed surface — closed leaves, zeros, critical
// graph and cylinders (vtkStrebelDifferential).
#include "CommandLine.h"
#include "OpenSurface.h"
#include "PipelineSteps.h"
#include "SurfaceInput.h"

#include "StrebelDifferential.h"
#include "vtkStrebelDifferential.h"

#include "cmMeshIO.h"

#include <vtkNew.h>
#include <vtkPolyData.h>

#include <cmath>
#include <iostream>
#include <sstream>

namespace
{

const char* const Usage = R"(usage: cmesh strebel IN [--class meridians|longitudes|p1,...,p2g] [--json] [-o OUT.vtp]
                    [--scale S] [--leaves N] [--critical-out F.vtp] [--picture-out F.vtp]
                    [--critical-level-tolerance T] [--hodge-star symmetrized|galerkin]

Computes the orientable Strebel differential Phi = omega^2 of a closed oriented triangle surface of genus >= 1:
Im omega = h is the harmonic 1-form with integer periods c, so every horizontal leaf is a closed curve (a level
set of s = integral of h mod 1). Reports the zeros of omega, the critical values and the cylinders the critical
leaves cut the surface into, with their heights and circumferences in the |Phi| metric.

  IN                  surface (.vtp .vtu .vtk .stl .obj .ply .off .m)
  --class C           meridians (default: c = 0 on the loops bounding inside the solid, 1 on each b_i), longitudes
                      (c = 0 on the loops bounding outside, 1 on each a_i), or 2g integers p1,...,p2g: the periods
                      on a_1..a_g, b_1..b_g (of the basis adapted to the solid when the surface bounds one)
  --json              print one JSON object with every figure on stdout
  -o OUT.vtp          write the surface with omega per cell, the leaf coordinate and zero orders per point and
                      the cylinder id per cell
  --scale S           leaf rows per unit of the class (heights and circumferences are reported x S; default 1)
  --leaves N          density of the foliation picture: N leaves per unit of s (default 16, 0: none)
  --critical-out F    write the critical graph (polylines from zero to zero)
  --picture-out F     write the foliation picture (horizontal leaves and vertical trajectories)
  --critical-level-tolerance T
                      merge critical levels closer than T x their zeros' 1-ring resolution (default 1, 0: never)
  --hodge-star S      symmetrized (default) or galerkin estimate of the conjugate *h

With boundary (genus 0): q = dz^2 of the flat map that cmesh quad uses ("mode": "boundary"). A disk's rectangle
[0, M] x [0, 1]: leaves v = const from side to side, closed on the double (one cylinder of height 1 and
circumference 2M, simple poles at the 4 corners); an annulus's flat cylinder: leaves parallel to both loops (one
cylinder, height / circumference = the conformal modulus); a rectilinear domain (an L, a plate with rectangular
holes): its horizontal leaves, cut into cylinders at the corners' levels (simple poles at convex corners, simple
zeros at reflex ones). Reports boundary_loops, corners, boundary_formula, poles, zeros, cylinders; -o writes
MapCoordinates, LeafCoordinate, OmegaReal, OmegaImag. Genus >= 1 with boundary and planar domains with no
rectilinear polygon exit 1 with the reason; --class, --scale, --leaves, --critical-out, --picture-out,
--critical-level-tolerance and --hodge-star apply to closed surfaces.

Exit codes: 0 success, 2 bad input, 1 no valid result (the reason is printed) or internal error.)";

void Write(vtkPolyData* data, const std::string& path)
{
  std::string error;
  if (!cm::WriteMeshFile(data, path, error))
  {
    throw cmesh::BadInput(error);
  }
}

int RunStrebel(const cmesh::Arguments& args)
{
  const auto start = std::chrono::steady_clock::now();
  if (args.Positional.size() != 1)
  {
    throw cmesh::BadInput("expected one input surface (see cmesh strebel --help)");
  }
  // The filter validates the surface itself; its InvalidInput flag tells bad input from failure.
  cmesh::SurfaceInput input = cmesh::ReadSurface(args.Positional[0]);
  if (cmesh::HasBoundaryEdges(input.Mesh))
  {
    return cmesh::RunBoundaryStrebel(args, input, cmesh::MillisecondsSince(start));
  }
  const std::string star = args.Get("--hodge-star", "symmetrized");
  if (star != "symmetrized" && star != "galerkin")
  {
    throw cmesh::BadInput("--hodge-star must be symmetrized or galerkin, got '" + star + "'");
  }
  const double scale = args.GetDouble("--scale", 1.0);
  if (!(scale > 0.0) || !std::isfinite(scale))
  {
    throw cmesh::BadInput("--scale must be a positive number");
  }
  const int leaves = args.GetInt("--leaves", 16);
  if (leaves < 0 || leaves > 100000)
  {
    throw cmesh::BadInput("--leaves must be between 0 and 100000");
  }
  const double tolerance = args.GetDouble("--critical-level-tolerance", 1.0);
  if (!(tolerance >= 0.0) || !std::isfinite(tolerance))
  {
    throw cmesh::BadInput("--critical-level-tolerance must be 0 or positive");
  }

  vtkNew<vtkStrebelDifferential> filter;
  cmesh::ErrorCapture errors(filter);
  filter->SetInputData(input.Surface);
  cmesh::SetStrebelClass(filter, args.Get("--class", "meridians"));
  filter->SetScale(scale);
  filter->SetLeavesPerUnit(leaves);
  filter->SetCriticalLevelTolerance(tolerance);
  filter->SetHodgeStar(star == "galerkin" ? vtkStrebelDifferential::GALERKIN : vtkStrebelDifferential::SYMMETRIZED);
  filter->Update();
  const cm::StrebelResult* result = filter->GetResult();
  if (!result)
  {
    cmesh::ThrowFilterFailure(args.Positional[0], errors, filter->GetInvalidInput());
  }
  input.Report.Summary = *filter->GetInputSummary();
  if (args.Has("-o"))
  {
    Write(filter->GetOutput(0), args.Get("-o"));
  }
  if (args.Has("--critical-out"))
  {
    Write(filter->GetOutput(1), args.Get("--critical-out"));
  }
  if (args.Has("--picture-out"))
  {
    Write(filter->GetOutput(2), args.Get("--picture-out"));
  }

  const int g = result->Genus;
  cmesh::Json zeros = cmesh::Json::array();
  for (const cm::Zero& z : result->Zeros)
  {
    zeros.push_back({ { "vertex", z.Vertex }, { "order", z.Order }, { "phi_order", 2 * z.Order },
      { "leaf_coordinate", result->LeafCoordinate[z.Vertex] } });
  }
  cmesh::Json cylinders = cmesh::Json::array();
  for (const cm::StrebelCylinder& c : result->Cylinders)
  {
    cylinders.push_back({ { "height", c.Height }, { "circumference", c.Circumference }, { "area", c.Area },
      { "star_period", c.StarPeriod }, { "core_level", c.CoreLevel }, { "bands", c.BandComponents },
      { "faces", c.Faces } });
  }
  std::vector<int> periods(result->Periods.data(), result->Periods.data() + result->Periods.size());
  const double totalMs = cmesh::MillisecondsSince(start);
  if (args.Has("--json"))
  {
    cmesh::Json json = input.SummaryJson();
    json["command"] = "strebel";
    json["mode"] = "orientable";
    json["class"] = { { "name", cmesh::ClassLabel(result->Class) }, { "periods", periods },
      { "cycle_basis", result->CycleBasis }, { "bounds_solid", result->BoundsSolid },
      { "a_cycles", result->ACycles }, { "b_cycles", result->BCycles } };
    if (!result->SolidError.empty())
    {
      json["class"]["solid_error"] = result->SolidError;
    }
    json["scale"] = result->Scale;
    json["zero_count"] = result->Zeros.size();
    json["zeros"] = zeros;
    json["critical_values"] = result->CriticalValues;
    json["merged_critical_levels"] = result->MergedLevels;
    json["cylinder_count"] = result->Cylinders.size();
    json["cylinders"] = cylinders;
    json["total_area"] = result->TotalArea;
    json["continuity_error"] = result->ContinuityError;
    json["period_error"] = result->PeriodError;
    json["closedness_error"] = result->ClosednessError;
    json["critical_trajectories"] = result->CriticalGraph.size();
    json["picture"] = { { "leaves", result->Leaves.size() }, { "trajectories", result->Trajectories.size() } };
    json["hodge_star"] = star;
    json["strebel_warnings"] = result->Warnings;
    json["timings_ms"] = { { "read", input.ReadMs }, { "forms", result->FormsMs }, { "solid", result->SolidMs },
      { "class", result->ClassMs }, { "cylinders", result->CylindersMs }, { "picture", result->PictureMs },
      { "total", totalMs } };
    cmesh::PrintJson(json);
  }
  else
  {
    std::cout << args.Positional[0] << ": " << input.Report.Summary.Vertices << " vertices, "
              << input.Report.Summary.Faces << " faces, genus " << g << "\n";
    std::cout << "class " << cmesh::ClassLabel(result->Class) << ", periods on a1..a" << g << ", b1..b" << g
              << " (" << result->CycleBasis << " basis):";
    for (int p : periods)
    {
      std::cout << " " << p;
    }
    std::cout << "\n" << result->Zeros.size() << " zeros of omega (total order " << 2 * g - 2 << "), "
              << result->CriticalValues.size() << " critical values, " << result->Cylinders.size()
              << " cylinders:\n";
    for (size_t i = 0; i < result->Cylinders.size(); ++i)
    {
      const cm::StrebelCylinder& c = result->Cylinders[i];
      std::cout << "  cylinder " << i << ": height " << c.Height << ", circumference " << c.Circumference
                << ", area " << c.Area << "\n";
    }
    for (const std::string& warning : result->Warnings)
    {
      std::cout << "warning: " << warning << "\n";
    }
    std::cout << "time " << totalMs << " ms\n";
  }
  return cmesh::ExitOk;
}

const cmesh::CommandRegistrar registrar({ "strebel", "Strebel differential: closed leaves, zeros and cylinders",
  Usage, { "-o", "--class", "--scale", "--leaves", "--critical-out", "--picture-out", "--critical-level-tolerance",
    "--hodge-star" }, { "--json" }, RunStrebel });

} // namespace
