"""glLight, glLightModel, glMaterial and glColorMaterial (C.5.2).

Light positions and spot directions are transformed by the modelview matrix
when they are set, as OpenGL does; the pipeline's vertex shader evaluates the
GL 1.x lighting equation with these eye-space values.
"""

import numpy as np

from rqs.gl import args as A
from rqs.gl.session import session
from rqs.tcl.errors import TclError

LIGHT_COLORS = ("ambient", "diffuse", "specular")
LIGHT_FLOATS = ("spot_exponent", "spot_cutoff", "constant_attenuation",
                "linear_attenuation", "quadratic_attenuation")
LIGHT_PARAMS = LIGHT_COLORS + ("position", "spot_direction") + LIGHT_FLOATS
MATERIAL_COLORS = ("ambient", "diffuse", "ambient_and_diffuse", "specular", "emission")
MATERIAL_PARAMS = MATERIAL_COLORS + ("shininess", "color_indexes")
FACES = ("front", "back", "front_and_back")


def _faces(face):
    return ("front", "back") if face == "front_and_back" else (face,)


def _light_value(param, word):
    if param in LIGHT_COLORS:
        return np.array(A.rgba(word))
    if param == "position":
        return np.array(A.vertex([word]))
    if param == "spot_direction":
        return np.array(A.numbers([word], (3, 4), "a direction {x y z}")[:3])
    value = A.double(word)
    if param == "spot_exponent" and not 0 <= value <= 128:
        raise TclError(f"glLight: spot_exponent must lie in 0..128, not {word}")
    if param == "spot_cutoff" and not (0 <= value <= 90 or value == 180):
        raise TclError(f"glLight: spot_cutoff must lie in 0..90 or be 180, not {word}")
    if param.endswith("attenuation") and value < 0:
        raise TclError(f"glLight: {param} must not be negative, not {word}")
    return value


def gl_light(interp, argv):
    A.nargs(argv, (3,), "light parameter value")
    name = A.enum(argv[1], tuple(f"light{i}" for i in range(8)), "light", "glLight")
    param = A.enum(argv[2], LIGHT_PARAMS, "parameter", "glLight")
    value = _light_value(param, argv[3])
    number = int(name[-1])

    def op(layer):
        light = layer.state.lights[number]
        mv = layer.state.modelview
        if param == "position":
            light.position = mv @ value
        elif param == "spot_direction":
            light.spot_direction = mv[:3, :3] @ value
        else:
            setattr(light, param, value)
    session(interp).submit("glLight", op)


def gl_light_model(interp, argv):
    A.nargs(argv, (2,), "parameter value")
    param = A.enum(argv[1], ("light_model_ambient", "light_model_local_viewer",
                             "light_model_two_side"), "parameter", "glLightModel")
    value = np.array(A.rgba(argv[2])) if param == "light_model_ambient" else A.boolean(argv[2])

    def op(layer):
        st = layer.state
        if param == "light_model_ambient":
            st.model_ambient = value
        elif param == "light_model_local_viewer":
            st.local_viewer = value
        else:
            st.two_side = value
    session(interp).submit("glLightModel", op)


def gl_material(interp, argv):
    A.nargs(argv, (3,), "face parameter value")
    face = A.enum(argv[1], FACES, "face", "glMaterial")
    param = A.enum(argv[2], MATERIAL_PARAMS, "parameter", "glMaterial")
    if param in MATERIAL_COLORS:
        value = np.array(A.rgba(argv[3]))
    elif param == "shininess":
        value = A.double(argv[3])
        if not 0 <= value <= 128:
            raise TclError(f"glMaterial: shininess must lie in 0..128, not {argv[3]}")
    else:
        value = np.array(A.numbers([argv[3]], 3, "three colour indexes {ambient diffuse specular}"))

    def op(layer):
        for f in _faces(face):
            material = layer.state.materials[f]
            if param == "ambient_and_diffuse":
                material.ambient = value.copy()
                material.diffuse = value.copy()
            else:
                setattr(material, param, value.copy() if isinstance(value, np.ndarray) else value)
    session(interp).submit("glMaterial", op)


def gl_color_material(interp, argv):
    A.nargs(argv, (2,), "face mode")
    face = A.enum(argv[1], FACES, "face", "glColorMaterial")
    modes = MATERIAL_COLORS + ("shininess",)
    mode = A.enum(argv[2], modes, "mode", "glColorMaterial")
    if mode == "shininess":
        raise TclError("glColorMaterial: shininess is a number and cannot track the colour; "
                       "use ambient, diffuse, ambient_and_diffuse, specular or emission")

    def op(layer):
        st = layer.state
        st.color_material_face = face
        st.color_material_mode = mode
        st.track_color(st.color)
    session(interp).submit("glColorMaterial", op)


COMMANDS = {"glLight": gl_light, "glLightModel": gl_light_model, "glMaterial": gl_material,
            "glColorMaterial": gl_color_material}
