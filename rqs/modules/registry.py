"""The handle registry: object handles (sph0, vol0, surf0, ...) and their commands.

Handles count from 0 per prefix and are never reused in a session
(design note 4).  Each handle is also a Tcl command, the object's widget
command (rqs.modules.widgets); objDelete removes both.
"""

from rqs.modules.widgets import widget_command
from rqs.tcl.errors import TclError

ASSOC_KEY = "rqs.objects"


class Registry:
    def __init__(self, interp):
        self.interp = interp
        self.objects = {}
        self.counters = {}

    def add(self, obj, prefix):
        """Register obj under a fresh handle `prefix#` and create its command."""
        number = self.counters.get(prefix, 0)
        self.counters[prefix] = number + 1
        handle = f"{prefix}{number}"
        self.objects[handle] = obj
        obj.handle = handle
        self.interp.register(handle, widget_command(obj))
        return handle

    def get(self, handle):
        obj = self.objects.get(handle)
        if obj is None:
            raise TclError(f'object "{handle}" does not exist')
        return obj

    def get_kind(self, handle, kind, what):
        obj = self.objects.get(handle)
        if obj is None or obj.kind not in kind:
            raise TclError(f'"{handle}" is not {what}')
        return obj

    def delete(self, handle):
        obj = self.get(handle)
        del self.objects[handle]
        if self.interp.has_command(handle):
            self.interp.unregister(handle)
        return obj

    def handles(self):
        return list(self.objects)


def registry(interp):
    """The registry of this interpreter, created on first use."""
    reg = interp.assoc.get(ASSOC_KEY)
    if reg is None:
        reg = interp.assoc[ASSOC_KEY] = Registry(interp)
    return reg


def get_function(interp, handle):
    return registry(interp).get_kind(handle, ("function",), "a function object")


def get_volume(interp, handle):
    return registry(interp).get_kind(handle, ("volume",), "a volume object")


def get_surface(interp, handle):
    return registry(interp).get_kind(handle, ("surface",), "a surface")


def get_reference(interp, handle):
    """A metric's reference: an analytic function or a volume (Sec. 5.2.2)."""
    return registry(interp).get_kind(
        handle, ("function", "volume"), "a function or volume object"
    )
