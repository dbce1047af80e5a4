// Offscreen PNG pictures of surfaces, curves and points (VTK rendering). Rendering needs an X server (Debian's
// VTK has no OSMesa/EGL): without one, a render would abort the process, so callers check HaveDisplay() first
// and run under `xvfb-run -a` on headless machines.
#pragma once

#include <vtkSmartPointer.h>

#include <array>
#include <string>
#include <vector>

class vtkPolyData;

namespace cmesh
{

struct PictureLayer
{
  vtkSmartPointer<vtkPolyData> Data;
  std::array<double, 3> Color{ 0.8, 0.8, 0.8 };
  double Opacity = 1.0;
  /// Lines drawn as tubes of this radius (relative to the bounding-box diagonal); 0 draws plain lines.
  double TubeRadius = 0.0;
  /// Vertices (or all points when PointsAsSpheres) drawn as spheres of this radius (relative); 0: none.
  double SphereRadius = 0.0;
  bool PointsAsSpheres = false;
  /// Colour by this point or cell scalar array (name), over [Range[0], Range[1]]; empty: solid Color.
  std::string Scalars;
  std::array<double, 2> Range{ 0.0, 1.0 };
  bool ShowEdges = false;
};

/// Whether an X display is available for rendering.
bool HaveDisplay();

/// Renders the layers from a fixed oblique view fitted to their bounds into a width × height PNG. Throws
/// std::runtime_error when there is no display or the file cannot be written.
void RenderPicture(const std::vector<PictureLayer>& layers, const std::string& path, int width = 800,
  int height = 600);

} // namespace cmesh
