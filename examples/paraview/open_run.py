"""Open a tidesurf run folder in ParaView with its standard views, one PNG each.

    pvpython examples/paraview/open_run.py out/apophis_2029_quick [PNG_DIR]
    xvfb-run -a -s "-screen 0 1280x1024x24 -noreset" pvpython examples/paraview/open_run.py RUN_DIR PNG_DIR

Headless: Debian's ParaView 5.11 renders through X only (--force-offscreen-rendering crashes
without a display), so under Xvfb; examples/paraview/check_in_chroot.sh does it in a separate
Debian root, which keeps ParaView off a build machine.

Views (those the folder has data for; tidesurf_views.find_views): the slope-change map, the
expected-resurfacing map, across a sweep the probability of >= 3 % resurfacing over
orientations, the slope-variation series (slopes.pvd) and a patch's grains over time
(particles.pvd), each with its unit in the colour-bar title. A series gets one colour range over
all its steps and a PNG of its first and last step; in the GUI it plays (the animation follows
the data's time steps). In the GUI, run it from View > Python Shell (`exec(open(...).read())`)
to keep the views.
"""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import tidesurf_views  # noqa: E402
from paraview.simple import (AnnotateTime, ColorBy, CreateView, GetAnimationScene, GetColorTransferFunction,  # noqa: E402
                             GetScalarBar, Glyph, PVDReader, Render, ResetCamera, SaveScreenshot, Show,
                             XMLPolyDataReader)

SIZE = [1200, 900]  # the render view's own size, so that the screenshot is not scaled (nor its fonts)


def value_range(reader, spec, times):
    """Range of the view's array over all `times` (one step for a single file); a vector array
    (a grain's displacement) by its magnitude, which is what ColorBy shows."""
    lo, hi = float("inf"), float("-inf")
    for t in times:
        reader.UpdatePipeline(t)
        fields = reader.CellData if spec.association == "CELLS" else reader.PointData
        info = fields[spec.array]
        if info is None:
            sys.exit("%s: no %s array %s (tidesurf_views.find_views expected it)" % (spec.path, spec.association,
                                                                                      spec.array))
        a, b = info.GetRange(-1 if info.GetNumberOfComponents() > 1 else 0)
        lo, hi = min(lo, a), max(hi, b)
    return lo, hi


def build(spec):
    """The reader, the render view and the time steps of one standard view."""
    if spec.series:
        reader = PVDReader(FileName=spec.path)
        times = list(reader.TimestepValues)
    else:
        reader = XMLPolyDataReader(FileName=[spec.path])
        times = [0.0]
    shown = reader
    if spec.association == "POINTS":  # grains: spheres of their radius, every one of them
        shown = Glyph(Input=reader, GlyphType="Sphere")
        shown.GlyphMode = "All Points"  # the default glyphs only a spatial sample of the grains
        shown.GlyphType.ThetaResolution = shown.GlyphType.PhiResolution = 24
        shown.ScaleArray = ["POINTS", "radius_m"]
        shown.ScaleFactor = 2.0  # the glyph's unit sphere has radius 0.5
    view = CreateView("RenderView")
    view.ViewSize = SIZE
    display = Show(shown, view)
    ColorBy(display, (spec.association, spec.array, "Magnitude"))
    lut = GetColorTransferFunction(spec.array)
    lo, hi = value_range(reader, spec, times)
    if spec.fixed_range:
        lo, hi = spec.fixed_range
    if spec.diverging:  # signed: a diverging map centred on zero
        lut.ApplyPreset("Cool to Warm", True)
        m = max(abs(lo), abs(hi)) or 1.0
        lut.RescaleTransferFunction(-m, m)
    else:
        lut.ApplyPreset("Viridis (matplotlib)", True)
        lut.RescaleTransferFunction(lo, hi if hi > lo else lo + 1.0)
    lut.AutomaticRescaleRangeMode = "Never"  # keep the range over all steps while the series plays
    bar = GetScalarBar(lut, view)
    bar.Title = spec.title
    bar.ComponentTitle = ""
    bar.Orientation = "Horizontal"
    bar.WindowLocation = "Lower Center"
    bar.ScalarBarLength = 0.5
    bar.TitleFontSize = 20
    bar.LabelFontSize = 16
    bar.RangeLabelFormat = "%-.3g"
    display.SetScalarBarVisibility(view, True)
    if spec.series:  # the step's time in the corner
        Show(AnnotateTime(Format="t = {time:.0f} s"), view)
    camera = view.GetActiveCamera()
    if spec.association == "POINTS":  # a bed seen from above and aside, not straight down
        camera.Elevation(-55)
    ResetCamera(view)
    camera.Zoom(1.4)  # ResetCamera leaves the body small in the frame
    return reader, view, times


def main():
    if len(sys.argv) not in (2, 3):
        sys.exit(__doc__)
    run_dir = sys.argv[1]
    png_dir = sys.argv[2] if len(sys.argv) == 3 else None
    views = tidesurf_views.find_views(run_dir)
    if not views:
        sys.exit("no tidesurf output to show in %s (surface.vtp, slopes.pvd, particles.pvd)" % run_dir)
    if png_dir:
        os.makedirs(png_dir, exist_ok=True)
    scene = GetAnimationScene()
    for k, spec in enumerate(views):
        reader, view, times = build(spec)
        print("%s: %s, coloured by %s [%s]" % (spec.name, spec.path, spec.array, spec.title))
        shots = [(None, "")]
        if spec.series:  # play the data's own time steps; a PNG of the first and the last
            scene.UpdateAnimationUsingDataTimeSteps()
            print("  %d time steps, %g .. %g s" % (len(times), times[0], times[-1]))
            shots = [(times[0], "_first"), (times[-1], "_last")]
        for t, suffix in shots:
            if t is not None:
                scene.AnimationTime = t
            Render(view)
            if png_dir:
                png = os.path.join(png_dir, "%d_%s%s.png" % (k, spec.array, suffix))
                SaveScreenshot(png, view, ImageResolution=SIZE)
                print("  wrote " + png + ("" if t is None else " (t = %g s)" % t))


if __name__ == "__main__":
    main()
