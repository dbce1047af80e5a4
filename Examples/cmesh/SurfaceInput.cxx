#include "SurfaceInput.h"

#include "cmMeshConversion.h"
#include "cmMeshIO.h"

#include <vtkAlgorithm.h>
#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkPointData.h>
#include <vtkCommand.h>
#include <vtkExecutive.h>
#include <vtkPolyData.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <map>
#include <unistd.h>

namespace cmesh
{

Json SurfaceInput::SummaryJson() const
{
  const cm::SurfaceSummary& s = this->Report.Summary;
  Json warnings = Json::array();
  for (const cm::MeshProblem& p : this->Report.Problems)
  {
    if (!p.IsError)
    {
      warnings.push_back(p.Message);
    }
  }
  return Json{ { "vertices", s.Vertices }, { "faces", s.Faces }, { "edges", s.Edges }, { "genus", s.Genus() },
    { "boundary_loops", s.BoundaryLoops }, { "components", s.Components }, { "warnings", warnings } };
}

SurfaceInput ReadSurface(const std::string& path)
{
  SurfaceInput input;
  const auto clock = std::chrono::steady_clock::now();
  std::string error;
  input.Surface = cm::ReadSurfaceFile(path, error);
  if (!input.Surface)
  {
    throw BadInput(error);
  }
  if (!cm::FromPolyData(input.Surface, input.Mesh, error))
  {
    throw BadInput("'" + path + "': " + error);
  }
  input.ReadMs = MillisecondsSince(clock);
  return input;
}

SurfaceInput ReadValidSurface(const std::string& path, const cm::ValidationOptions& options)
{
  SurfaceInput input = ReadSurface(path);
  const auto clock = std::chrono::steady_clock::now();
  input.Report = cm::ValidateSurface(input.Mesh, options);
  input.ValidationMs = MillisecondsSince(clock);
  if (input.Report.HasErrors())
  {
    throw BadInput("'" + path + "' is not a valid input: " + input.Report.ErrorMessage());
  }
  return input;
}

Json ComplexMatrixJson(const Eigen::MatrixXcd& m)
{
  Json rows = Json::array();
  for (int r = 0; r < m.rows(); ++r)
  {
    Json row = Json::array();
    for (int c = 0; c < m.cols(); ++c)
    {
      row.push_back({ m(r, c).real(), m(r, c).imag() });
    }
    rows.push_back(row);
  }
  return rows;
}

void ThrowFilterFailure(const std::string& inputName, const ErrorCapture& errors, bool invalidInput)
{
  const std::string message = "'" + inputName + "': " + errors.Text();
  if (invalidInput)
  {
    throw BadInput(message);
  }
  throw Failure(message);
}

ProgressLines::ProgressLines(vtkObject* filter, std::string phase)
  : Phase(std::move(phase))
{
  if (!isatty(STDERR_FILENO))
  {
    return;
  }
  this->Callback->SetClientData(this);
  this->Callback->SetCallback([](vtkObject*, unsigned long, void* self, void* data) {
    auto* lines = static_cast<ProgressLines*>(self);
    const int tenth = static_cast<int>(10.0 * *static_cast<double*>(data));
    if (tenth > lines->LastTenth)
    {
      lines->LastTenth = tenth;
      std::cerr << "cmesh: " << lines->Phase << " " << 10 * tenth << "%" << std::endl;
    }
  });
  filter->AddObserver(vtkCommand::ProgressEvent, this->Callback);
}

ErrorCapture::ErrorCapture(vtkObject* object)
{
  this->Callback->SetClientData(this);
  this->Callback->SetCallback([](vtkObject*, unsigned long, void* self, void* text) {
    // VTK formats "ERROR: In file.cxx, line N\nvtkClass (0x...): message\n\n": keep only the message.
    std::string message = static_cast<const char*>(text);
    if (message.rfind("ERROR: In ", 0) == 0 || message.rfind("Warning: In ", 0) == 0)
    {
      const size_t lineEnd = message.find('\n');
      const size_t start = lineEnd == std::string::npos ? std::string::npos : message.find("): ", lineEnd);
      if (start != std::string::npos)
      {
        message = message.substr(start + 3);
      }
    }
    while (!message.empty() && (message.back() == '\n' || message.back() == ' '))
    {
      message.pop_back();
    }
    auto* capture = static_cast<ErrorCapture*>(self);
    capture->Messages += (capture->Messages.empty() ? "" : "; ") + message;
  });
  object->AddObserver(vtkCommand::ErrorEvent, this->Callback);
  object->AddObserver(vtkCommand::WarningEvent, this->Callback);
  // The executive's "Algorithm ... returned failure for request" only repeats that the filter failed: the
  // filter's own message (captured above) says why, so the executive's is swallowed.
  if (auto* algorithm = vtkAlgorithm::SafeDownCast(object))
  {
    algorithm->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, this->Silence);
  }
}

double FieldNumber(vtkDataObject* data, const char* name, double fallback)
{
  vtkDataArray* array = data->GetFieldData()->GetArray(name);
  return array && array->GetNumberOfTuples() > 0 ? array->GetComponent(0, 0) : fallback;
}

void ValenceCensus(vtkPolyData* quads, Json& histogram, Json& singular, int regular)
{
  std::map<int, int> counts;
  singular = Json::array();
  vtkDataArray* valence = quads->GetPointData()->GetArray("Valence");
  for (vtkIdType p = 0; valence && p < valence->GetNumberOfTuples(); ++p)
  {
    const int k = static_cast<int>(valence->GetComponent(p, 0));
    ++counts[k];
    if (k != regular)
    {
      singular.push_back({ { "vertex", p }, { "valence", k } });
    }
  }
  histogram = Json::object();
  for (const auto& [k, n] : counts)
  {
    histogram[std::to_string(k)] = n;
  }
}

int TargetQuadsArgument(const Arguments& args, double surfaceArea, int defaultTarget, int minimum)
{
  if (args.Has("--size"))
  {
    const double size = args.GetDouble("--size", 0.0);
    if (!(size > 0.0))
    {
      throw BadInput("--size must be positive");
    }
    const double quads = surfaceArea / (size * size);
    return static_cast<int>(std::min(std::max(std::round(quads), static_cast<double>(minimum)), 1e9));
  }
  const int n = args.GetInt("--target-quads", defaultTarget);
  if (n < minimum)
  {
    throw BadInput("--target-quads must be at least " + std::to_string(minimum));
  }
  return n;
}

} // namespace cmesh
