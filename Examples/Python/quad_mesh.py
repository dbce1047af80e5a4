"""Structured quad mesh of a closed surface from the foliation of a Strebel differential (vtkStrebelDifferential,
then vtkQuadFromFoliation on its output).

    python3 quad_mesh.py [SURFACE] [OUT.vtu]     (default: a generated genus-2 surface; no file written)

Run with Debian's /usr/bin/python3 (or pvpython) and PYTHONPATH pointing at the build's site-packages."""
import sys

import conformalmeshing as cm
from vtkmodules.vtkIOXML import vtkXMLUnstructuredGridWriter
from vtkmodules.vtkFiltersCore import vtkAppendFilter

if len(sys.argv) > 1:
    surface = cm.read(sys.argv[1])
else:
    source = cm.vtkGenusSurfaceSource()
    source.SetGenus(2)
    source.SetResolution(40)
    source.Update()
    surface = source.GetOutput()

# The foliation: meridian leaves (each bounds a disk inside the solid the surface encloses). Its output 0 carries
# h and *h per edge (FoliationH, FoliationStarH), which the quad filter uses instead of recomputing the forms.
strebel = cm.vtkStrebelDifferential()
strebel.SetInputData(surface)
strebel.SetCohomologyClassToMeridians()
strebel.FallBackToTreeCotreeOn()      # a surface that bounds no solid: the tree-cotree class, with a warning
strebel.SetLeavesPerUnit(0)           # no foliation picture needed
strebel.Update()

quads = cm.vtkQuadFromFoliation()
quads.SetInputConnection(strebel.GetOutputPort(0))
quads.SetTargetQuadCount(2000)
quads.Update()
mesh = quads.GetOutput(0)
if mesh.GetNumberOfCells() == 0:
    sys.exit("no quad mesh (see the error above)")

valence = mesh.GetPointData().GetArray("Valence")
histogram = {}
for i in range(mesh.GetNumberOfPoints()):
    histogram[valence.GetValue(i)] = histogram.get(valence.GetValue(i), 0) + 1
fields = mesh.GetFieldData()
print("quads", mesh.GetNumberOfCells(), "valences", dict(sorted(histogram.items())))
print("Gauss-Bonnet residual", fields.GetArray("GaussBonnetResidual").GetValue(0),
      "min scaled Jacobian", fields.GetArray("MinScaledJacobian").GetValue(0),
      "foliation from", fields.GetAbstractArray("FoliationSource").GetValue(0))
# Singular vertices only at the zeros of omega: valence 8 for each simple zero, 2g - 2 of them.
assert fields.GetArray("GaussBonnetResidual").GetValue(0) == 0
if len(sys.argv) > 2:
    grid = vtkAppendFilter()
    grid.AddInputData(mesh)
    writer = vtkXMLUnstructuredGridWriter()
    writer.SetFileName(sys.argv[2])
    writer.SetInputConnection(grid.GetOutputPort())
    writer.Write()
