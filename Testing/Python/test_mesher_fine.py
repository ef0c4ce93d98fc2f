"""Metric Aligned Mesher validity on the benchmark start (box_10, UGAWG metrics at h0 = 0.01,
one pass), the size the Must-reach figures are measured from: every check of mesher_checks on
the default (Orthogonal) placement for cube-linear and polar-1, and Standard on cube-linear."""
from paraview import simple

import mesher_checks as C
import metricalign_testing as T

T.load_plugin()
failures = []
box = simple.XMLUnstructuredGridReader(FileName=C.data_file("box_10.vtu"))
for kind, placements in [("Cube Linear", ["Orthogonal", "Standard"]), ("Polar 1", ["Orthogonal"])]:
    metric = simple.AnalyticMetric(Input=box, MetricKind=kind, H0=0.01, H=0.1)
    metric.UpdatePipeline()
    reference = C.Reference(metric.GetClientSideObject().GetOutputDataObject(0), 1.0)
    for placement in placements:
        run = C.run_mesher(metric, Placement=placement)
        what = "box_10 %s h0=0.01 %s" % (kind, placement)
        bad = ["%s: error %s" % (what, run.errors)] if run.errors else C.validate(run.mesh, reference, what)
        print("%-40s %6.2fs %7d tets  %s" % (what, run.seconds, run.mesh.GetNumberOfCells(),
                                           "OK" if not bad else "FAILED"))
        failures += bad
C.report(failures, T.fail)
print("test_mesher_fine: OK")
