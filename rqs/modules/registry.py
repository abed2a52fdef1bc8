"""The handle registry: object handles (sph0, vol0, surf0, ...) and their commands.

Handles count from 0 per prefix and are never reused in a session
(design note 4).  Each handle is also a Tcl command, the object's widget
command (rqs.modules.widgets), in the global namespace as Tcl_CreateObjCommand
makes it; objDelete removes both, and so does deleting the command.
"""

from rqs.modules.widgets import widget_command
from rqs.tcl.errors import TclError

ASSOC_KEY = "rqs.objects"


class Registry:
    def __init__(self, interp):
        self.interp = interp
        self.objects = {}
        self.commands = {}      # handle -> its Command (the same object after a rename)
        self.counters = {}

    def add(self, obj, prefix):
        """Register obj under a fresh handle `prefix#` and create its command."""
        number = self.counters.get(prefix, 0)
        self.counters[prefix] = number + 1
        handle = f"{prefix}{number}"
        self.objects[handle] = obj
        obj.handle = handle
        self.interp.register(handle, widget_command(obj))
        cmd = self.commands[handle] = self.interp.lookup_command("::" + handle)
        # `rename vol0 {}` (or deleting its namespace) deletes the object with its
        # command, as objDelete does and as a TclOO object goes
        cmd.ondelete = lambda: self._forget(handle, obj)
        return handle

    def _forget(self, handle, obj):
        if self.objects.get(handle) is obj:
            del self.objects[handle]
            del self.commands[handle]

    def find(self, name):
        """The object of handle `name`, or of the command `name` (`rename sph0 ball`), or None."""
        obj = self.objects.get(name)
        if obj is None and self.commands:
            cmd = self.interp.lookup_command(name)
            if cmd is not None:
                obj = next((self.objects[h] for h, c in self.commands.items() if c is cmd), None)
        return obj

    def get(self, handle):
        obj = self.find(handle)
        if obj is None:
            raise TclError(f'object "{handle}" does not exist')
        return obj

    def get_kind(self, handle, kind, what):
        obj = self.find(handle)
        if obj is None or obj.kind not in kind:
            raise TclError(f'"{handle}" is not {what}')
        return obj

    def delete(self, handle):
        obj = self.get(handle)
        cmd = self.commands.pop(obj.handle)
        del self.objects[obj.handle]
        if not cmd.deleted:
            self.interp.delete_command(cmd)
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
