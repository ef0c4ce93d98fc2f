"""Metric Aligned Mesher with the metric given per cell (a solver's cell-centred metric): each
point takes the log-Euclidean mean of its cells' metrics, with a warning, and the domain is
meshed to it. Before, a cell-data metric was refused."""
from vtkmodules.vtkCommonCore import vtkDoubleArray

import mesher_checks as C
import metricalign_testing as T

T.load_plugin()
SIDE = 0.8
grid = T.structured_metric_grid(4, 1.0, (0.2, 0.2, 0.2), T.rotation((0, 0, 1), 0.0))
grid.GetPointData().RemoveArray("Metric")
FINE, COARSE = 0.08, 0.16
cell_metric = vtkDoubleArray()
cell_metric.SetName("CellMetric")
cell_metric.SetNumberOfComponents(6)
for c in range(grid.GetNumberOfCells()):
    b = grid.GetCell(c).GetBounds()
    h = FINE if (b[0] + b[1]) / 2 < SIDE / 2 else COARSE
    cell_metric.InsertNextTuple([1 / h ** 2] * 3 + [0, 0, 0])
grid.GetCellData().AddArray(cell_metric)

run = C.run_mesher(T.producer(grid), Metric=["CELLS", "CellMetric"], Placement="Standard",
                   MaximumIterations=5)
T.check(not run.errors, "errors: %s" % run.errors)
T.check(any("cell data" in w for w in run.warnings),
        "no warning that the metric is cell data: %s" % run.warnings)
C.report(C.validate(run.mesh, C.Reference(grid, SIDE ** 3), "cell metric", check_summary=False),
         T.fail)
# More than one background cell (0.2) away from the jump at x = 0.4, every background point's
# cells share one metric, and so does the output there.
metric = run.mesh.GetPointData().GetArray("Metric")
for i in range(run.mesh.GetNumberOfPoints()):
    x = run.mesh.GetPoint(i)[0]
    if x < 0.199 or x > 0.601:
        h = FINE if x < SIDE / 2 else COARSE
        T.check_close(metric.GetComponent(i, 0), 1 / h ** 2, 1e-6 / h ** 2, "Metric XX at x = %.3f" % x)
print("test_mesher_cell_metric: %d tets, OK" % run.mesh.GetNumberOfCells())
