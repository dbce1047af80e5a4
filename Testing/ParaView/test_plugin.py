"""Loads the ConformalMeshing ParaView plugin in pvpython/pvbatch and runs its filters and readers."""
import os
import sys
import tempfile

from paraview.simple import *  # noqa: F401,F403
from paraview import servermanager

plugin = sys.argv[1]
LoadPlugin(plugin, remote=False, ns=globals())

# Source -> filter, as a user would build it in the GUI.
surface = GenusSurface(Genus=2, Resolution=40)
forms = HolomorphicOneForm(Input=surface)
forms.SelectedForm = 1
forms.UpdatePipeline()
data = servermanager.Fetch(forms)
fd = data.GetFieldData()
assert fd.GetArray("Genus").GetValue(0) == 2
omega = fd.GetArray("RiemannMatrix")
assert omega.GetNumberOfTuples() == 4 and omega.GetNumberOfComponents() == 2
# Omega symmetric with positive imaginary diagonal.
o = [omega.GetTuple2(i) for i in range(4)]
assert abs(o[1][0] - o[2][0]) < 1e-5 and abs(o[1][1] - o[2][1]) < 1e-5, o
assert o[0][1] > 0 and o[3][1] > 0, o
assert data.GetCellData().GetArray("HolomorphicFormReal") is not None

folder = tempfile.mkdtemp()
out = os.path.join(folder, "forms.vtp")
SaveData(out, proxy=forms)
assert os.path.getsize(out) > 0

# The readers registered for .off and .m.
off = os.path.join(folder, "tetra.off")
with open(off, "w") as f:
    f.write("OFF\n4 4 6\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n")
reader = OpenDataFile(off)
assert reader is not None and reader.GetXMLName() == "OFFReader", reader
reader.UpdatePipeline()
assert servermanager.Fetch(reader).GetNumberOfPoints() == 4
# Strebel foliation (meridians), quads from it, the hex-existence verdict and the analysis of the quads.
torus = GenusSurface(Genus=1, Resolution=30)
strebel = StrebelDifferential(Input=torus)
strebel.UpdatePipeline()
s = servermanager.Fetch(strebel)
assert s.GetPointData().GetArray("LeafCoordinate") is not None
quads = QuadFromFoliation(Input=torus, TargetQuadCount=400, EvenLeaves=1)
quads.UpdatePipeline()
q = servermanager.Fetch(quads)
assert q.GetNumberOfCells() > 300, q.GetNumberOfCells()
valence = q.GetPointData().GetArray("Valence")
assert all(valence.GetValue(i) == 4 for i in range(q.GetNumberOfPoints()))
check = HexExistenceCheck(Input=quads)
check.UpdatePipeline()
c = servermanager.Fetch(check)
assert c.GetFieldData().GetArray("QuadCount").GetValue(0) == q.GetNumberOfCells()
analysis = QuadMeshAnalysis(Input=quads)
analysis.UpdatePipeline()
a = servermanager.Fetch(analysis)
assert a.GetFieldData().GetArray("GaussBonnetResidual").GetValue(0) == 0
# Area balancing: the same grid (quad count, valences), quads closer to equal surface area.
balanced = QuadFromFoliation(Input=strebel, TargetQuadCount=400, AreaBalance=1.0, ComputeHausdorff=0)
balanced.UpdatePipeline()
b = servermanager.Fetch(balanced)
bfd = b.GetFieldData()
assert bfd.GetArray("AreaDistortionAfter").GetValue(0) < bfd.GetArray("AreaDistortionBefore").GetValue(0)
assert bfd.GetArray("ClosedManifold").GetValue(0) == 1 and bfd.GetArray("FoldedQuads").GetValue(0) == 0
# Strebel (meridians) -> sweepable quads -> hex sweep: the boundary of the hexes is the quad mesh.
sweepable = QuadFromFoliation(Input=strebel, TargetQuadCount=600, Sweepable=1, ComputeHausdorff=0)
hexes = HexSweep(Input=sweepable)
hexes.UpdatePipeline()
h = servermanager.Fetch(hexes)
hfd = h.GetFieldData()
assert h.GetNumberOfCells() > 0 and h.GetCellType(0) == 12, h.GetNumberOfCells()  # VTK_HEXAHEDRON
assert hfd.GetArray("BoundaryMatchesInput").GetValue(0) == 1
assert hfd.GetArray("InvertedHexes").GetValue(0) == 0
assert hfd.GetArray("MinScaledJacobian").GetValue(0) > 0.5, hfd.GetArray("MinScaledJacobian").GetValue(0)

# Genus 0: a sphere through Quad From Cube Map (8 valence-3 corners) and Ball Hex Mesh (no inverted hex).
sphere = Sphere(ThetaResolution=48, PhiResolution=24)
triangles = Triangulate(Input=sphere)
clean = Clean(Input=triangles)
cube = QuadFromCubeMap(Input=clean, TargetQuadCount=600, ComputeHausdorff=0)
cube.UpdatePipeline()
cq = servermanager.Fetch(cube)
assert cq.GetFieldData().GetArray("Valence3Vertices").GetValue(0) == 8
assert cq.GetFieldData().GetArray("FoldedQuads").GetValue(0) == 0
ball = BallHexMesh(Input=clean, TargetQuadCount=600)
ball.UpdatePipeline()
bh = servermanager.Fetch(ball)
assert bh.GetNumberOfCells() > 0 and bh.GetFieldData().GetArray("InvertedHexes").GetValue(0) == 0
# The same on the cube map computed above (input 1): its quads are the boundary, not computed again.
given = BallHexMesh(Input=clean, Quads=cube, TargetQuadCount=600)
given.UpdatePipeline()
gh = servermanager.Fetch(given)
assert gh.GetFieldData().GetArray("QuadsGiven").GetValue(0) == 1
assert gh.GetFieldData().GetArray("InvertedHexes").GetValue(0) == 0

# With boundary: a plane (a disk) through Quad From Boundary Map: 4 corners, no interior singular vertex.
plane = Plane(XResolution=20, YResolution=10)
plane_triangles = Triangulate(Input=plane)
disk = QuadFromBoundaryMap(Input=plane_triangles, TargetQuadCount=200)
disk.UpdatePipeline()
d = servermanager.Fetch(disk)
dfd = d.GetFieldData()
assert d.GetNumberOfCells() > 0 and dfd.GetArray("InteriorSingularVertices").GetValue(0) == 0
assert dfd.GetArray("BoundaryFormula").GetValue(0) == 1 and dfd.GetArray("Corners").GetNumberOfTuples() == 4
# Cone metric of the genus-2 surface with cones placed by the filter: flat up to Newton's tolerance, the
# divisor's Gauss-Bonnet index 4 chi = -8.
cones = ConeMetric(Input=surface, PlaceCones=1)
cones.UpdatePipeline()
cm = servermanager.Fetch(cones)
cfd = cm.GetFieldData()
assert cfd.GetArray("CurvatureError").GetValue(0) < 1e-9
assert cfd.GetArray("DivisorIndex").GetValue(0) == -8
assert cm.GetPointData().GetArray("ConformalFactor") is not None
# The same surface through Quad From Cone Metric with the cones placed there: irregular exactly at the cones.
adaptive = QuadFromConeMetric(Input=surface, TargetQuadCount=1500, ComputeHausdorff=0)
adaptive.UpdatePipeline()
aq = servermanager.Fetch(adaptive)
afd = aq.GetFieldData()
assert afd.GetArray("ClosedManifold").GetValue(0) == 1 and afd.GetArray("FoldedQuads").GetValue(0) == 0
assert afd.GetArray("IrregularVertices").GetValue(0) == afd.GetArray("Cones").GetValue(0)
print("ok")
