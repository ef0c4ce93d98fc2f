"""What a perfectly structured mesh scores on polar-1 (prints figures; not a test).

The best a metric-orthogonal generator can aim for is a lattice along the metric's principal
directions. On polar-1 those are the radial, tangential and axial directions, so such a lattice is
the (r, theta, z) grid: radial layers one radial size apart, z-layers 0.1 apart, and a constant
angle step. Each cell is split into 5 tets (4 right-corner tets and a central one, alternating
parity, as the orthogonal lattice does) or 6 (Kuhn). The grid covers the sector 0.25 <= r <= 0.75,
z in [0, 1], at most 30 angle steps. It is measured by `metricalign quality` in the analytic
polar-1 metric, like the adapted meshes.

On the curved layer the frame turns by the angle step across a cell. A tangential edge then has a
radial component of about t^2 / (4 r) in the cell-mean metric, against a tangential one of t: in
metric units a ratio of t h_t / (4 r h_r). That is 5 at r = 0.5 with h_r = 0.001 and t = h_t =
0.1, so no right angle survives there unless the angle step is much finer than the metric asks.

    pvpython Testing/Benchmarks/structured_polar_bound.py --build build [--h0 0.001]
        [--spacings 1,0.5,0.3] [--splits five,six]
"""
import argparse
import json
import math
import os
import subprocess
import sys
import tempfile

import numpy as np
from vtkmodules.util.numpy_support import numpy_to_vtk, numpy_to_vtkIdTypeArray
from vtkmodules.vtkCommonCore import vtkPoints
from vtkmodules.vtkCommonDataModel import VTK_TETRA, vtkCellArray, vtkUnstructuredGrid
from vtkmodules.vtkIOXML import vtkXMLUnstructuredGridWriter

H_TANGENTIAL = 0.1
Z_STEP = 0.1
MAX_ANGLE_STEPS = 30

# Cell corners are numbered a + 2b + 4c for the offsets (a, b, c) in (r, theta, z).
FIVE_TET_SPLITS = (
    ([(0, (1, 2, 4)), (3, (2, 1, 7)), (5, (4, 7, 1)), (6, (7, 4, 2))], (1, 2, 4, 7)),
    ([(1, (0, 3, 5)), (2, (3, 0, 6)), (4, (5, 6, 0)), (7, (6, 5, 3))], (0, 3, 5, 6)),
)
KUHN_TETS = ((0, 1, 3, 7), (0, 1, 5, 7), (0, 2, 3, 7), (0, 2, 6, 7), (0, 4, 5, 7), (0, 4, 6, 7))


def radial_layers(h0):
    """Radii one radial size apart (midpoint rule) both ways from the layer at r = 0.5."""
    def size(r):
        return h0 + 2.0 * (0.1 - h0) * abs(r - 0.5)

    out, inward = [0.5], [0.5]
    while out[-1] < 0.75:
        out.append(out[-1] + size(out[-1] + 0.5 * size(out[-1])))
    while inward[-1] > 0.25:
        inward.append(inward[-1] - size(inward[-1] - 0.5 * size(inward[-1])))
    return np.array(sorted(inward[1:] + out))


def cell_tets(corners, parity, split):
    if split == "six":
        return [[corners[i] for i in tet] for tet in KUHN_TETS]
    corner_tets, centre = FIVE_TET_SPLITS[parity]
    tets = [[corners[v]] + [corners[n] for n in nbrs] for v, nbrs in corner_tets]
    return tets + [[corners[i] for i in centre]]


def structured_grid(h0, spacing, split):
    radii = radial_layers(h0)
    step = spacing * H_TANGENTIAL / 0.5  # angle step: `spacing` tangential sizes at r = 0.5
    steps = min(MAX_ANGLE_STEPS, int(round(0.5 * math.pi / step)))
    angles = 0.2 + step * np.arange(steps + 1)
    zs = np.arange(0.0, 1.0 + 1e-9, Z_STEP)
    r, t, z = np.meshgrid(radii, angles, zs, indexing="ij")
    points = np.stack([r * np.cos(t), r * np.sin(t), z], -1).reshape(-1, 3)
    nt, nz = len(angles), len(zs)

    def index(i, j, k):
        return (i * nt + j) * nz + k

    tets = []
    for i in range(len(radii) - 1):
        for j in range(nt - 1):
            for k in range(nz - 1):
                corners = [index(i + a, j + b, k + c) for c in (0, 1) for b in (0, 1)
                           for a in (0, 1)]
                tets += cell_tets(corners, (i + j + k) % 2, split)
    tets = np.array(tets, dtype=np.int64)
    x = points[tets]
    volume = np.einsum("ni,ni->n", x[:, 1] - x[:, 0],
                       np.cross(x[:, 2] - x[:, 0], x[:, 3] - x[:, 0]))
    tets[volume < 0] = tets[volume < 0][:, [0, 2, 1, 3]]
    return points, tets


def write_grid(points, tets, path):
    grid = vtkUnstructuredGrid()
    vtk_points = vtkPoints()
    vtk_points.SetData(numpy_to_vtk(points, deep=1))
    grid.SetPoints(vtk_points)
    cells = vtkCellArray()
    cells.SetData(4, numpy_to_vtkIdTypeArray(tets.ravel(), deep=1))
    grid.SetCells(VTK_TETRA, cells)
    writer = vtkXMLUnstructuredGridWriter()
    writer.SetFileName(path)
    writer.SetInputData(grid)
    if not writer.Write():
        sys.exit("cannot write " + path)


def measure(cli, path, h0, work):
    with_metric = os.path.join(work, "metric.vtu")
    subprocess.run([cli, "analytic", path, "--kind", "polar-1", "--h0", str(h0), "-o",
                    with_metric], check=True, stdout=subprocess.DEVNULL)
    out = subprocess.run([cli, "quality", with_metric, "--metric", "Metric"], check=True,
                         capture_output=True, text=True).stdout
    return json.loads(out)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--build", required=True, help="build directory (bin/metricalign)")
    parser.add_argument("--h0", type=float, default=0.001)
    parser.add_argument("--spacings", default="1,0.5,0.3",
                        help="angle steps, in tangential sizes at r = 0.5")
    parser.add_argument("--splits", default="five,six")
    args = parser.parse_args()
    cli = os.path.join(args.build, "bin", "metricalign")
    print("%-5s %7s %7s %7s %6s %6s %8s %9s %s" % ("split", "spacing", "tets", "band", "Qmean",
                                                  "Qmin", "aligned", "ortho med", "len"))
    with tempfile.TemporaryDirectory() as work:
        for split in args.splits.split(","):
            for spacing in (float(s) for s in args.spacings.split(",")):
                points, tets = structured_grid(args.h0, spacing, split)
                path = os.path.join(work, "grid.vtu")
                write_grid(points, tets, path)
                q = measure(cli, path, args.h0, work)
                print("%-5s %7.2f %7d %6.1f%% %6.3f %6.3f %7.1f%% %8.1f  %.2f-%.2f" % (
                    split, spacing, q["tets"], 100 * q["edges_in_band"], q["quality_mean"],
                    q["quality_min"], 100 * q["aligned_edge_fraction"],
                    q["orthogonality_median_deg"], q["edge_length_min"], q["edge_length_max"]))


if __name__ == "__main__":
    main()
