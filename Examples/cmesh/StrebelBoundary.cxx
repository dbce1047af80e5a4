// cmesh strebel on a surface with boundary: the quadratic differential q = dz² of the conformal map that
// vtkQuadFromBoundaryMap computes, z the coordinate of the flat domain. On a disk mapped onto the rectangle
// [0, M] × [0, 1] the horizontal leaves v = const run from side to side and close up on the double (a flat
// pillowcase): one cylinder of height 1 and circumference 2M, with simple poles of q at the 4 corners. On an annulus
// mapped onto the flat cylinder, the leaves are the loops u = const parallel to the boundary: one cylinder whose
// height over its circumference is the conformal modulus, no zero, no pole. Both are Strebel differentials with the
// boundary as leaves (or, on the disk, as leaves and orthogonal trajectories): seed 000's boundary alignment.
#include "OpenSurface.h"

#include "BoundaryQuads.h"
#include "MeshValidation.h"
#include "vtkQuadFromBoundaryMap.h"

#include "cmMeshIO.h"

#include <vtkCellData.h>
#include <vtkDoubleArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>

#include <Eigen/Dense>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <iostream>
#include <map>
#include <utility>

namespace cmesh
{
namespace
{

/// Per-triangle gradients of the along-leaf coordinate x and the leaf coordinate y (world units): Re ω and Im ω of
/// ω = dx + i dy, q = ω². `periodicX`: x is defined mod 1 (the annulus), differences are taken to the nearest.
void AddOmega(vtkPolyData* surface, const cm::SurfaceMesh& mesh, const std::vector<double>& x,
  const std::vector<double>& y, bool periodicX)
{
  vtkNew<vtkDoubleArray> real, imag;
  real->SetName("OmegaReal");
  imag->SetName("OmegaImag");
  real->SetNumberOfComponents(3);
  imag->SetNumberOfComponents(3);
  for (int f = 0; f < mesh.NumberOfFaces(); ++f)
  {
    const int* v = mesh.Faces.Begin(f);
    const Eigen::Vector3d e1 = mesh.Points[v[1]] - mesh.Points[v[0]], e2 = mesh.Points[v[2]] - mesh.Points[v[0]];
    // ∇f = a e1 + b e2 with (∇f · e1, ∇f · e2) = (f1 − f0, f2 − f0).
    Eigen::Matrix2d gram;
    gram << e1.dot(e1), e1.dot(e2), e1.dot(e2), e2.dot(e2);
    auto gradient = [&](const std::vector<double>& g, bool periodic) {
      auto delta = [&](int k) {
        const double d = g[v[k]] - g[v[0]];
        return periodic ? d - std::round(d) : d;
      };
      const Eigen::Vector2d ab = gram.ldlt().solve(Eigen::Vector2d(delta(1), delta(2)));
      return Eigen::Vector3d(ab[0] * e1 + ab[1] * e2);
    };
    const Eigen::Vector3d gx = gradient(x, periodicX), gy = gradient(y, false);
    real->InsertNextTuple(gx.data());
    imag->InsertNextTuple(gy.data());
  }
  surface->GetCellData()->AddArray(real);
  surface->GetCellData()->AddArray(imag);
}

vtkNew<vtkDoubleArray> PointArray(const char* name, int components)
{
  vtkNew<vtkDoubleArray> array;
  array->SetName(name);
  array->SetNumberOfComponents(components);
  return array;
}

} // namespace

Json BoundaryStrebelFigures(const cm::BoundaryQuadMesh& map)
{
  const bool disk = map.Domain == cm::BoundaryDomain::Disk;
  const double modulus = map.Modulus;
  // Singular points of q on the double: a simple pole at each corner (angle π/2 = one quad, edge valence 2). The
  // boundary formula in the quads' form: Σ_int (4 − valence) + Σ_corners (3 − edge valence) = 4χ.
  Json poles = Json::array(), corners = Json::array();
  for (int c : map.Corners)
  {
    poles.push_back({ { "vertex", c }, { "order", -1 } });
    corners.push_back({ { "vertex", c }, { "valence", 2 } });
  }
  const int chi = disk ? 1 : 0;
  const long long sum = static_cast<long long>(map.Corners.size()); // no interior zero; 3 − 2 per corner
  Json json;
  json["mode"] = "boundary";
  json["domain"] = disk ? "disk" : "annulus";
  json["quadratic_differential"] = disk ? "dz^2 of the conformal rectangle [0, M] x [0, 1]"
                                        : "dz^2 of the flat cylinder of circumference 1 and height M";
  json["conformal_modulus"] = modulus;
  json["boundary_loops"] = map.BoundaryLoops;
  json["boundary_leaves"] = disk ? "the sides v = 0 and v = 1 are leaves, the sides u = 0 and u = M orthogonal "
                                   "trajectories"
                                 : "both loops are leaves";
  json["zeros"] = Json::array();
  json["poles"] = poles;
  json["corners"] = corners;
  json["boundary_formula"] = { { "sum", sum }, { "euler_characteristic", chi }, { "holds", sum == 4 * chi } };
  json["double_genus"] = disk ? 0 : 1;
  json["cylinder_count"] = 1;
  json["cylinders"] = Json::array({ disk
      ? Json{ { "height", 1.0 }, { "leaf_length", modulus }, { "circumference_on_double", 2.0 * modulus } }
      : Json{ { "height", modulus }, { "circumference", 1.0 } } });
  json["map_flipped_triangles"] = map.MapFlippedTriangles;
  return json;
}

bool HasBoundaryEdges(const cm::SurfaceMesh& mesh)
{
  std::map<std::pair<int, int>, int> uses;
  for (int f = 0; f < mesh.NumberOfFaces(); ++f)
  {
    const int n = mesh.Faces.Degree(f);
    const int* v = mesh.Faces.Begin(f);
    for (int k = 0; k < n; ++k)
    {
      ++uses[std::minmax(v[k], v[(k + 1) % n])];
    }
  }
  for (const auto& [edge, count] : uses)
  {
    if (count == 1)
    {
      return true;
    }
  }
  return false;
}

int RunBoundaryStrebel(const Arguments& args, SurfaceInput& input, double readMs)
{
  const auto start = std::chrono::steady_clock::now();
  const std::string& name = args.Positional[0];
  for (const char* option :
    { "--class", "--scale", "--leaves", "--critical-out", "--picture-out", "--critical-level-tolerance", "--hodge-star" })
  {
    if (args.Has(option))
    {
      throw BadInput(std::string(option) + " applies to closed surfaces; '" + name +
        "' has boundary: its Strebel differential is dz^2 of its conformal rectangle or cylinder");
    }
  }
  cm::ValidationOptions validation;
  validation.RequireClosed = false;
  const auto clock = std::chrono::steady_clock::now();
  input.Report = cm::ValidateSurface(input.Mesh, validation);
  input.ValidationMs = MillisecondsSince(clock);
  if (input.Report.HasErrors())
  {
    throw BadInput("'" + name + "' is not a valid input: " + input.Report.ErrorMessage());
  }
  const std::string supported = " (the boundary Strebel differential is computed for disks mapped onto a rectangle "
                                "and for annuli; other surfaces with boundary need the cylinders of a rectilinear "
                                "polygon's flat metric or of a symmetric form on the double, which are not computed "
                                "here). cmesh quad meshes every surface with boundary; cmesh oneform gives the "
                                "symmetric forms of the double";
  if (input.Report.Summary.Genus() > 0 || input.Report.Summary.BoundaryLoops > 2)
  {
    throw Failure("'" + name + "': genus " + std::to_string(input.Report.Summary.Genus()) + " with " +
      std::to_string(input.Report.Summary.BoundaryLoops) + " boundary loops" + supported);
  }
  vtkNew<vtkQuadFromBoundaryMap> filter;
  ErrorCapture errors(filter);
  filter->SetInputData(input.Surface);
  filter->SetTargetQuadCount(16); // the map is what is used; its lattice only has to exist
  filter->SetComputeHausdorff(false);
  filter->Update();
  const cm::BoundaryQuadMesh* map = filter->GetResult();
  if (!map)
  {
    ThrowFilterFailure(name, errors, filter->GetInvalidInput());
  }
  const bool disk = map->Domain == cm::BoundaryDomain::Disk, annulus = map->Domain == cm::BoundaryDomain::Annulus;
  if (!(disk || annulus) || map->PolygonMap)
  {
    throw Failure("'" + name + "': its sharp turns make it a rectilinear polygon, whose flat metric's horizontal " +
      "leaves are cut into several cylinders at the reflex corners" + supported);
  }
  // z = x + i y: the disk's rectangle [0, M] × [0, 1] (leaves y = v); the annulus's cylinder of circumference 1 and
  // height M (leaves y = M u, x = v mod 1).
  const int nv = input.Mesh.NumberOfPoints();
  if (static_cast<int>(map->Map.size()) != nv)
  {
    throw Failure("'" + name + "': the map has " + std::to_string(map->Map.size()) + " points, the surface " +
      std::to_string(nv) + " (unused points?)");
  }
  const double modulus = map->Modulus;
  std::vector<double> x(nv), y(nv);
  vtkNew<vtkPolyData> output;
  output->ShallowCopy(input.Surface);
  auto coordinates = PointArray("MapCoordinates", 2);
  auto leaf = PointArray("LeafCoordinate", 1);
  for (int v = 0; v < nv; ++v)
  {
    const Eigen::Vector2d& m = map->Map[v];
    x[v] = disk ? modulus * m.x() : m.y();
    y[v] = disk ? m.y() : modulus * m.x();
    coordinates->InsertNextTuple2(x[v], y[v]);
    leaf->InsertNextTuple1(disk ? m.y() : m.x());
  }
  output->GetPointData()->AddArray(coordinates);
  output->GetPointData()->AddArray(leaf);
  AddOmega(output, input.Mesh, x, y, annulus);
  if (args.Has("-o"))
  {
    std::string error;
    if (!cm::WriteMeshFile(output, args.Get("-o"), error))
    {
      throw BadInput(error);
    }
  }
  const Json figures = BoundaryStrebelFigures(*map);
  const double totalMs = readMs + MillisecondsSince(start);
  if (args.Has("--json"))
  {
    Json json = input.SummaryJson();
    json["command"] = "strebel";
    for (const auto& [key, value] : figures.items())
    {
      json[key] = value;
    }
    json["timings_ms"] = { { "read", input.ReadMs }, { "map", FieldNumber(filter->GetOutput(), "QuadsMs") },
      { "total", totalMs } };
    PrintJson(json);
  }
  else
  {
    std::cout << name << ": " << nv << " vertices, " << input.Mesh.NumberOfFaces() << " faces, "
              << (disk ? "a disk" : "an annulus") << ", conformal modulus " << modulus << "\n";
    if (disk)
    {
      std::cout << "q = dz^2 of the rectangle [0, " << modulus << "] x [0, 1]: 1 cylinder of height 1 (leaves of "
                << "length " << modulus << " from side to side, closed on the double), simple poles at the corners";
      for (int c : map->Corners)
      {
        std::cout << " " << c;
      }
      std::cout << "\n";
    }
    else
    {
      std::cout << "q = dz^2 of the flat cylinder: 1 cylinder of circumference 1 and height " << modulus
                << " (leaves parallel to both loops), no zero, no pole\n";
    }
    std::cout << "time " << totalMs << " ms\n";
  }
  return ExitOk;
}

} // namespace cmesh
