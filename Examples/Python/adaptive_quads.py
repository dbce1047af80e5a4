"""Quads whose singular vertices are cones placed where the surface needs its resolution to change.

    python3 adaptive_quads.py [SURFACE] [QUADS]     (default: a generated genus-2 surface, 1500 quads)

vtkQuadFromConeMetric places the cones (or takes the input's ConeValence point array, e.g. vtkConeMetric's
output), computes the seamless integer grid map of their flat metric and reads the quads off it: every irregular
vertex is a cone of its valence. Output 1 holds the cones, output 2 the T-mesh patch layout (the motorcycle graph
traced from the cones; the quads get cell data PatchId). Writes adaptive_quads.vtp and adaptive_layout.vtp.
Run with Debian's /usr/bin/python3 (or pvpython) and PYTHONPATH pointing at the build's site-packages."""
import sys

import conformalmeshing as cm
from vtkmodules.vtkIOXML import vtkXMLPolyDataWriter


def generated(genus):
    source = cm.vtkGenusSurfaceSource()
    source.SetGenus(genus)
    source.SetResolution(40)
    source.Update()
    return source.GetOutput()


surface = cm.read(sys.argv[1]) if len(sys.argv) > 1 else generated(2)

quads = cm.vtkQuadFromConeMetric()
quads.SetInputData(surface)
quads.SetTargetQuadCount(int(sys.argv[2]) if len(sys.argv) > 2 else 1500)
quads.Update()
out = quads.GetOutput(0)
if out.GetNumberOfCells() == 0:
    sys.exit("no quad mesh (see the error above)")
fd = out.GetFieldData()
cones = quads.GetOutput(1)
valence = cones.GetPointData().GetArray("Valence")
print("%d quads, %d cones (valences %s), %d irregular vertices"
      % (out.GetNumberOfCells(), cones.GetNumberOfPoints(),
         sorted(int(valence.GetValue(i)) for i in range(valence.GetNumberOfTuples())),
         int(fd.GetArray("IrregularVertices").GetValue(0))))
print("Hausdorff distance %.2f%% of the diagonal, min scaled Jacobian %.2f"
      % (100 * fd.GetArray("HausdorffRelative").GetValue(0), fd.GetArray("MinScaledJacobian").GetValue(0)))
layout = quads.GetOutput(2)
print("T-mesh layout: %d traces, %d patches (%d rectangles), %d T-junctions"
      % (layout.GetNumberOfCells(), int(fd.GetArray("Patches").GetValue(0)),
         int(fd.GetArray("RectangularPatches").GetValue(0)), int(fd.GetArray("TJunctions").GetValue(0))))
# Every irregular vertex is a cone and Gauss-Bonnet holds exactly on the quads; the traces cut them into rectangles.
assert fd.GetArray("IrregularVertices").GetValue(0) == cones.GetNumberOfPoints()
assert fd.GetArray("GaussBonnetResidual").GetValue(0) == 0 and fd.GetArray("ClosedManifold").GetValue(0) == 1
assert fd.GetArray("RectangularPatches").GetValue(0) == fd.GetArray("Patches").GetValue(0)
for data, name in ((out, "adaptive_quads.vtp"), (layout, "adaptive_layout.vtp")):
    writer = vtkXMLPolyDataWriter()
    writer.SetFileName(name)
    writer.SetInputData(data)
    writer.Write()
