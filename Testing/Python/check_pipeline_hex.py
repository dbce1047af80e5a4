"""check_pipeline_hex.py CMESH SURFACE OUTDIR [--pictures]: runs `cmesh pipeline SURFACE` (a genus-1 surface bounding
a solid torus) into OUTDIR and checks its hex step against the files it wrote.

Without --pictures (no display needed): the report says the hex mesh was made from the sweepable quad mesh, its
figures agree with each other and with the quad step, and OUTDIR/<name>-hex.vtu reads back with those counts, all
hexes, the quad mesh's points first. With --pictures (exits 77, skipped, without an X display): the report lists
<name>-handles.png and <name>-hex.png, both 800 x 600 PNGs, and the pipeline's hex picture is the one `cmesh hex
--png` draws of the same surface (vtkImageDifference)."""
import json
import os
import subprocess
import sys

from vtkmodules.vtkIOXML import vtkXMLPolyDataReader, vtkXMLUnstructuredGridReader

cmesh, surface, outdir = sys.argv[1:4]
pictures = "--pictures" in sys.argv[4:]
if pictures and not os.environ.get("DISPLAY"):
    print("skipped: no X display (run the tests under xvfb-run -a)")
    sys.exit(77)
os.makedirs(outdir, exist_ok=True)
name = os.path.splitext(os.path.basename(surface))[0]
prefix = os.path.join(outdir, name)
failures = []


def check(condition, message):
    if not condition:
        failures.append(message)


command = [cmesh, "pipeline", surface, "--target-quads", "800", "-o", outdir, "--quiet"]
if not pictures:
    command.append("--no-pictures")
run = subprocess.run(command, capture_output=True, text=True)
if run.returncode != 0:
    print("cmesh pipeline failed (exit %d):\n%s" % (run.returncode, run.stderr))
    sys.exit(1)
report = json.loads(run.stdout)
with open(prefix + "-report.json") as f:
    check(json.load(f) == report, "the report file differs from the printed report")
steps = report["steps"]
hexes, quad = steps["hex"], steps["quad"]
check(steps["oneform"]["genus"] == 1, "genus %s" % steps["oneform"]["genus"])
check(steps["strebel"]["class"] == "meridians", "Strebel class %s" % steps["strebel"]["class"])
check(quad["sweepable"] is True, "the quad step is not sweepable")
check(steps["hexcheck"]["admits_hex_mesh"] is True, "the quad mesh does not admit a hex mesh")
check(hexes["made"] is True, "no hex mesh: %s" % hexes.get("reason"))
if hexes["made"]:
    check(hexes["boundary_matches_input"] is True, "the hex mesh's boundary is not the quad mesh")
    check(hexes["boundary_quads"] == quad["quads"], "boundary quads %d, quad step %d" % (hexes["boundary_quads"],
                                                                                         quad["quads"]))
    check(hexes["inverted"] == 0, "%d inverted hexes" % hexes["inverted"])
    check(0.3 < hexes["min_scaled_jacobian"] <= hexes["mean_scaled_jacobian"] <= 1.0,
          "scaled Jacobian min %g mean %g" % (hexes["min_scaled_jacobian"], hexes["mean_scaled_jacobian"]))
    check(hexes["meridian_edges"] % 4 == 0 and hexes["twist"] % (hexes["meridian_edges"] // 4) == 0,
          "meridians of %d edges, twist %d" % (hexes["meridian_edges"], hexes["twist"]))
    check(hexes["rows"] * hexes["meridian_edges"] == quad["quads"],
          "%d rows x %d meridian edges != %d quads" % (hexes["rows"], hexes["meridian_edges"], quad["quads"]))
    check(abs(hexes["volume_relative_error"]) < 0.05, "volume error %g" % hexes["volume_relative_error"])
    for key in ("sweep", "sweep_structure", "sweep_placement", "sweep_untangle"):
        check(key in hexes["timings_ms"], "no timing %s" % key)
    check("hex" in report["timings_ms"], "no hex timing in timings_ms")
    check(prefix + "-hex.vtu" in report["files"], "-hex.vtu not in the report's files")
    reader = vtkXMLUnstructuredGridReader()
    reader.SetFileName(prefix + "-hex.vtu")
    reader.Update()
    grid = reader.GetOutput()
    check(grid.GetNumberOfCells() == hexes["hexes"], "hex.vtu has %d cells" % grid.GetNumberOfCells())
    check(grid.GetNumberOfPoints() == hexes["vertices"], "hex.vtu has %d points" % grid.GetNumberOfPoints())
    check(all(grid.GetCellType(c) == 12 for c in range(grid.GetNumberOfCells())), "hex.vtu has non-hex cells")
    check(grid.GetCellData().GetArray("ScaledJacobian") is not None, "hex.vtu has no ScaledJacobian")
    quads = vtkXMLPolyDataReader()
    quads.SetFileName(prefix + "-quads.vtp")
    quads.Update()
    q = quads.GetOutput()
    check(all(q.GetPoint(i) == grid.GetPoint(i) for i in range(q.GetNumberOfPoints())),
          "the hex mesh's first points are not the quad mesh's")

if pictures:
    for suffix in ("-quads.png", "-foliation.png", "-handles.png", "-hex.png"):
        check(prefix + suffix in report["pictures"], suffix + " not in the report's pictures")
        path = prefix + suffix
        if os.path.exists(path):
            with open(path, "rb") as f:
                header = f.read(24)
            check(header[:8] == b"\x89PNG\r\n\x1a\n", path + " is not a PNG")
            width, height = int.from_bytes(header[16:20], "big"), int.from_bytes(header[20:24], "big")
            check((width, height) == (800, 600), "%s is %d x %d" % (path, width, height))
        else:
            failures.append("no picture " + path)
    alone = os.path.join(outdir, name + "-cmesh-hex.png")
    subprocess.run([cmesh, "hex", surface, "--target-quads", "800", "--png", alone], check=True,
                   stdout=subprocess.DEVNULL)
    compare = os.path.join(os.path.dirname(os.path.abspath(__file__)), "compare_png.py")
    same = subprocess.run([sys.executable, compare, prefix + "-hex.png", alone, "0.5"])
    check(same.returncode == 0, "the pipeline's hex picture is not the one cmesh hex --png draws")

for failure in failures:
    print("FAILED: " + failure)
if not failures:
    print("ok: %s" % prefix)
sys.exit(1 if failures else 0)
