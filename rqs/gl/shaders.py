"""GLSL for the emulated fixed-function pipeline.

The vertex shader does what OpenGL 1.x does per vertex: modelview and
projection transforms, the lighting equation of the GL 1.x specification
(sec. 2.13, RGBA and colour-index forms, up to 8 lights, two-sided, local
viewer, colour material, attenuation, spotlights), eye-space clip planes
and the fog distance.  The fragment shader picks the front or back colour,
smooth or flat, applies fog, and writes RGBA or a colour index.

Polygon modes point and line run through a geometry shader that decides
facing from the window-space winding (as GL does), drops culled faces and
emits only the polygon's boundary edges (edge flags) or vertices.
"""

VERTEX = """
#version 330
uniform mat4 u_mv;
uniform mat4 u_proj;
uniform mat3 u_nmat;
uniform bool u_lighting;
uniform bool u_index_mode;
uniform bool u_normalize;
uniform bool u_local_viewer;
uniform bool u_two_side;
uniform bool u_color_attr;
uniform bool u_normal_attr;
uniform bool u_edge_attr;
uniform vec4 u_color;
uniform vec3 u_normal;
uniform float u_point_size;

uniform bool u_lon[8];
uniform vec4 u_la[8];
uniform vec4 u_ld[8];
uniform vec4 u_ls[8];
uniform vec4 u_lpos[8];
uniform vec3 u_ldir[8];
uniform float u_lexp[8];
uniform float u_lcut[8];
uniform vec3 u_latt[8];

// materials: index 0 front, 1 back
uniform vec4 u_ma[2];
uniform vec4 u_md[2];
uniform vec4 u_ms[2];
uniform vec4 u_me[2];
uniform float u_mshin[2];
uniform vec3 u_mindex[2];
uniform vec4 u_model_ambient;
uniform int u_cm_mode;      // -1 off, 0 ambient, 1 diffuse, 2 both, 3 specular, 4 emission
uniform bvec2 u_cm_face;    // which faces track the colour
uniform vec4 u_clip[6];
uniform bool u_clip_on[6];

in vec4 in_pos;
in vec4 in_color;
in vec3 in_normal;
in float in_edge;

out vec4 v_front;
out vec4 v_back;
flat out vec4 f_front;
flat out vec4 f_back;
out float v_fogz;
out float v_edge;
out float gl_ClipDistance[6];

float powz(float x, float e) {
    // GL's (x)^0 is 1 even at x = 0, where GLSL's pow is undefined
    return e == 0.0 ? 1.0 : pow(max(x, 0.0), e);
}

vec4 shade_rgba(vec3 n, vec3 eye, int m, vec4 col) {
    vec4 ma = u_ma[m], md = u_md[m], ms = u_ms[m], me = u_me[m];
    if (u_cm_mode >= 0 && u_cm_face[m]) {
        if (u_cm_mode == 0 || u_cm_mode == 2) ma = col;
        if (u_cm_mode == 1 || u_cm_mode == 2) md = col;
        if (u_cm_mode == 3) ms = col;
        if (u_cm_mode == 4) me = col;
    }
    vec3 c = me.rgb + ma.rgb * u_model_ambient.rgb;
    vec3 to_eye = u_local_viewer ? normalize(-eye) : vec3(0.0, 0.0, 1.0);
    for (int i = 0; i < 8; i++) {
        if (!u_lon[i]) continue;
        vec4 p = u_lpos[i];
        vec3 vp;
        float att = 1.0;
        if (p.w != 0.0) {
            vec3 d = p.xyz / p.w - eye;
            float dist = length(d);
            vp = d / dist;
            att = 1.0 / (u_latt[i].x + u_latt[i].y * dist + u_latt[i].z * dist * dist);
        } else {
            vp = normalize(p.xyz);
        }
        float spot = 1.0;
        if (u_lcut[i] != 180.0) {
            float cs = dot(-vp, normalize(u_ldir[i]));
            spot = cs >= cos(radians(u_lcut[i])) ? powz(cs, u_lexp[i]) : 0.0;
        }
        vec3 contrib = ma.rgb * u_la[i].rgb;
        float ndl = dot(n, vp);
        if (ndl > 0.0) {
            contrib += ndl * md.rgb * u_ld[i].rgb;
            float ndh = dot(n, normalize(vp + to_eye));
            contrib += powz(ndh, u_mshin[m]) * ms.rgb * u_ls[i].rgb;
        }
        c += att * spot * contrib;
    }
    return vec4(clamp(c, 0.0, 1.0), clamp(md.a, 0.0, 1.0));
}

float shade_index(vec3 n, vec3 eye, int m) {
    const vec3 lum = vec3(0.30, 0.59, 0.11);
    vec3 to_eye = u_local_viewer ? normalize(-eye) : vec3(0.0, 0.0, 1.0);
    float d = 0.0, s = 0.0;
    for (int i = 0; i < 8; i++) {
        if (!u_lon[i]) continue;
        vec4 p = u_lpos[i];
        vec3 vp;
        float att = 1.0;
        if (p.w != 0.0) {
            vec3 dd = p.xyz / p.w - eye;
            float dist = length(dd);
            vp = dd / dist;
            att = 1.0 / (u_latt[i].x + u_latt[i].y * dist + u_latt[i].z * dist * dist);
        } else {
            vp = normalize(p.xyz);
        }
        float spot = 1.0;
        if (u_lcut[i] != 180.0) {
            float cs = dot(-vp, normalize(u_ldir[i]));
            spot = cs >= cos(radians(u_lcut[i])) ? powz(cs, u_lexp[i]) : 0.0;
        }
        float ndl = dot(n, vp);
        if (ndl > 0.0) {
            d += att * spot * dot(u_ld[i].rgb, lum) * ndl;
            float ndh = dot(n, normalize(vp + to_eye));
            s += att * spot * dot(u_ls[i].rgb, lum) * powz(ndh, u_mshin[m]);
        }
    }
    vec3 idx = u_mindex[m];   // ambient, diffuse, specular indices
    float sp = min(s, 1.0);
    float value = idx.x + d * (1.0 - sp) * (idx.y - idx.x) + sp * (idx.z - idx.x);
    return min(value, idx.z);
}

void main() {
    vec4 eye4 = u_mv * in_pos;
    gl_Position = u_proj * eye4;
    gl_PointSize = u_point_size;
    // Mesa clips by every distance written, enabled or not: give disabled planes 1
    for (int i = 0; i < 6; i++) gl_ClipDistance[i] = u_clip_on[i] ? dot(u_clip[i], eye4) : 1.0;
    vec3 eye = eye4.xyz / eye4.w;
    v_fogz = abs(eye.z);
    v_edge = u_edge_attr ? in_edge : 1.0;
    vec4 col = u_color_attr ? in_color : u_color;
    vec4 front = col, back = col;
    if (u_lighting) {
        vec3 n = u_nmat * (u_normal_attr ? in_normal : u_normal);
        if (u_normalize) n = normalize(n);
        if (u_index_mode) {
            front = vec4(shade_index(n, eye, 0), 0.0, 0.0, 1.0);
            back = u_two_side ? vec4(shade_index(-n, eye, 1), 0.0, 0.0, 1.0) : front;
        } else {
            front = shade_rgba(n, eye, 0, col);
            back = u_two_side ? shade_rgba(-n, eye, 1, col) : front;
        }
    }
    v_front = front; v_back = back;
    f_front = front; f_back = back;
}
"""

FRAGMENT = """
#version 330
uniform bool u_flat;
uniform bool u_index_mode;
uniform float u_index_size;
uniform bool u_fog;
uniform float u_fog_density;
uniform vec4 u_fog_color;
uniform vec4 u_channel_max;
#ifdef USE_GS
flat in float g_facing;
in vec4 g_v_front;
in vec4 g_v_back;
flat in vec4 g_f_front;
flat in vec4 g_f_back;
in float g_fogz;
#define V_FRONT g_v_front
#define V_BACK g_v_back
#define F_FRONT g_f_front
#define F_BACK g_f_back
#define FOGZ g_fogz
#else
in vec4 v_front;
in vec4 v_back;
flat in vec4 f_front;
flat in vec4 f_back;
in float v_fogz;
#define V_FRONT v_front
#define V_BACK v_back
#define F_FRONT f_front
#define F_BACK f_back
#define FOGZ v_fogz
#endif
out vec4 frag;

void main() {
#ifdef USE_GS
    bool front = g_facing > 0.5;
#else
    bool front = gl_FrontFacing;
#endif
    vec4 c = u_flat ? (front ? F_FRONT : F_BACK) : (front ? V_FRONT : V_BACK);
    // GL's initial fog: GL_EXP, density 1, colour (0,0,0,0); the fog index 0
    // leaves colour indices unchanged
    if (u_fog && !u_index_mode) {
        float f = clamp(exp(-u_fog_density * FOGZ), 0.0, 1.0);
        c.rgb = f * c.rgb + (1.0 - f) * u_fog_color.rgb;
    }
    if (u_index_mode) {
        // GL keeps the integer part of the fixed-point index, masked to the buffer size
        float idx = mod(floor(c.r + 1.0 / 512.0), u_index_size);
        frag = vec4(idx, 0.0, 0.0, 1.0);
    } else {
        // fewer bits than the 8 stored: round each channel to its levels
        frag = floor(clamp(c, 0.0, 1.0) * u_channel_max + 0.5) / max(u_channel_max, vec4(1.0));
        if (u_channel_max.a == 0.0) frag.a = 1.0;
    }
}
"""

GEOMETRY = """
#version 330
layout(triangles) in;
layout(OUT_PRIMITIVE, max_vertices = 6) out;
in gl_PerVertex {
    vec4 gl_Position;
    float gl_PointSize;
    float gl_ClipDistance[6];
} gl_in[];
uniform bool u_ccw;
uniform bool u_draw_front;   // this pass draws front faces
uniform bool u_draw_back;    // ... and/or back faces
uniform vec2 u_vp_size;
in vec4 v_front[];
in vec4 v_back[];
flat in vec4 f_front[];
flat in vec4 f_back[];
in float v_fogz[];
in float v_edge[];
out vec4 g_v_front;
out vec4 g_v_back;
flat out vec4 g_f_front;
flat out vec4 g_f_back;
out float g_fogz;
flat out float g_facing;
out float gl_ClipDistance[6];

void put(int i, float facing) {
    gl_Position = gl_in[i].gl_Position;
    gl_PointSize = gl_in[i].gl_PointSize;
    for (int k = 0; k < 6; k++) gl_ClipDistance[k] = gl_in[i].gl_ClipDistance[k];
    g_v_front = v_front[i];
    g_v_back = v_back[i];
    g_f_front = f_front[2];   // a flat polygon takes its provoking (last) vertex's colour
    g_f_back = f_back[2];
    g_fogz = v_fogz[i];
    g_facing = facing;
    EmitVertex();
}

void main() {
    vec2 w[3];
    for (int i = 0; i < 3; i++) w[i] = gl_in[i].gl_Position.xy / gl_in[i].gl_Position.w * u_vp_size;
    float area = (w[0].x * w[1].y - w[1].x * w[0].y) + (w[1].x * w[2].y - w[2].x * w[1].y)
               + (w[2].x * w[0].y - w[0].x * w[2].y);
    bool front = u_ccw ? area > 0.0 : area < 0.0;
    if (front ? !u_draw_front : !u_draw_back) return;
    float facing = front ? 1.0 : 0.0;
#ifdef LINES
    for (int i = 0; i < 3; i++) {
        if (v_edge[i] > 0.5) {
            put(i, facing);
            put((i + 1) % 3, facing);
            EndPrimitive();
        }
    }
#else
    for (int i = 0; i < 3; i++) {
        if (v_edge[i] > 0.5) { put(i, facing); EndPrimitive(); }
    }
#endif
}
"""


def fragment_source(use_gs):
    if use_gs:
        return FRAGMENT.replace("#version 330\n", "#version 330\n#define USE_GS\n", 1)
    return FRAGMENT


def geometry_source(mode):
    prim = "line_strip" if mode == "line" else "points"
    src = GEOMETRY.replace("OUT_PRIMITIVE", prim)
    if mode == "line":
        src = src.replace("#version 330\n", "#version 330\n#define LINES\n", 1)
    return src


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
