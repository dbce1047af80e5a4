"""vtkQuadFromBoundaryMap from Python on a surface with no canonical flat domain: a torus with a round hole
(genus 1, one boundary loop) gets the quads of a symmetric form of its genus-2 Schottky double: the loop one quad
loop on the input boundary, the IMR 2017 formula sum = 4 chi = -4, the singular vertices exactly the form's zeros."""
import math
import sys

import conformalmeshing as cm
from vtkmodules.vtkCommonCore import vtkPoints
from vtkmodules.vtkCommonDataModel import vtkCellArray, vtkPolyData



def torus_with_hole(R=2.0, r=0.8, nu=96, nv=40):
    """The torus of revolution (R, r) on an nu x nv grid, each cell split in two, without the triangles whose
    centroid is within 0.35 of (R + r, 0, 0): a round hole on the outer equator."""
    points, triangles = vtkPoints(), vtkCellArray()
    xyz = []
    for i in range(nu):
        for j in range(nv):
            u, v = 2 * math.pi * i / nu, 2 * math.pi * j / nv
            xyz.append(((R + r * math.cos(v)) * math.cos(u), (R + r * math.cos(v)) * math.sin(u), r * math.sin(v)))
    used = {}
    for i in range(nu):
        for j in range(nv):
            a, b = i * nv + j, ((i + 1) % nu) * nv + j
            c, d = ((i + 1) % nu) * nv + (j + 1) % nv, i * nv + (j + 1) % nv
            for tri in ((a, b, c), (a, c, d)):
                centre = [sum(xyz[t][k] for t in tri) / 3.0 for k in range(3)]
                if math.dist(centre, (R + r, 0.0, 0.0)) < 0.35:
                    continue
                ids = []
                for t in tri:
                    if t not in used:
                        used[t] = points.InsertNextPoint(xyz[t])
                    ids.append(used[t])
                triangles.InsertNextCell(3, ids)
    surface = vtkPolyData()
    surface.SetPoints(points)
    surface.SetPolys(triangles)
    return surface


quads = cm.vtkQuadFromBoundaryMap()
quads.SetInputData(torus_with_hole())
quads.SetTargetQuadCount(2000)
quads.Update()
out = quads.GetOutput()
if out.GetNumberOfCells() == 0:
    sys.exit("no quad mesh")
fd = out.GetFieldData()


def field(name):
    return fd.GetArray(name).GetValue(0)


print("%d quads, map %s, domain %s, double of genus %d, boundary formula %d, Hausdorff %.3g"
      % (out.GetNumberOfCells(), fd.GetAbstractArray("Map").GetValue(0), fd.GetAbstractArray("Domain").GetValue(0),
         int(field("FormsGenus")), int(field("BoundaryFormulaSum")), field("HausdorffRelative")))
assert fd.GetAbstractArray("Map").GetValue(0) == "symmetric_form"
assert fd.GetAbstractArray("Domain").GetValue(0) == "general"
assert int(field("FormsGenus")) == 2 and int(field("BoundaryLoops")) == 1
assert field("BoundaryFormula") == 1 and int(field("BoundaryFormulaSum")) == -4
assert field("ClosedBoundaryLoops") == 1 and field("SingularAtZeros") == 1 and field("FoldedQuads") == 0
assert field("MaxBoundaryDistanceRelative") < 1e-9
# The singular points: interior ones of valence 8 (a simple zero) and boundary ones of valence 5 (a simple zero on
# the loop: 4 quads), with 2 x interior + boundary = 2 genus(double) - 2 = 2 zeros of order 1.
valence = out.GetPointData().GetArray("Valence")
loop = out.GetPointData().GetArray("BoundaryLoop")
interior = sum(1 for p in range(out.GetNumberOfPoints()) if loop.GetValue(p) < 0 and valence.GetValue(p) != 4)
boundary = sum(1 for p in range(out.GetNumberOfPoints()) if loop.GetValue(p) >= 0 and valence.GetValue(p) != 3)
assert 2 * interior + boundary == 2, (interior, boundary)
assert fd.GetArray("FormZeros").GetNumberOfTuples() == interior + boundary
