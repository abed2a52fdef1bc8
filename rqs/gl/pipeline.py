"""Drawing with the emulated fixed-function pipeline.

`Pipeline` holds the compiled programs of the one context.  `draw` takes a
Buffers object (vertex buffers already on the GPU) and a layer, turns the
layer's GLState into uniforms and moderngl settings, and draws, in one pass
when both faces are filled and in one pass per polygon mode otherwise.
"""

import numpy as np

from rqs.gl import shaders

DEPTH_FUNCS = {"never": "0", "less": "<", "equal": "==", "lequal": "<=", "greater": ">",
               "notequal": "!=", "gequal": ">=", "always": "1"}
GL_CLIP_DISTANCE0 = 0x3000
FOG_DENSITY = 1.0


class Buffers:
    """Vertex data on the GPU for one draw (or many: glMesh keeps these).

    prim: "points", "lines" or "triangles".  pos has 3 or 4 floats a vertex;
    color (4 floats), normal (3) and edge (1: the edge from this vertex to
    the next in its triangle is a polygon boundary) are optional.
    """

    def __init__(self, ctx, prim, pos, color=None, normal=None, edge=None, index=None):
        self.ctx = ctx
        self.prim = prim
        self.pos_size = pos.shape[1]
        self.count = len(index) if index is not None else len(pos)
        self.vbo = {"in_pos": ctx.buffer(np.ascontiguousarray(pos, dtype="f4"))}
        if color is not None:
            self.vbo["in_color"] = ctx.buffer(np.ascontiguousarray(color, dtype="f4"))
        if normal is not None:
            self.vbo["in_normal"] = ctx.buffer(np.ascontiguousarray(normal, dtype="f4"))
        if edge is not None:
            self.vbo["in_edge"] = ctx.buffer(np.ascontiguousarray(edge, dtype="f4"))
        self.ibo = None if index is None else ctx.buffer(np.ascontiguousarray(index, dtype="u4"))
        self.vaos = {}

    def vao(self, key, program):
        vao = self.vaos.get(key)
        if vao is None:
            sizes = {"in_pos": f"{self.pos_size}f", "in_color": "4f", "in_normal": "3f", "in_edge": "1f"}
            content = [(buf, sizes[name], name) for name, buf in self.vbo.items() if name in program]
            vao = self.ctx.vertex_array(program, content, index_buffer=self.ibo,
                                        index_element_size=4)
            self.vaos[key] = vao
        return vao

    def release(self):
        for vao in self.vaos.values():
            vao.release()
        for buf in self.vbo.values():
            buf.release()
        if self.ibo is not None:
            self.ibo.release()
        self.vaos, self.vbo, self.ibo = {}, {}, None


def _write(prog, name, value, dtype="f4"):
    if name in prog:
        uniform = prog[name]
        data = np.ascontiguousarray(value, dtype=dtype)
        if data.size > uniform.dimension * uniform.array_length:
            # the compiler trims arrays to the elements the shader reads
            data = data.reshape(-1, uniform.dimension)[:uniform.array_length]
        uniform.write(data.tobytes())


def _set(prog, name, value):
    if name in prog:
        prog[name].value = value


class Pipeline:
    """Compiled programs and the draw routine of one moderngl context."""

    def __init__(self, ctx):
        self.ctx = ctx
        self.programs = {}
        self.image_program = None

    def features(self, layer, buffers, gs):
        st = layer.state
        lighting = st.is_on("lighting")
        lights = ()
        if lighting:
            lights = tuple((i, bool(lt.position[3] != 0), lt.spot_cutoff != 180.0)
                           for i, lt in enumerate(st.lights) if st.is_on(f"light{i}"))
        tracking = lighting and st.is_on("color_material") and not st.index_mode
        face = st.color_material_face
        return shaders.Features(
            gs=gs, index_mode=st.index_mode, lights=lights, lighting=lighting,
            two_side=lighting and st.two_side, local_viewer=lighting and st.local_viewer,
            normalize=lighting and st.is_on("normalize"),
            cm_mode=st.color_material_mode if tracking else None,
            cm_faces=(face != "back", face != "front") if tracking else (False, False),
            flat=st.shade_model == "flat", fog=st.is_on("fog"),
            nclip=sum(st.is_on(f"clip_plane{i}") for i in range(6)),
            color_attr="in_color" in buffers.vbo,
            normal_attr=lighting and "in_normal" in buffers.vbo,
            edge_attr=gs is not None and "in_edge" in buffers.vbo,
            no_alpha=layer.channel_bits[3] == 0)

    def program(self, features):
        prog = self.programs.get(features)
        if prog is None:
            gs = shaders.geometry_source(features) if features.gs else None
            prog = self.ctx.program(vertex_shader=shaders.vertex_source(features),
                                    geometry_shader=gs,
                                    fragment_shader=shaders.fragment_source(features))
            self.programs[features] = prog
        return prog

    # --- state to uniforms -------------------------------------------------

    def _uniforms(self, prog, layer, color, normal):
        st = layer.state
        mv = st.modelview
        _write(prog, "u_mv", mv.T)
        _write(prog, "u_proj", st.projection.T)
        if "u_nmat" in prog:
            try:
                nmat = np.linalg.inv(mv[:3, :3]).T
            except np.linalg.LinAlgError:
                nmat = np.linalg.pinv(mv[:3, :3]).T
            _write(prog, "u_nmat", nmat.T)
        _write(prog, "u_color", color)
        _write(prog, "u_normal", normal)
        if "u_ld" in prog or "u_la" in prog:
            lights = st.lights
            _write(prog, "u_la", [lt.ambient for lt in lights])
            _write(prog, "u_ld", [lt.diffuse for lt in lights])
            _write(prog, "u_ls", [lt.specular for lt in lights])
            _write(prog, "u_lpos", [lt.position for lt in lights])
            _write(prog, "u_ldir", [lt.spot_direction for lt in lights])
            _write(prog, "u_lexp", [lt.spot_exponent for lt in lights])
            _write(prog, "u_lcut", [lt.spot_cutoff for lt in lights])
            _write(prog, "u_latt", [[lt.constant_attenuation, lt.linear_attenuation,
                                     lt.quadratic_attenuation] for lt in lights])
            mats = [st.materials["front"], st.materials["back"]]
            _write(prog, "u_ma", [m.ambient for m in mats])
            _write(prog, "u_md", [m.diffuse for m in mats])
            _write(prog, "u_ms", [m.specular for m in mats])
            _write(prog, "u_me", [m.emission for m in mats])
            _write(prog, "u_mshin", [m.shininess for m in mats])
            _write(prog, "u_mindex", [m.color_indexes for m in mats])
            _write(prog, "u_model_ambient", st.model_ambient)
        planes = [st.clip_planes[i] for i in range(6) if st.is_on(f"clip_plane{i}")]
        if planes:
            _write(prog, "u_clip", planes)
        _set(prog, "u_index_size", float(layer.index_size))
        _set(prog, "u_fog_density", FOG_DENSITY)
        _write(prog, "u_fog_color", [0.0, 0.0, 0.0, 0.0])
        _set(prog, "u_ccw", st.front_face == "ccw")
        _set(prog, "u_point_size", float(st.point_size))

    def _fixed_settings(self, layer, nclip):
        import moderngl

        ctx, st = self.ctx, layer.state
        layer.fbo.use()
        ctx.viewport = st.viewport
        ctx.disable(moderngl.BLEND)
        if st.is_on("depth_test") and layer.depth_bits > 0:
            ctx.enable(moderngl.DEPTH_TEST)
            ctx.depth_func = DEPTH_FUNCS[st.depth_func]
        else:
            ctx.disable(moderngl.DEPTH_TEST)
        ctx.front_face = st.front_face
        ctx.line_width = float(st.line_width)
        ctx.point_size = float(st.point_size)
        # enabled clip planes are packed into distances 0..nclip-1
        for i in range(6):
            if i < nclip:
                ctx.enable_direct(GL_CLIP_DISTANCE0 + i)
            else:
                ctx.disable_direct(GL_CLIP_DISTANCE0 + i)

    # --- drawing -----------------------------------------------------------

    def draw(self, layer, buffers, color=None, normal=None):
        """Draw `buffers` into `layer` with its current state."""
        import moderngl

        st = layer.state
        if color is None:
            color = [st.index, 0.0, 0.0, 1.0] if st.index_mode else st.color
        if normal is None:
            normal = st.normal
        nclip = sum(st.is_on(f"clip_plane{i}") for i in range(6))
        self._fixed_settings(layer, nclip)
        ctx = self.ctx
        mode = {"points": moderngl.POINTS, "lines": moderngl.LINES,
                "triangles": moderngl.TRIANGLES}[buffers.prim]
        if buffers.prim != "triangles":
            ctx.disable(moderngl.CULL_FACE)
            self._run(layer, buffers, None, mode, color, normal)
            return
        culled = set()
        if st.is_on("cull_face"):
            culled = {"front", "back"} if st.cull_face == "front_and_back" else {st.cull_face}
        groups = {}
        for side in ("front", "back"):
            if side not in culled:
                groups.setdefault(st.polygon_mode[side], set()).add(side)
        for pmode, sides in groups.items():
            if pmode == "fill":
                if len(sides) == 2:
                    ctx.disable(moderngl.CULL_FACE)
                else:
                    ctx.enable(moderngl.CULL_FACE)
                    ctx.cull_face = "back" if "front" in sides else "front"
                self._run(layer, buffers, None, mode, color, normal)
            else:
                ctx.disable(moderngl.CULL_FACE)
                self._run(layer, buffers, pmode, mode, color, normal, sides)

    def _run(self, layer, buffers, gs, mode, color, normal, sides=()):
        import moderngl

        features = self.features(layer, buffers, gs)
        prog = self.program(features)
        self._uniforms(prog, layer, color, normal)
        if gs:
            _set(prog, "u_draw_front", "front" in sides)
            _set(prog, "u_draw_back", "back" in sides)
        if gs == "point":
            self.ctx.enable(moderngl.PROGRAM_POINT_SIZE)
        else:
            self.ctx.disable(moderngl.PROGRAM_POINT_SIZE)
        vao = buffers.vao(features, prog)
        vao.render(mode, vertices=buffers.count)

    def draw_arrays(self, layer, prim, pos, color=None, normal=None, edge=None):
        """Upload, draw and release: for immediate mode and one-off drawings."""
        if len(pos) == 0:
            return
        buffers = Buffers(self.ctx, prim, pos, color, normal, edge)
        try:
            self.draw(layer, buffers)
        finally:
            buffers.release()

    # --- pixels ------------------------------------------------------------

    def draw_pixels(self, layer, pixels, x, y, z, zoom):
        """glDrawPixels: `pixels` (h, w, 4) float RGBA or (h, w) indices, bottom row first."""
        import moderngl

        ctx, st = self.ctx, layer.state
        if self.image_program is None:
            self.image_program = ctx.program(vertex_shader=shaders.IMAGE_VERTEX,
                                             fragment_shader=shaders.IMAGE_FRAGMENT)
        prog = self.image_program
        h, w = pixels.shape[:2]
        comps = 1 if pixels.ndim == 2 else pixels.shape[2]
        tex = ctx.texture((w, h), comps, np.ascontiguousarray(pixels, dtype="f4").tobytes(), dtype="f4")
        tex.filter = (moderngl.NEAREST, moderngl.NEAREST)
        fw, fh = layer.size
        x0, y0 = x, y
        x1, y1 = x + w * zoom[0], y + h * zoom[1]
        corners = np.array([[x0, y0, 0, 0], [x1, y0, 1, 0], [x0, y1, 0, 1], [x1, y1, 1, 1]], dtype="f4")
        corners[:, 0] = corners[:, 0] / fw * 2 - 1
        corners[:, 1] = corners[:, 1] / fh * 2 - 1
        vbo = ctx.buffer(corners.tobytes())
        vao = ctx.vertex_array(prog, [(vbo, "2f 2f", "in_xy", "in_uv")])
        try:
            layer.fbo.use()
            ctx.viewport = (0, 0, fw, fh)
            ctx.disable(moderngl.CULL_FACE)
            for i in range(6):
                ctx.disable_direct(GL_CLIP_DISTANCE0 + i)
            if st.is_on("depth_test") and layer.depth_bits > 0:
                ctx.enable(moderngl.DEPTH_TEST)
                ctx.depth_func = DEPTH_FUNCS[st.depth_func]
            else:
                ctx.disable(moderngl.DEPTH_TEST)
            prog["u_z"].value = float(2.0 * z - 1.0)
            prog["u_index_mode"].value = st.index_mode
            prog["u_index_size"].value = float(layer.index_size)
            tex.use(0)
            prog["u_image"].value = 0
            vao.render(moderngl.TRIANGLE_STRIP)
        finally:
            vao.release()
            vbo.release()
            tex.release()
