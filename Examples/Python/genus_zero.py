"""Genus 0: spherical conformal map, the box-type (cube-map) quad mesh, and the padded hex mesh of the ball.

    python3 genus_zero.py [SURFACE] [QUADS]     (default: a generated ellipsoid, 6000 quads)

Writes sphere.vtp (the input with SphereCoordinates / ConformalDistortion), quads.vtp and hexes.vtu (its boundary
is quads.vtp's quads; cell data ScaledJacobian). Run with Debian's
/usr/bin/python3 (or pvpython) and PYTHONPATH pointing at the build's site-packages."""
import sys

import conformalmeshing as cm
from vtkmodules.vtkFiltersSources import vtkSphereSource
from vtkmodules.vtkFiltersCore import vtkTriangleFilter
from vtkmodules.vtkCommonTransforms import vtkTransform
from vtkmodules.vtkFiltersGeneral import vtkTransformPolyDataFilter
from vtkmodules.vtkIOXML import vtkXMLPolyDataWriter, vtkXMLUnstructuredGridWriter

if len(sys.argv) > 1:
    surface = cm.read(sys.argv[1])
else:
    # Keep references to every upstream algorithm (VTK crashes on temporaries).
    sphere = vtkSphereSource()
    sphere.SetThetaResolution(120)
    sphere.SetPhiResolution(60)
    transform = vtkTransform()
    transform.Scale(3.0, 2.0, 1.0)
    scaled = vtkTransformPolyDataFilter()
    scaled.SetTransform(transform)
    scaled.SetInputConnection(sphere.GetOutputPort())
    triangles = vtkTriangleFilter()
    triangles.SetInputConnection(scaled.GetOutputPort())
    triangles.Update()
    surface = triangles.GetOutput()
quads_wanted = int(sys.argv[2]) if len(sys.argv) > 2 else 6000

spherical = cm.vtkSphericalConformalMap()
spherical.SetInputData(surface)
spherical.Update()
fields = spherical.GetOutput().GetFieldData()
print("bijective:", int(fields.GetArray("Bijective").GetValue(0)),
      "mean conformal distortion: %.4f" % fields.GetArray("MeanConformalDistortion").GetValue(0))

cube = cm.vtkQuadFromCubeMap()
cube.SetInputConnection(spherical.GetOutputPort())  # uses its SphereCoordinates
cube.SetTargetQuadCount(quads_wanted)
cube.Update()
quads = cube.GetOutput()
fields = quads.GetFieldData()
counts = fields.GetArray("Counts")
print("counts:", [int(counts.GetComponent(0, k)) for k in range(3)],
      "quads:", quads.GetNumberOfCells(),
      "irregular vertices:", int(fields.GetArray("IrregularVertices").GetValue(0)),
      "min scaled Jacobian: %.3f" % fields.GetArray("MinScaledJacobian").GetValue(0),
      "Hausdorff: %.2f%%" % (100 * fields.GetArray("HausdorffRelative").GetValue(0)))

for data, name in ((spherical.GetOutput(), "sphere.vtp"), (quads, "quads.vtp")):
    writer = vtkXMLPolyDataWriter()
    writer.SetFileName(name)
    writer.SetInputData(data)
    writer.Write()

# The solid: the n_x x n_y x n_z lattice mapped into it by a harmonic map onto the unit ball, one padding layer.
ball = cm.vtkBallHexMesh()
ball.SetInputData(surface)
ball.SetTargetQuadCount(quads_wanted)
ball.Update()
hexes = ball.GetOutput()
fields = hexes.GetFieldData()
print("hexes:", hexes.GetNumberOfCells(),
      "inverted:", int(fields.GetArray("InvertedHexes").GetValue(0)),
      "scaled Jacobian min %.3f mean %.3f" % (fields.GetArray("MinScaledJacobian").GetValue(0),
                                              fields.GetArray("MeanScaledJacobian").GetValue(0)),
      "volume %.4f (quads enclose %.4f)" % (fields.GetArray("Volume").GetValue(0),
                                            fields.GetArray("EnclosedVolume").GetValue(0)))
writer = vtkXMLUnstructuredGridWriter()
writer.SetFileName("hexes.vtu")
writer.SetInputData(hexes)
writer.Write()
