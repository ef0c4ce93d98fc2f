"""Renders a tetrahedral mesh cut open, its cells coloured by alignment with the metric, with
the metric's unit balls drawn as ellipsoids (Tensor Glyph of SizeTensor).

    xvfb-run -a -s "-screen 0 1280x1024x24 -noreset" pvpython render_alignment.py MESH.vtu OUT.png \
        [--plugin PATH] [--metric ARRAY] [--glyphs N] [--size W H]

MESH must carry a metric point array (default: the active tensors, else "Metric").
"""
import argparse
import os
import sys

from paraview import simple


def find_plugin(explicit):
    if explicit:
        return explicit
    here = os.path.dirname(os.path.abspath(__file__))
    candidate = os.path.join(here, "..", "..", "build", "lib", "paraview-5.11", "plugins",
                             "MetricAlign", "MetricAlign.so")
    return os.environ.get("METRICALIGN_PLUGIN", candidate)


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("mesh")
    parser.add_argument("png")
    parser.add_argument("--plugin")
    parser.add_argument("--metric", default="Metric")
    parser.add_argument("--glyphs", type=int, default=150, help="number of ellipsoids")
    parser.add_argument("--glyph-scale", type=float, default=1.0,
                        help="ellipsoid scale: 2 draws the metric's unit ball, 1 half of it")
    parser.add_argument("--size", type=int, nargs=2, default=[1200, 900])
    parser.add_argument("--clip-origin", type=float, nargs=3, default=None,
                        help="corner of the octant cut away (default: the mesh centre)")
    args = parser.parse_args(argv)

    plugin = find_plugin(args.plugin)
    if not os.path.exists(plugin):
        sys.exit("render_alignment: plugin not found at %s (pass --plugin)" % plugin)
    simple.LoadPlugin(plugin, ns=vars(simple))

    mesh = simple.OpenDataFile(args.mesh)
    if mesh is None:
        sys.exit("render_alignment: cannot read %s" % args.mesh)
    mesh.UpdatePipeline()
    quality = simple.MetricMeshQuality(Input=mesh)
    quality.Metric = ["POINTS", args.metric]
    quality.UpdatePipeline()
    bounds = quality.GetDataInformation().GetBounds()
    centre = args.clip_origin or [0.5 * (bounds[0] + bounds[1]), 0.5 * (bounds[2] + bounds[3]),
                                  0.5 * (bounds[4] + bounds[5])]
    diagonal = ((bounds[1] - bounds[0]) ** 2 + (bounds[3] - bounds[2]) ** 2 +
                (bounds[5] - bounds[4]) ** 2) ** 0.5

    # Cut away the octant above the centre, keeping whole cells (the mesh itself is shown).
    cut = simple.Clip(Input=quality)
    cut.ClipType = "Box"
    cut.ClipType.Position = centre
    cut.ClipType.Length = [bounds[1] - centre[0] + 1e-9, bounds[3] - centre[1] + 1e-9,
                           bounds[5] - centre[2] + 1e-9]
    cut.Crinkleclip = 1
    cut.Invert = 0

    view = simple.CreateView("RenderView")
    view.ViewSize = args.size
    view.OrientationAxesVisibility = 1
    view.Background = [1.0, 1.0, 1.0]
    try:
        view.UseColorPaletteForBackground = 0
    except AttributeError:
        pass

    display = simple.Show(cut, view)
    display.Representation = "Surface With Edges"
    display.EdgeColor = [0.15, 0.15, 0.2]
    simple.ColorBy(display, ("CELLS", "AlignmentAngleMean"))
    lut = simple.GetColorTransferFunction("AlignmentAngleMean")
    lut.ApplyPreset("Viridis (matplotlib)", True)
    lut.RescaleTransferFunction(0.0, 35.0)
    display.SetScalarBarVisibility(view, True)
    bar = simple.GetScalarBar(lut, view)
    bar.Title = "mean alignment angle (deg)"
    bar.ComponentTitle = ""
    bar.TitleColor = [0, 0, 0]
    bar.LabelColor = [0, 0, 0]

    # Metric unit balls on a subsample of the visible (cut) surface's points: Tensor Glyph of
    # M^(-1/2). Evenly strided random ids spread them over the surface.
    surface = simple.ExtractSurface(Input=cut)
    points = simple.MaskPoints(Input=surface)
    points.OnRatio = 1
    points.MaximumNumberofPoints = args.glyphs
    points.RandomSampling = 1
    points.RandomSamplingMode = "Randomized Id Strides"
    points.GenerateVertices = 0
    glyphs = simple.TensorGlyph(Input=points, GlyphType="Sphere")
    glyphs.Tensors = ["POINTS", "SizeTensor"]
    glyphs.ScaleFactor = args.glyph_scale  # sphere radius 0.5 x sizes h: 2 = unit ball
    glyphs.ExtractEigenvalues = 1
    glyphs.ColorGlyphs = 0
    glyph_display = simple.Show(glyphs, view)
    glyph_display.DiffuseColor = [0.85, 0.3, 0.2]
    glyph_display.AmbientColor = [0.85, 0.3, 0.2]
    glyph_display.ColorArrayName = ["POINTS", ""]

    view.CameraPosition = [centre[0] + 1.6 * diagonal, centre[1] + 1.2 * diagonal,
                           centre[2] + 1.1 * diagonal]
    view.CameraFocalPoint = centre
    view.CameraViewUp = [0, 0, 1]
    view.ResetCamera()
    simple.Render(view)
    simple.SaveScreenshot(args.png, view, ImageResolution=args.size, TransparentBackground=0)
    print("render_alignment: wrote %s" % args.png)


if __name__ == "__main__":
    main()
