"""Every mesh can be lit (issue 12): per-vertex normals on every mesh the
algorithms and the file readers make, and glMesh computes them for a mesh
that has none.

Where there is a volume the normal is its grey-level gradient turned outward;
otherwise the area-weighted mean of the faces' normals (Σ of the faces'
cross products, which are twice their areas times their unit normals),
computed here with numpy and compared with what rqs made.
"""

import numpy as np
import pytest

from rqs.modules.registry import registry
from rqs.shell import make_interp

trimesh = pytest.importorskip("trimesh")


@pytest.fixture
def interp():
    interp = make_interp("rqs", [])
    for module in ("march", "track", "tricon", "rawcon", "splcon"):
        interp.eval(f"load_module {module}")
    interp.eval("fsphere -radius 1.0 -point {0.1 0 0} -world {-1.5 -1.5 -1.5} {1.5 1.5 1.5}")
    interp.eval("volume float 24 24 24 -function sph0")
    return interp


def area_weighted(vertices, faces):
    tri = np.concatenate([faces[:, [0, k, k + 1]] for k in range(1, faces.shape[1] - 1)])
    v = vertices[tri]
    cross = np.cross(v[:, 1] - v[:, 0], v[:, 2] - v[:, 0])
    out = np.zeros_like(vertices)
    for k in range(3):
        np.add.at(out, tri[:, k], cross)
    length = np.linalg.norm(out, axis=1)
    return out / np.where(length > 0, length, 1.0)[:, None]  # a vertex with no area: 0


@pytest.mark.parametrize("algorithm", ["march", "track", "tricon"])
def test_reconstructions_carry_outward_gradient_normals(interp, algorithm):
    mesh = registry(interp).get(interp.eval(f"{algorithm} vol0 -low -10 -high 0"))
    assert mesh.normals is not None and mesh.normals.shape == mesh.vertices.shape
    assert np.allclose(np.linalg.norm(mesh.normals, axis=1), 1.0)
    # The gradient of F = |p − c|² − 1 is radial: the normals point away from c.
    radial = mesh.vertices - [0.1, 0, 0]
    radial /= np.linalg.norm(radial, axis=1)[:, None]
    assert np.einsum("ij,ij->i", mesh.normals, radial).min() > 0.9
    # And they agree with the faces' own orientation.
    assert np.einsum("ij,ij->i", mesh.normals, area_weighted(mesh.vertices, mesh.faces)).min() > 0


def test_rawcon_contours_carry_gradient_normals(interp):
    mesh = registry(interp).get(interp.eval("rawcon vol0 -low -10 -high 0"))
    assert mesh.normals is not None and mesh.normals.shape == mesh.vertices.shape
    radial = mesh.vertices - [0.1, 0, 0]
    radial /= np.linalg.norm(radial, axis=1)[:, None]
    assert np.einsum("ij,ij->i", mesh.normals, radial).min() > 0.9


@pytest.mark.parametrize("fmt", ["ply", "obj", "stl"])
def test_meshes_read_from_files_without_normals_get_area_weighted_ones(interp, fmt, tmp_path):
    ball = trimesh.creation.icosphere(subdivisions=2)
    path = tmp_path / f"ball.{fmt}"
    v, f = ball.vertices, ball.faces
    if fmt == "obj":
        path.write_text("".join(f"v {x!r} {y!r} {z!r}\n" for x, y, z in v.tolist())
                        + "".join(f"f {a + 1} {b + 1} {c + 1}\n" for a, b, c in f.tolist()))
    elif fmt == "ply":
        path.write_text(f"ply\nformat ascii 1.0\nelement vertex {len(v)}\nproperty double x\n"
                        f"property double y\nproperty double z\nelement face {len(f)}\n"
                        "property list uchar int vertex_indices\nend_header\n"
                        + "".join(f"{x!r} {y!r} {z!r}\n" for x, y, z in v.tolist())
                        + "".join(f"3 {a} {b} {c}\n" for a, b, c in f.tolist()))
    else:
        ball.export(path)  # STL carries face normals only
    mesh = registry(interp).get(interp.eval(f"meshread {path}"))
    assert mesh.normals is not None
    np.testing.assert_allclose(mesh.normals, area_weighted(mesh.vertices, mesh.faces), atol=1e-9)


def test_spline_control_meshes_get_normals(interp):
    spline = interp.eval("splcon vol0 -low -10 -high 0")
    control = registry(interp).get(interp.eval(f"splcontrol {spline} 0"))
    assert control.normals is not None
    np.testing.assert_allclose(control.normals, area_weighted(control.vertices, control.faces), atol=1e-9)


def test_glmesh_lights_a_mesh_without_normals(tmp_path):
    from test_gl_harness import grab
    from test_gl_harness import make_interp as make_gl_interp

    from rqs.objects.surface import MeshSurface

    n = 48
    ball = trimesh.creation.icosphere(subdivisions=3, radius=16.0)
    vertices = ball.vertices + [n / 2, n / 2, 0]
    images = []
    for normals in (None, area_weighted(vertices, ball.faces)):
        gl = make_gl_interp()
        gl.eval(f"glRaster .m -width {n} -height {n}")
        gl.eval(f"glMatrixMode projection\nglOrtho 0 {n} 0 {n} -20 20\nglMatrixMode modelview")
        gl.eval("glClearColor -color {0 0 0 1}\nglEnable lighting\nglEnable light0\n"
                "glEnable depth_test")
        handle = registry(gl).add(MeshSurface(vertices, ball.faces, normals=normals), "surf")
        gl.eval(f"glMesh {handle}")
        images.append(grab(gl, tmp_path, f"ball{len(images)}.ppm").astype(float))
    # Lit like the same mesh with its area-weighted normals, and shaded, not a flat silhouette.
    assert np.abs(images[0] - images[1]).max() <= 1
    disc = images[0][..., 0][images[0][..., 0] > 0]
    assert disc.std() > 20
