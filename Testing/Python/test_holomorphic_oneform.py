"""vtkHolomorphicOneForm in a Python VTK pipeline: Riemann matrix of a generated genus-2 surface."""
import sys

import numpy as np

import conformalmeshing as cm

source = cm.vtkGenusSurfaceSource()
source.SetGenus(2)
source.SetResolution(40)

forms = cm.vtkHolomorphicOneForm()
forms.SetInputConnection(source.GetOutputPort())
forms.Update()

out = forms.GetOutput()
genus = out.GetFieldData().GetArray("Genus").GetValue(0)
assert genus == 2, genus
omega_array = out.GetFieldData().GetArray("RiemannMatrix")
values = np.array([omega_array.GetTuple2(i) for i in range(omega_array.GetNumberOfTuples())])
omega = (values[:, 0] + 1j * values[:, 1]).reshape(genus, genus)
symmetry = np.abs(omega - omega.T).max() / np.abs(omega).max()
eigenvalues = np.linalg.eigvalsh(0.5 * (omega.imag + omega.imag.T))
print("Omega =", omega, "symmetry error", symmetry, "Im eigenvalues", eigenvalues)
assert symmetry < 1e-5, symmetry
assert eigenvalues.min() > 0, eigenvalues
# A normalised basis: the a-periods are the identity.
a_array = out.GetFieldData().GetArray("PeriodMatrixA")
a = np.array([a_array.GetTuple2(i) for i in range(a_array.GetNumberOfTuples())])
assert np.abs(a[:, 0] - np.eye(genus).ravel()).max() < 1e-9 and np.abs(a[:, 1]).max() < 1e-9
# Per-cell form vectors and per-point zero orders; zeros of each form total 2g - 2.
assert out.GetCellData().GetArray("HolomorphicFormReal").GetNumberOfComponents() == 3
zeros = out.GetFieldData().GetArray("Zeros")
orders = {}
for i in range(zeros.GetNumberOfTuples()):
    form, vertex, order = zeros.GetTuple3(i)
    orders[form] = orders.get(form, 0) + order
assert orders == {0.0: 2, 1.0: 2}, orders
# Output 1: 2g canonical cycles.
assert forms.GetOutput(1).GetNumberOfLines() == 4
print("ok")
sys.exit(0)
