// cmesh analyze: valences, curvature, Gauss–Bonnet, colorability, the IMR 2017 boundary formula and the
// Abel–Jacobi residual of a quad mesh (vtkQuadMeshAnalysis, DESIGN.md §4.9).
#include "CommandLine.h"
#include "SurfaceInput.h"

#include "QuadMeshAnalysis.h"
#include "vtkQuadMeshAnalysis.h"

#include "cmMeshConversion.h"
#include "cmMeshIO.h"

#include <vtkExecutive.h>
#include <vtkNew.h>
#include <vtkPolyData.h>

#include <cmath>
#include <iostream>

namespace
{

const char* const Usage = R"(usage: cmesh analyze QUADS [--json] [-o OUT.vtp] [--form K] [--no-refine] [--refine N]

Analyses a quad mesh, closed or with boundary: valence histogram, discrete curvature and the Gauss-Bonnet
residual (sum over interior vertices of 4 - k plus over boundary vertices of 2 - q, minus 4 chi; k edges, q quads
at the vertex), colorability (all interior valences even) and bipartiteness; for each component with boundary
the IMR 2017 formula sum k_i = -4 chi + sum_j (2 - n_cj) (corner types n_c = round(angle / 90 degrees)); for
closed meshes of genus >= 1 the Abel-Jacobi residual |mu(D_Q - 4(phi))| in the Jacobian of the quad-mesh metric
(every quad a unit square), relative to the shortest lattice vector.

  QUADS        quad mesh (.vtp .vtu .vtk .stl .obj .ply .off .m)
  --json       print one JSON object with every figure on stdout
  -o OUT.vtp   write the mesh with point data Valence, Curvature, Singular, CornerType and the field data
  --form K     holomorphic form phi: candidate K (0..g-1 are zeta_1..zeta_g, then zeta_i +- zeta_j,
               zeta_i +- i zeta_j); default: the candidate whose zeros are best located
  --no-refine  place the zeros of phi at their vertices (no sub-vertex location)
  --refine N   split every quad 2x2, N times, before the analysis (same quad-mesh surface, finer)

Exit codes: 0 success, 2 bad input, 1 no valid result (the reason is printed) or internal error.)";

std::string FilterMessage(const std::string& text)
{
  const std::string prefix = "vtkQuadMeshAnalysis: ";
  const size_t at = text.rfind(prefix);
  std::string message = at == std::string::npos ? text : text.substr(at + prefix.size());
  while (!message.empty() && (message.back() == '\n' || message.back() == ' '))
  {
    message.pop_back();
  }
  return message;
}

cmesh::Json Number(double value)
{
  return std::isfinite(value) ? cmesh::Json(value) : cmesh::Json(nullptr);
}

int RunAnalyze(const cmesh::Arguments& args)
{
  const auto start = std::chrono::steady_clock::now();
  if (args.Positional.empty())
  {
    throw cmesh::BadInput("missing the input file (usage: cmesh analyze QUADS [--json])");
  }
  if (args.Positional.size() != 1)
  {
    throw cmesh::BadInput("expects one input file, got " + std::to_string(args.Positional.size()));
  }
  const std::string path = args.Positional[0];
  const int form = args.GetInt("--form", -1);
  if (args.Has("--form") && form < 0)
  {
    throw cmesh::BadInput("--form must be >= 0");
  }
  cmesh::SurfaceInput input = cmesh::ReadSurface(path);
  const int refinements = args.GetInt("--refine", 0);
  if (refinements < 0 || refinements > 4)
  {
    throw cmesh::BadInput("--refine must be 0..4");
  }
  if (refinements > 0)
  {
    cm::SurfaceMesh quads;
    std::string error;
    if (!cm::FromPolyData(input.Surface, quads, error))
    {
      throw cmesh::BadInput("'" + path + "': " + error);
    }
    for (int i = 0; i < refinements; ++i)
    {
      quads = cm::RefineQuads(quads);
    }
    input.Surface = cm::ToPolyData(quads);
  }
  vtkNew<vtkQuadMeshAnalysis> analysis;
  cmesh::ErrorCapture errors(analysis);
  cmesh::ErrorCapture pipelineNoise(analysis->GetExecutive());
  analysis->SetInputData(input.Surface);
  analysis->SetForm(form);
  analysis->SetRefineZeros(!args.Has("--no-refine"));
  analysis->Update();
  const cm::QuadMeshAnalysisResult* result = analysis->GetResult();
  if (!result)
  {
    std::string message = FilterMessage(errors.Text());
    if (analysis->GetInputWasInvalid() == 1)
    {
      throw cmesh::BadInput("'" + path + "': " + message);
    }
    throw std::runtime_error("'" + path + "': " + message);
  }
  const cm::AbelJacobiResult& aj = result->AbelJacobi;
  if (args.Has("--form") && !aj.Computed && aj.Reason.rfind("form ", 0) == 0)
  {
    throw cmesh::BadInput("--form: " + aj.Reason);
  }
  if (args.Has("-o"))
  {
    std::string error;
    if (!cm::WriteMeshFile(analysis->GetOutput(), args.Get("-o"), error))
    {
      throw cmesh::BadInput(error);
    }
  }

  cmesh::Json histogram = cmesh::Json::object();
  for (const auto& [valence, count] : result->ValenceHistogram)
  {
    histogram[std::to_string(valence)] = count;
  }
  cmesh::Json regions = cmesh::Json::array();
  for (const cm::BoundaryRegionResult& r : result->BoundaryRegions)
  {
    regions.push_back({ { "component", r.Component }, { "euler_characteristic", r.EulerCharacteristic },
      { "boundary_loops", r.BoundaryLoops }, { "predicted", r.Predicted }, { "found", r.Found },
      { "boundary_index_sum", r.BoundaryIndexSum }, { "corners", r.Corners },
      { "mismatched_corners", r.MismatchedCorners }, { "holds", r.Holds() } });
  }
  const double totalMs = cmesh::MillisecondsSince(start);
  if (args.Has("--json"))
  {
    cmesh::Json json = input.SummaryJson();
    json["command"] = "analyze";
    json["file"] = path;
    json["vertices"] = result->Vertices;
    json["faces"] = result->Faces;
    json["edges"] = result->Edges;
    json["components"] = result->Components;
    json["boundary_loops"] = result->BoundaryLoops;
    json["genus"] = result->Genus;
    json["euler_characteristic"] = result->EulerCharacteristic;
    json["valence_histogram"] = histogram;
    json["gauss_bonnet_residual"] = result->GaussBonnetResidual;
    json["colorable"] = result->Colorable;
    json["bipartite"] = result->Bipartite;
    json["boundary_formula"] = regions;
    if (aj.Computed)
    {
      cmesh::Json zeros = cmesh::Json::array();
      for (const cm::ZeroLocation& z : aj.Zeros)
      {
        zeros.push_back({ { "vertex", z.Vertex }, { "order", z.Order }, { "refined", z.Refined },
          { "offset", { z.Offset.real(), z.Offset.imag() } },
          { "distance_to_singular", z.GraphDistanceToSingular }, { "cluster", z.Cluster },
          { "conditioning", Number(z.Conditioning) } });
      }
      cmesh::Json candidates = cmesh::Json::object();
      for (size_t i = 0; i < aj.CandidateNames.size(); ++i)
      {
        candidates[aj.CandidateNames[i]] = Number(aj.CandidateResiduals[i]);
      }
      json["abel_jacobi_residual"] = aj.Residual;
      json["abel_jacobi"] = { { "residual", aj.Residual }, { "vertex_residual", aj.VertexResidual },
        { "distance", aj.Distance }, { "shortest_lattice_vector", aj.ShortestLatticeVector },
        { "form", aj.FormName }, { "zeros", zeros }, { "candidates", candidates },
        { "translation_surface", aj.TranslationSurface }, { "subdivision", aj.Subdivision },
        { "grading_radius", aj.GradingRadius }, { "solver_vertices", aj.SolverVertices },
        { "solver_triangles", aj.SolverTriangles } };
    }
    else
    {
      json["abel_jacobi_residual"] = nullptr;
      json["abel_jacobi_status"] = aj.Reason;
    }
    json["time_ms"] = totalMs;
    cmesh::PrintJson(json);
  }
  else
  {
    std::cout << path << ": " << result->Vertices << " vertices, " << result->Faces << " quads, euler characteristic "
              << result->EulerCharacteristic << ", genus " << result->Genus << "\n";
    std::cout << "valences";
    for (const auto& [valence, count] : result->ValenceHistogram)
    {
      std::cout << " " << valence << ":" << count;
    }
    std::cout << "\n";
    std::cout << "gauss-bonnet residual " << result->GaussBonnetResidual << "\n";
    std::cout << "colorable " << (result->Colorable ? "yes" : "no") << ", bipartite "
              << (result->Bipartite ? "yes" : "no") << "\n";
    for (const cm::BoundaryRegionResult& r : result->BoundaryRegions)
    {
      std::cout << "component " << r.Component << ": imr2017 predicted " << r.Predicted << ", found " << r.Found
                << (r.Holds() ? " (holds)" : " (differs: boundary index sum " + std::to_string(r.BoundaryIndexSum) + ")")
                << "\n";
    }
    if (aj.Computed)
    {
      std::cout << "abel-jacobi residual " << aj.Residual << " (form " << aj.FormName << ", zeros at vertices "
                << aj.VertexResidual << ")\n";
    }
    else
    {
      std::cout << "abel-jacobi residual n/a (" << aj.Reason << ")\n";
    }
  }
  return cmesh::ExitOk;
}

const cmesh::CommandRegistrar registrar({ "analyze", "valences, Gauss-Bonnet, IMR 2017 formula, Abel-Jacobi residual",
  Usage, { "-o", "--form", "--refine" }, { "--json", "--no-refine" }, RunAnalyze });

} // namespace
