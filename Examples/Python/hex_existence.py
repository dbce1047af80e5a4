"""Does a hex mesh with exactly this quad boundary exist? (Erickson 2014)

    python3 hex_existence.py [QUADS]     (default: the two embeddings of Mitchell's 3x4 torus grid)

Run with Debian's /usr/bin/python3 (or pvpython) and PYTHONPATH pointing at the build's site-packages."""
import math
import sys

import conformalmeshing as cm
from vtkmodules.vtkCommonCore import vtkPoints
from vtkmodules.vtkCommonDataModel import vtkCellArray, vtkPolyData


def torus_grid(around, section, polygon):
    """A quad grid of `around` x `section` quads on a tube whose cross-section is a regular `polygon`-gon
    (section must be `polygon`: one quad per side) swept around the z axis."""
    points = vtkPoints()
    for i in range(around):
        a = 2 * math.pi * i / around
        for j in range(section):
            b = 2 * math.pi * j / section
            r = 2.0 + 0.8 * math.cos(b)
            points.InsertNextPoint(r * math.cos(a), r * math.sin(a), 0.8 * math.sin(b))
    cells = vtkCellArray()
    for i in range(around):
        for j in range(section):
            ids = [i * section + j, ((i + 1) % around) * section + j,
                   ((i + 1) % around) * section + (j + 1) % section, i * section + (j + 1) % section]
            cells.InsertNextCell(4, ids)
    mesh = vtkPolyData()
    mesh.SetPoints(points)
    mesh.SetPolys(cells)
    return mesh


def check(mesh, label):
    filter = cm.vtkHexExistenceCheck()
    filter.SetInputData(mesh)
    filter.Update()
    fields = filter.GetOutput().GetFieldData()
    admits = fields.GetArray("AdmitsHexMesh").GetValue(0)
    print("%s: %d quads, admits a hex mesh: %s (%s)" % (
        label, fields.GetArray("QuadCount").GetValue(0), bool(admits), fields.GetAbstractArray("Reason").GetValue(0)))
    return admits


if len(sys.argv) > 1:
    check(cm.read(sys.argv[1]), sys.argv[1])
else:
    # 12 quads either way: 4 around a square tube (meridians of 4 edges bound disks: admits) or 3 around a
    # triangular tube (meridians of 3 edges: odd cycles bounding inside, no hex mesh).
    assert check(torus_grid(3, 4, 4), "3 x 4 grid, square tube") == 1
    assert check(torus_grid(4, 3, 3), "4 x 3 grid, triangular tube") == 0
