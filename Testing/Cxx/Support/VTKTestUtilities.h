// Header-only helpers for tests of the VTK filters (the rest of Testing/Cxx/Support is VTK-free).
#pragma once

#include "vtkGenusSurfaceSource.h"

#include <vtkAlgorithm.h>
#include <vtkCallbackCommand.h>
#include <vtkCellArray.h>
#include <vtkCommand.h>
#include <vtkDelaunay2D.h>
#include <vtkNew.h>
#include <vtkOBJReader.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

namespace cmtest
{

/// Collects the error and warning messages a VTK object emits, instead of printing them.
struct ErrorCatcher
{
  std::string Messages;
  vtkNew<vtkCallbackCommand> Callback;
  explicit ErrorCatcher(vtkObject* object)
  {
    this->Callback->SetClientData(this);
    this->Callback->SetCallback([](vtkObject*, unsigned long, void* self, void* text) {
      static_cast<ErrorCatcher*>(self)->Messages += static_cast<const char*>(text);
    });
    object->AddObserver(vtkCommand::ErrorEvent, this->Callback);
    object->AddObserver(vtkCommand::WarningEvent, this->Callback);
  }
};

/// Records the progress a VTK algorithm reports and, when abortAt > 0, sets its AbortExecute at that event (what
/// ParaView's abort button does).
struct ProgressWatch
{
  std::vector<double> Progress;
  vtkAlgorithm* Algorithm = nullptr;
  size_t AbortAt = 0;
  vtkNew<vtkCallbackCommand> Callback;
  ProgressWatch(vtkAlgorithm* algorithm, size_t abortAt)
    : Algorithm(algorithm)
    , AbortAt(abortAt)
  {
    this->Callback->SetClientData(this);
    this->Callback->SetCallback([](vtkObject*, unsigned long, void* self, void* data) {
      auto* w = static_cast<ProgressWatch*>(self);
      w->Progress.push_back(*static_cast<double*>(data));
      if (w->AbortAt > 0 && w->Progress.size() == w->AbortAt)
      {
        w->Algorithm->SetAbortExecute(1);
      }
    });
    algorithm->AddObserver(vtkCommand::ProgressEvent, this->Callback);
  }
};

/// A generated closed surface of the given genus (vtkGenusSurfaceSource).
inline vtkSmartPointer<vtkPolyData> GenusSurface(int genus, int resolution)
{
  vtkNew<vtkGenusSurfaceSource> source;
  source->SetGenus(genus);
  source->SetResolution(resolution);
  source->Update();
  vtkSmartPointer<vtkPolyData> out = source->GetOutput();
  return out;
}

/// An .obj file read with VTK's reader.
inline vtkSmartPointer<vtkPolyData> ReadObj(const std::string& path)
{
  vtkNew<vtkOBJReader> reader;
  reader->SetFileName(path.c_str());
  reader->Update();
  vtkSmartPointer<vtkPolyData> out = reader->GetOutput();
  return out;
}

/// The disk |z| < R without the disks of `holes` (centre x, centre y, radius): boundary circles of spacing h and
/// a triangular lattice of spacing h inside, triangulated by vtkDelaunay2D with the circles as constraints (the
/// holes clockwise, so that their insides are left out). A planar domain of genus 0 with 1 + holes loops, all
/// smooth. With `sphere` > 0 it is carried to the unit sphere by the inverse stereographic projection of
/// z / sphere: circles go to circles, so every loop stays smooth (the conformal structure is the same).
/// Needs VTK::FiltersCore.
inline vtkSmartPointer<vtkPolyData> DiskWithRoundHoles(
  double R, const std::vector<Eigen::Vector3d>& holes, double h, double sphere = 0.0)
{
  const double pi = 3.14159265358979323846;
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  vtkNew<vtkCellArray> loops;
  auto circle = [&](double cx, double cy, double r, double sense) {
    const int n = std::max(12, static_cast<int>(std::lround(2 * pi * r / h)));
    std::vector<vtkIdType> ids;
    for (int k = 0; k < n; ++k)
    {
      const double t = sense * 2 * pi * k / n;
      ids.push_back(points->InsertNextPoint(cx + r * std::cos(t), cy + r * std::sin(t), 0.0));
    }
    loops->InsertNextCell(static_cast<vtkIdType>(ids.size()), ids.data());
  };
  circle(0.0, 0.0, R, 1.0);
  for (const Eigen::Vector3d& hole : holes)
  {
    circle(hole.x(), hole.y(), hole.z(), -1.0);
  }
  for (int j = 0; j * h * std::sqrt(0.75) < 2 * R; ++j)
  {
    for (double x = -R + (j % 2 ? 0.5 * h : 0.0); x < R; x += h)
    {
      const double y = -R + j * h * std::sqrt(0.75);
      bool inside = std::hypot(x, y) < R - 0.6 * h;
      for (const Eigen::Vector3d& hole : holes)
      {
        inside = inside && std::hypot(x - hole.x(), y - hole.y()) > hole.z() + 0.6 * h;
      }
      if (inside)
      {
        points->InsertNextPoint(x, y, 0.0);
      }
    }
  }
  vtkNew<vtkPolyData> cloud, constraints;
  cloud->SetPoints(points);
  constraints->SetPoints(points);
  constraints->SetPolys(loops);
  vtkNew<vtkDelaunay2D> delaunay;
  delaunay->SetInputData(cloud);
  delaunay->SetSourceData(constraints);
  delaunay->Update();
  vtkSmartPointer<vtkPolyData> mesh = delaunay->GetOutput();
  for (vtkIdType i = 0; sphere > 0.0 && i < mesh->GetNumberOfPoints(); ++i)
  {
    double p[3];
    mesh->GetPoint(i, p);
    const double x = p[0] / sphere, y = p[1] / sphere, s = 1.0 + x * x + y * y;
    mesh->GetPoints()->SetPoint(i, 2 * x / s, 2 * y / s, (x * x + y * y - 1.0) / s);
  }
  return mesh;
}

} // namespace cmtest
