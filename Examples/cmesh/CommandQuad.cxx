// cmesh quad: quad mesh of a closed surface from the foliation of an orientable Strebel differential
// (vtkQuadFromFoliation).
#include "CommandLine.h"
#include "SurfaceInput.h"

#include "QuadMeshing.h"
#include "vtkQuadFromFoliation.h"

#include "cmMeshIO.h"

#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkNew.h>
#include <vtkPolyData.h>

#include <iostream>
#include <map>
#include <sstream>

namespace
{

const char* const Usage = R"(usage: cmesh quad IN [--size H | --target-quads N] [--class P1,P2,...] [--even-leaves]
                 [-o OUT.vtu|OUT.vtp] [--edges-out EDGES.vtp] [--no-hausdorff] [--json]

Builds a quad mesh of a closed oriented triangle surface of genus >= 1 from the foliation of the Strebel
differential (omega)^2, omega = -*h + i h, h harmonic with integer periods: integer grid map of the natural
coordinate, then the integer iso-lines. Singular vertices sit exactly at the zeros of omega (valence 8 for a
simple zero).

  IN                 surface (.vtp .vtu .vtk .stl .obj .ply .off .m)
  --size H           target quad edge length (input units)
  --target-quads N   target number of quads (default 1000; ignored with --size)
  --class P1,...     the class c: 2g integer periods of h on a_1..a_g, b_1..b_g (default 0 on a_i, 1 on b_i)
  --even-leaves      an even number of quad edges on every leaf loop
  -o OUT             write the quad mesh (.vtu or .vtp; point data Valence, Singular; cell data CylinderId)
  --edges-out F      write the quad edges with their red/blue Color (0 along leaves, 1 across)
  --no-hausdorff     skip the Hausdorff distance
  --json             print one JSON object with every figure on stdout

Exit codes: 0 success, 2 bad input, 1 internal error.)";

std::vector<int> ParseClass(const std::string& text)
{
  std::vector<int> periods;
  std::stringstream stream(text);
  std::string item;
  while (std::getline(stream, item, ','))
  {
    try
    {
      size_t used = 0;
      periods.push_back(std::stoi(item, &used));
      if (used != item.size())
      {
        throw std::invalid_argument(item);
      }
    }
    catch (const std::exception&)
    {
      throw cmesh::BadInput("--class must be a comma-separated list of integers, got '" + text + "'");
    }
  }
  return periods;
}

double Field(vtkPolyData* data, const char* name)
{
  vtkDataArray* array = data->GetFieldData()->GetArray(name);
  return array ? array->GetComponent(0, 0) : 0.0;
}

cmesh::Json FieldPoint(vtkPolyData* data, const char* name)
{
  vtkDataArray* array = data->GetFieldData()->GetArray(name);
  if (!array || array->GetNumberOfComponents() != 3)
  {
    return cmesh::Json(nullptr);
  }
  return { array->GetComponent(0, 0), array->GetComponent(0, 1), array->GetComponent(0, 2) };
}

int RunQuad(const cmesh::Arguments& args)
{
  const auto start = std::chrono::steady_clock::now();
  if (args.Positional.size() != 1)
  {
    throw cmesh::BadInput("expected one input surface (see cmesh quad --help)");
  }
  cmesh::SurfaceInput input = cmesh::ReadValidSurface(args.Positional[0]);
  vtkNew<vtkQuadFromFoliation> filter;
  cmesh::ErrorCapture errors(filter);
  filter->SetInputData(input.Surface);
  if (args.Has("--size"))
  {
    const double size = args.GetDouble("--size", 0.0);
    if (!(size > 0.0))
    {
      throw cmesh::BadInput("--size must be positive");
    }
    filter->SetTargetEdgeLength(size);
  }
  else
  {
    const int n = args.GetInt("--target-quads", 1000);
    if (n < 1)
    {
      throw cmesh::BadInput("--target-quads must be at least 1");
    }
    filter->SetTargetQuadCount(n);
  }
  if (args.Has("--class"))
  {
    filter->SetClassPeriods(ParseClass(args.Get("--class")));
  }
  filter->SetEvenLeaves(args.Has("--even-leaves"));
  filter->SetComputeHausdorff(!args.Has("--no-hausdorff"));
  filter->Update();
  const cm::QuadMeshingResult* result = filter->GetResult();
  if (!result)
  {
    const std::string message = "'" + args.Positional[0] + "': " + errors.Text();
    if (filter->GetInvalidInput())
    {
      throw cmesh::BadInput(message);
    }
    throw std::runtime_error(message);
  }
  vtkPolyData* quads = filter->GetOutput(0);
  if (args.Has("-o"))
  {
    std::string error;
    if (!cm::WriteMeshFile(quads, args.Get("-o"), error))
    {
      throw cmesh::BadInput(error);
    }
  }
  if (args.Has("--edges-out"))
  {
    std::string error;
    if (!cm::WriteMeshFile(filter->GetOutput(1), args.Get("--edges-out"), error))
    {
      throw cmesh::BadInput(error);
    }
  }

  cmesh::Json singular = cmesh::Json::array();
  std::map<int, int> histogram;
  for (size_t p = 0; p < result->Quads.Valence.size(); ++p)
  {
    const int k = result->Quads.Valence[p];
    ++histogram[k];
    if (k != 4)
    {
      singular.push_back({ { "vertex", p }, { "valence", k } });
    }
  }
  cmesh::Json valences = cmesh::Json::object();
  for (const auto& [k, n] : histogram)
  {
    valences[std::to_string(k)] = n;
  }
  cmesh::Json zeros = cmesh::Json::array();
  for (const cm::Zero& z : result->Zeros)
  {
    zeros.push_back({ { "vertex", z.Vertex }, { "order", z.Order } });
  }
  const double totalMs = cmesh::MillisecondsSince(start);
  if (args.Has("--json"))
  {
    cmesh::Json json = input.SummaryJson();
    json["quads"] = quads->GetNumberOfCells();
    json["vertices"] = quads->GetNumberOfPoints();
    json["singular_vertices"] = singular;
    json["valence_histogram"] = valences;
    json["zeros"] = zeros;
    json["gauss_bonnet_residual"] = result->Check.GaussBonnetResidual;
    json["colorable"] = result->Check.Colorable;
    json["closed_manifold"] = result->Check.ClosedManifold;
    json["min_scaled_jacobian"] = Field(quads, "MinScaledJacobian");
    json["mean_scaled_jacobian"] = Field(quads, "MeanScaledJacobian");
    json["folded_quads"] = static_cast<int>(Field(quads, "FoldedQuads"));
    json["hausdorff_relative"] =
      args.Has("--no-hausdorff") ? cmesh::Json(nullptr) : cmesh::Json(Field(quads, "HausdorffRelative"));
    if (!args.Has("--no-hausdorff"))
    {
      json["hausdorff_quad_to_input"] = Field(quads, "HausdorffQuadToInputRelative");
      json["hausdorff_input_to_quad"] = Field(quads, "HausdorffInputToQuadRelative");
      json["hausdorff_quad_to_input_at"] = FieldPoint(quads, "HausdorffQuadToInputPoint");
      json["hausdorff_input_to_quad_at"] = FieldPoint(quads, "HausdorffInputToQuadPoint");
    }
    json["max_quad_diameter_relative"] = Field(quads, "MaxQuadDiameterRelative");
    json["oversized_quads"] = static_cast<int>(Field(quads, "OversizedQuads"));
    json["grid_scale"] = { result->Map.ScaleU, result->Map.ScaleV };
    json["untangled_faces"] = result->Map.UntangledFaces;
    json["untangled_regions"] = result->Map.UntangledRegions;
    json["refined_faces"] = result->RefinedFaces;
    json["even_leaves"] = args.Has("--even-leaves");
    json["timings_ms"] = { { "read", input.ReadMs }, { "validation", input.ValidationMs },
      { "forms", filter->GetFormsMs() }, { "grid_map", filter->GetGridMapMs() },
      { "extraction", filter->GetExtractionMs() }, { "quality", filter->GetQualityMs() }, { "total", totalMs } };
    cmesh::PrintJson(json);
  }
  else
  {
    std::cout << args.Positional[0] << ": " << quads->GetNumberOfCells() << " quads, " << quads->GetNumberOfPoints()
              << " vertices, " << singular.size() << " singular vertices\n";
    std::cout << "closed manifold " << (result->Check.ClosedManifold ? "yes" : "no") << ", colorable "
              << (result->Check.Colorable ? "yes" : "no") << ", Gauss-Bonnet residual "
              << result->Check.GaussBonnetResidual << "\n";
    std::cout << "scaled Jacobian min " << Field(quads, "MinScaledJacobian") << " mean "
              << Field(quads, "MeanScaledJacobian") << ", folded quads " << Field(quads, "FoldedQuads")
              << ", Hausdorff/diagonal " << Field(quads, "HausdorffRelative") << " (quads to input "
              << Field(quads, "HausdorffQuadToInputRelative") << ", input to quads "
              << Field(quads, "HausdorffInputToQuadRelative") << ")\n";
    std::cout << "time " << totalMs << " ms\n";
  }
  return cmesh::ExitOk;
}

const cmesh::CommandRegistrar registrar({ "quad", "quad mesh from the Strebel foliation", Usage,
  { "-o", "--size", "--target-quads", "--class", "--edges-out" }, { "--json", "--even-leaves", "--no-hausdorff" },
  RunQuad });

} // namespace
