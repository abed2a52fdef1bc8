"""GLU (C.5.3): quadrics (sphere, cylinder, disk) and gluLookAt.

Each of gluSphere, gluCylinder and gluDisk makes a quadric with the given
normals, orientation and draw style, draws it and returns the quadric's id,
as C.5.3 says.  The shapes follow GLU's conventions: z is the axis, a point
at angle θ around it is (r sin θ, r cos θ), the sphere runs from the +z pole
(stack 0) to the -z pole, the cylinder from z = 0 to z = height and the disk
lies in z = 0.  Styles: fill (quadrilaterals, front faces outside), line
(every stack and slice as lines), silhouette (sphere: as line; cylinder: the
end circles and the slice lines; disk: the inner and outer circles), point.
C.5.3 lists no -height for gluCylinder although its description uses one;
`-height` (default 1.0) is accepted.
"""

import numpy as np

from rqs.gl import args as A
from rqs.gl import matrices as M
from rqs.gl.session import pipeline, session
from rqs.modules.datatypes import POINT3
from rqs.tcl.errors import TclError
from rqs.tcl.options import DOUBLE, INT, choice, parse_options

STYLE_OPTIONS = {
    "-normals": choice("none", "flat", "smooth"),
    "-orientation": choice("outside", "inside"),
    "-drawstyle": choice("fill", "line", "silhouette", "point"),
}


class Quadric:
    def __init__(self, normals="none", orientation="outside", drawstyle="fill"):
        self.normals = normals
        self.orientation = orientation
        self.drawstyle = drawstyle


def _new_quadric(S, opts):
    q = Quadric(opts.get("-normals", "none"), opts.get("-orientation", "outside"),
                opts.get("-drawstyle", "fill"))
    qid = S.next_quadric
    S.next_quadric += 1
    S.quadrics[qid] = q
    return qid, q


# --- geometry -------------------------------------------------------------------------


def _surface_quads(grid, smooth, facet, outward, quadric):
    """Quads over a (rows, cols, 3) grid: positions and normals per corner, in drawing order.

    Returns (pos (4Q, 3), normal (4Q, 3) | None) with corners a, b, c, d
    counter-clockwise seen from the side `quadric.orientation` names, the
    last corner in the quad's higher column (GLU's quad strips end there).
    Flat normals follow GLU: a corner in column i carries the normal of the
    facet between columns i - 1 and i, so with flat shading each quad takes
    its own facet's normal from its last corner.
    """
    rows, cols = grid.shape[:2]
    j, i = np.meshgrid(np.arange(rows - 1), np.arange(cols - 1), indexing="ij")
    corners = [(j, i), (j + 1, i), (j + 1, i + 1), (j, i + 1)]
    idx = np.stack([np.stack([a.ravel(), b.ravel()], 1) for a, b in corners], 1)  # (Q, 4, 2)
    pos = grid[idx[..., 0], idx[..., 1]]
    # orient every quad by its geometric normal against the outward direction
    cross = np.cross(pos[:, 2] - pos[:, 0], pos[:, 3] - pos[:, 1])
    flip = np.einsum("ij,ij->i", cross, outward(pos.mean(axis=1))) < 0
    if quadric.orientation == "inside":
        flip = ~flip
    # (a, b, c, d) or, reversed, (b, a, d, c): both end in column i + 1
    order = np.where(flip[:, None], [1, 0, 3, 2], [0, 1, 2, 3])
    idx = np.take_along_axis(idx, order[..., None], axis=1)
    pos = grid[idx[..., 0], idx[..., 1]]
    normal = None
    sign = -1.0 if quadric.orientation == "inside" else 1.0
    if quadric.normals == "smooth":
        normal = sign * smooth[idx[..., 0], idx[..., 1]]
    elif quadric.normals == "flat":
        quad_row = idx[..., 0].min(axis=1, keepdims=True) * np.ones((1, 4))
        normal = sign * facet(quad_row + 0.5, idx[..., 1] - 0.5)
    return pos.reshape(-1, 3), None if normal is None else normal.reshape(-1, 3)


def _quads_to_triangles(pos, normal):
    """Quads (a, b, c, d) as GL draws them: triangles ending at d, edge flags, b-d hidden."""
    q = np.arange(len(pos)).reshape(-1, 4)
    a, b, c, d = q.T
    order = np.stack([np.stack([a, b, d], 1), np.stack([b, c, d], 1)], 1).reshape(-1)
    edge = np.tile([1, 0, 1, 1, 1, 0], len(q)).astype(np.float32)
    return pos[order], None if normal is None else normal[order], edge


def _draw(layer, prim, pos, normal, edge=None):
    st = layer.state
    n = len(pos)
    if n == 0:
        return
    pos4 = np.hstack([pos, np.ones((n, 1))])
    color = np.array([st.index, 0, 0, 1.0]) if st.index_mode else st.color
    colors = np.repeat(color[None, :], n, axis=0)
    normals = np.repeat(st.normal[None, :], n, axis=0) if normal is None else normal
    pipeline().draw_arrays(layer, prim, pos4, colors, normals, edge)
    if normal is not None:
        st.normal = np.array(normal[-1])   # GLU leaves its last glNormal current


def _draw_lines(layer, polylines, closed):
    """polylines: list of ((k, 3) points, (k, 3) normals | None)."""
    segs, norms = [], []
    for pts, nrm, loop in ((p, n, c) for (p, n), c in zip(polylines, closed)):
        k = len(pts)
        i = np.arange(k if loop else k - 1)
        order = np.stack([i, (i + 1) % k], 1).reshape(-1)
        segs.append(pts[order])
        norms.append(None if nrm is None else nrm[order])
    if not segs:
        return
    pos = np.concatenate(segs)
    normal = None if norms[0] is None else np.concatenate(norms)
    _draw(layer, "lines", pos, normal)


def _draw_shape(layer, quadric, grid, smooth, facet, outward, line_sets):
    """Draw a quadric's grid in its style.

    line_sets(style) -> list of (points, normals, closed) polylines for line styles.
    """
    sign = -1.0 if quadric.orientation == "inside" else 1.0
    use = quadric.normals != "none"
    if quadric.drawstyle == "fill":
        pos, normal = _surface_quads(grid, smooth, facet, outward, quadric)
        pos, normal, edge = _quads_to_triangles(pos, normal)
        _draw(layer, "triangles", pos, normal, edge)
    elif quadric.drawstyle == "point":
        pts = grid.reshape(-1, 3)
        _draw(layer, "points", pts, sign * smooth.reshape(-1, 3) if use else None)
    else:
        lines = line_sets(quadric.drawstyle)
        _draw_lines(layer, [(p, sign * n if use else None) for p, n, _c in lines],
                    [c for _p, _n, c in lines])


def _angles(slices):
    return 2.0 * np.pi * np.arange(slices + 1) / slices


def sphere(layer, quadric, radius, slices, stacks):
    theta = _angles(slices)
    phi = np.pi * np.arange(stacks + 1) / stacks
    sp, cp = np.sin(phi)[:, None], np.cos(phi)[:, None]
    unit = np.stack([sp * np.sin(theta), sp * np.cos(theta), cp * np.ones_like(theta)], axis=2)
    grid = radius * unit

    def facet(row, col):
        ph, th = np.pi * row / stacks, 2.0 * np.pi * col / slices
        return np.stack([np.sin(ph) * np.sin(th), np.sin(ph) * np.cos(th), np.cos(ph)], -1)

    def lines(style):
        out = [(grid[j, :-1], unit[j, :-1], True) for j in range(1, stacks)]
        out += [(grid[:, i], unit[:, i], False) for i in range(slices)]
        return out

    _draw_shape(layer, quadric, grid, unit, facet, lambda p: p, lines)


def cylinder(layer, quadric, base, top, height, slices, stacks):
    theta = _angles(slices)
    z = height * np.arange(stacks + 1) / stacks
    r = base + (top - base) * np.arange(stacks + 1) / stacks
    st, ct = np.sin(theta), np.cos(theta)
    grid = np.stack([r[:, None] * st, r[:, None] * ct, z[:, None] * np.ones_like(theta)], axis=2)
    nz = (base - top) / height if height != 0 else 0.0
    n = np.stack([st, ct, np.full_like(theta, nz)], 1)
    n /= np.linalg.norm(n, axis=1, keepdims=True)
    smooth = np.broadcast_to(n, grid.shape).copy()

    def facet(row, col):
        th = 2.0 * np.pi * col / slices
        f = np.stack([np.sin(th), np.cos(th), np.full_like(th, nz)], -1)
        return f / np.linalg.norm(f, axis=-1, keepdims=True)

    def outward(p):
        return np.stack([p[:, 0], p[:, 1], np.zeros(len(p))], 1)

    def lines(style):
        rings = range(stacks + 1) if style == "line" else (0, stacks)
        out = [(grid[j, :-1], smooth[j, :-1], True) for j in rings]
        out += [(grid[:, i], smooth[:, i], False) for i in range(slices)]
        return out

    _draw_shape(layer, quadric, grid, smooth, facet, outward, lines)


def disk(layer, quadric, inner, outer, slices, loops):
    theta = _angles(slices)
    r = inner + (outer - inner) * np.arange(loops + 1) / loops
    grid = np.stack([r[:, None] * np.sin(theta), r[:, None] * np.cos(theta),
                     np.zeros((loops + 1, slices + 1))], axis=2)
    smooth = np.zeros_like(grid)
    smooth[..., 2] = 1.0

    def facet(row, col):
        return np.broadcast_to([0.0, 0.0, 1.0], col.shape + (3,))

    def lines(style):
        if style == "line":
            out = [(grid[j, :-1], smooth[j, :-1], True) for j in range(loops + 1)]
            out += [(grid[:, i], smooth[:, i], False) for i in range(slices)]
        else:
            rings = (0, loops) if inner > 0 else (loops,)
            out = [(grid[j, :-1], smooth[j, :-1], True) for j in rings]
        return out

    _draw_shape(layer, quadric, grid, smooth, facet,
                lambda p: np.tile([0.0, 0.0, 1.0], (len(p), 1)), lines)


# --- commands ----------------------------------------------------------------------------


def _positive(opts, name, default, minimum):
    value = opts.get(name, default)
    if value < minimum:
        raise TclError(f"{name} must be at least {minimum}, not {value}")
    return value


# A quadric's grid is built in memory at once: bound it before allocating.
MAX_GRID = 1 << 22


def _grid(command, rows, columns):
    """Refuse a `rows` × `columns` grid of vertices larger than MAX_GRID."""
    (a, na), (b, nb) = rows, columns
    if (na + 1) * (nb + 1) > MAX_GRID:
        raise TclError(f"{command}: {a} {na} × {b} {nb} is too fine a grid "
                       f"(at most {MAX_GRID} vertices)")


def glu_new_quadric(interp, argv):
    A.nargs(argv, (0,), "")
    qid, _q = _new_quadric(session(interp), {})
    return qid


def glu_delete_quadric(interp, argv):
    A.nargs(argv, (1,), "quadricID")
    S = session(interp)
    qid = A.integer(argv[1]) if argv[1].lstrip("-").isdigit() else None
    if qid not in S.quadrics:
        raise TclError(f'quadric "{argv[1]}" does not exist')
    del S.quadrics[qid]


def glu_sphere(interp, argv):
    opts = parse_options(argv, dict(STYLE_OPTIONS, **{"-radius": DOUBLE, "-slices": INT,
                                                      "-stacks": INT}), 1)
    radius = opts.get("-radius", 1.0)
    slices = _positive(opts, "-slices", 20, 2)
    stacks = _positive(opts, "-stacks", 20, 1)
    _grid("gluSphere", ("-slices", slices), ("-stacks", stacks))
    S = session(interp)
    S.layer()
    qid, q = _new_quadric(S, opts)
    S.submit("gluSphere", lambda layer: sphere(layer, q, radius, slices, stacks))
    return qid


def glu_cylinder(interp, argv):
    opts = parse_options(argv, dict(STYLE_OPTIONS, **{
        "-baseRadius": DOUBLE, "-topRadius": DOUBLE, "-height": DOUBLE,
        "-slices": INT, "-stacks": INT}), 1)
    base, top = opts.get("-baseRadius", 1.0), opts.get("-topRadius", 1.0)
    height = opts.get("-height", 1.0)
    slices = _positive(opts, "-slices", 5, 2)
    stacks = _positive(opts, "-stacks", 5, 1)
    _grid("gluCylinder", ("-slices", slices), ("-stacks", stacks))
    S = session(interp)
    S.layer()
    qid, q = _new_quadric(S, opts)
    S.submit("gluCylinder", lambda layer: cylinder(layer, q, base, top, height, slices, stacks))
    return qid


def glu_disk(interp, argv):
    opts = parse_options(argv, dict(STYLE_OPTIONS, **{
        "-innerRadius": DOUBLE, "-outerRadius": DOUBLE, "-slices": INT, "-loops": INT}), 1)
    inner, outer = opts.get("-innerRadius", 0.0), opts.get("-outerRadius", 1.0)
    if inner < 0 or outer < inner:
        raise TclError("gluDisk: need 0 <= -innerRadius <= -outerRadius")
    slices = _positive(opts, "-slices", 5, 2)
    loops = _positive(opts, "-loops", 5, 1)
    _grid("gluDisk", ("-slices", slices), ("-loops", loops))
    S = session(interp)
    S.layer()
    qid, q = _new_quadric(S, opts)
    S.submit("gluDisk", lambda layer: disk(layer, q, inner, outer, slices, loops))
    return qid


def glu_look_at(interp, argv):
    opts = parse_options(argv, {"-eye": POINT3, "-lookat": POINT3, "-up": POINT3}, 1)
    m = M.look_at(opts.get("-eye", (0.0, 0.0, 0.5)), opts.get("-lookat", (0.0, 0.0, 0.0)),
                  opts.get("-up", (0.0, 1.0, 0.0)))
    session(interp).submit("gluLookAt", lambda layer: layer.state.matrix.multiply(m))


COMMANDS = {"gluNewQuadric": glu_new_quadric, "gluDeleteQuadric": glu_delete_quadric,
            "gluSphere": glu_sphere, "gluCylinder": glu_cylinder, "gluDisk": glu_disk,
            "gluLookAt": glu_look_at}
