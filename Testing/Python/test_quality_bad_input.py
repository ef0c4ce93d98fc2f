"""Metric Mesh Quality on bad input: each case gives a clear message, no crash, no partial
garbage, and the input is never modified."""
import math

from paraview import simple
from vtkmodules.vtkCommonCore import vtkDoubleArray, vtkPoints
from vtkmodules.vtkCommonDataModel import VTK_TRIANGLE, vtkUnstructuredGrid

import metricalign_testing as T

T.load_plugin()
R = T.rotation((0.0, 0.0, 1.0), 0.3)


def run(grid, expect_error=None, expect_warning=None, **properties):
    """Runs the filter; returns (output, errors, warnings)."""
    arrays_before = grid.GetPointData().GetNumberOfArrays(), grid.GetCellData().GetNumberOfArrays()
    quality = simple.MetricMeshQuality(Input=T.producer(grid), **properties)
    algorithm = quality.GetClientSideObject()
    errors, warnings = [], []
    algorithm.AddObserver("ErrorEvent", lambda obj, event: errors.append(event))
    algorithm.AddObserver("WarningEvent", lambda obj, event: warnings.append(event))
    messages = []

    def collect(obj, event, calldata=None):
        messages.append(event)

    quality.UpdatePipeline()
    output = simple.servermanager.Fetch(quality)
    T.check((grid.GetPointData().GetNumberOfArrays(), grid.GetCellData().GetNumberOfArrays()) ==
            arrays_before, "the input was modified")
    if expect_error:
        T.check(errors, "expected an error (%s), got none" % expect_error)
        T.check(output.GetNumberOfCells() == 0, "an error must leave an empty output, not garbage")
    else:
        T.check(not errors, "unexpected error")
    if expect_warning:
        T.check(warnings, "expected a warning (%s)" % expect_warning)
    simple.Delete(quality)
    return output


def lattice(**kw):
    return T.structured_metric_grid(2, 1.0, (0.1, 0.2, 0.3), R, **kw)


# Missing tensor array.
g = lattice()
g.GetPointData().RemoveArray("Metric")
run(g, expect_error="no metric array")

# Wrong number of components, selected explicitly.
g = lattice()
bad = vtkDoubleArray()
bad.SetName("Bad")
bad.SetNumberOfComponents(3)
bad.SetNumberOfTuples(g.GetNumberOfPoints())
bad.Fill(1.0)
g.GetPointData().AddArray(bad)
run(g, expect_error="3 components", Metric=["POINTS", "Bad"])

# Cell-data tensor: taken to the points (log-Euclidean mean of the cells around each), with a
# warning; a uniform one gives the same measures as the same metric on the points.
g = lattice()
pointMetric = g.GetPointData().GetArray("Metric").GetTuple(0)
cellMetric = vtkDoubleArray()
cellMetric.SetName("CellMetric")
cellMetric.SetNumberOfComponents(6)
for _ in range(g.GetNumberOfCells()):
    cellMetric.InsertNextTuple(pointMetric)
g.GetCellData().AddArray(cellMetric)
on_points = run(g, Metric=["POINTS", "Metric"])
g.GetPointData().RemoveArray("Metric")
on_cells = run(g, expect_warning="cell data", Metric=["CELLS", "CellMetric"])
qp, qc = (o.GetCellData().GetArray("MetricQuality") for o in (on_points, on_cells))
T.check(qc is not None and qc.GetNumberOfTuples() == qp.GetNumberOfTuples(),
        "cell-data metric: no MetricQuality")
worst = max(abs(qc.GetValue(i) - qp.GetValue(i)) for i in range(qp.GetNumberOfTuples()))
T.check(worst < 1e-9, "cell-data metric: quality differs from the point metric's by %.3g" % worst)

# NaN and Inf.
for bad_value in [float("nan"), float("inf")]:
    g = lattice()
    g.GetPointData().GetArray("Metric").SetComponent(3, 0, bad_value)
    run(g, expect_error="non-finite")

# Indefinite tensor: error, or repaired on request.
g = lattice()
g.GetPointData().GetArray("Metric").SetTuple(2, [1.0, -1.0, 1.0, 0.0, 0.0, 0.0])
run(g, expect_error="not positive definite")
out = run(g, expect_warning="repaired", RepairMetric=1)
T.check(out.GetNumberOfCells() == g.GetNumberOfCells(), "repair should measure every cell")

# Asymmetric 9-component tensor.
g = lattice(components=9)
t = list(g.GetPointData().GetArray("Metric").GetTuple(4))
t[1] += 0.5 * (abs(t[0]) + 1.0)
g.GetPointData().GetArray("Metric").SetTuple(4, t)
run(g, expect_error="not symmetric")

# Empty grid: empty output, no error.
out = run(vtkUnstructuredGrid())
T.check(out.GetNumberOfCells() == 0, "empty in, empty out")

# Triangles only.
g = vtkUnstructuredGrid()
pts = vtkPoints()
for p in [(0, 0, 0), (1, 0, 0), (0, 1, 0)]:
    pts.InsertNextPoint(p)
g.SetPoints(pts)
g.InsertNextCell(VTK_TRIANGLE, 3, [0, 1, 2])
m = vtkDoubleArray()
m.SetName("Metric")
m.SetNumberOfComponents(6)
for _ in range(3):
    m.InsertNextTuple([1, 1, 1, 0, 0, 0])
g.GetPointData().AddArray(m)
g.GetPointData().SetActiveTensors("Metric")
run(g, expect_error="no tetrahedra")

# Inverted and degenerate cells: measured, reported with a warning.
g = lattice()
cell_points = g.GetCells()
ids = [g.GetCell(0).GetPointId(i) for i in range(4)]
g.ReplaceCell(0, 4, [ids[1], ids[0], ids[2], ids[3]])
ids1 = [g.GetCell(1).GetPointId(i) for i in range(4)]
g.ReplaceCell(1, 4, [ids1[0], ids1[0], ids1[2], ids1[3]])
out = run(g, expect_warning="inverted")
q = T.cell_values(out, "MetricQuality")
T.check(q[0] <= 0 and q[1] <= 0, "inverted/degenerate cells must have quality <= 0, got %s %s" % (q[0], q[1]))

# Non-tetrahedral 3D cells are skipped with a warning; their measures are NaN.
g = lattice()
base = g.GetNumberOfPoints()
for p in [(0, 0, 2), (1, 0, 2), (1, 1, 2), (0, 1, 2), (0, 0, 3), (1, 0, 3), (1, 1, 3), (0, 1, 3)]:
    g.GetPoints().InsertNextPoint(p)
    g.GetPointData().GetArray("Metric").InsertNextTuple([1, 1, 1, 0, 0, 0])
from vtkmodules.vtkCommonDataModel import VTK_HEXAHEDRON  # noqa: E402
hex_id = g.InsertNextCell(VTK_HEXAHEDRON, 8, list(range(base, base + 8)))
out = run(g, expect_warning="non-tetrahedral cells skipped")
q = T.cell_values(out, "MetricQuality")
T.check(math.isnan(q[hex_id]), "a skipped hexahedron must have NaN quality, got %s" % q[hex_id])
T.check(all(not math.isnan(v) for v in q[:hex_id]), "tetrahedra must still be measured")

# A 1e10 range of sizes is valid input.
g = lattice()
arr = g.GetPointData().GetArray("Metric")
arr.SetTuple(0, [1e10, 1e-10, 1.0, 0.0, 0.0, 0.0])
out = run(g)
T.check(out.GetNumberOfCells() == g.GetNumberOfCells(), "a wide size range must be accepted")

print("test_quality_bad_input: OK")
