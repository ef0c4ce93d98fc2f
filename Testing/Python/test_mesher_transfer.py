"""Metric Aligned Mesher with Transfer Fields (default on): a linear point field and an integer
point field of the input are carried to the output (linear fields exactly), a cell field takes
the value of the input cell containing each output cell; types and names are kept."""
from paraview import simple
from vtkmodules.vtkCommonCore import vtkDoubleArray, vtkIntArray
from vtkmodules.vtkFiltersCore import vtkCellCenters

import metricalign_testing as T

T.load_plugin()
grid = T.structured_metric_grid(3, 1.0, (0.12, 0.12, 0.12), T.rotation((0, 0, 1), 0.0))
linear = vtkDoubleArray()
linear.SetName("Linear")
labels = vtkIntArray()
labels.SetName("Label")
for i in range(grid.GetNumberOfPoints()):
    x, y, z = grid.GetPoint(i)
    linear.InsertNextValue(1.5 + 2.0 * x - 3.0 * y + 0.5 * z)
    labels.InsertNextValue(7)
grid.GetPointData().AddArray(linear)
grid.GetPointData().AddArray(labels)
side = vtkIntArray()
side.SetName("Side")
centres = vtkCellCenters()
centres.SetInputData(grid)
centres.Update()
for c in range(grid.GetNumberOfCells()):
    side.InsertNextValue(1 if centres.GetOutput().GetPoint(c)[0] < 0.18 else 2)
grid.GetCellData().AddArray(side)

mesher = simple.MetricAlignedMesher(Input=T.producer(grid), Placement="Standard",
                                    MaximumIterations=3)
mesher.UpdatePipeline()
out = simple.servermanager.Fetch(mesher)
T.check(out.GetNumberOfCells() > 0, "the mesher produced nothing")
moved = out.GetPointData().GetArray("Linear")
T.check(moved is not None and moved.GetDataType() == linear.GetDataType(), "Linear not transferred as double")
worst = 0.0
for i in range(out.GetNumberOfPoints()):
    x, y, z = out.GetPoint(i)
    worst = max(worst, abs(moved.GetValue(i) - (1.5 + 2.0 * x - 3.0 * y + 0.5 * z)))
T.check(worst < 1e-9, "a linear field must transfer exactly, worst error %g" % worst)
lab = out.GetPointData().GetArray("Label")
T.check(lab is not None and lab.GetDataType() == labels.GetDataType(), "Label not transferred as int")
T.check(all(lab.GetValue(i) == 7 for i in range(lab.GetNumberOfTuples())), "integer labels must not be averaged")
cells = out.GetCellData().GetArray("Side")
T.check(cells is not None and cells.GetNumberOfTuples() == out.GetNumberOfCells(), "cell array Side missing")
T.check(set(cells.GetValue(i) for i in range(cells.GetNumberOfTuples())) <= {1, 2}, "cell values invented")
metric = out.GetPointData().GetArray("Metric")
T.check(metric is not None and metric.GetNumberOfComponents() == 6, "the output keeps its own Metric")

off = simple.MetricAlignedMesher(Input=T.producer(grid), Placement="Standard", MaximumIterations=3,
                                 TransferFields=0)
off.UpdatePipeline()
T.check(simple.servermanager.Fetch(off).GetPointData().GetArray("Linear") is None,
        "Transfer Fields off must not transfer")
print("test_mesher_transfer: OK")
