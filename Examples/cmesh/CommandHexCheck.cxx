// cmesh hexcheck: does a boundary quad mesh admit a hex mesh of the solid it bounds? (vtkHexExistenceCheck,
// Erickson 2014)
#include "CommandLine.h"
#include "SurfaceInput.h"

#include "HexExistence.h"
#include "vtkHexExistenceCheck.h"

#include "cmMeshIO.h"
#ifdef CM_HAVE_RENDERING
#include "Pictures.h"
#endif

#include <vtkExecutive.h>
#include <vtkNew.h>
#include <vtkPolyData.h>

#include <iostream>

namespace
{

const char* const Usage = R"(usage: cmesh hexcheck QUADS [--method linking|homology|both] [--json] [-o OUT.vtp]
                       [--png F.png [--png-size WxH]]
                       [--no-self-intersection-check] [--no-tetgen-check] [--tetgen SWITCHES]

Decides whether the closed quad surface QUADS (one or more closed, oriented, embedded components bounding a
solid; normals pointing out of the solid, voids oriented towards their inside) is the boundary of a topological
hex mesh of the solid (Erickson 2014): iff each connected piece of the solid has an even number of quads and
every cycle of edges that bounds inside the solid has an even number of edges. The bounding cycles (a basis of
sum-of-genus loops) are found by linking numbers of pushed-off homology generators or by the Z2 homology of a
TetGen tetrahedralization; an odd one is reported as the witness.

  QUADS                         quad surface (.vtp .vtu .vtk .stl .obj .ply .off .m)
  --method M                    linking (default), homology, or both (they must agree)
  --json                        print one JSON object on stdout
  -o OUT.vtp                    write the surface with the verdict and per-vertex/per-quad arrays to OUT.vtp
                                and the handle loops (polylines) to OUT_handles.vtp
  --png F.png                   picture: the quad surface semi-transparent, the handle loops as blue tubes, the
                                witness (odd bounding cycle) as a red tube with its vertices as red spheres
                                (needs an X display: xvfb-run -a on headless machines)
  --png-size WxH                size of the picture in pixels (default 800x600)
  --no-self-intersection-check  skip the self-intersection test (linking method only)
  --no-tetgen-check             skip TetGen's own self-intersection detection before tetrahedralizing
                                (homology method; it is slow on large flat patches, but TetGen cannot recover
                                from input it finds self-intersecting)
  --tetgen SWITCHES             TetGen switches of the homology method (default pYQ; must keep the boundary)

JSON: admits_hex_mesh, reason, quads, even_quad_count, boundary_components, domain_components, genus (per
component), component_quads, bipartite, colorable, handle_loops (list of {edges, odd, vertices, walks}),
witness (vertex loop of the odd bounding cycle, or null), method, warnings, timings_ms. A cycle on several
boundary components has one closed walk on each: `walks` lists them, `vertices` joins them with -1.

Exit codes: 0 a verdict was reached (either way), 2 bad input (non-quad faces, open, non-manifold or
non-orientable surfaces, coincident vertices, self-intersections, an orientation that bounds no solid),
1 no valid result (the reason is printed) or internal error.)";

// The text after the filter's own prefix, without VTK's decoration and trailing newlines.
std::string FilterMessage(const std::string& text)
{
  const std::string prefix = "vtkHexExistenceCheck: ";
  const size_t at = text.rfind(prefix);
  std::string message = at == std::string::npos ? text : text.substr(at + prefix.size());
  while (!message.empty() && (message.back() == '\n' || message.back() == ' '))
  {
    message.pop_back();
  }
  return message;
}

cmesh::Json Vertices(const std::vector<std::vector<int>>& walks)
{
  cmesh::Json vertices = cmesh::Json::array();
  for (size_t i = 0; i < walks.size(); ++i)
  {
    if (i > 0)
    {
      vertices.push_back(-1);
    }
    for (int v : walks[i])
    {
      vertices.push_back(v);
    }
  }
  return vertices;
}

std::string Stem(const std::string& path)
{
  const size_t dot = path.rfind('.');
  const size_t slash = path.find_last_of("/\\");
  return dot == std::string::npos || (slash != std::string::npos && dot < slash) ? path : path.substr(0, dot);
}

int RunHexCheck(const cmesh::Arguments& args)
{
  const auto start = std::chrono::steady_clock::now();
  if (args.Positional.empty())
  {
    throw cmesh::BadInput("missing the input file (usage: cmesh hexcheck QUADS [--method linking|homology|both] "
                          "[--json] [-o OUT.vtp])");
  }
  if (args.Positional.size() > 1)
  {
    throw cmesh::BadInput("expects one input file, got " + std::to_string(args.Positional.size()));
  }
  const std::string path = args.Positional[0];
  std::array<int, 2> pictureSize{};
  const bool picture = cmesh::PictureRequested(args, pictureSize);
  const std::string method = args.Get("--method", "linking");
  vtkNew<vtkHexExistenceCheck> check;
  if (method == "linking")
  {
    check->SetMethodToLinking();
  }
  else if (method == "homology")
  {
    check->SetMethodToHomology();
  }
  else if (method == "both")
  {
    check->SetMethodToBoth();
  }
  else
  {
    throw cmesh::BadInput("--method must be linking, homology or both, got '" + method + "'");
  }
  check->SetDetectSelfIntersections(!args.Has("--no-self-intersection-check"));
  check->SetTetGenSelfIntersectionCheck(!args.Has("--no-tetgen-check"));
  if (args.Has("--tetgen"))
  {
    check->SetTetGenSwitches(args.Get("--tetgen").c_str());
  }

  cmesh::SurfaceInput input = cmesh::ReadSurface(path);
  cmesh::ErrorCapture errors(check);
  cmesh::ErrorCapture pipelineNoise(check->GetExecutive()); // "algorithm returned failure": not for users
  check->SetInputData(input.Surface);
  check->Update();
  const cm::HexCheckResult* result = check->GetResult();
  if (!result)
  {
    std::string message = FilterMessage(errors.Text());
    if (check->GetInputWasInvalid() == 1)
    {
      throw cmesh::BadInput("'" + path + "': " + message);
    }
    const std::string internal = "internal error: "; // cmesh prints that itself
    if (message.rfind(internal, 0) == 0)
    {
      message = message.substr(internal.size());
    }
    throw std::runtime_error("'" + path + "': " + message);
  }

  std::vector<std::string> written;
  if (args.Has("-o"))
  {
    const std::string out = args.Get("-o");
    const std::string handles = Stem(out) + "_handles.vtp";
    std::string error;
    if (!cm::WriteMeshFile(check->GetOutput(0), out, error) || !cm::WriteMeshFile(check->GetOutput(1), handles, error))
    {
      throw cmesh::BadInput(error);
    }
    written = { out, handles };
  }
  if (picture)
  {
#ifdef CM_HAVE_RENDERING
    cmesh::RenderHandlesPicture(
      check->GetOutput(0), check->GetOutput(1), args.Get("--png"), pictureSize[0], pictureSize[1]);
    written.push_back(args.Get("--png"));
#endif
  }

  const int witness = result->Witness;
  const double totalMs = cmesh::MillisecondsSince(start);
  if (args.Has("--json"))
  {
    cmesh::Json loops = cmesh::Json::array();
    for (const cm::HandleCycle& cycle : result->HandleCycles)
    {
      loops.push_back({ { "edges", cycle.Edges }, { "odd", cycle.Odd }, { "vertices", Vertices(cycle.Walks) },
        { "walks", cycle.Walks },
        { "coefficients", std::vector<int>(cycle.Coefficients.data(),
                            cycle.Coefficients.data() + cycle.Coefficients.size()) } });
    }
    cmesh::Json timings = { { "read", input.ReadMs } };
    for (const auto& [name, ms] : result->TimingsMs)
    {
      timings[name] = ms;
    }
    timings["command"] = totalMs;
    cmesh::Json json = {
      { "input", path },
      { "admits_hex_mesh", result->AdmitsHexMesh },
      { "reason", result->Reason },
      { "quads", result->Quads },
      { "even_quad_count", result->EvenQuadCount },
      { "boundary_components", result->BoundaryComponents },
      { "domain_components", result->Domain.DomainComponents },
      { "genus", result->ComponentGenus },
      { "component_quads", result->ComponentQuads },
      { "component_orientation", result->Domain.ComponentOrientation },
      { "component_domain", result->Domain.ComponentDomain },
      { "domain_quads", result->DomainQuads },
      { "bipartite", result->Bipartite },
      { "colorable", result->Colorable },
      { "handle_loops", loops },
      { "witness", witness >= 0 ? Vertices(result->HandleCycles[witness].Walks) : cmesh::Json(nullptr) },
      { "witness_index", witness >= 0 ? cmesh::Json(witness) : cmesh::Json(nullptr) },
      { "method", result->Method },
      { "tetrahedra", result->Tetrahedra },
      { "warnings", result->Warnings },
      { "outputs", written },
      { "timings_ms", timings },
    };
    if (result->LinkingMatrix.size() > 0)
    {
      cmesh::Json matrix = cmesh::Json::array();
      for (int i = 0; i < result->LinkingMatrix.rows(); ++i)
      {
        cmesh::Json row = cmesh::Json::array();
        for (int j = 0; j < result->LinkingMatrix.cols(); ++j)
        {
          row.push_back(result->LinkingMatrix(i, j));
        }
        matrix.push_back(row);
      }
      json["linking_matrix"] = matrix;
    }
    cmesh::PrintJson(json);
    return cmesh::ExitOk;
  }

  int genus = 0, odd = 0;
  for (int g : result->ComponentGenus)
  {
    genus += g;
  }
  for (const cm::HandleCycle& cycle : result->HandleCycles)
  {
    odd += cycle.Odd ? 1 : 0;
  }
  auto yesNo = [](bool b) { return b ? "yes" : "no"; };
  std::cout << path << ": " << result->Quads << " quads, " << result->BoundaryComponents
            << (result->BoundaryComponents == 1 ? " boundary component" : " boundary components") << " (genus";
  for (int g : result->ComponentGenus)
  {
    std::cout << " " << g;
  }
  std::cout << "), " << result->Domain.DomainComponents
            << (result->Domain.DomainComponents == 1 ? " solid" : " solids") << "\n";
  std::cout << "admits hex mesh   " << yesNo(result->AdmitsHexMesh) << "\n";
  std::cout << "reason            " << result->Reason << "\n";
  std::cout << "even quad count   " << yesNo(result->EvenQuadCount) << "\n";
  std::cout << "bipartite         " << yesNo(result->Bipartite) << "\n";
  std::cout << "colorable         " << yesNo(result->Colorable) << "\n";
  std::cout << "handle loops      " << result->HandleCycles.size() << " of total genus " << genus << " (" << odd
            << " odd)\n";
  if (witness >= 0)
  {
    std::cout << "witness           " << result->HandleCycles[witness].Edges << " edges:";
    for (const auto& v : Vertices(result->HandleCycles[witness].Walks))
    {
      std::cout << " " << v.get<int>();
    }
    std::cout << "\n";
  }
  std::cout << "method            " << result->Method << "\n";
  for (const std::string& warning : result->Warnings)
  {
    std::cout << "warning           " << warning << "\n";
  }
  if (!written.empty())
  {
    std::cout << "wrote";
    for (size_t i = 0; i < written.size(); ++i)
    {
      std::cout << (i == 0 ? " " : i + 1 == written.size() ? " and " : ", ") << written[i];
    }
    std::cout << "\n";
  }
  std::cout << "time              " << totalMs << " ms\n";
  return cmesh::ExitOk;
}

const cmesh::CommandRegistrar registrar({ "hexcheck", "does a boundary quad mesh admit a hex mesh (Erickson 2014)",
  Usage, { "-o", "--method", "--tetgen", "--png", "--png-size" },
  { "--json", "--no-self-intersection-check", "--no-tetgen-check" }, RunHexCheck });

} // namespace
