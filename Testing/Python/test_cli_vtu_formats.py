"""`metricalign` reads .vtu files in every layout VTK and ParaView write: inline binary and
ASCII, appended base64, and appended raw binary — the default of vtkXMLWriter and of
ParaView's Save Data, which Debian 12's expat breaks for VTK 9.2's reader unless the tool turns
expat's reparse deferral off — uncompressed and zlib-compressed. Each file gives the same
quality figures (and `adapt` runs on the raw one). A .pvtu (pieces) and a .vtm (zones and a
boundary patch) are read as one domain."""
import json
import os
import subprocess
import tempfile

from vtkmodules.vtkIOXML import vtkXMLUnstructuredGridWriter

import mesher_checks as C
import metricalign_testing as T

CLI = os.environ.get("METRICALIGN_CLI")
T.check(CLI and os.path.exists(CLI), "METRICALIGN_CLI is not set to the built CLI")
failures = []
grid = C.set_metric(C.read_box("box_4.vtu"), C.uniform_metric(0.3))
work = tempfile.mkdtemp(prefix="metricalign_vtu_")


def write(name, mode, encode=True, compress=False):
    path = os.path.join(work, name)
    writer = vtkXMLUnstructuredGridWriter()
    writer.SetInputData(grid)
    writer.SetFileName(path)
    getattr(writer, "SetDataModeTo" + mode)()
    writer.SetEncodeAppendedData(1 if encode else 0)
    if compress:
        writer.SetCompressorTypeToZLib()
    else:
        writer.SetCompressorTypeToNone()
    T.check(writer.Write() == 1, "could not write " + path)
    return path


def quality(path):
    out = path + ".json"
    result = subprocess.run([CLI, "quality", path, "--metric", "Metric", "--json", out],
                            capture_output=True, text=True)
    if result.returncode != 0:
        failures.append("%s: quality failed: %s" % (os.path.basename(path), result.stderr.strip()))
        return None
    return json.load(open(out))


layouts = [("inline_binary.vtu", "Binary", True, False), ("ascii.vtu", "Ascii", True, False),
           ("appended_base64.vtu", "Appended", True, False), ("appended_raw.vtu", "Appended", False, False),
           ("appended_raw_zlib.vtu", "Appended", False, True)]
reference = None
for name, mode, encode, compress in layouts:
    figures = quality(write(name, mode, encode, compress))
    if figures is None:
        continue
    if figures["tets"] != grid.GetNumberOfCells():
        failures.append("%s: %d tets read, expected %d" % (name, figures["tets"], grid.GetNumberOfCells()))
    if reference is None:
        reference = figures
    elif abs(figures["quality_mean"] - reference["quality_mean"]) > 1e-12:
        failures.append("%s: quality_mean %r differs from %r" % (name, figures["quality_mean"],
                                                                 reference["quality_mean"]))
    print("%-24s %d tets, quality_mean %.6f" % (name, figures["tets"], figures["quality_mean"]))

raw = os.path.join(work, "appended_raw.vtu")
result = subprocess.run([CLI, "adapt", raw, "--metric", "Metric", "-o", os.path.join(work, "adapted.vtu")],
                        capture_output=True, text=True)
if result.returncode != 0:
    failures.append("adapt on a raw appended .vtu failed: %s" % result.stderr.strip())

# The same box as two pieces (.pvtu) and as two zones plus a patch (.vtm).
from vtkmodules.vtkCommonDataModel import vtkMultiBlockDataSet
from vtkmodules.vtkIOXML import vtkXMLMultiBlockDataWriter, vtkXMLUnstructuredGridReader

_, halves = C.write_pieces(grid, work, "box.pvtu")
patch = C.wall_patch(grid)
zones = vtkMultiBlockDataSet()
for k, block in enumerate([halves[0], halves[1], patch]):
    zones.SetBlock(k, block)
vtm_writer = vtkXMLMultiBlockDataWriter()
vtm_writer.SetInputData(zones)
vtm_writer.SetFileName(os.path.join(work, "zones.vtm"))
vtm_writer.Write()
for name in ["box.pvtu", "zones.vtm"]:
    figures = quality(os.path.join(work, name))
    if figures is None:
        continue
    if figures["tets"] != grid.GetNumberOfCells():
        failures.append("%s: %d tets read, expected %d" % (name, figures["tets"], grid.GetNumberOfCells()))
    print("%-24s %d tets, quality_mean %.6f" % (name, figures["tets"], figures["quality_mean"]))
    out = os.path.join(work, name + ".adapted.vtu")
    result = subprocess.run([CLI, "adapt", os.path.join(work, name), "--metric", "Metric", "-o", out,
                             "--placement", "standard"], capture_output=True, text=True)
    if result.returncode != 0:
        failures.append("adapt on %s failed: %s" % (name, result.stderr.strip()))
        continue
    reader = vtkXMLUnstructuredGridReader()
    reader.SetFileName(out)
    reader.Update()
    failures += C.validate(reader.GetOutput(), C.Reference(grid, 1.0), "adapt " + name,
                           check_summary=False, check_metric=False)

C.report(failures, T.fail)
