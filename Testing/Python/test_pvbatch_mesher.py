"""pvbatch under MPI (2 ranks) with the domain split between the ranks, as a parallel solver's
.pvtu is read: the mesher meshes the whole domain once (one conforming mesh whose boundary is
the domain's), not each rank its own piece (the pieces' shared face would stay as boundary),
and Metric Transfer Fields interpolates from the whole source, not from the rank's piece."""
import os
import sys
import tempfile

from paraview import servermanager, simple
from vtkmodules.vtkCommonCore import vtkDoubleArray
from vtkmodules.vtkCommonDataModel import vtkMultiBlockDataSet
from vtkmodules.vtkIOXML import vtkXMLMultiBlockDataWriter, vtkXMLUnstructuredGridReader

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import mesher_checks as C  # noqa: E402

plugin = os.environ["METRICALIGN_PLUGIN"]
simple.LoadPlugin(plugin, ns=vars(simple))
# pvbatch runs this script on rank 0 only; the pipeline's filters run on every rank.
ranks = servermanager.vtkProcessModule.GetProcessModule().GetNumberOfLocalPartitions()
if ranks != 2:
    print("FAILED: run with 2 MPI ranks (got %d)" % ranks)
    sys.exit(1)

# The box with an analytic metric is written as two pieces (cells with centre x < 0.5 and the
# others) with the .pvtu listing them; the reader then gives each rank one piece.
work = os.path.join(tempfile.gettempdir(), "metricalign_pvbatch_mesher")
box = simple.XMLUnstructuredGridReader(
    FileName=os.path.join(os.environ["METRICALIGN_SOURCE_DIR"], "Data", "box_4.vtu"))
source = simple.AnalyticMetric(Input=box, MetricKind="Cube Linear", H0=0.05)
grid = servermanager.Fetch(source)
linear = vtkDoubleArray()
linear.SetName("Linear")
for i in range(grid.GetNumberOfPoints()):
    x, y, z = grid.GetPoint(i)
    linear.InsertNextValue(x + 2 * y + 3 * z)
grid.GetPointData().AddArray(linear)
os.makedirs(work, exist_ok=True)
pvtu, _ = C.write_pieces(grid, work, "box.pvtu", point_arrays=("Metric", "Linear"))

reader = simple.XMLPartitionedUnstructuredGridReader(FileName=[pvtu])
mesher = simple.MetricAlignedMesher(Input=reader, Placement="Standard", MaximumIterations=5,
                                    TransferFields=0)
mesh = servermanager.Fetch(mesher)
transfer = simple.MetricTransferFields(Input=mesher, Source=reader)
moved = servermanager.Fetch(transfer)
# With a layer of ghost cells the pieces overlap: the copies must not be meshed twice.
ghosted = simple.GhostCellsGenerator(Input=reader, BuildIfRequired=0)
ghosted.UpdatePipeline()
ghost_mesh = servermanager.Fetch(simple.MetricAlignedMesher(
    Input=ghosted, Metric=["POINTS", "Metric"], Placement="Standard", MaximumIterations=5,
    TransferFields=0))

# A multiblock split over the ranks: one rank reads a zone and the wall patch x = 0, the other
# the other zone. The wall must stay boundary region 0 although one rank has no patch (the
# gather keeps the arrays that only some pieces have).
wall = C.wall_patch(grid)
zones = vtkMultiBlockDataSet()
for k, name in enumerate(["piece0.vtu", None, "piece1.vtu"]):
    if name:
        zone_reader = vtkXMLUnstructuredGridReader()
        zone_reader.SetFileName(os.path.join(work, name))
        zone_reader.Update()
        zones.SetBlock(k, zone_reader.GetOutput())
    else:
        zones.SetBlock(k, wall)
vtm = os.path.join(work, "zones.vtm")
vtm_writer = vtkXMLMultiBlockDataWriter()
vtm_writer.SetFileName(vtm)
vtm_writer.SetInputData(zones)
vtm_writer.Write()
zoned = simple.MetricAlignedMesher(Input=simple.XMLMultiBlockDataReader(FileName=[vtm]),
                                   Metric=["POINTS", "Metric"], Placement="Standard",
                                   MaximumIterations=5, TransferFields=0)
zoned.UpdatePipeline()
zoned_boundary = servermanager.Fetch(zoned, idx=1)
# Metric Transfer Fields onto that multiblock (run once per block, two blocks on one rank and
# one on the other): it must finish, not wait in a gather the ranks reach unevenly.
per_block = simple.MetricTransferFields(Input=simple.XMLMultiBlockDataReader(FileName=[vtm]),
                                        Source=reader)
per_block.UpdatePipeline()

failures = C.validate(mesh, C.Reference(grid, 1.0), "two pieces on two ranks", check_summary=False)
tags = zoned_boundary.GetCellData().GetArray("BoundaryRegion")
if tags is None or zoned_boundary.GetNumberOfCells() == 0:
    failures.append("zones split over the ranks: no boundary or no BoundaryRegion")
else:
    on_wall = set()
    for c in range(zoned_boundary.GetNumberOfCells()):
        cell = zoned_boundary.GetCell(c)
        if max(abs(cell.GetPoints().GetPoint(i)[0]) for i in range(cell.GetNumberOfPoints())) < 1e-12:
            on_wall.add(int(tags.GetValue(c)))
    if on_wall != {0}:
        failures.append("zones split over the ranks: the wall patch carries %s, expected {0}" % on_wall)
failures += C.validate(ghost_mesh, C.Reference(grid, 1.0), "pieces with ghost cells",
                       check_summary=False)
if mesh.GetNumberOfCells() == 0:
    failures.append("the mesher produced nothing")
values = moved.GetPointData().GetArray("Linear")
if values is None or moved.GetNumberOfPoints() != mesh.GetNumberOfPoints():
    failures.append("Metric Transfer Fields gave no Linear array on the mesh's points")
else:
    worst = 0.0
    for i in range(moved.GetNumberOfPoints()):
        x, y, z = moved.GetPoint(i)
        worst = max(worst, abs(values.GetValue(i) - (x + 2 * y + 3 * z)))
    if worst > 1e-9:
        failures.append("transferred Linear is off by up to %.3g (a linear field is exact)" % worst)
def fail(message):
    print("FAILED:" + message)
    sys.exit(1)


C.report(failures, fail)
print("tets %d" % mesh.GetNumberOfCells())
print("test_pvbatch_mesher: OK")
