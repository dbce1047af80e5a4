"""compare_png.py TEST.png BASELINE.png [THRESHOLD]: fails when the rendered picture differs from its baseline.

Uses VTK's vtkImageDifference (the same comparison VTK's own regression tests use); the threshold bounds the
thresholded error it reports. A missing baseline fails with the command that creates it."""
import os
import sys

from vtkmodules.vtkImagingCore import vtkImageDifference
from vtkmodules.vtkIOImage import vtkPNGReader

test, baseline = sys.argv[1], sys.argv[2]
threshold = float(sys.argv[3]) if len(sys.argv) > 3 else 10.0
if not os.path.exists(test):
    print("no rendered picture %s" % test)
    sys.exit(1)
if not os.path.exists(baseline):
    print("no baseline %s: inspect %s and copy it there if it is right" % (baseline, test))
    sys.exit(1)
readers = []
for path in (test, baseline):
    reader = vtkPNGReader()
    reader.SetFileName(path)
    reader.Update()
    readers.append(reader)
difference = vtkImageDifference()
difference.SetInputConnection(readers[0].GetOutputPort())
difference.SetImageConnection(readers[1].GetOutputPort())
difference.Update()
error = difference.GetThresholdedError()
print("thresholded image error %.3f (threshold %.3f)" % (error, threshold))
sys.exit(0 if error <= threshold else 1)
