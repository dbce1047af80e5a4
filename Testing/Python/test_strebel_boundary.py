"""`cmesh strebel` on surfaces with boundary: q = omega^2, omega = dz of the conformal map, written with -o.

- The 3 x 1 rectangle is its own conformal rectangle: z = x + i y, so LeafCoordinate = y, MapCoordinates = (x, y),
  OmegaReal = (1, 0, 0) and OmegaImag = (0, 1, 0) on every triangle, to rounding.
- The planar annulus 1 <= r <= 2 maps onto the flat cylinder of circumference 1 and height log 2 / (2 pi): z =
  theta / (2 pi) + i log(r) / (2 pi), so |Re omega| = |Im omega| = 1 / (2 pi r), the two orthogonal (the map is
  conformal), Im omega radial, and the leaves are the circles r = const.
"""
import json
import math
import os
import subprocess
import sys
import tempfile

from vtkmodules.vtkIOXML import vtkXMLPolyDataReader

data = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "CLI", "Data")
cmesh = os.path.join(os.environ.get("CM_BINARY_DIR", "build"), "bin", "cmesh")
failures = []


def run(name):
    out = os.path.join(tempfile.mkdtemp(), name + ".vtp")
    run = subprocess.run([cmesh, "strebel", os.path.join(data, name + ".obj"), "--json", "-o", out],
                         capture_output=True, text=True)
    if run.returncode != 0:
        print("cmesh strebel %s failed (exit %d): %s" % (name, run.returncode, run.stderr))
        sys.exit(1)
    reader = vtkXMLPolyDataReader()
    reader.SetFileName(out)
    reader.Update()
    return json.loads(run.stdout), reader.GetOutput()


def check(condition, message):
    if not condition:
        failures.append(message)


report, surface = run("rectangle_3x1")
check(report["mode"] == "boundary" and report["domain"] == "disk", "rectangle: mode/domain %s" % report)
check(abs(report["conformal_modulus"] - 3.0) < 1e-9, "rectangle: modulus %g" % report["conformal_modulus"])
check(len(report["poles"]) == 4 and report["zeros"] == [] and report["boundary_formula"]["holds"],
      "rectangle: poles, zeros, formula")
points = surface.GetPoints()
leaf = surface.GetPointData().GetArray("LeafCoordinate")
coordinates = surface.GetPointData().GetArray("MapCoordinates")
worst = 0.0
for i in range(surface.GetNumberOfPoints()):
    x, y, _ = points.GetPoint(i)
    u, v = coordinates.GetTuple2(i)
    worst = max(worst, abs(leaf.GetValue(i) - y), abs(u - x), abs(v - y))
check(worst < 1e-9, "rectangle: map coordinates off (x, y) by %g" % worst)
real = surface.GetCellData().GetArray("OmegaReal")
imag = surface.GetCellData().GetArray("OmegaImag")
worst = 0.0
for c in range(surface.GetNumberOfCells()):
    a, b = real.GetTuple3(c), imag.GetTuple3(c)
    worst = max(worst, abs(a[0] - 1), abs(a[1]), abs(a[2]), abs(b[0]), abs(b[1] - 1), abs(b[2]))
check(worst < 1e-9, "rectangle: omega off dx + i dy by %g" % worst)
print("rectangle 3 x 1: modulus %.12f, omega = dz to %.1e" % (report["conformal_modulus"], worst))

report, surface = run("annulus_1_2")
height = math.log(2.0) / (2.0 * math.pi)
check(report["domain"] == "annulus" and report["poles"] == [] and report["corners"] == [],
      "annulus: domain, poles, corners")
check(abs(report["cylinders"][0]["height"] - height) < 2e-3 and report["cylinders"][0]["circumference"] == 1.0,
      "annulus: cylinder %s, expected height %g" % (report["cylinders"][0], height))
points = surface.GetPoints()
real = surface.GetCellData().GetArray("OmegaReal")
imag = surface.GetCellData().GetArray("OmegaImag")
worst_size, worst_angle, worst_radial = 0.0, 0.0, 0.0
for c in range(surface.GetNumberOfCells()):
    ids = surface.GetCell(c).GetPointIds()
    centre = [sum(points.GetPoint(ids.GetId(k))[d] for k in range(3)) / 3.0 for d in range(3)]
    r = math.hypot(centre[0], centre[1])
    a, b = real.GetTuple3(c), imag.GetTuple3(c)
    size_a, size_b = math.hypot(a[0], a[1]), math.hypot(b[0], b[1])
    worst_size = max(worst_size, abs(size_a * 2 * math.pi * r - 1), abs(size_b * 2 * math.pi * r - 1))
    worst_angle = max(worst_angle, abs(a[0] * b[0] + a[1] * b[1]) / (size_a * size_b))
    worst_radial = max(worst_radial, 1 - abs(b[0] * centre[0] + b[1] * centre[1]) / (size_b * r))
# A coarse mesh (9 rings of 72 vertices): the per-triangle gradients are first-order accurate.
check(worst_size < 0.05, "annulus: |omega| 2 pi r off 1 by %g" % worst_size)
check(worst_angle < 0.05, "annulus: Re and Im omega not orthogonal (cos %g)" % worst_angle)
check(worst_radial < 0.01, "annulus: Im omega not radial (1 - cos %g)" % worst_radial)
print("annulus 1..2: height %.6f (log 2 / 2 pi = %.6f), |omega| 2 pi r within %.3f of 1, cos(Re, Im) <= %.3f"
      % (report["cylinders"][0]["height"], height, worst_size, worst_angle))

if failures:
    print("\n".join(failures))
    sys.exit(1)
