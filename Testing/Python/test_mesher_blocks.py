"""Metric Aligned Mesher on a composite input (multi-zone solver output): the blocks with 3D
cells are meshed as one domain, one conforming grid, each block a region whose interfaces are
kept; blocks of faces (a reader's boundary patches) become boundary regions of the output;
blocks of lines or points are left out with a warning; blocks that all carry the region array
keep its values. Without this, ParaView ran the mesher per block and returned blocks
meshed apart, not conforming where they touch. Metric Transfer Fields takes a multiblock Source
as one field, and a multiblock target block by block."""
import numpy as np
from paraview import simple
from vtkmodules.vtkCommonCore import vtkDoubleArray, vtkIdList, vtkIntArray
from vtkmodules.vtkCommonDataModel import vtkCellArray, vtkImageData, vtkMultiBlockDataSet, vtkPolyData
from vtkmodules.vtkFiltersCore import vtkExtractCells

import mesher_checks as C
import metricalign_testing as T

T.load_plugin()
SIDE = 0.4
grid = T.structured_metric_grid(4, 1.0, (0.1, 0.1, 0.1), T.rotation((0, 0, 1), 0.0))
linear = vtkDoubleArray()
linear.SetName("Linear")
for i in range(grid.GetNumberOfPoints()):
    px, py, pz = grid.GetPoint(i)
    linear.InsertNextValue(1.0 + px - 2.0 * py + 3.0 * pz)
grid.GetPointData().AddArray(linear)


def half(left, region=None):
    ids = vtkIdList()
    for c in range(grid.GetNumberOfCells()):
        b = grid.GetCell(c).GetBounds()
        if ((b[0] + b[1]) / 2 < SIDE / 2) == left:
            ids.InsertNextId(c)
    extract = vtkExtractCells()
    extract.SetInputData(grid)
    extract.SetCellList(ids)
    extract.Update()
    piece = extract.GetOutput()
    if region is not None:
        tags = vtkIntArray()
        tags.SetName("RegionId")
        tags.SetNumberOfTuples(piece.GetNumberOfCells())
        tags.Fill(region)
        piece.GetCellData().AddArray(tags)
    return piece


def blocks(*datasets):
    mb = vtkMultiBlockDataSet()
    for k, d in enumerate(datasets):
        mb.SetBlock(k, d)
    return T.producer(mb)


def centroids_x(mesh):
    P = C.points_of(mesh)
    tets, _ = C.tets_of(mesh)
    return P[tets].mean(axis=1)[:, 0]


reference = C.Reference(grid, SIDE ** 3)
options = dict(Metric=["POINTS", "Metric"], Placement="Standard", MaximumIterations=5)

# Two zones, a patch block (the wall x = 0, as a reader's boundary patches come) and a block
# of one line.
wall = C.wall_patch(half(True))
line = vtkPolyData()
line.SetPoints(wall.GetPoints())
line_cells = vtkCellArray()
line_cells.InsertNextCell(2, [0, 1])
line.SetLines(line_cells)
run = C.run_mesher(blocks(half(True), half(False), wall, line), **options)
T.check(not run.errors, "errors: %s" % run.errors)
C.report(C.validate(run.mesh, reference, "two zones", check_summary=False), T.fail)
region = run.mesh.GetCellData().GetArray("RegionId")
T.check(region, "no RegionId on the output of two zones")
values = np.array([region.GetValue(i) for i in range(region.GetNumberOfTuples())])
T.check(set(values.tolist()) == {0, 1}, "regions %s, expected the zones 0 and 1" % set(values.tolist()))
x = centroids_x(run.mesh)
T.check(np.all(x[values == 0] < SIDE / 2) and np.all(x[values == 1] > SIDE / 2),
        "the zones' interface x = %.2f was not kept" % (SIDE / 2))
T.check(any("left out" in w for w in run.warnings),
        "no warning about the block of lines: %s" % run.warnings)
# The patch is boundary region 0 of the output; the rest of the boundary is not.
tags = run.boundary.GetCellData().GetArray("BoundaryRegion")
T.check(tags is not None, "no BoundaryRegion on the output boundary")
T.check(run.mesh.GetCellData().GetArray("BoundaryRegion") is None,
        "the patches' BoundaryRegion was carried to the tets (-1 everywhere)")
T.check(any("give the boundary regions" in w for w in run.warnings),
        "the skipped patch cells are not said to give the boundary regions: %s" % run.warnings)
on_wall, elsewhere = set(), set()
for c in range(run.boundary.GetNumberOfCells()):
    cell = run.boundary.GetCell(c)
    xs = [cell.GetPoints().GetPoint(i)[0] for i in range(cell.GetNumberOfPoints())]
    (on_wall if max(abs(x) for x in xs) < 1e-12 else elsewhere).add(int(tags.GetValue(c)))
T.check(on_wall == {0}, "the wall patch's faces carry %s, expected {0}" % on_wall)
T.check(0 not in elsewhere, "faces off the wall carry the wall's region 0")

# Zones that carry their own region ids keep them (here one region: the interface may go).
run = C.run_mesher(blocks(half(True, 7), half(False, 7)), **options)
T.check(not run.errors, "errors: %s" % run.errors)
C.report(C.validate(run.mesh, reference, "tagged zones", check_summary=False), T.fail)
region = run.mesh.GetCellData().GetArray("RegionId")
T.check(region is not None and region.GetRange() == (7.0, 7.0),
        "tagged zones: RegionId %s, expected 7 everywhere" % str(region.GetRange() if region else None))
# Any dataset type with 3D cells is a zone (an image block here); a multiblock of faces only has
# nothing to mesh and says so; an empty one gives an empty output quietly.
image = vtkImageData()
image.SetDimensions(5, 5, 5)
image.SetSpacing(SIDE / 4, SIDE / 4, SIDE / 4)
image_metric = vtkDoubleArray()
image_metric.SetName("Metric")
image_metric.SetNumberOfComponents(6)
for _ in range(image.GetNumberOfPoints()):
    image_metric.InsertNextTuple([100.0, 100.0, 100.0, 0.0, 0.0, 0.0])
image.GetPointData().AddArray(image_metric)
imaged = C.run_mesher(blocks(image), **options)
T.check(not imaged.errors and imaged.mesh.GetNumberOfCells() > 0,
        "an image block was not meshed: %s" % imaged.errors)
C.report(C.validate(imaged.mesh, reference, "image block", check_summary=False), T.fail)
faces_only = C.run_mesher(blocks(wall), **options)
T.check(any("no block with 3D cells" in e for e in faces_only.errors),
        "faces only: expected an error, got %s" % faces_only.errors)
empty = C.run_mesher(blocks(vtkPolyData()), **options)
T.check(not empty.errors and empty.mesh.GetNumberOfCells() == 0, "empty multiblock: %s" % empty.errors)

# A multiblock Source for Metric Transfer Fields: both zones are the field (a linear one is
# exact everywhere, on either side of the interface).
transfer = simple.MetricTransferFields(Input=T.producer(run.mesh),
                                       Source=blocks(half(True), half(False)))
transfer.UpdatePipeline()
moved = simple.servermanager.Fetch(transfer)
values = moved.GetPointData().GetArray("Linear")
T.check(values is not None, "no Linear array transferred from the multiblock Source")
worst = max(abs(values.GetValue(i) - (1.0 + p[0] - 2.0 * p[1] + 3.0 * p[2]))
            for i, p in enumerate(moved.GetPoint(k) for k in range(moved.GetNumberOfPoints())))
T.check(worst < 1e-9, "Linear transferred from the two zones is off by up to %.3g" % worst)
# A multiblock target: each unstructured block gets the arrays, the structure is kept.
stripped = [half(True), half(False)]
for b in stripped:
    b.GetPointData().RemoveArray("Linear")
onto_blocks = simple.MetricTransferFields(Input=blocks(*stripped), Source=T.producer(grid))
onto_blocks.UpdatePipeline()
result = simple.servermanager.Fetch(onto_blocks)
T.check(result.IsA("vtkMultiBlockDataSet") and result.GetNumberOfBlocks() == 2,
        "multiblock target: got %s" % result.GetClassName())
for k in range(2):
    block = result.GetBlock(k)
    values = block.GetPointData().GetArray("Linear") if block else None
    T.check(values is not None, "multiblock target: block %d has no Linear" % k)
    worst = max(abs(values.GetValue(i) - (1.0 + p[0] - 2.0 * p[1] + 3.0 * p[2]))
                for i, p in enumerate(block.GetPoint(j) for j in range(block.GetNumberOfPoints())))
    T.check(worst < 1e-9, "multiblock target: block %d off by %.3g" % (k, worst))
print("test_mesher_blocks: OK")
