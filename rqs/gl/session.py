"""Per-interpreter GL session: the rasters, the active one, and command dispatch.

Every GL command parses its words into an operation `op(layer)` and hands it
to `submit`, which runs it on the active buffer, records it in the display
list being compiled, or both (compile_and_execute), as OpenGL does.
"""

from rqs.tcl.errors import TclError

ASSOC_KEY = "rqs.gl"
MAX_LIST_NESTING = 64

# Commands OpenGL allows between glBegin and glEnd.
INSIDE_BEGIN = {"glVertex", "glColor", "glNormal", "glMaterial", "glCallList", "glEnd"}

_pipeline = None


def context():
    from rqs.gl.context import get_context

    return get_context()


def pipeline():
    global _pipeline
    ctx = context()
    if _pipeline is None or _pipeline.ctx is not ctx:
        from rqs.gl.pipeline import Pipeline

        _pipeline = Pipeline(ctx)
    return _pipeline


class Session:
    def __init__(self, interp):
        self.interp = interp
        self.rasters = {}
        self.current = None
        self.quadrics = {}
        self.next_quadric = 1

    def raster(self):
        if self.current is None:
            raise TclError('no glRaster to draw into: create one first, e.g. "glRaster .r"')
        return self.current

    def layer(self):
        return self.raster().layer

    def destroy_raster(self, path):
        raster = self.rasters.pop(path)
        raster.destroy()
        if self.current is raster:
            self.current = next(reversed(self.rasters.values()), None) if self.rasters else None
        if self.interp.has_command(path):
            self.interp.unregister(path)

    # --- dispatch ----------------------------------------------------------

    def submit(self, name, op):
        """Run `op` on the active buffer, or record it in the list being compiled."""
        raster = self.raster()
        if raster.compiling is not None:
            list_id, mode, ops = raster.compiling
            ops.append((name, op))
            if mode == "compile":
                return None
        return self.execute(raster, name, op)

    def execute(self, raster, name, op):
        layer = raster.layer
        if layer.batch is not None and name not in INSIDE_BEGIN:
            raise TclError(f"{name} is not allowed between glBegin and glEnd")
        result = op(layer)
        if raster.window is not None:
            raster.window.dirty = True  # repainted at the prompt, or by glFlush/glSwap
        return result

    def immediate(self, name):
        """The active buffer for commands that are never compiled into lists."""
        raster = self.raster()
        layer = raster.layer
        if layer.batch is not None:
            raise TclError(f"{name} is not allowed between glBegin and glEnd")
        return layer

    def call_list(self, raster, list_id):
        ops = raster.lists.get(list_id)
        if ops is None:
            raise TclError(f"display list {list_id} is not defined")
        if raster.call_depth >= MAX_LIST_NESTING:
            raise TclError(f"display lists nested deeper than {MAX_LIST_NESTING}")
        raster.call_depth += 1
        try:
            for name, op in ops:
                self.execute(raster, name, op)
        finally:
            raster.call_depth -= 1


def session(interp):
    s = interp.assoc.get(ASSOC_KEY)
    if s is None:
        s = interp.assoc[ASSOC_KEY] = Session(interp)
    return s
