"""Metric Aligned Mesher on bad input (issue 3's list and the foundation's): each case gives a
clear message or a valid mesh (mesher_checks.validate), never a crash, a hang or partial
garbage, and the input is never modified."""
import math

import numpy as np
from paraview import simple
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkCommonCore import vtkDoubleArray, vtkPoints
from vtkmodules.vtkCommonDataModel import VTK_TRIANGLE, vtkUnstructuredGrid

import mesher_checks as C
import metricalign_testing as T

T.load_plugin()
failures = []


def fingerprint(grid):
    arrays = [grid.GetPointData().GetArray(i) for i in range(grid.GetPointData().GetNumberOfArrays())]
    return (grid.GetNumberOfPoints(), grid.GetNumberOfCells(),
            C.points_of(grid).tobytes(),
            tuple((a.GetName(), vtk_to_numpy(a).tobytes()) for a in arrays if a is not None),
            grid.GetCellData().GetNumberOfArrays())


def case(what, grid, error=None, warning=None, reference=None, **properties):
    """error: words (any of them, lower case) the error must contain; else the run must succeed
    and, with a reference, be valid. warning: words a warning must contain."""
    before = fingerprint(grid)
    run = C.run_mesher(T.producer(grid), **properties)
    bad = []
    if fingerprint(grid) != before:
        bad.append("%s: the input was modified" % what)
    text = " ".join(run.errors).lower()
    if error:
        if not run.errors:
            bad.append("%s: expected an error (%s), got none (%d tets)" % (
                what, error, run.mesh.GetNumberOfCells()))
        elif not any(word in text for word in error):
            bad.append("%s: the error does not say %s: %r" % (what, error, run.errors))
        if run.mesh.GetNumberOfCells() or run.boundary.GetNumberOfCells():
            bad.append("%s: an error must leave empty outputs, got %d tets" % (what, run.mesh.GetNumberOfCells()))
    else:
        if run.errors:
            bad.append("%s: unexpected error %s" % (what, run.errors))
        elif reference is not None:
            bad += C.validate(run.mesh, reference, what)
    if warning:
        wtext = " ".join(run.warnings).lower()
        if not any(word in wtext for word in warning):
            bad.append("%s: expected a warning saying %s, got %s" % (what, warning, run.warnings))
    first = (run.errors or run.warnings or [""])[0].strip().splitlines()[-1:] or [""]
    print("%-42s %6.2fs %7d tets  %-6s %s" % (what, run.seconds, run.mesh.GetNumberOfCells(),
                                            "OK" if not bad else "FAILED", first[0][:110]))
    failures.extend(bad)
    return run


def box(h=0.25, name="box_4.vtu"):
    return C.set_metric(C.read_box(name), C.uniform_metric(h))


BOX_REFERENCE = C.Reference(box(), 1.0)

# --- metric array problems -------------------------------------------------------------
g = box()
g.GetPointData().RemoveArray("Metric")
case("no metric array", g, error=["metric"])

g = box()
three = vtkDoubleArray()
three.SetName("Bad")
three.SetNumberOfComponents(3)
three.SetNumberOfTuples(g.GetNumberOfPoints())
three.Fill(1.0)
g.GetPointData().AddArray(three)
case("3-component metric", g, error=["component", "6", "9"], Metric=["POINTS", "Bad"])

# (A cell-data metric is accepted: test_mesher_cell_metric.py.)

for label, value in [("NaN", float("nan")), ("Inf", float("inf"))]:
    g = box()
    g.GetPointData().GetArray("Metric").SetComponent(7, 3, value)
    case("%s in the metric" % label, g, error=["finite", "nan", "inf"])

g = box()
g.GetPointData().GetArray("Metric").SetTuple(5, [16.0, -16.0, 16.0, 0.0, 0.0, 0.0])
case("indefinite metric", g, error=["positive", "definite"])
case("indefinite metric, RepairMetric=1", g, warning=["repair"], reference=BOX_REFERENCE, RepairMetric=1)

g = box()
nine = vtkDoubleArray()
nine.SetName("Nine")
nine.SetNumberOfComponents(9)
for i in range(g.GetNumberOfPoints()):
    nine.InsertNextTuple([16, 0, 0, 0, 16, 0, 0, 0, 16] if i != 4 else [16, 8, 0, 0, 16, 0, 0, 0, 16])
g.GetPointData().AddArray(nine)
case("asymmetric 9-component metric", g, error=["symmetric"], Metric=["POINTS", "Nine"])

# --- grids without volume ----------------------------------------------------------------
run = case("empty grid", vtkUnstructuredGrid())
if run.errors or run.mesh.GetNumberOfCells():
    failures.append("empty grid: expected an empty output and no error")

g = vtkUnstructuredGrid()
pts = vtkPoints()
for p in [(0, 0, 0), (1, 0, 0), (0, 1, 0), (1, 1, 0)]:
    pts.InsertNextPoint(p)
g.SetPoints(pts)
g.InsertNextCell(VTK_TRIANGLE, 3, [0, 1, 2])
g.InsertNextCell(VTK_TRIANGLE, 3, [1, 3, 2])
C.set_metric(g, C.uniform_metric(0.25))
case("2D cells only", g, error=["3d", "volum", "no tet"])

# --- hard metrics ----------------------------------------------------------------------
# Anisotropy 1e5:1: a layer hz = 1e-6 at the mid-plane of a 2e-5 thick slab (4e-6 at its
# faces) under h = 0.1 along the slab (~1.3e3 tets asked for).
thick = 2e-5
slab = C.cube_union([(0, 0, 0)], resolution=4, cell=(0.4, 0.4, thick))


def layer(X):
    hz = 1e-6 + 3e-6 * np.abs(X[:, 2] - thick / 2) / (thick / 2)
    out = np.zeros((len(X), 6))
    out[:, 0] = out[:, 1] = 1.0 / 0.1 ** 2
    out[:, 2] = 1.0 / hz ** 2
    return out


C.set_metric(slab, layer)
run = case("anisotropy 1e5:1 (layer in a thin slab)", slab,
           reference=C.Reference(slab, 0.4 * 0.4 * thick))
print("  anisotropy 1e5:1 ran %.2fs" % run.seconds)

# The same anisotropy as a cube-linear layer (H0 = 1e-6, H = 0.1) on the 4^3 box: the metric
# asks for ~2e8 tets, so it is refused with the predicted count (or meshed validly).
layered = simple.AnalyticMetric(Input=simple.XMLUnstructuredGridReader(
    FileName=C.data_file("box_4.vtu")), MetricKind="Cube Linear", H0=1e-6, H=0.1)
run = C.run_mesher(layered, Placement="Standard")
print("%-42s %6.2fs %7d tets  %s" % ("cube-linear H0=1e-6 on box_4", run.seconds,
                                    run.mesh.GetNumberOfCells(), (run.errors or ["no error"])[0].strip().splitlines()[-1][:110]))
if run.errors:
    if "tets" not in " ".join(run.errors) or run.mesh.GetNumberOfCells():
        failures.append("cube-linear H0=1e-6: refusal must state the predicted tet count: %r" % run.errors)
else:
    failures += C.validate(run.mesh, BOX_REFERENCE, "cube-linear H0=1e-6 on box_4")

# A metric that jumps by 1e3 in size (1e6 in eigenvalue) across one background cell layer:
# h = 0.1 on the nodes x <= 0.25, h = 100 on the nodes x >= 0.5 of the 4^3 box.
jump = C.set_metric(C.read_box("box_4.vtu"), lambda X: np.where(
    (X[:, 0] <= 0.25 + 1e-12)[:, None], [[100.0, 100.0, 100.0, 0, 0, 0]], [[1e-4, 1e-4, 1e-4, 0, 0, 0]]))
case("metric jump 1e3 across one cell", jump, reference=BOX_REFERENCE)

# --- awkward domains -----------------------------------------------------------------
# Non-manifold boundary: two cubes sharing only the edge x = y = 1 (h = 0.2: the edge is split),
# and two cubes sharing only the vertex (1,1,1).
for label, cubes in [("non-manifold edge (2 cubes), h = 0.2", [(0, 0, 0), (1, 1, 0)]),
                     ("non-manifold vertex (2 cubes), h = 0.2", [(0, 0, 0), (1, 1, 1)])]:
    pair = C.cube_union(cubes, resolution=2, metric=C.uniform_metric(0.2))
    run = C.run_mesher(T.producer(pair))
    if run.errors:
        text = " ".join(run.errors).lower()
        print("%-42s error: %s" % (label, run.errors[0].strip().splitlines()[-1]))
        if "manifold" not in text or run.mesh.GetNumberOfCells():
            failures.append("%s: the error should say non-manifold, output empty: %r" % (label, run.errors))
    else:
        case(label, pair, reference=C.Reference(pair, 2.0))

# Several disconnected components: two separate unit cubes; both meshed, each keeps volume 1.
apart = C.cube_union([(0, 0, 0), (2, 0, 0)], resolution=2, metric=C.uniform_metric(0.25))
run = case("two disconnected boxes", apart, reference=C.Reference(apart, 2.0))
if not run.errors and run.mesh.GetNumberOfCells():
    tets = C.tets_of(run.mesh)[0]
    P = C.points_of(run.mesh)
    vol = C.signed_volumes(P, tets)
    left = P[tets].mean(axis=1)[:, 0] < 1.5
    for name, part in [("left", left), ("right", ~left)]:
        if abs(vol[part].sum() - 1.0) > 1e-9:
            failures.append("two boxes: the %s box has volume %.15g, expected 1" % (name, vol[part].sum()))

# Two touching boxes given with their own copies of the shared face's points (appended
# without merging): meshed as one domain, no internal crack (validate finds any boundary face
# off the outer surface of the merged 2 x 1 x 1 box), with a warning saying so.
from vtkmodules.vtkFiltersCore import vtkAppendFilter
append = vtkAppendFilter()
append.MergePointsOff()
for cube in [(0, 0, 0), (1, 0, 0)]:
    append.AddInputData(C.cube_union([cube], resolution=2, metric=C.uniform_metric(0.25)))
append.Update()
copies = append.GetOutput()
merged = C.cube_union([(0, 0, 0), (1, 0, 0)], resolution=2, metric=C.uniform_metric(0.25))
if copies.GetNumberOfPoints() <= merged.GetNumberOfPoints():
    failures.append("copied-points case: the appended grid should carry duplicate points")
case("touching boxes with copied shared points", copies, warning=["coincide", "merged"],
     reference=C.Reference(merged, 2.0))

# A tet mesh whose points are all on its surface (Delaunay3D of a faceted sphere, the usual
# way to get one in ParaView): its tets are flat slabs across the sphere. The lattice grows
# through them (its cavities shrink by all offending tets at once after 30 rounds) or, when it
# cannot, the front fills the volume; either way the summary says which, the volume is filled
# to the predicted count and no near-flat tet is left.
from vtkmodules.vtkFiltersCore import vtkDelaunay3D
from vtkmodules.vtkFiltersSources import vtkSphereSource
sphere = vtkSphereSource()
sphere.SetRadius(0.45)
sphere.SetCenter(0.5, 0.5, 0.5)
sphere.SetThetaResolution(16)
sphere.SetPhiResolution(16)
delaunay = vtkDelaunay3D()
delaunay.SetInputConnection(sphere.GetOutputPort())
delaunay.Update()
ball = vtkUnstructuredGrid()
ball.DeepCopy(delaunay.GetOutput())
ball.GetPointData().Initialize()
ball_volume = abs(C.signed_volumes(C.points_of(ball), C.tets_of(ball)[0])).sum()
polar = simple.AnalyticMetric(Input=T.producer(ball))
polar.MetricKind = "Polar 1"
polar.H0 = 0.02
run = C.run_mesher(polar, Placement="Orthogonal")
# The facets meet at ~22 deg (no ridges at the 30 deg default), so boundary collapses cut
# chords: the volume is checked to 1% instead of exactly.
bad = run.errors or C.validate(run.mesh, C.Reference(ball, ball_volume), "sphere", check_volume=False)
if not bad:
    volume = abs(C.signed_volumes(C.points_of(run.mesh), C.tets_of(run.mesh)[0])).sum()
    adapt = C.summary(run.mesh)
    if abs(volume - ball_volume) > 0.01 * ball_volume:
        bad.append("sphere: volume %.6f, the input's %.6f" % (volume, ball_volume))
    if adapt.get("placement_used") not in ("orthogonal", "standard"):
        bad.append("sphere: placement_used = %r, expected orthogonal or standard" % adapt.get("placement_used"))
    if not run.mesh.GetNumberOfCells() >= 0.5 * adapt.get("predicted_tets", 0.0):
        bad.append("sphere: %d tets for %.0f predicted: the volume was not filled" % (
            run.mesh.GetNumberOfCells(), adapt.get("predicted_tets", 0.0)))
    if not adapt.get("quality_min", 0.0) > 0.05:
        bad.append("sphere: minimum quality %r, a near-flat tet is left" % adapt.get("quality_min"))
print("%-42s %6.2fs %7d tets  %s" % ("Delaunay3D sphere (all points on surface)", run.seconds,
                                     run.mesh.GetNumberOfCells(), "OK" if not bad else "FAILED"))
failures.extend(bad)

# Inverted input cells: one tet, then every tet, given with negative orientation.
for label, which in [("one inverted input tet", [17]), ("all input tets inverted", None)]:
    g = box()
    n = g.GetNumberOfCells()
    for c in (which if which is not None else range(n)):
        ids = [g.GetCell(c).GetPointId(k) for k in range(4)]
        g.ReplaceCell(c, 4, [ids[1], ids[0], ids[2], ids[3]])
    case(label, g, warning=["invert", "orient"], reference=BOX_REFERENCE)

# A domain thinner than one metric unit: a 1 x 1 x 0.01 slab with h = 0.1.
thin = C.cube_union([(0, 0, 0)], resolution=4, cell=(1.0, 1.0, 0.01), metric=C.uniform_metric(0.1))
case("slab 1x1x0.01, h = 0.1", thin, reference=C.Reference(thin, 0.01))

C.report(failures, T.fail)
print("test_mesher_bad_input: OK")
