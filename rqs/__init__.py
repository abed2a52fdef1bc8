"""rqs — the Reconstruction Quantification (sub)System.

A Tcl shell for building and judging isosurface reconstructions.  The
interpreter is imported lazily so that `import rqs` stays cheap.
"""

__version__ = "0.1.0"


def __getattr__(name):
    if name == "Interp":
        from rqs.tcl.interp import Interp

        return Interp
    if name == "TclError":
        from rqs.tcl.errors import TclError

        return TclError
    raise AttributeError(f"module 'rqs' has no attribute {name!r}")
