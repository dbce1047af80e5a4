// cmesh quad: quad mesh of a closed surface from the foliation of an orientable Strebel differential
// (vtkStrebelDifferential for the class, then vtkQuadFromFoliation on its output).
#include "AdaptiveQuads.h"
#include "CommandLine.h"
#include "GenusZero.h"
#include "OpenSurface.h"
#include "PipelineSteps.h"
#include "SurfaceInput.h"

#include "QuadMeshing.h"
#include "StrebelDifferential.h"
#include "vtkQuadFromFoliation.h"
#include "vtkStrebelDifferential.h"

#include "cmMeshIO.h"

#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkNew.h>
#include <vtkPolyData.h>

#include <algorithm>
#include <iostream>
#include <map>

namespace
{

const char* const Usage = R"(usage: cmesh quad IN [--size H | --target-quads N] [--class meridians|longitudes|P1,...,P2g]
                 [--tree-cotree] [--even-leaves] [--sweepable] [--area-balance B] [-o OUT.vtu|OUT.vtp]
                 [--edges-out EDGES.vtp]
                 [--no-hausdorff] [--json]
       cmesh quad IN --singularities adaptive [--size H | --target-quads N] [--max-singularities N]
                 [--target-distortion X] [--cone-separation E] [--area-balance B] [-o OUT] [--cones-out CONES.vtp]
                 [--layout-out LAYOUT.vtp]
                 [--no-hausdorff] [--json]

Builds a quad mesh of an oriented triangle surface. With boundary: boundary-aligned quads of its conformal
rectangle (a disk: 4 corners at the sharpest boundary turns), of the rectilinear polygons its right-angle turns
make (an L, a U, plates with holes: convex corners of valence 2, reflex ones of valence 4; a smooth hole gets 4
chosen reflex corners, and with 3 or more loops a smooth outer loop 4 chosen convex ones) or of its flat cylinder
(an annulus), 0 interior singular vertices ("method": "boundary_map"; reports corners, boundary_formula,
conformal_modulus); any other surface with boundary (genus >= 1, or loops that all turn concavely) gets the quads
of a symmetric holomorphic form of its Schottky double, every loop a leaf, singular vertices at the form's zeros
("map": "symmetric_form"; reports form_zeros, forms_genus). Closed, genus 0 (a sphere
topologically): box-type quads of the cube map (vtkSphericalConformalMap, vtkQuadFromCubeMap): 6 patches of n_a x n_b quads, exactly 8 vertices of
valence 3, counts in proportion to the shape ("method": "cube_map"; --size, --target-quads, --area-balance (default
1 there), -o, --no-hausdorff and --json apply). Genus >= 1: from the foliation of the Strebel
differential (omega)^2, omega = -*h + i h, h harmonic with integer periods: vtkStrebelDifferential computes h
and *h for the class, then vtkQuadFromFoliation builds the integer grid map of the natural coordinate from them
and reads the quads off its integer iso-lines. Singular vertices sit exactly at the zeros of omega (valence 8
for a simple zero).

--singularities adaptive (closed surfaces of any genus; "method": "cone_metric"): the singular vertices are cones
placed where the surface needs its resolution to change (the Gauss-Bonnet cones at the extremes of a constant-
curvature metric, valence-3/5 pairs where the flat metric's area factor spreads, moved towards the Abel-Jacobi
condition), a vertex of valence k for a cone of angle k pi/2, then the seamless integer grid map of their flat
metric and its iso-lines (vtkQuadFromConeMetric). Default target 4000 quads. The hex commands keep the zeros.

  IN                 surface (.vtp .vtu .vtk .stl .obj .ply .off .m)
  --singularities S  zeros (default: the zeros of omega, or the cube map / boundary map) or adaptive (cones)
  --max-singularities N  adaptive: at most N cones (default: the Gauss-Bonnet cones and 12 more)
  --target-distortion X  adaptive: stop adding cone pairs when the area factor's spread (ln of the 95th over the
                     5th percentile) is at most X (default ln 4)
  --cone-separation E  adaptive, genus >= 1: cones first E target quad edges apart (default 3), then, if
                     their quads fail, 0.08 sqrt(area) apart (0: only that); JSON cone_separation (sqrt(area))
  --cones-out F      adaptive: write the cones (vertices with their Valence)
  --layout-out F     adaptive: write the T-mesh patch layout, the motorcycle graph traced from the cones
                     (polylines with Trace, TraceEnd; JSON "layout"; the quads get cell data PatchId)
  --size H           target quad edge length (input units)
  --target-quads N   target number of quads (default 1000; ignored with --size)
  --class C          the class c of h, as in cmesh strebel: meridians (default: c = 0 on the loops that bound
                     inside the solid the surface encloses, 1 on each b_i, so every leaf is a meridian-type
                     loop -- what hex sweeping needs), longitudes (the complementary choice), or 2g integer
                     periods P1,...,P2g on a_1..a_g, b_1..b_g of the solid-adapted basis (of the tree-cotree
                     basis when the surface does not bound a solid). Without --class, a surface that does not
                     bound a solid (self-intersecting) falls back to 0 on a_i, 1 on b_i of the tree-cotree
                     canonical basis, with a warning on stderr and in the JSON; --class meridians fails there.
  --tree-cotree      periods on the tree-cotree canonical basis of cmesh oneform (with --class P1,...,P2g, or
                     alone for 0 on a_i, 1 on b_i: the default before meridians)
  --even-leaves      an even number of quad edges on every leaf loop (always on for the meridians class of a
                     surface bounding a solid: every cycle that bounds in the solid then has even length, so
                     the quads admit a hex mesh)
  --sweepable        genus 1: 4k quad edges on every leaf loop and a twist of a multiple of k once around (what
                     the hex sweep needs); reports leaf_edges, rows, twist
  --area-balance B   B in [0, 1] (default 0): 0 keeps the natural coordinate of omega (conformal quads whose
                     size on the surface is proportional to 1/|omega|: large on protrusions where |omega| is
                     small, e.g. ears); 1 deforms the grid map, as rigidly as possible and without folds,
                     towards quads of equal surface area (same valences, zeros, quad count and periods; the
                     quads are no longer conformal). Reports area_distortion before and after. With
                     boundary (a disk onto a rectangle, an annulus onto a cylinder): the lattice is pulled
                     back through a density-equalizing flow of the rectangle or cylinder towards quads of
                     equal surface area, each side sliding along its line (JSON area_balance,
                     area_balance_iterations); without the option a disk or annulus whose conformal quads fail
                     the gate or lie more than 1% of the diagonal off the surface is retried with B = 1 and
                     0.5 (area_balance_automatic). With --singularities adaptive:
                     the cone grid map targets the flat metric's scale to the power 1 - B (quads more even
                     in size where the cones leave the area factor uneven)
  -o OUT             write the quad mesh (.vtu or .vtp; point data Valence, Singular; cell data CylinderId)
  --edges-out F      write the quad edges with their red/blue Color (0 along leaves, 1 across)
  --no-hausdorff     skip the Hausdorff distance
  --json             print one JSON object with every figure on stdout

Exit codes: 0 success, 2 bad input, 1 no valid result (the reason is printed) or internal error.)";

double Field(vtkPolyData* data, const char* name)
{
  vtkDataArray* array = data->GetFieldData()->GetArray(name);
  return array ? array->GetComponent(0, 0) : 0.0;
}

cmesh::Json FieldPoint(vtkPolyData* data, const char* name)
{
  vtkDataArray* array = data->GetFieldData()->GetArray(name);
  if (!array || array->GetNumberOfComponents() != 3)
  {
    return cmesh::Json(nullptr);
  }
  return { array->GetComponent(0, 0), array->GetComponent(0, 1), array->GetComponent(0, 2) };
}

int RunQuad(const cmesh::Arguments& args)
{
  const auto start = std::chrono::steady_clock::now();
  if (args.Positional.size() != 1)
  {
    throw cmesh::BadInput("expected one input surface (see cmesh quad --help)");
  }
  cm::ValidationOptions validation;
  validation.RequireClosed = false; // disks and annuli get boundary-aligned quads
  cmesh::SurfaceInput input = cmesh::ReadValidSurface(args.Positional[0], validation);
  const std::string singularities = args.Get("--singularities", "zeros");
  if (singularities == "adaptive")
  {
    return cmesh::RunAdaptiveQuad(args, input, cmesh::MillisecondsSince(start));
  }
  if (singularities != "zeros")
  {
    throw cmesh::BadInput("--singularities must be zeros or adaptive, not '" + singularities + "'");
  }
  for (const char* option :
    { "--max-singularities", "--target-distortion", "--cone-separation", "--cones-out", "--layout-out" })
  {
    if (args.Has(option))
    {
      throw cmesh::BadInput(std::string(option) + " applies to --singularities adaptive");
    }
  }
  if (input.Report.Summary.BoundaryLoops > 0)
  {
    return cmesh::RunBoundaryQuad(args, input, cmesh::MillisecondsSince(start));
  }
  if (input.Report.Summary.Genus() == 0)
  {
    return cmesh::RunGenusZeroQuad(args, input, cmesh::MillisecondsSince(start));
  }

  // The foliation: vtkStrebelDifferential's h and *h for the class (no picture needed here).
  const auto strebelStart = std::chrono::steady_clock::now();
  vtkNew<vtkStrebelDifferential> strebel;
  const cmesh::ProgressLines strebelProgress(strebel, "Strebel differential");
  cmesh::ErrorCapture strebelErrors(strebel);
  strebel->SetInputData(input.Surface);
  strebel->SetLeavesPerUnit(0);
  const bool classGiven = args.Has("--class");
  if (args.Has("--tree-cotree"))
  {
    const int g = input.Report.Summary.Genus();
    if (!classGiven)
    {
      // The old default: 0 on a_i, 1 on b_i of the tree-cotree canonical basis.
      strebel->SetCohomologyClassToExplicitPeriods();
      strebel->SetNumberOfPeriods(2 * std::max(g, 0));
      for (int i = 0; i < g; ++i)
      {
        strebel->SetPeriod(g + i, 1.0);
      }
    }
    else
    {
      cmesh::SetStrebelClass(strebel, args.Get("--class"));
      if (strebel->GetCohomologyClass() != vtkStrebelDifferential::EXPLICIT_PERIODS)
      {
        throw cmesh::BadInput("--tree-cotree takes explicit periods (--class P1,...,P2g) or no --class: the " +
          args.Get("--class") + " class is defined by the solid, not by the tree-cotree basis");
      }
    }
    strebel->AdaptCyclesToSolidOff();
  }
  else
  {
    cmesh::SetStrebelClass(strebel, args.Get("--class", "meridians"));
    strebel->SetFallBackToTreeCotree(!classGiven);
  }
  strebel->Update();
  const cm::StrebelResult* foliation = strebel->GetResult();
  if (!foliation)
  {
    cmesh::ThrowFilterFailure(args.Positional[0], strebelErrors, strebel->GetInvalidInput());
  }
  for (const std::string& warning : foliation->Warnings)
  {
    std::cerr << "cmesh quad: warning: " << warning << "\n";
  }
  const double strebelMs = cmesh::MillisecondsSince(strebelStart);

  vtkNew<vtkQuadFromFoliation> filter;
  const cmesh::ProgressLines quadProgress(filter, "quads");
  cmesh::ErrorCapture errors(filter);
  filter->SetInputData(strebel->GetOutput(0));
  if (args.Has("--size"))
  {
    const double size = args.GetDouble("--size", 0.0);
    if (!(size > 0.0))
    {
      throw cmesh::BadInput("--size must be positive");
    }
    filter->SetTargetEdgeLength(size);
  }
  else
  {
    const int n = args.GetInt("--target-quads", 1000);
    if (n < 1)
    {
      throw cmesh::BadInput("--target-quads must be at least 1");
    }
    filter->SetTargetQuadCount(n);
  }
  // Meridian leaves on a solid: even periods of dU, so that every cycle bounding in the solid has even length and
  // the quads admit a hex mesh (PipelineSteps.cxx says why); the class decides it, there is no flag for it.
  const bool solidMeridians = foliation->BoundsSolid && foliation->CycleBasis == "solid" &&
    foliation->Class == cm::StrebelClass::Meridians;
  bool evenLeaves = args.Has("--even-leaves") || solidMeridians;
  filter->SetEvenLeaves(evenLeaves);
  filter->SetSweepable(args.Has("--sweepable"));
  const double areaBalance = cmesh::AreaBalanceArgument(args);
  filter->SetAreaBalance(areaBalance);
  filter->SetComputeHausdorff(!args.Has("--no-hausdorff"));
  filter->Update();
  std::string evenLeavesError;
  if (!filter->GetResult() && evenLeaves && !args.Has("--even-leaves") && !args.Has("--sweepable"))
  {
    // The even rounding failed the gate where the plain one may pass: better quads that admit no hex mesh (said
    // on stderr and in the JSON) than none.
    evenLeavesError = errors.Text();
    errors.Clear();
    evenLeaves = false;
    filter->SetEvenLeaves(false);
    filter->Update();
    if (filter->GetResult())
    {
      std::cerr << "cmesh quad: warning: the quads with even leaves failed (" << evenLeavesError
                << "); these quads need not admit a hex mesh\n";
    }
  }
  const cm::QuadMeshingResult* result = filter->GetResult();
  if (!result)
  {
    const std::string message = "'" + args.Positional[0] + "': " + errors.Text();
    if (filter->GetInvalidInput())
    {
      throw cmesh::BadInput(message);
    }
    throw cmesh::Failure(message);
  }
  if (!errors.Text().empty())
  {
    std::cerr << "cmesh quad: warning: " << errors.Text() << "\n";
  }
  vtkPolyData* quads = filter->GetOutput(0);
  if (args.Has("-o"))
  {
    std::string error;
    if (!cm::WriteMeshFile(quads, args.Get("-o"), error))
    {
      throw cmesh::BadInput(error);
    }
  }
  if (args.Has("--edges-out"))
  {
    std::string error;
    if (!cm::WriteMeshFile(filter->GetOutput(1), args.Get("--edges-out"), error))
    {
      throw cmesh::BadInput(error);
    }
  }

  cmesh::Json singular = cmesh::Json::array();
  std::map<int, int> histogram;
  for (size_t p = 0; p < result->Quads.Valence.size(); ++p)
  {
    const int k = result->Quads.Valence[p];
    ++histogram[k];
    if (k != 4)
    {
      singular.push_back({ { "vertex", p }, { "valence", k } });
    }
  }
  cmesh::Json valences = cmesh::Json::object();
  for (const auto& [k, n] : histogram)
  {
    valences[std::to_string(k)] = n;
  }
  cmesh::Json zeros = cmesh::Json::array();
  for (const cm::Zero& z : result->Zeros)
  {
    zeros.push_back({ { "vertex", z.Vertex }, { "order", z.Order } });
  }
  const double totalMs = cmesh::MillisecondsSince(start);
  if (args.Has("--json"))
  {
    cmesh::Json json = input.SummaryJson();
    json["method"] = "strebel_foliation";
    json["quads"] = quads->GetNumberOfCells();
    json["vertices"] = quads->GetNumberOfPoints();
    json["singular_vertices"] = singular;
    json["valence_histogram"] = valences;
    json["zeros"] = zeros;
    json["gauss_bonnet_residual"] = result->Check.GaussBonnetResidual;
    json["colorable"] = result->Check.Colorable;
    json["closed_manifold"] = result->Check.ClosedManifold;
    json["min_scaled_jacobian"] = Field(quads, "MinScaledJacobian");
    json["mean_scaled_jacobian"] = Field(quads, "MeanScaledJacobian");
    json["folded_quads"] = static_cast<int>(Field(quads, "FoldedQuads"));
    json["hausdorff_relative"] =
      args.Has("--no-hausdorff") ? cmesh::Json(nullptr) : cmesh::Json(Field(quads, "HausdorffRelative"));
    if (!args.Has("--no-hausdorff"))
    {
      json["hausdorff_quad_to_input"] = Field(quads, "HausdorffQuadToInputRelative");
      json["hausdorff_input_to_quad"] = Field(quads, "HausdorffInputToQuadRelative");
      json["hausdorff_quad_to_input_at"] = FieldPoint(quads, "HausdorffQuadToInputPoint");
      json["hausdorff_input_to_quad_at"] = FieldPoint(quads, "HausdorffInputToQuadPoint");
    }
    json["max_quad_diameter_relative"] = Field(quads, "MaxQuadDiameterRelative");
    json["oversized_quads"] = static_cast<int>(Field(quads, "OversizedQuads"));
    json["grid_scale"] = { result->Map.ScaleU, result->Map.ScaleV };
    json["grid_shift"] = { result->GridShift[0], result->GridShift[1] };
    json["untangled_faces"] = result->Map.UntangledFaces;
    json["untangled_regions"] = result->Map.UntangledRegions;
    json["work_used"] = result->WorkUsed;
    json["refined_faces"] = result->RefinedFaces;
    json["cancelled_zero_pairs"] = result->CancelledZeroPairs;
    json["folded_quads_before_relaxation"] = result->FoldedQuadsBeforeRelaxation;
    json["relaxation_iterations"] = result->RelaxationIterations;
    json["even_leaves"] = evenLeaves || args.Has("--sweepable");
    if (!evenLeavesError.empty())
    {
      json["even_leaves_error"] = evenLeavesError;
    }
    json["sweepable"] = args.Has("--sweepable");
    if (args.Has("--sweepable"))
    {
      json["leaf_edges"] = result->Map.LeafEdges;
      json["rows"] = result->Map.Rows;
      json["twist"] = result->Map.Twist;
    }
    if (areaBalance > 0.0)
    {
      json["area_balance"] = { { "balance", areaBalance }, { "iterations", result->Map.AreaBalanceIterations },
        { "distortion_before", result->Map.AreaDistortionBefore },
        { "distortion_after", result->Map.AreaDistortionAfter }, { "ms", result->Map.AreaBalanceMs } };
    }
    std::vector<int> periods(foliation->Periods.data(), foliation->Periods.data() + foliation->Periods.size());
    json["class"] = { { "name", cmesh::ClassLabel(foliation->Class) }, { "periods", periods },
      { "cycle_basis", foliation->CycleBasis }, { "bounds_solid", foliation->BoundsSolid },
      { "fallback", strebel->GetFellBackToTreeCotree() } };
    if (!foliation->SolidError.empty())
    {
      json["class"]["solid_error"] = foliation->SolidError;
    }
    json["cylinder_count"] = foliation->Cylinders.size();
    json["strebel_warnings"] = foliation->Warnings;
    json["foliation_source"] = filter->GetUsedInputFoliation() ? "strebel" : "computed";
    json["timings_ms"] = { { "read", input.ReadMs }, { "validation", input.ValidationMs },
      { "strebel", strebelMs }, { "strebel_forms", foliation->FormsMs }, { "strebel_solid", foliation->SolidMs },
      { "forms", filter->GetFormsMs() }, { "grid_map", filter->GetGridMapMs() },
      { "extraction", filter->GetExtractionMs() }, { "quality", filter->GetQualityMs() }, { "total", totalMs } };
    cmesh::PrintJson(json);
  }
  else
  {
    std::cout << args.Positional[0] << ": " << quads->GetNumberOfCells() << " quads, " << quads->GetNumberOfPoints()
              << " vertices, " << singular.size() << " singular vertices\n";
    std::cout << "class " << cmesh::ClassLabel(foliation->Class) << " (" << foliation->CycleBasis
              << " basis), periods";
    for (int i = 0; i < foliation->Periods.size(); ++i)
    {
      std::cout << " " << foliation->Periods[i];
    }
    std::cout << ", " << foliation->Cylinders.size() << " cylinders\n";
    if (args.Has("--sweepable"))
    {
      std::cout << "sweepable: " << result->Map.LeafEdges << " edges per leaf loop, " << result->Map.Rows
                << " rows, twist " << result->Map.Twist << "\n";
    }
    if (areaBalance > 0.0)
    {
      std::cout << "area balance " << areaBalance << ": " << result->Map.AreaBalanceIterations
                << " iterations, area distortion " << result->Map.AreaDistortionBefore << " -> "
                << result->Map.AreaDistortionAfter << "\n";
    }
    std::cout << "closed manifold " << (result->Check.ClosedManifold ? "yes" : "no") << ", colorable "
              << (result->Check.Colorable ? "yes" : "no") << ", Gauss-Bonnet residual "
              << result->Check.GaussBonnetResidual << "\n";
    std::cout << "scaled Jacobian min " << Field(quads, "MinScaledJacobian") << " mean "
              << Field(quads, "MeanScaledJacobian") << ", folded quads " << Field(quads, "FoldedQuads")
              << ", Hausdorff/diagonal " << Field(quads, "HausdorffRelative") << " (quads to input "
              << Field(quads, "HausdorffQuadToInputRelative") << ", input to quads "
              << Field(quads, "HausdorffInputToQuadRelative") << ")\n";
    std::cout << "time " << totalMs << " ms\n";
  }
  return cmesh::ExitOk;
}

const cmesh::CommandRegistrar registrar({ "quad", "quad mesh from the Strebel foliation", Usage,
  { "-o", "--size", "--target-quads", "--class", "--edges-out", "--area-balance", "--singularities",
    "--max-singularities", "--target-distortion", "--cone-separation", "--cones-out", "--layout-out" },
  { "--json", "--even-leaves", "--sweepable", "--tree-cotree", "--no-hausdorff" },
  RunQuad });

} // namespace
