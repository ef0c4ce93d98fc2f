"""pvbatch under MPI (2 ranks): the plugin loads on every rank and the pipeline gives the same
answer as in serial (the .vtu is one piece: one rank gets it, the other an empty piece, which
the filters must pass through as empty output)."""
import json
import os
import sys

from paraview import simple, servermanager

plugin = os.environ["METRICALIGN_PLUGIN"]
simple.LoadPlugin(plugin, ns=vars(simple))
box = simple.XMLUnstructuredGridReader(
    FileName=os.path.join(os.environ["METRICALIGN_SOURCE_DIR"], "Data", "box_4.vtu"))
metric = simple.AnalyticMetric(Input=box, MetricKind="Cube Linear", H0=0.02)
quality = simple.MetricMeshQuality(Input=metric)
quality.UpdatePipeline()
merged = servermanager.Fetch(quality)
ranks = servermanager.vtkProcessModule.GetProcessModule().GetNumberOfLocalPartitions()
cells = merged.GetNumberOfCells()
print("ranks %d, cells %d" % (ranks, cells))
if cells != 384:
    print("FAILED: expected 384 measured cells across the ranks, got %d" % cells)
    sys.exit(1)
q = merged.GetCellData().GetArray("MetricQuality")
if q is None or not (0.0 < q.GetRange()[0] <= q.GetRange()[1] <= 1.0):
    print("FAILED: MetricQuality missing or out of (0, 1]")
    sys.exit(1)
print("test_pvbatch_quality: OK")
