"""glRaster (C.5.1): the raster widget, its buffers and its widget command.

A raster has a normal buffer and, once created, an overlay and an underlay.
Each buffer is a Layer: its own framebuffer (RGBA8, or a float colour-index
target in colour-index mode), optional depth buffer, optional front buffer
for double buffering, colormap, and GL state (each buffer was a separate GL
context in the original).  The picture shown is the underlay, the normal
buffer above it and the overlay on top; index 0 (colour-index buffers) or
alpha 0 (RGBA buffers) is transparent.
"""

import numpy as np

from rqs.gl.state import GLState
from rqs.tcl.errors import TclError
from rqs.tcl.options import BOOL, INT, STR, match_choice, parse_options

BUFFER_NAMES = ("normal", "overlay", "underlay")
DEFAULT_SIZE = 256

# option -> (canonical name, kind); the short spellings are C.5.1's aliases.
# C.5.1 spells -buffersize "-bufferize"; both are accepted.
OPTION_SPEC = {
    "-width": INT, "-height": INT, "-cursor": STR,
    "-rgbmode": BOOL, "-rgb": BOOL, "-doublebuffer": BOOL, "-db": BOOL,
    "-buffersize": INT, "-bufferize": INT, "-bs": INT,
    "-zbuffersize": INT, "-zbufferize": INT, "-zbs": INT,
    "-redbits": INT, "-rb": INT, "-greenbits": INT, "-gb": INT,
    "-bluebits": INT, "-bb": INT, "-alphabits": INT, "-ab": INT,
}
ALIASES = {"-rgb": "-rgbmode", "-db": "-doublebuffer", "-bufferize": "-buffersize",
           "-bs": "-buffersize", "-zbufferize": "-zbuffersize", "-zbs": "-zbuffersize",
           "-rb": "-redbits", "-gb": "-greenbits", "-bb": "-bluebits", "-ab": "-alphabits"}
BUFFER_OPTIONS = ("-rgbmode", "-doublebuffer", "-buffersize", "-zbuffersize", "-redbits",
                  "-greenbits", "-bluebits", "-alphabits")
RASTER_DEFAULTS = {"-rgbmode": True, "-doublebuffer": False, "-buffersize": 8,
                   "-zbuffersize": 24, "-redbits": 8, "-greenbits": 8, "-bluebits": 8,
                   "-alphabits": 8}
# The overlay and underlay default to 8-bit colour index without depth, like
# the overlay planes of the workstations RQS ran on.
LAYER_DEFAULTS = dict(RASTER_DEFAULTS, **{"-rgbmode": False, "-zbuffersize": 0})


def parse_raster_options(argv, start, allow_size=True):
    spec = dict(OPTION_SPEC)
    if not allow_size:
        del spec["-width"], spec["-height"]
    opts = parse_options(argv, spec, start)
    return {ALIASES.get(k, k): v for k, v in opts.items()}


def check_buffer_options(opts):
    """Refuse what the emulation cannot provide, as the original refused visuals."""
    for name in ("-redbits", "-greenbits", "-bluebits", "-alphabits"):
        bits = opts[name]
        if not 0 <= bits <= 8:
            raise TclError(f"{name} {bits} is not supported: channels have 0 to 8 bits")
    if not 1 <= opts["-buffersize"] <= 16:
        raise TclError(f"-buffersize {opts['-buffersize']} is not supported: "
                       "colour-index buffers have 1 to 16 bits")
    if not 0 <= opts["-zbuffersize"] <= 24:
        raise TclError(f"-zbuffersize {opts['-zbuffersize']} is not supported: "
                       "the depth buffer has at most 24 bits")
    if opts["-rgbmode"] and min(opts[n] for n in ("-redbits", "-greenbits", "-bluebits")) == 0:
        raise TclError("an RGBA buffer needs at least 1 bit of red, green and blue")


class Layer:
    """One buffer (normal, overlay or underlay) with its framebuffer and state."""

    def __init__(self, raster, which, opts):
        self.raster = raster
        self.which = which
        self.opts = dict(opts)
        self.fbo = None
        self.front_fbo = None
        self._objects = []
        self.batch = None
        rgb = self.opts["-rgbmode"]
        bs = self.opts["-buffersize"]
        self.index_size = 1 << bs
        # default colormap: a grey ramp, so indices are visible before glAddColors
        ramp = np.linspace(0, 255, self.index_size).round().astype(np.uint8)
        self.colormap = np.stack([ramp, ramp, ramp], axis=1)
        self.state = GLState(raster.width, raster.height, not rgb)
        self.allocate()

    @property
    def index_mode(self):
        return not self.opts["-rgbmode"]

    @property
    def size(self):
        return (self.raster.width, self.raster.height)

    @property
    def depth_bits(self):
        return 24 if self.opts["-zbuffersize"] > 0 else 0

    @property
    def channel_bits(self):
        """Bits stored per channel (GL gives at least what was asked: 8)."""
        alpha = 8 if self.opts["-alphabits"] > 0 else 0
        return (8, 8, 8, alpha)

    def allocate(self):
        """(Re)create the framebuffers at the raster's size; contents are cleared."""
        from rqs.gl.session import context

        ctx = context()
        self.release()
        size = self.size
        objs = []

        def target():
            if self.index_mode:
                tex = ctx.texture(size, 1, dtype="f4")
            else:
                tex = ctx.texture(size, 4)
            objs.append(tex)
            return tex

        depth = None
        if self.depth_bits:
            depth = ctx.depth_renderbuffer(size)
            objs.append(depth)
        self.fbo = ctx.framebuffer(color_attachments=[target()], depth_attachment=depth)
        objs.append(self.fbo)
        if self.opts["-doublebuffer"]:
            self.front_fbo = ctx.framebuffer(color_attachments=[target()])
            objs.append(self.front_fbo)
        else:
            self.front_fbo = None
        self._objects = objs
        for fbo in (self.fbo, self.front_fbo):
            if fbo is not None:
                fbo.clear(0.0, 0.0, 0.0, 0.0, depth=1.0)
        self.state.viewport = (0, 0) + size

    def release(self):
        for obj in reversed(self._objects):
            obj.release()
        self._objects = []
        self.fbo = self.front_fbo = None

    # --- pixels ------------------------------------------------------------

    def read(self, x=0, y=0, w=None, h=None, front=False):
        """Pixels of the draw (back) buffer, bottom row first:
        (h, w, 4) uint8 RGBA, or (h, w) int64 colour indices."""
        fw, fh = self.size
        w = fw - x if w is None else w
        h = fh - y if h is None else h
        if w <= 0 or h <= 0 or x < 0 or y < 0 or x + w > fw or y + h > fh:
            raise TclError(f"the region {x} {y} {w}x{h} is outside the {fw}x{fh} raster")
        fbo = self.front_fbo if (front and self.front_fbo is not None) else self.fbo
        if self.index_mode:
            data = fbo.read(viewport=(x, y, w, h), components=1, dtype="f4")
            return np.frombuffer(data, dtype=np.float32).reshape(h, w).round().astype(np.int64)
        data = fbo.read(viewport=(x, y, w, h), components=4)
        return np.frombuffer(data, dtype=np.uint8).reshape(h, w, 4).copy()

    def shown_rgba(self):
        """What this buffer shows (front buffer), as RGBA uint8 with transparency in alpha."""
        px = self.read(front=True)
        if self.index_mode:
            rgb = self.colormap[np.clip(px, 0, self.index_size - 1)]
            alpha = np.where(px == 0, 0, 255).astype(np.uint8)
            return np.dstack([rgb, alpha])
        return px

    def swap(self):
        if self.front_fbo is not None:
            from rqs.gl.session import context

            context().copy_framebuffer(self.front_fbo, self.fbo)


def check_raster_size(width, height):
    """Refuse a size the GL cannot allocate before anything is allocated (QA B3)."""
    if width < 1 or height < 1:
        raise TclError(f"bad raster size {width}x{height}: must be at least 1x1")
    from rqs.gl.context import get_context

    limit = int(get_context().info["GL_MAX_RENDERBUFFER_SIZE"])
    if width > limit or height > limit:
        raise TclError(f"bad raster size {width}x{height}: this OpenGL allows at most "
                       f"{limit}x{limit} pixels")


class Raster:
    """A glRaster widget: size, buffers, display lists and the active buffer."""

    def __init__(self, session, path, opts):
        self.session = session
        self.path = path
        self.width = opts.get("-width", DEFAULT_SIZE)
        self.height = opts.get("-height", DEFAULT_SIZE)
        self.cursor = opts.get("-cursor", "")
        check_raster_size(self.width, self.height)
        buffer_opts = {k: opts.get(k, v) for k, v in RASTER_DEFAULTS.items()}
        check_buffer_options(buffer_opts)
        self.layers = {"normal": Layer(self, "normal", buffer_opts)}
        self.active = "normal"
        self.lists = {}
        self.compiling = None       # (list id, mode, ops) between glNewList and glEndList
        self.call_depth = 0
        self.window = None

    @property
    def layer(self):
        return self.layers[self.active]

    def configure_values(self):
        normal = self.layers["normal"].opts
        values = [("-width", self.width), ("-height", self.height), ("-cursor", self.cursor)]
        values += [(name, normal[name]) for name in BUFFER_OPTIONS]
        return values

    def destroy(self):
        for layer in self.layers.values():
            layer.release()
        self.layers = {}
        if self.window is not None:
            self.window.close()
            self.window = None

    def composite(self):
        """The picture as shown: underlay, normal, overlay; (h, w, 3) uint8, bottom row first."""
        out = np.zeros((self.height, self.width, 3), dtype=np.uint8)
        for name in ("underlay", "normal", "overlay"):
            layer = self.layers.get(name)
            if layer is None:
                continue
            rgba = layer.shown_rgba()
            opaque = rgba[..., 3] > 0 if (layer.index_mode or len(self.layers) > 1) \
                else np.ones(rgba.shape[:2], bool)
            out[opaque] = rgba[..., :3][opaque]
        return out


# --- the widget command ------------------------------------------------------


def _format(value):
    if isinstance(value, bool):
        return "1" if value else "0"
    return str(value)


def _configure_result(values):
    from rqs.tcl.values import join_list

    return join_list([join_list([name, _format(v)]) for name, v in values])


def widget(interp, raster, argv):
    path = argv[0]
    if raster.path not in raster.session.rasters:
        raise TclError(f'invalid command name "{path}"')
    if len(argv) < 2:
        raise TclError(f'wrong # args: should be "{path} option ?arg ...?"')
    sub = match_choice(argv[1], ("current", "mapped", "configure", "destroy") + BUFFER_NAMES)
    if sub == "current":
        if len(argv) != 2:
            raise TclError(f'wrong # args: should be "{path} current"')
        return BUFFER_NAMES.index(raster.active)
    if sub == "mapped":
        if len(argv) != 2:
            raise TclError(f'wrong # args: should be "{path} mapped"')
        return 1
    if sub == "destroy":
        raster.session.destroy_raster(raster.path)
        return None
    if sub == "configure":
        return _configure(raster, argv)
    return _buffer_command(interp, raster, sub, argv)


def _configure(raster, argv):
    if len(argv) == 2:
        return _configure_result(raster.configure_values())
    if len(argv) == 3:
        name = ALIASES.get(match_choice(argv[2], list(OPTION_SPEC)), None) \
            or match_choice(argv[2], list(OPTION_SPEC))
        from rqs.tcl.values import join_list

        return join_list([name, _format(dict(raster.configure_values())[name])])
    opts = parse_raster_options(argv, 2)
    fixed = [k for k in opts if k in BUFFER_OPTIONS]
    normal = raster.layers["normal"].opts
    changed = [k for k in fixed if opts[k] != normal[k]]
    if changed:
        raise TclError(f"cannot change {', '.join(changed)}: the widget is mapped, "
                       "and its buffer characteristics are fixed once mapped")
    if "-cursor" in opts:
        raster.cursor = opts["-cursor"]
        if raster.window is not None:
            raster.window.set_cursor(raster.cursor)
    width = opts.get("-width", raster.width)
    height = opts.get("-height", raster.height)
    check_raster_size(width, height)
    if (width, height) != (raster.width, raster.height):
        raster.width, raster.height = width, height
        for layer in raster.layers.values():
            layer.allocate()
        if raster.window is not None:
            raster.window.resize(width, height)
    return None


def _buffer_command(interp, raster, name, argv):
    path = argv[0]
    if len(argv) < 3:
        raise TclError(f'wrong # args: should be "{path} {name} '
                       'exists|current|active|create|configure ?arg ...?"')
    op = match_choice(argv[2], ("exists", "current", "active", "create", "configure"))
    layer = raster.layers.get(name)
    if op in ("exists", "current", "active") and len(argv) > 3:
        raise TclError(f'wrong # args: should be "{path} {name} {op}"')
    if op == "exists":
        return 1 if layer is not None else 0
    if op == "create":
        if layer is not None:
            raise TclError(f"the {name} buffer of {path} already exists")
        opts = parse_raster_options(argv, 3, allow_size=False)
        if "-cursor" in opts:
            raise TclError("-cursor belongs to the widget, not to a buffer")
        buffer_opts = {k: opts.get(k, v) for k, v in LAYER_DEFAULTS.items()}
        check_buffer_options(buffer_opts)
        raster.layers[name] = Layer(raster, name, buffer_opts)
        return None
    if layer is None:
        raise TclError(f'the {name} buffer of {path} does not exist: create it with '
                       f'"{path} {name} create"')
    if op == "current":
        return 1 if raster.active == name else 0
    if op == "active":
        if raster.layer.batch is not None:
            raise TclError("cannot change the active buffer between glBegin and glEnd")
        raster.active = name
        raster.session.current = raster
        return None
    # configure
    if len(argv) == 3:
        return _configure_result([(k, layer.opts[k]) for k in BUFFER_OPTIONS])
    opts = parse_raster_options(argv, 3, allow_size=False)
    changed = [k for k in opts if k in BUFFER_OPTIONS and opts[k] != layer.opts[k]]
    if changed:
        raise TclError(f"cannot change {', '.join(changed)}: the widget is mapped, "
                       "and its buffer characteristics are fixed once mapped")
    return None


# --- the glRaster and destroy commands -------------------------------------------


def gl_raster(interp, argv):
    """glRaster pathName ?options?: create a raster and make it the active one."""
    from rqs.gl.session import session

    if len(argv) < 2:
        raise TclError('wrong # args: should be "glRaster pathName ?-option value ...?"')
    path = argv[1]
    if not path.startswith(".") or path == "." or ".." in path or path.endswith("."):
        raise TclError(f'bad window path name "{path}"')
    S = session(interp)
    if path in S.rasters:
        raise TclError(f'window name "{path.rsplit(".", 1)[1]}" already exists in parent')
    opts = parse_raster_options(argv, 2)
    raster = Raster(S, path, opts)
    S.rasters[path] = raster
    S.current = raster
    interp.register(path, lambda interp, words, raster=raster: widget(interp, raster, words))
    from rqs.gl import window

    if window.wanted(interp):
        try:
            raster.window = window.open_window(raster)
        except Exception as exc:  # no usable display: keep drawing offscreen
            import sys

            print(f"glRaster: no window for {path} ({exc}); rendering offscreen",
                  file=sys.stderr)
    return path


def destroy(interp, argv):
    """Tk's destroy for raster widgets: releases their GL objects and commands."""
    from rqs.gl.session import session

    S = session(interp)
    for path in argv[1:]:
        if path not in S.rasters:
            raise TclError(f'bad window path name "{path}"')
        S.destroy_raster(path)


COMMANDS = {"glRaster": gl_raster, "destroy": destroy}
