// cmesh convert: reads any supported mesh file and writes it in the format of the output's extension.
#include "CommandLine.h"

#include "cmMeshIO.h"

#include <vtkDataObject.h>
#include <vtkDataSet.h>

#include <iostream>

namespace
{

const char* const Usage = R"(usage: cmesh convert IN OUT [--json]

Converts a mesh between formats, chosen by extension.
  IN   .vtp .vtu .vtk .stl .obj .ply .off .m
  OUT  .vtp .vtu .vtk .msh (Gmsh 4.1 ASCII: vertices, lines, triangles, quads, tetrahedra, hexahedra)
       .exo .e (Exodus II, through VTK's writer, when the VTK build has it))";

int RunConvert(const cmesh::Arguments& args)
{
  if (args.Positional.size() != 2)
  {
    throw cmesh::BadInput("expected IN and OUT (see cmesh convert --help)");
  }
  std::string error;
  vtkSmartPointer<vtkDataObject> data = cm::ReadMeshFile(args.Positional[0], error);
  if (!data)
  {
    throw cmesh::BadInput(error);
  }
  if (!cm::WriteMeshFile(data, args.Positional[1], error))
  {
    throw cmesh::BadInput(error);
  }
  vtkDataSet* mesh = vtkDataSet::SafeDownCast(data);
  const long long points = mesh ? mesh->GetNumberOfPoints() : 0, cells = mesh ? mesh->GetNumberOfCells() : 0;
  if (args.Has("--json"))
  {
    cmesh::PrintJson({ { "input", args.Positional[0] }, { "output", args.Positional[1] }, { "points", points },
      { "cells", cells } });
  }
  else
  {
    std::cout << args.Positional[1] << ": " << points << " points, " << cells << " cells\n";
  }
  return cmesh::ExitOk;
}

const cmesh::CommandRegistrar registrar(
  { "convert", "convert a mesh file to another format", Usage, {}, { "--json" }, RunConvert });

} // namespace
