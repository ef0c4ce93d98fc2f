"""The plugin's filters appear and apply in the real ParaView GUI (run under Xvfb): paraview
starts with the plugin on PV_PLUGIN_PATH and runs gui/gui_apply_filters.py, which reports back."""
import os
import subprocess
import sys

here = os.path.dirname(os.path.abspath(__file__))
paraview = os.environ.get("METRICALIGN_PARAVIEW") or "paraview"
report = os.path.abspath("gui_report.txt")
screenshot = os.path.abspath("gui_screenshot.png")
for path in (report, screenshot):
    if os.path.exists(path):
        os.remove(path)
env = dict(os.environ)
env["METRICALIGN_GUI_REPORT"] = report
env["METRICALIGN_GUI_SCREENSHOT"] = screenshot
env["METRICALIGN_GUI_MESH"] = os.path.join(env["METRICALIGN_SOURCE_DIR"], "Data", "box_4.vtu")
env.setdefault("METRICALIGN_GUI_EXTRA_FILTERS", "")
try:
    run = subprocess.run([paraview, "--script=" + os.path.join(here, "gui", "gui_apply_filters.py")],
                         env=env, timeout=300, capture_output=True, text=True,
                         errors="replace")
except subprocess.TimeoutExpired:
    print("FAILED: paraview did not finish the script within 300 s")
    sys.exit(1)
if not os.path.exists(report):
    print("FAILED: the GUI wrote no report; paraview said:\n" + run.stdout[-3000:] + run.stderr[-3000:])
    sys.exit(1)
lines = open(report).read().split("\n")
print("\n".join(lines))
failures = [l for l in lines if l.startswith("exception") or l.endswith("missing")]
if failures or "done" not in lines:
    print("FAILED: " + "; ".join(failures or ["incomplete report"]))
    sys.exit(1)
cells = [l for l in lines if l.startswith("cells ")]
if not cells or int(cells[0].split()[1]) != 6 * 4 ** 3:
    print("FAILED: unexpected cell count in the GUI pipeline: %s" % cells)
    sys.exit(1)
mesher_cells = [l for l in lines if l.startswith("mesher_cells ")]
if not mesher_cells or int(mesher_cells[0].split()[1]) <= 0:
    print("FAILED: the Metric Aligned Mesher produced no cells in the GUI: %s" % mesher_cells)
    sys.exit(1)
qmin, qmax = [float(x) for x in [l for l in lines if l.startswith("quality_range")][0].split()[1:]]
if not (0.0 < qmin <= qmax <= 1.0):
    print("FAILED: quality range %g..%g outside (0, 1]" % (qmin, qmax))
    sys.exit(1)
if not os.path.exists(screenshot) or os.path.getsize(screenshot) < 1000:
    print("FAILED: no screenshot from the GUI")
    sys.exit(1)
print("test_gui_filters: OK")
