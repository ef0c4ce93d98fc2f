"""ParaView macro: one adaptation cycle on the active source in one step.

Install it once with Macros > Import new macro... (this file); then select a grid carrying the
solution as a point array and click "adapt_cycle_macro" in the Macros toolbar. It applies
Metric From Field (on the first point array, or the array named in FIELD below) and Metric
Aligned Mesher; the mesher's output carries the input's point and cell arrays over (field
transfer). Edit the constants to change the target.
"""
from paraview import simple

FIELD = None          # point array name; None: the first point array of the active source
TARGET_VERTICES = 10000
GRADATION = 1.5

source = simple.GetActiveSource()
if source is None:
    raise RuntimeError("select the grid carrying the solution first")
name = FIELD
if name is None:
    arrays = source.PointData.keys()
    if not arrays:
        raise RuntimeError("the active source has no point arrays (apply Cell Data to Point Data?)")
    name = arrays[0]
metric = simple.MetricFromField(Input=source, Field=["POINTS", name], TargetMode="Vertices",
                                TargetVertices=TARGET_VERTICES, Gradation=GRADATION)
mesh = simple.MetricAlignedMesher(Input=metric, Metric=["POINTS", "Metric"])
simple.Show(mesh)
simple.Hide(source)
simple.Render()
