"""Benchmark: march and track against marching-cubes peers on a float32 sphere.

    python3 benchmarks/bench_march.py [--sizes 128 256 384 512] [--repeat 3]

The volume is F = x² + y² + z² − 0.8² sampled on n³ nodes over [−1, 1]³,
float32; every method extracts the level F = 0 (march and track: the band
F <= 0).  Peers, in the same run:

  skimage   skimage.measure.marching_cubes (default method, normals included)
  pymcubes  mcubes.marching_cubes (no normals)
  vtkMC     vtkMarchingCubes (normals on, its default)
  vtkFE     vtkFlyingEdges3D on one thread (sequential SMP backend; normals on)
  march     rqs.algorithms.march_array (normals on, as the Tcl command)
  march-nn  the same without normals
  track     rqs.algorithms.track_array (quads, no normals)

Times are CPU seconds of the (single-threaded) call, the best of --repeat
rounds in which the methods take turns, in one process per size: on a
shared machine this is fairer than wall time, and equal to it on an idle
one.  Memory comes from a separate cold run of each (method, size) in a
fresh process: the resident-set growth over the process with the volume
already built (so it counts the output too).  Throughput is n³ / time in
million voxels per second; "march x" is the peer's time over march's.  For
march and track, work/vol is the peak numpy allocation during a call
(tracemalloc) less the arrays of the surface it returns, over the volume's
size: the working memory.
"""

import argparse
import multiprocessing as mp
import resource
import sys
import time

METHODS = ["skimage", "pymcubes", "vtkMC", "vtkFE", "march", "march-nn", "track"]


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
    """A no-argument callable running `method` on data, returning its triangle/quad count."""
    import numpy as np

    if method == "skimage":
        from skimage import measure
        return lambda: len(measure.marching_cubes(data, 0.0)[1])
    if method == "pymcubes":
        import mcubes
        return lambda: len(mcubes.marching_cubes(data, 0.0)[1])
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
            return mc.GetOutput().GetNumberOfPolys()
        run.keep = (image, scalars)     # the VTK array borrows data's memory
        return run
    if method in ("march", "march-nn"):
        import rqs.algorithms._mc_kernel  # noqa: F401  (imported before memory is measured)
        import rqs.objects.surface  # noqa: F401
        from rqs.algorithms import march_array
        normals = method == "march"
        return lambda: len(march_array(data, low=-np.inf, high=0.0, normals=normals).faces)
    if method == "track":
        import rqs.algorithms._track_kernel  # noqa: F401
        import rqs.objects.surface  # noqa: F401
        import scipy.sparse.csgraph  # noqa: F401
        from rqs.algorithms import track_array
        return lambda: len(track_array(data, low=-np.inf, high=0.0).faces)
    raise ValueError(method)


def rss_bytes():
    with open("/proc/self/statm") as f:
        return int(f.read().split()[1]) * resource.getpagesize()


def working_memory(method, data):
    """Peak bytes numpy allocates during one call beyond the surface it returns (tracemalloc)."""
    import tracemalloc

    import numpy as np

    if method not in ("march", "march-nn", "track"):
        return None
    from rqs.algorithms import march_array
    from rqs.algorithms import track_array

    tracemalloc.start()
    tracemalloc.reset_peak()
    if method == "track":
        surface = track_array(data, low=-np.inf, high=0.0)
    else:
        surface = march_array(data, low=-np.inf, high=0.0, normals=method == "march")
    peak = tracemalloc.get_traced_memory()[1]
    tracemalloc.stop()
    result = sum(a.nbytes for a in (surface.vertices, surface.faces, surface.normals,
                                    surface.vertex_band) if a is not None)
    return peak - result


def memory(method, n, queue):
    """Cold run in a fresh process: (RSS growth, numpy working memory, face count, volume bytes)."""
    data = sphere(n)
    run = runner(method, data)
    base = max(rss_bytes(), resource.getrusage(resource.RUSAGE_SELF).ru_maxrss * 1024)
    count = run()
    peak = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss * 1024 - base
    queue.put((max(peak, 0), working_memory(method, data), count, data.nbytes))


def timings(methods, n, repeat, queue):
    """Best CPU time of each method, the methods taking turns so load hits them alike."""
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
    parser.add_argument("--sizes", type=int, nargs="+", default=[128, 256, 384, 512])
    parser.add_argument("--repeat", type=int, default=3)
    parser.add_argument("--methods", nargs="+", default=METHODS, choices=METHODS)
    args = parser.parse_args(argv)

    print(f"{'n':>4} {'method':>9} {'CPU s':>8} {'Mvox/s':>8} {'march x':>8} "
          f"{'peak MiB':>9} {'peak/vol':>8} {'work/vol':>8} {'faces':>9}")
    for n in args.sizes:
        seconds = in_process(timings, args.methods, n, args.repeat)
        ref = seconds.get("march")
        for m in args.methods:
            peak, work, count, nbytes = in_process(memory, m, n)
            rate = n ** 3 / seconds[m] / 1e6
            ratio = f"{seconds[m] / ref:8.2f}" if ref else f"{'':8}"
            work = f"{work / nbytes:8.2f}" if work is not None else f"{'-':>8}"
            print(f"{n:>4} {m:>9} {seconds[m]:8.3f} {rate:8.1f} {ratio} "
                  f"{peak / 2**20:9.1f} {peak / nbytes:8.2f} {work} {count:>9}")
            sys.stdout.flush()
    print("march x: the peer's time over march's (above 1: march is faster).")


if __name__ == "__main__":
    main()
