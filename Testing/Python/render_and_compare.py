"""render_and_compare.py CMESH OUTDIR BASELINES CASE [THRESHOLD]: renders a picture with cmesh and compares it with
BASELINES/CASE.png (vtkImageDifference, thresholded error at most THRESHOLD, default 10). Exits 77 (skipped)
when there is no X display.

Cases: oneform-genus2 (cmesh oneform --png), hex-torus (cmesh hex --png: the clipped hex mesh of a generated
torus), handles-triangle-tube (cmesh hexcheck --png: the witness of Mitchell's triangular tube), quads-genus2 and
foliation-genus2 (cmesh pipeline's quad-mesh and foliation pictures of a generated genus-2 surface). To refresh a
baseline after an intended change, inspect OUTDIR/CASE.png and copy it to BASELINES/CASE.png."""
import os
import subprocess
import sys

cmesh, outdir, baselines, case = sys.argv[1:5]
threshold = sys.argv[5] if len(sys.argv) > 5 else "10"
if not os.environ.get("DISPLAY"):
    print("skipped: no X display (run the tests under xvfb-run -a)")
    sys.exit(77)
os.makedirs(outdir, exist_ok=True)
picture = os.path.join(outdir, case + ".png")
here = os.path.dirname(os.path.abspath(__file__))
if case == "oneform-genus2":
    surface = os.path.join(outdir, "genus2.vtp")
    subprocess.run([cmesh, "generate", "--genus", "2", "--resolution", "30", "-o", surface], check=True)
    subprocess.run([cmesh, "oneform", surface, "--png", picture], check=True, stdout=subprocess.DEVNULL)
elif case == "hex-torus":
    # The clipped hex mesh of a generated torus: Strebel meridians -> sweepable quads -> vtkHexSweep.
    surface = os.path.join(outdir, "torus.vtp")
    subprocess.run([cmesh, "generate", "--genus", "1", "--resolution", "30", "-o", surface], check=True)
    subprocess.run([cmesh, "hex", surface, "--target-quads", "800", "--png", picture, "--png-size", "400x300"],
                   check=True, stdout=subprocess.DEVNULL)
elif case == "handles-triangle-tube":
    # Mitchell's 3x4 torus of triangular cross-section: its 3-edge meridian bounds inside, the witness.
    quads = os.path.join(here, "..", "Cxx", "Topology", "Data", "triangle_tube.obj")
    subprocess.run([cmesh, "hexcheck", quads, "--png", picture, "--png-size", "400x300"], check=True,
                   stdout=subprocess.DEVNULL)
elif case in ("quads-genus2", "foliation-genus2"):
    # The pipeline's quad-mesh (singular vertices by valence) and foliation (leaves, trajectories, critical graph)
    # pictures of a generated genus-2 surface.
    surface = os.path.join(outdir, "genus2-pipeline.vtp")
    subprocess.run([cmesh, "generate", "--genus", "2", "--resolution", "30", "-o", surface], check=True)
    folder = os.path.join(outdir, "pipeline-genus2")
    subprocess.run([cmesh, "pipeline", surface, "--target-quads", "600", "-o", folder, "--quiet", "--png-size",
                    "400x300"], check=True, stdout=subprocess.DEVNULL)
    picture = os.path.join(folder, "genus2-pipeline-" + case.split("-")[0] + ".png")
else:
    print("unknown case " + case)
    sys.exit(1)
compare = os.path.join(here, "compare_png.py")
baseline = os.path.join(baselines, case + ".png")
sys.exit(subprocess.run([sys.executable, compare, picture, baseline, threshold]).returncode)
