"""GLSL for the emulated fixed-function pipeline, specialised per state.

The vertex shader does what OpenGL 1.x does per vertex: modelview and
projection transforms, the lighting equation of the GL 1.x specification
(sec. 2.13: RGBA and colour-index forms, up to 8 lights, two-sided, local
viewer, colour material, attenuation, spotlights), eye-space clip planes
and the fog distance.  The fragment shader picks the front or back colour,
applies fog and writes RGBA or a colour index.

Polygon modes point and line run through a geometry shader that decides
facing from the window-space winding (as GL does), drops the faces this
pass does not draw and emits only the polygon's boundary edges (edge flags)
or vertices.

A `Features` key names the parts of the state that change the code (which
lights are on and of what kind, two-sided lighting, flat shading, clip
planes, ...); `sources(key)` writes shaders with only those parts, so a
plain lit mesh runs a shader as short as a hand-written one.  Light and
material values stay uniforms.
"""

from collections import namedtuple

Features = namedtuple("Features", [
    "gs",            # None, "line" or "point": the polygon-mode geometry shader
    "index_mode",    # colour-index buffer
    "lights",        # () when lighting is off, else ((i, positional, spot), ...)
    "lighting",      # lighting enabled
    "two_side",      # two-sided lighting (with lighting on)
    "local_viewer",
    "normalize",
    "cm_mode",       # colour material: None or ambient/diffuse/ambient_and_diffuse/...
    "cm_faces",      # (front tracks, back tracks)
    "flat",          # flat shading
    "fog",
    "nclip",         # number of enabled clip planes (packed in order)
    "color_attr",    # per-vertex colours
    "normal_attr",   # per-vertex normals
    "edge_attr",     # per-vertex edge flags
    "no_alpha",      # buffer without alpha bits: alpha reads as 1
])


def _light_code(i, positional, spot, index_mode, side):
    """GLSL adding light i's contribution for one side (n already oriented)."""
    lines = []
    if positional:
        lines += [
            f"    {{ vec3 d = u_lpos[{i}].xyz / u_lpos[{i}].w - eye; float dist = length(d);",
            "      vec3 vp = d / dist;",
            f"      float k = 1.0 / (u_latt[{i}].x + u_latt[{i}].y * dist + u_latt[{i}].z * dist * dist);",
        ]
    else:
        lines += [f"    {{ vec3 vp = normalize(u_lpos[{i}].xyz); float k = 1.0;"]
    if spot:
        lines += [
            f"      float cs = dot(-vp, normalize(u_ldir[{i}]));",
            f"      k *= cs >= cos(radians(u_lcut[{i}])) ? powz(cs, u_lexp[{i}]) : 0.0;",
        ]
    lines += ["      float ndl = dot(n, vp);"]
    if index_mode:
        lines += [
            "      if (ndl > 0.0) {",
            f"        d_sum += k * dot(u_ld[{i}].rgb, LUM) * ndl;",
            f"        s_sum += k * dot(u_ls[{i}].rgb, LUM) * powz(dot(n, normalize(vp + to_eye)), u_mshin[{side}]);",
            "      } }",
        ]
    else:
        lines += [
            f"      vec3 t = ma.rgb * u_la[{i}].rgb;",
            "      if (ndl > 0.0) {",
            f"        t += ndl * md.rgb * u_ld[{i}].rgb;",
            f"        t += powz(dot(n, normalize(vp + to_eye)), u_mshin[{side}]) * ms.rgb * u_ls[{i}].rgb;",
            "      }",
            "      c += k * t; }",
        ]
    return "\n".join(lines)


def _shade_function(f, side):
    """GLSL function shade<side>(n, eye, col) for the lights in f."""
    name = "shade_front" if side == 0 else "shade_back"
    out = []
    if f.index_mode:
        out.append(f"vec4 {name}(vec3 n, vec3 eye, vec4 col) {{")
        out.append("    const vec3 LUM = vec3(0.30, 0.59, 0.11);")
        out.append("    float d_sum = 0.0, s_sum = 0.0;")
    else:
        out.append(f"vec4 {name}(vec3 n, vec3 eye, vec4 col) {{")
        out.append(f"    vec4 ma = u_ma[{side}], md = u_md[{side}], ms = u_ms[{side}], me = u_me[{side}];")
        if f.cm_mode and f.cm_faces[side]:
            targets = {"ambient": "ma", "diffuse": "md", "ambient_and_diffuse": "ma = md",
                       "specular": "ms", "emission": "me"}[f.cm_mode]
            out.append(f"    {targets} = col;")
        out.append("    vec3 c = me.rgb + ma.rgb * u_model_ambient.rgb;")
    out.append("    vec3 to_eye = " + ("normalize(-eye);" if f.local_viewer else "vec3(0.0, 0.0, 1.0);"))
    for i, positional, spot in f.lights:
        out.append(_light_code(i, positional, spot, f.index_mode, side))
    if f.index_mode:
        out += [
            f"    vec3 idx = u_mindex[{side}];",
            "    float sp = min(s_sum, 1.0);",
            "    float v = idx.x + d_sum * (1.0 - sp) * (idx.y - idx.x) + sp * (idx.z - idx.x);",
            "    return vec4(min(v, idx.z), 0.0, 0.0, 1.0);",
        ]
    else:
        out.append("    return vec4(clamp(c, 0.0, 1.0), clamp(md.a, 0.0, 1.0));")
    out.append("}")
    return "\n".join(out)


UNIFORMS = """
uniform mat4 u_mv;
uniform mat4 u_proj;
uniform mat3 u_nmat;
uniform vec4 u_color;
uniform vec3 u_normal;
uniform vec4 u_la[8];
uniform vec4 u_ld[8];
uniform vec4 u_ls[8];
uniform vec4 u_lpos[8];
uniform vec3 u_ldir[8];
uniform float u_lexp[8];
uniform float u_lcut[8];
uniform vec3 u_latt[8];
uniform vec4 u_ma[2];
uniform vec4 u_md[2];
uniform vec4 u_ms[2];
uniform vec4 u_me[2];
uniform float u_mshin[2];
uniform vec3 u_mindex[2];
uniform vec4 u_model_ambient;
"""


def _defines(f):
    out = ["#version 330"]
    if f.flat:
        out.append("#define QUAL flat")
    else:
        out.append("#define QUAL")
    return "\n".join(out) + "\n"


def vertex_source(f):
    two = f.lighting and f.two_side
    src = [_defines(f), UNIFORMS]
    if f.nclip:
        src.append(f"uniform vec4 u_clip[{f.nclip}];")
        src.append(f"out float gl_ClipDistance[{f.nclip}];")
    src.append("in vec4 in_pos;")
    if f.color_attr:
        src.append("in vec4 in_color;")
    if f.normal_attr:
        src.append("in vec3 in_normal;")
    if f.gs:
        src.append("in float in_edge;" if f.edge_attr else "")
        src.append("out float v_edge;")
    src.append("QUAL out vec4 c_front;")
    if two:
        src.append("QUAL out vec4 c_back;")
    if f.fog:
        src.append("out float v_fogz;")
    src.append("""
float powz(float x, float e) {
    // GL's x^0 is 1 even at x = 0, where GLSL's pow is undefined
    return e == 0.0 ? 1.0 : pow(max(x, 0.0), e);
}""")
    if f.lighting:
        src.append(_shade_function(f, 0))
        if two:
            src.append(_shade_function(f, 1))
    body = ["void main() {",
            "    vec4 eye4 = u_mv * in_pos;",
            "    gl_Position = u_proj * eye4;"]
    for k in range(f.nclip):
        body.append(f"    gl_ClipDistance[{k}] = dot(u_clip[{k}], eye4);")
    body.append("    vec4 col = " + ("in_color;" if f.color_attr else "u_color;"))
    if f.gs:
        body.append("    v_edge = " + ("in_edge;" if f.edge_attr else "1.0;"))
    if f.fog or f.lighting:
        body.append("    vec3 eye = eye4.xyz / eye4.w;")
    if f.fog:
        body.append("    v_fogz = abs(eye.z);")
    if f.lighting:
        body.append("    vec3 n = u_nmat * " + ("in_normal;" if f.normal_attr else "u_normal;"))
        if f.normalize:
            body.append("    n = normalize(n);")
        body.append("    c_front = shade_front(n, eye, col);")
        if two:
            body.append("    c_back = shade_back(-n, eye, col);")
    else:
        body.append("    c_front = col;")
    body.append("}")
    return "\n".join(src + body)


def fragment_source(f):
    two = f.lighting and f.two_side
    src = [_defines(f), "uniform float u_index_size;", "uniform vec4 u_fog_color;",
           "uniform float u_fog_density;"]
    prefix = "g_" if f.gs else ""
    src.append(f"QUAL in vec4 {prefix}c_front;")
    if two:
        src.append(f"QUAL in vec4 {prefix}c_back;")
    if f.fog:
        src.append(f"in float {prefix}v_fogz;")
    if f.gs:
        src.append("flat in float g_facing;")
    src.append("out vec4 frag;")
    body = ["void main() {"]
    if two:
        facing = "g_facing > 0.5" if f.gs else "gl_FrontFacing"
        body.append(f"    vec4 c = ({facing}) ? {prefix}c_front : {prefix}c_back;")
    else:
        body.append(f"    vec4 c = {prefix}c_front;")
    if f.fog and not f.index_mode:
        # GL's initial fog: GL_EXP, density 1, colour (0,0,0,0); the fog index 0
        # leaves colour indices unchanged
        body.append(f"    float fog = clamp(exp(-u_fog_density * {prefix}v_fogz), 0.0, 1.0);")
        body.append("    c.rgb = fog * c.rgb + (1.0 - fog) * u_fog_color.rgb;")
    if f.index_mode:
        # GL keeps the integer part of the fixed-point index, masked to the buffer size
        body.append("    frag = vec4(mod(floor(c.r + 1.0 / 512.0), u_index_size), 0.0, 0.0, 1.0);")
    else:
        body.append("    frag = clamp(c, 0.0, 1.0);")
        if f.no_alpha:
            body.append("    frag.a = 1.0;")
    body.append("}")
    return "\n".join(src + body)


def geometry_source(f):
    two = f.lighting and f.two_side
    prim = "line_strip" if f.gs == "line" else "points"
    src = [_defines(f), "layout(triangles) in;", f"layout({prim}, max_vertices = 6) out;",
           "uniform bool u_ccw;", "uniform bool u_draw_front;", "uniform bool u_draw_back;",
           "uniform float u_point_size;"]
    if f.nclip:
        src.append("in gl_PerVertex { vec4 gl_Position; float gl_ClipDistance[%d]; } gl_in[];"
                   % f.nclip)
        src.append(f"out float gl_ClipDistance[{f.nclip}];")
    varyings = [("vec4", "c_front", True)]
    if two:
        varyings.append(("vec4", "c_back", True))
    if f.fog:
        varyings.append(("float", "v_fogz", False))
    for typ, name, qual in varyings:
        q = "QUAL " if qual else ""
        src.append(f"{q}in {typ} {name}[];")
        src.append(f"{q}out {typ} g_{name};")
    src += ["in float v_edge[];", "flat out float g_facing;"]
    put = ["void put(int i, float facing) {",
           "    gl_Position = gl_in[i].gl_Position;"]
    if f.gs == "point":
        put.append("    gl_PointSize = u_point_size;")
    for k in range(f.nclip):
        put.append(f"    gl_ClipDistance[{k}] = gl_in[i].gl_ClipDistance[{k}];")
    for _typ, name, qual in varyings:
        # a flat polygon takes its provoking (last) vertex's colour on every edge
        idx = "2" if (qual and f.flat) else "i"
        put.append(f"    g_{name} = {name}[{idx}];")
    put += ["    g_facing = facing;", "    EmitVertex();", "}"]
    main = """
void main() {
    vec2 w[3];
    for (int i = 0; i < 3; i++) w[i] = gl_in[i].gl_Position.xy / gl_in[i].gl_Position.w;
    float area = (w[0].x * w[1].y - w[1].x * w[0].y) + (w[1].x * w[2].y - w[2].x * w[1].y)
               + (w[2].x * w[0].y - w[0].x * w[2].y);
    bool front = u_ccw ? area > 0.0 : area < 0.0;
    if (front ? !u_draw_front : !u_draw_back) return;
    float facing = front ? 1.0 : 0.0;
    for (int i = 0; i < 3; i++) {
        if (v_edge[i] > 0.5) {
            put(i, facing);
            %s
            EndPrimitive();
        }
    }
}""" % ("put((i + 1) % 3, facing);" if f.gs == "line" else "")
    return "\n".join(src + put) + main


# glDrawPixels (glImage put, glVolumeSlice): a window-aligned textured quad.
IMAGE_VERTEX = """
#version 330
uniform float u_z;
in vec2 in_xy;
in vec2 in_uv;
out vec2 v_uv;
void main() {
    gl_Position = vec4(in_xy, u_z, 1.0);
    v_uv = in_uv;
}
"""

IMAGE_FRAGMENT = """
#version 330
uniform sampler2D u_image;
uniform bool u_index_mode;
uniform float u_index_size;
in vec2 v_uv;
out vec4 frag;
void main() {
    vec4 c = texture(u_image, v_uv);
    if (u_index_mode) frag = vec4(mod(floor(c.r + 1.0 / 512.0), u_index_size), 0.0, 0.0, 1.0);
    else frag = c;
}
"""
