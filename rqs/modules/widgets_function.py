"""Widget subcommands of the function objects (Appendix C.2.1): `sph0 radius`, `sph0 configure`.

A function's options are its parameters (`Function.defaults`, in order) with
a dash: -radius, -point, -world, ...; their kinds are below.
"""

import numpy as np

from rqs.modules.datatypes import (POINT3, WORLD, format_number, format_point, format_points,
                                   no_args, parse_point3)
from rqs.tcl.errors import TclError
from rqs.tcl.options import DOUBLE, match_choice, parse_options
from rqs.tcl.values import get_double, join_list

KINDS = {"radius": DOUBLE, "height": DOUBLE, "tube": DOUBLE, "alpha": DOUBLE, "fm": DOUBLE,
         "point": POINT3, "world": WORLD}


def options(cls):
    """{-option: kind} of a function class, in its parameters' order."""
    return {"-" + name: KINDS[name] for name in cls.defaults}


def parse(cls, argv, start):
    """The options of the creation command or `configure` as {parameter: value}."""
    return {opt[1:]: value for opt, value in parse_options(argv, options(cls), start).items()}


def format_param(function, name):
    value = function.params[name]
    if name == "world":
        return format_points(*value)
    if name == "point":
        return format_point(value)
    return format_number(value)


def _name(f, handle, args):
    no_args(handle, "name", args)
    return f.name


def _param(name):
    def method(f, handle, args):
        no_args(handle, name, args)
        return format_param(f, name)
    return method


def _number(sub, compute):
    def method(f, handle, args):
        no_args(handle, sub, args)
        return format_number(compute(f))
    return method


def _range(f, handle, args):
    no_args(handle, "range", args)
    return join_list([format_number(v) for v in f.range()])


def _value(f, handle, args):
    if len(args) != 1:
        raise TclError(f'wrong # args: should be "{handle} value point"')
    return format_number(f.value(np.array(parse_point3(args[0])))[0])


def _distance(f, handle, args):
    if len(args) not in (1, 2):
        raise TclError(f'wrong # args: should be "{handle} distance point ?tau?"')
    tau = get_double(args[1]) if len(args) == 2 else f.default_tau
    return format_number(f.distance(np.array(parse_point3(args[0])), tau)[0])


def _config_pair(f, opt):
    """{option value}; -world's value is two points, so it stays a flat 3-element list."""
    if opt == "-world":
        return f"{opt} {format_param(f, 'world')}"
    return join_list([opt, format_param(f, opt[1:])])


def _configure(f, handle, args):
    opts = options(type(f))
    if not args:
        return join_list([_config_pair(f, opt) for opt in opts])
    if len(args) == 1:
        # As Tk: `configure -opt` reports that one option (unique prefixes too).
        return _config_pair(f, match_choice(args[0], list(opts)))
    f.configure(**parse(type(f), args, 0))
    return ""


COMMON = {
    "name": _name, "world": _param("world"), "min": _number("min", lambda f: f.min()),
    "max": _number("max", lambda f: f.max()), "range": _range,
    "area": _number("area", lambda f: f.area()), "value": _value, "distance": _distance,
    "configure": _configure,
}


def table(cls):
    """The subcommands of a function class: the common ones and one per parameter."""
    return dict(COMMON, **{name: _param(name) for name in cls.defaults if name != "world"})
