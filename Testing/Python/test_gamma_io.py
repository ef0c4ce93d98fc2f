"""Gamma mesh files in ParaView and the CLI: a version-3 .meshb and its .solb written here byte
by byte (not by our writer) open through the reader factory with known counts, refs, flags and
the metric converted to XX,YY,ZZ,XY,YZ,XZ; Save Data through the writer factory round-trips
(binary and ASCII); 'metricalign convert' round-trips .vtu -> .meshb + .solb -> .vtu; corrupt
files fail cleanly."""
import os
import struct
import subprocess

from paraview import simple
from vtkmodules.vtkCommonDataModel import VTK_LINE, VTK_TETRA, VTK_TRIANGLE
from vtkmodules.vtkIOXML import vtkXMLUnstructuredGridReader

import metricalign_testing as T

T.load_plugin()
CLI = os.environ.get("METRICALIGN_CLI")
T.check(CLI and os.path.exists(CLI), "METRICALIGN_CLI is not set to the built CLI")

VERTICES = [(0, 0, 0), (1, 0, 0), (0, 1, 0), (0, 0, 1), (0.5, 0.5, 0.5)]
VERTEX_REFS = [1, 2, 3, 4, 5]
TETS = [(1, 2, 3, 4, 7), (2, 3, 4, 5, 8)]              # 1-based ids, then ref
TRIANGLES = [(1, 3, 2, 10), (1, 2, 4, 11), (1, 4, 3, 12)]
EDGES = [(1, 2, 20), (1, 3, 21)]
CORNERS = [1]
RIDGES = [2]
# Tensor per vertex in the file's order m11, m12, m22, m13, m23, m33.
TENSORS = [(i + 11.0, i + 0.12, i + 22.0, i + 0.13, i + 0.23, i + 33.0) for i in range(5)]


class Meshb:
    """A little-endian version-3 file: 32-bit ints, 64-bit reals and keyword positions."""

    def __init__(self):
        self.data = bytearray(struct.pack("<ii", 1, 3))
        self.pending = None

    def keyword(self, code):
        if self.pending is not None:
            struct.pack_into("<q", self.data, self.pending, len(self.data))
        self.data += struct.pack("<i", code)
        self.pending = len(self.data)
        self.data += struct.pack("<q", 0)

    def ints(self, *values):
        self.data += struct.pack("<%di" % len(values), *values)

    def reals(self, *values):
        self.data += struct.pack("<%dd" % len(values), *values)

    def save(self, path):
        self.keyword(54)  # End
        with open(path, "wb") as f:
            f.write(bytes(self.data))


def write_known_meshb(path):
    m = Meshb()
    m.keyword(3)
    m.ints(3)
    m.keyword(4)
    m.ints(len(VERTICES))
    for p, ref in zip(VERTICES, VERTEX_REFS):
        m.reals(*p)
        m.ints(ref)
    m.keyword(2)  # a reserved code: skipped through its next-keyword position
    m.ints(99, 98)
    for code, rows in ((8, TETS), (6, TRIANGLES), (5, EDGES)):
        m.keyword(code)
        m.ints(len(rows))
        for row in rows:
            m.ints(*row)
    m.keyword(13)
    m.ints(len(CORNERS), *CORNERS)
    m.keyword(14)
    m.ints(len(RIDGES), *RIDGES)
    m.save(path)
    s = Meshb()
    s.keyword(3)
    s.ints(3)
    s.keyword(62)
    s.ints(len(TENSORS), 1, 3)
    for t in TENSORS:
        s.reals(*t)
    s.save(os.path.splitext(path)[0] + ".solb")


def array(data, association, name):
    arrays = data.GetPointData() if association == "points" else data.GetCellData()
    a = arrays.GetArray(name)
    T.check(a is not None, "no %s array %r" % (association, name))
    return [a.GetTuple(i) for i in range(a.GetNumberOfTuples())]


def cells(data):
    out = []
    for c in range(data.GetNumberOfCells()):
        ids = data.GetCell(c).GetPointIds()
        out.append((data.GetCellType(c), tuple(ids.GetId(k) for k in range(ids.GetNumberOfIds()))))
    return out


def points(data):
    return [data.GetPoint(i) for i in range(data.GetNumberOfPoints())]


def check_known(data, what):
    T.check(data.GetNumberOfPoints() == 5, what + ": 5 points expected")
    T.check(points(data) == [tuple(float(x) for x in p) for p in VERTICES], what + ": points")
    expected = [(VTK_TETRA, tuple(i - 1 for i in t[:4])) for t in TETS]
    expected += [(VTK_TRIANGLE, tuple(i - 1 for i in t[:3])) for t in TRIANGLES]
    expected += [(VTK_LINE, tuple(i - 1 for i in e[:2])) for e in EDGES]
    T.check(cells(data) == expected, what + ": cells %r" % cells(data))
    refs = [r[0] for r in array(data, "cells", "Ref")]
    T.check(refs == [t[-1] for t in TETS + TRIANGLES + EDGES], what + ": cell refs %r" % refs)
    T.check([r[0] for r in array(data, "points", "Ref")] == VERTEX_REFS, what + ": vertex refs")
    T.check([r[0] for r in array(data, "points", "Corner")] == [1, 0, 0, 0, 0], what + ": corners")
    T.check([r[0] for r in array(data, "cells", "Ridge")] == [0, 0, 0, 0, 0, 0, 1],
            what + ": ridges")
    metric = array(data, "points", "Metric")
    for t, m in zip(TENSORS, metric):
        # ours: XX, YY, ZZ, XY, YZ, XZ = m11, m22, m33, m12, m23, m13
        T.check(m == (t[0], t[2], t[5], t[1], t[4], t[3]), what + ": metric order %r" % (m,))
    T.check(data.GetPointData().GetTensors() is not None and
            data.GetPointData().GetTensors().GetName() == "Metric", what + ": active tensors")


# 1. File > Open: the reader factory picks the Gamma reader by extension.
known = os.path.abspath("known.meshb")
write_known_meshb(known)
reader = simple.OpenDataFile(known)
T.check(reader is not None, "OpenDataFile found no reader for .meshb")
T.check(reader.GetXMLName() == "GammaMeshReader", "wrong reader: " + reader.GetXMLName())
reader.UpdatePipeline()
data = simple.servermanager.Fetch(reader)
check_known(data, "known.meshb")

reader.ReadSurfaceCells = 0
reader.UpdatePipeline()
T.check(simple.servermanager.Fetch(reader).GetNumberOfCells() == 2, "tets only")
reader.ReadSurfaceCells = 1
reader.ReadSolution = 0
reader.UpdatePipeline()
T.check(simple.servermanager.Fetch(reader).GetPointData().GetArray("Metric") is None,
        "ReadSolution off still read the metric")
reader.ReadSolution = 1
reader.UpdatePipeline()

# 2. Save Data: the writer factory picks the Gamma writer; binary and ASCII round trips.
for name in ("saved.meshb", "saved.mesh"):
    path = os.path.abspath(name)
    simple.SaveData(path, proxy=reader)
    sol = os.path.splitext(path)[0] + (".solb" if name.endswith("b") else ".sol")
    T.check(os.path.exists(path) and os.path.exists(sol), name + ": mesh or solution missing")
    back = simple.OpenDataFile(path)
    T.check(back.GetXMLName() == "GammaMeshReader", name + ": reopened with another reader")
    back.UpdatePipeline()
    check_known(simple.servermanager.Fetch(back), name)
    simple.Delete(back)
with open("saved.mesh") as f:
    text = f.read()
T.check(text.startswith("MeshVersionFormatted 2"), "ASCII header: " + text[:40])
with open("saved.sol") as f:
    sol_text = f.read()
T.check("11 0.12 22 0.13 0.23 33" in sol_text, "ASCII solution not in the file's tensor order")

# 3. Corrupt files: an error, no crash, no output.
with open(known, "rb") as f:
    good = f.read()
for label, payload in (("truncated", good[:len(good) // 2]),
                       ("bad count", good[:36] + struct.pack("<i", 0x7fffffff) + good[40:]),
                       ("bad text", b"MeshVersionFormatted 2\nDimension 3\nTetrahedrra 0\n")):
    path = os.path.abspath("corrupt_%s.meshb" % label.replace(" ", "_"))
    with open(path, "wb") as f:
        f.write(payload)
    bad = simple.GammaMeshReader(FileName=path)
    bad.UpdatePipeline()
    T.check(simple.servermanager.Fetch(bad).GetNumberOfPoints() == 0, label + ": output not empty")
    simple.Delete(bad)
    result = subprocess.run([CLI, "convert", path, "out.vtu"], capture_output=True, text=True)
    T.check(result.returncode == 1, label + ": CLI exit %d" % result.returncode)
    T.check("convert" in result.stderr and result.stderr.count("\n") == 1,
            label + ": CLI message %r" % result.stderr)


# 4. CLI: .vtu -> .meshb + .solb -> .vtu keeps points, tets and the metric bit for bit.
def run(*args):
    result = subprocess.run([CLI] + list(args), capture_output=True, text=True)
    T.check(result.returncode == 0, "metricalign %s: %s" % (" ".join(args), result.stderr))


def read_vtu(path):
    r = vtkXMLUnstructuredGridReader()
    r.SetFileName(path)
    r.Update()
    return r.GetOutput()


run("box", "3", "-o", "box.vtu")
run("analytic", "box.vtu", "--kind", "polar-1", "-o", "box_metric.vtu")
run("convert", "box_metric.vtu", "cli.meshb")
T.check(os.path.exists("cli.solb"), "convert wrote no .solb")
run("convert", "cli.meshb", "cli_back.vtu")
a, b = read_vtu("box_metric.vtu"), read_vtu("cli_back.vtu")
T.check(points(a) == points(b), "CLI round trip: points differ")
T.check(cells(a) == cells(b), "CLI round trip: cells differ")
T.check(array(a, "points", "Metric") == array(b, "points", "Metric"), "CLI round trip: metric")
T.check(all(r == (0.0,) for r in array(b, "cells", "Ref")), "CLI round trip: refs not 0")
run("convert", "cli.meshb", "cli_ascii.mesh", "--version", "1")
with open("cli_ascii.mesh") as f:
    T.check(f.read().startswith("MeshVersionFormatted 1"), "--version 1 not honoured")


# 5. Regions through Gamma files: a two-region mesh's RegionId becomes its tets' references,
# and an adaptation of the mesh converted back takes those references as its regions.
def write_vtu(grid, path):
    from vtkmodules.vtkIOXML import vtkXMLUnstructuredGridWriter
    w = vtkXMLUnstructuredGridWriter()
    w.SetFileName(path)
    w.SetInputData(grid)
    T.check(w.Write() == 1, "cannot write " + path)


def region_volumes(grid, name):
    from vtkmodules.vtkFiltersVerdict import vtkCellSizeFilter
    sizes = vtkCellSizeFilter()
    sizes.SetInputData(grid)
    sizes.Update()
    volume = sizes.GetOutput().GetCellData().GetArray("Volume")
    regions = grid.GetCellData().GetArray(name)
    T.check(regions is not None, "no %s cell array" % name)
    out = {}
    for c in range(grid.GetNumberOfCells()):
        r = int(regions.GetTuple1(c))
        out[r] = out.get(r, 0.0) + volume.GetTuple1(c)
    return out


from vtkmodules.vtkCommonCore import vtkIntArray
grid = read_vtu("box.vtu")
regions = vtkIntArray()
regions.SetName("RegionId")
for c in range(grid.GetNumberOfCells()):
    ids = grid.GetCell(c).GetPointIds()
    x = sum(grid.GetPoint(ids.GetId(k))[0] for k in range(4)) / 4.0
    regions.InsertNextValue(1 if x < 1.0 / 3.0 else 2)
grid.GetCellData().AddArray(regions)
write_vtu(grid, "regions.vtu")
run("analytic", "regions.vtu", "--kind", "uniform", "--h", "0.25", "-o", "regions_metric.vtu")
run("convert", "regions_metric.vtu", "regions.meshb")
run("convert", "regions.meshb", "regions_back.vtu")
back = read_vtu("regions_back.vtu")
T.check(array(back, "cells", "Ref") == [(float(regions.GetValue(c)),)
                                        for c in range(grid.GetNumberOfCells())],
        "RegionId did not become the tets' references")
result = subprocess.run([CLI, "adapt", "regions_back.vtu", "--metric", "Metric", "-o",
                         "regions_adapted.vtu", "--placement", "standard"],
                        capture_output=True, text=True)
T.check(result.returncode == 0, "adapt of the converted mesh: " + result.stderr)
T.check("'Ref' (Gamma mesh references) is taken as the regions" in result.stderr,
        "adapt did not say it took Ref as the regions: " + result.stderr)
volumes = region_volumes(read_vtu("regions_adapted.vtu"), "Ref")  # named as on input
T.check(sorted(volumes) == [1, 2], "regions after adaptation: %s" % volumes)
T.check(abs(volumes[1] - 1.0 / 3.0) < 1e-9 and abs(volumes[2] - 2.0 / 3.0) < 1e-9,
        "region volumes changed: %s" % volumes)

print("test_gamma_io: OK")
