"""Render one cell array of a tidesurf surface map to PNG with ParaView's pvpython.

    pvpython examples/paraview/show_surface.py out/apophis_2029_quick/x/surface.vtp \
        max_slope_change_deg max_slope_change.png

Any cell array of surface.vtp can be shown (slope_deg, initial_slope_deg,
max_slope_change_deg, time_of_max_change_s, expected_resurfacing_pct, regional_slope_deg, ...),
styled as open_run.py's views: a signed change on a diverging map centred on zero, the unit
from the name's suffix in the colour-bar title. Headless: under Xvfb (see open_run.py).
ParaView is not a tidesurf dependency (Debian's python3-paraview conflicts with libvtk9-dev, which
the build needs): examples/paraview/check_in_chroot.sh runs it in a separate Debian root.
"""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import open_run  # noqa: E402
import tidesurf_views  # noqa: E402
from paraview.simple import Render, SaveScreenshot  # noqa: E402


def main():
    if len(sys.argv) != 4:
        sys.exit(__doc__)
    path, array, png = sys.argv[1:]
    spec = tidesurf_views.View(array, path, array, "CELLS", diverging="change" in array)
    _, view, _ = open_run.build(spec)
    Render(view)
    SaveScreenshot(png, view, ImageResolution=open_run.SIZE)
    print("wrote %s (%s of %s)" % (png, array, path))


if __name__ == "__main__":
    main()
