"""Open a tidesurf run folder in ParaView with its standard views, one PNG each.

    pvpython examples/paraview/open_run.py out/apophis_2029_quick [PNG_DIR]
    pvpython --force-offscreen-rendering examples/paraview/open_run.py RUN_DIR PNG_DIR   # headless

Views (those the folder has data for; tidesurf_views.find_views): the slope-change map, the
expected-resurfacing map, across a sweep the probability of >= 3 % resurfacing over
orientations, the slope-variation series (slopes.pvd) and a patch's grains over time
(particles.pvd), each with its unit in the colour-bar title. Series open on their last step
and play in the GUI (the animation follows the data's time steps). In the GUI, run it from
View > Python Shell (`exec(open(...).read())`) to keep the views.
"""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import tidesurf_views  # noqa: E402
from paraview.simple import (ColorBy, CreateView, GetAnimationScene, GetColorTransferFunction,  # noqa: E402
                             GetScalarBar, Glyph, PVDReader, Render, ResetCamera, SaveScreenshot, Show,
                             XMLPolyDataReader)


def build(view_spec):
    """The reader, the shown pipeline and the render view of one standard view."""
    if view_spec.series:
        reader = PVDReader(FileName=view_spec.path)
    else:
        reader = XMLPolyDataReader(FileName=[view_spec.path])
    shown = reader
    if view_spec.association == "POINTS":  # grains: spheres of their radius
        shown = Glyph(Input=reader, GlyphType="Sphere")
        shown.ScaleArray = ["POINTS", "radius_m"]
        shown.ScaleFactor = 2.0  # the glyph's unit sphere has radius 0.5
    view = CreateView("RenderView")
    display = Show(shown, view)
    ColorBy(display, (view_spec.association, view_spec.array))
    lut = GetColorTransferFunction(view_spec.array)
    data = reader.CellData if view_spec.association == "CELLS" else reader.PointData
    lo, hi = data[view_spec.array].GetRange()
    if view_spec.diverging:
        lut.ApplyPreset("Cool to Warm", True)
        m = max(abs(lo), abs(hi)) or 1.0
        lut.RescaleTransferFunction(-m, m)
    else:
        lut.RescaleTransferFunction(lo, hi if hi > lo else lo + 1.0)
    bar = GetScalarBar(lut, view)
    bar.Title = view_spec.title
    bar.ComponentTitle = ""
    display.SetScalarBarVisibility(view, True)
    ResetCamera(view)
    return reader, view


def main():
    if len(sys.argv) not in (2, 3):
        sys.exit(__doc__)
    run_dir = sys.argv[1]
    png_dir = sys.argv[2] if len(sys.argv) == 3 else None
    views = tidesurf_views.find_views(run_dir)
    if not views:
        sys.exit("no tidesurf output to show in %s (surface.vtp, slopes.pvd, particles.pvd)" % run_dir)
    scene = GetAnimationScene()
    for k, spec in enumerate(views):
        reader, view = build(spec)
        if spec.series:  # play the data's own time steps; show the last
            scene.UpdateAnimationUsingDataTimeSteps()
            scene.AnimationTime = reader.TimestepValues[-1]
        Render(view)
        print("%s: %s, coloured by %s [%s]" % (spec.name, spec.path, spec.array, spec.title))
        if png_dir:
            os.makedirs(png_dir, exist_ok=True)
            png = os.path.join(png_dir, "%d_%s.png" % (k, spec.array))
            SaveScreenshot(png, view, ImageResolution=[1200, 900])
            print("  wrote " + png)


if __name__ == "__main__":
    main()
