"""The fixed-function state of one rendering buffer (one GL context in the original).

Every field has OpenGL 1.x's initial value.  Commands change it; the
pipeline turns it into uniforms and moderngl settings at each draw.
"""

import numpy as np

from rqs.gl.matrices import MatrixStack

MAX_LIGHTS = 8
MAX_CLIP_PLANES = 6

# Capabilities glEnable/glDisable accept (C.5.2).  Those outside HONOURED have
# no effect with OpenGL's defaults because C.5.2 has no command to change the
# parameters they would use (glBlendFunc, glAlphaFunc, glFog, glScissor, ...):
# the enable is recorded and the picture is what GL would draw.  Those in
# UNSUPPORTED would change the picture in a way the emulation cannot follow.
CAPABILITIES = (
    "alpha_test auto_normal blend clip_plane0 clip_plane1 clip_plane2 clip_plane3 "
    "clip_plane4 clip_plane5 color_material cull_face depth_test dither fog light0 "
    "light1 light2 light3 light4 light5 light6 light7 lighting line_smooth line_stipple "
    "logic_op map1_color_4 map1_index map1_normal map1_texture_coord_1 "
    "map1_texture_coord_2 map1_texture_coord_3 map1_texture_coord_4 map1_vertex_3 "
    "map1_vertex_4 map2_color_4 map2_index map2_normal map2_texture_coord_1 "
    "map2_texture_coord_2 map2_texture_coord_3 map2_texture_coord_4 map2_vertex_3 "
    "map2_vertex_4 normalize point_smooth polygon_smooth polygon_stipple scissor_test "
    "stencil_test texture_1d texture_2d texture_gen_q texture_gen_r texture_gen_s "
    "texture_gen_t"
).split()

# C.5.2 prints texture_1d as "texture_ld"; accept that spelling too.
CAPABILITY_ALIASES = {"texture_ld": "texture_1d"}

UNSUPPORTED = {
    "line_smooth": "antialiased lines",
    "point_smooth": "antialiased points",
    "polygon_smooth": "antialiased polygons",
}


class Light:
    """glLight parameters; positions and directions are kept in eye coordinates."""

    def __init__(self, number):
        white = number == 0
        self.ambient = np.array([0.0, 0.0, 0.0, 1.0])
        self.diffuse = np.array([1.0, 1.0, 1.0, 1.0]) if white else np.array([0.0, 0.0, 0.0, 1.0])
        self.specular = self.diffuse.copy()
        self.position = np.array([0.0, 0.0, 1.0, 0.0])
        self.spot_direction = np.array([0.0, 0.0, -1.0])
        self.spot_exponent = 0.0
        self.spot_cutoff = 180.0
        self.constant_attenuation = 1.0
        self.linear_attenuation = 0.0
        self.quadratic_attenuation = 0.0


class Material:
    """glMaterial parameters of one face."""

    def __init__(self):
        self.ambient = np.array([0.2, 0.2, 0.2, 1.0])
        self.diffuse = np.array([0.8, 0.8, 0.8, 1.0])
        self.specular = np.array([0.0, 0.0, 0.0, 1.0])
        self.emission = np.array([0.0, 0.0, 0.0, 1.0])
        self.shininess = 0.0
        self.color_indexes = np.array([0.0, 1.0, 1.0])


class GLState:
    """All fixed-function state of one buffer."""

    def __init__(self, width, height, index_mode):
        self.index_mode = index_mode
        self.enabled = {"dither"}          # GL starts with only dithering on
        self.stacks = {name: MatrixStack(name) for name in ("modelview", "projection", "texture")}
        self.matrix_mode = "modelview"
        self.color = np.array([1.0, 1.0, 1.0, 1.0])
        self.index = 1.0
        self.normal = np.array([0.0, 0.0, 1.0])
        self.clear_color = np.zeros(4)
        self.clear_index = 0.0
        self.clear_depth = 1.0
        self.depth_func = "less"
        self.cull_face = "back"
        self.front_face = "ccw"
        self.shade_model = "smooth"
        self.polygon_mode = {"front": "fill", "back": "fill"}
        self.point_size = 1.0
        self.line_width = 1.0
        self.clip_planes = np.zeros((MAX_CLIP_PLANES, 4))  # eye coordinates
        self.lights = [Light(i) for i in range(MAX_LIGHTS)]
        self.materials = {"front": Material(), "back": Material()}
        self.model_ambient = np.array([0.2, 0.2, 0.2, 1.0])
        self.local_viewer = False
        self.two_side = False
        self.color_material_face = "front_and_back"
        self.color_material_mode = "ambient_and_diffuse"
        self.viewport = (0, 0, width, height)
        self.raster_pos = np.array([0.0, 0.0, 0.0, 1.0])   # window coordinates
        self.raster_pos_valid = True
        self.raster_color = self.color.copy()
        self.pixel_zoom = (1.0, 1.0)
        self.pixel_store = {
            "unpack_swap_bytes": False, "pack_swap_bytes": False,
            "unpack_lsb_first": False, "pack_lsb_first": False,
            "unpack_row_length": 0, "pack_row_length": 0,
            "unpack_skip_rows": 0, "pack_skip_rows": 0,
            "unpack_skip_pixels": 0, "pack_skip_pixels": 0,
            "unpack_alignment": 4, "pack_alignment": 4,
        }

    @property
    def matrix(self):
        return self.stacks[self.matrix_mode]

    @property
    def modelview(self):
        return self.stacks["modelview"].top

    @property
    def projection(self):
        return self.stacks["projection"].top

    def is_on(self, cap):
        return cap in self.enabled

    def track_color(self, rgba):
        """With color_material on, glColor also sets the tracked material (GL 1.x)."""
        if "color_material" not in self.enabled or self.index_mode:
            return
        faces = ("front", "back") if self.color_material_face == "front_and_back" \
            else (self.color_material_face,)
        modes = ("ambient", "diffuse") if self.color_material_mode == "ambient_and_diffuse" \
            else (self.color_material_mode,)
        for face in faces:
            for mode in modes:
                setattr(self.materials[face], mode, np.array(rgba, dtype=np.float64))
