"""Metric Aligned Mesher on finite-element output with quadratic tetrahedra (10 nodes): the
cells are meshed through their corners, with a warning that says so; the mid-edge nodes (with
their metric and fields) are not cells' corners and do not disturb the run. Before, every
quadratic cell was ignored and the run failed with "no 3D cells"."""
from vtkmodules.vtkCommonCore import vtkDoubleArray, vtkPoints
from vtkmodules.vtkCommonDataModel import VTK_QUADRATIC_TETRA, vtkUnstructuredGrid

import mesher_checks as C
import metricalign_testing as T

T.load_plugin()
SIZE = 0.12
linear = T.structured_metric_grid(3, 1.0, (SIZE, SIZE, SIZE), T.rotation((0, 0, 1), 0.0))
side = 3 * SIZE
metric = linear.GetPointData().GetArray("Metric")

points = vtkPoints()
points.SetDataTypeToDouble()
for i in range(linear.GetNumberOfPoints()):
    points.InsertNextPoint(linear.GetPoint(i))
quadratic = vtkUnstructuredGrid()
quadratic.SetPoints(points)
mid = {}


def midpoint(a, b):
    key = (min(a, b), max(a, b))
    if key not in mid:
        pa, pb = linear.GetPoint(a), linear.GetPoint(b)
        mid[key] = points.InsertNextPoint([(pa[k] + pb[k]) / 2 for k in range(3)])
    return mid[key]


for c in range(linear.GetNumberOfCells()):
    v = [linear.GetCell(c).GetPointId(i) for i in range(4)]
    ids = v + [midpoint(v[0], v[1]), midpoint(v[1], v[2]), midpoint(v[0], v[2]),
               midpoint(v[0], v[3]), midpoint(v[1], v[3]), midpoint(v[2], v[3])]
    quadratic.InsertNextCell(VTK_QUADRATIC_TETRA, 10, ids)
m = vtkDoubleArray()
m.SetName("Metric")
m.SetNumberOfComponents(6)
for _ in range(points.GetNumberOfPoints()):
    m.InsertNextTuple(metric.GetTuple(0))
quadratic.GetPointData().AddArray(m)
quadratic.GetPointData().SetActiveTensors("Metric")

run = C.run_mesher(T.producer(quadratic), Placement="Standard", MaximumIterations=5)
T.check(not run.errors, "errors: %s" % run.errors)
T.check(any("corner points" in w for w in run.warnings),
        "no warning that the quadratic cells were meshed through their corners: %s" % run.warnings)
C.report(C.validate(run.mesh, C.Reference(linear, side ** 3), "quadratic tets", check_summary=False),
         T.fail)
# Kept in place (Input Points = Keep): the corners are the mesh, the mid-edge nodes are left out.
kept = C.run_mesher(T.producer(quadratic), Placement="Standard", MaximumIterations=5,
                    InputPoints="Keep")
T.check(not kept.errors, "errors (kept): %s" % kept.errors)
C.report(C.validate(kept.mesh, C.Reference(linear, side ** 3), "quadratic tets kept",
                    check_summary=False), T.fail)
print("test_mesher_quadratic: %d tets, %d kept in place, OK" % (
    run.mesh.GetNumberOfCells(), kept.mesh.GetNumberOfCells()))
