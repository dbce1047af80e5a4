// cmesh strebel on a surface with boundary: the quadratic differential q = dz² of the conformal map that
// vtkQuadFromBoundaryMap computes, z the coordinate of the flat domain. On a disk mapped onto the rectangle
// [0, M] × [0, 1] the horizontal leaves v = const run from side to side and close up on the double (a flat
// pillowcase): one cylinder of height 1 and circumference 2M, with simple poles of q at the 4 corners. On an annulus
// mapped onto the flat cylinder, the leaves are the loops u = const parallel to the boundary: one cylinder whose
// height over its circumference is the conformal modulus, no zero, no pole. Both are Strebel differentials with the
// boundary as leaves (or, on the disk, as leaves and orthogonal trajectories): seed 000's boundary alignment. On a
// rectilinear domain (an L, a plate with rectangular holes) the horizontal leaves of the flat metric are cut into
// cylinders at the corners' levels: convex corners are simple poles of q on the double, reflex ones simple zeros.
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
#include <functional>
#include <numeric>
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

Json PolygonStrebelFigures(const cm::BoundaryQuadMesh& map, const cm::MeshTopology& topology)
{
  // The flat coordinates, scaled so that the bounding box is 1 high (as the rectangle [0, M] × [0, 1]).
  Eigen::AlignedBox2d box;
  for (const auto& loop : topology.BoundaryLoops())
  {
    for (int v : loop)
    {
      box.extend(map.Map[v]);
    }
  }
  const double height = box.sizes().y(), tolerance = 1e-6;
  auto at = [&](int v) { return Eigen::Vector2d((map.Map[v] - box.min()) / height); };
  // Critical levels: the corners' (a convex corner is a simple pole of q on the double, a reflex one a simple zero).
  std::vector<double> levels;
  Json poles = Json::array(), zeros = Json::array(), corners = Json::array();
  long long sum = 0;
  for (size_t c = 0; c < map.Corners.size(); ++c)
  {
    const bool convex = map.CornerQuads[c] == 1;
    (convex ? poles : zeros).push_back({ { "vertex", map.Corners[c] }, { "order", convex ? -1 : 1 } });
    corners.push_back({ { "vertex", map.Corners[c] }, { "valence", map.CornerQuads[c] + 1 } });
    sum += 2 - map.CornerQuads[c]; // 3 − edge valence
    levels.push_back(at(map.Corners[c]).y());
  }
  std::sort(levels.begin(), levels.end());
  levels.erase(std::unique(levels.begin(), levels.end(), [&](double a, double b) { return b - a < tolerance; }),
    levels.end());
  // Between two consecutive levels every horizontal leaf crosses the domain in the same intervals (even–odd rule
  // on the boundary edges): each is a band of a cylinder. Bands with the same interval on either side of a level
  // are one cylinder unless a corner lies on that level within it (the leaf there is critical).
  struct Band
  {
    int Level;
    double Left, Right;
  };
  std::vector<Band> bands;
  for (size_t k = 0; k + 1 < levels.size(); ++k)
  {
    const double y = 0.5 * (levels[k] + levels[k + 1]);
    std::vector<double> crossings;
    for (const auto& loop : topology.BoundaryLoops())
    {
      for (size_t i = 0; i < loop.size(); ++i)
      {
        const Eigen::Vector2d a = at(loop[i]), b = at(loop[(i + 1) % loop.size()]);
        if ((a.y() < y) != (b.y() < y))
        {
          crossings.push_back(a.x() + (y - a.y()) / (b.y() - a.y()) * (b.x() - a.x()));
        }
      }
    }
    std::sort(crossings.begin(), crossings.end());
    for (size_t i = 0; i + 1 < crossings.size(); i += 2)
    {
      bands.push_back({ static_cast<int>(k), crossings[i], crossings[i + 1] });
    }
  }
  std::vector<int> parent(bands.size());
  std::iota(parent.begin(), parent.end(), 0);
  std::function<int(int)> find = [&](int i) { return parent[i] == i ? i : parent[i] = find(parent[i]); };
  for (size_t i = 0; i < bands.size(); ++i)
  {
    for (size_t j = 0; j < bands.size(); ++j)
    {
      if (bands[j].Level != bands[i].Level + 1 || std::abs(bands[i].Left - bands[j].Left) > tolerance ||
        std::abs(bands[i].Right - bands[j].Right) > tolerance)
      {
        continue;
      }
      const double level = levels[bands[j].Level];
      bool critical = false;
      for (int c : map.Corners)
      {
        const Eigen::Vector2d p = at(c);
        critical = critical || (std::abs(p.y() - level) < tolerance && p.x() > bands[i].Left - tolerance &&
                                 p.x() < bands[i].Right + tolerance);
      }
      if (!critical)
      {
        parent[find(static_cast<int>(j))] = find(static_cast<int>(i));
      }
    }
  }
  std::map<int, std::pair<double, double>> cylinders; // root: (height, leaf length)
  for (size_t i = 0; i < bands.size(); ++i)
  {
    auto& c = cylinders[find(static_cast<int>(i))];
    c.first += levels[bands[i].Level + 1] - levels[bands[i].Level];
    c.second = bands[i].Right - bands[i].Left;
  }
  Json list = Json::array();
  double area = 0.0;
  for (const auto& [root, c] : cylinders)
  {
    list.push_back({ { "height", c.first }, { "leaf_length", c.second }, { "circumference_on_double", 2 * c.second } });
    area += c.first * c.second;
  }
  const int loops = static_cast<int>(topology.BoundaryLoops().size()), chi = 2 - loops;
  Json json;
  json["mode"] = "boundary";
  json["domain"] = loops == 1 ? "disk" : "planar";
  json["quadratic_differential"] = "dz^2 of the rectilinear polygon's flat metric (bounding box 1 high)";
  json["conformal_modulus"] = box.sizes().x() / height;
  json["boundary_loops"] = loops;
  json["boundary_leaves"] = "the horizontal sides are leaves, the vertical ones orthogonal trajectories";
  json["zeros"] = zeros;
  json["poles"] = poles;
  json["corners"] = corners;
  json["boundary_formula"] = { { "sum", sum }, { "euler_characteristic", chi }, { "holds", sum == 4 * chi } };
  json["double_genus"] = loops - 1;
  json["cylinder_count"] = list.size();
  json["cylinders"] = list;
  json["total_area"] = area; // Σ height × leaf length: the polygon's flat area (the bands tile it)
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
  const std::string supported = " (the boundary Strebel differential is computed for disks, annuli and rectilinear "
                                "polygons, from their flat maps; other surfaces with boundary need the cylinders of a "
                                "symmetric form on the double, whose leaves need not close, and these are not "
                                "computed). cmesh quad meshes every surface with boundary; cmesh oneform gives the "
                                "symmetric forms of the double";
  if (input.Report.Summary.Genus() > 0)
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
  const bool polygon = map && map->PolygonMap;
  const bool disk = map && !polygon && map->Domain == cm::BoundaryDomain::Disk;
  const bool annulus = map && !polygon && map->Domain == cm::BoundaryDomain::Annulus;
  if (!map && filter->GetInvalidInput())
  {
    ThrowFilterFailure(name, errors, true);
  }
  if (!(polygon || disk || annulus))
  {
    throw Failure("'" + name + "': genus 0 with " + std::to_string(input.Report.Summary.BoundaryLoops) +
      " boundary loops whose turns make no rectilinear polygon" + supported);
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
    x[v] = polygon ? m.x() : disk ? modulus * m.x() : m.y();
    y[v] = polygon ? m.y() : disk ? m.y() : modulus * m.x();
    coordinates->InsertNextTuple2(x[v], y[v]);
    leaf->InsertNextTuple1(polygon || disk ? m.y() : m.x());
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
  const Json figures = polygon ? PolygonStrebelFigures(*map, *input.Report.Topology) : BoundaryStrebelFigures(*map);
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
              << (polygon ? "a rectilinear domain" : disk ? "a disk" : "an annulus") << ", conformal modulus "
              << (polygon ? figures["conformal_modulus"].get<double>() : modulus) << "\n";
    if (polygon)
    {
      std::cout << "q = dz^2 of the rectilinear polygon: " << figures["cylinder_count"].get<int>()
                << " cylinders (their bands cut at the corners' levels), " << figures["poles"].size()
                << " simple poles at the convex corners, " << figures["zeros"].size()
                << " simple zeros at the reflex ones\n";
    }
    else if (disk)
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
