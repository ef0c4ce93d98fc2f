"""The adaptation loop in pvpython: analytic "solution" -> Metric From Field -> Metric Aligned
Mesher -> re-evaluate the solution on the new mesh -> ... for several cycles, printing the P1
interpolation error (L2, L-infinity) of the solution on each mesh, and a uniform mesh with the
same vertex count for comparison.

    pvpython Plugin/examples/adapt_loop.py [--plugin PATH] [--vertices N] [--cycles K]
                                           [--field plane|sphere]

The plugin is found from --plugin or $METRICALIGN_PLUGIN. One cycle in the GUI: select the
mesh carrying the solution, apply Metric From Field, then Metric Aligned Mesher (the mesher
carries the solution over with its field transfer), and recompute the solution on its output.
"""
import argparse
import math
import os
import sys

import numpy as np
from paraview import simple
from vtkmodules.numpy_interface import dataset_adapter as dsa
from vtkmodules.util.numpy_support import numpy_to_vtk
from vtkmodules.vtkCommonCore import vtkPoints
from vtkmodules.vtkCommonDataModel import VTK_TETRA, vtkUnstructuredGrid

KUHN_PATHS = [(1, 3), (1, 5), (2, 3), (2, 6), (4, 5), (4, 6)]
PLANE_NORMAL = np.array([1.0, 2.0, 0.5]) / math.sqrt(5.25)


def solution(kind, x):
    """Thin anisotropic layers (width ~ 1/40): an oblique plane, or a sphere of radius 0.6
    centred at a corner (a curved layer)."""
    if kind == "plane":
        return np.tanh(40.0 * (x @ PLANE_NORMAL - 0.5))
    r = np.linalg.norm(x - np.array([0.0, 0.0, 0.0]), axis=1)
    return np.tanh(40.0 * (r - 0.6))


def kuhn_box(n):
    """The unit box, n^3 cubes each split into 6 tets (positive)."""
    i, j, k = np.meshgrid(np.arange(n + 1), np.arange(n + 1), np.arange(n + 1), indexing="ij")
    pts = np.stack([i.T.ravel(), j.T.ravel(), k.T.ravel()], axis=1) / n
    pid = lambda a, b, c: (c * (n + 1) + b) * (n + 1) + a
    tets = []
    for c in range(n):
        for b in range(n):
            for a in range(n):
                corner = lambda m: pid(a + (m & 1), b + ((m >> 1) & 1), c + ((m >> 2) & 1))
                for p, q in KUHN_PATHS:
                    tets.append([corner(0), corner(p), corner(q), corner(7)])
    tets = np.array(tets)
    vol = signed_volumes(pts, tets)
    swap = vol < 0
    tets[swap, 1], tets[swap, 2] = tets[swap, 2].copy(), tets[swap, 1].copy()
    return make_grid(pts, tets)


def make_grid(pts, tets):
    grid = vtkUnstructuredGrid()
    vp = vtkPoints()
    vp.SetData(numpy_to_vtk(np.ascontiguousarray(pts, dtype=np.float64), deep=1))
    grid.SetPoints(vp)
    grid.Allocate(len(tets))
    for t in tets:
        grid.InsertNextCell(VTK_TETRA, 4, [int(v) for v in t])
    return grid


def signed_volumes(pts, tets):
    a, b, c, d = (pts[tets[:, m]] for m in range(4))
    return np.einsum("ij,ij->i", b - a, np.cross(c - a, d - a)) / 6.0


def tets_of(grid):
    g = dsa.WrapDataObject(grid)
    conn = np.asarray(g.Cells)
    types = np.asarray(g.CellTypes)
    if not np.all(types == VTK_TETRA):
        raise RuntimeError("expected a tetrahedral mesh")
    return np.asarray(g.Points), conn.reshape(-1, 5)[:, 1:]


# Barycentric sample points for the error: centroid, the 4 points (1/2 at a vertex), the 6
# edge midpoints and 4 face centroids (vertices are exact and left out).
def _samples():
    s = [[0.25] * 4]
    for i in range(4):
        b = [1.0 / 6] * 4
        b[i] = 0.5
        s.append(b)
    for i in range(4):
        for j in range(i + 1, 4):
            b = [0.0] * 4
            b[i] = b[j] = 0.5
            s.append(b)
    for i in range(4):
        b = [1.0 / 3] * 4
        b[i] = 0.0
        s.append(b)
    return np.array(s)


SAMPLES = _samples()


def interpolation_error(kind, grid):
    """(L2, L-infinity) of u - P1(u) on the mesh, by sampling every tet."""
    pts, tets = tets_of(grid)
    u = solution(kind, pts)
    vol = np.abs(signed_volumes(pts, tets))
    l2 = 0.0
    linf = 0.0
    corner = pts[tets]  # (T, 4, 3)
    uc = u[tets]  # (T, 4)
    for b in SAMPLES:
        x = np.einsum("k,tkd->td", b, corner)
        e = solution(kind, x) - uc @ b
        l2 += np.sum(vol * e * e) / len(SAMPLES)
        linf = max(linf, float(np.max(np.abs(e))))
    return math.sqrt(l2), linf


def with_solution(kind, grid):
    pts = np.asarray(dsa.WrapDataObject(grid).Points)
    arr = numpy_to_vtk(solution(kind, pts), deep=1)
    arr.SetName("u")
    out = vtkUnstructuredGrid()
    out.ShallowCopy(grid)
    out.GetPointData().AddArray(arr)
    return out


def producer(dataset):
    source = simple.TrivialProducer()
    source.GetClientSideObject().SetOutput(dataset)
    source.UpdatePipeline()
    return source


def adapt_cycle(kind, grid, vertices, placement="Standard", gradation=1.5, hmin=1e-4):
    """One cycle: solution -> metric -> mesh. Returns the new grid (and the achieved complexity)."""
    src = producer(with_solution(kind, grid))
    metric = simple.MetricFromField(Input=src, Field=["POINTS", "u"], TargetMode="Vertices",
                                    TargetVertices=vertices, HMin=hmin, Gradation=gradation)
    mesher = simple.MetricAlignedMesher(Input=metric, Metric=["POINTS", "Metric"], Placement=placement)
    mesher.UpdatePipeline()
    out = vtkUnstructuredGrid()
    out.DeepCopy(simple.servermanager.Fetch(mesher))
    metric_out = simple.servermanager.Fetch(metric)
    c = metric_out.GetFieldData().GetArray("MetricComplexity").GetValue(0)
    for proxy in (mesher, metric, src):
        simple.Delete(proxy)
    return out, c


def uniform_with(vertices):
    n = max(1, int(round(vertices ** (1.0 / 3.0) - 1)))
    return kuhn_box(n)


def load_plugin(path):
    path = path or os.environ.get("METRICALIGN_PLUGIN")
    if not path or not os.path.exists(path):
        sys.exit("give --plugin PATH or set METRICALIGN_PLUGIN to the MetricAlign plugin")
    simple.LoadPlugin(path, ns=vars(simple))


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--plugin")
    ap.add_argument("--vertices", type=float, default=5000)
    ap.add_argument("--cycles", type=int, default=4)
    ap.add_argument("--field", choices=["plane", "sphere"], default="plane")
    ap.add_argument("--placement", default="Standard")
    args = ap.parse_args()
    load_plugin(args.plugin)
    grid = kuhn_box(10)
    print("%-8s %9s %9s %12s %12s %12s" % ("cycle", "vertices", "tets", "complexity", "L2", "Linf"))
    l2, linf = interpolation_error(args.field, grid)
    print("%-8s %9d %9d %12s %12.4e %12.4e" % ("start", grid.GetNumberOfPoints(), grid.GetNumberOfCells(),
                                               "-", l2, linf))
    for cycle in range(1, args.cycles + 1):
        grid, c = adapt_cycle(args.field, grid, args.vertices, args.placement)
        l2, linf = interpolation_error(args.field, grid)
        print("%-8d %9d %9d %12.5g %12.4e %12.4e" % (cycle, grid.GetNumberOfPoints(),
                                                     grid.GetNumberOfCells(), c, l2, linf))
    uniform = uniform_with(grid.GetNumberOfPoints())
    l2u, linfu = interpolation_error(args.field, uniform)
    print("%-8s %9d %9d %12s %12.4e %12.4e" % ("uniform", uniform.GetNumberOfPoints(),
                                               uniform.GetNumberOfCells(), "-", l2u, linfu))
    print("L2 error ratio uniform / adapted at equal N: %.1f" % (l2u / l2))


if __name__ == "__main__":
    main()
