// `cmesh info IN [--json]`: counts, topology and every validation problem of a surface mesh file.
#include "CommandLine.h"

#include "MeshValidation.h"
#include "cmMeshConversion.h"
#include "cmMeshIO.h"

#include <vtkPolyData.h>

#include <iomanip>
#include <iostream>
#include <sstream>

namespace
{

const char* const InfoUsage =
  "usage: cmesh info IN [--json]\n"
  "\n"
  "Reads the surface IN (.vtp .vtu .vtk .stl .obj .ply .off .m; a .vtu/.vtk must hold 2D cells) and prints its\n"
  "counts (vertices, faces, edges, face types), its topology (components, boundary loops, Euler characteristic,\n"
  "genus per component and in total, when the surface is a manifold and orientable) and every problem the\n"
  "validation finds (non-manifold edges or vertices, orientation, degenerate faces, ...). Any face type is\n"
  "accepted and open or multi-component surfaces are not errors here: info reports, it does not judge.\n"
  "\n"
  "  --json   print exactly one JSON object on stdout instead of the text summary\n"
  "\n"
  "Exit codes: 0 the file was read (even when problems were found), 2 the file cannot be read.";

struct FaceTypes
{
  int Triangles = 0;
  int Quads = 0;
  int Other = 0;
};

FaceTypes CountFaceTypes(const cm::SurfaceMesh& mesh)
{
  FaceTypes types;
  for (int f = 0; f < mesh.NumberOfFaces(); ++f)
  {
    const int n = mesh.Faces.Degree(f);
    (n == 3 ? types.Triangles : n == 4 ? types.Quads : types.Other) += 1;
  }
  return types;
}

bool Has(const cm::ValidationReport& report, cm::ProblemKind kind)
{
  return report.Find(kind) != nullptr;
}

std::string JoinInts(const std::vector<int>& values)
{
  std::string out;
  for (int v : values)
  {
    out += (out.empty() ? "" : ", ") + std::to_string(v);
  }
  return out;
}

int RunInfo(const cmesh::Arguments& args)
{
  if (args.Positional.size() != 1)
  {
    throw cmesh::BadInput(std::string(args.Positional.empty() ? "missing the input file" : "expects one input file") +
      " (usage: cmesh info IN [--json])");
  }
  const std::string path = args.Positional[0];
  const bool json = args.Has("--json");

  const auto readStart = std::chrono::steady_clock::now();
  std::string error;
  vtkSmartPointer<vtkPolyData> surface = cm::ReadSurfaceFile(path, error);
  if (!surface)
  {
    throw cmesh::BadInput(error);
  }
  cm::SurfaceMesh mesh;
  if (!cm::FromPolyData(surface, mesh, error))
  {
    throw cmesh::BadInput("cannot use '" + path + "': " + error);
  }
  const double readMs = cmesh::MillisecondsSince(readStart);

  const auto analyseStart = std::chrono::steady_clock::now();
  cm::ValidationOptions options;
  options.Faces = cm::RequiredFaces::Any;
  options.RequireClosed = false;
  options.RequireSingleComponent = false;
  const cm::ValidationReport report = cm::ValidateSurface(mesh, options);
  const FaceTypes types = CountFaceTypes(mesh);
  const double analyseMs = cmesh::MillisecondsSince(analyseStart);

  // The validation stops before the connectivity when faces refer to bad ids or the mesh is empty.
  const bool analysed = !Has(report, cm::ProblemKind::Empty) &&
    !Has(report, cm::ProblemKind::VertexIdOutOfRange) && !Has(report, cm::ProblemKind::RepeatedVertexInFace);
  const bool manifold = analysed && !Has(report, cm::ProblemKind::NonManifoldEdge) &&
    !Has(report, cm::ProblemKind::NonManifoldVertex);
  const bool orientable = analysed && !Has(report, cm::ProblemKind::NonOrientable);
  const bool oriented = orientable && !Has(report, cm::ProblemKind::InconsistentOrientation);
  const bool genusKnown = manifold && orientable;
  const cm::SurfaceSummary& s = report.Summary;
  int errors = 0, warnings = 0;
  for (const cm::MeshProblem& p : report.Problems)
  {
    (p.IsError ? errors : warnings) += 1;
  }

  if (json)
  {
    const cmesh::Json null;
    cmesh::Json out;
    out["command"] = "info";
    out["input"] = path;
    out["vertices"] = mesh.NumberOfPoints();
    out["used_vertices"] = analysed ? cmesh::Json(s.Vertices) : null;
    out["faces"] = mesh.NumberOfFaces();
    out["edges"] = analysed ? cmesh::Json(s.Edges) : null;
    out["face_types"] = { { "triangles", types.Triangles }, { "quads", types.Quads }, { "other", types.Other } };
    out["components"] = analysed ? cmesh::Json(s.Components) : null;
    out["boundary_loops"] = analysed ? cmesh::Json(s.BoundaryLoops) : null;
    out["euler_characteristic"] = analysed ? cmesh::Json(s.EulerCharacteristic) : null;
    out["closed"] = analysed ? cmesh::Json(s.BoundaryLoops == 0) : null;
    out["manifold"] = manifold;
    out["orientable"] = orientable;
    out["consistently_oriented"] = oriented;
    out["genus"] = genusKnown ? cmesh::Json(s.Genus()) : null;
    out["component_genus"] = genusKnown ? cmesh::Json(s.ComponentGenus) : null;
    out["component_boundary_loops"] = analysed ? cmesh::Json(s.ComponentBoundaryLoops) : null;
    out["errors"] = errors;
    out["warnings"] = warnings;
    cmesh::Json problems = cmesh::Json::array();
    for (const cm::MeshProblem& p : report.Problems)
    {
      problems.push_back({ { "kind", cm::ProblemKindName(p.Kind) }, { "error", p.IsError }, { "count", p.Count },
        { "message", p.Message }, { "where", p.Where } });
    }
    out["problems"] = problems;
    out["time_ms"] = { { "read", readMs }, { "analyse", analyseMs } };
    cmesh::PrintJson(out);
    return cmesh::ExitOk;
  }

  std::ostringstream text;
  auto row = [&text](const char* label) -> std::ostringstream& {
    text << "  " << std::left << std::setw(22) << label;
    return text;
  };
  text << path << "\n";
  row("vertices") << mesh.NumberOfPoints();
  if (analysed && s.Vertices != mesh.NumberOfPoints())
  {
    text << " (" << s.Vertices << " used by faces)";
  }
  text << "\n";
  row("faces") << mesh.NumberOfFaces() << " (" << types.Triangles << " triangles, " << types.Quads << " quads, "
               << types.Other << " other)\n";
  if (analysed)
  {
    row("edges") << s.Edges << "\n";
    row("components") << s.Components << "\n";
    row("boundary loops") << s.BoundaryLoops << "\n";
    row("euler characteristic") << s.EulerCharacteristic << "\n";
    row("genus");
    if (genusKnown)
    {
      text << s.Genus();
      if (s.Components > 1)
      {
        text << " (per component: " << JoinInts(s.ComponentGenus) << ")";
      }
    }
    else
    {
      text << "n/a (" << (!manifold ? "not a manifold" : "not orientable") << ")";
    }
    text << "\n";
  }
  else
  {
    row("topology") << "not analysed (see the problems)\n";
  }
  row("problems");
  if (report.Problems.empty())
  {
    text << "none\n";
  }
  else
  {
    text << errors << (errors == 1 ? " error, " : " errors, ") << warnings
         << (warnings == 1 ? " warning\n" : " warnings\n");
    for (const cm::MeshProblem& p : report.Problems)
    {
      text << "    " << (p.IsError ? "error   " : "warning ") << cm::ProblemKindName(p.Kind) << ": " << p.Message
           << "\n";
    }
  }
  std::cout << text.str() << std::flush;
  return cmesh::ExitOk;
}

const cmesh::CommandRegistrar InfoRegistrar({ "info",
  "counts, topology (genus, boundary loops, components) and validation problems of a surface", InfoUsage, {},
  { "--json" }, RunInfo });

} // namespace
