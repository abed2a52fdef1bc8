"""marching_cubes through the compiled kernel, in slab-aligned chunks on threads.

Same signature and output as rqs.algorithms._mc_kernel.marching_cubes, which
runs instead when the compiled kernel is absent or the dtype is not one it
reads.  The volume's slabs (the numpy kernel's, so the output order is the
same) are cut into contiguous chunks; each chunk runs in C with the GIL
released, numbering its vertices from 0.  The x and y edges of a chunk's first
layer belong to the chunk before, so the C kernel writes the triangle corners
on them as -1 - 2 rank (x) and -2 - 2 rank (y), rank in node order within
that layer; joining the chunks in order turns them into the ids that chunk
gave that layer, whose x and y edges it numbered as two runs (top_first).
"""

import numpy as np

from rqs.algorithms import _mc_kernel as numpy_kernel
from rqs.algorithms.native import _native, dtype_code, threads, thresholds_of
from rqs.progress import report

# Tables in the kernel's code order, as the C kernel reads them.
_TABLES = tuple(np.ascontiguousarray(t, dtype=np.int64) for t in
                (numpy_kernel.NTRI, numpy_kernel.TRI, numpy_kernel.EDGE_START,
                 numpy_kernel.EDGE_AXIS))
# Chunks per call when progress is reported: about one line per tenth.
PROGRESS_CHUNKS = 10
CHUNKS_PER_THREAD = 4
# Below this many nodes one thread is faster than starting more.
THREADED_NODES = 1 << 21
# The C kernel ranks a slab's edges in 28 bits (larger layers go to numpy).
MAX_SLAB_EDGES = 1 << 28


def marching_cubes(data, low, high, spacing=(1.0, 1.0, 1.0), origin=(0.0, 0.0, 0.0),
                   normals=True, progress=None, slab_cells=numpy_kernel.SLAB_CELLS,
                   workers=None):
    """Marching cubes on data[z, y, x] for the band low <= v <= high (see _mc_kernel).

    workers: threads to use (default rqs.algorithms.native.threads()); the
    result does not depend on it.
    """
    plan = _plan(data, low, high, slab_cells)
    if plan is None:
        return numpy_kernel.marching_cubes(data, low, high, spacing, origin, normals=normals,
                                           progress=progress, slab_cells=slab_cells)
    array, code, band, depth = plan
    nz, ny, nx = array.shape
    slabs = -(-nz // depth)
    workers = threads() if workers is None else max(1, int(workers))
    if array.size < THREADED_NODES:
        workers = 1
    # Several chunks a thread, so one held up (a shared machine) does not hold all up.
    per_thread = CHUNKS_PER_THREAD if workers > 1 else 1
    pieces = min(slabs, max(workers * per_thread, PROGRESS_CHUNKS if progress is not None else 1))
    bounds = [min(nz, (slabs * i // pieces) * depth) for i in range(pieces + 1)]
    args = (array.reshape(-1), code, nz, ny, nx, *thresholds_of(array.dtype, band))
    tail = (float(low), float(high), tuple(map(float, spacing)), tuple(map(float, origin)),
            bool(normals), *_TABLES)

    def chunk(i):
        return _native.march(*args, bounds[i], bounds[i + 1], depth, *tail)

    if workers > 1 and pieces > 1:
        from concurrent.futures import ThreadPoolExecutor

        with ThreadPoolExecutor(min(workers, pieces)) as pool:
            chunks = _reported(pool.map(chunk, range(pieces)), bounds, progress)
            return _join(chunks, normals, pool.map)
    chunks = _reported(map(chunk, range(pieces)), bounds, progress)
    return _join(chunks, normals, map)


def _plan(data, low, high, slab_cells):
    """(contiguous array, dtype code, thresholds, slab depth), or None where numpy must run."""
    array = np.asarray(data)
    if array.dtype == bool:
        array = array.view(np.uint8)
    code = dtype_code(array.dtype) if array.ndim == 3 else None
    if code is None or min(array.shape) < 2:
        return None
    band = numpy_kernel.band_thresholds(array.dtype, low, high)
    depth = numpy_kernel.slab_depth(array.shape, array.nbytes, slab_cells)
    if band is None or (depth + 1) * array.shape[1] * array.shape[2] >= MAX_SLAB_EDGES:
        return None
    return np.ascontiguousarray(array), code, band, depth


def _reported(results, bounds, progress):
    out = []
    for i, result in enumerate(results):
        out.append(result)
        report(progress, bounds[i + 1], bounds[-1])
    return out


def _join(chunks, normals, mapper):
    """Concatenate chunk outputs in order, resolving the corners on each chunk's first layer.

    mapper (map, or a thread pool's) copies the chunks into place side by side.
    """
    parts = [[np.frombuffer(vblock, dtype=np.float64).reshape(-1, 3),
              np.frombuffer(fblock, dtype=np.int64).reshape(-1, 3),
              np.frombuffer(nblock, dtype=np.float64).reshape(-1, 3) if normals else None,
              np.frombuffer(bblock, dtype=np.int8), nvert, (first_x, first_y)]
             for vblock, nblock, bblock, fblock, nvert, first_x, first_y in chunks]
    vbase = np.cumsum([0] + [p[4] for p in parts])
    fbase = np.cumsum([0] + [len(p[1]) for p in parts])
    if len(parts) == 1:
        return tuple(parts[0][:4])
    out = (np.empty((vbase[-1], 3)), np.empty((fbase[-1], 3), dtype=np.int64),
           np.empty((vbase[-1], 3)) if normals else None, np.empty(vbase[-1], dtype=np.int8))

    def place(i):
        vertices, faces, nrm, band, _, _ = parts[i]
        v, f = slice(vbase[i], vbase[i + 1]), slice(fbase[i], fbase[i + 1])
        out[0][v] = vertices
        out[3][v] = band
        if normals:
            out[2][v] = nrm
        target = out[1][f]
        np.add(faces, vbase[i], out=target)
        if i:       # the corners on this chunk's first layer: ids the chunk before gave them
            carried = np.flatnonzero(faces.reshape(-1) < 0)
            rank = -1 - faces.reshape(-1)[carried]
            first = vbase[i - 1] + np.array(parts[i - 1][5])
            target.reshape(-1)[carried] = first[rank & 1] + (rank >> 1)

    list(mapper(place, range(len(parts))))
    return out
