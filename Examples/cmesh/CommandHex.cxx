// cmesh hex: hex mesh of the solid torus a genus-1 surface bounds — one-form → Strebel differential (Meridians)
// → sweepable quads → sweep of the O-grid meridian disk (DESIGN.md §4.7).
#include "CommandLine.h"
#include "GenusZero.h"
#include "PipelineSteps.h"
#include "SurfaceInput.h"

#include "HexSweep.h"
#include "QuadMeshing.h"
#include "StrebelDifferential.h"
#include "cmMeshIO.h"
#include "vtkHexSweep.h"
#include "vtkQuadFromFoliation.h"
#include "vtkStrebelDifferential.h"
#ifdef CM_HAVE_RENDERING
#include "Pictures.h"
#endif

#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#include <vtkUnstructuredGrid.h>

#include <chrono>
#include <iostream>

namespace
{

const char* const Usage = R"(usage: cmesh hex IN [--size H | --target-quads N] [--area-balance B] [--rings R] [-o OUT.vtu]
                [--quads-out Q.vtp] [--json]

Genus 0 (a ball): the box-type cube-map quads of the surface (as cmesh quad), then the padded O-grid of the ball
(vtkBallHexMesh): the n_x x n_y x n_z lattice mapped into the solid by a volumetric harmonic map onto the unit
ball, with one padding layer along the surface; "method": "cube_map" (--size, --target-quads, --area-balance,
--tetgen, -o, --quads-out, --png and --json apply).
Genus 1: hex mesh of the solid torus bounded by a closed oriented genus-1 triangle surface: the Strebel differential
whose leaves are meridians, a sweepable quad mesh of its foliation (4k edges per meridian, a twist of a multiple
of k), and the O-grid meridian disk swept through the quad rows, interior vertices placed by the volumetric
harmonic map of a TetGen tetrahedralization, then untangled and smoothed. The hex mesh's boundary is the quad mesh, vertex for vertex. A closed quad surface as input
(e.g. written by --quads-out or cmesh quad --sweepable) is swept as it is.

  --size H           target quad edge length (input units)
  --target-quads N   target number of boundary quads (default 2000)
  --area-balance B   B in [0, 1] (default 0.75 for solid tori, the cube map's 1 for balls): deform the quads'
                     grid map towards quads of equal surface area (as cmesh quad --area-balance; keeps the
                     quads sweepable); with 0 the quads miss thin parts and the hexes lose their volume
  --rings R          rings of the O-grid between its inner block and the boundary (default about k/2)
  --placement P      volumetric (default: TetGen tetrahedralization and the volumetric harmonic map onto the
                     solid cylinder, DESIGN.md 4.7) or grid (harmonic map of the structured grid, no tetrahedra)
  --tetgen SW        TetGen switches of the volumetric placement (default pYq1.5Q; must keep p and Y)
  -o OUT             write the hex mesh (.vtu, .vtk, .msh, .exo)
  --quads-out Q      write the boundary quad mesh (.vtp, .vtu, ...)
  --png F.png        picture: the hexes clipped by a plane through the centre (whole cells), faces coloured by
                     their scaled Jacobian (red 0, blue 1), edges drawn (needs an X display: xvfb-run -a)
  --png-size WxH     size of the picture in pixels (default 800x600)
  --json             print the report as JSON
Exit 2 on bad input: not genus 1, a surface that bounds no solid, or quads that cannot be swept.
)";

double Field(vtkDataObject* data, const char* name)
{
  vtkDataArray* array = data->GetFieldData()->GetArray(name);
  return array ? array->GetComponent(0, 0) : 0.0;
}

int RunHex(const cmesh::Arguments& args)
{
  const auto start = std::chrono::steady_clock::now();
  if (args.Positional.size() != 1)
  {
    throw cmesh::BadInput("expected one input surface (see cmesh hex --help)");
  }
  const std::string& name = args.Positional[0];
  std::array<int, 2> pictureSize{};
  const bool picture = cmesh::PictureRequested(args, pictureSize);
  // Triangles (the whole chain) or quads (swept as they are), validated as such.
  cmesh::SurfaceInput input = cmesh::ReadSurface(name);
  const cm::FaceList& faces = input.Mesh.Faces;
  bool quadInput = faces.Size() > 0;
  for (int f = 0; f < faces.Size() && quadInput; ++f)
  {
    quadInput = faces.Degree(f) == 4;
  }
  cm::ValidationOptions validation;
  validation.Faces = quadInput ? cm::RequiredFaces::Quads : cm::RequiredFaces::Triangles;
  input.Report = cm::ValidateSurface(input.Mesh, validation);
  if (input.Report.HasErrors())
  {
    throw cmesh::BadInput("'" + name + "' is not a valid input: " + input.Report.ErrorMessage());
  }
  if (input.Report.Topology && input.Report.Topology->Genus() == 0)
  {
    if (quadInput)
    {
      throw cmesh::BadInput("'" + name + "' is a genus-0 quad surface: cmesh hex builds the ball's hexes from the "
                                         "triangle surface (its cube-map quads); give the triangle surface");
    }
    return cmesh::RunGenusZeroHex(args, input, cmesh::MillisecondsSince(start));
  }
  if (input.Report.Topology && input.Report.Topology->Genus() != 1)
  {
    throw cmesh::BadInput("'" + name + "': the surface has genus " + std::to_string(input.Report.Topology->Genus()) +
      "; cmesh hex meshes balls (genus 0, cube-map quads) and solid tori (genus 1, swept) only");
  }

  // A triangle surface goes through the Strebel differential with meridian leaves and its sweepable quads; a quad
  // surface is swept as it is.
  double strebelMs = 0.0, quadsMs = 0.0;
  vtkNew<vtkStrebelDifferential> strebel;
  const cmesh::ProgressLines strebelProgress(strebel, "Strebel differential");
  vtkNew<vtkQuadFromFoliation> quadFilter;
  const cmesh::ProgressLines quadProgress(quadFilter, "quads");
  vtkSmartPointer<vtkPolyData> quads = input.Surface;
  if (!quadInput)
  {
    auto stepStart = std::chrono::steady_clock::now();
    cmesh::ErrorCapture strebelErrors(strebel);
    strebel->SetInputData(input.Surface);
    strebel->SetCohomologyClassToMeridians();
    strebel->SetLeavesPerUnit(0);
    strebel->Update();
    if (!strebel->GetResult())
    {
      cmesh::ThrowFilterFailure(name, strebelErrors, strebel->GetInvalidInput());
    }
    strebelMs = cmesh::MillisecondsSince(stepStart);

    stepStart = std::chrono::steady_clock::now();
    cmesh::ErrorCapture quadErrors(quadFilter);
    quadFilter->SetInputConnection(strebel->GetOutputPort(0));
    if (args.Has("--size"))
    {
      const double size = args.GetDouble("--size", 0.0);
      if (!(size > 0.0))
      {
        throw cmesh::BadInput("--size must be positive");
      }
      quadFilter->SetTargetEdgeLength(size);
    }
    else
    {
      const int n = args.GetInt("--target-quads", 2000);
      if (n < 1)
      {
        throw cmesh::BadInput("--target-quads must be at least 1");
      }
      quadFilter->SetTargetQuadCount(n);
    }
    quadFilter->SetSweepable(true);
    quadFilter->SetAreaBalance(cmesh::AreaBalanceArgument(args, cmesh::HexAreaBalance));
    quadFilter->SetComputeHausdorff(false);
    quadFilter->Update();
    if (!quadFilter->GetResult())
    {
      cmesh::ThrowFilterFailure(name, quadErrors, quadFilter->GetInvalidInput());
    }
    quads = quadFilter->GetOutput(0);
    quadsMs = cmesh::MillisecondsSince(stepStart);
  }
  else if (args.Has("--size") || args.Has("--target-quads") || args.Has("--area-balance"))
  {
    throw cmesh::BadInput(
      "'" + name + "' is already a quad mesh: --size, --target-quads and --area-balance do not apply");
  }

  // The sweep.
  const auto stepStart = std::chrono::steady_clock::now();
  vtkNew<vtkHexSweep> sweep;
  const cmesh::ProgressLines sweepProgress(sweep, "hex sweep");
  cmesh::ErrorCapture sweepErrors(sweep);
  sweep->SetInputData(quads);
  const std::string placement = args.Get("--placement", "volumetric");
  if (placement == "grid")
  {
    sweep->SetPlacementToGridHarmonic();
  }
  else if (placement != "volumetric")
  {
    throw cmesh::BadInput("--placement must be volumetric or grid, got '" + placement + "'");
  }
  if (args.Has("--tetgen"))
  {
    sweep->SetTetGenSwitches(args.Get("--tetgen").c_str());
  }
  if (args.Has("--rings"))
  {
    const int rings = args.GetInt("--rings", 0);
    if (rings < 1)
    {
      throw cmesh::BadInput("--rings must be at least 1");
    }
    sweep->SetRings(rings);
  }
  sweep->Update();
  const cm::HexSweepResult* result = sweep->GetResult();
  if (!result)
  {
    cmesh::ThrowFilterFailure(name, sweepErrors, sweep->GetInvalidInput());
  }
  vtkUnstructuredGrid* hexes = sweep->GetOutput();
  const double sweepMs = cmesh::MillisecondsSince(stepStart);

  for (const auto& [option, data] : { std::pair<const char*, vtkDataObject*>{ "-o", hexes },
         std::pair<const char*, vtkDataObject*>{ "--quads-out", quads } })
  {
    if (args.Has(option))
    {
      std::string error;
      if (!cm::WriteMeshFile(data, args.Get(option), error))
      {
        throw cmesh::BadInput(error);
      }
    }
  }
  if (picture)
  {
#ifdef CM_HAVE_RENDERING
    cmesh::RenderHexPicture(hexes, args.Get("--png"), pictureSize[0], pictureSize[1]);
#endif
  }

  const double surfaceVolume = cm::EnclosedVolume(input.Mesh);
  const double totalMs = cmesh::MillisecondsSince(start);
  if (args.Has("--json"))
  {
    cmesh::Json json = input.SummaryJson();
    json["input_kind"] = quadInput ? "quads" : "triangles";
    json["hexes"] = hexes->GetNumberOfCells();
    json["vertices"] = hexes->GetNumberOfPoints();
    json["boundary_quads"] = quads->GetNumberOfCells();
    json["boundary_matches_input"] = result->BoundaryMatchesInput;
    json["inverted"] = static_cast<int>(Field(hexes, "InvertedHexes"));
    json["min_scaled_jacobian"] = Field(hexes, "MinScaledJacobian");
    json["mean_scaled_jacobian"] = Field(hexes, "MeanScaledJacobian");
    json["tets"] = result->Tetrahedra;
    json["tet_points"] = result->TetPoints;
    json["not_located"] = result->NotLocated;
    json["meridian_edges"] = result->Structure.LeafEdges;
    json["rows"] = result->Structure.Rows;
    json["twist"] = result->Structure.Twist;
    json["block_size"] = result->BlockSize;
    json["rings"] = result->Rings;
    json["inverted_before_untangling"] = result->InvertedBeforeUntangling;
    json["untangled_vertices"] = result->UntangledVertices;
    const cm::HexUntanglingStatistics& global = result->GlobalUntangling;
    json["global_untangling"] =
      cmesh::GlobalUntanglingJson(global.InvertedBefore, global.InvertedAfter, global.OuterIterations, global.Ms);
    json["singular_edges"] =
      cmesh::SingularEdgesJson(result->SingularEdges.Interior, result->SingularEdges.Boundary);
    json["volume"] = result->Volume;
    json["surface_volume"] = surfaceVolume;
    json["volume_relative_error"] = surfaceVolume != 0.0 ? (result->Volume - surfaceVolume) / surfaceVolume : 0.0;
    json["timings_ms"] = { { "read", input.ReadMs }, { "validation", input.ValidationMs },
      { "strebel", strebelMs }, { "quads", quadsMs }, { "sweep", sweepMs },
      { "sweep_structure", result->StructureMs }, { "sweep_placement", result->PlacementMs },
      { "sweep_untangle", result->UntangleMs }, { "tetgen", result->TetGenMs },
      { "harmonic_map", result->HarmonicMapMs }, { "locate", result->LocateMs }, { "total", totalMs } };
    cmesh::PrintJson(json);
  }
  else
  {
    std::cout << name << ": " << hexes->GetNumberOfCells() << " hexes, " << hexes->GetNumberOfPoints()
              << " vertices, boundary " << quads->GetNumberOfCells() << " quads ("
              << (result->BoundaryMatchesInput ? "matches" : "DOES NOT match") << " the quad mesh)\n";
    std::cout << "meridians of " << result->Structure.LeafEdges << " edges, " << result->Structure.Rows
              << " rows, twist " << result->Structure.Twist << "; O-grid block " << result->BlockSize << " x "
              << result->BlockSize << ", " << result->Rings << " rings\n";
    std::cout << "scaled Jacobian min " << Field(hexes, "MinScaledJacobian") << " mean "
              << Field(hexes, "MeanScaledJacobian") << ", inverted " << Field(hexes, "InvertedHexes")
              << "; volume " << result->Volume << " (surface encloses " << surfaceVolume << ")\n";
    std::cout << "time " << totalMs << " ms\n";
  }
  return cmesh::ExitOk;
}

const cmesh::CommandRegistrar registrar({ "hex", "hex mesh of a solid torus by sweeping", Usage,
  { "-o", "--size", "--target-quads", "--area-balance", "--rings", "--quads-out", "--placement", "--tetgen",
    "--png", "--png-size" }, { "--json" }, RunHex });

} // namespace
