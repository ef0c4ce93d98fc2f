"""Image test (under Xvfb): the alignment view made by Plugin/examples/render_alignment.py on a
small deterministic mesh, compared against the committed baseline Testing/Baselines/alignment.png.
Set METRICALIGN_REGENERATE_BASELINE=1 to rewrite the baseline (then look at it)."""
import os
import shutil
import subprocess
import sys

from vtkmodules.vtkImagingCore import vtkImageDifference
from vtkmodules.vtkIOImage import vtkPNGReader

source = os.environ["METRICALIGN_SOURCE_DIR"]
cli = os.environ["METRICALIGN_CLI"]
baseline = os.path.join(source, "Testing", "Baselines", "alignment.png")
mesh = os.path.abspath("alignment_input.vtu")
image = os.path.abspath("alignment.png")

subprocess.run([cli, "analytic", os.path.join(source, "Data", "box_4.vtu"), "--kind", "polar-1",
                "--h0", "0.02", "-o", mesh], check=True)
sys.path.insert(0, os.path.join(source, "Plugin", "examples"))
import render_alignment  # noqa: E402  (the example script itself is what is tested)

render_alignment.main([mesh, image, "--glyphs", "40", "--size", "400", "300",
                       "--plugin", os.environ["METRICALIGN_PLUGIN"]])

if os.environ.get("METRICALIGN_REGENERATE_BASELINE"):
    shutil.copyfile(image, baseline)
    print("baseline rewritten: " + baseline)
    sys.exit(0)


def read(path):
    reader = vtkPNGReader()
    reader.SetFileName(path)
    reader.Update()
    return reader


actual, expected = read(image), read(baseline)
if actual.GetOutput().GetDimensions() != expected.GetOutput().GetDimensions():
    print("FAILED: image size %s differs from the baseline's %s" %
          (actual.GetOutput().GetDimensions(), expected.GetOutput().GetDimensions()))
    sys.exit(1)
diff = vtkImageDifference()
diff.SetInputConnection(actual.GetOutputPort())
diff.SetImageConnection(expected.GetOutputPort())
diff.Update()
error = diff.GetThresholdedError()
print("thresholded image error: %g" % error)
if error > 10.0:
    print("FAILED: the alignment view differs from the baseline (error %g > 10); see %s" % (error, image))
    sys.exit(1)
print("test_image_alignment: OK")
