// cmesh generate: writes a smooth closed surface of genus g made by the project itself (vtkGenusSurfaceSource).
#include "CommandLine.h"

#include "cmMeshIO.h"
#include "vtkGenusSurfaceSource.h"

#include <vtkNew.h>
#include <vtkPolyData.h>

#include <iostream>

namespace
{

const char* const Usage = R"(usage: cmesh generate -o OUT [--genus G] [--resolution N] [--thickness T] [--json]

Writes a closed, outward oriented triangle surface of genus G (1..8, default 2): the boundary of a tube around a
planar chain of G loops, contoured from an implicit function with N grid samples per unit length (default 60;
about 7400 N^2 / 900 vertices per loop). OUT may be .vtp .vtu .vtk.)";

int RunGenerate(const cmesh::Arguments& args)
{
  if (!args.Has("-o") || !args.Positional.empty())
  {
    throw cmesh::BadInput("expected -o OUT and no positional arguments (see cmesh generate --help)");
  }
  const int genus = args.GetInt("--genus", 2);
  const int resolution = args.GetInt("--resolution", 60);
  if (genus < 1 || genus > 8)
  {
    throw cmesh::BadInput("--genus must be between 1 and 8");
  }
  if (resolution < 8 || resolution > 2000)
  {
    throw cmesh::BadInput("--resolution must be between 8 and 2000");
  }
  vtkNew<vtkGenusSurfaceSource> source;
  source->SetGenus(genus);
  source->SetResolution(resolution);
  source->SetThickness(args.GetDouble("--thickness", source->GetThickness()));
  source->Update();
  std::string error;
  if (!cm::WriteMeshFile(source->GetOutput(), args.Get("-o"), error))
  {
    throw cmesh::BadInput(error);
  }
  if (args.Has("--json"))
  {
    cmesh::PrintJson({ { "output", args.Get("-o") }, { "genus", genus },
      { "vertices", source->GetOutput()->GetNumberOfPoints() }, { "faces", source->GetOutput()->GetNumberOfPolys() } });
  }
  else
  {
    std::cout << args.Get("-o") << ": genus " << genus << ", " << source->GetOutput()->GetNumberOfPoints()
              << " vertices, " << source->GetOutput()->GetNumberOfPolys() << " triangles\n";
  }
  return cmesh::ExitOk;
}

const cmesh::CommandRegistrar registrar({ "generate", "write a generated closed surface of genus g", Usage,
  { "-o", "--genus", "--resolution", "--thickness" }, { "--json" }, RunGenerate });

} // namespace
