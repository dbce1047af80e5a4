// Reading and validating the input surface of a cmesh command, and capturing VTK error messages.
#pragma once

#include "CommandLine.h"

#include "MeshValidation.h"
#include "SurfaceMesh.h"

#include <Eigen/Core>

#include <vtkCallbackCommand.h>
#include <vtkNew.h>
#include <vtkSmartPointer.h>

#include <string>

class vtkDataObject;
class vtkObject;
class vtkPolyData;

namespace cmesh
{

struct SurfaceInput
{
  vtkSmartPointer<vtkPolyData> Surface;
  cm::SurfaceMesh Mesh;
  cm::ValidationReport Report;
  double ReadMs = 0.0, ValidationMs = 0.0;
  /// vertices, faces, genus, boundary_loops, components (and warnings) for JSON reports.
  Json SummaryJson() const;
};

/// Reads `path` (any supported format) into Surface and Mesh, without validating it; throws BadInput.
SurfaceInput ReadSurface(const std::string& path);

/// Reads `path` (any supported format) and validates it with `options`; throws BadInput naming every error.
SurfaceInput ReadValidSurface(const std::string& path, const cm::ValidationOptions& options = {});

/// A complex matrix as rows of [re, im] pairs.
Json ComplexMatrixJson(const Eigen::MatrixXcd& m);

/// The first component of the field-data array `name` of `data`, or `fallback` when it is absent.
double FieldNumber(vtkDataObject* data, const char* name, double fallback = 0.0);

/// The `Valence` point array of a quad mesh as a JSON histogram {"k": count} and the list of the vertices whose
/// valence is not `regular` ({vertex, valence}).
void ValenceCensus(vtkPolyData* quads, Json& histogram, Json& singular, int regular = 4);

/// The target quad count of `--size H` (surface area / H², at least `minimum`) or `--target-quads N` (default
/// `defaultTarget`, at least `minimum`); throws BadInput otherwise.
int TargetQuadsArgument(const Arguments& args, double surfaceArea, int defaultTarget, int minimum);

class ErrorCapture;

/// A filter's update failed: BadInput (exit 2) when it blamed its input, Failure (exit 1) otherwise,
/// with the filter's messages prefixed by the input's name.
[[noreturn]] void ThrowFilterFailure(const std::string& inputName, const ErrorCapture& errors, bool invalidInput);

/// Collects the error and warning messages a VTK object emits (instead of printing them).
class ErrorCapture
{
public:
  explicit ErrorCapture(vtkObject* object);
  const std::string& Text() const { return this->Messages; }
  /// Forgets the messages so far (before running the object again).
  void Clear() { this->Messages.clear(); }

private:
  std::string Messages;
  vtkNew<vtkCallbackCommand> Callback;
  vtkNew<vtkCallbackCommand> Silence; // no callback: observing the event is enough to keep VTK from printing it
};

/// When stderr is a terminal, prints a line "cmesh: PHASE NN%" on it each time `filter` reports 10% more progress
/// (its UpdateProgress), so that long runs show where they are; silent otherwise (scripts, pipes, --json).
class ProgressLines
{
public:
  ProgressLines(vtkObject* filter, std::string phase);

private:
  std::string Phase;
  int LastTenth = -1;
  vtkNew<vtkCallbackCommand> Callback;
};

} // namespace cmesh
