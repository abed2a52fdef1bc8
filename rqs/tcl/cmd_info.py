"""The `info` command (cf. tclCmdIL.c)."""

import os
import socket
import sys

import rqs.tcl.errorstack as errorstack
from rqs.tcl.cmdargs import make_ensemble, wrong_args
from rqs.tcl.errors import TclError
from rqs.tcl.hash_order import hash_order
from rqs.tcl.info_frame import info_frame
from rqs.tcl.library import info_library
from rqs.tcl.mathfunc import FUNCS
from rqs.tcl.coroutine import info_coroutine
from rqs.tcl.oo_info import info_class, info_object
from rqs.tcl.parser import is_complete
from rqs.tcl.state import ElemVar
from rqs.tcl.strmatch import string_match
from rqs.tcl.values import join_list, make_list, to_c_int, to_list, to_str


def _glob_filter(names, pattern):
    if pattern is None:
        return names
    return [n for n in names if string_match(pattern, n)]


def _defined_vars(d):
    return [k for k, c in d.items() if c.defined()]


def _get_proc(interp, name):
    cmd = interp.lookup_command(name)
    if cmd is None or cmd.proc is None:
        raise TclError(f'"{name}" isn\'t a procedure',
                       join_list(["TCL", "LOOKUP", "PROCEDURE", name]))
    return cmd.proc


def _info_args(interp, a):
    if len(a) != 1:
        raise wrong_args("info args procname")
    p = _get_proc(interp, to_str(a[0]))
    return make_list([nm for nm, d in p.params])


def _info_body(interp, a):
    if len(a) != 1:
        raise wrong_args("info body procname")
    return _get_proc(interp, to_str(a[0])).body


def _info_default(interp, a):
    if len(a) != 3:
        raise wrong_args("info default procname arg varname")
    pname, arg, var = to_str(a[0]), to_str(a[1]), to_str(a[2])
    p = _get_proc(interp, pname)
    for nm, d in p.params:
        if nm == arg:
            interp.write_var(interp.frame, var, "" if d is None else d)
            return 0 if d is None else 1
    raise TclError(f'procedure "{pname}" doesn\'t have an argument "{arg}"',
                   join_list(["TCL", "LOOKUP", "ARGUMENT", arg]))


def _info_commands(interp, a, procs_only=False):
    if len(a) > 1:
        raise wrong_args("info procs ?pattern?" if procs_only else "info commands ?pattern?")
    pat = to_str(a[0]) if a else None
    ns = interp.frame.ns
    if pat is not None and "::" in pat:
        head, tail = interp.split_qualified(pat)
        tns = interp.find_namespace(head or "::", ns)
        if tns is None:
            return ""
        out = [tns.qualify(n) for n in hash_order(tns.commands)
               if (not procs_only or tns.commands[n].proc is not None) and string_match(tail, n)]
        return make_list(out)
    names = []
    seen = set()
    for n in hash_order(ns.commands):     # a Tcl hash table's order, table by table
        if not procs_only or ns.commands[n].proc is not None:
            names.append(n)
            seen.add(n)
    if not procs_only:
        # then what resolves through the namespace path and the global namespace
        for other in [p for p in ns.path if not p.deleted] + [interp.global_ns]:
            if other is ns:
                continue
            for n in hash_order(other.commands):
                if n not in seen:
                    names.append(n)
                    seen.add(n)
    return make_list(_glob_filter(names, pat))


def _info_complete(interp, a):
    if len(a) != 1:
        raise wrong_args("info complete command")
    return 1 if is_complete(to_str(a[0])) else 0


def _info_exists(interp, a):
    if len(a) != 1:
        raise wrong_args("info exists varName")
    name = a[0] if a[0].__class__ is str else to_str(a[0])
    if name[-1:] == ")":
        # an element of an array the frame holds: its table looked at directly
        k = name.find("(")
        c = interp.frame.vars.get(name[:k]) if k > 0 else None
        if c is not None and c.arr is not None:
            return 1 if name[k + 1:-1] in c.arr else 0
    return 1 if interp.var_exists_in(interp.frame, name) else 0


def _info_globals(interp, a):
    if len(a) > 1:
        raise wrong_args("info globals ?pattern?")
    gvars = interp.global_ns.vars
    names = [k for k in hash_order(gvars) if gvars[k].defined()]
    pat = to_str(a[0]) if a else None
    if pat is not None and pat.startswith("::"):
        pat = pat.lstrip(":")       # a qualified pattern names the global namespace
    return make_list(_glob_filter(names, pat))


def _info_locals(interp, a):
    if len(a) > 1:
        raise wrong_args("info locals ?pattern?")
    f = interp.frame
    if not f.is_proc:
        return ""
    names = [k for k, c in f.vars.items() if c.defined() and c.ns is None]
    return make_list(_glob_filter(names, to_str(a[0]) if a else None))


def _linked_from(frame, cell):
    """Whether `cell` of a proc frame is an upvar link (an element, or a
    variable some calling frame holds)."""
    if type(cell) is ElemVar:
        return True
    f = frame.up
    while f is not None:
        if any(c is cell for c in f.vars.values()):
            return True
        f = f.up
    return False


def _info_vars(interp, a):
    if len(a) > 1:
        raise wrong_args("info vars ?pattern?")
    f = interp.frame
    pat = to_str(a[0]) if a else None
    if pat is not None and "::" in pat:
        head, tail = interp.split_qualified(pat)
        tns = interp.find_namespace(head or "::", f.ns)
        if tns is None:
            return ""
        return make_list([tns.qualify(k) for k in hash_order(tns.vars)
                          if string_match(tail, k)])
    if f.is_proc:
        # as Tcl: a link (global, variable, upvar) is listed even when what it
        # refers to is unset; an unset local is not
        names = [k for k, c in f.vars.items()
                 if c.defined() or c.ns is not None or _linked_from(f, c)]
    else:
        names = [k for k in hash_order(f.vars)
                 if f.vars[k].defined() or f.ns is not interp.global_ns]
        if f.ns is not interp.global_ns:
            # a namespace sees the global variables too
            gvars = interp.global_ns.vars
            for k in hash_order(gvars):
                c = gvars[k]
                if c.defined() and k not in names:
                    names.append(k)
    return make_list(_glob_filter(names, pat))


def _info_level(interp, a):
    f = interp.frame
    if not a:
        return f.level
    if len(a) != 1:
        raise wrong_args("info level ?number?")
    s = to_str(a[0])
    n = to_c_int(s)     # TclGetIntFromObj: 'integer value too large' past 32 bits
    target = n if n > 0 else f.level + n
    if target <= 0 or target > f.level:
        raise TclError(f'bad level "{s}"', join_list(["TCL", "LOOKUP", "STACK_LEVEL", s]))
    fr = f
    while fr.level > target:
        fr = fr.up
    if fr.argv is None:
        return ""
    if fr.lam is not None:
        return make_list(["apply"] + list(fr.argv[1:]))
    return make_list(list(fr.argv))


def _info_script(interp, a):
    if len(a) > 1:
        raise wrong_args("info script ?filename?")
    if a:
        interp.script_file = to_str(a[0])
    return interp.script_file


def _simple(value, usage):
    def fn(interp, a):
        if a:
            raise wrong_args(usage)
        return value(interp) if callable(value) else value
    return fn


def _info_errorstack(interp, a):
    if len(a) > 1:
        raise wrong_args("info errorstack ?interp?")
    if a and to_list(a[0]):
        # only this interpreter is reachable from here (its own path is {})
        name = to_str(a[0])
        raise TclError(f'could not find interpreter "{name}"',
                       join_list(["TCL", "LOOKUP", "INTERP", name]))
    return errorstack.current(interp)


def _info_functions(interp, a):
    if len(a) > 1:
        raise wrong_args("info functions ?pattern?")
    names = list(FUNCS) + ["rand", "srand"]
    # and the functions procs define: commands of ::tcl::mathfunc and of the
    # current namespace's tcl::mathfunc
    for ns in (interp.find_namespace("::tcl::mathfunc"),
               interp.find_namespace("tcl::mathfunc", interp.frame.ns)):
        if ns is not None:
            names += [n for n in ns.commands if n not in names]
    return make_list(_glob_filter(names, to_str(a[0]) if a else None))


cmd_info = make_ensemble("info", {
    "args": _info_args, "body": _info_body, "default": _info_default,
    "commands": _info_commands,
    "procs": lambda interp, a: _info_commands(interp, a, True),
    "complete": _info_complete, "exists": _info_exists, "globals": _info_globals,
    "locals": _info_locals, "vars": _info_vars, "level": _info_level,
    "script": _info_script, "functions": _info_functions, "errorstack": _info_errorstack,
    "frame": info_frame,
    "patchlevel": _simple(lambda interp: interp.read_var(interp.global_frame, "tcl_patchLevel"),
                          "info patchlevel"),
    "tclversion": _simple(lambda interp: interp.read_var(interp.global_frame, "tcl_version"),
                          "info tclversion"),
    "nameofexecutable": _simple(lambda interp: os.path.abspath(sys.argv[0])
                                if sys.argv and sys.argv[0] else "",
                                "info nameofexecutable"),
    "hostname": _simple(lambda interp: socket.gethostname(), "info hostname"),
    "sharedlibextension": _simple(".so", "info sharedlibextension"),
    "library": info_library,
    "cmdcount": _simple(0, "info cmdcount"),
    "class": info_class, "object": info_object,
    "coroutine": info_coroutine,
}, names=["args", "body", "class", "cmdcount", "commands", "complete", "coroutine", "default",
          "errorstack", "exists", "frame", "functions", "globals", "hostname", "level",
          "library", "loaded", "locals", "nameofexecutable", "object", "patchlevel", "procs",
          "script", "sharedlibextension", "tclversion", "vars"], skip=2)


COMMANDS = {"info": cmd_info}
