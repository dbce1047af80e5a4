#include "Pictures.h"

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkCellData.h>
#include <vtkGlyph3D.h>
#include <vtkNew.h>
#include <vtkPNGWriter.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkPolyDataNormals.h>
#include <vtkProperty.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkSphereSource.h>
#include <vtkTubeFilter.h>
#include <vtkWindowToImageFilter.h>

#include <cmath>
#include <cstdlib>
#include <stdexcept>

namespace cmesh
{

bool HaveDisplay()
{
  const char* display = std::getenv("DISPLAY");
  return display && *display;
}

void RenderPicture(const std::vector<PictureLayer>& layers, const std::string& path, int width, int height)
{
  if (!HaveDisplay())
  {
    throw std::runtime_error("cannot render '" + path + "': no X display (DISPLAY is unset); run under xvfb-run -a");
  }
  double bounds[6] = { 1e300, -1e300, 1e300, -1e300, 1e300, -1e300 };
  for (const PictureLayer& layer : layers)
  {
    if (layer.Data && layer.Data->GetNumberOfPoints() > 0)
    {
      double b[6];
      layer.Data->GetBounds(b);
      for (int a = 0; a < 3; ++a)
      {
        bounds[2 * a] = std::min(bounds[2 * a], b[2 * a]);
        bounds[2 * a + 1] = std::max(bounds[2 * a + 1], b[2 * a + 1]);
      }
    }
  }
  const double diagonal = std::sqrt(std::pow(bounds[1] - bounds[0], 2) + std::pow(bounds[3] - bounds[2], 2) +
    std::pow(bounds[5] - bounds[4], 2));

  vtkNew<vtkRenderer> renderer;
  renderer->SetBackground(1.0, 1.0, 1.0);
  for (const PictureLayer& layer : layers)
  {
    if (!layer.Data || layer.Data->GetNumberOfPoints() == 0)
    {
      continue;
    }
    vtkNew<vtkPolyDataMapper> mapper;
    if (layer.SphereRadius > 0.0)
    {
      vtkNew<vtkSphereSource> sphere;
      sphere->SetRadius(layer.SphereRadius * diagonal);
      sphere->SetThetaResolution(16);
      sphere->SetPhiResolution(12);
      vtkNew<vtkGlyph3D> glyphs;
      glyphs->SetInputData(layer.Data);
      glyphs->SetSourceConnection(sphere->GetOutputPort());
      glyphs->ScalingOff();
      glyphs->Update();
      mapper->SetInputConnection(glyphs->GetOutputPort());
    }
    else if (layer.TubeRadius > 0.0)
    {
      vtkNew<vtkTubeFilter> tubes;
      tubes->SetInputData(layer.Data);
      tubes->SetRadius(layer.TubeRadius * diagonal);
      tubes->SetNumberOfSides(8);
      mapper->SetInputConnection(tubes->GetOutputPort());
    }
    else if (layer.Data->GetNumberOfPolys() > 0 && !layer.ShowEdges)
    {
      vtkNew<vtkPolyDataNormals> normals; // smooth shading
      normals->SetInputData(layer.Data);
      normals->SplittingOff();
      normals->ConsistencyOff();
      mapper->SetInputConnection(normals->GetOutputPort());
    }
    else
    {
      mapper->SetInputData(layer.Data);
    }
    if (!layer.Scalars.empty())
    {
      const bool onPoints = layer.Data->GetPointData()->GetArray(layer.Scalars.c_str()) != nullptr;
      mapper->SetScalarModeToUsePointFieldData();
      if (!onPoints)
      {
        mapper->SetScalarModeToUseCellFieldData();
      }
      mapper->SelectColorArray(layer.Scalars.c_str());
      mapper->SetScalarRange(layer.Range[0], layer.Range[1]);
      mapper->ScalarVisibilityOn();
    }
    else
    {
      mapper->ScalarVisibilityOff();
    }
    vtkNew<vtkActor> actor;
    actor->SetMapper(mapper);
    actor->GetProperty()->SetColor(layer.Color[0], layer.Color[1], layer.Color[2]);
    actor->GetProperty()->SetOpacity(layer.Opacity);
    if (layer.ShowEdges)
    {
      actor->GetProperty()->EdgeVisibilityOn();
      actor->GetProperty()->SetEdgeColor(0.15, 0.15, 0.15);
    }
    renderer->AddActor(actor);
  }
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->SetFocalPoint(
    0.5 * (bounds[0] + bounds[1]), 0.5 * (bounds[2] + bounds[3]), 0.5 * (bounds[4] + bounds[5]));
  camera->SetPosition(0.5 * (bounds[0] + bounds[1]) + 0.35 * diagonal, 0.5 * (bounds[2] + bounds[3]) - 0.9 * diagonal,
    0.5 * (bounds[4] + bounds[5]) + 1.1 * diagonal);
  camera->SetViewUp(0.0, 0.0, 1.0);
  renderer->ResetCamera(bounds);
  camera->Zoom(1.3);

  vtkNew<vtkRenderWindow> window;
  window->SetOffScreenRendering(1);
  window->SetMultiSamples(0); // deterministic pictures for the regression baselines
  window->SetSize(width, height);
  window->AddRenderer(renderer);
  window->Render();
  vtkNew<vtkWindowToImageFilter> capture;
  capture->SetInput(window);
  capture->ReadFrontBufferOff();
  capture->Update();
  vtkNew<vtkPNGWriter> writer;
  writer->SetFileName(path.c_str());
  writer->SetInputConnection(capture->GetOutputPort());
  writer->Write();
  if (writer->GetErrorCode() != 0)
  {
    throw std::runtime_error("cannot write picture '" + path + "'");
  }
}

} // namespace cmesh
