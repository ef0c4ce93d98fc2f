"""Independent validity checks of a Metric Aligned Mesher output (plain Python + numpy).

Nothing here uses the engine: the reference (input boundary surface, its ridges and corners) is
derived from the INPUT grid geometrically, and every output property is recomputed from the
output's points and cells. `validate()` returns a list of failure strings (empty = valid), so a
test can report every broken property of one case at once.
"""
import json
import math

import numpy as np
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkCommonDataModel import VTK_TETRA
from vtkmodules.vtkFiltersCore import vtkTriangleFilter
from vtkmodules.vtkFiltersGeometry import vtkDataSetSurfaceFilter

# Tet faces opposite each vertex, oriented outward for a positive tet.
TET_FACES = np.array([[1, 2, 3], [0, 3, 2], [0, 1, 3], [0, 2, 1]])
# Stages of the run summary (Core/adapt/MeshAdapter.h) and its count keys.
SUMMARY_STAGES = ["check", "surface", "cleanup", "placement", "cleanup_after_placement", "optimisation",
                  "refill", "refill_optimisation", "repair", "output"]
SUMMARY_KEYS = ["seconds", "input_vertices", "input_tets", "vertices", "tets", "inserted",
                "split", "collapsed", "swapped", "smoothed", "ridge_edges", "corners",
                "iterations", "predicted_tets", "edges_in_band", "quality_min", "quality_mean",
                "edge_length_min", "edge_length_max", "targets_not_met"]
SUMMARY_NAME = "MetricAlignedMesherSummaryJSON"


# ----------------------------------------------------------------------------- raw arrays
def points_of(dataset):
    if dataset.GetPoints() is None or dataset.GetNumberOfPoints() == 0:
        return np.zeros((0, 3))
    return vtk_to_numpy(dataset.GetPoints().GetData()).astype(np.float64)


def tets_of(grid):
    """(cells as an (n,4) array, None) when every cell is a tet, else (None, message)."""
    n = grid.GetNumberOfCells()
    if n == 0:
        return np.zeros((0, 4), dtype=np.int64), None
    types = vtk_to_numpy(grid.GetCellTypesArray())
    if np.any(types != VTK_TETRA):
        bad = np.unique(types[types != VTK_TETRA])
        return None, "%d of %d cells are not tets (VTK types %s)" % (
            int(np.sum(types != VTK_TETRA)), n, bad.tolist())
    cells = grid.GetCells()
    offsets = vtk_to_numpy(cells.GetOffsetsArray()).astype(np.int64)
    conn = vtk_to_numpy(cells.GetConnectivityArray()).astype(np.int64)
    if np.any(np.diff(offsets) != 4):
        return None, "tet cells without 4 points"
    return conn.reshape(-1, 4), None


def signed_volumes(points, tets):
    a, b, c, d = (points[tets[:, k]] for k in range(4))
    return np.einsum("ij,ij->i", b - a, np.cross(c - a, d - a)) / 6.0


def scale_of(points):
    if len(points) == 0:
        return 1.0
    return float(np.linalg.norm(points.max(axis=0) - points.min(axis=0))) or 1.0


# ----------------------------------------------------------------------------- faces
def face_table(tets):
    """Oriented faces of every tet: (sorted keys, parity of the orientation, tet index)."""
    faces = tets[:, TET_FACES].reshape(-1, 3)
    order = np.argsort(faces, axis=1, kind="stable")
    keys = np.take_along_axis(faces, order, axis=1)
    # Parity of the permutation sorting the face: even <=> same cyclic orientation.
    p = order
    inversions = ((p[:, 0] > p[:, 1]).astype(int) + (p[:, 0] > p[:, 2]) + (p[:, 1] > p[:, 2]))
    parity = inversions % 2
    owner = np.repeat(np.arange(len(tets)), 4)
    return keys, parity, owner, faces


def boundary_faces(tets):
    """Oriented boundary faces (shared by one tet) and a list of conformity problems."""
    problems = []
    if len(tets) == 0:
        return np.zeros((0, 3), dtype=np.int64), problems
    keys, parity, owner, faces = face_table(tets)
    uniq, inverse, counts = np.unique(keys, axis=0, return_inverse=True, return_counts=True)
    inverse = inverse.reshape(-1)
    if np.any(counts > 2):
        k = int(np.argmax(counts))
        problems.append("%d faces shared by more than 2 tets (e.g. face %s by %d)" % (
            int(np.sum(counts > 2)), uniq[k].tolist(), int(counts[k])))
    twice = counts[inverse] == 2
    # Both copies of an interior face must have opposite orientation.
    parity_sum = np.zeros(len(uniq), dtype=np.int64)
    np.add.at(parity_sum, inverse[twice], parity[twice])
    same = (counts == 2) & (parity_sum != 1)
    if np.any(same):
        problems.append("%d interior faces with the same orientation in both tets (e.g. %s)" % (
            int(np.sum(same)), uniq[np.argmax(same)].tolist()))
    once = counts[inverse] == 1
    return faces[once], problems


def unique_edges(triangles):
    edges = np.concatenate([triangles[:, [0, 1]], triangles[:, [1, 2]], triangles[:, [2, 0]]])
    edges.sort(axis=1)
    return np.unique(edges, axis=0)


# ----------------------------------------------------------------------------- reference
class Reference:
    """The input domain: boundary triangles, ridges (edges sharper than the feature angle,
    plus non-manifold/open edges) and corners, all derived geometrically from the input grid."""

    def __init__(self, grid, volume, feature_angle=30.0):
        self.volume = float(volume)
        # Coincident points merged first, as the mesher merges them (within 1e-10 of the
        # domain size): blocks written with their own copies of shared points would otherwise
        # show their seams as boundary, with "corners" the mesher rightly does not keep.
        from vtkmodules.vtkFiltersCore import vtkStaticCleanUnstructuredGrid
        clean = vtkStaticCleanUnstructuredGrid()
        clean.SetInputData(grid)
        clean.ToleranceIsAbsoluteOff()
        clean.SetTolerance(1e-10)
        clean.RemoveUnusedPointsOff()
        surface = vtkDataSetSurfaceFilter()
        surface.SetInputConnection(clean.GetOutputPort())
        triangles = vtkTriangleFilter()
        triangles.SetInputConnection(surface.GetOutputPort())
        triangles.Update()
        poly = triangles.GetOutput()
        self.surface, self._locator = poly, None
        self.points = points_of(poly)
        polys = poly.GetPolys()
        conn = vtk_to_numpy(polys.GetConnectivityArray()).astype(np.int64)
        T = conn.reshape(-1, 3)
        # Faces of collapsed cells (a degenerate hexahedron's on an O-grid axis) have no area:
        # no boundary, no ridge.
        P = self.points
        area2 = np.einsum("ij,ij->i", *(2 * [np.cross(P[T[:, 1]] - P[T[:, 0]], P[T[:, 2]] - P[T[:, 0]])]))
        self.scale = scale_of(self.points)
        self.triangles = T[area2 > (1e-12 * self.scale ** 2) ** 2]
        self.tol = 1e-9 * self.scale
        # The mesher takes ridge turns of sine below 1e-6 as straight (round-off: BoundaryModel.h
        # kRidgeTurnTolerance), so a ridge point may leave a nearly straight input ridge by
        # that much of a run's length (a bump's 1e-8 bend collapsed 8e-9 off).
        self.ridge_tol = 1e-6 * self.scale
        self._find_features(feature_angle)

    def _find_features(self, feature_angle):
        P, T = self.points, self.triangles
        n = np.cross(P[T[:, 1]] - P[T[:, 0]], P[T[:, 2]] - P[T[:, 0]])
        n /= np.linalg.norm(n, axis=1)[:, None]
        self.normals = n
        edge_faces = {}
        for f, tri in enumerate(T.tolist()):
            for k in range(3):
                e = tuple(sorted((tri[k], tri[(k + 1) % 3])))
                edge_faces.setdefault(e, []).append(f)
        cos_limit = math.cos(math.radians(feature_angle))
        ridges = []
        for e, fs in edge_faces.items():
            if len(fs) != 2 or float(np.dot(n[fs[0]], n[fs[1]])) < cos_limit:
                ridges.append(e)
        self.ridge_edges = np.array(ridges, dtype=np.int64).reshape(-1, 2)
        # Corners: ridge vertices with other than two ridge edges, or where the two turn by
        # more than the feature angle.
        around = {}
        for a, b in self.ridge_edges.tolist():
            around.setdefault(a, []).append(b)
            around.setdefault(b, []).append(a)
        corners = []
        for v, others in around.items():
            if len(others) != 2:
                corners.append(v)
                continue
            u = P[others[0]] - P[v]
            w = P[others[1]] - P[v]
            if -np.dot(u, w) / (np.linalg.norm(u) * np.linalg.norm(w)) < cos_limit:
                corners.append(v)
        self.corners = P[np.array(sorted(corners), dtype=np.int64)] if corners else np.zeros((0, 3))
        self.ridges = [(P[a], P[b]) for a, b in self.ridge_edges.tolist()]

    def distance_to_surface(self, X):
        """Distance of each point of X to the nearest input boundary triangle (exact for
        points whose projection falls inside a triangle, else to the triangle's edges)."""
        from vtkmodules.vtkCommonCore import reference as ref
        from vtkmodules.vtkCommonDataModel import vtkCellLocator
        if self._locator is None:
            self._locator = vtkCellLocator()
            self._locator.SetDataSet(self.surface)
            self._locator.BuildLocator()
        closest, cell, sub, d2 = [0.0, 0.0, 0.0], ref(0), ref(0), ref(0.0)
        best = np.empty(len(X))
        for i, x in enumerate(X.tolist()):
            self._locator.FindClosestPoint(x, closest, cell, sub, d2)
            best[i] = math.sqrt(max(float(d2), 0.0))
        # Confirm the few points the locator puts off the surface by brute force.
        far = np.where(best > self.tol)[0]
        if len(far):
            P, T = self.points, self.triangles
            A, B, C = P[T[:, 0]], P[T[:, 1]], P[T[:, 2]]
            for start in range(0, len(far), 256):
                idx = far[start:start + 256]
                d = _point_triangle_distance(X[idx][:, None, :], A[None], B[None], C[None])
                best[idx] = d.min(axis=1)
        return best


def _segment_distance(x, a, b):
    ab = b - a
    t = np.clip(np.einsum("...k,...k->...", x - a, ab) / np.einsum("...k,...k->...", ab, ab), 0, 1)
    return np.linalg.norm(x - (a + t[..., None] * ab), axis=-1)


def _point_triangle_distance(x, a, b, c):
    n = np.cross(b - a, c - a)
    n2 = np.einsum("...k,...k->...", n, n)
    plane = np.einsum("...k,...k->...", x - a, n) / np.sqrt(n2)
    proj = x - (plane / np.sqrt(n2))[..., None] * n
    # Barycentric sign tests of the projection.
    inside = ((np.einsum("...k,...k->...", np.cross(b - a, proj - a), n) >= 0) &
              (np.einsum("...k,...k->...", np.cross(c - b, proj - b), n) >= 0) &
              (np.einsum("...k,...k->...", np.cross(a - c, proj - c), n) >= 0))
    edge = np.minimum(np.minimum(_segment_distance(x, a, b), _segment_distance(x, b, c)),
                      _segment_distance(x, c, a))
    return np.where(inside, np.abs(plane), edge)


def _covered_fraction(a, b, P, edges, tol):
    """Length fraction of segment ab covered by the union of the given edges lying on ab."""
    ab = b - a
    L = float(np.linalg.norm(ab))
    u = ab / L
    if len(edges) == 0:
        return 0.0
    p, q = P[edges[:, 0]], P[edges[:, 1]]

    def off_line(x):
        r = x - a
        return np.linalg.norm(r - np.outer(r @ u, u), axis=1)

    on = (off_line(p) <= tol) & (off_line(q) <= tol)
    if not np.any(on):
        return 0.0
    s = np.sort(np.stack([(p[on] - a) @ u, (q[on] - a) @ u], axis=1), axis=1)
    s = np.clip(s, 0.0, L)
    s = s[s[:, 1] - s[:, 0] > 0]
    s = s[np.argsort(s[:, 0])]
    covered, reach = 0.0, 0.0
    for lo, hi in s:
        lo = max(lo, reach)
        if hi > lo:
            covered += hi - lo
            reach = hi
    return covered / L


# ----------------------------------------------------------------------------- checks
def validate(output, reference, what="", check_metric=True, check_summary=True,
             check_features=True, check_volume=True):
    """Every validity property of a mesher output; returns the failures (strings)."""
    bad = []
    tag = (what + ": ") if what else ""
    P = points_of(output)
    tets, message = tets_of(output)
    if message:
        return [tag + message]
    if len(tets) == 0:
        return [tag + "the output has no tets"]
    if tets.min() < 0 or tets.max() >= len(P):
        return [tag + "cell point ids out of range"]
    if np.any(np.sort(tets, axis=1)[:, 1:] == np.sort(tets, axis=1)[:, :-1]):
        bad.append(tag + "tets with a repeated vertex")
    scale = reference.scale
    vol = signed_volumes(P, tets)
    lmax = np.zeros(len(tets))
    for i in range(4):
        for j in range(i + 1, 4):
            lmax = np.maximum(lmax, np.linalg.norm(P[tets[:, i]] - P[tets[:, j]], axis=1))
    if np.any(vol <= 0):
        k = int(np.argmin(vol))
        bad.append(tag + "%d tets with volume <= 0 (min %.3g at tet %d %s)" % (
            int(np.sum(vol <= 0)), vol[k], k, tets[k].tolist()))
    flat = vol / np.maximum(lmax, 1e-300) ** 3
    if np.any(flat < 1e-12):
        k = int(np.argmin(flat))
        bad.append(tag + "%d near-zero-volume tets (V/lmax^3 down to %.3g at tet %d)" % (
            int(np.sum(flat < 1e-12)), flat[k], k))
    total = float(np.sum(vol))
    if check_volume and not abs(total - reference.volume) <= 1e-9 * abs(reference.volume):
        bad.append(tag + "total volume %.15g, domain volume %.15g (rel. error %.3g)" % (
            total, reference.volume, abs(total - reference.volume) / reference.volume))

    faces, problems = boundary_faces(tets)
    bad += [tag + p for p in problems]
    bverts = np.unique(faces)
    d = reference.distance_to_surface(P[bverts])
    off = d > reference.tol
    if np.any(off):
        k = int(np.argmax(d))
        bad.append(tag + "%d boundary points off the input surface (max distance %.3g at %s)" % (
            int(np.sum(off)), d[k], P[bverts[k]].tolist()))

    # Duplicate points (exact, and closer than 1e-9 of the domain size) and unused points.
    if len(np.unique(P, axis=0)) != len(P):
        bad.append(tag + "%d duplicate points" % (len(P) - len(np.unique(P, axis=0))))
    else:
        q = np.round(P / (1e-9 * scale)).astype(np.int64)
        if len(np.unique(q, axis=0)) != len(P):
            bad.append(tag + "points closer than 1e-9 x domain size")
    used = np.zeros(len(P), dtype=bool)
    used[tets.reshape(-1)] = True
    if not np.all(used):
        bad.append(tag + "%d points not used by any tet" % int(np.sum(~used)))

    if check_features:
        bad += [tag + f for f in feature_failures(P, faces, reference)]
    if check_metric:
        bad += [tag + f for f in metric_failures(output)]
    if check_summary:
        bad += [tag + f for f in summary_failures(output)]
    return bad


def feature_failures(P, faces, reference):
    bad = []
    exact = {tuple(p) for p in P.tolist()}
    for c in reference.corners.tolist():
        if tuple(c) not in exact:
            d = float(np.min(np.linalg.norm(P - np.array(c), axis=1)))
            bad.append("input corner %s is not an output point (nearest at %.3g)" % (c, d))
    edges = unique_edges(faces)
    lost = []
    for a, b in reference.ridges:
        lo, hi = np.minimum(a, b) - reference.ridge_tol, np.maximum(a, b) + reference.ridge_tol
        p, q = P[edges[:, 0]], P[edges[:, 1]]
        # Candidates: edges whose bounding box meets the ridge's (keeps this linear-ish).
        near = np.all((np.maximum(p, q) >= lo) & (np.minimum(p, q) <= hi), axis=1)
        f = _covered_fraction(a, b, P, edges[near], reference.ridge_tol)
        if abs(f - 1.0) > 1e-9:
            lost.append((a.tolist(), b.tolist(), f))
    if lost:
        a, b, f = lost[0]
        bad.append("%d of %d input ridge segments not covered by output boundary edges "
                   "(e.g. %s-%s covered %.6f)" % (len(lost), len(reference.ridges), a, b, f))
    return bad


def metric_failures(output):
    bad = []
    m = output.GetPointData().GetArray("Metric")
    if m is None:
        return ["point array 'Metric' missing"]
    if m.GetNumberOfComponents() != 6 or m.GetNumberOfTuples() != output.GetNumberOfPoints():
        return ["'Metric' has %d components x %d tuples, expected 6 x %d" % (
            m.GetNumberOfComponents(), m.GetNumberOfTuples(), output.GetNumberOfPoints())]
    v = vtk_to_numpy(m).astype(np.float64)
    if not np.all(np.isfinite(v)):
        return ["'Metric' has non-finite values"]
    M = np.empty((len(v), 3, 3))
    xx, yy, zz, xy, yz, xz = v.T
    M[:, 0, 0], M[:, 1, 1], M[:, 2, 2] = xx, yy, zz
    M[:, 0, 1] = M[:, 1, 0] = xy
    M[:, 1, 2] = M[:, 2, 1] = yz
    M[:, 0, 2] = M[:, 2, 0] = xz
    if np.any(np.linalg.eigvalsh(M)[:, 0] <= 0):
        bad.append("'Metric' has tensors that are not positive definite")
    return bad


def summary(output):
    array = output.GetFieldData().GetAbstractArray(SUMMARY_NAME)
    if array is None or array.GetNumberOfValues() < 1:
        return None
    return json.loads(array.GetValue(0), object_pairs_hook=_unique_keys)


def _unique_keys(pairs):
    """JSON object hook refusing duplicate keys (json.loads would keep the last silently)."""
    keys = [k for k, _ in pairs]
    duplicates = sorted(set(k for k in keys if keys.count(k) > 1))
    if duplicates:
        raise ValueError("duplicate JSON keys %s" % duplicates)
    return dict(pairs)


def summary_failures(output):
    try:
        s = summary(output)
    except ValueError as error:
        return ["%s does not parse: %s" % (SUMMARY_NAME, error)]
    if s is None:
        return ["field array %s missing" % SUMMARY_NAME]
    bad = ["summary key '%s' missing" % k for k in SUMMARY_KEYS if k not in s]
    seconds = s.get("seconds", {})
    if not isinstance(seconds, dict) or "total" not in seconds:
        bad.append("summary 'seconds' has no 'total'")
    else:
        missing = [st for st in SUMMARY_STAGES if st not in seconds]
        if missing:
            bad.append("summary 'seconds' lacks stages %s (has %s)" % (missing, list(seconds)))
        if any((not isinstance(x, (int, float))) or x < 0 for x in seconds.values()):
            bad.append("summary seconds must be numbers >= 0: %s" % seconds)
    if s.get("vertices") != output.GetNumberOfPoints() or s.get("tets") != output.GetNumberOfCells():
        bad.append("summary counts %s vertices / %s tets, output has %d / %d" % (
            s.get("vertices"), s.get("tets"), output.GetNumberOfPoints(), output.GetNumberOfCells()))
    return bad


def boundary_face_coordinates(output):
    """The output's boundary faces as a set of frozensets of coordinate triples."""
    tets, _ = tets_of(output)
    faces, _ = boundary_faces(tets)
    P = points_of(output)
    return {frozenset(tuple(P[v]) for v in f) for f in faces.tolist()}


def input_boundary_coordinates(grid):
    """The same for a tet input grid."""
    return boundary_face_coordinates(grid)


def report(failures, fail):
    """Calls fail() with every failure when there is any."""
    if failures:
        fail("\n  ".join([""] + list(failures)))


# ----------------------------------------------------------------------------- pipeline helpers
class Run:
    """One execution of the mesher: outputs (deep copies), messages, wall time."""

    def __init__(self, mesh, boundary, errors, warnings, seconds, progress):
        self.mesh, self.boundary = mesh, boundary
        self.errors, self.warnings = errors, warnings
        self.seconds, self.progress = seconds, progress

    def text(self):
        return "errors %s, warnings %s" % (self.errors, self.warnings)


def run_mesher(source, observe=None, **properties):
    """Runs Metric Aligned Mesher on a pipeline source; `observe(algorithm)` may add observers
    before the run. Errors/warnings are collected with their text; progress as
    (value, stage text) pairs."""
    import time
    from paraview import simple
    from vtkmodules.util.misc import calldata_type
    from vtkmodules.util.vtkConstants import VTK_STRING
    from vtkmodules.vtkCommonDataModel import vtkPolyData, vtkUnstructuredGrid

    source.UpdatePipeline()  # the Metric property's default needs the input's arrays
    mesher = simple.MetricAlignedMesher(Input=source, **properties)
    algorithm = mesher.GetClientSideObject()
    errors, warnings, progress = [], [], []

    @calldata_type(VTK_STRING)
    def on_error(obj, event, message):
        errors.append(message)

    @calldata_type(VTK_STRING)
    def on_warning(obj, event, message):
        warnings.append(message)

    def on_progress(obj, event):
        progress.append((obj.GetProgress(), obj.GetProgressText() or ""))

    algorithm.AddObserver("ErrorEvent", on_error)
    algorithm.AddObserver("WarningEvent", on_warning)
    algorithm.AddObserver("ProgressEvent", on_progress)
    if observe:
        observe(algorithm)
    start = time.perf_counter()
    mesher.UpdatePipeline()
    seconds = time.perf_counter() - start
    mesh = vtkUnstructuredGrid()
    mesh.DeepCopy(algorithm.GetOutputDataObject(0))
    boundary = vtkPolyData()
    boundary.DeepCopy(algorithm.GetOutputDataObject(1))
    simple.Delete(mesher)
    return Run(mesh, boundary, errors, warnings, seconds, progress)


def uniform_metric(h):
    return lambda X: np.tile([1.0 / h ** 2] * 3 + [0.0] * 3, (len(X), 1))


def set_metric(grid, metric, name="Metric"):
    """Adds the point array `name` = metric(points) (an (n,6) array) as active tensors."""
    from vtkmodules.util.numpy_support import numpy_to_vtk
    values = np.ascontiguousarray(metric(points_of(grid)), dtype=np.float64)
    array = numpy_to_vtk(values, deep=1)
    array.SetName(name)
    grid.GetPointData().AddArray(array)
    grid.GetPointData().SetActiveTensors(name)
    return grid


def cube_union(cubes, resolution=2, cell=(1.0, 1.0, 1.0), metric=None, region=None):
    """A conforming tet grid of the union of unit cells cubes=[(i,j,k), ...] (each of size
    `cell`), every cell split into resolution^3 sub-cubes, each Kuhn-split into 6 positive tets
    (one diagonal direction everywhere: conforming across cells). region(i,j,k) -> cell-data
    "RegionId" of the tets of that cell."""
    from vtkmodules.util.numpy_support import numpy_to_vtk
    from vtkmodules.vtkCommonCore import vtkIntArray, vtkPoints
    from vtkmodules.vtkCommonDataModel import vtkUnstructuredGrid
    kuhn = [(1, 3), (1, 5), (2, 3), (2, 6), (4, 5), (4, 6)]
    r = resolution
    ids, coords, tets, regions = {}, [], [], []

    def node(I, J, K):
        key = (I, J, K)
        if key not in ids:
            ids[key] = len(coords)
            coords.append((I * cell[0] / r, J * cell[1] / r, K * cell[2] / r))
        return ids[key]

    for (i, j, k) in cubes:
        for a in range(r):
            for b in range(r):
                for c in range(r):
                    base = (i * r + a, j * r + b, k * r + c)
                    corner = [node(base[0] + (v & 1), base[1] + ((v >> 1) & 1),
                                   base[2] + ((v >> 2) & 1)) for v in range(8)]
                    for p, q in kuhn:
                        tets.append([corner[0], corner[p], corner[q], corner[7]])
                        regions.append(region(i, j, k) if region else 0)
    P = np.array(coords)
    T = np.array(tets, dtype=np.int64)
    neg = signed_volumes(P, T) < 0
    T[neg, 1], T[neg, 2] = T[neg, 2].copy(), T[neg, 1].copy()
    grid = vtkUnstructuredGrid()
    points = vtkPoints()
    points.SetData(numpy_to_vtk(P, deep=1))
    grid.SetPoints(points)
    grid.Allocate(len(T))
    for t in T.tolist():
        grid.InsertNextCell(VTK_TETRA, 4, t)
    if region:
        array = vtkIntArray()
        array.SetName("RegionId")
        for v in regions:
            array.InsertNextValue(v)
        grid.GetCellData().AddArray(array)
    if metric:
        set_metric(grid, metric)
    return grid


def data_file(name):
    import os
    return os.path.join(os.environ.get("METRICALIGN_SOURCE_DIR", "."), "Data", name)


def read_box(name="box_4.vtu"):
    from vtkmodules.vtkIOXML import vtkXMLUnstructuredGridReader
    reader = vtkXMLUnstructuredGridReader()
    reader.SetFileName(data_file(name))
    reader.Update()
    return reader.GetOutput()


# ----------------------------------------------------------------------------- split inputs
def cells_split_at_x(grid, x):
    """The grid's cells whose centre lies below and above x, as two grids (zones, pieces)."""
    from vtkmodules.vtkCommonCore import vtkIdList
    from vtkmodules.vtkFiltersCore import vtkExtractCells
    parts = []
    for below in (True, False):
        ids = vtkIdList()
        for c in range(grid.GetNumberOfCells()):
            b = grid.GetCell(c).GetBounds()
            if ((b[0] + b[1]) / 2 < x) == below:
                ids.InsertNextId(c)
        extract = vtkExtractCells()
        extract.SetInputData(grid)
        extract.SetCellList(ids)
        extract.Update()
        parts.append(extract.GetOutput())
    return parts


def wall_patch(grid, x=0.0):
    """The grid's boundary faces on the plane X = x, as polydata: a reader's boundary patch."""
    from vtkmodules.vtkCommonDataModel import vtkCellArray, vtkPolyData
    from vtkmodules.vtkFiltersGeometry import vtkGeometryFilter
    surface = vtkGeometryFilter()
    surface.SetInputData(grid)
    surface.Update()
    faces = vtkCellArray()
    for c in range(surface.GetOutput().GetNumberOfCells()):
        cell = surface.GetOutput().GetCell(c)
        if max(abs(cell.GetPoints().GetPoint(i)[0] - x) for i in range(cell.GetNumberOfPoints())) < 1e-12:
            faces.InsertNextCell(cell.GetPointIds())
    wall = vtkPolyData()
    wall.SetPoints(surface.GetOutput().GetPoints())
    wall.SetPolys(faces)
    return wall


def write_pieces(grid, directory, pvtu_name, x=0.5, point_arrays=("Metric",)):
    """Writes the grid as two .vtu pieces split at x and the .pvtu listing them; returns the
    .pvtu path and the two pieces."""
    import os
    from vtkmodules.vtkIOXML import vtkXMLUnstructuredGridWriter
    xml_type = {"double": "Float64", "float": "Float32"}
    pieces = cells_split_at_x(grid, x)
    for k, piece in enumerate(pieces):
        writer = vtkXMLUnstructuredGridWriter()
        writer.SetInputData(piece)
        writer.SetFileName(os.path.join(directory, "piece%d.vtu" % k))
        writer.Write()
    arrays = "".join('<PDataArray type="%s" Name="%s" NumberOfComponents="%d"/>' % (
        xml_type[grid.GetPointData().GetArray(n).GetDataTypeAsString()], n,
        grid.GetPointData().GetArray(n).GetNumberOfComponents()) for n in point_arrays)
    path = os.path.join(directory, pvtu_name)
    with open(path, "w") as f:
        f.write('<?xml version="1.0"?>\n'
                '<VTKFile type="PUnstructuredGrid" version="0.1" byte_order="LittleEndian">\n'
                '  <PUnstructuredGrid GhostLevel="0">\n'
                '    <PPointData>%s</PPointData>\n'
                '    <PPoints><PDataArray type="%s" NumberOfComponents="3"/></PPoints>\n'
                '    <Piece Source="piece0.vtu"/>\n'
                '    <Piece Source="piece1.vtu"/>\n'
                '  </PUnstructuredGrid>\n'
                '</VTKFile>\n' % (arrays, xml_type[grid.GetPoints().GetData().GetDataTypeAsString()]))
    return path, pieces
