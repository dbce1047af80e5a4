// cmesh pipeline: the main job. Surface -> holomorphic 1-forms -> Strebel foliation -> quad mesh (from the Strebel
// output's h and *h) -> hex-existence verdict of the quad mesh, with every figure in one report and pictures.
#include "CommandLine.h"
#include "GenusZero.h"
#include "OpenSurface.h"
#include "PipelineSteps.h"
#include "SurfaceInput.h"

#include "cmMeshIO.h"
#include "vtkGenusSurfaceSource.h"
#ifdef CM_HAVE_RENDERING
#include "Pictures.h"
#endif

#include <vtkNew.h>
#include <vtkPolyData.h>

#include <array>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <unistd.h>

namespace
{

const char* const Usage = R"(usage: cmesh pipeline [IN] [--size H | --target-quads N] [--area-balance B] [-o OUTDIR] [--quiet]
                     [--no-pictures] [--png-size WxH]

Runs the whole chain on a closed surface of genus >= 1 (genus 0: the cube-map quads and the ball's hex mesh; with
boundary: the boundary-aligned quads of cmesh quad, and steps oneform, strebel, hexcheck and hex say why they are not
made): holomorphic 1-forms and the Riemann matrix, the Strebel
differential and its foliation (meridian leaves; on a surface that does not bound a solid, 0 on a_i and 1 on b_i
of the tree-cotree basis, with a warning in the report), the quad mesh read off that foliation (from the Strebel
step's h and *h: the forms are not computed again), whether a hex mesh with that quad boundary exists, and, when
the surface bounds a solid torus (genus 1), the hex mesh swept from the quads (vtkHexSweep; the quad mesh is then
made sweepable: 4k edges per meridian, a twist of a multiple of k). Without IN it runs on the embedded default
input, a genus-2 surface the project generates. --area-balance B (0 to 1, default 0; 0.75 on a solid torus, whose quads
bound the hex mesh: unbalanced quads miss thin parts) evens out the quads' sizes on the surface (as cmesh quad
--area-balance; with boundary, a disk or annulus is balanced by itself when its conformal quads miss the surface,
and --area-balance chooses instead).

Writes OUTDIR/<name>-oneform.vtp, <name>-foliation.vtp, <name>-foliation-leaves.vtp, <name>-quads.vtu and .vtp,
<name>-hex.vtu (solid tori), <name>-report.json (all figures of every step; steps.hex.made is false with a
reason when no hex mesh is made) and PNG pictures: <name>-foliation.png, <name>-quads.png, <name>-handles.png
(handle loops and the witness of the hex-existence check) and <name>-hex.png (the hex mesh clipped through its
centre, coloured by scaled Jacobian). Pictures need an X display: xvfb-run -a on headless machines, or
--no-pictures; --png-size sets their size (default 800x600). OUTDIR defaults to ./out. A progress line per step goes to stderr when it is a terminal; --quiet
silences it.)";

int RunPipeline(const cmesh::Arguments& args)
{
  const auto start = std::chrono::steady_clock::now();
  if (args.Positional.size() > 1)
  {
    throw cmesh::BadInput("expected at most one input surface (see cmesh pipeline --help)");
  }
  const std::filesystem::path outdir = args.Get("-o", "out");
  std::error_code ec;
  std::filesystem::create_directories(outdir, ec);
  if (!std::filesystem::is_directory(outdir))
  {
    throw cmesh::BadInput("cannot create output folder '" + outdir.string() + "'");
  }
  cmesh::PipelineOptions options;
  options.TargetEdgeLength = args.GetDouble("--size", 0.0);
  options.TargetQuadCount = args.GetInt("--target-quads", 2000);
  options.TargetGiven = args.Has("--size") || args.Has("--target-quads");
  options.AreaBalance = cmesh::AreaBalanceArgument(args);
  options.AreaBalanceGiven = args.Has("--area-balance");
  options.Pictures = !args.Has("--no-pictures");
  if (args.Has("--png-size"))
  {
#ifdef CM_HAVE_RENDERING
    const std::array<int, 2> size = cmesh::ParsePictureSize(args.Get("--png-size"));
    options.PictureWidth = size[0];
    options.PictureHeight = size[1];
#else
    throw cmesh::BadInput("--png-size: this cmesh was built without rendering");
#endif
  }
  options.Progress = !args.Has("--quiet") && isatty(STDERR_FILENO);

  cmesh::SurfaceInput input;
  std::string name;
  if (args.Positional.empty())
  {
    vtkNew<vtkGenusSurfaceSource> source;
    source->SetGenus(2);
    source->SetResolution(40);
    source->Update();
    input.Surface = source->GetOutput();
    name = "default-genus2";
  }
  else
  {
    input = cmesh::ReadSurface(args.Positional[0]);
    name = std::filesystem::path(args.Positional[0]).stem().string();
  }
  const std::string prefix = (outdir / name).string();

  // Surfaces with boundary and genus 0 (checked on a surface that is valid apart from being open; anything else
  // goes to the steps below, which report what is wrong).
  bool genusZero = false, open = false;
  if (!args.Positional.empty())
  {
    cm::ValidationOptions openAllowed;
    openAllowed.RequireClosed = false;
    const cm::ValidationReport validation = cm::ValidateSurface(input.Mesh, openAllowed);
    const bool valid = !validation.HasErrors() && validation.Topology;
    open = valid && !validation.Topology->BoundaryLoops().empty();
    genusZero = valid && !open && validation.Topology->Genus() == 0;
  }
  cmesh::Json report = open
    ? cmesh::RunOpenSurfacePipelineSteps(input.Surface, prefix, options.TargetQuadCount, options.Pictures,
        options.PictureWidth, options.PictureHeight, options.Progress, options.AreaBalance, options.AreaBalanceGiven)
    : genusZero ? cmesh::RunGenusZeroPipelineSteps(input.Surface, prefix, options.TargetQuadCount,
                    options.TargetGiven, options.AreaBalance, options.Pictures, options.PictureWidth,
                    options.PictureHeight, options.Progress)
                : cmesh::RunPipelineSteps(input.Surface, prefix, options);
  report["input"] = args.Positional.empty() ? std::string("(generated genus-2 surface)") : args.Positional[0];
  // The hex mesh is swept along singularity-free meridian quads (or built on the cube map's): the pipeline keeps
  // the zeros; `cmesh quad --singularities adaptive` gives the adaptive surface quads.
  report["singularities"] = open ? "none" : "zeros"; // boundary quads: no interior singular vertex
  report["timings_ms"]["read"] = input.ReadMs;
  report["timings_ms"]["total"] = cmesh::MillisecondsSince(start);
  std::ofstream(prefix + "-report.json") << report.dump(2) << "\n";
  cmesh::PrintJson(report);
  return cmesh::ExitOk;
}

const cmesh::CommandRegistrar registrar({ "pipeline", "the whole chain: forms, foliation, quads, hex verdict, hex mesh",
  Usage, { "-o", "--size", "--target-quads", "--area-balance", "--png-size" }, { "--quiet", "--no-pictures" }, RunPipeline });

} // namespace
