#include "Pictures.h"

#include "CommandLine.h"

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkCellType.h>
#include <vtkDataArray.h>
#include <vtkGlyph3D.h>
#include <vtkIdList.h>
#include <vtkLookupTable.h>
#include <vtkNew.h>
#include <vtkPoints.h>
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
#include <vtkUnstructuredGrid.h>
#include <vtkWindowToImageFilter.h>
#ifdef CM_HAVE_X11
#include <X11/Xlib.h>
#include <vtkXOpenGLRenderWindow.h>
#endif

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <chrono>
#include <stdexcept>
#include <thread>

namespace cmesh
{

bool HaveDisplay()
{
  const char* display = std::getenv("DISPLAY");
  return display && *display;
}

namespace
{

#ifdef CM_HAVE_X11
// The X connection, opened here rather than by VTK: vtkXOpenGLRenderWindow aborts the process when XOpenDisplay
// fails, and a busy X server (Xvfb under parallel tests) can refuse a connection for a moment. So: a few tries
// with growing pauses, then a clear error. Closed after the window that uses it.
struct XConnection
{
  Display* Id = nullptr;
  explicit XConnection(const std::string& path)
  {
    const char* name = std::getenv("DISPLAY");
    int pauseMs = 100;
    for (int attempt = 0; attempt < 6 && !Id; ++attempt)
    {
      if (attempt > 0)
      {
        std::this_thread::sleep_for(std::chrono::milliseconds(pauseMs));
        pauseMs *= 2;
      }
      Id = XOpenDisplay(name);
    }
    if (!Id)
    {
      throw Failure("cannot render '" + path + "': cannot connect to the X display '" +
        std::string(name ? name : "") + "' (6 tries over 3 s); run under xvfb-run -a");
    }
  }
  ~XConnection() { XCloseDisplay(Id); }
  XConnection(const XConnection&) = delete;
  XConnection& operator=(const XConnection&) = delete;
};
#endif

} // namespace

void RenderPicture(const std::vector<PictureLayer>& layers, const std::string& path, int width, int height,
  const PictureView& view)
{
  if (!HaveDisplay())
  {
    throw Failure("cannot render '" + path + "': no X display (DISPLAY is unset); run under xvfb-run -a");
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
  bool translucent = false;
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
      if (!layer.ColorStops.empty())
      {
        vtkNew<vtkLookupTable> table;
        const int n = 256;
        table->SetNumberOfTableValues(n);
        table->SetRange(layer.Range[0], layer.Range[1]);
        const auto& stops = layer.ColorStops;
        for (int i = 0; i < n; ++i)
        {
          const double t = i / (n - 1.0);
          size_t s = 0;
          while (s + 2 < stops.size() && t > stops[s + 1][0])
          {
            ++s;
          }
          const auto& lo = stops[s];
          const auto& hi = stops[std::min(s + 1, stops.size() - 1)];
          const double w = hi[0] > lo[0] ? std::clamp((t - lo[0]) / (hi[0] - lo[0]), 0.0, 1.0) : 0.0;
          table->SetTableValue(
            i, lo[1] + w * (hi[1] - lo[1]), lo[2] + w * (hi[2] - lo[2]), lo[3] + w * (hi[3] - lo[3]));
        }
        mapper->SetLookupTable(table);
        mapper->UseLookupTableScalarRangeOff();
      }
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
    translucent = translucent || layer.Opacity < 1.0;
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
  camera->SetPosition(0.5 * (bounds[0] + bounds[1]) + view.Direction[0] * diagonal,
    0.5 * (bounds[2] + bounds[3]) + view.Direction[1] * diagonal,
    0.5 * (bounds[4] + bounds[5]) + view.Direction[2] * diagonal);
  camera->SetViewUp(0.0, 0.0, 1.0);
  renderer->ResetCamera(bounds);
  camera->Zoom(view.Zoom);
  if (translucent)
  {
    // Order-independent compositing of the translucent layers (only then, so opaque pictures stay as they were).
    renderer->SetUseDepthPeeling(1);
    renderer->SetMaximumNumberOfPeels(20);
    renderer->SetOcclusionRatio(0.0);
  }

#ifdef CM_HAVE_X11
  const XConnection display(path); // outlives the window below
#endif
  vtkNew<vtkRenderWindow> window;
#ifdef CM_HAVE_X11
  if (auto* xwindow = vtkXOpenGLRenderWindow::SafeDownCast(window))
  {
    xwindow->SetDisplayId(display.Id);
  }
#endif
  window->SetOffScreenRendering(1);
  window->SetMultiSamples(0); // deterministic pictures for the regression baselines
  if (translucent)
  {
    window->SetAlphaBitPlanes(1);
  }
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

namespace
{

// The faces of VTK's hexahedron (outward for a positively oriented hex).
constexpr int HexFaces[6][4] = { { 0, 4, 7, 3 }, { 1, 2, 6, 5 }, { 0, 1, 5, 4 }, { 3, 7, 6, 2 }, { 0, 3, 2, 1 },
  { 4, 5, 6, 7 } };

struct HexFace
{
  std::array<vtkIdType, 4> Key; // sorted vertex ids
  vtkIdType Cell;
  int Face;
};

// Hexes with a vertex on the side of the plane (origin, normal) the normal points to (or on the plane).
std::vector<char> KeptHexes(vtkUnstructuredGrid* hexes, const double origin[3], const double normal[3])
{
  std::vector<char> keep(hexes->GetNumberOfCells(), 0);
  vtkNew<vtkIdList> ids;
  for (vtkIdType c = 0; c < hexes->GetNumberOfCells(); ++c)
  {
    if (hexes->GetCellType(c) != VTK_HEXAHEDRON)
    {
      continue;
    }
    hexes->GetCellPoints(c, ids);
    for (vtkIdType i = 0; i < ids->GetNumberOfIds() && !keep[c]; ++i)
    {
      double x[3];
      hexes->GetPoint(ids->GetId(i), x);
      keep[c] = (x[0] - origin[0]) * normal[0] + (x[1] - origin[1]) * normal[1] + (x[2] - origin[2]) * normal[2] >= 0.0;
    }
  }
  return keep;
}

// The faces of the hexes in `keep` that no other hex in `keep` shares, as polygons over compacted points, with the
// cell data of their hex.
vtkSmartPointer<vtkPolyData> UnsharedFaces(vtkUnstructuredGrid* hexes, const std::vector<char>& keep)
{
  std::vector<HexFace> faces;
  vtkNew<vtkIdList> ids;
  for (vtkIdType c = 0; c < hexes->GetNumberOfCells(); ++c)
  {
    if (!keep[c])
    {
      continue;
    }
    hexes->GetCellPoints(c, ids);
    for (int f = 0; f < 6; ++f)
    {
      HexFace face{ {}, c, f };
      for (int i = 0; i < 4; ++i)
      {
        face.Key[i] = ids->GetId(HexFaces[f][i]);
      }
      std::sort(face.Key.begin(), face.Key.end());
      faces.push_back(face);
    }
  }
  std::sort(faces.begin(), faces.end(), [](const HexFace& a, const HexFace& b) {
    return a.Key != b.Key ? a.Key < b.Key : a.Cell != b.Cell ? a.Cell < b.Cell : a.Face < b.Face;
  });
  std::vector<const HexFace*> unshared;
  for (size_t i = 0; i < faces.size();)
  {
    size_t j = i + 1;
    while (j < faces.size() && faces[j].Key == faces[i].Key)
    {
      ++j;
    }
    if (j == i + 1)
    {
      unshared.push_back(&faces[i]);
    }
    i = j;
  }
  // Output in hex order, so the picture does not depend on the sort of the keys.
  std::sort(unshared.begin(), unshared.end(), [](const HexFace* a, const HexFace* b) {
    return a->Cell != b->Cell ? a->Cell < b->Cell : a->Face < b->Face;
  });

  auto output = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  vtkNew<vtkCellArray> polys;
  std::vector<vtkIdType> newId(hexes->GetNumberOfPoints(), -1);
  output->GetCellData()->CopyAllocate(hexes->GetCellData(), static_cast<vtkIdType>(unshared.size()));
  for (const HexFace* face : unshared)
  {
    hexes->GetCellPoints(face->Cell, ids);
    vtkIdType quad[4];
    for (int i = 0; i < 4; ++i)
    {
      const vtkIdType v = ids->GetId(HexFaces[face->Face][i]);
      if (newId[v] < 0)
      {
        newId[v] = points->InsertNextPoint(hexes->GetPoint(v));
      }
      quad[i] = newId[v];
    }
    const vtkIdType id = polys->InsertNextCell(4, quad);
    output->GetCellData()->CopyData(hexes->GetCellData(), face->Cell, id);
  }
  output->SetPoints(points);
  output->SetPolys(polys);
  return output;
}

// The polylines of `lines` whose cell array `name` is (or is not) 1, over the same points.
vtkSmartPointer<vtkPolyData> SelectLines(vtkPolyData* lines, const char* name, bool selected)
{
  auto output = vtkSmartPointer<vtkPolyData>::New();
  output->SetPoints(lines->GetPoints());
  vtkNew<vtkCellArray> cells;
  vtkDataArray* flag = lines->GetCellData()->GetArray(name);
  vtkNew<vtkIdList> ids;
  for (vtkIdType c = 0; c < lines->GetNumberOfCells(); ++c)
  {
    const bool on = flag && flag->GetComponent(c, 0) == 1.0;
    if (on == selected)
    {
      lines->GetCellPoints(c, ids);
      cells->InsertNextCell(ids);
    }
  }
  output->SetLines(cells);
  return output;
}

} // namespace

vtkSmartPointer<vtkPolyData> ClipHexMesh(vtkUnstructuredGrid* hexes, const double origin[3], const double normal[3])
{
  return UnsharedFaces(hexes, KeptHexes(hexes, origin, normal));
}

void RenderHexPicture(vtkUnstructuredGrid* hexes, const std::string& path, int width, int height)
{
  double bounds[6];
  hexes->GetBounds(bounds);
  const double centre[3] = { 0.5 * (bounds[0] + bounds[1]), 0.5 * (bounds[2] + bounds[3]),
    0.5 * (bounds[4] + bounds[5]) };
  const double normal[3] = { 0.0, 1.0, 0.0 };
  std::vector<PictureLayer> layers(1);
  layers[0].Data = ClipHexMesh(hexes, centre, normal);
  layers[0].Scalars = "ScaledJacobian";
  layers[0].Range = { 0.0, 1.0 };
  layers[0].ColorStops = { { 0.0, 0.8, 0.05, 0.05 }, { 0.5, 1.0, 0.65, 0.15 }, { 1.0, 0.72, 0.84, 1.0 } };
  layers[0].ShowEdges = true;
  PictureView view;
  view.Direction = { 0.15, -1.0, 0.4 };
  view.Zoom = 1.25;
  RenderPicture(layers, path, width, height, view);
}

void RenderQuadPicture(vtkPolyData* quads, const std::vector<vtkIdType>& marked, const std::string& path, int width,
  int height)
{
  std::vector<PictureLayer> layers(2);
  layers[0].Data = quads;
  layers[0].Color = { 0.92, 0.9, 0.8 };
  layers[0].ShowEdges = true;
  auto markedPoints = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> points;
  for (vtkIdType p : marked)
  {
    points->InsertNextPoint(quads->GetPoint(p));
  }
  markedPoints->SetPoints(points);
  layers[1].Data = markedPoints;
  layers[1].SphereRadius = 0.012;
  layers[1].Color = { 0.85, 0.1, 0.1 };
  RenderPicture(layers, path, width, height);
}

void RenderHandlesPicture(vtkPolyData* surface, vtkPolyData* handleLoops, const std::string& path, int width,
  int height)
{
  std::vector<PictureLayer> layers(3);
  layers[0].Data = surface;
  layers[0].Color = { 0.75, 0.78, 0.85 };
  layers[0].Opacity = 0.35;
  layers[0].ShowEdges = true;
  layers[1].Data = SelectLines(handleLoops, "Witness", false);
  layers[1].Color = { 0.1, 0.3, 0.9 };
  layers[1].TubeRadius = 0.004;
  layers[2].Data = SelectLines(handleLoops, "Witness", true);
  layers[2].Color = { 0.85, 0.1, 0.1 };
  layers[2].TubeRadius = 0.007;
  auto witnessPoints = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> points;
  vtkDataArray* onWitness = surface->GetPointData()->GetArray("OnWitness");
  for (vtkIdType v = 0; onWitness && v < surface->GetNumberOfPoints(); ++v)
  {
    if (onWitness->GetComponent(v, 0) == 1.0)
    {
      points->InsertNextPoint(surface->GetPoint(v));
    }
  }
  witnessPoints->SetPoints(points);
  PictureLayer marks;
  marks.Data = witnessPoints;
  marks.Color = { 0.6, 0.0, 0.0 };
  marks.SphereRadius = 0.012;
  layers.push_back(marks);
  RenderPicture(layers, path, width, height);
}

std::array<int, 2> ParsePictureSize(const std::string& text)
{
  const size_t x = text.find('x');
  int size[2] = { 0, 0 };
  bool ok = x != std::string::npos && x > 0 && x + 1 < text.size() &&
    text.find_first_not_of("0123456789x") == std::string::npos && text.find('x', x + 1) == std::string::npos;
  if (ok)
  {
    size[0] = std::atoi(text.substr(0, x).c_str());
    size[1] = std::atoi(text.substr(x + 1).c_str());
    ok = size[0] >= 16 && size[1] >= 16 && size[0] <= 8192 && size[1] <= 8192;
  }
  if (!ok)
  {
    throw BadInput("--png-size must be WIDTHxHEIGHT in pixels (16 to 8192), e.g. 400x300, got '" + text + "'");
  }
  return { size[0], size[1] };
}

} // namespace cmesh
