# Runs inside the real ParaView GUI (paraview --script): the plugin was auto-loaded from
# PV_PLUGIN_PATH; build a pipeline with the plugin's filters, render it, report, exit.
import os
import traceback

report_path = os.environ["METRICALIGN_GUI_REPORT"]
lines = []
try:
    from paraview import servermanager
    from paraview.simple import (GetActiveViewOrCreate, OpenDataFile, Render, SaveScreenshot,
                                 Show, ColorBy)
    import paraview.simple as simple

    pxm = servermanager.ProxyManager()
    for name in ["AnalyticMetric", "MetricMeshQuality", "MetricAlignedMesher"] + os.environ.get(
            "METRICALIGN_GUI_EXTRA_FILTERS", "").split():
        proxy = pxm.GetPrototypeProxy("filters", name)
        lines.append("filter %s %s" % (name, "registered" if proxy else "missing"))
    mesh = OpenDataFile(os.environ["METRICALIGN_GUI_MESH"])
    mesh.UpdatePipeline()
    lines.append("input_cells %d" % mesh.GetDataInformation().GetNumberOfCells())
    metric = simple.AnalyticMetric(Input=mesh, MetricKind="Polar 1", H0=0.01)
    metric.UpdatePipeline()
    lines.append("metric_arrays %s" % " ".join(metric.PointData.keys()))
    quality = simple.MetricMeshQuality(Input=metric)
    quality.UpdatePipeline()
    info = quality.GetDataInformation()
    lines.append("cells %d" % info.GetNumberOfCells())
    array = quality.CellData["MetricQuality"]
    lines.append("quality_range %g %g" % array.GetRange())
    mesher = simple.MetricAlignedMesher(Input=metric, Placement="Standard", MaximumIterations=2)
    mesher.UpdatePipeline()
    lines.append("mesher_cells %d" % mesher.GetDataInformation().GetNumberOfCells())
    view = GetActiveViewOrCreate("RenderView")
    display = Show(quality, view)
    ColorBy(display, ("CELLS", "AlignmentAngleMean"))
    Render(view)
    SaveScreenshot(os.environ["METRICALIGN_GUI_SCREENSHOT"], view, ImageResolution=[400, 300])
    lines.append("done")
except Exception:
    lines.append("exception " + traceback.format_exc().replace("\n", " | "))
with open(report_path, "w") as f:
    f.write("\n".join(lines) + "\n")
# The GUI has no scripted quit: leave at once, the report is written.
os._exit(0)
