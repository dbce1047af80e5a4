// Header-only helpers for tests of the VTK filters (the rest of Testing/Cxx/Support is VTK-free).
#pragma once

#include "vtkGenusSurfaceSource.h"

#include <vtkCallbackCommand.h>
#include <vtkCommand.h>
#include <vtkNew.h>
#include <vtkOBJReader.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>

#include <string>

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

} // namespace cmtest
