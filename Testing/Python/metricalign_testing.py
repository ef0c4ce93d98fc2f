"""Shared helpers of MetricAlign's pvpython tests: load the plugin from the build tree, build
meshes whose quality answers are known by construction, feed VTK objects into a pipeline."""
import math
import os
import sys

from paraview import simple
from vtkmodules.vtkCommonCore import vtkDoubleArray, vtkPoints
from vtkmodules.vtkCommonDataModel import VTK_TETRA, vtkUnstructuredGrid

# Kuhn split of a cube along its main diagonal v0-v7 (corner bits: x=1, y=2, z=4).
KUHN_PATHS = [(1, 3), (1, 5), (2, 3), (2, 6), (4, 5), (4, 6)]


def load_plugin():
    """Loads the MetricAlign plugin named by $METRICALIGN_PLUGIN (set by ctest)."""
    path = os.environ.get("METRICALIGN_PLUGIN")
    if not path or not os.path.exists(path):
        fail("METRICALIGN_PLUGIN is not set to the built plugin (got %r)" % path)
    simple.LoadPlugin(path, ns=vars(simple))
    return path


def fail(message):
    print("FAILED: " + message)
    sys.exit(1)


def check(condition, message):
    if not condition:
        fail(message)


def check_close(actual, expected, tolerance, what):
    if not (abs(actual - expected) <= tolerance):
        fail("%s: got %.12g, expected %.12g (tolerance %g)" % (what, actual, expected, tolerance))


def rotation(axis, angle):
    """Rotation matrix (rows) about a unit axis by angle radians."""
    x, y, z = axis
    n = math.sqrt(x * x + y * y + z * z)
    x, y, z = x / n, y / n, z / n
    c, s = math.cos(angle), math.sin(angle)
    C = 1 - c
    return [[c + x * x * C, x * y * C - z * s, x * z * C + y * s],
            [y * x * C + z * s, c + y * y * C, y * z * C - x * s],
            [z * x * C - y * s, z * y * C + x * s, c + z * z * C]]


def matvec(R, v):
    return [sum(R[i][k] * v[k] for k in range(3)) for i in range(3)]


def metric_from_sizes(R, sizes):
    """M = R diag(h^-2) R^T in VTK order XX,YY,ZZ,XY,YZ,XZ."""
    lam = [1.0 / (h * h) for h in sizes]
    M = [[sum(R[i][k] * lam[k] * R[j][k] for k in range(3)) for j in range(3)] for i in range(3)]
    return [M[0][0], M[1][1], M[2][2], M[0][1], M[1][2], M[0][2]]


def signed_volume(a, b, c, d):
    u = [b[i] - a[i] for i in range(3)]
    v = [c[i] - a[i] for i in range(3)]
    w = [d[i] - a[i] for i in range(3)]
    return (u[0] * (v[1] * w[2] - v[2] * w[1]) - u[1] * (v[0] * w[2] - v[2] * w[0]) +
            u[2] * (v[0] * w[1] - v[1] * w[0])) / 6.0


def structured_metric_grid(n, spacing, sizes, R, components=6, array_type=vtkDoubleArray,
                           name="Metric"):
    """An n^3 lattice of cubes in the metric's principal frame, each Kuhn-split into 6 tets.

    In metric space the lattice is cubic with the given spacing, so every answer is known:
    axis edges have length `spacing`, face diagonals spacing*sqrt2, body diagonals spacing*sqrt3.
    """
    points = vtkPoints()
    points.SetDataTypeToDouble()
    coords = []

    def pid(i, j, k):
        return (k * (n + 1) + j) * (n + 1) + i

    for k in range(n + 1):
        for j in range(n + 1):
            for i in range(n + 1):
                local = [i * spacing * sizes[0], j * spacing * sizes[1], k * spacing * sizes[2]]
                p = matvec(R, local)
                coords.append(p)
                points.InsertNextPoint(p)
    grid = vtkUnstructuredGrid()
    grid.SetPoints(points)
    grid.Allocate(6 * n ** 3)
    for k in range(n):
        for j in range(n):
            for i in range(n):
                corner = lambda b: pid(i + (b & 1), j + ((b >> 1) & 1), k + ((b >> 2) & 1))
                for a, b in KUHN_PATHS:
                    tet = [corner(0), corner(a), corner(b), corner(7)]
                    if signed_volume(*[coords[t] for t in tet]) < 0:
                        tet[1], tet[2] = tet[2], tet[1]
                    grid.InsertNextCell(VTK_TETRA, 4, tet)
    metric = metric_from_sizes(R, sizes)
    array = array_type()
    array.SetName(name)
    array.SetNumberOfComponents(components)
    for _ in range(points.GetNumberOfPoints()):
        if components == 6:
            array.InsertNextTuple(metric)
        else:
            xx, yy, zz, xy, yz, xz = metric
            array.InsertNextTuple([xx, xy, xz, xy, yy, yz, xz, yz, zz])
    grid.GetPointData().AddArray(array)
    grid.GetPointData().SetActiveTensors(name)
    return grid


def producer(dataset):
    """A pipeline source that serves an in-memory VTK dataset."""
    source = simple.TrivialProducer()
    source.GetClientSideObject().SetOutput(dataset)
    source.UpdatePipeline()
    return source


def field_value(dataset, name, component=0):
    array = dataset.GetFieldData().GetArray(name)
    check(array is not None, "field data array %s missing" % name)
    return array.GetComponent(0, component)


def cell_values(dataset, name):
    array = dataset.GetCellData().GetArray(name)
    check(array is not None, "cell array %s missing" % name)
    return [array.GetValue(i) for i in range(array.GetNumberOfTuples())]
