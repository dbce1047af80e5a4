"""Boundary-aligned quads of a surface with boundary.

    python3 boundary_quads.py [SURFACE] [QUADS]     (default: a generated plate with two square holes, 1300 quads)

vtkQuadFromBoundaryMap maps a disk onto a rectangle, an annulus onto a flat cylinder, and a genus-0 surface whose
right-angle boundary turns make rectilinear polygons (an L, a frame, a plate with rectangular holes) onto those
polygons; the quads are the unit squares of the lattice, carried back to the surface. Any other surface with boundary
(genus >= 1, or loops that all turn concavely) gets the quads of a symmetric form of its Schottky double (Map
"symmetric_form"), singular exactly at the form's zeros. Every boundary point lies on the input boundary, each input
loop is one quad loop, and the boundary formula
sum_interior (4 - k) + sum_boundary (3 - k) = 4 chi holds. Writes boundary_quads.vtp.
Run with Debian's /usr/bin/python3 (or pvpython) and PYTHONPATH pointing at the build's site-packages."""
import sys

import conformalmeshing as cm
from vtkmodules.vtkCommonCore import vtkPoints
from vtkmodules.vtkCommonDataModel import vtkCellArray, vtkPolyData
from vtkmodules.vtkIOXML import vtkXMLPolyDataWriter


def plate_with_two_holes(k=8):
    """[0, 5] x [0, 3] without the squares [1, 2] x [1, 2] and [3, 4] x [1, 2], cells of 1/k split in two."""
    ids, points, triangles = {}, vtkPoints(), vtkCellArray()

    def point(i, j):
        if (i, j) not in ids:
            ids[(i, j)] = points.InsertNextPoint(i / k, j / k, 0.0)
        return ids[(i, j)]

    for j in range(3 * k):
        for i in range(5 * k):
            x, y = (i + 0.5) / k, (j + 0.5) / k
            if 1 < y < 2 and (1 < x < 2 or 3 < x < 4):
                continue
            a, b, c, d = point(i, j), point(i + 1, j), point(i + 1, j + 1), point(i, j + 1)
            triangles.InsertNextCell(3, (a, b, c))
            triangles.InsertNextCell(3, (a, c, d))
    plate = vtkPolyData()
    plate.SetPoints(points)
    plate.SetPolys(triangles)
    return plate


surface = cm.read(sys.argv[1]) if len(sys.argv) > 1 else plate_with_two_holes()

quads = cm.vtkQuadFromBoundaryMap()
quads.SetInputData(surface)
quads.SetTargetQuadCount(int(sys.argv[2]) if len(sys.argv) > 2 else 1300)
quads.Update()
out = quads.GetOutput()
if out.GetNumberOfCells() == 0:
    sys.exit("no quad mesh (see the error above)")
fd = out.GetFieldData()


def field(name):
    return fd.GetArray(name).GetValue(0)


corners = fd.GetArray("Corners")
valences = sorted(int(corners.GetComponent(c, 1)) for c in range(corners.GetNumberOfTuples()))
print("%d quads onto the %s of the %s domain (%d boundary loops); corners of valence %s"
      % (out.GetNumberOfCells(), fd.GetAbstractArray("Map").GetValue(0), fd.GetAbstractArray("Domain").GetValue(0),
         int(field("BoundaryLoops")), valences))
print("boundary formula: %d = 4 chi = %d; min scaled Jacobian %.3f; Hausdorff distance %.2g of the diagonal"
      % (int(field("BoundaryFormulaSum")), 4 * int(field("EulerCharacteristic")), field("MinScaledJacobian"),
         field("HausdorffRelative")))
assert field("BoundaryFormula") == 1 and field("ClosedBoundaryLoops") == 1
assert field("FoldedQuads") == 0
if fd.GetAbstractArray("Map").GetValue(0) == "symmetric_form":
    assert field("SingularAtZeros") == 1  # the singular vertices are the form's zeros
else:
    assert field("InteriorSingularVertices") == 0
if len(sys.argv) == 1:
    # The plate is planar: its quads are exactly the grid of step 1/10, with 4 convex and 8 reflex corners.
    assert out.GetNumberOfCells() == 1300 and valences == [2] * 4 + [4] * 8
    assert field("MinScaledJacobian") > 1 - 1e-9
writer = vtkXMLPolyDataWriter()
writer.SetFileName("boundary_quads.vtp")
writer.SetInputData(out)
writer.Write()
