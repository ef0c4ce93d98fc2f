"""Inputs of the robustness sweep (run_sweep.sh): 36 small .vtu grids with a point metric
(or only a field) that probe what the mesher was not tuned on: scale and offset, non-convex and
thin domains, mixed and irregular input cells, several components or non-manifold contact,
10^3..10^4 anisotropy, metric jumps, rotated 6/9-component and float32 metrics, and inputs it
must refuse. Each case below says what it probes and what `metricalign adapt` should do:
"mesh" = a valid mesh (the summary may list targets not met), "refuse" = exit 1 with a clear
message. Inputs are deterministic (fixed seed), so figures stay comparable between runs.

Usage: pvpython make_inputs.py OUTDIR [CASE ...]   (all cases when none is named)
       pvpython make_inputs.py --list              (one line per case: NAME EXPECT [slow])
  env: METRICALIGN  the metricalign CLI, for the box grids, analytic and Hessian metrics
                    (default: metricalign on PATH; run_sweep.sh passes BUILD_DIR/bin/metricalign)
Needs vtk and numpy: ParaView's pvpython has both (plain python3 here has neither).
Helper grids box10/12/30.vtu (`metricalign box N`) are written to OUTDIR beside the cases.
"""
import os
import subprocess
import sys

# name, expected result, slow (> 300 s for one run), what it probes.
CASES = [
    ("c00_ref", "mesh", False,
     "reference: 10^3 box (6000 tets), analytic cube-linear h0 = 0.01, h = 0.1 (10:1 layer at "
     "z = 0.5); the c01/c02 variants should give its figures"),
    ("c01_mm", "mesh", False,
     "c00_ref scaled by 1e3 (millimetres), metric by 1e-6: scale invariance"),
    ("c01_mm_off1e5", "mesh", False,
     "c01_mm translated by 1e5: coordinates 100x the extent"),
    ("c01_mm_off1e6", "mesh", False,
     "c01_mm translated by 1e6"),
    ("c01_unit_off1e6", "mesh", False,
     "unit box translated by 1e6: sizes 1e-8 of the coordinates"),
    ("c02_tiny", "mesh", False,
     "c00_ref scaled by 1e-3 (sizes down to 1e-5): absolute tolerances"),
    ("c02_tiny_off1", "mesh", False,
     "c02_tiny translated by 1"),
    ("c03_L_uniform", "mesh", False,
     "L-shape of 12^3 hexes minus a quarter, uniform h = 0.05: re-entrant edge, hex input"),
    ("c03_L_cl", "mesh", False,
     "L-shape, cube-linear layer at z = 0.5 across the re-entrant edge"),
    ("c03_L_xlayer", "mesh", False,
     "L-shape, the layer at x = 0.5: it runs into the re-entrant edge"),
    ("c04_slab_h05", "mesh", False,
     "thin slab 1 x 1 x 0.02 (20x20x2 hexes), h = 0.05 > thickness"),
    ("c04_slab_h015", "mesh", False,
     "thin slab, h = 0.015 (about one layer); ~1 min"),
    ("c04_slab_aniso", "mesh", False,
     "thin slab, hx = hy = 0.05, hz = 0.004 (5 layers)"),
    ("c05_mixed_cl", "mesh", False,
     "8^3 conforming mix of hexes, wedges, pyramids and tets, cube-linear: cell decomposition"),
    ("c06_cyl_field", "refuse", False,
     "cylinder r = 0.5 (hex annulus, wedge core) with a field u and no metric: must say that "
     "there is no 'Metric' array"),
    ("c06_cyl_metric", "mesh", False,
     "c06_cyl_field's Hessian metric (complexity 2000, hmax 0.1): curved boundary, curved layer"),
    ("c07_shock_field", "refuse", False,
     "30^3 box with an oblique shock field u and no metric: refusal"),
    ("c07_shock_metric", "mesh", False,
     "Hessian metric of the shock (complexity 3000): flat regions get h_max = the domain diagonal"),
    ("c07_shock_metric_hmax", "mesh", False,
     "the same with --hmax 0.1"),
    ("c08_two_boxes", "mesh", False,
     "two disjoint unit boxes (6^3 hexes each), h = 0.1: two components"),
    ("c08_edge_cubes", "mesh", False,
     "two cubes sharing only an edge: non-manifold edge"),
    ("c08_vertex_cubes", "mesh", False,
     "two cubes sharing only a vertex: non-manifold vertex"),
    ("c08_touch_faces", "mesh", False,
     "two cubes sharing half a face (conforming nodes): a step"),
    ("c09_aniso1e4_rot", "mesh", True,
     "10^4:1 layer on the oblique plane normal (1,1,1), hn = 1e-5 + 0.2 |d|, tangential 0.1, on "
     "the 10^3 box"),
    ("c09_jump1000", "mesh", False,
     "metric jump x1000 (h 0.01 in [0.8,1]^3, 0.316 elsewhere), no gradation"),
    ("c09_aniso1e4_const", "mesh", False,
     "constant hx = hy = 20, hz = 2e-3 in the unit box: sizes larger than the domain, which the "
     "summary should name among the targets not met; ~1 min"),
    ("c09_aniso1e4_cl", "mesh", True,
     "analytic cube-linear h0 = 1e-5 on the 10^3 box: a 10^4:1 layer the input does not resolve"),
    ("c09_aniso1e4_slab", "mesh", False,
     "slab 10 x 10 x 0.01 (10x10x2 hexes), h = 1, 1, 1e-4: constant 10^4:1 that fits; ~1 min"),
    ("c09_aniso1e3_slab", "mesh", False,
     "the same slab with hz = 1e-3: 10^3:1"),
    ("c09_aniso1e4_graded", "mesh", False,
     "box graded in z along the cube-linear layer h0 = 1e-5 (the input resolves the 10^4:1 "
     "layer); up to 3 min"),
    ("c10_jitter_cl", "mesh", False,
     "12^3 box tets with jittered interior points, cube-linear"),
    ("c10_delaunay_cl", "mesh", False,
     "Delaunay tets of a boundary grid + 1500 random points (input slivers), cube-linear"),
    ("c11_rot6", "mesh", False,
     "layer on the oblique plane normal (1,2,3), hn = 0.01 + 0.2 |d|, 6 components"),
    ("c11_rot9", "mesh", False,
     "the same metric as 9 components: c11_rot6's figures"),
    ("c11_rot9_nonsym", "refuse", False,
     "9 components with XY x1.5 (YX not): must refuse a non-symmetric tensor"),
    ("c11_rot6_float32", "mesh", False,
     "c11_rot6's metric stored as float32: c11_rot6's figures within round-off"),
]


def cli(*args):
    """Runs the metricalign CLI (env METRICALIGN) with its output discarded."""
    command = [os.environ.get("METRICALIGN", "metricalign")] + [str(a) for a in args]
    subprocess.run(command, check=True, stdout=subprocess.DEVNULL)


# ----------------------------------------------------------------------------- grids and metrics
# (imported lazily so that --list runs without vtk and numpy)
def setup():
    global np, vtkPoints, vtkIdList, vtkUnstructuredGrid, vtkPolyData, vtkDelaunay2D, vtkDelaunay3D
    global VTK_TETRA, VTK_HEXAHEDRON, VTK_WEDGE, VTK_PYRAMID, numpy_to_vtk, vtk_to_numpy
    global vtkXMLUnstructuredGridReader, vtkXMLUnstructuredGridWriter
    import numpy as np
    from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy
    from vtkmodules.vtkCommonCore import vtkIdList, vtkPoints
    from vtkmodules.vtkCommonDataModel import (VTK_HEXAHEDRON, VTK_PYRAMID, VTK_TETRA, VTK_WEDGE,
                                               vtkPolyData, vtkUnstructuredGrid)
    from vtkmodules.vtkFiltersCore import vtkDelaunay2D, vtkDelaunay3D
    from vtkmodules.vtkIOXML import vtkXMLUnstructuredGridReader, vtkXMLUnstructuredGridWriter


def read(name):
    reader = vtkXMLUnstructuredGridReader()
    reader.SetFileName(name)
    reader.Update()
    return reader.GetOutput()


def write(grid, name):
    writer = vtkXMLUnstructuredGridWriter()
    writer.SetFileName(name)
    writer.SetInputData(grid)
    writer.SetDataModeToBinary()
    writer.Write()


def make_grid(P, cells):
    """Unstructured grid of points P (n,3) and cells [(vtk type, point ids)]."""
    grid = vtkUnstructuredGrid()
    pts = vtkPoints()
    pts.SetDataTypeToDouble()
    pts.SetData(numpy_to_vtk(np.ascontiguousarray(P, dtype=np.float64), deep=1))
    grid.SetPoints(pts)
    grid.Allocate(len(cells))
    for cell_type, conn in cells:
        ids = vtkIdList()
        for c in conn:
            ids.InsertNextId(int(c))
        grid.InsertNextCell(cell_type, ids)
    return grid


def points(grid):
    return vtk_to_numpy(grid.GetPoints().GetData()).astype(np.float64)


def set_points(grid, P):
    grid.GetPoints().SetData(numpy_to_vtk(P, deep=1))


def diag_metric(hx, hy, hz):
    """(n,3,3) metrics diag(hx^-2, hy^-2, hz^-2)."""
    M = np.zeros((len(hx), 3, 3))
    M[:, 0, 0], M[:, 1, 1], M[:, 2, 2] = hx ** -2.0, hy ** -2.0, hz ** -2.0
    return M


def cube_linear(P, h0=0.01, h=0.1):
    """UGAWG cube-linear: hx = hy = h, hz = h0 + 2 (h - h0) |z - 0.5|."""
    hz = h0 + 2 * (h - h0) * np.abs(P[:, 2] - 0.5)
    one = np.full(len(P), h)
    return diag_metric(one, one, hz)


def layer_metric(P, normal, hn):
    """Size hn along the unit `normal`, 0.1 across it."""
    R = np.linalg.qr(np.c_[normal, [1, 0, 0], [0, 1, 0]])[0]
    tangential = np.full(len(P), 0.1)
    return np.einsum("ij,njk,lk->nil", R, diag_metric(hn, tangential, tangential), R)


def set_array(grid, name, values, ftype=None):
    """Point array from values (float64 unless ftype is given)."""
    a = numpy_to_vtk(np.ascontiguousarray(values, dtype=ftype or np.float64), deep=1)
    a.SetName(name)
    grid.GetPointData().AddArray(a)


def set_metric(grid, M, comps=6, ftype=None):
    """Point array 'Metric': 6 components in VTK order XX YY ZZ XY YZ XZ, or all 9."""
    if comps == 6:
        v = np.stack([M[:, 0, 0], M[:, 1, 1], M[:, 2, 2], M[:, 0, 1], M[:, 1, 2], M[:, 0, 2]],
                     axis=1)
    else:
        v = M.reshape(-1, 9)
    set_array(grid, "Metric", v, ftype)


def hex_ids(nx, ny, nz):
    """Point id of (i, j, k) and the 8 ids of hex (i, j, k) on an (nx+1)(ny+1)(nz+1) lattice."""
    def g(i, j, k):
        return (i * (ny + 1) + j) * (nz + 1) + k

    def hexa(i, j, k):
        return [g(i, j, k), g(i + 1, j, k), g(i + 1, j + 1, k), g(i, j + 1, k),
                g(i, j, k + 1), g(i + 1, j, k + 1), g(i + 1, j + 1, k + 1), g(i, j + 1, k + 1)]
    return g, hexa


def lattice(xs, ys, zs):
    X, Y, Z = np.meshgrid(xs, ys, zs, indexing="ij")
    return np.stack([X.ravel(), Y.ravel(), Z.ravel()], axis=1)


def hex_block(nx, ny, nz, lo, hi, keep=None):
    """Hexes of a box lattice, keep(i, j, k) -> bool on cell indices; unused points removed."""
    P = lattice(*[np.linspace(lo[d], hi[d], n + 1) for d, n in enumerate((nx, ny, nz))])
    _, hexa = hex_ids(nx, ny, nz)
    cells = [(VTK_HEXAHEDRON, hexa(i, j, k))
             for i in range(nx) for j in range(ny) for k in range(nz)
             if keep is None or keep(i, j, k)]
    used = sorted({c for _, conn in cells for c in conn})
    remap = {old: new for new, old in enumerate(used)}
    return P[used], [(t, [remap[c] for c in conn]) for t, conn in cells]


def signed_volumes(grid):
    """Signed volumes of the cells of a tet-only grid."""
    P = points(grid)
    conn = vtk_to_numpy(grid.GetCells().GetConnectivityArray()).reshape(-1, 4)
    a, b, c, d = (P[conn[:, k]] for k in range(4))
    return np.einsum("ij,ij->i", b - a, np.cross(c - a, d - a)) / 6.0


# ----------------------------------------------------------------------------- case groups
# Each group writes all its cases (some share a random stream or a base grid).
def box(out, n):
    """OUTDIR/boxN.vtu: `metricalign box N` (N^3 hexes split into 6 tets each)."""
    name = os.path.join(out, "box%d.vtu" % n)
    if not os.path.exists(name):
        cli("box", n, "-o", name)
    return name


def group_ref(out):
    cli("analytic", box(out, 10), "--kind", "cube-linear", "--h0", 0.01, "--h", 0.1,
        "-o", os.path.join(out, "c00_ref.vtu"))


def group_scaled(out):
    ref = os.path.join(out, "c00_ref.vtu")
    if not os.path.exists(ref):
        group_ref(out)
    for name, scale, offset in [("c01_mm", 1e3, 0.0), ("c01_mm_off1e5", 1e3, 1e5),
                                ("c01_mm_off1e6", 1e3, 1e6), ("c01_unit_off1e6", 1.0, 1e6),
                                ("c02_tiny", 1e-3, 0.0), ("c02_tiny_off1", 1e-3, 1.0)]:
        g = read(ref)
        P = points(g)
        set_points(g, P * scale + offset)
        g.GetPointData().RemoveArray("Metric")
        set_metric(g, cube_linear(P) / scale ** 2)
        write(g, os.path.join(out, name + ".vtu"))


def group_L(out):
    n = 12
    P, cells = hex_block(n, n, n, (0, 0, 0), (1, 1, 1),
                         keep=lambda i, j, k: not (i >= n // 2 and j >= n // 2))
    for name, M in [("c03_L_uniform", diag_metric(*(np.full(len(P), 0.05),) * 3)),
                    ("c03_L_cl", cube_linear(P)),
                    # cube-linear with x and z swapped: the layer x = 0.5 meets the re-entrant edge
                    ("c03_L_xlayer", cube_linear(P[:, [2, 1, 0]])[:, ::-1, ::-1])]:
        g = make_grid(P, cells)
        set_metric(g, M)
        write(g, os.path.join(out, name + ".vtu"))


def group_slab(out):
    P, cells = hex_block(20, 20, 2, (0, 0, 0), (1, 1, 0.02))
    one = np.ones(len(P))
    for name, M in [("c04_slab_h05", diag_metric(0.05 * one, 0.05 * one, 0.05 * one)),
                    ("c04_slab_h015", diag_metric(0.015 * one, 0.015 * one, 0.015 * one)),
                    ("c04_slab_aniso", diag_metric(0.05 * one, 0.05 * one, 0.004 * one))]:
        g = make_grid(P, cells)
        set_metric(g, M)
        write(g, os.path.join(out, name + ".vtu"))


def group_mixed(out):
    """8^3 unit box: hexes for i < 2, wedges (two per cube) for i < 4, then cubes split into
    pyramids on their centre; for i >= 6 the faces other than x0 are split into tets, so that
    every shared face is a triangle pair or a quad on both sides (conforming)."""
    n = 8
    h = 1.0 / n
    P = list(lattice(*(np.linspace(0, 1, n + 1),) * 3))
    _, hexa = hex_ids(n, n, n)
    cells = []

    def tet(a, b, c, d):
        v = np.dot(P[b] - P[a], np.cross(P[c] - P[a], P[d] - P[a]))
        cells.append((VTK_TETRA, [a, b, c, d] if v > 0 else [a, c, b, d]))

    def pyramid(quad, apex):
        q = np.array([P[c] for c in quad])
        if np.dot(np.cross(q[1] - q[0], q[2] - q[0]), P[apex] - q[0]) < 0:
            quad = quad[::-1]
        cells.append((VTK_PYRAMID, list(quad) + [apex]))

    def wedge(tri0, tri1):
        q = np.array([P[c] for c in tri0])
        if np.dot(np.cross(q[1] - q[0], q[2] - q[0]), P[tri1[0]] - q[0]) > 0:
            tri0, tri1 = [tri0[0], tri0[2], tri0[1]], [tri1[0], tri1[2], tri1[1]]
        cells.append((VTK_WEDGE, list(tri0) + list(tri1)))

    for i in range(n):
        for j in range(n):
            for k in range(n):
                c = hexa(i, j, k)
                faces = {"x0": [c[0], c[3], c[7], c[4]], "x1": [c[1], c[2], c[6], c[5]],
                         "y0": [c[0], c[1], c[5], c[4]], "y1": [c[3], c[2], c[6], c[7]],
                         "z0": [c[0], c[1], c[2], c[3]], "z1": [c[4], c[5], c[6], c[7]]}
                if i < 2:
                    cells.append((VTK_HEXAHEDRON, c))
                elif i < 4:
                    wedge([c[0], c[1], c[2]], [c[4], c[5], c[6]])
                    wedge([c[0], c[2], c[3]], [c[4], c[6], c[7]])
                else:
                    P.append(np.array([(i + 0.5) * h, (j + 0.5) * h, (k + 0.5) * h]))
                    centre = len(P) - 1
                    for face_name, f in faces.items():
                        if i < 6 or (i == 6 and face_name == "x0"):
                            pyramid(f, centre)
                        else:  # split on the diagonal from the smallest id: neighbours agree
                            m = int(np.argmin(f))
                            a, b, cc, d = f[m:] + f[:m]
                            tet(a, b, cc, centre)
                            tet(a, cc, d, centre)
    P = np.array(P)
    g = make_grid(P, cells)
    set_metric(g, cube_linear(P))
    write(g, os.path.join(out, "c05_mixed_cl.vtu"))


def group_cylinder(out):
    """Cylinder r = 0.5, height 1: hexes on r in [0.15, 0.5] (radial spacing finest at the layer
    r = 0.3), wedges on a Delaunay disk inside; u = tanh((r - 0.3) / 0.02)."""
    rs = [0.15]
    while rs[-1] < 0.5:
        rs.append(rs[-1] + 0.004 + 0.12 * abs(rs[-1] - 0.3))
    rs = np.array(rs)
    rs = 0.15 + (rs - 0.15) * (0.35 / (rs[-1] - 0.15))
    nt, nz = 80, 16
    th = np.linspace(0, 2 * np.pi, nt, endpoint=False)
    inner = [(0.0, 0.0)]
    for r, m in [(0.05, 16), (0.1, 40)]:
        angles = np.linspace(0, 2 * np.pi, m, endpoint=False) + 0.1
        inner += [(r * np.cos(t), r * np.sin(t)) for t in angles]
    ring = [(rs[0] * np.cos(t), rs[0] * np.sin(t)) for t in th]
    disk = np.array(inner + ring)
    pd = vtkPolyData()
    vp = vtkPoints()
    vp.SetData(numpy_to_vtk(np.c_[disk, np.zeros(len(disk))], deep=1))
    pd.SetPoints(vp)
    delaunay = vtkDelaunay2D()
    delaunay.SetInputData(pd)
    delaunay.Update()
    tris = vtk_to_numpy(delaunay.GetOutput().GetPolys().GetConnectivityArray()).reshape(-1, 3)
    # 2D nodes: the disk (inner points, then ring 0), then rings 1.. of the annulus
    nodes = list(disk)
    rings = [[len(inner) + j for j in range(nt)]]
    for r in rs[1:]:
        rings.append(list(range(len(nodes), len(nodes) + nt)))
        nodes += [(r * np.cos(t), r * np.sin(t)) for t in th]
    nodes = np.array(nodes)
    n2 = len(nodes)
    P = np.array([(x, y, z) for z in np.linspace(0, 1, nz + 1) for (x, y) in nodes])
    cells = []
    for kz in range(nz):
        o0, o1 = kz * n2, (kz + 1) * n2
        for t in tris:
            a = nodes[t]
            cross = ((a[1, 0] - a[0, 0]) * (a[2, 1] - a[0, 1])
                     - (a[1, 1] - a[0, 1]) * (a[2, 0] - a[0, 0]))
            tt = t if cross < 0 else t[[0, 2, 1]]  # bottom triangle normal -z (away from the top)
            cells.append((VTK_WEDGE, [o0 + tt[0], o0 + tt[1], o0 + tt[2],
                                      o1 + tt[0], o1 + tt[1], o1 + tt[2]]))
        for ir in range(len(rings) - 1):
            for j in range(nt):
                jn = (j + 1) % nt
                # counter-clockwise seen from +z
                q = [rings[ir][j], rings[ir + 1][j], rings[ir + 1][jn], rings[ir][jn]]
                cells.append((VTK_HEXAHEDRON, [o0 + q[0], o0 + q[1], o0 + q[2], o0 + q[3],
                                               o1 + q[0], o1 + q[1], o1 + q[2], o1 + q[3]]))
    g = make_grid(P, cells)
    set_array(g, "u", np.tanh((np.hypot(P[:, 0], P[:, 1]) - 0.3) / 0.02))
    field = os.path.join(out, "c06_cyl_field.vtu")
    write(g, field)
    cli("metric", field, "--field", "u", "--complexity", 2000, "--hmax", 0.1,
        "-o", os.path.join(out, "c06_cyl_metric.vtu"))


def group_shock(out):
    g = read(box(out, 30))
    P = points(g)
    set_array(g, "u", np.tanh((P[:, 0] + 0.3 * P[:, 1] - 0.5) / 0.01))
    field = os.path.join(out, "c07_shock_field.vtu")
    write(g, field)
    cli("metric", field, "--field", "u", "--complexity", 3000,
        "-o", os.path.join(out, "c07_shock_metric.vtu"))
    cli("metric", field, "--field", "u", "--complexity", 3000, "--hmax", 0.1,
        "-o", os.path.join(out, "c07_shock_metric_hmax.vtu"))


def group_multi(out):
    for name, offsets in [("c08_two_boxes", [(0, 0, 0), (2, 0, 0)]),
                          ("c08_edge_cubes", [(0, 0, 0), (1, 1, 0)]),
                          ("c08_vertex_cubes", [(0, 0, 0), (1, 1, 1)]),
                          ("c08_touch_faces", [(0, 0, 0), (1, 0.5, 0)])]:
        blocks, cells, base = [], [], 0
        for o in offsets:
            P, block_cells = hex_block(6, 6, 6, o, tuple(np.add(o, 1)))
            blocks.append(P)
            cells += [(t, [c + base for c in conn]) for t, conn in block_cells]
            base += len(P)
        P = np.vstack(blocks)
        # merge coincident points
        _, first, inverse = np.unique(np.round(P * 1e9).astype(np.int64), axis=0,
                                      return_index=True, return_inverse=True)
        inverse = inverse.ravel()
        P = P[first]
        g = make_grid(P, [(t, [int(inverse[c]) for c in conn]) for t, conn in cells])
        set_metric(g, diag_metric(*(np.full(len(P), 0.1),) * 3))
        write(g, os.path.join(out, name + ".vtu"))


def group_extreme(out):
    box10 = box(out, 10)
    g = read(box10)
    P = points(g)
    normal = np.ones(3) / np.sqrt(3)
    set_metric(g, layer_metric(P, normal, 1e-5 + 0.2 * np.abs((P - 0.5) @ normal)))
    write(g, os.path.join(out, "c09_aniso1e4_rot.vtu"))
    g = read(box10)
    h = np.where((P >= 0.8 - 1e-9).all(axis=1), 0.01, 0.01 * np.sqrt(1000))
    set_metric(g, diag_metric(h, h, h))
    write(g, os.path.join(out, "c09_jump1000.vtu"))
    g = read(box10)
    one = np.ones(len(P))
    set_metric(g, diag_metric(20 * one, 20 * one, 2e-3 * one))
    write(g, os.path.join(out, "c09_aniso1e4_const.vtu"))
    cli("analytic", box10, "--kind", "cube-linear", "--h0", 1e-5,
        "-o", os.path.join(out, "c09_aniso1e4_cl.vtu"))


def group_aniso_slab(out):
    P, cells = hex_block(10, 10, 2, (0, 0, 0), (10, 10, 0.01))
    one = np.ones(len(P))
    for name, hz in [("c09_aniso1e4_slab", 1e-4), ("c09_aniso1e3_slab", 1e-3)]:
        g = make_grid(P, cells)
        set_metric(g, diag_metric(one, one, hz * one))
        write(g, os.path.join(out, name + ".vtu"))


def group_graded(out):
    """10 x 10 x nz hexes, z nodes spaced 2 hz(z) of cube-linear h0 = 1e-5 from the layer out."""
    def hz(z):
        return 1e-5 + 2 * (0.1 - 1e-5) * abs(z - 0.5)
    zs = [0.5]
    while zs[-1] < 1:
        zs.append(zs[-1] + 2 * hz(zs[-1]))
    zs = np.array(zs)
    zs = 0.5 + (zs - 0.5) * 0.5 / (zs[-1] - 0.5)
    z = np.unique(np.r_[1 - zs, zs])
    xs = np.linspace(0, 1, 11)
    P = lattice(xs, xs, z)
    nx, ny, nz = 10, 10, len(z) - 1
    _, hexa = hex_ids(nx, ny, nz)
    cells = [(VTK_HEXAHEDRON, hexa(i, j, k))
             for i in range(nx) for j in range(ny) for k in range(nz)]
    g = make_grid(P, cells)
    set_metric(g, cube_linear(P, 1e-5, 0.1))
    write(g, os.path.join(out, "c09_aniso1e4_graded.vtu"))


def group_jitter(out):
    rng = np.random.default_rng(7)
    g = read(box(out, 12))
    P = points(g)
    h = 1 / 12.0
    inner = np.all((P > 1e-9) & (P < 1 - 1e-9), axis=1)
    for amp in (0.3, 0.25, 0.2, 0.15, 0.1):  # the largest jitter that keeps every tet positive
        Q = P.copy()
        Q[inner] += rng.uniform(-amp * h, amp * h, (inner.sum(), 3))
        set_points(g, Q)
        if signed_volumes(g).min() > 0:
            break
    set_metric(g, cube_linear(Q))
    write(g, os.path.join(out, "c10_jitter_cl.vtu"))
    s = np.linspace(0, 1, 11)
    B = lattice(s, s, s)
    B = B[np.any((B < 1e-9) | (B > 1 - 1e-9), axis=1)]
    pd = vtkPolyData()
    vp = vtkPoints()
    vp.SetData(numpy_to_vtk(np.vstack([B, rng.uniform(0.03, 0.97, (1500, 3))]), deep=1))
    pd.SetPoints(vp)
    delaunay = vtkDelaunay3D()
    delaunay.SetInputData(pd)
    delaunay.Update()
    g = delaunay.GetOutput()
    set_metric(g, cube_linear(points(g)))
    write(g, os.path.join(out, "c10_delaunay_cl.vtu"))


def group_nine(out):
    box10 = box(out, 10)
    g = read(box10)
    P = points(g)
    normal = np.array([1.0, 2.0, 3.0])
    normal /= np.linalg.norm(normal)
    M = layer_metric(P, normal, 0.01 + 0.2 * np.abs((P - 0.5) @ normal))
    g6 = read(box10)
    set_metric(g6, M)
    write(g6, os.path.join(out, "c11_rot6.vtu"))
    set_metric(g, M, comps=9)
    write(g, os.path.join(out, "c11_rot9.vtu"))
    g = read(box10)
    nonsym = M.copy()
    nonsym[:, 0, 1] *= 1.5
    set_metric(g, nonsym, comps=9)
    write(g, os.path.join(out, "c11_rot9_nonsym.vtu"))
    g = read(box10)
    set_metric(g, M, ftype=np.float32)
    write(g, os.path.join(out, "c11_rot6_float32.vtu"))


GROUPS = [
    (group_ref, ["c00_ref"]),
    (group_scaled, ["c01_mm", "c01_mm_off1e5", "c01_mm_off1e6", "c01_unit_off1e6", "c02_tiny",
                    "c02_tiny_off1"]),
    (group_L, ["c03_L_uniform", "c03_L_cl", "c03_L_xlayer"]),
    (group_slab, ["c04_slab_h05", "c04_slab_h015", "c04_slab_aniso"]),
    (group_mixed, ["c05_mixed_cl"]),
    (group_cylinder, ["c06_cyl_field", "c06_cyl_metric"]),
    (group_shock, ["c07_shock_field", "c07_shock_metric", "c07_shock_metric_hmax"]),
    (group_multi, ["c08_two_boxes", "c08_edge_cubes", "c08_vertex_cubes", "c08_touch_faces"]),
    (group_extreme, ["c09_aniso1e4_rot", "c09_jump1000", "c09_aniso1e4_const", "c09_aniso1e4_cl"]),
    (group_aniso_slab, ["c09_aniso1e4_slab", "c09_aniso1e3_slab"]),
    (group_graded, ["c09_aniso1e4_graded"]),
    (group_jitter, ["c10_jitter_cl", "c10_delaunay_cl"]),
    (group_nine, ["c11_rot6", "c11_rot9", "c11_rot9_nonsym", "c11_rot6_float32"]),
]


def main():
    if sys.argv[1:] == ["--list"]:
        for name, expect, slow, _ in CASES:
            print(" ".join([name, expect] + (["slow"] if slow else [])))
        return
    if len(sys.argv) < 2 or sys.argv[1].startswith("-"):
        sys.exit(__doc__)
    out, wanted = sys.argv[1], sys.argv[2:]
    known = [name for name, _, _, _ in CASES]
    assert sorted(known) == sorted(n for _, names in GROUPS for n in names)
    unknown = [name for name in wanted if name not in known]
    if unknown:
        sys.exit("make_inputs.py: unknown case(s) %s; --list names them" % " ".join(unknown))
    setup()
    os.makedirs(out, exist_ok=True)
    for group, names in GROUPS:
        if not wanted or set(names) & set(wanted):
            group(out)
            print("wrote", " ".join(names))


main()
