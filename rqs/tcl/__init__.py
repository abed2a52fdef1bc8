"""rqs.tcl — a pure-Python Tcl 8.6 interpreter (see docs/tcl.md)."""

from rqs.tcl.errors import TclError, TclExit
from rqs.tcl.interp import Interp

__all__ = ["Interp", "TclError", "TclExit"]
