"""cmesh convert writes Exodus II that VTK's Exodus reader reads back with the same points and cells."""
import os
import subprocess
import sys
import tempfile

from vtkmodules.vtkIOExodus import vtkExodusIIReader

cmesh = os.path.join(os.environ["CM_BINARY_DIR"], "bin", "cmesh")
data = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "CLI", "Data")
folder = tempfile.mkdtemp()
for name, points, cells in (("two_hexes.vtk", 12, 2), ("cube_quads.off", 8, 6)):
    out = os.path.join(folder, name + ".exo")
    subprocess.run([cmesh, "convert", os.path.join(data, name), out], check=True)
    reader = vtkExodusIIReader()
    reader.SetFileName(out)
    reader.UpdateInformation()
    reader.SetAllArrayStatus(reader.ELEM_BLOCK, 1)
    reader.Update()
    block = reader.GetOutput().GetBlock(0).GetBlock(0)
    assert block.GetNumberOfPoints() == points and block.GetNumberOfCells() == cells, (
        name, block.GetNumberOfPoints(), block.GetNumberOfCells())
print("ok")
sys.exit(0)
