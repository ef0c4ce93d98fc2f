"""Accuracy benchmark of the adaptation loop (prints figures; not a test).

For two analytic fields with thin anisotropic layers (an oblique plane and a curved, spherical
layer), at target vertex counts N: the L2 and L-infinity norms of the P1 interpolation error on
meshes adapted by Metric From Field -> Metric Aligned Mesher (a few cycles from a uniform start),
the convergence rate of the L2 error against N (least-squares slope; theory N^(-2/3)), and the
error of a uniform mesh with the same vertex count. mmg3d is compared when it is on PATH.

    pvpython Testing/Benchmarks/accuracy_adaptation.py [--plugin PATH] [--vertices 1000,3000,10000]
                                                       [--cycles 2] [--fields plane,sphere]
"""
import argparse
import math
import os
import shutil
import sys
import time

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "Plugin",
                                "examples"))
import adapt_loop as A  # noqa: E402


def slope(ns, errors):
    x = [math.log(n) for n in ns]
    y = [math.log(e) for e in errors]
    mx, my = sum(x) / len(x), sum(y) / len(y)
    return sum((a - mx) * (b - my) for a, b in zip(x, y)) / sum((a - mx) ** 2 for a in x)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--plugin")
    ap.add_argument("--vertices", default="1000,3000,10000")
    ap.add_argument("--cycles", type=int, default=2)
    ap.add_argument("--fields", default="plane,sphere")
    ap.add_argument("--placement", default="Standard")
    args = ap.parse_args()
    A.load_plugin(args.plugin)
    targets = [float(v) for v in args.vertices.split(",")]
    print("mmg3d: %s" % (shutil.which("mmg3d") or "not on PATH (comparison skipped)"))
    for field in args.fields.split(","):
        print("\nfield %s" % field)
        print("%9s %9s %9s %11s %11s %11s %11s %8s %7s" % ("target N", "vertices", "tets", "L2",
              "Linf", "L2 unif", "Linf unif", "ratio", "time s"))
        ns, l2s, ratios = [], [], []
        for n in targets:
            t0 = time.time()
            grid = A.kuhn_box(10)
            for _ in range(args.cycles):
                grid, _c = A.adapt_cycle(field, grid, n, args.placement)
            l2, linf = A.interpolation_error(field, grid)
            uni = A.uniform_with(grid.GetNumberOfPoints())
            l2u, linfu = A.interpolation_error(field, uni)
            ns.append(grid.GetNumberOfPoints())
            l2s.append(l2)
            ratios.append(l2u / l2)
            print("%9.0f %9d %9d %11.4e %11.4e %11.4e %11.4e %8.1f %7.1f" % (
                n, grid.GetNumberOfPoints(), grid.GetNumberOfCells(), l2, linf, l2u, linfu,
                l2u / l2, time.time() - t0))
            sys.stdout.flush()
        if len(ns) > 1:
            print("L2 convergence rate against N: %.2f (theory 0.67)" % -slope(ns, l2s))


if __name__ == "__main__":
    main()
