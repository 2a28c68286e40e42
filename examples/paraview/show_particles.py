"""Render the last step of a DEM patch's particles.pvd with pvpython: every grain a sphere of
its radius, coloured by whether it moved significantly (moved = 1) or by another point array.

    pvpython examples/paraview/show_particles.py out/apophis_patch/patch_3880/particles.pvd moved.png [ARRAY]

ARRAY: moved (default), displacement_m or velocity_mps (vectors by magnitude), radius_m.
Headless: under Xvfb (see open_run.py).
"""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import open_run  # noqa: E402
import tidesurf_views  # noqa: E402
from paraview.simple import GetAnimationScene, Render, SaveScreenshot  # noqa: E402


def main():
    if len(sys.argv) not in (3, 4):
        sys.exit(__doc__)
    pvd, png = sys.argv[1:3]
    array = sys.argv[3] if len(sys.argv) == 4 else "moved"
    spec = tidesurf_views.View("grains", pvd, array, "POINTS",
                               bar_title="moved (1 = yes)" if array == "moved" else None)
    _, view, times = open_run.build(spec)
    scene = GetAnimationScene()
    scene.UpdateAnimationUsingDataTimeSteps()
    scene.AnimationTime = times[-1]
    Render(view)
    SaveScreenshot(png, view, ImageResolution=open_run.SIZE)
    print("wrote %s (%s at t = %g s, the last of %d steps)" % (png, array, times[-1], len(times)))


if __name__ == "__main__":
    main()
