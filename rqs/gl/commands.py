"""The OpenGL commands of C.5.2 (plus glNormal), on the emulated pipeline.

Each command checks its words, then builds an operation on a buffer (a
Layer) and submits it: it runs at once, or goes into the display list being
compiled.  Commands OpenGL never compiles (glNewList, glIsList, glGetInteger,
glPixelStore, glFlush, ...) act at once.
"""

import numpy as np

from rqs.gl import args as A
from rqs.gl import matrices as M
from rqs.gl.immediate import PRIMITIVES, Batch
from rqs.gl.session import pipeline, session
from rqs.gl.state import CAPABILITIES, CAPABILITY_ALIASES, UNSUPPORTED
from rqs.tcl.errors import TclError
from rqs.tcl.options import DOUBLE, parse_options

FACES = ("front", "back", "front_and_back")


def _faces(face):
    return ("front", "back") if face == "front_and_back" else (face,)


def _check_mode(layer, index_mode, command):
    if layer.index_mode != index_mode:
        want = "colour-index" if index_mode else "RGBA"
        raise TclError(f"{command}: the value is for a {want} buffer, "
                       f"but the active buffer is {'colour-index' if layer.index_mode else 'RGBA'}")


# --- immediate mode ------------------------------------------------------------


def gl_begin(interp, argv):
    A.nargs(argv, (1,), "primitive")
    kind = A.enum(argv[1], PRIMITIVES, "primitive", "glBegin")

    def op(layer):
        if layer.batch is not None:
            raise TclError("glBegin: already between glBegin and glEnd")
        layer.batch = Batch(kind)
    session(interp).submit("glBegin", op)


def gl_end(interp, argv):
    A.nargs(argv, (0,), "")

    def op(layer):
        batch = layer.batch
        if batch is None:
            raise TclError("glEnd: no glBegin before it")
        layer.batch = None  # cleared first: an interrupted draw leaves the buffer usable
        prim, pos, col, nrm, edge = batch.arrays()
        if len(pos):
            pipeline().draw_arrays(layer, prim, pos, col, nrm, edge)
    session(interp).submit("glEnd", op)


def gl_vertex(interp, argv):
    if len(argv) < 2 or len(argv) > 5:
        raise TclError(f'wrong # args: should be "{argv[0]} position"')
    p = A.vertex(argv[1:])

    def op(layer):
        st = layer.state
        color = [st.index, 0.0, 0.0, 1.0] if st.index_mode else st.color.copy()
        if layer.batch is None:
            raise TclError("glVertex: outside glBegin/glEnd")
        layer.batch.add(p, color, st.normal.copy())
    session(interp).submit("glVertex", op)


def gl_color(interp, argv):
    A.nargs(argv, (1,), "value")
    S = session(interp)
    index_mode = S.layer().index_mode
    value = A.color_index(argv[1]) if index_mode else A.rgba(argv[1])

    def op(layer):
        _check_mode(layer, index_mode, "glColor")
        if index_mode:
            layer.state.index = value
        else:
            layer.state.color = np.array(value)
            layer.state.track_color(value)
    S.submit("glColor", op)


def gl_normal(interp, argv):
    if len(argv) not in (2, 4):
        raise TclError(f'wrong # args: should be "{argv[0]} {{nx ny nz}}"')
    n = np.array(A.numbers(argv[1:], 3, "a normal {nx ny nz}"))

    def op(layer):
        layer.state.normal = n
    session(interp).submit("glNormal", op)


def gl_rect(interp, argv):
    A.nargs(argv, (4,), "x y width height")
    x, y, w, h = (A.double(a) for a in argv[1:])

    def op(layer):
        st = layer.state
        batch = Batch("polygon")
        color = [st.index, 0.0, 0.0, 1.0] if st.index_mode else st.color.copy()
        for px, py in ((x, y), (x + w, y), (x + w, y + h), (x, y + h)):
            batch.add([px, py, 0.0, 1.0], color, st.normal.copy())
        prim, pos, col, nrm, edge = batch.arrays()
        pipeline().draw_arrays(layer, prim, pos, col, nrm, edge)
    session(interp).submit("glRect", op)


# --- clearing ------------------------------------------------------------------


def gl_clear_color(interp, argv):
    S = session(interp)
    index_mode = S.layer().index_mode
    opts = parse_options(argv, {"-color": A.STR_KIND}, 1)
    value = None
    if "-color" in opts:
        value = A.color_index(opts["-color"]) if index_mode else A.rgba(opts["-color"])

    def op(layer):
        st = layer.state
        if value is not None:
            _check_mode(layer, index_mode, "glClearColor")
            if index_mode:
                st.clear_index = value
            else:
                st.clear_color = np.array(value)
        fbo = layer.fbo
        fbo.depth_mask = False
        try:
            if layer.index_mode:
                idx = float(np.floor(st.clear_index) % layer.index_size)
                fbo.clear(idx, 0.0, 0.0, 1.0)
            else:
                c = st.clear_color
                alpha = c[3] if layer.channel_bits[3] else 1.0
                fbo.clear(c[0], c[1], c[2], alpha)
        finally:
            fbo.depth_mask = True
    S.submit("glClearColor", op)


def gl_clear_depth(interp, argv):
    A.nargs(argv, (0, 1), "?value?")
    value = None if len(argv) == 1 else min(1.0, max(0.0, A.double(argv[1])))

    def op(layer):
        if value is not None:
            layer.state.clear_depth = value
        if layer.depth_bits == 0:
            return
        fbo = layer.fbo
        fbo.color_mask = (False, False, False, False)
        try:
            fbo.clear(depth=layer.state.clear_depth)
        finally:
            fbo.color_mask = (True, True, True, True)
    session(interp).submit("glClearDepth", op)


# --- enables and simple state --------------------------------------------------


def _capability(word, command):
    word = CAPABILITY_ALIASES.get(word, word)
    cap = A.enum(word, CAPABILITIES, "capability", command)
    return cap


def gl_enable(interp, argv):
    A.nargs(argv, (1,), "cap")
    cap = _capability(argv[1], argv[0])
    enable = argv[0] == "glEnable"
    if enable and cap in UNSUPPORTED:
        raise TclError(f"{argv[0]} {cap}: {UNSUPPORTED[cap]} are not supported by the "
                       "emulated pipeline")

    def op(layer):
        st = layer.state
        if enable:
            st.enabled.add(cap)
            if cap == "color_material":
                st.track_color(st.color)
        else:
            st.enabled.discard(cap)
    session(interp).submit(argv[0], op)


def _setter(attr, names, command):
    def cmd(interp, argv):
        A.nargs(argv, (1,), "mode")
        value = A.enum(argv[1], names, "mode", command)

        def op(layer):
            setattr(layer.state, attr, value)
        session(interp).submit(command, op)
    return cmd


gl_cull_face = _setter("cull_face", FACES, "glCullFace")
gl_depth_func = _setter("depth_func", ("never", "less", "equal", "lequal", "greater",
                                       "notequal", "gequal", "always"), "glDepthFunc")
gl_front_face = _setter("front_face", ("cw", "ccw"), "glFrontFace")
gl_shade_model = _setter("shade_model", ("flat", "smooth"), "glShadeModel")


def gl_polygon_mode(interp, argv):
    A.nargs(argv, (2,), "face mode")
    face = A.enum(argv[1], FACES, "face", "glPolygonMode")
    mode = A.enum(argv[2], ("point", "line", "fill"), "mode", "glPolygonMode")

    def op(layer):
        for f in _faces(face):
            layer.state.polygon_mode[f] = mode
    session(interp).submit("glPolygonMode", op)


def _size_setter(attr, command, limit=255.0):
    def cmd(interp, argv):
        A.nargs(argv, (1,), "value")
        value = A.double(argv[1])
        if not value > 0:
            raise TclError(f"{command}: the size must be positive, not {argv[1]}")
        if value > limit:
            raise TclError(f"{command}: {argv[1]} is larger than the largest supported, {limit:g}")

        def op(layer):
            setattr(layer.state, attr, value)
        session(interp).submit(command, op)
    return cmd


gl_point_size = _size_setter("point_size", "glPointSize")
gl_line_width = _size_setter("line_width", "glLineWidth")


def gl_clip_plane(interp, argv):
    A.nargs(argv, (2,), "clipPlane plane")
    name = A.enum(argv[1], tuple(f"clip_plane{i}" for i in range(6)), "clip plane", "glClipPlane")
    plane = np.array(A.numbers([argv[2]], 4, "a plane {A B C D}"))

    def op(layer):
        # GL stores the plane in eye coordinates: p_eye = p (modelview)^-1
        mv = layer.state.modelview
        try:
            inv = np.linalg.inv(mv)
        except np.linalg.LinAlgError:
            raise TclError("glClipPlane: the modelview matrix is singular") from None
        layer.state.clip_planes[int(name[-1])] = plane @ inv
    session(interp).submit("glClipPlane", op)


def gl_viewport(interp, argv):
    A.nargs(argv, (0, 4), "?x y width height?")
    vals = [A.integer(a) for a in argv[1:]]
    if vals and (vals[2] < 0 or vals[3] < 0):
        raise TclError("glViewport: width and height must not be negative")

    def op(layer):
        layer.state.viewport = tuple(vals) if vals else (0, 0) + layer.size
    session(interp).submit("glViewport", op)


# --- matrices --------------------------------------------------------------------


def gl_matrix_mode(interp, argv):
    A.nargs(argv, (1,), "mode")
    mode = A.enum(argv[1], ("modelview", "projection", "texture"), "mode", "glMatrixMode")

    def op(layer):
        layer.state.matrix_mode = mode
    session(interp).submit("glMatrixMode", op)


def _matrix_op(command, build):
    """A command that multiplies the current matrix by build(argv)."""
    def cmd(interp, argv):
        m = build(argv)

        def op(layer):
            layer.state.matrix.multiply(m)
        session(interp).submit(command, op)
    return cmd


def _six(argv):
    A.nargs(argv, (6,), "left right bottom top near far")
    return [A.double(a) for a in argv[1:]]


def _matrix16(argv):
    A.nargs(argv, (1,), "matrix")
    return M.from_column_major(A.numbers([argv[1]], 16, "a matrix of 16 numbers"))


def _rotate(argv):
    o = parse_options(argv, {"-angle": DOUBLE, "-x": DOUBLE, "-y": DOUBLE, "-z": DOUBLE}, 1)
    return M.rotate(o.get("-angle", 0.0), o.get("-x", 0.0), o.get("-y", 0.0), o.get("-z", 1.0))


def _xyz(default):
    def build(argv):
        o = parse_options(argv, {"-x": DOUBLE, "-y": DOUBLE, "-z": DOUBLE}, 1)
        return o.get("-x", default), o.get("-y", default), o.get("-z", default)
    return build


gl_ortho = _matrix_op("glOrtho", lambda argv: M.ortho(*_six(argv)))
gl_frustum = _matrix_op("glFrustum", lambda argv: M.frustum(*_six(argv)))
gl_mult_matrix = _matrix_op("glMultMatrix", _matrix16)
gl_rotate = _matrix_op("glRotate", _rotate)
gl_scale = _matrix_op("glScale", lambda argv: M.scale(*_xyz(1.0)(argv)))
gl_translate = _matrix_op("glTranslate", lambda argv: M.translate(*_xyz(0.0)(argv)))


def gl_load_matrix(interp, argv):
    m = _matrix16(argv)

    def op(layer):
        layer.state.matrix.load(m)
    session(interp).submit("glLoadMatrix", op)


def gl_load_identity(interp, argv):
    A.nargs(argv, (0,), "")

    def op(layer):
        layer.state.matrix.load(np.eye(4))
    session(interp).submit("glLoadIdentity", op)


def gl_push_matrix(interp, argv):
    A.nargs(argv, (0,), "")
    session(interp).submit("glPushMatrix", lambda layer: layer.state.matrix.push())


def gl_pop_matrix(interp, argv):
    A.nargs(argv, (0,), "")
    session(interp).submit("glPopMatrix", lambda layer: layer.state.matrix.pop())


# --- raster position and pixels ------------------------------------------------------


def gl_raster_pos(interp, argv):
    A.nargs(argv, (2, 3, 4), "x y ?z? ?w?")
    vals = [A.double(a) for a in argv[1:]]
    p = np.array(vals + [0.0, 1.0][len(vals) - 2:])  # z defaults to 0, w to 1

    def op(layer):
        st = layer.state
        eye = st.modelview @ p
        clip = st.projection @ eye
        inside = bool(np.all(np.abs(clip[:3]) <= clip[3])) and clip[3] > 0
        for i in range(6):
            if st.is_on(f"clip_plane{i}") and st.clip_planes[i] @ eye < 0:
                inside = False
        st.raster_pos_valid = inside
        if inside:
            ndc = clip[:3] / clip[3]
            vx, vy, vw, vh = st.viewport
            st.raster_pos = np.array([vx + (ndc[0] + 1) * vw / 2, vy + (ndc[1] + 1) * vh / 2,
                                      (ndc[2] + 1) / 2, clip[3]])
            st.raster_color = np.array([st.index, 0, 0, 1]) if st.index_mode else st.color.copy()
    session(interp).submit("glRasterPos", op)


def gl_pixel_zoom(interp, argv):
    A.nargs(argv, (2,), "xfactor yfactor")
    zoom = (A.double(argv[1]), A.double(argv[2]))

    def op(layer):
        layer.state.pixel_zoom = zoom
    session(interp).submit("glPixelZoom", op)


PIXEL_STORE_BOOL = ("unpack_swap_bytes", "pack_swap_bytes", "unpack_lsb_first", "pack_lsb_first")
PIXEL_STORE_INT = ("unpack_row_length", "pack_row_length", "unpack_skip_rows", "pack_skip_rows",
                   "unpack_skip_pixels", "pack_skip_pixels", "unpack_alignment", "pack_alignment")


def gl_pixel_store(interp, argv):
    A.nargs(argv, (2,), "parameter value")
    name = A.enum(argv[1], PIXEL_STORE_BOOL + PIXEL_STORE_INT, "parameter", "glPixelStore")
    if name in PIXEL_STORE_BOOL:
        value = A.boolean(argv[2])
    else:
        value = A.integer(argv[2])
        if name.endswith("alignment") and value not in (1, 2, 4, 8):
            raise TclError(f"glPixelStore: {name} must be 1, 2, 4 or 8, not {value}")
        if value < 0:
            raise TclError(f"glPixelStore: {name} must not be negative")
    layer = session(interp).immediate("glPixelStore")
    layer.state.pixel_store[name] = value


# --- colormaps ------------------------------------------------------------------------


def _index_layer(interp, command):
    layer = session(interp).immediate(command)
    if not layer.index_mode:
        raise TclError(f"{command}: the active buffer is RGBA; the colormap exists only "
                       "in colour-index mode (-rgbmode 0)")
    return layer


def _byte(word):
    return int(min(255, max(0, round(A.double(word)))))


def gl_add_color(interp, argv):
    A.nargs(argv, (4,), "index red green blue")
    layer = _index_layer(interp, "glAddColor")
    index = A.integer(argv[1])
    if not 0 <= index < layer.index_size:
        raise TclError(f"glAddColor: index {index} is outside the colormap 0..{layer.index_size - 1}")
    layer.colormap[index] = [_byte(w) for w in argv[2:5]]
    _refresh(interp)


def gl_add_colors(interp, argv):
    from rqs.modules.datatypes import parse_colormap

    A.nargs(argv, (1,), "colormap")
    layer = _index_layer(interp, "glAddColors")
    colours = parse_colormap(argv[1])
    if len(colours) > layer.index_size:
        raise TclError(f"glAddColors: {len(colours)} colours do not fit the colormap of "
                       f"{layer.index_size} entries")
    if colours:
        layer.colormap[:len(colours)] = np.array(colours, dtype=np.uint8)
    _refresh(interp)


def _refresh(interp):
    raster = session(interp).current
    if raster is not None and raster.window is not None:
        raster.window.refresh()


# --- queries and synchronisation ---------------------------------------------------------


def gl_get_integer(interp, argv):
    A.nargs(argv, (1,), "parameter")
    names = ("red_bits", "green_bits", "blue_bits", "alpha_bits", "depth_bits", "index_bits")
    name = A.enum(argv[1], names, "parameter", "glGetInteger")
    layer = session(interp).immediate("glGetInteger")
    if name == "depth_bits":
        return layer.depth_bits
    if name == "index_bits":
        return layer.opts["-buffersize"] if layer.index_mode else 0
    if layer.index_mode:
        return 0
    return layer.channel_bits[names.index(name)]


def gl_flush(interp, argv):
    A.nargs(argv, (0,), "")
    S = session(interp)
    S.immediate(argv[0])
    if argv[0] == "glFinish":
        from rqs.gl.session import context

        context().finish()
    _refresh(interp)


def gl_swap(interp, argv):
    A.nargs(argv, (0,), "")
    S = session(interp)
    S.immediate("glSwap")
    for layer in S.raster().layers.values():
        layer.swap()
    _refresh(interp)


# --- display lists ---------------------------------------------------------------------


def _list_id(word, command):
    n = A.integer(word)
    if n <= 0:
        raise TclError(f"{command}: display list ids are positive integers, not {n}")
    return n


def gl_new_list(interp, argv):
    A.nargs(argv, (2,), "listID mode")
    list_id = _list_id(argv[1], "glNewList")
    mode = A.enum(argv[2], ("compile", "compile_and_execute"), "mode", "glNewList")
    S = session(interp)
    S.immediate("glNewList")
    raster = S.raster()
    if raster.compiling is not None:
        raise TclError(f"glNewList: list {raster.compiling[0]} is still being compiled "
                       "(glEndList first)")
    raster.compiling = (list_id, mode, [])


def gl_end_list(interp, argv):
    A.nargs(argv, (0,), "")
    raster = session(interp).raster()
    if raster.compiling is None:
        raise TclError("glEndList: no glNewList before it")
    list_id, mode, ops = raster.compiling
    raster.compiling = None
    raster.lists[list_id] = ops


def gl_call_list(interp, argv):
    A.nargs(argv, (1,), "listNumber")
    list_id = A.integer(argv[1])
    S = session(interp)
    S.submit("glCallList", lambda layer: S.call_list(layer.raster, list_id))


def gl_is_list(interp, argv):
    A.nargs(argv, (1,), "listID")
    list_id = A.integer(argv[1])
    return 1 if list_id in session(interp).raster().lists else 0


def gl_delete_lists(interp, argv):
    A.nargs(argv, (2,), "start range")
    start, count = A.integer(argv[1]), A.integer(argv[2])
    if count < 0:
        raise TclError("glDeleteLists: range must not be negative")
    lists = session(interp).raster().lists
    # the lists that exist, not every id of a range that may be 2**63 long
    for list_id in [k for k in lists if start <= k < start + count]:
        del lists[list_id]


COMMANDS = {
    "glBegin": gl_begin, "glEnd": gl_end, "glVertex": gl_vertex, "glColor": gl_color,
    "glNormal": gl_normal, "glRect": gl_rect, "glClearColor": gl_clear_color,
    "glClearDepth": gl_clear_depth, "glEnable": gl_enable, "glDisable": gl_enable,
    "glCullFace": gl_cull_face, "glDepthFunc": gl_depth_func, "glFrontFace": gl_front_face,
    "glShadeModel": gl_shade_model, "glPolygonMode": gl_polygon_mode,
    "glPointSize": gl_point_size, "glLineWidth": gl_line_width, "glClipPlane": gl_clip_plane,
    "glViewport": gl_viewport, "glMatrixMode": gl_matrix_mode, "glOrtho": gl_ortho,
    "glFrustum": gl_frustum, "glMultMatrix": gl_mult_matrix, "glLoadMatrix": gl_load_matrix,
    "glLoadIdentity": gl_load_identity, "glRotate": gl_rotate, "glScale": gl_scale,
    "glTranslate": gl_translate, "glPushMatrix": gl_push_matrix, "glPopMatrix": gl_pop_matrix,
    "glRasterPos": gl_raster_pos, "glPixelZoom": gl_pixel_zoom, "glPixelStore": gl_pixel_store,
    "glAddColor": gl_add_color, "glAddColors": gl_add_colors, "glGetInteger": gl_get_integer,
    "glFlush": gl_flush, "glFinish": gl_flush, "glSwap": gl_swap, "glNewList": gl_new_list,
    "glEndList": gl_end_list, "glCallList": gl_call_list, "glIsList": gl_is_list,
    "glDeleteLists": gl_delete_lists,
}
