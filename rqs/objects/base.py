"""The root of the RQS object hierarchy (Appendix C.2), and the library's number text.

Every function, volume and surface is an RQSObject: plain data with methods,
no Tcl.  In the shell each object is also a widget-style command (as in Tk);
that layer lives in `rqs.modules.widgets`, over these classes.
"""

import math


class RQSObject:
    """Base class: `kind` is function/volume/surface, `name` what objName returns.

    `handle` is the shell's name for the object (sph0, vol0), set when the
    shell registers it; library messages use it when there is one.
    """

    kind = "object"
    name = "object"
    handle = None


def number_text(x):
    """A number in a message as the shell prints doubles (1.0, 1e-5, 1e+20, Inf, NaN).

    The library cannot use rqs.tcl's formatter (it imports nothing of the
    shell), so this mirrors Tcl 8.6's rule on Python's shortest repr: fixed
    notation for decimal exponents -4..16, exponents without leading zeros.
    """
    x = float(x)
    if x != x:
        return "-NaN" if math.copysign(1.0, x) < 0 else "NaN"
    if math.isinf(x):
        return "Inf" if x > 0 else "-Inf"
    mantissa, _, exponent = repr(x).partition("e")
    if not exponent:
        return mantissa
    e = int(exponent)
    if e == 16:  # repr switches to exponents one decade before Tcl does
        sign = "-" if mantissa.startswith("-") else ""
        return sign + mantissa.lstrip("-").replace(".", "").ljust(17, "0") + ".0"
    return f"{mantissa}e{'+' if e >= 0 else '-'}{abs(e)}"


def points_text(*points):
    """Points in a message as the shell's point lists: {x y z} {x y z}."""
    return " ".join("{" + " ".join(number_text(c) for c in p) + "}" for p in points)
