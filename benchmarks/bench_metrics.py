"""Benchmark: ivp and pdp against trimesh's area-weighted sampling, same run.

    python3 benchmarks/bench_metrics.py [--quick]

Meshes: UV spheres of radius 1.02 (about 100k and 1M triangles) measured
against the unit sphere.  For N = 125k, 1M and 10M samples it times

  ivp     rqs.metrics.ivp (sampling + F(p) + chunked statistics)
  pdp     rqs.metrics.pdp (sampling + exact sphere distance + statistics)
  trimesh trimesh.sample.sample_surface(mesh, N) (sampling only)

each the best of 5 runs (2 at 10M) after one warm-up (so trimesh's cached face areas and
rqs's cached cumulative areas are both warm), plus the first, cold call of ivp
and trimesh on a fresh mesh at 125k.  It prints seconds, the ratio
ivp/trimesh (target: ≤ 0.5 at 125k on the 1M mesh) and the peak memory that
tracemalloc sees during the 10M-sample ivp (bounded by the chunk size).
"""

import sys
import time
import tracemalloc

import numpy as np

from rqs.metrics import ivp, pdp
from rqs.objects.functions import Sphere
from rqs.objects.surface import MeshSurface


def uv_sphere(radius, n_theta, n_phi):
    """A closed-ish UV sphere: 2·n_theta·(n_phi − 1) triangles."""
    theta = np.linspace(0, 2 * np.pi, n_theta, endpoint=False)
    phi = np.linspace(0, np.pi, n_phi + 1)[1:-1]
    t, p = np.meshgrid(theta, phi, indexing="xy")
    ring = np.stack([np.sin(p) * np.cos(t), np.sin(p) * np.sin(t), np.cos(p)], axis=-1)
    verts = np.concatenate([[[0, 0, 1]], ring.reshape(-1, 3), [[0, 0, -1]]]) * radius
    faces = []
    idx = (np.arange((n_phi - 1) * n_theta) + 1).reshape(n_phi - 1, n_theta)
    nxt = np.roll(idx, -1, axis=1)
    faces.append(np.stack([np.zeros(n_theta, int), idx[0], nxt[0]], axis=1))
    a, b, c, d = idx[:-1], nxt[:-1], nxt[1:], idx[1:]
    faces.append(np.stack([a, d, c], axis=-1).reshape(-1, 3))
    faces.append(np.stack([a, c, b], axis=-1).reshape(-1, 3))
    last = len(verts) - 1
    faces.append(np.stack([np.full(n_theta, last), nxt[-1], idx[-1]], axis=1))
    return verts, np.concatenate(faces)


def best_of(fn, repeats=5):
    fn()
    times = []
    for _ in range(repeats):
        t0 = time.perf_counter()
        fn()
        times.append(time.perf_counter() - t0)
    return min(times)


def main(quick=False):
    import trimesh
    import trimesh.sample

    sphere = Sphere(radius=1.0, world=((-1.5, -1.5, -1.5), (1.5, 1.5, 1.5)))
    sizes = {"100k": (317, 159), "1M": (1000, 501)}
    counts = [125_000, 1_000_000] if quick else [125_000, 1_000_000, 10_000_000]
    print(f"{'mesh':>5} {'tris':>8} {'N':>9} {'ivp s':>8} {'pdp s':>8} {'trimesh s':>10} "
          f"{'ivp/trimesh':>11} {'pdp/trimesh':>11}")
    for label, (nt, np_) in sizes.items():
        verts, faces = uv_sphere(1.02, nt, np_)
        mesh = MeshSurface(verts, faces, low=-10.0, high=0.0)
        tm = trimesh.Trimesh(verts, faces, process=False)
        for n in counts:
            repeats = 5 if n <= 1_000_000 else 2
            t_ivp = best_of(lambda: ivp(sphere, mesh, nsamples=n, seed=1), repeats)
            t_pdp = best_of(lambda: pdp(sphere, mesh, nsamples=n, seed=1), repeats)
            t_tm = best_of(lambda: trimesh.sample.sample_surface(tm, n), repeats)
            print(f"{label:>5} {len(faces):>8} {n:>9} {t_ivp:8.3f} {t_pdp:8.3f} {t_tm:10.3f} "
                  f"{t_ivp / t_tm:11.2f} {t_pdp / t_tm:11.2f}")
        # Cold: fresh objects, nothing cached on either side.
        fresh = MeshSurface(verts.copy(), faces.copy(), low=-10.0, high=0.0)
        t0 = time.perf_counter()
        ivp(sphere, fresh, nsamples=125_000, seed=1)
        cold_ivp = time.perf_counter() - t0
        fresh_tm = trimesh.Trimesh(verts.copy(), faces.copy(), process=False)
        t0 = time.perf_counter()
        trimesh.sample.sample_surface(fresh_tm, 125_000)
        cold_tm = time.perf_counter() - t0
        print(f"{label:>5} cold 125k: ivp {cold_ivp:.3f} s, trimesh {cold_tm:.3f} s, "
              f"ratio {cold_ivp / cold_tm:.2f}")
        if not quick and label == "1M":
            tracemalloc.start()
            ivp(sphere, mesh, nsamples=10_000_000, seed=1)
            _, peak = tracemalloc.get_traced_memory()
            tracemalloc.stop()
            print(f"peak traced memory during ivp with 10,000,000 samples: {peak / 2**20:.0f} MiB")


if __name__ == "__main__":
    main(quick="--quick" in sys.argv)
