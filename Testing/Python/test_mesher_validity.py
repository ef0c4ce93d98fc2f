"""Metric Aligned Mesher: validity of the output on every placement and input kind.

Each case is checked independently (mesher_checks.validate): only tets, all positive (no
near-zero volume), conforming (faces shared by <= 2 tets, interior ones with opposite
orientation), total volume = the domain's, boundary points on the input surface, input corners
kept exactly, input ridges covered by output boundary edges, no duplicate/unused points, the
"Metric" point array and the run summary JSON. Every failing case is reported, then the test
fails.
"""
import numpy as np
from paraview import simple
from vtkmodules.util.numpy_support import numpy_to_vtk
from vtkmodules.vtkCommonCore import vtkPoints
from vtkmodules.vtkCommonDataModel import (VTK_HEXAHEDRON, VTK_PYRAMID, VTK_WEDGE,
                                           vtkUnstructuredGrid)

import mesher_checks as C
import metricalign_testing as T

T.load_plugin()
failures = []


def record(what, run, reference, expect_no_warning_about=None, **validate_options):
    """Validates one run and records its failures."""
    bad = []
    if run.errors:
        bad.append("%s: unexpected error(s) %s" % (what, run.errors))
    else:
        bad += C.validate(run.mesh, reference, what, **validate_options)
    if expect_no_warning_about:
        noisy = [w for w in run.warnings if expect_no_warning_about in w.lower()]
        if noisy:
            bad.append("%s: unexpected warning %s" % (what, noisy))
    print("%-40s %6.2fs %7d tets  %s" % (what, run.seconds, run.mesh.GetNumberOfCells(),
                                       "OK" if not bad else "FAILED"))
    failures.extend(bad)
    return bad


def corrupted(mesh, how):
    """A copy of a valid output with one defect, to prove the checks can fail."""
    from vtkmodules.vtkCommonDataModel import vtkUnstructuredGrid as Grid
    copy = Grid()
    copy.DeepCopy(mesh)
    P = C.points_of(copy)
    tets = C.tets_of(copy)[0].copy()
    faces, _ = C.boundary_faces(tets)
    corner = int(np.argmin(np.linalg.norm(P, axis=1)))  # the (0,0,0) corner
    inner = int(np.setdiff1d(np.arange(len(P)), np.unique(faces))[0])
    if how == "flip":
        tets[0, [1, 2]] = tets[0, [2, 1]]
    elif how == "drop":
        tets = tets[1:]
    elif how == "corner":
        P[corner] += 1e-6
    elif how == "inside":
        v = np.unique(faces)[5]
        P[v] = 0.5 + 0.999 * (P[v] - 0.5)  # a boundary point pulled inside
    elif how == "duplicate":
        P = np.vstack([P, P[inner]])
        tets[tets == inner] = len(P) - 1
        tets[0][tets[0] == len(P) - 1] = inner
    copy.GetPoints().SetData(numpy_to_vtk(P, deep=1))
    from vtkmodules.vtkCommonDataModel import vtkCellArray
    from vtkmodules.util.numpy_support import numpy_to_vtkIdTypeArray
    cells = vtkCellArray()
    offsets = numpy_to_vtkIdTypeArray(np.arange(0, 4 * len(tets) + 1, 4, dtype=np.int64), deep=1)
    cells.SetData(offsets, numpy_to_vtkIdTypeArray(tets.reshape(-1).astype(np.int64), deep=1))
    copy.SetCells(10, cells)
    return copy


# 1. Every placement on the three analytic metrics (coarse h0) on the bundled 4^3 box.
box = simple.XMLUnstructuredGridReader(FileName=C.data_file("box_4.vtu"))
for kind, h0, h in [("Uniform", 0.2, 0.2), ("Cube Linear", 0.05, 0.2), ("Polar 1", 0.05, 0.2)]:
    metric = simple.AnalyticMetric(Input=box, MetricKind=kind, H0=h0, H=h)
    metric.UpdatePipeline()
    reference = C.Reference(metric.GetClientSideObject().GetOutputDataObject(0), 1.0)
    T.check(len(reference.corners) == 8 and len(reference.ridges) == 48,
            "reference of box_4: expected 8 corners and 48 ridge segments, got %d, %d" % (
                len(reference.corners), len(reference.ridges)))
    for placement in ["Standard", "Aligned", "Orthogonal"]:
        run = C.run_mesher(metric, Placement=placement)
        record("%s h0=%g %s" % (kind, h0, placement), run, reference)
        if kind == "Uniform" and placement == "Standard" and not run.errors:
            # The checks themselves must catch each kind of defect.
            for how, word in [("flip", "volume <= 0"), ("drop", "total volume"),
                              ("corner", "corner"), ("inside", "off the input surface"),
                              ("duplicate", "duplicate")]:
                found = C.validate(corrupted(run.mesh, how), reference, how, check_metric=False,
                                   check_summary=False)
                T.check(any(word in f for f in found),
                        "self-test: the checks miss a '%s' defect (got %s)" % (how, found))
        if placement == "Orthogonal" and kind == "Cube Linear":
            s = C.summary(run.mesh)
            if s and (s.get("corners") != 8):
                failures.append("box summary: corners %s, expected the 8 box corners" % s.get("corners"))
            if s and s.get("ridge_edges", 0) <= 0:
                failures.append("box summary: no ridge edges at the default feature angle 30")


# 2. A hexahedral input (3^3 hexes of the unit box).
def hex_grid(n, metric):
    grid = vtkUnstructuredGrid()
    P = np.array([(i / n, j / n, k / n) for k in range(n + 1) for j in range(n + 1)
                  for i in range(n + 1)])
    points = vtkPoints()
    points.SetData(numpy_to_vtk(P, deep=1))
    grid.SetPoints(points)
    pid = lambda i, j, k: (k * (n + 1) + j) * (n + 1) + i
    for k in range(n):
        for j in range(n):
            for i in range(n):
                grid.InsertNextCell(VTK_HEXAHEDRON, 8, [
                    pid(i, j, k), pid(i + 1, j, k), pid(i + 1, j + 1, k), pid(i, j + 1, k),
                    pid(i, j, k + 1), pid(i + 1, j, k + 1), pid(i + 1, j + 1, k + 1),
                    pid(i, j + 1, k + 1)])
    return C.set_metric(grid, metric)


hexes = hex_grid(3, C.uniform_metric(0.2))
record("hexahedra 3^3, uniform 0.2", C.run_mesher(T.producer(hexes), Placement="Standard"),
       C.Reference(hexes, 1.0), expect_no_warning_about="invert")


# 3. Mixed cells on [0,3]x[0,1]x[0,1]: a hex, a cube split in 2 wedges, a cube in 6 pyramids.
def mixed_grid(metric):
    coords = {}

    def node(x, y, z):
        return coords.setdefault((x, y, z), len(coords))

    cells = []
    c = lambda x0, x, y, z: node(x0 + x, y, z)
    # Hex [0,1].
    cells.append((VTK_HEXAHEDRON, [c(0, 0, 0, 0), c(0, 1, 0, 0), c(0, 1, 1, 0), c(0, 0, 1, 0),
                                   c(0, 0, 0, 1), c(0, 1, 0, 1), c(0, 1, 1, 1), c(0, 0, 1, 1)]))
    # Wedges in [1,2], split by the vertical plane through (1,0)-(2,1): faces x=1, x=2 stay quads.
    # VTK wedge: the (0,1,2) triangle's right-hand normal points away from (3,4,5).
    for tri in [[(0, 0), (1, 1), (1, 0)], [(0, 0), (0, 1), (1, 1)]]:
        bottom = [c(1, x, y, 0) for x, y in tri]
        top = [c(1, x, y, 1) for x, y in tri]
        cells.append((VTK_WEDGE, bottom + top))
    # Six pyramids in [2,3] around the centre; VTK pyramid: base normal towards the apex.
    centre = node(2.5, 0.5, 0.5)
    q = lambda x, y, z: c(2, x, y, z)
    bases = [
        # listed with the outward (away from the apex) normal, reversed below
        [q(0, 0, 0), q(0, 1, 0), q(1, 1, 0), q(1, 0, 0)],  # z=0
        [q(0, 0, 1), q(1, 0, 1), q(1, 1, 1), q(0, 1, 1)],  # z=1
        [q(0, 0, 0), q(1, 0, 0), q(1, 0, 1), q(0, 0, 1)],  # y=0
        [q(0, 1, 0), q(0, 1, 1), q(1, 1, 1), q(1, 1, 0)],  # y=1
        [q(0, 0, 0), q(0, 0, 1), q(0, 1, 1), q(0, 1, 0)],  # x=2
        [q(1, 0, 0), q(1, 1, 0), q(1, 1, 1), q(1, 0, 1)],  # x=3
    ]
    for base in bases:
        cells.append((VTK_PYRAMID, base[::-1] + [centre]))
    grid = vtkUnstructuredGrid()
    P = np.array(sorted(coords, key=coords.get), dtype=np.float64)
    points = vtkPoints()
    points.SetData(numpy_to_vtk(P, deep=1))
    grid.SetPoints(points)
    for cell_type, ids in cells:
        grid.InsertNextCell(cell_type, len(ids), ids)
    return C.set_metric(grid, metric)


mixed = mixed_grid(C.uniform_metric(0.25))
record("hex + wedges + pyramids, uniform 0.25", C.run_mesher(T.producer(mixed), Placement="Orthogonal"),
       C.Reference(mixed, 3.0), expect_no_warning_about="invert")

# 4. A non-convex (L-shaped) domain: [0,2]x[0,2]x[0,1] minus [1,2]x[1,2]x[0,1].
L = C.cube_union([(0, 0, 0), (1, 0, 0), (0, 1, 0)], resolution=2, metric=C.uniform_metric(0.2))
reference = C.Reference(L, 3.0)
T.check(len(reference.corners) == 12, "L reference: 12 corners expected, got %d" % len(reference.corners))
for placement in ["Standard", "Orthogonal"]:
    record("L-shape, uniform 0.2, %s" % placement, C.run_mesher(T.producer(L), Placement=placement),
           reference)

# 5. Keep Input Boundary: the output boundary faces are exactly the input's.
metric = simple.AnalyticMetric(Input=box, MetricKind="Cube Linear", H0=0.05, H=0.2)
metric.UpdatePipeline()
source = metric.GetClientSideObject().GetOutputDataObject(0)
reference = C.Reference(source, 1.0)
run = C.run_mesher(metric, KeepInputBoundary=1, Placement="Standard")
if not record("KeepInputBoundary cube-linear 0.05", run, reference) and not run.errors:
    out_faces = C.boundary_face_coordinates(run.mesh)
    in_faces = C.input_boundary_coordinates(source)
    if out_faces != in_faces:
        failures.append("KeepInputBoundary: output boundary has %d faces, input %d; %d input faces "
                        "missing, %d new" % (len(out_faces), len(in_faces), len(in_faces - out_faces),
                                             len(out_faces - in_faces)))

# 5b. Refill Lattice: from this input (far from the metric) the orthogonal lattice grows twice
# when on, once when off; both valid.
for refill in (1, 0):
    run = C.run_mesher(metric, Placement="Orthogonal", RefillLattice=refill)
    if not record("RefillLattice=%d cube-linear 0.05" % refill, run, reference) and not run.errors:
        s = C.summary(run.mesh)
        T.check(s["input_edges_in_band"] < 0.75,
                "RefillLattice: the input should be far from the metric, has %.3f in band" % s["input_edges_in_band"])
        if s.get("lattice_refilled") != bool(refill):
            failures.append("RefillLattice=%d: summary lattice_refilled is %s" % (refill, s.get("lattice_refilled")))
        # The box's walls are orthogonal to cube-linear's axes: surface points go to the
        # lattice's wall traces.
        if not s.get("wall_traces", 0) > 0:
            failures.append("RefillLattice=%d: summary wall_traces is %s, expected > 0" % (refill, s.get("wall_traces")))

# 5c. Wall Traces off: the surface stays as adapted (summary wall_traces 0), still valid.
run = C.run_mesher(metric, Placement="Orthogonal", WallTraces=0)
if not record("WallTraces=0 cube-linear 0.05", run, reference) and not run.errors:
    s = C.summary(run.mesh)
    if s.get("wall_traces") != 0:
        failures.append("WallTraces=0: summary wall_traces is %s, expected 0" % s.get("wall_traces"))

# 6. Feature angle. a) The box: at 100 deg its 90 deg edges are no ridges (engine summary).
run = C.run_mesher(metric, FeatureAngle=100.0, Placement="Standard")
record("box, FeatureAngle 100 (no ridges)", run, reference, check_features=False,
       check_volume=False)
s = C.summary(run.mesh) if not run.errors else None
if s is not None and (s.get("ridge_edges") != 0 or s.get("corners") != 0):
    failures.append("FeatureAngle 100 on a box: summary ridge_edges %s, corners %s; expected 0, 0" % (
        s.get("ridge_edges"), s.get("corners")))


# b) A roof: the unit box whose top is two planes meeting at x=0.5 at 20 deg. At 10 deg the roof
# line is a ridge and must be kept; at 30 deg it is not (fewer ridge edges in the summary).
def roof(slope):
    grid = C.read_box("box_4.vtu")
    P = C.points_of(grid)
    P[:, 2] *= 1.0 + slope * np.minimum(P[:, 0], 1.0 - P[:, 0])
    grid.GetPoints().SetData(numpy_to_vtk(P, deep=1))
    return C.set_metric(grid, C.uniform_metric(0.15))


slope = np.tan(np.radians(10.0))
house = roof(slope)
house_volume = 1.0 + slope / 4.0
ridge_counts = {}
for angle in [10.0, 30.0]:
    reference = C.Reference(house, house_volume, feature_angle=angle)
    run = C.run_mesher(T.producer(house), FeatureAngle=angle, Placement="Standard")
    # At 30 deg the roof line is smooth: the surface may be re-faceted across it.
    record("roof 20 deg, FeatureAngle %g" % angle, run, reference, check_volume=(angle < 20))
    s = C.summary(run.mesh) if not run.errors else None
    ridge_counts[angle] = s.get("ridge_edges") if s else None
if None not in ridge_counts.values() and not ridge_counts[10.0] > ridge_counts[30.0]:
    failures.append("FeatureAngle has no effect on the roof: ridge edges %s" % ridge_counts)

# 7. Scale and position: the same case shrunk to 1e-4 and moved to x,y,z = 1e5.
for scale, offset, placement in [(1e-4, 0.0, "Standard"), (1.0, 1e5, "Orthogonal")]:
    g = C.read_box("box_4.vtu")
    g.GetPoints().SetData(numpy_to_vtk(C.points_of(g) * scale + offset, deep=1))

    def layer(X, s=scale, o=offset):
        hz = (0.05 + 2 * (0.2 - 0.05) * np.abs((X[:, 2] - o) / s - 0.5)) * s
        out = np.zeros((len(X), 6))
        out[:, 0] = out[:, 1] = 1.0 / (0.2 * s) ** 2
        out[:, 2] = 1.0 / hz ** 2
        return out

    C.set_metric(g, layer)
    record("box x%g at +%g, cube-linear, %s" % (scale, offset, placement),
           C.run_mesher(T.producer(g), Placement=placement), C.Reference(g, scale ** 3))

# 8. A faceted cylinder (24 sides at 15 deg: smooth at the 30 deg default; its rims are ridge
# loops without corners). Side points stay on the facets; the volume may lose the facets'
# kinks (a chord across a smooth edge), so it is only checked to 0.5%.
from vtkmodules.vtkCommonDataModel import vtkPolyData
from vtkmodules.vtkFiltersCore import vtkDelaunay3D

sides = 24
ring = [(0.5 + 0.5 * np.cos(2 * np.pi * i / sides), 0.5 + 0.5 * np.sin(2 * np.pi * i / sides))
        for i in range(sides)] + [(0.5, 0.5)]
cloud = vtkPolyData()
cloud_points = vtkPoints()
cloud_points.SetData(numpy_to_vtk(np.array([(x, y, k / 3.0) for k in range(4) for x, y in ring]), deep=1))
cloud.SetPoints(cloud_points)
hull = vtkDelaunay3D()
hull.SetInputData(cloud)
hull.Update()
cylinder = vtkUnstructuredGrid()
cylinder.DeepCopy(hull.GetOutput())
C.set_metric(cylinder, C.uniform_metric(0.1))
cylinder_volume = sides / 2.0 * 0.25 * np.sin(2 * np.pi / sides)
reference = C.Reference(cylinder, cylinder_volume)
T.check(len(reference.corners) == 0 and len(reference.ridges) == 2 * sides,
        "cylinder reference: expected 0 corners, 48 rim segments")
for placement in ["Standard", "Orthogonal"]:
    run = C.run_mesher(T.producer(cylinder), Placement=placement)
    if not record("faceted cylinder, %s" % placement, run, reference, check_volume=False) and not run.errors:
        volume = float(C.signed_volumes(C.points_of(run.mesh), C.tets_of(run.mesh)[0]).sum())
        if abs(volume - cylinder_volume) > 5e-3 * cylinder_volume:
            failures.append("faceted cylinder %s: volume %.6f, the facets' %.6f" % (placement, volume, cylinder_volume))

C.report(failures, T.fail)
print("test_mesher_validity: OK")
