// cmesh oneform: holomorphic 1-form basis, period matrices and zeros of a closed surface (vtkHolomorphicOneForm).
#include "CommandLine.h"
#include "SurfaceInput.h"

#include "DoubleCover.h"
#include "HolomorphicForms.h"
#include "vtkHolomorphicOneForm.h"

#include "cmMeshIO.h"
#ifdef CM_HAVE_RENDERING
#include "Pictures.h"
#include <vtkCellArray.h>
#endif

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkIdList.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>

#include <fstream>
#include <iostream>

namespace
{

const char* const Usage = R"(usage: cmesh oneform IN [--json] [-o OUT.vtp] [--cycles-out F.json] [--cycles-in F.json]
                    [--form K] [--hodge-star symmetrized|galerkin] [--boundary-alignment A]

Computes the canonical homology basis, the holomorphic 1-form basis normalised so that A = I, the Riemann
matrix Omega = B and the zeros of each form, for a closed oriented triangle surface of genus >= 1. A surface with
boundary (genus g, b loops) gets those of its Schottky double, the surface glued to its mirror image along the
boundary (genus 2g + b - 1; "forms_on": "double_cover", "forms_genus"): an annulus r1 < |z| < r2 gives the torus
tau = i pi / log(r2 / r1); -o writes the forms on the surface, the cycles and zeros are folded onto it. A disk
(its double is a sphere) has none. The forms written and their zeros are then the double's forms symmetric under
its mirror involution (--boundary-alignment leaf, the default: Im of the form is 0 along the boundary, which is a
leaf; "boundary_leaf_residual"), their multiples by i (orthogonal: the leaves meet the boundary at right angles),
or the normalised basis (canonical). The period matrices are always the canonical basis's.

  IN                  surface (.vtp .vtu .vtk .stl .obj .ply .off .m)
  --json              print one JSON object with every figure on stdout
  -o OUT.vtp          write the surface with the selected form per cell and its zero orders per point
  --cycles-out F.json write the canonical cycles as {"a": [[v0, v1, ...], ...], "b": [...]}
  --cycles-in F.json  use these canonical cycles (closed vertex loops) instead of computing them
  --form K            which normalised form (0..g-1) to write with -o (default 0)
  --hodge-star S      symmetrized (default) or galerkin (plain cotan) estimate of the conjugate forms
  --boundary-alignment A
                      with boundary: leaf (default), orthogonal or canonical (see above)
  --png F.png         picture: the surface, the canonical cycles (a red, b blue) and the selected form's zeros
                      (black); needs an X display (xvfb-run -a on headless machines)

Exit codes: 0 success, 2 bad input, 1 no valid result (the reason is printed) or internal error.)";

// Canonical cycles from {"a": [[...]], "b": [[...]]} as the filter's cycles input.
vtkSmartPointer<vtkPolyData> ReadCyclesFile(const std::string& path, vtkPolyData* surface)
{
  std::ifstream in(path);
  if (!in)
  {
    throw cmesh::BadInput("cannot open cycles file '" + path + "'");
  }
  cmesh::Json json;
  try
  {
    in >> json;
  }
  catch (const std::exception& error)
  {
    throw cmesh::BadInput("cycles file '" + path + "' is not valid JSON: " + error.what());
  }
  if (!json.is_object() || !json.contains("a") || !json.contains("b") || !json["a"].is_array() ||
    !json["b"].is_array() || json["a"].size() != json["b"].size())
  {
    throw cmesh::BadInput("cycles file '" + path + "' must hold {\"a\": [...], \"b\": [...]} with as many a as b loops");
  }
  auto cycles = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> points;
  vtkNew<vtkCellArray> lines;
  vtkNew<vtkIntArray> ids, kinds, indices;
  ids->SetName("VertexId");
  kinds->SetName("CycleKind");
  indices->SetName("CycleIndex");
  const vtkIdType numPoints = surface->GetNumberOfPoints();
  for (int kind = 0; kind < 2; ++kind)
  {
    const cmesh::Json& loops = json[kind == 0 ? "a" : "b"];
    for (size_t i = 0; i < loops.size(); ++i)
    {
      if (!loops[i].is_array() || loops[i].size() < 2)
      {
        throw cmesh::BadInput("cycles file '" + path + "': loop " + (kind == 0 ? "a" : "b") + std::to_string(i + 1) +
          " must be a list of at least 2 vertex ids");
      }
      lines->InsertNextCell(static_cast<vtkIdType>(loops[i].size()));
      for (const auto& v : loops[i])
      {
        if (!v.is_number_integer() || v.get<long long>() < 0 || v.get<long long>() >= numPoints)
        {
          throw cmesh::BadInput("cycles file '" + path + "': loop " + (kind == 0 ? "a" : "b") +
            std::to_string(i + 1) + " has vertex " + v.dump() + ", not a point id of the surface (0.." +
            std::to_string(numPoints - 1) + ")");
        }
        const int id = v.get<int>();
        lines->InsertCellPoint(points->InsertNextPoint(surface->GetPoint(id)));
        ids->InsertNextValue(id);
      }
      kinds->InsertNextValue(kind);
      indices->InsertNextValue(static_cast<int>(i));
    }
  }
  cycles->SetPoints(points);
  cycles->SetLines(lines);
  cycles->GetPointData()->AddArray(ids);
  cycles->GetCellData()->AddArray(kinds);
  cycles->GetCellData()->AddArray(indices);
  return cycles;
}

int RunOneForm(const cmesh::Arguments& args)
{
  const auto start = std::chrono::steady_clock::now();
  if (args.Positional.size() != 1)
  {
    throw cmesh::BadInput("expected one input surface (see cmesh oneform --help)");
  }
  std::array<int, 2> pictureSize{};
  const bool picture = cmesh::PictureRequested(args, pictureSize);
  // The filter validates the surface itself (once); its InvalidInput flag tells bad input from failure.
  cmesh::SurfaceInput input = cmesh::ReadSurface(args.Positional[0]);
  const std::string star = args.Get("--hodge-star", "symmetrized");
  if (star != "symmetrized" && star != "galerkin")
  {
    throw cmesh::BadInput("--hodge-star must be symmetrized or galerkin, got '" + star + "'");
  }

  const std::string alignment = args.Get("--boundary-alignment", "leaf");
  if (alignment != "leaf" && alignment != "orthogonal" && alignment != "canonical")
  {
    throw cmesh::BadInput("--boundary-alignment must be leaf, orthogonal or canonical, got '" + alignment + "'");
  }

  vtkNew<vtkHolomorphicOneForm> filter;
  const cmesh::ProgressLines progress(filter, "holomorphic forms");
  filter->SetBoundaryAlignment(alignment == "leaf" ? vtkHolomorphicOneForm::LEAF
      : alignment == "orthogonal"                  ? vtkHolomorphicOneForm::ORTHOGONAL
                                                   : vtkHolomorphicOneForm::CANONICAL);
  cmesh::ErrorCapture errors(filter);
  filter->SetInputData(input.Surface);
  filter->SetSelectedForm(args.GetInt("--form", 0));
  filter->SetHodgeStar(star == "galerkin" ? vtkHolomorphicOneForm::GALERKIN : vtkHolomorphicOneForm::SYMMETRIZED);
  if (args.Has("--cycles-in"))
  {
    filter->SetCyclesData(ReadCyclesFile(args.Get("--cycles-in"), input.Surface));
  }
  if (args.GetInt("--form", 0) < 0)
  {
    throw cmesh::BadInput("--form must be at least 0");
  }
  filter->Update();
  const cm::HolomorphicForms* forms = filter->GetResult();
  if (!forms)
  {
    cmesh::ThrowFilterFailure(args.Positional[0], errors, filter->GetInvalidInput());
  }
  input.Report.Summary = *filter->GetInputSummary();
  // The forms written and their zeros: with boundary, the symmetric ones unless canonical was asked for.
  const cm::SymmetricForms* symmetric = filter->GetSymmetricForms();
  const std::vector<std::vector<cm::Zero>>& formZeros = symmetric ? symmetric->Zeros : forms->Zeros;

  if (args.Has("-o"))
  {
    std::string error;
    if (!cm::WriteMeshFile(filter->GetOutput(0), args.Get("-o"), error))
    {
      throw cmesh::BadInput(error);
    }
  }
  if (args.Has("--cycles-out"))
  {
    std::ofstream out(args.Get("--cycles-out"));
    if (!out)
    {
      throw cmesh::BadInput("cannot write '" + args.Get("--cycles-out") + "'");
    }
    out << cmesh::Json{ { "a", forms->ACycles }, { "b", forms->BCycles } }.dump() << "\n";
  }
  if (picture)
  {
#ifdef CM_HAVE_RENDERING
    vtkPolyData* cycles = filter->GetOutput(1);
    std::vector<cmesh::PictureLayer> layers(1);
    layers[0].Data = filter->GetOutput(0);
    for (int kind = 0; kind < 2; ++kind)
    {
      // One layer per cycle kind: the polylines whose CycleKind is `kind`.
      auto lines = vtkSmartPointer<vtkPolyData>::New();
      lines->SetPoints(cycles->GetPoints());
      vtkNew<vtkCellArray> cells;
      vtkDataArray* kinds = cycles->GetCellData()->GetArray("CycleKind");
      vtkNew<vtkIdList> ids;
      for (vtkIdType c = 0; c < cycles->GetNumberOfCells(); ++c)
      {
        if (static_cast<int>(kinds->GetComponent(c, 0)) == kind)
        {
          cycles->GetCellPoints(c, ids);
          cells->InsertNextCell(ids);
        }
      }
      lines->SetLines(cells);
      cmesh::PictureLayer layer;
      layer.Data = lines;
      layer.Color = kind == 0 ? std::array<double, 3>{ 0.85, 0.1, 0.1 } : std::array<double, 3>{ 0.1, 0.2, 0.9 };
      layer.TubeRadius = 0.003;
      layers.push_back(layer);
    }
    auto zeroPoints = vtkSmartPointer<vtkPolyData>::New();
    vtkNew<vtkPoints> points;
    for (const cm::Zero& z : formZeros[filter->GetSelectedForm()])
    {
      points->InsertNextPoint(input.Surface->GetPoint(z.Vertex));
    }
    zeroPoints->SetPoints(points);
    cmesh::PictureLayer zerosLayer;
    zerosLayer.Data = zeroPoints;
    zerosLayer.Color = { 0.05, 0.05, 0.05 };
    zerosLayer.SphereRadius = 0.012;
    layers.push_back(zerosLayer);
    cmesh::RenderPicture(layers, args.Get("--png"), pictureSize[0], pictureSize[1]);
#endif
  }

  const int g = forms->Genus;
  cmesh::Json zeros = cmesh::Json::array();
  for (int k = 0; k < g; ++k)
  {
    for (const cm::Zero& z : formZeros[k])
    {
      zeros.push_back({ { "form", k }, { "vertex", z.Vertex }, { "order", z.Order } });
    }
  }
  const double totalMs = cmesh::MillisecondsSince(start);
  if (args.Has("--json"))
  {
    cmesh::Json json = input.SummaryJson();
    // With boundary the forms are those of the Schottky double (genus 2g + b − 1); "genus" stays the surface's.
    const bool doubled = input.Report.Summary.BoundaryLoops > 0;
    json["forms_on"] = doubled ? "double_cover" : "surface";
    json["forms_genus"] = g;
    json["riemann_matrix"] = cmesh::ComplexMatrixJson(forms->PeriodsB);
    json["period_matrix_a"] = cmesh::ComplexMatrixJson(forms->PeriodsA);
    json["period_matrix_b"] = cmesh::ComplexMatrixJson(forms->PeriodsB);
    json["tau"] = g == 1 ? cmesh::Json{ forms->Tau.real(), forms->Tau.imag() } : cmesh::Json(nullptr);
    json["symmetry_error"] = forms->SymmetryError;
    json["imag_min_eigenvalue"] = forms->ImagMinEigenvalue;
    json["closedness_error"] = forms->ClosednessError;
    json["coclosedness_error"] = forms->CoclosednessError;
    json["hodge_star"] = star;
    json["zeros"] = zeros;
    if (doubled)
    {
      json["boundary_alignment"] = symmetric ? alignment : "canonical";
    }
    if (symmetric)
    {
      json["boundary_leaf_residual"] = symmetric->BoundaryLeafResidual;
      json["form_symmetry_residual"] = symmetric->SymmetryResidual;
      cmesh::Json counts = cmesh::Json::array();
      for (int k = 0; k < g; ++k)
      {
        counts.push_back({ { "form", k }, { "interior_order", symmetric->InteriorZeroOrder[k] },
          { "boundary_order", symmetric->BoundaryZeroOrder[k] } });
      }
      json["symmetric_zero_orders"] = counts;
      // The boundary formula of the quads each form's grid map gives (an interior zero of order m: valence
      // 4(m + 1); a boundary one: 2(m + 1) quads), Σ_int (4 − valence) + Σ_bdry (3 − edge valence) = 4χ, i.e.
      // −4 × interior − 2 × boundary = 4χ, the same as 2 × interior + boundary = −2χ = 2G − 2 on the double. The
      // forms have no corners.
      const int chi = 2 - 2 * input.Report.Summary.Genus() - input.Report.Summary.BoundaryLoops;
      cmesh::Json sums = cmesh::Json::array();
      bool holds = true;
      for (int k = 0; k < g; ++k)
      {
        const int sum = -4 * symmetric->InteriorZeroOrder[k] - 2 * symmetric->BoundaryZeroOrder[k];
        sums.push_back(sum);
        holds = holds && sum == 4 * chi;
      }
      json["corners"] = cmesh::Json::array();
      json["boundary_formula"] = { { "sum", sums.empty() ? cmesh::Json(nullptr) : sums[0] }, { "per_form", sums },
        { "euler_characteristic", chi }, { "holds", holds } };
    }
    json["timings_ms"] = { { "read", input.ReadMs },
      { "topology", forms->TopologyMs }, { "factorization", forms->FactorizationMs }, { "solve", forms->SolveMs },
      { "total", totalMs } };
    cmesh::PrintJson(json);
  }
  else
  {
    std::cout << args.Positional[0] << ": " << input.Report.Summary.Vertices << " vertices, "
              << input.Report.Summary.Faces << " faces, genus ";
    if (input.Report.Summary.BoundaryLoops > 0)
    {
      std::cout << input.Report.Summary.Genus() << " with " << input.Report.Summary.BoundaryLoops
                << " boundary loops: the forms of its double, genus " << g << "\n";
    }
    else
    {
      std::cout << g << "\n";
    }
    std::cout << "Riemann matrix Omega (A = I):\n";
    for (int r = 0; r < g; ++r)
    {
      for (int c = 0; c < g; ++c)
      {
        std::cout << "  " << forms->PeriodsB(r, c);
      }
      std::cout << "\n";
    }
    if (g == 1)
    {
      std::cout << "tau (fundamental domain) = " << forms->Tau << "\n";
    }
    std::cout << "symmetry error " << forms->SymmetryError << ", min eigenvalue of Im Omega "
              << forms->ImagMinEigenvalue << "\n";
    std::cout << "zeros: " << zeros.size() << " (total order " << g * (2 * g - 2) << " over " << g
              << " forms)\n";
    std::cout << "time " << totalMs << " ms\n";
  }
  return cmesh::ExitOk;
}

const cmesh::CommandRegistrar registrar({ "oneform", "holomorphic 1-forms, period matrices and zeros", Usage,
  { "-o", "--cycles-out", "--cycles-in", "--form", "--hodge-star", "--boundary-alignment", "--png" }, { "--json" },
  RunOneForm });

} // namespace
