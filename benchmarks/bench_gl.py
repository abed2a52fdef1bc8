"""glMesh speed against a bare moderngl draw of the same arrays (issue 7).

Both sides draw one lit surface of about 1,000,000 triangles into a 512×512
RGB framebuffer with a depth buffer and read the picture back into a binary
PPM file, frame after frame, from buffers uploaded once:

  rqs   glClearColor; glClearDepth; glMesh surf0; glImage get FILE
  bare  fbo.clear; vao.render (a one-light Lambert shader); fbo.read; write PPM

The first frame of each (upload, shader compilation) is reported apart.
Run:  python3 benchmarks/bench_gl.py [--frames 10] [--size 512] [--grid 708]
"""

import argparse
import os
import sys
import tempfile
import time

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(__file__), ".."))

BARE_VS = """
#version 330
uniform mat4 u_mvp;
in vec3 in_pos;
in vec3 in_normal;
out float v_shade;
void main() {
    gl_Position = u_mvp * vec4(in_pos, 1.0);
    v_shade = 0.04 + 0.8 * max(dot(normalize(in_normal), vec3(0.0, 0.0, 1.0)), 0.0);
}
"""
BARE_FS = """
#version 330
in float v_shade;
out vec4 frag;
void main() { frag = vec4(vec3(v_shade), 1.0); }
"""


def sphere_mesh(grid):
    """A UV sphere of 2 * grid * (grid - 1) triangles with unit normals."""
    theta = np.linspace(0, np.pi, grid)
    phi = np.linspace(0, 2 * np.pi, grid)
    t, p = np.meshgrid(theta, phi, indexing="ij")
    normals = np.stack([np.sin(t) * np.cos(p), np.sin(t) * np.sin(p), np.cos(t)], -1).reshape(-1, 3)
    j, i = np.meshgrid(np.arange(grid - 1), np.arange(grid - 1), indexing="ij")
    a = (j * grid + i).ravel()
    b, c, d = a + grid, a + grid + 1, a + 1
    faces = np.concatenate([np.stack([a, b, c], 1), np.stack([a, c, d], 1)])
    return normals * 0.9, faces, normals


def write_ppm(path, rgb_bottom_first):
    h, w = rgb_bottom_first.shape[:2]
    with open(path, "wb") as f:
        f.write(b"P6\n%d %d\n255\n" % (w, h) + rgb_bottom_first[::-1].tobytes())


def bench_rqs(vertices, faces, normals, size, frames, out):
    from rqs import Interp
    import rqs.gl
    from rqs.modules.registry import registry
    from rqs.objects.surface import MeshSurface

    interp = Interp()
    rqs.gl.install(interp)
    surf = registry(interp).add(MeshSurface(vertices, faces, normals=normals), "surf")
    interp.eval(f"glRaster .b -width {size} -height {size}")
    interp.eval("glMatrixMode projection; glOrtho -1 1 -1 1 -10 10; glMatrixMode modelview")
    interp.eval("glEnable depth_test; glEnable lighting; glEnable light0")
    frame = f"glClearColor -color {{0 0 0 1}}; glClearDepth; glMesh {surf}; glImage get {out}"
    t0 = time.perf_counter()
    interp.eval(frame)
    first = time.perf_counter() - t0
    t0 = time.perf_counter()
    for _ in range(frames):
        interp.eval(frame)
    return first, (time.perf_counter() - t0) / frames


def bench_bare(vertices, faces, normals, size, frames, out):
    import moderngl

    from rqs.gl.context import get_context

    ctx = get_context()
    t0 = time.perf_counter()
    prog = ctx.program(vertex_shader=BARE_VS, fragment_shader=BARE_FS)
    mvp = np.diag([1.0, 1.0, -0.1, 1.0])
    prog["u_mvp"].write(mvp.T.astype("f4").tobytes())
    vbo = ctx.buffer(vertices.astype("f4"))
    nbo = ctx.buffer(normals.astype("f4"))
    ibo = ctx.buffer(faces.astype("u4"))
    vao = ctx.vertex_array(prog, [(vbo, "3f", "in_pos"), (nbo, "3f", "in_normal")],
                           index_buffer=ibo, index_element_size=4)
    fbo = ctx.framebuffer([ctx.texture((size, size), 4)], ctx.depth_renderbuffer((size, size)))

    def frame():
        fbo.use()
        ctx.enable(moderngl.DEPTH_TEST)
        fbo.clear(0.0, 0.0, 0.0, 1.0, depth=1.0)
        vao.render(moderngl.TRIANGLES)
        rgb = np.frombuffer(fbo.read(components=3), np.uint8).reshape(size, size, 3)
        write_ppm(out, rgb)

    frame()
    first = time.perf_counter() - t0
    t0 = time.perf_counter()
    for _ in range(frames):
        frame()
    return first, (time.perf_counter() - t0) / frames


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--frames", type=int, default=10)
    parser.add_argument("--size", type=int, default=512)
    parser.add_argument("--grid", type=int, default=708, help="sphere grid: 2·g·(g−1) triangles")
    args = parser.parse_args()
    vertices, faces, normals = sphere_mesh(args.grid)
    with tempfile.TemporaryDirectory() as tmp:
        out = os.path.join(tmp, "frame.ppm")
        from rqs.gl.context import get_context

        info = get_context().info["GL_RENDERER"]
        # alternate the two, twice, so neither benefits from running second
        results = {"rqs": [], "bare": []}
        for _ in range(2):
            results["bare"].append(bench_bare(vertices, faces, normals, args.size, args.frames, out))
            results["rqs"].append(bench_rqs(vertices, faces, normals, args.size, args.frames, out))
    ours = min(r[1] for r in results["rqs"])
    bare = min(r[1] for r in results["bare"])
    print(f"renderer: {info}")
    print(f"surface: {len(faces):,} triangles, {len(vertices):,} vertices; raster {args.size}x{args.size}")
    print(f"first frame (upload + compile): rqs {results['rqs'][0][0] * 1e3:.1f} ms, "
          f"bare {results['bare'][0][0] * 1e3:.1f} ms")
    print(f"per frame: rqs glMesh + glImage get {ours * 1e3:.1f} ms, bare moderngl {bare * 1e3:.1f} ms")
    print(f"ratio rqs/bare: {ours / bare:.2f} (target <= 1.3)")


if __name__ == "__main__":
    main()
