"""`tcl::prefix all|longest|match` (cf. tclIndexObj.c): the unique-prefix
matching of Tcl_GetIndexFromObj offered to scripts.

    tcl::prefix match {apa bepa} b      -> bepa
    tcl::prefix match {apa apb} ap      -> ambiguous option "ap": must be apa or apb
    tcl::prefix all {apa aska appa} ap  -> apa appa
    tcl::prefix longest {apa appa} a    -> ap
"""

import os

from rqs.tcl.cmd_control import cmd_return
from rqs.tcl.cmdargs import choice_list, get_index, make_ensemble, wrong_args
from rqs.tcl.errors import TclError
from rqs.tcl.values import join_list, make_list, to_list, to_str


def lookup_error(key, table, what, exact):
    """Tcl_GetIndexFromObj's error for `key` (the empty key matches nothing,
    more than one abbreviation is ambiguous unless -exact)."""
    n_abbrev = sum(1 for t in table if t.startswith(key))
    kind = "ambiguous" if n_abbrev > 1 and not exact else "bad"
    tail = "must be " + choice_list(table) if table else "no valid options"
    return TclError(f'{kind} {what} "{key}": {tail}',
                    join_list(["TCL", "LOOKUP", "INDEX", what, key]))


def match_index(key, table, exact=False):
    """The entry of `table` that `key` selects (itself, or the one entry it
    abbreviates), else None."""
    if key in table:
        return key
    if exact or not key:
        return None
    hits = [t for t in table if t.startswith(key)]
    return hits[0] if len(hits) == 1 else None


def _prefix_match(interp, a):
    n = len(a)
    if n < 4:
        raise wrong_args("tcl::prefix match ?options? table string")
    exact = False
    what = "option"
    error_opts = None
    i = 2
    while i < n - 2:
        opt = get_index(to_str(a[i]), ["-error", "-exact", "-message"], "option")
        if opt == "-exact":
            exact = True
            i += 1
            continue
        if i + 1 >= n - 2:
            raise TclError(f"missing value for {opt}", "TCL OPERATION NOARG")
        if opt == "-message":
            what = to_str(a[i + 1])
        else:
            error_opts = list(to_list(a[i + 1]))
            if len(error_opts) % 2:
                raise TclError("error options must have an even number of elements",
                               "TCL VALUE DICTIONARY")
        i += 2
    table = [to_str(x) for x in to_list(a[n - 2])]
    key = to_str(a[n - 1])
    hit = match_index(key, table, exact)
    if hit is not None:
        return hit
    e = lookup_error(key, table, what, exact)
    if error_opts is None:
        raise e
    if not error_opts:
        return ""
    # -error OPTIONS: the message is returned as `return {*}OPTIONS -code error` would
    return cmd_return(interp, ["return"] + error_opts + ["-code", "1", e.message])


def _prefix_all(interp, a):
    if len(a) != 4:
        raise wrong_args("tcl::prefix all table string")
    key = to_str(a[3])
    return make_list([t for t in (to_str(x) for x in to_list(a[2])) if t.startswith(key)])


def _prefix_longest(interp, a):
    if len(a) != 4:
        raise wrong_args("tcl::prefix longest table string")
    key = to_str(a[3])
    hits = [t for t in (to_str(x) for x in to_list(a[2])) if t.startswith(key)]
    return os.path.commonprefix(hits) if hits else ""


cmd_prefix = make_ensemble("tcl::prefix", {
    "all": _prefix_all, "longest": _prefix_longest, "match": _prefix_match})

COMMANDS = {"::tcl::prefix": cmd_prefix}
