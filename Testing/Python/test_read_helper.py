"""conformalmeshing.read picks the reader by extension and raises with the reader's message on failure."""
import os
import sys
import tempfile

import conformalmeshing as cm

folder = tempfile.mkdtemp()
off = os.path.join(folder, "tetra.off")
with open(off, "w") as f:
    f.write("OFF\n4 4 6\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n")
gu = os.path.join(folder, "tetra.m")
with open(gu, "w") as f:
    f.write("Vertex 1 0 0 0\nVertex 2 1 0 0\nVertex 3 0 1 0\nVertex 5 0 0 1\n"
            "Face 1 1 3 2\nFace 2 1 2 5\nFace 3 1 5 3\nFace 4 2 3 5\n")
for path in (off, gu):
    surface = cm.read(path)
    assert surface.GetNumberOfPoints() == 4 and surface.GetNumberOfPolys() == 4, path
    assert surface.GetPoint(3) == (0.0, 0.0, 1.0), surface.GetPoint(3)

truncated = os.path.join(folder, "cut.off")
with open(truncated, "w") as f:
    f.write("OFF\n4 4 6\n0 0 0\n1 0 0\n")
for bad, expected in ((truncated, "cut.off line"), (os.path.join(folder, "x.foo"), "unknown extension"),
                      (os.path.join(folder, "none.off"), "file not found")):
    try:
        cm.read(bad)
    except RuntimeError as error:
        assert expected in str(error), str(error)
        assert str(error).count("cannot read") <= 1, str(error)
    else:
        raise AssertionError("no error for " + bad)
print("ok")
sys.exit(0)
