"""Open a case's XDMF index in ParaView, check it and render it to a PNG.

Run with pvbatch (off-screen via xvfb; -noreset avoids a failure to reconnect
while the X server resets after pvbatch's first connection closes):
  xvfb-run -a -s "-screen 0 1280x1024x24 -noreset" pvbatch renderState.py <case.xdmf> <out.png>
      [--array pressure] [--expect-points N] [--expect-arrays a,b,...]
      [--expect-times K] [--time latest|first]

Uses ParaView's legacy XDMF reader (XDMFReader): the Xdmf3 readers make no
vertex cells for Polyvertex grids, so their particles are not drawn.
Checks are made at the chosen time; the particles are drawn as spheres coloured
by --array (magnitude for vectors) with a scalar bar. Exit status 1 and a
message on stderr on any mismatch, 0 otherwise.
"""
import argparse
import os
import sys

import paraview.simple as ps


def fail(message):
    sys.stderr.write("renderState.py: " + message + "\n")
    sys.stderr.flush()
    os._exit(1)


def parse_arguments():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("xdmf")
    p.add_argument("png")
    p.add_argument("--array", default="pressure", help="point array to colour by (default pressure)")
    p.add_argument("--expect-points", type=int, help="number of particles at the chosen time")
    p.add_argument("--expect-arrays", default="", help="comma-separated point arrays that must exist")
    p.add_argument("--expect-times", type=int, help="number of time steps of the series")
    p.add_argument("--time", choices=["latest", "first"], default="latest")
    p.add_argument("--kinds", default="",
                   help="comma-separated particle kinds to draw (fluid,wall,solid); the others are drawn as "
                        "faint grey points (default: all kinds coloured)")
    return p.parse_args()


def time_steps(reader):
    values = reader.TimestepValues
    if values is None:
        return []
    if isinstance(values, (int, float)):
        return [float(values)]
    return [float(v) for v in values]


def check(reader, args):
    times = time_steps(reader)
    if args.expect_times is not None and len(times) != args.expect_times:
        fail("%s has %d time steps %s, expected %d" % (args.xdmf, len(times), times, args.expect_times))
    t = (times[-1] if args.time == "latest" else times[0]) if times else 0.0
    reader.UpdatePipeline(t)
    info = reader.GetDataInformation()
    points, cells = info.GetNumberOfPoints(), info.GetNumberOfCells()
    if args.expect_points is not None and points != args.expect_points:
        fail("%s has %d points at time %g, expected %d" % (args.xdmf, points, t, args.expect_points))
    if points > 0 and cells != points:
        fail("%s has %d points but %d vertex cells at time %g: particles would not be drawn"
             % (args.xdmf, points, cells, t))
    arrays = set(reader.PointData.keys())
    wanted = [a for a in args.expect_arrays.split(",") if a] + [args.array]
    missing = [a for a in wanted if a not in arrays]
    if missing:
        fail("%s lacks point arrays %s at time %g (has %s)" % (args.xdmf, missing, t, sorted(arrays)))
    return t


def render(reader, args, t):
    view = ps.CreateView("RenderView")
    view.ViewSize = [1024, 768]
    view.ViewTime = t
    view.OrientationAxesVisibility = 1
    view.Background = [0.32, 0.34, 0.43]
    try:
        view.UseColorPaletteForBackground = 0
    except AttributeError:
        pass
    source = reader
    if args.kinds:
        codes = {"fluid": 0, "wall": 1, "solid": 2}
        kinds = [k for k in args.kinds.split(",") if k]
        bad = [k for k in kinds if k not in codes]
        if bad:
            fail("unknown kinds %s (valid: fluid, wall, solid)" % bad)
        context = ps.Show(reader, view)
        context.SetRepresentationType("Points")
        ps.ColorBy(context, None)
        context.AmbientColor = context.DiffuseColor = [0.75, 0.75, 0.75]
        context.Opacity = 0.15
        lo, hi = min(codes[k] for k in kinds), max(codes[k] for k in kinds)
        source = ps.Threshold(Input=reader, Scalars=["POINTS", "kind"])
        try:
            source.LowerThreshold, source.UpperThreshold = lo - 0.5, hi + 0.5
        except AttributeError:
            source.ThresholdRange = [lo - 0.5, hi + 0.5]
    display = ps.Show(source, view)
    display.SetRepresentationType("Points")
    display.RenderPointsAsSpheres = 1
    points = max(1, reader.GetDataInformation().GetNumberOfPoints())
    display.PointSize = min(12.0, max(2.0, 400.0 / points ** (1.0 / 3.0)))  # ~ spacing in pixels
    ps.ColorBy(display, ("POINTS", args.array, "Magnitude"))
    display.RescaleTransferFunctionToDataRange(True, False)
    display.SetScalarBarVisibility(view, True)
    view.CameraPosition = [1.2, -3.0, 1.4]  # look from the front-right, slightly above
    view.CameraFocalPoint = [0.0, 0.0, 0.0]
    view.CameraViewUp = [0.0, 0.0, 1.0]
    view.ResetCamera()
    ps.Render(view)
    ps.SaveScreenshot(args.png, view, ImageResolution=[1024, 768])
    if not os.path.isfile(args.png) or os.path.getsize(args.png) == 0:
        fail("no image written to " + args.png)


def main():
    args = parse_arguments()
    if not os.path.isfile(args.xdmf):
        fail("no such file " + args.xdmf)
    reader = ps.XDMFReader(FileNames=[args.xdmf])
    reader.UpdatePipelineInformation()
    t = check(reader, args)
    render(reader, args, t)
    print("renderState.py: %s at time %g -> %s" % (args.xdmf, t, args.png))


main()
