#include "OpenSurface.h"
#include "PipelineSteps.h"

#include "BoundaryQuads.h"
#include "MeshTopology.h"
#include "QuadMeshing.h"
#include "vtkQuadFromBoundaryMap.h"

#include "cmMeshConversion.h"
#include "cmMeshIO.h"
#ifdef CM_HAVE_RENDERING
#include "Pictures.h"
#endif

#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#include <vtkStringArray.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <iostream>

namespace cmesh
{

namespace
{

std::string FieldString(vtkPolyData* data, const char* name)
{
  auto* array = vtkStringArray::SafeDownCast(data->GetFieldData()->GetAbstractArray(name));
  return array && array->GetNumberOfValues() > 0 ? array->GetValue(0) : std::string();
}

// The boundary points are interpolated on the input's boundary edges: only rounding may separate them from it.
constexpr double BoundaryDistanceTolerance = 1e-9;

} // namespace

std::string BoundaryQuadsGateFailure(vtkPolyData* quads)
{
  if (quads->GetNumberOfCells() == 0)
  {
    return "no quads";
  }
  if (FieldNumber(quads, "ClosedBoundaryLoops") != 1.0)
  {
    return "an input boundary loop is not exactly one closed quad boundary loop";
  }
  if (FieldNumber(quads, "BoundaryFormula") != 1.0)
  {
    return "the boundary formula sum(4 - k) + sum_boundary(3 - k) = 4 chi does not hold (sum " +
      std::to_string(static_cast<long long>(FieldNumber(quads, "BoundaryFormulaSum"))) + ", chi " +
      std::to_string(static_cast<long long>(FieldNumber(quads, "EulerCharacteristic"))) + ")";
  }
  const bool formQuads = FieldString(quads, "Map") == "symmetric_form";
  if (formQuads && FieldNumber(quads, "SingularAtZeros") != 1.0)
  {
    return "the singular vertices are not exactly the zeros of the symmetric form";
  }
  if (!formQuads && FieldNumber(quads, "InteriorSingularVertices") != 0.0)
  {
    return std::to_string(static_cast<long long>(FieldNumber(quads, "InteriorSingularVertices"))) +
      " interior singular vertices (a disk or an annulus needs none)";
  }
  if (!(FieldNumber(quads, "MaxBoundaryDistanceRelative", 1.0) <= BoundaryDistanceTolerance))
  {
    return "boundary points lie " + std::to_string(FieldNumber(quads, "MaxBoundaryDistanceRelative")) +
      " of the diagonal off the input boundary";
  }
  const int folded = static_cast<int>(FieldNumber(quads, "FoldedQuads"));
  if (folded > 0)
  {
    const long long flipped = static_cast<long long>(FieldNumber(quads, "MapFlippedTriangles"));
    return std::to_string(folded) + " quads have a corner folded against the surface (" +
      (flipped > 0 ? std::to_string(flipped) + " triangles flip in the conformal map"
                   : std::string("the conformal map is fold-free: such a quad spans a part of the surface that "
                               "bends by more than 90 degrees, a protrusion the conformal map shrinks (coarse quads "
                               "there) or a corner of the rectangle on a straight stretch of boundary")) +
      "; Documentation/BoundaryQuads.md)";
  }
  return {};
}

namespace
{

/// One run of vtkQuadFromBoundaryMap; `failure` is the filter's error or the gate's reason (empty when it passes).
vtkSmartPointer<vtkQuadFromBoundaryMap> BoundaryQuadsRun(vtkPolyData* surface, int targetQuads, bool hausdorff,
  double areaBalance, std::string& failure, bool& invalidInput)
{
  auto filter = vtkSmartPointer<vtkQuadFromBoundaryMap>::New();
  const ProgressLines progress(filter, "boundary quads");
  ErrorCapture errors(filter);
  filter->SetInputData(surface);
  filter->SetTargetQuadCount(targetQuads);
  filter->SetComputeHausdorff(hausdorff);
  filter->SetAreaBalance(areaBalance);
  filter->Update();
  invalidInput = filter->GetInvalidInput();
  if (!filter->GetResult() || filter->GetOutput()->GetNumberOfCells() == 0)
  {
    failure = errors.Text().empty() ? std::string("the boundary quads failed") : errors.Text();
    return nullptr;
  }
  failure = BoundaryQuadsGateFailure(filter->GetOutput());
  if (!failure.empty())
  {
    failure = "the boundary quads did not pass the validation gate: " + failure;
  }
  else if (!errors.Text().empty())
  {
    std::cerr << "cmesh: warning: " << errors.Text() << "\n";
  }
  return filter;
}

} // namespace

vtkSmartPointer<vtkQuadFromBoundaryMap> GatedBoundaryQuads(vtkPolyData* surface, int targetQuads, bool hausdorff,
  std::string& failure, bool& invalidInput, double areaBalance, bool areaBalanceGiven)
{
  auto filter = BoundaryQuadsRun(surface, targetQuads, hausdorff, areaBalance, failure, invalidInput);
  if (!filter)
  {
    return nullptr;
  }
  // A disk or an annulus whose conformal rectangle or cylinder shrinks part of it (a head on its shoulders: the
  // crown gets a few coarse quads) is retried with area balancing, β = 1 then ½, unless the user chose β: the
  // balanced quads are kept when they pass the gate and are closer to the surface (or when the conformal ones
  // failed the gate).
  auto distance = [](vtkQuadFromBoundaryMap* f) { return FieldNumber(f->GetOutput(), "HausdorffRelative", -1.0); };
  const std::string mapKind = FieldString(filter->GetOutput(), "Map");
  const bool rectangle = mapKind == "rectangle" || mapKind == "cylinder";
  const bool poor = !failure.empty() || distance(filter) > AutomaticBalanceHausdorff;
  if (!areaBalanceGiven && rectangle && poor)
  {
    std::string tried;
    for (const double balance : { 1.0, 0.5 })
    {
      std::string balancedFailure;
      bool balancedInvalid = false;
      auto balanced = BoundaryQuadsRun(surface, targetQuads, hausdorff, balance, balancedFailure, balancedInvalid);
      if (balanced && balancedFailure.empty() && (!failure.empty() || distance(balanced) < distance(filter)))
      {
        filter = balanced;
        failure.clear();
      }
      // The gate's reason without its prefix and explanation (given once, for the conformal quads).
      const std::string prefix = "the boundary quads did not pass the validation gate: ";
      std::string reason = balancedFailure.rfind(prefix, 0) == 0 ? balancedFailure.substr(prefix.size()) : balancedFailure;
      reason = reason.substr(0, reason.find(" ("));
      tried += std::string(tried.empty() ? "" : "; ") + "with area balancing " + (balance == 1.0 ? "1" : "0.5") +
        ", " + (balancedFailure.empty() ? "passed but farther from the surface" : reason);
      if (failure.empty() && distance(filter) <= AutomaticBalanceHausdorff)
      {
        break; // good enough: β = ½ is tried only when β = 1 fails or stays off the surface
      }
    }
    if (!failure.empty())
    {
      failure += " (retried: " + tried + ")";
    }
  }
  return failure.empty() ? filter : nullptr;
}

Json BoundaryQuadsJson(vtkPolyData* quads)
{
  Json valences, singular;
  ValenceCensus(quads, valences, singular);
  Json corners = Json::array();
  if (vtkDataArray* array = quads->GetFieldData()->GetArray("Corners"))
  {
    for (vtkIdType c = 0; c < array->GetNumberOfTuples(); ++c)
    {
      corners.push_back({ { "vertex", static_cast<long long>(array->GetComponent(c, 0)) },
        { "valence", static_cast<int>(array->GetComponent(c, 1)) } });
    }
  }
  const double hausdorff = FieldNumber(quads, "HausdorffRelative", -1.0);
  Json json;
  json["method"] = "boundary_map";
  json["domain"] = FieldString(quads, "Domain");
  json["map"] = FieldString(quads, "Map"); // rectangle, polygon or cylinder
  json["hole_rotation_residual"] = FieldNumber(quads, "HoleRotationResidual");
  json["boundary_loops"] = static_cast<int>(FieldNumber(quads, "BoundaryLoops"));
  json["quads"] = quads->GetNumberOfCells();
  json["vertices"] = quads->GetNumberOfPoints();
  json["counts"] = { static_cast<int>(quads->GetFieldData()->GetArray("Counts")->GetComponent(0, 0)),
    static_cast<int>(quads->GetFieldData()->GetArray("Counts")->GetComponent(0, 1)) };
  json["conformal_modulus"] = FieldNumber(quads, "ConformalModulus");
  json["corners"] = corners;
  json["sharp_corners"] = FieldNumber(quads, "SharpCorners") == 1.0;
  json["valence_histogram"] = valences;
  json["interior_singular_vertices"] = static_cast<int>(FieldNumber(quads, "InteriorSingularVertices"));
  json["boundary_formula"] = { { "sum", static_cast<long long>(FieldNumber(quads, "BoundaryFormulaSum")) },
    { "euler_characteristic", static_cast<long long>(FieldNumber(quads, "EulerCharacteristic")) },
    { "holds", FieldNumber(quads, "BoundaryFormula") == 1.0 } };
  json["closed_boundary_loops"] = FieldNumber(quads, "ClosedBoundaryLoops") == 1.0;
  json["max_boundary_distance_relative"] = FieldNumber(quads, "MaxBoundaryDistanceRelative");
  json["folded_quads"] = static_cast<int>(FieldNumber(quads, "FoldedQuads"));
  json["area_balance"] = FieldNumber(quads, "AreaBalance");
  json["area_balance_iterations"] = static_cast<int>(FieldNumber(quads, "AreaBalanceIterations"));
  json["folded_quads_before_relaxation"] = static_cast<int>(FieldNumber(quads, "FoldedQuadsBeforeRelaxation"));
  json["relaxation_iterations"] = static_cast<int>(FieldNumber(quads, "RelaxationIterations"));
  json["min_scaled_jacobian"] = FieldNumber(quads, "MinScaledJacobian");
  json["mean_scaled_jacobian"] = FieldNumber(quads, "MeanScaledJacobian");
  json["hausdorff_relative"] = hausdorff >= 0.0 ? Json(hausdorff) : Json(nullptr);
  if (vtkDataArray* zeros = quads->GetFieldData()->GetArray("FormZeros")) // map symmetric_form
  {
    Json list = Json::array();
    for (vtkIdType z = 0; z < zeros->GetNumberOfTuples(); ++z)
    {
      list.push_back({ { "vertex", static_cast<long long>(zeros->GetComponent(z, 0)) },
        { "order", static_cast<int>(zeros->GetComponent(z, 1)) } });
    }
    json["form_zeros"] = list;
    json["forms_genus"] = static_cast<int>(FieldNumber(quads, "FormsGenus"));
    json["corner_cones"] = FieldNumber(quads, "CornerCones") == 1.0;
    json["corner_cones_fallback"] = FieldString(quads, "CornerConeFallback");
    json["symmetric_form"] = static_cast<int>(FieldNumber(quads, "SymmetricForm"));
    json["boundary_snap_relative"] = FieldNumber(quads, "BoundarySnapRelative");
    json["singular_at_zeros"] = FieldNumber(quads, "SingularAtZeros") == 1.0;
    vtkDataArray* turns = quads->GetFieldData()->GetArray("SharpTurns");
    json["sharp_turns"] = { { "convex", turns ? static_cast<int>(turns->GetComponent(0, 0)) : 0 },
      { "reflex", turns ? static_cast<int>(turns->GetComponent(0, 1)) : 0 } };
  }
  return json;
}

int RunBoundaryQuad(const Arguments& args, const SurfaceInput& input, double readMs)
{
  const auto start = std::chrono::steady_clock::now();
  const std::string& name = args.Positional[0];
  for (const char* option : { "--class", "--tree-cotree", "--even-leaves", "--sweepable", "--edges-out" })
  {
    if (args.Has(option))
    {
      throw BadInput(std::string(option) + " applies to closed surfaces (the foliation quads); '" + name +
        "' has boundary and gets boundary-aligned quads of its conformal rectangle, polygon or cylinder");
    }
  }
  std::string failure;
  bool invalidInput = false;
  const auto filter = GatedBoundaryQuads(input.Surface,
    TargetQuadsArgument(args, cm::SurfaceArea(input.Mesh), 1000, 1), !args.Has("--no-hausdorff"), failure,
    invalidInput, AreaBalanceArgument(args), args.Has("--area-balance"));
  if (!filter)
  {
    if (invalidInput)
    {
      throw BadInput("'" + name + "': " + failure);
    }
    throw Failure("'" + name + "': " + failure);
  }
  vtkPolyData* quads = filter->GetOutput();
  if (args.Has("-o"))
  {
    std::string error;
    if (!cm::WriteMeshFile(quads, args.Get("-o"), error))
    {
      throw BadInput(error);
    }
  }
  const double totalMs = readMs + MillisecondsSince(start);
  const double hausdorff = FieldNumber(quads, "HausdorffRelative", -1.0);
  const Json figures = BoundaryQuadsJson(quads);
  if (args.Has("--json"))
  {
    Json json = input.SummaryJson();
    for (const auto& [key, value] : figures.items())
    {
      json[key] = value;
    }
    json["area_balance_automatic"] = !args.Has("--area-balance") && FieldNumber(quads, "AreaBalance") > 0.0;
    json["timings_ms"] = { { "read", input.ReadMs }, { "validation", input.ValidationMs },
      { "quads", FieldNumber(quads, "QuadsMs") }, { "total", totalMs } };
    PrintJson(json);
  }
  else
  {
    std::cout << name << ": " << quads->GetNumberOfCells() << " boundary-aligned quads ("
              << FieldString(quads, "Domain") << " onto its " << FieldString(quads, "Map") << ", modulus "
              << FieldNumber(quads, "ConformalModulus") << "), "
              << figures["corners"].size() << " corners, " << figures["interior_singular_vertices"].get<int>()
              << " interior singular vertices\n";
    if (FieldNumber(quads, "AreaBalance") > 0.0)
    {
      std::cout << "area balancing " << FieldNumber(quads, "AreaBalance")
                << (args.Has("--area-balance") ? "" : " (automatic: the conformal quads missed part of the surface)")
                << "\n";
    }
    std::cout << "scaled Jacobian min " << FieldNumber(quads, "MinScaledJacobian") << " mean "
              << FieldNumber(quads, "MeanScaledJacobian") << ", folded quads 0, Hausdorff/diagonal " << hausdorff
              << "\n";
    std::cout << "time " << totalMs << " ms\n";
  }
  return ExitOk;
}

Json RunOpenSurfacePipelineSteps(vtkPolyData* surface, const std::string& prefix, int targetQuads, bool pictures,
  int pictureWidth, int pictureHeight, bool progress, double areaBalance, bool areaBalanceGiven)
{
  if (progress)
  {
    std::cerr << "cmesh pipeline: boundary-aligned quads\n";
  }
  const auto clock = std::chrono::steady_clock::now();
  std::string failure;
  bool invalidInput = false;
  const auto filter =
    GatedBoundaryQuads(surface, targetQuads, true, failure, invalidInput, areaBalance, areaBalanceGiven);
  if (!filter)
  {
    if (invalidInput)
    {
      throw BadInput(failure);
    }
    throw Failure("quad mesh: " + failure);
  }
  vtkPolyData* quads = filter->GetOutput();
  Json report;
  const char* formsReason = "the surface has boundary: its quads are the boundary-aligned ones of its conformal "
                            "rectangle, polygon or cylinder, or of a symmetric form of its Schottky double (steps.quad "
                            "map, form_zeros; cmesh oneform gives the double's forms)";
  report["steps"]["oneform"] = { { "made", false }, { "reason", formsReason } };
  // A disk's rectangle, an annulus's cylinder and a rectilinear domain's polygon are the boundary Strebel
  // differential dz² (cmesh strebel).
  const cm::BoundaryQuadMesh& map = *filter->GetResult();
  cm::SurfaceMesh mesh;
  std::string conversionError;
  if (map.PolygonMap && cm::FromPolyData(surface, mesh, conversionError) &&
    static_cast<int>(map.Map.size()) == mesh.NumberOfPoints())
  {
    report["steps"]["strebel"] = PolygonStrebelFigures(map, cm::MeshTopology(mesh.NumberOfPoints(), mesh.Faces));
    report["steps"]["strebel"]["made"] = true;
  }
  else if ((map.Domain == cm::BoundaryDomain::Disk || map.Domain == cm::BoundaryDomain::Annulus) && !map.PolygonMap)
  {
    report["steps"]["strebel"] = BoundaryStrebelFigures(map);
    report["steps"]["strebel"]["made"] = true;
  }
  else
  {
    report["steps"]["strebel"] = { { "made", false }, { "reason", formsReason } };
  }
  report["steps"]["quad"] = BoundaryQuadsJson(quads);
  report["steps"]["quad"]["target_quads"] = targetQuads;
  report["steps"]["hexcheck"] = { { "admits_hex_mesh", nullptr },
    { "reason", "the surface has boundary: it bounds no solid" } };
  report["steps"]["hex"] = { { "made", false }, { "reason", "the surface is not closed: it bounds no solid" } };
  report["timings_ms"]["quad"] = MillisecondsSince(clock);
  Json files = Json::array();
  for (const char* suffix : { "-quads.vtu", "-quads.vtp" })
  {
    std::string error;
    if (!cm::WriteMeshFile(quads, prefix + suffix, error))
    {
      throw std::runtime_error(error);
    }
    files.push_back(prefix + suffix);
  }
  report["files"] = files;
  report["pictures"] = Json::array();
  if (pictures)
  {
#ifdef CM_HAVE_RENDERING
    if (!HaveDisplay())
    {
      report["pictures_skipped"] = "no X display (run under xvfb-run -a, or pass --no-pictures)";
    }
    else
    {
      std::vector<PictureLayer> layers(1);
      layers[0].Data = quads;
      layers[0].Color = { 0.92, 0.9, 0.8 };
      layers[0].ShowEdges = true;
      PictureView view;
      view.Zoom = 1.0; // flat domains fill the oblique view's width: the default zoom would crop them
      RenderPicture(layers, prefix + "-quads.png", pictureWidth, pictureHeight, view);
      report["pictures"].push_back(prefix + "-quads.png");
    }
#else
    (void)pictureWidth;
    (void)pictureHeight;
    report["pictures_skipped"] = "cmesh was built without VTK rendering";
#endif
  }
  return report;
}

} // namespace cmesh
