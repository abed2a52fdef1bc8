"""The matrices of OpenGL 1.x (glRotate, glOrtho, gluLookAt, ...) and matrix stacks.

Matrices are 4×4 numpy arrays in mathematical orientation: a point p maps to
M @ p.  Tcl lists are column-major (C.5.2), so {a0 ... a15} is M with
M[row, col] = a[4*col + row].
"""

import numpy as np

from rqs.tcl.errors import TclError

STACK_DEPTHS = {"modelview": 32, "projection": 4, "texture": 4}


def from_column_major(values):
    return np.asarray(values, dtype=np.float64).reshape(4, 4).T.copy()


def to_column_major(m):
    return [float(x) for x in np.asarray(m).T.reshape(16)]


def rotate(angle_deg, x, y, z):
    """Rotation by angle_deg about (x, y, z), right-handed, as glRotate."""
    length = np.sqrt(x * x + y * y + z * z)
    if length == 0.0:
        if angle_deg == 0.0:
            return np.eye(4)
        raise TclError("glRotate: the rotation axis must not be zero")
    x, y, z = x / length, y / length, z / length
    a = np.radians(angle_deg)
    c, s = np.cos(a), np.sin(a)
    t = 1.0 - c
    m = np.eye(4)
    m[:3, :3] = [
        [x * x * t + c, x * y * t - z * s, x * z * t + y * s],
        [y * x * t + z * s, y * y * t + c, y * z * t - x * s],
        [z * x * t - y * s, z * y * t + x * s, z * z * t + c],
    ]
    return m


def scale(x, y, z):
    return np.diag([x, y, z, 1.0])


def translate(x, y, z):
    m = np.eye(4)
    m[:3, 3] = [x, y, z]
    return m


def ortho(left, right, bottom, top, near, far):
    if left == right or bottom == top or near == far:
        raise TclError("glOrtho: left, right, bottom, top, near and far must give a non-empty box")
    m = np.eye(4)
    m[0, 0] = 2.0 / (right - left)
    m[1, 1] = 2.0 / (top - bottom)
    m[2, 2] = -2.0 / (far - near)
    m[0, 3] = -(right + left) / (right - left)
    m[1, 3] = -(top + bottom) / (top - bottom)
    m[2, 3] = -(far + near) / (far - near)
    return m


def frustum(left, right, bottom, top, near, far):
    if near <= 0 or far <= 0 or near == far or left == right or bottom == top:
        raise TclError("glFrustum: near and far must be positive and different, "
                       "left != right and bottom != top")
    m = np.zeros((4, 4))
    m[0, 0] = 2.0 * near / (right - left)
    m[1, 1] = 2.0 * near / (top - bottom)
    m[0, 2] = (right + left) / (right - left)
    m[1, 2] = (top + bottom) / (top - bottom)
    m[2, 2] = -(far + near) / (far - near)
    m[2, 3] = -2.0 * far * near / (far - near)
    m[3, 2] = -1.0
    return m


def look_at(eye, center, up):
    """gluLookAt: the eye at `eye` looking at `center`, `up` projecting to +y."""
    eye, center, up = (np.asarray(v, dtype=np.float64)[:3] for v in (eye, center, up))
    f = center - eye
    if not np.any(f):
        raise TclError("gluLookAt: the eye and the look-at point must differ")
    f = f / np.linalg.norm(f)
    s = np.cross(f, up)
    if np.linalg.norm(s) == 0.0:
        raise TclError("gluLookAt: the up vector must not be parallel to the view direction")
    s = s / np.linalg.norm(s)
    u = np.cross(s, f)
    m = np.eye(4)
    m[0, :3], m[1, :3], m[2, :3] = s, u, -f
    return m @ translate(*(-eye))


class MatrixStack:
    """One of GL's matrix stacks: the top is the current matrix."""

    def __init__(self, name):
        self.name = name
        self.depth = STACK_DEPTHS[name]
        self.stack = [np.eye(4)]

    @property
    def top(self):
        return self.stack[-1]

    def load(self, m):
        self.stack[-1] = np.array(m, dtype=np.float64)

    def multiply(self, m):
        self.stack[-1] = self.stack[-1] @ m

    def push(self):
        if len(self.stack) >= self.depth:
            raise TclError(f"glPushMatrix: {self.name} matrix stack overflow "
                           f"(depth {self.depth})")
        self.stack.append(self.stack[-1].copy())

    def pop(self):
        if len(self.stack) <= 1:
            raise TclError(f"glPopMatrix: {self.name} matrix stack underflow")
        self.stack.pop()
