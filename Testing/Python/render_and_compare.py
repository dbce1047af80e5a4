"""render_and_compare.py CMESH OUTDIR BASELINES CASE: renders a picture with cmesh and compares it with
BASELINES/CASE.png (vtkImageDifference). Exits 77 (skipped) when there is no X display."""
import os
import subprocess
import sys

cmesh, outdir, baselines, case = sys.argv[1:5]
if not os.environ.get("DISPLAY"):
    print("skipped: no X display (run the tests under xvfb-run -a)")
    sys.exit(77)
os.makedirs(outdir, exist_ok=True)
picture = os.path.join(outdir, case + ".png")
if case == "oneform-genus2":
    surface = os.path.join(outdir, "genus2.vtp")
    subprocess.run([cmesh, "generate", "--genus", "2", "--resolution", "30", "-o", surface], check=True)
    subprocess.run([cmesh, "oneform", surface, "--png", picture], check=True, stdout=subprocess.DEVNULL)
else:
    print("unknown case " + case)
    sys.exit(1)
compare = os.path.join(os.path.dirname(os.path.abspath(__file__)), "compare_png.py")
sys.exit(subprocess.run([sys.executable, compare, picture, os.path.join(baselines, case + ".png")]).returncode)
