"""Benchmark: march and track against marching-cubes peers on a float32 sphere.

    python3 benchmarks/bench_march.py [--sizes 256 384 512] [--repeat 5]

The volume is F = x² + y² + z² − 0.8² sampled on n³ nodes over [−1, 1]³,
float32; every method extracts the level F = 0 (march and track: the band
F <= 0).  Peers, in the same run:

  skimage   skimage.measure.marching_cubes (default method, normals included)
  pymcubes  mcubes.marching_cubes (no normals)
  vtkMC     vtkMarchingCubes (normals on, its default)
  vtkFE     vtkFlyingEdges3D on one thread (sequential SMP backend; normals on)
  march     rqs.algorithms.march_array (normals on, as the Tcl command), one thread
  march-nn  the same without normals
  track     rqs.algorithms.track_array (quads with gradient normals, the largest piece)

Times are CPU seconds of one call, the best of --repeat rounds in which the
methods take turns, in one process per size: on a shared machine this is
fairer than wall time, and equal to it on an idle one.  march and track run
on one thread (RQS_THREADS=1).  Throughput is n³ / time in million voxels
per second; "x march" is the peer's time over march's.  Memory comes from a
separate cold run of each (method, size) in a fresh process: the peak
resident-set growth over the process with the volume already built; for
march and track, "extra/vol" is that growth less the arrays of the surface
returned, over the volume's size (the working memory, C allocations included).

Then the targets of issue 15 are checked from these figures, and march runs
on 1 and on 2 threads (wall time, best of --repeat, taking turns) for the
speedup of the threaded slabs.
"""

import argparse
import multiprocessing as mp
import os
import resource
import sys
import time

METHODS = ["skimage", "pymcubes", "vtkMC", "vtkFE", "march", "march-nn", "track"]
OURS = ("march", "march-nn", "track")
# Targets (issue 15): march >= 1.2 x vtkFE's throughput, >= 4 x skimage's;
# track <= 1.5 x march's time; march's and track's working memory <= 0.5 x the volume.
TARGETS = (("vtkFE / march", 1.2, ">="), ("skimage / march", 4.0, ">="),
           ("track / march", 1.5, "<="), ("march extra / volume", 0.5, "<="),
           ("track extra / volume", 0.5, "<="))


def sphere(n):
    """The float32 sphere field, built slab by slab so no float64 temporary is volume-sized."""
    import numpy as np

    g = np.linspace(-1.0, 1.0, n, dtype=np.float32)
    data = np.empty((n, n, n), dtype=np.float32)
    yx = g[None, :, None] ** 2 + g[None, None, :] ** 2 - np.float32(0.64)
    for k in range(n):
        data[k] = yx[0] + g[k] ** 2
    return data


def runner(method, data):
    """A no-argument callable running `method` on data, returning what it made."""
    import numpy as np

    if method == "skimage":
        from skimage import measure
        return lambda: measure.marching_cubes(data, 0.0)
    if method == "pymcubes":
        import mcubes
        return lambda: mcubes.marching_cubes(data, 0.0)
    if method in ("vtkMC", "vtkFE"):
        import vtk
        from vtk.util import numpy_support

        vtk.vtkSMPTools.SetBackend("Sequential")
        vtk.vtkSMPTools.Initialize(1)
        n = data.shape[0]
        image = vtk.vtkImageData()
        image.SetDimensions(n, n, n)
        scalars = numpy_support.numpy_to_vtk(data.reshape(-1), deep=0)
        image.GetPointData().SetScalars(scalars)
        cls = vtk.vtkMarchingCubes if method == "vtkMC" else vtk.vtkFlyingEdges3D

        def run():
            mc = cls()
            mc.SetInputData(image)
            mc.SetValue(0, 0.0)
            mc.Update()
            return mc.GetOutput()
        run.keep = (image, scalars)     # the VTK array borrows data's memory
        return run
    import rqs.objects.surface  # noqa: F401  (imported before memory is measured)
    from rqs.algorithms import march_array, track_array
    from rqs.algorithms.native import march, track  # noqa: F401
    if method == "track":
        import scipy.sparse.csgraph  # noqa: F401
        return lambda: track_array(data, low=-np.inf, high=0.0)
    normals = method == "march"
    return lambda: march_array(data, low=-np.inf, high=0.0, normals=normals)


def surface_bytes(surface):
    return sum(a.nbytes for a in (surface.vertices, surface.faces, surface.normals,
                                  surface.vertex_band) if a is not None)


def rss_bytes():
    with open("/proc/self/statm") as f:
        return int(f.read().split()[1]) * resource.getpagesize()


def memory(method, n, queue):
    """Cold run in a fresh process: (peak RSS growth, growth less the output, volume bytes)."""
    os.environ["RQS_THREADS"] = "1"
    data = sphere(n)
    run = runner(method, data)
    base = max(rss_bytes(), resource.getrusage(resource.RUSAGE_SELF).ru_maxrss * 1024)
    result = run()
    peak = max(resource.getrusage(resource.RUSAGE_SELF).ru_maxrss * 1024 - base, 0)
    extra = peak - surface_bytes(result) if method in OURS else None
    queue.put((peak, extra, data.nbytes))


def timings(methods, n, repeat, queue):
    """Best CPU time of each method, the methods taking turns so load hits them alike."""
    os.environ["RQS_THREADS"] = "1"
    data = sphere(n)
    runs = {m: runner(m, data) for m in methods}
    for run in runs.values():
        run()                                   # warm: imports, first-touch pages
    best = {m: float("inf") for m in methods}
    for _ in range(repeat):
        for m, run in runs.items():
            start = time.process_time()
            run()
            best[m] = min(best[m], time.process_time() - start)
    from rqs.algorithms import native
    queue.put((best, native.implementation()))


def threaded(n, repeat, queue):
    """Best wall time of march on 1 and on 2 threads, taking turns."""
    data = sphere(n)
    run = runner("march", data)
    best = {1: float("inf"), 2: float("inf")}
    run()
    for _ in range(repeat):
        for workers in (1, 2):
            os.environ["RQS_THREADS"] = str(workers)
            start = time.perf_counter()
            run()
            best[workers] = min(best[workers], time.perf_counter() - start)
    queue.put(best)


def in_process(target, *args):
    ctx = mp.get_context("spawn")
    queue = ctx.Queue()
    proc = ctx.Process(target=target, args=(*args, queue))
    proc.start()
    result = queue.get()
    proc.join()
    return result


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--sizes", type=int, nargs="+", default=[256, 384, 512])
    parser.add_argument("--repeat", type=int, default=5)
    parser.add_argument("--methods", nargs="+", default=METHODS, choices=METHODS)
    args = parser.parse_args(argv)

    checks = {}
    print(f"{'n':>4} {'method':>9} {'CPU s':>8} {'Mvox/s':>8} {'x march':>8} "
          f"{'peak MiB':>9} {'peak/vol':>8} {'extra/vol':>9}")
    for n in args.sizes:
        seconds, kernel = in_process(timings, args.methods, n, args.repeat)
        ref = seconds.get("march")
        for m in args.methods:
            peak, extra, nbytes = in_process(memory, m, n)
            rate = n ** 3 / seconds[m] / 1e6
            ratio = f"{seconds[m] / ref:8.2f}" if ref else f"{'':8}"
            shown = f"{extra / nbytes:9.2f}" if extra is not None else f"{'-':>9}"
            print(f"{n:>4} {m:>9} {seconds[m]:8.3f} {rate:8.1f} {ratio} "
                  f"{peak / 2**20:9.1f} {peak / nbytes:8.2f} {shown}")
            sys.stdout.flush()
            if m in ("march", "track"):
                checks[n, f"{m} extra / volume"] = extra / nbytes
        for peer in ("vtkFE", "skimage", "track"):
            if ref and peer in seconds:
                checks[n, f"{peer} / march"] = seconds[peer] / ref
        print(f"     (march and track ran the {kernel} kernels)")
    print("x march: the peer's time over march's (above 1: march is faster).")

    print("\nTargets (issue 15), from the figures above:")
    for n in args.sizes:
        for name, bound, sense in TARGETS:
            if (n, name) in checks:
                value = checks[n, name]
                ok = value >= bound if sense == ">=" else value <= bound
                print(f"{n:>4} {name:>22} {value:7.2f}  {sense} {bound:<4} "
                      f"{'met' if ok else 'NOT MET'}")

    if "march" in args.methods:
        print("\nmarch on threads over slabs (wall s, best of --repeat):")
        for n in args.sizes:
            best = in_process(threaded, n, args.repeat)
            print(f"{n:>4} 1 thread {best[1]:7.3f}  2 threads {best[2]:7.3f}  "
                  f"speedup {best[1] / best[2]:5.2f}")


if __name__ == "__main__":
    main()
