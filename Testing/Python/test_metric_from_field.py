"""Metric From Field and Metric Transfer Fields through the plugin: a quadratic field gives the
closed-form multiscale metric (tets and hexahedra), the complexity meets its target within 2%,
bad inputs give clear errors, the transfer is exact on linear fields, and the CLI works."""
import math
import os
import random
import subprocess
import tempfile

from paraview import simple
from vtkmodules.util.misc import calldata_type
from vtkmodules.util.vtkConstants import VTK_STRING
from vtkmodules.vtkCommonCore import vtkDoubleArray, vtkIntArray, vtkPoints
from vtkmodules.vtkCommonDataModel import (VTK_HEXAHEDRON, VTK_TETRA, VTK_TRIANGLE,
                                           vtkUnstructuredGrid)
from vtkmodules.vtkIOXML import vtkXMLUnstructuredGridReader, vtkXMLUnstructuredGridWriter

import metricalign_testing as T

T.load_plugin()

# H = R diag(400, -25, 1) R^T (indefinite), f = 1/2 x^T H x + linear part.
R = T.rotation((0.3, -0.5, 0.8), 0.7)
EIG = (400.0, -25.0, 1.0)
H = [[sum(R[i][k] * EIG[k] * R[j][k] for k in range(3)) for j in range(3)] for i in range(3)]
ABS_H = [[sum(R[i][k] * abs(EIG[k]) * R[j][k] for k in range(3)) for j in range(3)] for i in range(3)]


def quadratic(p):
    return 0.5 * sum(p[i] * H[i][j] * p[j] for i in range(3) for j in range(3)) + 2 * p[0] - p[2]


def kuhn_grid(n, perturbation=0.0, seed=5):
    rnd = random.Random(seed)
    pts = vtkPoints()
    pts.SetDataTypeToDouble()
    coords = []
    h = 1.0 / n
    for k in range(n + 1):
        for j in range(n + 1):
            for i in range(n + 1):
                p = [i * h, j * h, k * h]
                for a, idx in enumerate((i, j, k)):
                    if 0 < idx < n:
                        p[a] += rnd.uniform(-1, 1) * perturbation * h
                coords.append(p)
                pts.InsertNextPoint(p)
    grid = vtkUnstructuredGrid()
    grid.SetPoints(pts)
    pid = lambda i, j, k: (k * (n + 1) + j) * (n + 1) + i
    for k in range(n):
        for j in range(n):
            for i in range(n):
                corner = lambda b: pid(i + (b & 1), j + ((b >> 1) & 1), k + ((b >> 2) & 1))
                for a, b in T.KUHN_PATHS:
                    tet = [corner(0), corner(a), corner(b), corner(7)]
                    if T.signed_volume(*[coords[t] for t in tet]) < 0:
                        tet[1], tet[2] = tet[2], tet[1]
                    grid.InsertNextCell(VTK_TETRA, 4, tet)
    return grid, coords


def hex_grid(n):
    pts = vtkPoints()
    pts.SetDataTypeToDouble()
    coords = []
    h = 1.0 / n
    for k in range(n + 1):
        for j in range(n + 1):
            for i in range(n + 1):
                coords.append([i * h, j * h, k * h])
                pts.InsertNextPoint(coords[-1])
    grid = vtkUnstructuredGrid()
    grid.SetPoints(pts)
    pid = lambda i, j, k: (k * (n + 1) + j) * (n + 1) + i
    for k in range(n):
        for j in range(n):
            for i in range(n):
                grid.InsertNextCell(VTK_HEXAHEDRON, 8, [
                    pid(i, j, k), pid(i + 1, j, k), pid(i + 1, j + 1, k), pid(i, j + 1, k),
                    pid(i, j, k + 1), pid(i + 1, j, k + 1), pid(i + 1, j + 1, k + 1), pid(i, j + 1, k + 1)])
    return grid, coords


def add_point_field(grid, coords, name, fn, components=1, array_type=vtkDoubleArray):
    a = array_type()
    a.SetName(name)
    a.SetNumberOfComponents(components)
    for p in coords:
        v = fn(p)
        a.InsertNextTuple(v if isinstance(v, (list, tuple)) else [v])
    grid.GetPointData().AddArray(a)
    return a


def run(grid, expect_error=None, **properties):
    """Runs Metric From Field; returns (output, log text). Checks the error text when expected."""
    messages = []

    @calldata_type(VTK_STRING)
    def collect(obj, event, data):
        messages.append("%s: %s" % ("ERROR" if event == "ErrorEvent" else "WARNING", data))

    f = simple.MetricFromField(Input=T.producer(grid), **properties)
    algorithm = f.GetClientSideObject()
    algorithm.AddObserver("ErrorEvent", collect)
    algorithm.AddObserver("WarningEvent", collect)
    f.UpdatePipeline()
    out = simple.servermanager.Fetch(f)
    text = "\n".join(messages)
    simple.Delete(f)
    if expect_error:
        T.check("ERROR" in text and expect_error in text,
                "expected an error containing %r, got: %s" % (expect_error, text))
        T.check(out.GetPointData().GetArray("Metric") is None, "an error must not produce a metric")
    else:
        T.check("ERROR" not in text, "unexpected error: " + text)
    return out, text


def complexity(grid, metric):
    """sum over cells of |V| * mean sqrt(det M) (tets only)."""
    total = 0.0
    for c in range(grid.GetNumberOfCells()):
        ids = [grid.GetCell(c).GetPointId(i) for i in range(4)]
        v = abs(T.signed_volume(*[grid.GetPoint(i) for i in ids]))
        s = 0.0
        for i in ids:
            xx, yy, zz, xy, yz, xz = metric.GetTuple6(i)
            det = xx * (yy * zz - yz * yz) - xy * (xy * zz - yz * xz) + xz * (xy * yz - yy * xz)
            s += math.sqrt(max(det, 0.0))
        total += v * s / 4
    return total


def expected_metric(target):
    det = abs(EIG[0] * EIG[1] * EIG[2])
    D = (target / det ** (2.0 / 7.0)) ** (2.0 / 3.0)
    s = D * det ** (-1.0 / 7.0)
    return [s * ABS_H[0][0], s * ABS_H[1][1], s * ABS_H[2][2], s * ABS_H[0][1], s * ABS_H[1][2],
            s * ABS_H[0][2]]


def max_rel_error(metric, expected):
    scale = max(abs(e) for e in expected)
    return max(abs(metric.GetComponent(i, c) - expected[c]) / scale
               for i in range(metric.GetNumberOfTuples()) for c in range(6))


# 1. Quadratic field on a perturbed tet grid: exact metric, complexity within 2%.
tets, coords = kuhn_grid(5, 0.2)
add_point_field(tets, coords, "f", quadratic)
out, _ = run(tets, Field=["POINTS", "f"], TargetMode="Complexity", TargetComplexity=5000, HMax=10)
metric = out.GetPointData().GetArray("Metric")
T.check(metric is not None and metric.GetNumberOfComponents() == 6, "Metric array (6 components)")
T.check(out.GetPointData().GetTensors().GetName() == "Metric", "Metric is the active tensors")
err = max_rel_error(metric, expected_metric(5000))
print("quadratic field on perturbed tets: metric rel. error %.3g" % err)
T.check(err < 1e-9, "quadratic field must give the closed-form metric (rel. error %g)" % err)
achieved = T.field_value(out, "MetricComplexity")
T.check_close(complexity(out, metric) / 5000, 1.0, 0.02, "complexity vs target")
T.check_close(achieved / 5000, 1.0, 0.02, "reported complexity vs target")
T.check_close(T.field_value(out, "MetricPredictedVertices"), math.sqrt(2) * achieved, 1e-6 * achieved,
              "predicted vertices")
T.check(out.GetPointData().GetArray("Hessian") is not None, "Hessian array")

# 2. The same on hexahedra (split internally), and through a vector's component.
hexes, hcoords = hex_grid(5)
add_point_field(hexes, hcoords, "f", quadratic)
add_point_field(hexes, hcoords, "v", lambda p: [quadratic(p), 3.0, -1.0], components=3)
out, _ = run(hexes, Field=["POINTS", "f"], TargetMode="Complexity", TargetComplexity=5000, HMax=10)
err = max_rel_error(out.GetPointData().GetArray("Metric"), expected_metric(5000))
print("quadratic field on hexahedra: metric rel. error %.3g" % err)
T.check(err < 1e-9, "hexahedra: closed-form metric (rel. error %g)" % err)
T.check(out.GetNumberOfCells() == hexes.GetNumberOfCells(), "output keeps the input grid")
out, _ = run(hexes, Field=["POINTS", "v"], Component=0, TargetMode="Complexity",
             TargetComplexity=5000, HMax=10)
err = max_rel_error(out.GetPointData().GetArray("Metric"), expected_metric(5000))
T.check(err < 2e-3, "vector component 0: closed-form metric (rel. error %g)" % err)

# 3. Complexity within 2% on a thin tanh layer, vertex targets, bounds and gradation.
layer, lcoords = kuhn_grid(10, 0.2)
n = [1 / math.sqrt(5.25), 2 / math.sqrt(5.25), 0.5 / math.sqrt(5.25)]
add_point_field(layer, lcoords, "u", lambda p: math.tanh(40 * (sum(n[i] * p[i] for i in range(3)) - 0.5)))
add_point_field(layer, lcoords, "w", lambda p: math.sin(3 * p[0]) * p[1] * p[1])
for props in ({"TargetMode": "Vertices", "TargetVertices": 20000},
              {"TargetMode": "Complexity", "TargetComplexity": 3000, "HMin": 0.003, "HMax": 0.2,
               "MaxAnisotropy": 30, "Gradation": 1.5, "P": 4},
              {"TargetMode": "Complexity", "TargetComplexity": 3000, "AdditionalFields": "w"}):
    out, _ = run(layer, Field=["POINTS", "u"], **props)
    target = props.get("TargetComplexity", props.get("TargetVertices", 0) / math.sqrt(2))
    c = complexity(out, out.GetPointData().GetArray("Metric"))
    print("tanh layer %s: complexity %.6g, target %.6g (%+.2f%%)" % (props, c, target, 100 * (c / target - 1)))
    T.check_close(c / target, 1.0, 0.02, "complexity within 2%% (%s)" % props)

# 4. Bad inputs, each with a clear message.
g, gc = kuhn_grid(3)
add_point_field(g, gc, "c", lambda p: 4.0)
out, text = run(g, Field=["POINTS", "c"], HMax=0.25)
T.check("zero" in text, "constant field: a warning that the Hessian is zero, got: " + text)
m = out.GetPointData().GetArray("Metric")
T.check_close(m.GetComponent(0, 0), 16.0, 1e-9, "constant field: size h_max")
T.check("zero" in out.GetFieldData().GetAbstractArray("MetricFromFieldMessage").GetValue(0),
        "constant field: message in field data")

g, gc = kuhn_grid(3)
a = add_point_field(g, gc, "f", quadratic)
a.SetValue(7, float("nan"))
run(g, expect_error="point 7", Field=["POINTS", "f"])

# A cell field (finite-volume output) is averaged to the points first, with a warning: on the
# quadratic, its cell-centre values give about the point field's metric inside the grid.
g, gc = kuhn_grid(6)
cells = vtkDoubleArray()
cells.SetName("cf")
for c in range(g.GetNumberOfCells()):
    ids = [g.GetCell(c).GetPointId(i) for i in range(4)]
    cells.InsertNextValue(quadratic([sum(gc[i][a] for i in ids) / 4 for a in range(3)]))
g.GetCellData().AddArray(cells)
add_point_field(g, gc, "f", quadratic)
from_cells, text = run(g, Field=["CELLS", "cf"])
T.check("averaged to the points" in text, "cell field: no warning that it was averaged: " + text)
T.check(from_cells.GetPointData().GetArray("Metric") is not None, "cell field: no Metric")
hc = from_cells.GetPointData().GetArray("Hessian")
inner = [i for i, p in enumerate(gc) if all(0.3 < x < 0.7 for x in p)]
# The recovered Hessian inside the grid against the exact one (largest entry H_xx or so).
k, exact = max(enumerate([H[0][0], H[1][1], H[2][2]]), key=lambda e: abs(e[1]))
ratios = sorted(hc.GetComponent(i, k) / exact for i in inner)
median = ratios[len(ratios) // 2]
print("cell field: recovered Hessian / exact (component %d), median over %d inner points %.3f" % (
    k, len(inner), median))
T.check(0.8 < median < 1.25, "cell field: recovered Hessian %.3f of the exact one" % median)
run(g, expect_error="No point or cell array", Field=["POINTS", "missing"])

flat = vtkUnstructuredGrid()
fp = vtkPoints()
for p in ([0, 0, 0], [1, 0, 0], [0, 1, 0], [1, 1, 0]):
    fp.InsertNextPoint(p)
flat.SetPoints(fp)
flat.InsertNextCell(VTK_TRIANGLE, 3, [0, 1, 2])
flat.InsertNextCell(VTK_TRIANGLE, 3, [1, 3, 2])
add_point_field(flat, [[0, 0, 0], [1, 0, 0], [0, 1, 0], [1, 1, 0]], "f", quadratic)
run(flat, expect_error="3D grid", Field=["POINTS", "f"])

g, gc = kuhn_grid(3)
add_point_field(g, gc, "f", quadratic)
run(g, expect_error="positive", Field=["POINTS", "f"], TargetMode="Complexity", TargetComplexity=0)
run(g, expect_error="vertices", Field=["POINTS", "f"], TargetMode="Complexity", TargetComplexity=1e12)

# 5. Metric Transfer Fields: exact on linear fields; cell values by centroid; types kept.
source, scoords = kuhn_grid(6, 0.25, seed=11)
lin = lambda p: [1 + 2 * p[0] - 3 * p[1] + 0.5 * p[2], 4 * p[2]]
add_point_field(source, scoords, "lin", lin, components=2)
ids = add_point_field(source, scoords, "label", lambda p: 7, array_type=vtkIntArray)
target, tcoords = kuhn_grid(4, 0.3, seed=12)
transfer = simple.MetricTransferFields(Input=T.producer(target), Source=T.producer(source))
transfer.UpdatePipeline()
out = simple.servermanager.Fetch(transfer)
arr = out.GetPointData().GetArray("lin")
T.check(arr is not None and arr.GetNumberOfComponents() == 2, "transferred point array")
err = max(abs(arr.GetComponent(i, c) - lin(tcoords[i])[c]) for i in range(len(tcoords)) for c in range(2))
print("transfer of a linear field: max error %.3g" % err)
T.check(err < 1e-12, "transfer must be exact for linear fields (error %g)" % err)
T.check(out.GetPointData().GetArray("label").GetDataTypeAsString() == "int", "integer type kept")
T.check(out.GetPointData().GetArray("label").GetValue(3) == 7, "integer value kept")
simple.Delete(transfer)
# Cells: a 3^3 source of hexahedra carrying their cube index; every tet of a 6^3 Kuhn target
# lies inside one source cube, whose index it must get.
hsrc, _ = hex_grid(3)
cid = vtkIntArray()
cid.SetName("cube")
for c in range(hsrc.GetNumberOfCells()):
    cid.InsertNextValue(c)
hsrc.GetCellData().AddArray(cid)
fine, fcoords = kuhn_grid(6)
transfer = simple.MetricTransferFields(Input=T.producer(fine), Source=T.producer(hsrc))
transfer.UpdatePipeline()
out2 = simple.servermanager.Fetch(transfer)
cube = out2.GetCellData().GetArray("cube")
T.check(cube is not None and cube.GetNumberOfTuples() == fine.GetNumberOfCells(), "cell array")
T.check(cube.GetDataTypeAsString() == "int", "cell array type kept")
for c in range(fine.GetNumberOfCells()):
    pts = [fcoords[fine.GetCell(c).GetPointId(i)] for i in range(4)]
    x = [min(2, int(3 * sum(q[a] for q in pts) / 4)) for a in range(3)]
    T.check(cube.GetValue(c) == (x[2] * 3 + x[1]) * 3 + x[0], "cell %d: value of the source cell "
            "containing its centroid" % c)
simple.Delete(transfer)
T.check(target.GetPointData().GetArray("lin") is None, "the target input was not modified")
simple.Delete(transfer)

# 6. The CLI.
cli = os.environ.get("METRICALIGN_CLI")
if cli and os.path.exists(cli):
    tmp = tempfile.mkdtemp()
    path = os.path.join(tmp, "in.vtu")
    w = vtkXMLUnstructuredGridWriter()
    w.SetFileName(path)
    w.SetInputData(tets)
    w.SetDataModeToBinary()
    w.Write()
    outpath = os.path.join(tmp, "out.vtu")
    r = subprocess.run([cli, "metric", path, "--field", "f", "--complexity", "5000", "--hmax", "10",
                        "-o", outpath], capture_output=True, text=True)
    T.check(r.returncode == 0, "CLI metric failed: " + r.stderr)
    T.check("complexity" in r.stdout, "CLI prints the complexity: " + r.stdout)
    rd = vtkXMLUnstructuredGridReader()
    rd.SetFileName(outpath)
    rd.Update()
    err = max_rel_error(rd.GetOutput().GetPointData().GetArray("Metric"), expected_metric(5000))
    T.check(err < 2e-3, "CLI metric: closed form (rel. error %g)" % err)
    r = subprocess.run([cli, "metric", path, "--field", "f", "--complexity", "0", "-o", outpath],
                       capture_output=True, text=True)
    T.check(r.returncode == 1 and "positive" in r.stderr, "CLI complexity 0: " + r.stderr)
    r = subprocess.run([cli, "metric", path, "--field", "nope", "--vertices", "100", "-o", outpath],
                       capture_output=True, text=True)
    T.check(r.returncode == 1 and "nope" in r.stderr, "CLI unknown field: " + r.stderr)
print("OK")
