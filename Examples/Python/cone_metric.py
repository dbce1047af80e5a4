"""Cone singularities for a quad mesh: place them, or check a divisor of your own.

    python3 cone_metric.py [SURFACE]     (default: a generated genus-2 surface)

Places cones (Gauss-Bonnet ones, valence-3/5 pairs where the area factor spreads, Abel-Jacobi moves), then shows
that a single valence-3/5 pair on a torus is refused: no quad mesh has those singularities (seed 001).
Run with Debian's /usr/bin/python3 (or pvpython) and PYTHONPATH pointing at the build's site-packages."""
import math
import sys

import conformalmeshing as cm



def generated(genus):
    source = cm.vtkGenusSurfaceSource()
    source.SetGenus(genus)
    source.SetResolution(30)
    source.Update()
    return source.GetOutput()


surface = cm.read(sys.argv[1]) if len(sys.argv) > 1 else generated(2)

placed = cm.vtkConeMetric()
placed.SetInputData(surface)
placed.PlaceConesOn()
placed.Update()
out = placed.GetOutput()
if out.GetNumberOfPoints() == 0:
    sys.exit("the surface could not be processed (see the error above)")
fd = out.GetFieldData()
valence = out.GetPointData().GetArray("ConeValence")
cones = [(i, int(valence.GetValue(i))) for i in range(valence.GetNumberOfTuples()) if valence.GetValue(i) != 4]
print("placed cones (point, valence):", cones)
print("Gauss-Bonnet index", int(fd.GetArray("DivisorIndex").GetValue(0)), "angle error",
      fd.GetArray("CurvatureError").GetValue(0))
assert fd.GetArray("CurvatureError").GetValue(0) < 1e-9
if fd.GetArray("MaxHolonomyDeviation"):
    print("largest holonomy off a quarter turn (rad):", fd.GetArray("MaxHolonomyDeviation").GetValue(0))

# A torus with one valence-3 and one valence-5 vertex: refused, the loop named.
torus = generated(1)
pair = cm.vtkConeMetric()
pair.SetInputData(torus)
pair.AddCone(0, 3)
pair.AddCone(torus.GetNumberOfPoints() // 2, 5)
pair.RequireQuadHolonomyOff()  # keep the metric to look at it; on, the filter refuses the divisor
pair.Update()
pfd = pair.GetOutput().GetFieldData()
rotation = pfd.GetArray("MaxHolonomyDeviation").GetValue(0)
print("torus 3/5 pair: holonomy %.4f rad off a quarter turn, Abel-Jacobi residual %.4f"
      % (rotation, pfd.GetArray("AbelJacobiResidual").GetValue(0)))
assert rotation > 1e-3 and rotation <= math.pi / 4
