"""Metric Aligned Mesher on a polyhedral mesh (VTK_POLYHEDRON cells, as Fluent or STAR-CCM+
exports give): each polyhedron is split through its faces (whatever their orientation) and the
domain is meshed as usual. Before, polyhedra were ignored and the run failed with "no 3D
cells"."""
from vtkmodules.vtkCommonCore import vtkDoubleArray, vtkIdList, vtkPoints
from vtkmodules.vtkCommonDataModel import VTK_POLYHEDRON, vtkUnstructuredGrid

import mesher_checks as C
import metricalign_testing as T

T.load_plugin()
N, SIZE = 3, 0.12
side = N * SIZE
points = vtkPoints()
points.SetDataTypeToDouble()
pid = lambda i, j, k: (k * (N + 1) + j) * (N + 1) + i
for k in range(N + 1):
    for j in range(N + 1):
        for i in range(N + 1):
            points.InsertNextPoint(i * SIZE, j * SIZE, k * SIZE)
grid = vtkUnstructuredGrid()
grid.SetPoints(points)
flip = 0
for k in range(N):
    for j in range(N):
        for i in range(N):
            c = [pid(i + (b & 1), j + ((b >> 1) & 1), k + ((b >> 2) & 1)) for b in range(8)]
            faces = [[c[0], c[2], c[3], c[1]], [c[4], c[5], c[7], c[6]], [c[0], c[1], c[5], c[4]],
                     [c[2], c[6], c[7], c[3]], [c[0], c[4], c[6], c[2]], [c[1], c[3], c[7], c[5]]]
            stream = vtkIdList()
            stream.InsertNextId(len(faces))
            for f in faces:
                flip += 1
                if flip % 3 == 0:  # every third face listed the other way round
                    f = f[::-1]
                stream.InsertNextId(len(f))
                for v in f:
                    stream.InsertNextId(v)
            grid.InsertNextCell(VTK_POLYHEDRON, stream)
metric = vtkDoubleArray()
metric.SetName("Metric")
metric.SetNumberOfComponents(6)
for _ in range(points.GetNumberOfPoints()):
    metric.InsertNextTuple([1.0 / SIZE ** 2] * 3 + [0.0] * 3)
grid.GetPointData().AddArray(metric)
grid.GetPointData().SetActiveTensors("Metric")

run = C.run_mesher(T.producer(grid), Placement="Standard", MaximumIterations=5)
T.check(not run.errors, "errors: %s" % run.errors)
C.report(C.validate(run.mesh, C.Reference(grid, side ** 3), "polyhedra", check_summary=False),
         T.fail)
print("test_mesher_polyhedra: %d tets, OK" % run.mesh.GetNumberOfCells())
