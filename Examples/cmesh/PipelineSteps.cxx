#include "PipelineSteps.h"

#include "HexExistence.h"
#include "HexSweep.h"
#include "HolomorphicForms.h"
#include "QuadMeshing.h"
#include "StrebelDifferential.h"
#include "SurfaceInput.h"
#include "cmMeshConversion.h"
#include "cmMeshIO.h"
#include "vtkHexExistenceCheck.h"
#include "vtkHexSweep.h"
#include "vtkHolomorphicOneForm.h"
#include "vtkQuadFromFoliation.h"
#include "vtkStrebelDifferential.h"
#ifdef CM_HAVE_RENDERING
#include "Pictures.h"
#endif

#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#include <vtkUnstructuredGrid.h>

#include <iostream>
#include <memory>
#include <sstream>

namespace cmesh
{

namespace
{

void Progress(const PipelineOptions& options, const std::string& step)
{
  if (options.Progress)
  {
    std::cerr << "cmesh pipeline: " << step << std::endl;
  }
}

void Write(vtkDataObject* data, const std::string& path, Json& files)
{
  std::string error;
  if (!cm::WriteMeshFile(data, path, error))
  {
    throw std::runtime_error(error);
  }
  files.push_back(path);
}

} // namespace

void SetStrebelClass(vtkStrebelDifferential* strebel, const std::string& text)
{
  if (text == "meridians")
  {
    strebel->SetCohomologyClassToMeridians();
    return;
  }
  if (text == "longitudes")
  {
    strebel->SetCohomologyClassToLongitudes();
    return;
  }
  std::vector<double> periods;
  std::stringstream stream(text);
  std::string token;
  while (std::getline(stream, token, ','))
  {
    size_t used = 0;
    double value = 0.0;
    try
    {
      value = std::stod(token, &used);
    }
    catch (const std::exception&)
    {
      used = 0;
    }
    if (token.empty() || used != token.size())
    {
      throw BadInput("--class must be meridians, longitudes or comma-separated integer periods p1,...,p2g, got '" +
        text + "'");
    }
    periods.push_back(value);
  }
  strebel->SetCohomologyClassToExplicitPeriods();
  strebel->SetNumberOfPeriods(static_cast<int>(periods.size()));
  for (size_t i = 0; i < periods.size(); ++i)
  {
    strebel->SetPeriod(static_cast<int>(i), periods[i]);
  }
}

double AreaBalanceArgument(const Arguments& args, double fallback)
{
  const double balance = args.GetDouble("--area-balance", fallback);
  if (!(balance >= 0.0 && balance <= 1.0))
  {
    throw BadInput("--area-balance must be between 0 and 1");
  }
  return balance;
}

const char* ClassLabel(cm::StrebelClass c)
{
  return c == cm::StrebelClass::Meridians ? "meridians" : c == cm::StrebelClass::Longitudes ? "longitudes" : "explicit";
}

Json RunPipelineSteps(vtkPolyData* surface, const std::string& prefix, const PipelineOptions& options)
{
  Json report;
  Json files = Json::array();
  Json pictures = Json::array();

  // 1. Holomorphic 1-forms and the Riemann matrix.
  Progress(options, "holomorphic 1-forms");
  auto clock = std::chrono::steady_clock::now();
  vtkNew<vtkHolomorphicOneForm> oneForm;
  ErrorCapture oneFormErrors(oneForm);
  oneForm->SetInputData(surface);
  oneForm->Update();
  const cm::HolomorphicForms* forms = oneForm->GetResult();
  if (!forms)
  {
    if (oneForm->GetInvalidInput())
    {
      throw BadInput(oneFormErrors.Text());
    }
    throw std::runtime_error(oneFormErrors.Text());
  }
  Json zeros = Json::array();
  for (int k = 0; k < forms->Genus; ++k)
  {
    for (const cm::Zero& z : forms->Zeros[k])
    {
      zeros.push_back({ { "form", k }, { "vertex", z.Vertex }, { "order", z.Order } });
    }
  }
  report["steps"]["oneform"] = { { "genus", forms->Genus }, { "vertices", surface->GetNumberOfPoints() },
    { "faces", surface->GetNumberOfPolys() }, { "riemann_matrix", ComplexMatrixJson(forms->PeriodsB) },
    { "tau", forms->Genus == 1 ? Json{ forms->Tau.real(), forms->Tau.imag() } : Json(nullptr) },
    { "symmetry_error", forms->SymmetryError }, { "imag_min_eigenvalue", forms->ImagMinEigenvalue },
    { "zeros", zeros } };
  report["timings_ms"]["oneform"] = MillisecondsSince(clock);
  Write(oneForm->GetOutput(0), prefix + "-oneform.vtp", files);

  // 2. Strebel differential (meridian leaves where the surface bounds a solid, else the same periods on the
  // tree-cotree basis) and its foliation.
  Progress(options, "Strebel differential and foliation");
  clock = std::chrono::steady_clock::now();
  vtkNew<vtkStrebelDifferential> strebel;
  ErrorCapture strebelErrors(strebel);
  strebel->SetInputData(surface);
  strebel->FallBackToTreeCotreeOn();
  strebel->SetPrecomputedForms(forms); // same surface, default star and cycles: no second factorization
  strebel->Update();
  const cm::StrebelResult* foliation = strebel->GetResult();
  if (!foliation)
  {
    throw std::runtime_error("Strebel differential: " + strebelErrors.Text());
  }
  Json cylinders = Json::array();
  for (const cm::StrebelCylinder& c : foliation->Cylinders)
  {
    cylinders.push_back({ { "height", c.Height }, { "circumference", c.Circumference }, { "area", c.Area } });
  }
  report["steps"]["strebel"] = { { "class", foliation->CycleBasis == "solid" ? "meridians" : "tree-cotree periods" },
    { "periods", std::vector<int>(foliation->Periods.data(), foliation->Periods.data() + foliation->Periods.size()) },
    { "cycle_basis", foliation->CycleBasis }, { "fallback", strebel->GetFellBackToTreeCotree() },
    { "reused_forms", foliation->ReusedForms },
    { "bounds_solid", foliation->BoundsSolid }, { "zeros", foliation->Zeros.size() }, { "cylinders", cylinders },
    { "continuity_error", foliation->ContinuityError }, { "total_area", foliation->TotalArea },
    { "warnings", foliation->Warnings } };
  report["timings_ms"]["strebel"] = MillisecondsSince(clock);
  Write(strebel->GetOutput(0), prefix + "-foliation.vtp", files);
  Write(strebel->GetOutput(2), prefix + "-foliation-leaves.vtp", files);

  // 3. Quad mesh from the foliation of step 2 (its h and *h: no forms computed again). On a surface bounding a
  // solid torus (genus 1, meridian leaves) the quad mesh is made sweepable (4k edges per meridian, a twist of a
  // multiple of k), so that the one quad mesh is at once the pipeline's quad output, the input of the hex-existence
  // check and the boundary of the hex mesh of step 5. If that rounding fails, the plain quad mesh is made instead
  // and step 5 says why there is no hex mesh.
  Progress(options, "quad mesh from the foliation");
  clock = std::chrono::steady_clock::now();
  //
  // On any solid (genus >= 1, meridian leaves) the periods of dU are rounded to even integers (EvenLeaves; sweepable
  // implies it): then every edge cycle of the quads that bounds in the solid has even length, which is what a hex
  // mesh needs (Erickson 2014). Length ≡ ∮dU + ∮dV (mod 2) for a grid-edge cycle; such a cycle is a sum of meridians
  // plus twice a cycle in Z2 homology, on which ∮dV = N_V c([γ]) is even (c = 0 on the meridians) and ∮dU is even.
  const bool solidMeridians =
    foliation->BoundsSolid && foliation->CycleBasis == "solid" && foliation->Class == cm::StrebelClass::Meridians;
  const bool solidTorus = forms->Genus == 1 && solidMeridians;
  vtkSmartPointer<vtkQuadFromFoliation> quad;
  std::unique_ptr<ErrorCapture> quadErrors;
  bool evenLeaves = solidMeridians;
  int targetQuads = options.TargetQuadCount;
  auto makeQuads = [&](bool sweepable) {
    quad = vtkSmartPointer<vtkQuadFromFoliation>::New();
    quadErrors = std::make_unique<ErrorCapture>(quad);
    quad->SetInputData(strebel->GetOutput(0));
    if (options.TargetEdgeLength > 0.0)
    {
      quad->SetTargetEdgeLength(options.TargetEdgeLength);
    }
    quad->SetTargetQuadCount(targetQuads);
    quad->SetSweepable(sweepable);
    quad->SetEvenLeaves(evenLeaves);
    // A solid torus's quads are the hex mesh's boundary: balanced by default (HexAreaBalance) so that the hexes
    // keep the volume of thin parts.
    quad->SetAreaBalance(solidTorus && !options.AreaBalanceGiven ? HexAreaBalance : options.AreaBalance);
    quad->Update();
    return quad->GetResult() != nullptr;
  };
  bool sweepable = solidTorus;
  std::string sweepableError, evenLeavesError;
  if (!makeQuads(sweepable) && sweepable)
  {
    sweepableError = quadErrors->Text();
    sweepable = false;
    makeQuads(false);
  }
  // The default target is a guess: where zeros of ω lie too close or quads stand up from thin parts at it, more
  // quads help (the gate's message says so); the user's own target is kept as given.
  for (int raise = 0; raise < 2 && !quad->GetResult() && !options.TargetGiven; ++raise)
  {
    targetQuads *= 2;
    makeQuads(sweepable);
  }
  if (!quad->GetResult() && evenLeaves)
  {
    evenLeavesError = quadErrors->Text();
    evenLeaves = false;
    makeQuads(false);
  }
  const cm::QuadMeshingResult* quads = quad->GetResult();
  if (!quads)
  {
    throw Failure("quad mesh: " + quadErrors->Text());
  }
  vtkPolyData* quadMesh = quad->GetOutput(0);
  Json valences, singular;
  ValenceCensus(quadMesh, valences, singular);
  report["steps"]["quad"] = { { "quads", quadMesh->GetNumberOfCells() }, { "vertices", quadMesh->GetNumberOfPoints() },
    { "singular_vertices", singular }, { "valence_histogram", valences },
    { "gauss_bonnet_residual", quads->Check.GaussBonnetResidual }, { "colorable", quads->Check.Colorable },
    { "closed_manifold", quads->Check.ClosedManifold },
    { "min_scaled_jacobian", FieldNumber(quadMesh, "MinScaledJacobian") },
    { "mean_scaled_jacobian", FieldNumber(quadMesh, "MeanScaledJacobian") },
    { "folded_quads", static_cast<int>(FieldNumber(quadMesh, "FoldedQuads")) },
    { "hausdorff_relative", FieldNumber(quadMesh, "HausdorffRelative") },
    { "foliation_source", quad->GetUsedInputFoliation() ? "strebel" : "computed" }, { "sweepable", sweepable },
    { "even_leaves", evenLeaves || sweepable }, { "target_quads", targetQuads },
    { "area_balance", quad->GetAreaBalance() } };
  if (!sweepableError.empty())
  {
    report["steps"]["quad"]["sweepable_error"] = sweepableError;
  }
  if (!evenLeavesError.empty())
  {
    report["steps"]["quad"]["even_leaves_error"] = evenLeavesError;
  }
  report["timings_ms"]["quad"] = MillisecondsSince(clock);
  Write(quadMesh, prefix + "-quads.vtu", files);
  Write(quadMesh, prefix + "-quads.vtp", files);

  // 4. Does a hex mesh with this quad boundary exist?
  Progress(options, "hex-mesh existence of the quad mesh");
  clock = std::chrono::steady_clock::now();
  vtkNew<vtkHexExistenceCheck> hexCheck;
  ErrorCapture hexCheckErrors(hexCheck);
  hexCheck->SetInputData(quadMesh);
  hexCheck->Update();
  const cm::HexCheckResult* verdict = hexCheck->GetResult();
  if (verdict)
  {
    Json loops = Json::array();
    for (const cm::HandleCycle& cycle : verdict->HandleCycles)
    {
      loops.push_back({ { "edges", cycle.Edges }, { "odd", cycle.Odd } });
    }
    report["steps"]["hexcheck"] = { { "admits_hex_mesh", verdict->AdmitsHexMesh }, { "reason", verdict->Reason },
      { "quads", verdict->Quads }, { "bipartite", verdict->Bipartite }, { "colorable", verdict->Colorable },
      { "handle_loops", loops }, { "method", verdict->Method } };
  }
  else
  {
    // E.g. a quad mesh of a self-intersecting surface: report why instead of failing the whole run.
    report["steps"]["hexcheck"] = { { "error", hexCheckErrors.Text() } };
  }
  report["timings_ms"]["hexcheck"] = MillisecondsSince(clock);

  // 5. Hex mesh of the solid torus by sweeping the O-grid meridian disk through the quad rows (vtkHexSweep; its
  // boundary is the quad mesh of step 3, vertex for vertex).
  vtkSmartPointer<vtkUnstructuredGrid> hexMesh;
  Json hexStep = { { "made", false } };
  if (forms->Genus != 1)
  {
    hexStep["reason"] = "hex sweeping needs genus 1";
    hexStep["detail"] = "hex meshes of genus-" + std::to_string(forms->Genus) +
      " handlebodies are not built yet; steps.hexcheck says whether these quads admit one";
  }
  else if (!solidTorus)
  {
    hexStep["reason"] = "the surface bounds no solid";
    if (!foliation->SolidError.empty())
    {
      hexStep["detail"] = foliation->SolidError;
    }
  }
  else if (!sweepable)
  {
    hexStep["reason"] = "the quad mesh could not be made sweepable";
    hexStep["detail"] = sweepableError;
  }
  else
  {
    Progress(options, "hex mesh by sweeping");
    clock = std::chrono::steady_clock::now();
    vtkNew<vtkHexSweep> sweep;
    ErrorCapture sweepErrors(sweep);
    sweep->SetInputData(quadMesh);
    sweep->Update();
    const double sweepMs = MillisecondsSince(clock);
    const cm::HexSweepResult* swept = sweep->GetResult();
    if (!swept)
    {
      hexStep["reason"] = "the hex sweep failed";
      hexStep["detail"] = sweepErrors.Text();
    }
    else
    {
      hexMesh = sweep->GetOutput();
      cm::SurfaceMesh mesh;
      std::string error;
      const double surfaceVolume = cm::FromPolyData(surface, mesh, error) ? cm::EnclosedVolume(mesh) : 0.0;
      hexStep = { { "made", true }, { "hexes", hexMesh->GetNumberOfCells() },
        { "vertices", hexMesh->GetNumberOfPoints() }, { "boundary_quads", quadMesh->GetNumberOfCells() },
        { "boundary_matches_input", swept->BoundaryMatchesInput },
        { "inverted", static_cast<int>(FieldNumber(hexMesh, "InvertedHexes")) },
        { "min_scaled_jacobian", FieldNumber(hexMesh, "MinScaledJacobian") },
        { "mean_scaled_jacobian", FieldNumber(hexMesh, "MeanScaledJacobian") }, { "tets", swept->Tetrahedra },
        { "tet_points", swept->TetPoints }, { "not_located", swept->NotLocated },
        { "meridian_edges", swept->Structure.LeafEdges }, { "rows", swept->Structure.Rows },
        { "twist", swept->Structure.Twist }, { "block_size", swept->BlockSize }, { "rings", swept->Rings },
        { "inverted_before_untangling", swept->InvertedBeforeUntangling },
        { "untangled_vertices", swept->UntangledVertices },
        { "global_untangling",
          GlobalUntanglingJson(swept->GlobalUntangling.InvertedBefore, swept->GlobalUntangling.InvertedAfter,
            swept->GlobalUntangling.OuterIterations, swept->GlobalUntangling.Ms) },
        { "volume", swept->Volume },
        { "singular_edges", SingularEdgesJson(swept->SingularEdges.Interior, swept->SingularEdges.Boundary) },
        { "surface_volume", surfaceVolume },
        { "volume_relative_error", surfaceVolume != 0.0 ? (swept->Volume - surfaceVolume) / surfaceVolume : 0.0 },
        { "timings_ms",
          { { "sweep", sweepMs }, { "sweep_structure", swept->StructureMs },
            { "sweep_placement", swept->PlacementMs }, { "sweep_untangle", swept->UntangleMs },
            { "tetgen", swept->TetGenMs }, { "harmonic_map", swept->HarmonicMapMs },
            { "locate", swept->LocateMs } } } };
      Write(hexMesh, prefix + "-hex.vtu", files);
    }
    report["timings_ms"]["hex"] = MillisecondsSince(clock);
  }
  report["steps"]["hex"] = hexStep;

  // Pictures of each step.
  if (options.Pictures)
  {
#ifdef CM_HAVE_RENDERING
    if (!HaveDisplay())
    {
      report["pictures_skipped"] = "no X display (run under xvfb-run -a, or pass --no-pictures)";
    }
    else
    {
      Progress(options, "pictures");
      clock = std::chrono::steady_clock::now();
      std::vector<vtkIdType> singularIds;
      for (const auto& s : singular)
      {
        singularIds.push_back(s["vertex"].get<vtkIdType>());
      }
      RenderQuadPicture(quadMesh, singularIds, prefix + "-quads.png", options.PictureWidth, options.PictureHeight);
      pictures.push_back(prefix + "-quads.png");

      // The foliation: horizontal leaves (blue) and vertical trajectories (grey) over the surface, the critical
      // graph in red.
      std::vector<PictureLayer> foliationLayers(3);
      foliationLayers[0].Data = strebel->GetOutput(0);
      foliationLayers[0].Color = { 0.95, 0.95, 0.95 };
      foliationLayers[1].Data = strebel->GetOutput(2);
      foliationLayers[1].Color = { 0.1, 0.3, 0.8 };
      foliationLayers[1].TubeRadius = 0.0012;
      foliationLayers[2].Data = strebel->GetOutput(1);
      foliationLayers[2].Color = { 0.85, 0.1, 0.1 };
      foliationLayers[2].TubeRadius = 0.003;
      RenderPicture(foliationLayers, prefix + "-foliation.png", options.PictureWidth, options.PictureHeight);
      pictures.push_back(prefix + "-foliation.png");

      // The hex-existence check: handle loops and the witness (an odd cycle bounding inside), if any.
      if (verdict)
      {
        RenderHandlesPicture(hexCheck->GetOutput(0), hexCheck->GetOutput(1), prefix + "-handles.png",
          options.PictureWidth, options.PictureHeight);
        pictures.push_back(prefix + "-handles.png");
      }
      // The hex mesh, clipped through its centre to show the meridian disks' O-grids.
      if (hexMesh)
      {
        RenderHexPicture(hexMesh, prefix + "-hex.png", options.PictureWidth, options.PictureHeight);
        pictures.push_back(prefix + "-hex.png");
      }
      report["timings_ms"]["pictures"] = MillisecondsSince(clock);
    }
#else
    report["pictures_skipped"] = "cmesh was built without VTK rendering";
#endif
  }
  report["files"] = files;
  report["pictures"] = pictures;
  return report;
}

} // namespace cmesh
