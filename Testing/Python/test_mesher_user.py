"""Metric Aligned Mesher, what the user sees: determinism, the Boundary port and its region ids,
regions and their interface, abort, progress, inline quality, the predicted-size refusal."""
import re
import time

import numpy as np
from paraview import simple
from vtkmodules.util.numpy_support import vtk_to_numpy

import mesher_checks as C
import metricalign_testing as T

T.load_plugin()
failures = []


def note(what, bad):
    print("%-45s %s" % (what, "OK" if not bad else "FAILED"))
    failures.extend(bad)


box = simple.XMLUnstructuredGridReader(FileName=C.data_file("box_4.vtu"))
metric = simple.AnalyticMetric(Input=box, MetricKind="Cube Linear", H0=0.05, H=0.2)
metric.UpdatePipeline()
reference = C.Reference(metric.GetClientSideObject().GetOutputDataObject(0), 1.0)

# 1. Determinism: two runs give bit-identical points and connectivity (each placement).
first = None
for placement in ["Standard", "Orthogonal"]:
    a = C.run_mesher(metric, Placement=placement)
    b = C.run_mesher(metric, Placement=placement)
    bad = [] if not a.errors else ["determinism: error %s" % a.errors]
    if not bad:
        pa, pb = C.points_of(a.mesh), C.points_of(b.mesh)
        ta, tb = C.tets_of(a.mesh)[0], C.tets_of(b.mesh)[0]
        if pa.shape != pb.shape or not np.array_equal(pa, pb):
            bad.append("%s: two runs give different points (%d vs %d)" % (placement, len(pa), len(pb)))
        if ta is None or tb is None or ta.shape != tb.shape or not np.array_equal(ta, tb):
            bad.append("%s: two runs give different connectivity" % placement)
        ma = vtk_to_numpy(a.mesh.GetPointData().GetArray("Metric"))
        mb = vtk_to_numpy(b.mesh.GetPointData().GetArray("Metric"))
        if ma.shape != mb.shape or not np.array_equal(ma, mb):
            bad.append("%s: two runs give different point metrics" % placement)
    note("determinism, %s" % placement, bad)
    first = first or a

# 2. Progress: increasing values ending at 1, reported by named stage.
values = [v for v, _ in first.progress]
stages = {s for _, s in first.progress}
bad = []
if len(set(values)) < 4:
    bad.append("progress: only %d distinct values %s" % (len(set(values)), sorted(set(values))))
if any(b < a for a, b in zip(values, values[1:])):
    bad.append("progress decreases: %s" % values)
if not values or values[-1] != 1.0 or min(values) < 0.0:
    bad.append("progress must end at 1 and stay in [0,1]: %s" % values)
for stage in ["surface", "placement", "optimisation"]:
    if not any(stage in s for s in stages):
        bad.append("progress text never names stage '%s' (got %s)" % (stage, sorted(stages)))
note("progress by stage", bad)

# 3. The Boundary port: the output's boundary triangles with BoundaryRegion; on a box each
# face is covered by one id, and the 6 faces (ridge-bounded patches) get distinct ids.
bad = []
mesh, surf = first.mesh, first.boundary
tris = C.tets_of(mesh)[0]
faces, _ = C.boundary_faces(tris)
P = C.points_of(mesh)
expected = {frozenset(tuple(P[v]) for v in f) for f in faces.tolist()}
polys = surf.GetPolys()
Q = C.points_of(surf)
offsets = vtk_to_numpy(polys.GetOffsetsArray()) if surf.GetNumberOfPolys() else np.zeros(1)
if surf.GetNumberOfCells() == 0 or surf.GetNumberOfPolys() != surf.GetNumberOfCells() or \
        np.any(np.diff(offsets) != 3):
    bad.append("Boundary port: expected only triangles, got %d cells (%d polys)" % (
        surf.GetNumberOfCells(), surf.GetNumberOfPolys()))
else:
    triangles = vtk_to_numpy(polys.GetConnectivityArray()).reshape(-1, 3)
    got = {frozenset(tuple(Q[v]) for v in t) for t in triangles.tolist()}
    if got != expected:
        bad.append("Boundary port: %d triangles, the mesh has %d boundary faces (%d missing, %d extra)"
                   % (len(got), len(expected), len(expected - got), len(got - expected)))
    ids = surf.GetCellData().GetArray("BoundaryRegion")
    if ids is None or ids.GetNumberOfTuples() != len(triangles):
        bad.append("Boundary port: BoundaryRegion cell array missing or of the wrong size")
    else:
        ids = vtk_to_numpy(ids)
        centres = Q[triangles].mean(axis=1)
        face_ids = {}
        for axis in range(3):
            for side in [0.0, 1.0]:
                on = np.all(np.abs(Q[triangles][:, :, axis] - side) < 1e-12, axis=1)
                face_ids[(axis, side)] = sorted(set(ids[on].tolist()))
        mixed = {k: v for k, v in face_ids.items() if len(v) != 1}
        if mixed:
            bad.append("Boundary port: box faces covered by several/no ids %s" % mixed)
        elif len({v[0] for v in face_ids.values()}) != 6:
            bad.append("Boundary port: the 6 box faces (bounded by ridges) share ids %s" % face_ids)
note("Boundary port and BoundaryRegion", bad)

# 3b. Boundary-region ids given on the input's boundary triangles ("BoundaryRegion") survive:
# each box face has its own id, and the bottom face two (x < 0.5: 10, x > 0.5: 11) whose
# dividing line must be kept like a ridge.
from vtkmodules.vtkCommonCore import vtkIntArray
from vtkmodules.vtkCommonDataModel import VTK_TRIANGLE

tagged = C.set_metric(C.read_box("box_4.vtu"), C.uniform_metric(0.2))
Pin = C.points_of(tagged)
in_faces, _ = C.boundary_faces(C.tets_of(tagged)[0])
tags = vtkIntArray()
tags.SetName("BoundaryRegion")
for _ in range(tagged.GetNumberOfCells()):
    tags.InsertNextValue(0)


def tag_of(centre):
    for axis in range(3):
        for side, base in [(0.0, 1), (1.0, 4)]:
            if abs(centre[axis] - side) < 1e-12:
                if axis == 2 and side == 0.0:
                    return 10 if centre[0] < 0.5 else 11
                return base + axis
    raise AssertionError("boundary face off the box")


for f in in_faces.tolist():
    tagged.InsertNextCell(VTK_TRIANGLE, 3, f)
    tags.InsertNextValue(tag_of(Pin[f].mean(axis=0)))
tagged.GetCellData().AddArray(tags)
run = C.run_mesher(T.producer(tagged), Placement="Standard")
bad = ["tagged input: error %s" % run.errors] if run.errors else []
if not bad:
    bad += C.validate(run.mesh, C.Reference(C.read_box("box_4.vtu"), 1.0), "tagged input")
    surf = run.boundary
    ids = surf.GetCellData().GetArray("BoundaryRegion")
    if surf.GetNumberOfPolys() == 0 or ids is None:
        bad.append("tagged input: Boundary port empty or without BoundaryRegion")
    else:
        Q = C.points_of(surf)
        tri = vtk_to_numpy(surf.GetPolys().GetConnectivityArray()).reshape(-1, 3)
        ids = vtk_to_numpy(ids)
        wrong, straddle = 0, 0
        for t, i in zip(tri.tolist(), ids.tolist()):
            X = Q[t]
            try:
                expected_tag = tag_of(X.mean(axis=0))
            except AssertionError:
                wrong += 1
                continue
            if expected_tag in (10, 11) and X[:, 0].min() < 0.5 - 1e-12 and X[:, 0].max() > 0.5 + 1e-12:
                straddle += 1
            elif i != expected_tag:
                wrong += 1
        if wrong or straddle:
            bad.append("tagged input: %d of %d output boundary triangles carry the wrong id, %d straddle "
                       "the line between ids 10 and 11" % (wrong, len(tri), straddle))
note("BoundaryRegion ids from the input's triangles", bad)

# 4. Two regions (stacked boxes, RegionId 1 below z = 0.5, 2 above): ids survive, the
# interface is kept (no tet crosses it, each region keeps its volume, the plane is covered).
stack = C.cube_union([(0, 0, 0), (0, 0, 1)], resolution=2, cell=(1.0, 1.0, 0.5),
                     metric=C.uniform_metric(0.2), region=lambda i, j, k: 1 + k)
for placement in ["Standard", "Orthogonal"]:
    run = C.run_mesher(T.producer(stack), Placement=placement)
    bad = ["regions: error %s" % run.errors] if run.errors else []
    if not bad:
        bad = C.validate(run.mesh, C.Reference(stack, 1.0), "regions " + placement)
        region = run.mesh.GetCellData().GetArray("RegionId")
        if region is None or region.GetNumberOfTuples() != run.mesh.GetNumberOfCells():
            bad.append("regions: RegionId cell array missing on the output")
        elif C.tets_of(run.mesh)[0] is not None:
            r = vtk_to_numpy(region)
            tets = C.tets_of(run.mesh)[0]
            Pm = C.points_of(run.mesh)
            z = Pm[tets][:, :, 2]
            tol = 1e-12
            crossing = (z.min(axis=1) < 0.5 - tol) & (z.max(axis=1) > 0.5 + tol)
            if np.any(crossing):
                bad.append("regions: %d tets cross the interface z=0.5" % int(np.sum(crossing)))
            if sorted(set(r.tolist())) != [1, 2]:
                bad.append("regions: ids %s, expected [1, 2]" % sorted(set(r.tolist())))
            vol = C.signed_volumes(Pm, tets)
            below = z.max(axis=1) <= 0.5 + tol
            if np.any((r == 1) != below):
                bad.append("regions: %d tets carry the id of the other side" % int(np.sum((r == 1) != below)))
            for rid in [1, 2]:
                v = float(vol[r == rid].sum())
                if abs(v - 0.5) > 1e-9:
                    bad.append("regions: region %d has volume %.15g, expected 0.5" % (rid, v))
            keys, _, owner, fc = C.face_table(tets)
            on = np.all(np.abs(Pm[fc][:, :, 2] - 0.5) <= tol, axis=1)
            a, b, c = (Pm[fc[on][:, k]] for k in range(3))
            area = 0.5 * np.linalg.norm(np.cross(b - a, c - a), axis=1).sum() / 2.0  # each twice
            if abs(area - 1.0) > 1e-9:
                bad.append("regions: interface faces cover %.12g of the z=0.5 plane, expected 1" % area)
    note("regions and interface, %s" % placement, bad)


# 4b. Three regions meeting along the interior edge x = y = 1 of a 2x2x1 block (1: x,y < 1;
# 2: x > 1, y < 1; 3: y > 1): every tet stays in its region, each region keeps its volume.
quadrant = {(0, 0, 0): 1, (1, 0, 0): 2, (0, 1, 0): 3, (1, 1, 0): 3}
block = C.cube_union(list(quadrant), resolution=2, metric=C.uniform_metric(0.15),
                     region=lambda i, j, k: quadrant[(i, j, k)])
run = C.run_mesher(T.producer(block), Placement="Standard")
bad = ["three regions: error %s" % run.errors] if run.errors else []
if not bad:
    bad = C.validate(run.mesh, C.Reference(block, 4.0), "three regions")
    region = run.mesh.GetCellData().GetArray("RegionId")
    if region is None:
        bad.append("three regions: RegionId missing")
    else:
        r = vtk_to_numpy(region)
        Pm = C.points_of(run.mesh)
        tets = C.tets_of(run.mesh)[0]
        X, tol = Pm[tets], 1e-12
        inside = {1: (X[:, :, 0] <= 1 + tol) & (X[:, :, 1] <= 1 + tol),
                  2: (X[:, :, 0] >= 1 - tol) & (X[:, :, 1] <= 1 + tol), 3: X[:, :, 1] >= 1 - tol}
        vol = C.signed_volumes(Pm, tets)
        for rid, expected_volume in [(1, 1.0), (2, 1.0), (3, 2.0)]:
            outside = ~np.all(inside[rid][r == rid], axis=1)
            if np.any(outside):
                bad.append("three regions: %d tets of region %d outside it" % (int(outside.sum()), rid))
            if abs(vol[r == rid].sum() - expected_volume) > 1e-9:
                bad.append("three regions: region %d volume %.15g, expected %g" % (
                    rid, vol[r == rid].sum(), expected_volume))
note("three regions meeting at an edge", bad)

# 5. Abort: an observer aborts at the first progress event inside the engine (value > 0);
# the filter returns promptly, leaves an empty output, and the next run works.
def abort_case(source, what, then_rerun, when=lambda value, stage: value > 0.0):
    source.UpdatePipeline()
    mesher = simple.MetricAlignedMesher(Input=source, Placement="Standard")
    algorithm = mesher.GetClientSideObject()
    state = {"at": None, "errors": []}

    def on_progress(obj, event):
        if state["at"] is None and when(obj.GetProgress(), obj.GetProgressText() or ""):
            state["at"] = time.perf_counter()
            obj.SetAbortExecute(1)

    tag = algorithm.AddObserver("ProgressEvent", on_progress)
    algorithm.AddObserver("ErrorEvent", lambda o, e: state["errors"].append(e))
    start = time.perf_counter()
    mesher.UpdatePipeline()
    end = time.perf_counter()
    bad = ["%s: error %s" % (what, state["errors"])] if state["errors"] else []
    if state["at"] is None:
        bad.append("%s: no progress event > 0 before the end" % what)
    else:
        delay = end - state["at"]
        print("  %s: abort requested after %.2fs, returned %.2fs later" % (what, state["at"] - start, delay))
        if delay > 3.0:
            bad.append("%s: abort honoured only after %.2fs" % (what, delay))
    out = algorithm.GetOutputDataObject(0)
    if out.GetNumberOfCells() != 0 or algorithm.GetOutputDataObject(1).GetNumberOfCells() != 0:
        bad.append("%s: an aborted run must leave empty outputs, got %d tets" % (what, out.GetNumberOfCells()))
    if then_rerun:
        # VTK leaves AbortExecute set: the caller who set it clears it, then re-runs.
        algorithm.RemoveObserver(tag)
        algorithm.SetAbortExecute(0)
        algorithm.Modified()
        mesher.SMProxy.MarkModified(mesher.SMProxy)
        mesher.UpdatePipeline()
        again = algorithm.GetOutputDataObject(0)
        if again.GetNumberOfCells() == 0:
            bad.append("%s: the run after an abort gives an empty output" % what)
        else:
            bad += C.validate(again, reference, what + " (run after the abort)")
    simple.Delete(mesher)
    return bad


note("abort, small case then rerun", abort_case(metric, "abort box_4", True))
big = simple.AnalyticMetric(Input=simple.XMLUnstructuredGridReader(FileName=C.data_file("box_10.vtu")),
                            MetricKind="Cube Linear", H0=0.005, H=0.1)
note("abort, box_10 cube-linear 0.005", abort_case(
    big, "abort box_10 in optimisation", False, lambda value, stage: "optimi" in stage))

# 6. Compute Quality adds the Metric Mesh Quality cell arrays, equal to the quality filter's.
QUALITY_ARRAYS = ["MetricQuality", "MetricEdgeLengthMin", "MetricEdgeLengthMax", "MetricVolume",
                  "AlignmentAngleMean", "AlignmentAngleMax", "OrthogonalityDeviation",
                  "AlignedEdgeCount"]
run = C.run_mesher(metric, Placement="Standard", ComputeQuality=1)
bad = ["ComputeQuality: error %s" % run.errors] if run.errors else []
if not bad:
    missing = [n for n in QUALITY_ARRAYS if run.mesh.GetCellData().GetArray(n) is None]
    if missing:
        bad.append("ComputeQuality=1: cell arrays %s missing (has %s)" % (missing, [
            run.mesh.GetCellData().GetArrayName(i) for i in range(run.mesh.GetCellData().GetNumberOfArrays())]))
    else:
        measured = simple.MetricMeshQuality(Input=T.producer(first.mesh))
        measured.UpdatePipeline()
        ref_q = vtk_to_numpy(measured.GetClientSideObject().GetOutputDataObject(0)
                             .GetCellData().GetArray("MetricQuality"))
        got_q = vtk_to_numpy(run.mesh.GetCellData().GetArray("MetricQuality"))
        if got_q.shape != ref_q.shape or not np.allclose(got_q, ref_q, rtol=1e-9, atol=1e-12):
            bad.append("ComputeQuality: MetricQuality differs from the Metric Mesh Quality filter's")
    without = first.mesh.GetCellData().GetArray("MetricQuality")
    if without is not None:
        bad.append("ComputeQuality=0 must not add MetricQuality")
note("ComputeQuality arrays", bad)

# 7. Predicted size: uniform h = 1e-3 on the unit box asks for ~8.49e9 tets -> refused, with
# the predicted count in the message and the way out (Allow Large Output). Not run with it.
huge = simple.AnalyticMetric(Input=box, MetricKind="Uniform", H=0.001)
run = C.run_mesher(huge)
bad = []
if not run.errors:
    bad.append("h = 1e-3 on the unit box must be refused (%.1fs, %d tets)" % (
        run.seconds, run.mesh.GetNumberOfCells()))
else:
    text = " ".join(run.errors)
    plain = re.sub(r"(?<=\d)[,'](?=\d{3})", "", text)
    numbers = [float(x) for x in re.findall(r"\d+(?:\.\d+)?(?:[eE][+-]?\d+)?", plain)]
    if not any(7.5e9 <= x <= 9.5e9 for x in numbers):
        bad.append("refusal must state the predicted count (~8.49e9): %r" % text)
    if "allow" not in text.lower():
        bad.append("refusal should name the Allow Large Output property: %r" % text)
    if run.mesh.GetNumberOfCells() != 0 or run.seconds > 5.0:
        bad.append("refusal must be immediate and leave an empty output (%.1fs)" % run.seconds)
# The predicted count of an accepted run is the documented 8.49 x integral of sqrt(det M).
small = C.run_mesher(simple.AnalyticMetric(Input=box, MetricKind="Uniform", H=0.2))
s = C.summary(small.mesh) if not small.errors else None
if not s or abs(s.get("predicted_tets", 0) - 8.49 * 125.0) > 0.01 * 8.49 * 125.0:
    bad.append("uniform h=0.2: predicted_tets %s, expected 8.49 x 125 = 1061" % (s or {}).get("predicted_tets"))
note("predicted-size refusal", bad)

# 8. Input Points: a second pass on the first pass's output (the metric re-evaluated on it, as an
# adaptation loop does) keeps its points under Auto and adapts it in place; Replace re-places.
first_pass = simple.MetricAlignedMesher(Input=metric, Placement="Standard")
again = simple.AnalyticMetric(Input=first_pass, MetricKind="Cube Linear", H0=0.05, H=0.2)
bad = []
for mode, kept in [("Auto", True), ("Replace", False), ("Keep", True)]:
    run = C.run_mesher(again, Placement="Standard", InputPoints=mode)
    if run.errors:
        bad.append("InputPoints=%s: %s" % (mode, run.errors))
        continue
    bad += ["InputPoints=%s: %s" % (mode, f) for f in C.validate(run.mesh, reference)]
    s = C.summary(run.mesh)
    if s.get("input_points_kept") is not kept:
        bad.append("InputPoints=%s: input_points_kept %r, expected %r (input in band %s)" % (
            mode, s.get("input_points_kept"), kept, s.get("input_edges_in_band")))
    if kept and (s.get("inserted") != 0 or s.get("placement_used") != "input"):
        bad.append("InputPoints=%s: kept points must insert none (inserted %s, placement_used %r)" % (
            mode, s.get("inserted"), s.get("placement_used")))
    if not 0.9 <= s.get("input_edges_in_band", 0) <= 1.0:
        bad.append("InputPoints=%s: input_edges_in_band %s, a first pass's output is >= 0.9" % (
            mode, s.get("input_edges_in_band")))
note("Input Points Auto / Replace / Keep", bad)

C.report(failures, T.fail)
print("test_mesher_user: OK")
