"""Render a tidesurf surface map to PNG with ParaView's pvpython (no GUI needed).

    pvpython examples/paraview/show_surface.py out/apophis_2029_quick/x/surface.vtp \
        max_slope_change_deg max_slope_change.png

Any cell array of surface.vtp can be shown (slope_deg, initial_slope_deg,
max_slope_change_deg, time_of_max_change_s, expected_resurfacing_pct, regional_slope_deg, ...).
ParaView is not a tidesurf dependency (Debian's python3-paraview conflicts with libvtk9-dev, which
the build needs): install it on the machine where you look at results.
"""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import tidesurf_views  # noqa: E402
from paraview.simple import (ColorBy, GetActiveViewOrCreate, GetColorTransferFunction, GetScalarBar,  # noqa: E402
                             Render, ResetCamera, SaveScreenshot, Show, XMLPolyDataReader)


def main():
    if len(sys.argv) != 4:
        sys.exit(__doc__)
    path, array, png = sys.argv[1:]
    reader = XMLPolyDataReader(FileName=[path])
    view = GetActiveViewOrCreate("RenderView")
    display = Show(reader, view)
    ColorBy(display, ("CELLS", array))
    lut = GetColorTransferFunction(array)
    if "change" in array:  # signed: a diverging map centred on zero
        lut.ApplyPreset("Cool to Warm", True)
        rng = reader.CellData[array].GetRange()
        m = max(abs(rng[0]), abs(rng[1]))
        lut.RescaleTransferFunction(-m, m)
    GetScalarBar(lut, view).Title = tidesurf_views.title(array)  # the unit from the name's suffix
    display.SetScalarBarVisibility(view, True)
    ResetCamera(view)
    Render(view)
    SaveScreenshot(png, view, ImageResolution=[1200, 900])


if __name__ == "__main__":
    main()
