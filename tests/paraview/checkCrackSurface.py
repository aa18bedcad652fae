"""Open crackSample's crack surface (a .vtp, or the .pvd series) in ParaView and
check what ParaView reads: cells, points, cell arrays, bounds and the area
ParaView's Integrate Variables filter finds.

  pvpython checkCrackSurface.py <crackSurface.pvd|crackSurface_<time>.vtp>
      [--time latest|first] [--expect-times K] [--expect-cells N]
      [--expect-points N] [--expect-area A] [--expect-cell-arrays a,b,...]
      [--expect-point-arrays a,b,...] [--expect-bounds xmin,xmax,ymin,ymax,zmin,zmax]

Reading needs no display. Exit status 1 and a message on stderr on any
mismatch, 0 otherwise. Tolerances, relative: 1e-9 for the area (a facet is
dp^2), 1e-6 of the largest expected bound for the bounds (the states hold
float reference positions).
"""
import argparse
import os
import sys

import paraview.simple as ps
from paraview import servermanager


def fail(message):
    sys.stderr.write("checkCrackSurface.py: " + message + "\n")
    sys.stderr.flush()
    os._exit(1)


def close(a, b, scale, tolerance):
    return abs(a - b) <= tolerance * max(abs(scale), 1e-30)


def parse_arguments():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("file")
    p.add_argument("--time", choices=["latest", "first"], default="latest")
    p.add_argument("--expect-times", type=int)
    p.add_argument("--expect-cells", type=int)
    p.add_argument("--expect-points", type=int)
    p.add_argument("--expect-area", type=float)
    p.add_argument("--expect-cell-arrays", default="")
    p.add_argument("--expect-point-arrays", default="")
    p.add_argument("--expect-bounds", default="")
    return p.parse_args()


def time_steps(reader):
    values = getattr(reader, "TimestepValues", None)
    if values is None:
        return []
    if isinstance(values, (int, float)):
        return [float(values)]
    return [float(v) for v in values]


def main():
    args = parse_arguments()
    if not os.path.isfile(args.file):
        fail("no such file " + args.file)
    reader = ps.OpenDataFile(args.file)
    if reader is None:
        fail("ParaView has no reader for " + args.file)
    reader.UpdatePipelineInformation()
    times = time_steps(reader)
    if args.expect_times is not None and len(times) != args.expect_times:
        fail("%s has %d time steps %s, expected %d" % (args.file, len(times), times, args.expect_times))
    t = (times[-1] if args.time == "latest" else times[0]) if times else 0.0
    reader.UpdatePipeline(t)
    info = reader.GetDataInformation()
    cells, points = info.GetNumberOfCells(), info.GetNumberOfPoints()
    if args.expect_cells is not None and cells != args.expect_cells:
        fail("%s has %d cells at time %g, expected %d" % (args.file, cells, t, args.expect_cells))
    if args.expect_points is not None and points != args.expect_points:
        fail("%s has %d points at time %g, expected %d" % (args.file, points, t, args.expect_points))
    for kind, wanted, have in (("cell", args.expect_cell_arrays, reader.CellData.keys()),
                               ("point", args.expect_point_arrays, reader.PointData.keys())):
        missing = [a for a in wanted.split(",") if a and a not in have]
        if missing:
            fail("%s lacks %s arrays %s at time %g (has %s)" % (args.file, kind, missing, t, sorted(have)))
    if args.expect_bounds:
        want = [float(v) for v in args.expect_bounds.split(",")]
        got = list(info.GetBounds())
        scale = max(abs(v) for v in want)
        if len(want) != 6 or not all(close(a, b, scale, 1e-6) for a, b in zip(got, want)):
            fail("%s has bounds %s at time %g, expected %s" % (args.file, got, t, want))
    area = None
    if args.expect_area is not None:
        integrated = ps.IntegrateVariables(Input=reader)
        integrated.UpdatePipeline(t)
        data = servermanager.Fetch(integrated)
        array = data.GetCellData().GetArray("Area")
        if array is None:
            fail("Integrate Variables gave no Area for %s at time %g" % (args.file, t))
        area = array.GetValue(0)
        if not close(area, args.expect_area, args.expect_area, 1e-9):
            fail("%s has area %.17g at time %g, expected %.17g" % (args.file, area, t, args.expect_area))
    print("checkCrackSurface.py: %s at time %g: %d cells, %d points%s"
          % (args.file, t, cells, points, "" if area is None else ", area %.9g" % area))


main()
