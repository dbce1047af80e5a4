"""Period (Riemann) matrix of a closed surface.

    python3 period_matrix.py [SURFACE]     (default: a generated genus-2 surface)

Run with Debian's /usr/bin/python3 (or pvpython) and PYTHONPATH pointing at the build's site-packages."""
import sys

import numpy as np

import conformalmeshing as cm

if len(sys.argv) > 1:
    surface = cm.read(sys.argv[1])
else:
    source = cm.vtkGenusSurfaceSource()
    source.SetGenus(2)
    source.Update()
    surface = source.GetOutput()

forms = cm.vtkHolomorphicOneForm()
forms.SetInputData(surface)
forms.Update()
if forms.GetGenus() < 1:
    sys.exit("the surface could not be processed (see the error above)")

fields = forms.GetOutput().GetFieldData()
g = forms.GetGenus()
values = fields.GetArray("RiemannMatrix")
omega = np.array([complex(*values.GetTuple2(i)) for i in range(g * g)]).reshape(g, g)
np.set_printoptions(precision=6, suppress=True)
print("genus", g)
print("Riemann matrix Omega (a-periods normalised to the identity):")
print(omega)
print("symmetry error", fields.GetArray("SymmetryError").GetValue(0))
print("eigenvalues of Im Omega", np.linalg.eigvalsh(omega.imag))
if g == 1:
    print("tau", complex(*fields.GetArray("Tau").GetTuple2(0)))
