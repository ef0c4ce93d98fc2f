"""Metric Aligned Mesher, Gradation: a metric that jumps 5x across one background cell is graded
before meshing, so the output's metric grows by at most about beta per unit length along the
output's edges and the mesh conforms to it; 0 meshes the metric as given; a beta of 1 or less
is refused with a message; an abort while grading is honoured."""
import math

import numpy as np
from vtkmodules.util.numpy_support import vtk_to_numpy

import mesher_checks as C
import metricalign_testing as T

T.load_plugin()
failures = []
BETA = 1.5


def note(what, bad):
    print("%-45s %s" % (what, "OK" if not bad else "FAILED"))
    failures.extend(bad)


def jump_metric(X):
    """Isotropic, h = 0.06 for x < 0.3 and 0.3 beyond: a jump within one 0.25-wide cell."""
    h = np.where(X[:, 0] < 0.3, 0.06, 0.3)
    M = np.zeros((len(X), 6))
    M[:, 0] = M[:, 1] = M[:, 2] = 1.0 / h ** 2
    return M


def steepest_growth(mesh):
    """Largest ln(h_q / h_p) per unit metric length over the output's edges, h the isotropic
    size 1/sqrt(mean eigenvalue) of the output's Metric, the length in the finer end's metric."""
    P = C.points_of(mesh)
    M = vtk_to_numpy(mesh.GetPointData().GetArray("Metric"))
    h = 1.0 / np.sqrt(M[:, :3].mean(axis=1))
    tets = C.tets_of(mesh)[0]
    edges = np.unique(np.sort(np.concatenate(
        [tets[:, [a, b]] for a, b in [(0, 1), (0, 2), (0, 3), (1, 2), (1, 3), (2, 3)]]), axis=1),
        axis=0)
    p, q = edges[:, 0], edges[:, 1]
    fine = np.minimum(h[p], h[q])
    length = np.linalg.norm(P[p] - P[q], axis=1) / fine
    return float(np.max(np.abs(np.log(h[q] / h[p])) / length))


source = T.producer(C.set_metric(C.read_box("box_4.vtu"), jump_metric))
as_given = C.run_mesher(source, Placement="Standard")
graded = C.run_mesher(source, Placement="Standard", Gradation=BETA)

# 1. Both runs mesh; the graded run's metric grows by about ln(beta) per unit length at most,
# the given metric by far more (the jump).
bad = ["%s: %s" % (what, run.text()) for what, run in [("as given", as_given), ("graded", graded)]
       if run.errors]
if not bad:
    given_growth, graded_growth = steepest_growth(as_given.mesh), steepest_growth(graded.mesh)
    print("steepest growth per unit length: as given %.3f, graded %.3f (ln beta %.3f)"
          % (given_growth, graded_growth, math.log(BETA)))
    # The output's metric is interpolated from the graded background: a little over ln beta.
    bound = 1.5 * math.log(BETA)
    if graded_growth > bound:
        bad.append("graded: the output's metric grows by %.3f per unit length (bound %.3f)"
                   % (graded_growth, bound))
    if given_growth < bound:
        bad.append("as given: growth %.3f per unit length, the jump should show" % given_growth)
note("the output's metric is graded", bad)

# 2. The graded mesh is valid and conforms to its (graded) metric.
bad = []
if not graded.errors and not as_given.errors:
    bad += C.validate(graded.mesh, C.Reference(source.GetClientSideObject().GetOutputDataObject(0),
                                               1.0), "graded", check_summary=False)
    band_graded = C.summary(graded.mesh)["edges_in_band"]
    band_given = C.summary(as_given.mesh)["edges_in_band"]
    print("edges in band: as given %.4f, graded %.4f" % (band_given, band_graded))
    if band_graded < 0.97:
        bad.append("graded: %.2f%% of edges in band (as given %.2f%%)"
                   % (100 * band_graded, 100 * band_given))
note("the graded mesh is valid and in band", bad)

# 3. A beta of 1 or less is refused, naming the property.
refused = C.run_mesher(source, Placement="Standard", Gradation=0.8)
bad = []
if not any("Gradation must be above 1" in e for e in refused.errors):
    bad.append("Gradation 0.8: expected a refusal naming Gradation, got %s" % refused.text())
if refused.mesh.GetNumberOfCells() != 0:
    bad.append("Gradation 0.8: %d cells on the output" % refused.mesh.GetNumberOfCells())
note("Gradation 0.8 is refused", bad)

# 4. An abort while the metric is graded returns with empty outputs, and no error.
def abort_in_gradation():
    from paraview import simple
    mesher = simple.MetricAlignedMesher(Input=source, Placement="Standard", Gradation=BETA)
    algorithm = mesher.GetClientSideObject()
    state = {"stage": None, "errors": [], "later": []}

    def on_progress(obj, event):
        stage = obj.GetProgressText() or ""
        if state["stage"] is None and stage == "gradation":
            state["stage"] = stage
            obj.SetAbortExecute(1)
        elif state["stage"] is not None:
            state["later"].append(stage)

    algorithm.AddObserver("ProgressEvent", on_progress)
    algorithm.AddObserver("ErrorEvent", lambda o, e: state["errors"].append(e))
    mesher.UpdatePipeline()
    bad = ["abort in gradation: error %s" % state["errors"]] if state["errors"] else []
    if state["stage"] is None:
        bad.append("abort in gradation: no progress event named 'gradation'")
    elif any(s not in ("gradation", "grading the metric") for s in state["later"]):
        bad.append("abort in gradation: the run went on to %s" % sorted(set(state["later"])))
    if algorithm.GetOutputDataObject(0).GetNumberOfCells() != 0:
        bad.append("abort in gradation: %d cells on the output"
                   % algorithm.GetOutputDataObject(0).GetNumberOfCells())
    algorithm.SetAbortExecute(0)
    simple.Delete(mesher)
    return bad


note("abort while grading", abort_in_gradation())

# 5. The command line: `adapt --gradation B` grades, says so in its JSON, and refuses B <= 1.
def cli_gradation():
    import json
    import os
    import subprocess
    from vtkmodules.vtkIOXML import vtkXMLUnstructuredGridWriter
    cli = os.environ.get("METRICALIGN_CLI", "metricalign")
    writer = vtkXMLUnstructuredGridWriter()
    writer.SetFileName("jump.vtu")
    writer.SetInputData(source.GetClientSideObject().GetOutputDataObject(0))
    writer.Write()
    bad = []
    run = subprocess.run([cli, "adapt", "jump.vtu", "-o", "graded.vtu", "--placement", "standard",
                          "--gradation", str(BETA), "--json", "graded.json"],
                         capture_output=True, text=True)
    if run.returncode != 0:
        return ["adapt --gradation: exit %d: %s" % (run.returncode, run.stderr.strip())]
    report = json.load(open("graded.json"))
    if report.get("gradation") != BETA:
        bad.append("adapt --gradation: the JSON says gradation %s" % report.get("gradation"))
    if report["edges_in_band"] < 0.97:
        bad.append("adapt --gradation: %.2f%% in band" % (100 * report["edges_in_band"]))
    refused = subprocess.run([cli, "adapt", "jump.vtu", "-o", "no.vtu", "--gradation", "0.5"],
                             capture_output=True, text=True)
    if refused.returncode != 1 or "Gradation must be above 1" not in refused.stderr:
        bad.append("adapt --gradation 0.5: exit %d, %s" % (refused.returncode, refused.stderr.strip()))
    return bad


note("adapt --gradation on the command line", cli_gradation())

C.report(failures, T.fail)
print("OK")
