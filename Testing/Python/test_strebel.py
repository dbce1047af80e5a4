"""vtkStrebelDifferential in a Python VTK pipeline: closed leaves (the leaf coordinate is continuous mod 1),
2g - 2 zeros and the cylinder decomposition of a generated genus-2 surface; meridians on a torus of revolution are
the small circles; a sphere is a clear error."""
import math
import sys

import numpy as np
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkCommonCore import vtkCommand, vtkPoints
from vtkmodules.vtkCommonDataModel import vtkCellArray, vtkPolyData
from vtkmodules.vtkFiltersSources import vtkSphereSource

import conformalmeshing as cm


def field(data, name):
    array = data.GetFieldData().GetAbstractArray(name)
    assert array is not None, name
    return array


def values(data, name):
    return vtk_to_numpy(field(data, name))


def triangles(poly):
    cells = vtk_to_numpy(poly.GetPolys().GetConnectivityArray()).reshape(-1, 3)
    return cells


def continuity_defect(out):
    """max over triangle edges of |s(b) - s(a) - Im(omega) . (p_b - p_a) - round(...)|."""
    s = vtk_to_numpy(out.GetPointData().GetArray("LeafCoordinate"))
    imag = vtk_to_numpy(out.GetCellData().GetArray("OmegaImag"))
    points = vtk_to_numpy(out.GetPoints().GetData()).astype(np.float64)
    tris = triangles(out)
    worst = 0.0
    for k in range(3):
        a, b = tris[:, k], tris[:, (k + 1) % 3]
        jump = s[b] - s[a] - np.einsum("ij,ij->i", imag, points[b] - points[a])
        worst = max(worst, np.abs(jump - np.round(jump)).max())
    return worst


# --- Generated genus 2, the meridian class (default) ------------------------------------------------------------
source = cm.vtkGenusSurfaceSource()
source.SetGenus(2)
source.SetResolution(30)
strebel = cm.vtkStrebelDifferential()
strebel.SetInputConnection(source.GetOutputPort())
strebel.SetScale(10.0)
strebel.Update()
out = strebel.GetOutput(0)
assert strebel.GetGenus() == 2
assert field(out, "StrebelClass").GetValue(0) == "meridians"
assert field(out, "CycleBasis").GetValue(0) == "solid"
assert list(values(out, "Periods")) == [0, 0, 1, 1], values(out, "Periods")
s = vtk_to_numpy(out.GetPointData().GetArray("LeafCoordinate"))
assert s.min() >= 0.0 and s.max() < 1.0
defect = continuity_defect(out)
print("genus 2: continuity defect", defect)
assert defect < 1e-9, defect
zeros = values(out, "Zeros").reshape(-1, 3)
print("zeros (vertex, order of omega, order of Phi):", zeros.tolist())
assert zeros[:, 1].sum() == 2 and zeros[:, 2].sum() == 4, zeros
assert int(values(out, "ZeroCount")[0]) == len(zeros)
order = vtk_to_numpy(out.GetPointData().GetArray("ZeroOrder"))
assert order.sum() == 2 and set(np.nonzero(order)[0]) == set(zeros[:, 0])
n = int(values(out, "NumberOfCylinders")[0])
heights = values(out, "CylinderHeights")
areas = values(out, "CylinderAreas")
circumferences = values(out, "CylinderCircumferences")
star = values(out, "CylinderStarPeriods")
total = values(out, "TotalArea")[0]
print("cylinders", n, "heights", heights, "circumferences", circumferences, "star periods", star)
assert 1 <= n <= 3 and strebel.GetNumberOfCylinders() == n
assert (heights > 0).all() and (heights <= 10.0 + 1e-9).all()  # x Scale
assert abs(areas.sum() - total) < 1e-9 * total
assert np.allclose(areas, heights * circumferences, rtol=1e-12)
assert np.allclose(star, circumferences, rtol=5e-3)
cylinder = vtk_to_numpy(out.GetCellData().GetArray("Cylinder"))
assert cylinder.min() == 0 and cylinder.max() == n - 1
# Outputs 1-3: critical graph, foliation picture (both families), the 2g canonical cycles.
assert strebel.GetOutput(1).GetNumberOfLines() > 0
kinds = vtk_to_numpy(strebel.GetOutput(2).GetCellData().GetArray("Kind"))
assert (kinds == 1).any() and (kinds == 2).any()
assert strebel.GetOutput(3).GetNumberOfLines() == 4
bounds = vtk_to_numpy(strebel.GetOutput(3).GetCellData().GetArray("CycleBounds"))
assert list(bounds) == [1, 1, 2, 2], bounds

# --- Torus of revolution: meridian leaves are the small circles ------------------------------------------------
R, r, nu, nv = 3.0, 1.0, 48, 24
points = vtkPoints()
points.SetDataTypeToDouble()  # exact grid symmetry: float coordinates would break it at the 1e-8 level
for i in range(nu):
    for j in range(nv):
        u, v = 2 * math.pi * i / nu, 2 * math.pi * j / nv
        points.InsertNextPoint((R + r * math.cos(v)) * math.cos(u), (R + r * math.cos(v)) * math.sin(u), r * math.sin(v))
polys = vtkCellArray()
ident = lambda i, j: (i % nu) * nv + (j % nv)  # noqa: E731
for i in range(nu):
    for j in range(nv):
        polys.InsertNextCell(3, [ident(i, j), ident(i + 1, j), ident(i + 1, j + 1)])
        polys.InsertNextCell(3, [ident(i, j), ident(i + 1, j + 1), ident(i, j + 1)])
torus = vtkPolyData()
torus.SetPoints(points)
torus.SetPolys(polys)
meridians = cm.vtkStrebelDifferential()
meridians.SetInputData(torus)
meridians.Update()
t = meridians.GetOutput(0)
s = vtk_to_numpy(t.GetPointData().GetArray("LeafCoordinate")).reshape(nu, nv)
spread = np.abs((s - s[:, :1] + 0.5) % 1.0 - 0.5).max()  # along each small circle i = const
steps = (np.roll(s[:, 0], -1) - s[:, 0] + 0.5) % 1.0 - 0.5  # once around the big circle
print("torus: spread on small circles", spread, "increase around", steps.sum())
assert spread < 1e-9
assert abs(abs(steps.sum()) - 1.0) < 1e-9
assert int(values(t, "NumberOfCylinders")[0]) == 1 and abs(values(t, "CylinderHeights")[0] - 1.0) < 1e-12
assert int(values(t, "ZeroCount")[0]) == 0
exact = r / math.sqrt(R * R - r * r)  # |Phi| length of a meridian
assert abs(values(t, "CylinderCircumferences")[0] - exact) < 3e-3 * exact

# Explicit periods (1, 1): the leaves wind diagonally, so s changes along both kinds of circles.
diagonal = cm.vtkStrebelDifferential()
diagonal.SetInputData(torus)
diagonal.SetCohomologyClassToExplicitPeriods()
diagonal.SetNumberOfPeriods(2)
diagonal.SetPeriod(0, 1)
diagonal.SetPeriod(1, 1)
diagonal.Update()
d = diagonal.GetOutput(0)
assert list(values(d, "Periods")) == [1, 1]
assert continuity_defect(d) < 1e-9

# --- Errors: a sphere, and a wrong number of periods ----------------------------------------------------------
messages = []


def catch(obj, event):
    messages.append(event)


sphere = vtkSphereSource()
bad = cm.vtkStrebelDifferential()
bad.AddObserver(vtkCommand.ErrorEvent, catch)
bad.SetInputConnection(sphere.GetOutputPort())
bad.Update()
assert bad.GetInvalidInput() and bad.GetOutput(0).GetNumberOfPoints() == 0 and bad.GetGenus() == -1
wrong = cm.vtkStrebelDifferential()
wrong.AddObserver(vtkCommand.ErrorEvent, catch)
wrong.SetInputData(torus)
wrong.SetCohomologyClassToExplicitPeriods()
wrong.SetNumberOfPeriods(3)
wrong.Update()
assert wrong.GetInvalidInput() and wrong.GetOutput(0).GetNumberOfPoints() == 0
assert len(messages) >= 2
print("ok")
sys.exit(0)
