// Offscreen PNG pictures of surfaces, curves and points (VTK rendering). Rendering needs an X server (Debian's
// VTK has no OSMesa/EGL): without one, a render would abort the process, so callers check HaveDisplay() first
// and run under `xvfb-run -a` on headless machines.
#pragma once

#include <vtkSmartPointer.h>

#include <array>
#include <string>
#include <vector>

class vtkPolyData;
class vtkUnstructuredGrid;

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
  /// With Scalars: the colour map as (value in [0, 1] of Range, r, g, b) stops, interpolated linearly; empty:
  /// VTK's default (red to blue).
  std::vector<std::array<double, 4>> ColorStops;
  bool ShowEdges = false;
};

/// Where the camera looks from: the direction from the focal point (the centre of the layers' bounds) to the
/// camera, z up, then fitted to the bounds and zoomed.
struct PictureView
{
  std::array<double, 3> Direction{ 0.35, -0.9, 1.1 };
  double Zoom = 1.3;
};

/// Whether an X display is available for rendering.
bool HaveDisplay();

/// Renders the layers from a fixed oblique view fitted to their bounds into a width × height PNG. Translucent
/// layers (Opacity < 1) are composited with depth peeling. Throws std::runtime_error when there is no display or
/// the file cannot be written.
void RenderPicture(const std::vector<PictureLayer>& layers, const std::string& path, int width = 800,
  int height = 600, const PictureView& view = PictureView());

/// The hexes of `hexes` that have a vertex on the side of the plane (origin, normal) the normal points to — whole
/// cells, as vtkExtractGeometry with ExtractBoundaryCells keeps them — as the polygons of their faces that no
/// other kept hex shares (the outer boundary and the cut), with the cell data of their hex (e.g.
/// `ScaledJacobian`) and compacted points. Only VTK_HEXAHEDRON cells are used.
vtkSmartPointer<vtkPolyData> ClipHexMesh(vtkUnstructuredGrid* hexes, const double origin[3], const double normal[3]);

/// The hex-mesh picture (`cmesh hex --png`, `cmesh pipeline`'s <name>-hex.png): the hexes clipped by the plane
/// y = centre (whole cells, the half of larger y kept, so the cut through the meridian disks faces the camera),
/// faces coloured by the cell array `ScaledJacobian` over [0, 1] (red 0, orange 0.5, pale blue 1), edges drawn.
/// Throws std::runtime_error as RenderPicture.
void RenderHexPicture(vtkUnstructuredGrid* hexes, const std::string& path, int width = 800, int height = 600);
/// A quad mesh with its edges, the points `marked` (e.g. its singular vertices) as red spheres.
void RenderQuadPicture(vtkPolyData* quads, const std::vector<vtkIdType>& marked, const std::string& path,
  int width = 800, int height = 600);

/// The hex-existence picture (`cmesh hexcheck --png`, `cmesh pipeline`'s <name>-handles.png): the quad surface
/// (vtkHexExistenceCheck output 0) semi-transparent with its edges, the handle loops (output 1) as blue tubes, the
/// witness loop (cell data `Witness` = 1) as a thicker red tube with its vertices (point data `OnWitness` of
/// output 0) as red spheres. Throws std::runtime_error as RenderPicture.
void RenderHandlesPicture(vtkPolyData* surface, vtkPolyData* handleLoops, const std::string& path, int width = 800,
  int height = 600);

/// "WxH" (e.g. 400x300) of the --png-size options; throws BadInput otherwise.
std::array<int, 2> ParsePictureSize(const std::string& text);

} // namespace cmesh
