"""The `dict` ensemble of Tcl 8.6.

Dict values are rqs.tcl.values.TclDict (an ordered Python dict, keys as
strings).  Commands that change a dict held in a variable (`dict set`, `dict
incr`, `dict append`, `dict lappend`, `dict unset`) get the variable's own
TclDict through `interp.update_dict` and mutate it in place, so 200,000
`dict incr` calls on one variable take amortized O(1) each.
"""

import sys

from rqs.tcl.cmdargs import get_index, make_ensemble, wrong_args
from rqs.tcl.errors import TclError
from rqs.tcl.execute import CONTINUE, Sig, loop_exit
from rqs.tcl.strmatch import string_match
from rqs.tcl.values import (TclDict, TclList, integer_error, to_str, to_list, make_dict, make_list,
                            join_list, to_int, to_bool)
from rqs.tcl.values import to_dict as _values_to_dict


def to_dict(value):
    """The dict of a value, with the parse errors worded for dicts as Tcl does."""
    try:
        return _values_to_dict(value)
    except TclError as e:
        msg = e.message
        # the list error's kind (JUNK, BRACE, QUOTE) stays the last word of the code
        kind = e.errorcode.rsplit(" ", 1)[-1] if e.errorcode.startswith("TCL VALUE LIST ") else ""
        code = "TCL VALUE DICTIONARY" + (" " + kind if kind else "")
        if msg.startswith("unmatched open") and msg.endswith(" in list"):
            raise TclError(msg[:-len("list")] + "dict", code) from None
        if msg.startswith("list element in"):
            raise TclError("dict element in" + msg[len("list element in"):], code) from None
        raise


def _not_known(key):
    return TclError(f'key "{key}" not known in dictionary',
                    join_list(["TCL", "LOOKUP", "DICT", key]))


def _get_path(value, keys):
    """The value at the nested key path (dict get)."""
    for key in keys:
        d = to_dict(value)
        k = to_str(key)
        if k not in d:
            raise _not_known(k)
        value = d[k]
    return value


def _has_path(value, keys):
    """Whether the nested key path still exists (dict with writes back only then)."""
    try:
        _get_path(value, keys)
    except TclError:
        return False
    return True


def _set_path(d, keys, value):
    """Set value at the nested path below the mutable dict `d`."""
    for key in keys[:-1]:
        k = to_str(key)
        sub = d.get(k)
        sub = TclDict(dict(to_dict(sub))) if sub is not None else TclDict({})
        d[k] = sub
        d = sub.d
    d[to_str(keys[-1])] = value


def _var_dict(interp, name, check=None):
    """The TclDict held by variable `name`, for in-place change.

    The variable's value is checked first (parsed as a dict, then `check(d)`
    run on it), so an error leaves the variable exactly as it was, string
    form included, as in tclsh."""
    name = name if type(name) is str else to_str(name)
    f = interp.frame
    if f.is_proc and name not in f.vars and "(" not in name and "::" not in name:
        value = None        # a proc local not made yet (read_var would raise)
    else:
        try:
            value = interp.get_value(name)
        except TclError:
            value = None    # unset, or an array: update_dict reports it
    if value is not None and (check is not None or type(value) is not TclDict):
        d = to_dict(value)
        if check is not None:
            check(d)
    del value               # no extra reference, so the dict can change in place
    return interp.update_dict(name)


def _check_path(d, keys, final_must_exist=False):
    """Raise if the nested key path cannot be walked (dict set/unset)."""
    for k, key in enumerate(keys):
        ks = to_str(key)
        if ks not in d:
            if final_must_exist or k < len(keys) - 1 and final_must_exist:
                raise _not_known(ks)
            return
        if k < len(keys) - 1:
            d = to_dict(d[ks])


def _eval_body(interp, body, tail):
    """Run a body; `tail` is a fixed errorInfo line such as '(body of "dict with")'."""
    try:
        return interp.eval_body(body)
    except TclError as e:
        e.errorinfo += f"\n    {tail}"
        raise


def _two_vars(value, what):
    names = [to_str(x) for x in to_list(value)]
    if len(names) != 2:
        raise TclError("must have exactly two variable names",
                       join_list(["TCL", "SYNTAX", "dict", what]))
    return names


# ---------------------------------------------------------------- subcommands

def _dict_append(interp, argv):
    if len(argv) < 4:
        raise wrong_args("dict append dictVarName key ?value ...?")
    td = _var_dict(interp, argv[2])
    key = to_str(argv[3])
    old = td.d.get(key)
    td.d[key] = (to_str(old) if old is not None else "") + "".join(to_str(a) for a in argv[4:])
    td.invalidate()
    return td


def _dict_create(interp, argv):
    if len(argv) % 2:
        raise wrong_args("dict create ?key value ...?")
    d = {}
    for k in range(2, len(argv), 2):
        d[to_str(argv[k])] = argv[k + 1]
    return make_dict(d)


def _dict_exists(interp, argv):
    if len(argv) < 4:
        raise wrong_args("dict exists dictionary key ?key ...?")
    value = argv[2]
    for key in argv[3:]:
        try:
            d = to_dict(value)
        except TclError:
            return 0
        k = to_str(key)
        if k not in d:
            return 0
        value = d[k]
    return 1


def _each_entry(interp, names, d, body, context):
    """The rounds of dict filter/for/map: sets the key and value variables
    `names` to each entry of d in turn and yields (key, value, the body's
    value or signal)."""
    kname, vname = names
    for k, v in list(d.items()):
        interp.set_value(kname, k)
        interp.set_value(vname, v)
        yield k, v, interp.run_body(body, context)


def _dict_filter(interp, argv):
    if len(argv) < 4:
        raise wrong_args("dict filter dictionary filterType ?arg ...?")
    # Tcl's order: the filter type, the script form's words, then the dictionary
    kind = get_index(to_str(argv[3]), ["key", "script", "value"], "filterType")
    if kind in ("key", "value"):
        d = to_dict(argv[2])
        patterns = [to_str(p) for p in argv[4:]]
        out = {}
        for k, v in d.items():
            s = k if kind == "key" else to_str(v)
            if any(string_match(p, s) for p in patterns):
                out[k] = v
        return make_dict(out)
    if len(argv) != 6:
        raise wrong_args("dict filter dictionary script {keyVarName valueVarName} filterScript")
    out = {}
    names = _two_vars(argv[4], "filter")
    d = to_dict(argv[2])
    for k, v, result in _each_entry(interp, names, d, argv[5], '"dict filter" script'):
        if result.__class__ is Sig:
            if result is CONTINUE:
                continue
            return loop_exit(result, make_dict(out))
        if to_bool(result):
            out[k] = v
    return make_dict(out)


def _dict_for(interp, argv):
    if len(argv) != 5:
        raise wrong_args("dict for {keyVarName valueVarName} dictionary script")
    names = _two_vars(argv[2], "for")
    for _, _, r in _each_entry(interp, names, to_dict(argv[3]), argv[4], '"dict for" body'):
        if r.__class__ is Sig and r is not CONTINUE:
            return loop_exit(r, None)
        r = None    # (held, the body's last value is shared: lappend would copy it)
    return None


def _dict_get(interp, argv):
    if len(argv) < 3:
        raise wrong_args("dict get dictionary ?key ...?")
    if len(argv) == 3:
        value = argv[2]
        if type(value) is TclDict:
            return value
        return make_dict(dict(to_dict(value)))      # canonical form, as tclsh
    return _get_path(argv[2], argv[3:])


def _existing_int(v):
    """An integer for dict incr of a key the dict has: TclIncrObj's error."""
    try:
        return to_int(v)
    except TclError:
        raise integer_error(v) from None


def _dict_incr(interp, argv):
    # The benchmark hot path, written out: the held value is checked before
    # the increment (tclsh's order) and before anything changes.
    n = len(argv)
    if n != 4 and n != 5:
        raise wrong_args("dict incr dictVarName key ?increment?")
    name = argv[2]
    if type(name) is not str:
        name = to_str(name)
    key = argv[3]
    if type(key) is not str:
        key = to_str(key)
    try:
        value = interp.get_value(name)
    except TclError:
        value = None        # unset, or an array: update_dict reports it
    if value.__class__ is TclDict:
        old = value.d.get(key)
    elif value is not None:
        old = to_dict(value).get(key)
    else:
        old = None
    del value               # no extra reference, so the dict can change in place
    if old is not None and old.__class__ is not int:
        _existing_int(old)
    if n < 5:
        amount = 1
    elif old is None:
        amount = to_int(argv[4])        # TclParseNumber's error: TCL VALUE NUMBER
    else:
        amount = _existing_int(argv[4])
    td = interp.update_dict(name)
    d = td.d
    old = d.get(key)
    if old is None:
        d[key] = amount
    elif old.__class__ is int:
        d[key] = old + amount
    else:
        d[key] = to_int(old) + amount
    td._s = None
    return td


def _dict_info(interp, argv):
    if len(argv) != 3:
        raise wrong_args("dict info dictionary")
    d = to_dict(argv[2])
    return hash_table_stats(list(d))


def _tcl_string_hash(key):
    """TclHashObjKey: h = c0, then h = h*9 + c over the UTF-8 bytes (32 bits)."""
    data = key.encode("utf-8", "surrogatepass").replace(b"\0", b"\xc0\x80")
    if not data:
        return 0
    h = data[0]
    for c in data[1:]:
        h = (h + (h << 3) + c) & 0xFFFFFFFF
    return h


def hash_table_stats(keys):
    """Tcl_HashStats text for a table holding `keys` (as `dict info` shows)."""
    n = len(keys)
    buckets = 4
    while n >= buckets * 3:
        buckets *= 4
    counts = [0] * buckets
    for k in keys:
        counts[_tcl_string_hash(k) & (buckets - 1)] += 1
    histogram = [0] * 10
    overflow = 0
    average = 0.0
    for c in counts:
        if c < 10:
            histogram[c] += 1
        else:
            overflow += 1
        if c:
            average += (c + 1.0) * (c / n) / 2.0
    lines = [f"{n} entries in table, {buckets} buckets"]
    lines += [f"number of buckets with {i} entries: {histogram[i]}" for i in range(10)]
    lines.append(f"number of buckets with 10 or more entries: {overflow}")
    lines.append("average search distance for entry: %.1f" % average)
    return "\n".join(lines)


def _dict_keys(interp, argv):
    if len(argv) not in (3, 4):
        raise wrong_args("dict keys dictionary ?pattern?")
    d = to_dict(argv[2])
    if len(argv) == 4:
        pat = to_str(argv[3])
        return make_list([k for k in d if string_match(pat, k)])
    return make_list(list(d))


def _dict_lappend(interp, argv):
    if len(argv) < 4:
        raise wrong_args("dict lappend dictVarName key ?value ...?")
    key = to_str(argv[3])

    def check(d):
        if key in d:
            to_list(d[key])
    td = _var_dict(interp, argv[2], check)
    old = td.d.get(key)
    # a list only this dict holds grows in place (as Tcl appends to an
    # unshared list); held by the entry, `old` and getrefcount's argument
    if old.__class__ is TclList and sys.getrefcount(old) <= 3 and sys.getrefcount(old.items) <= 2:
        old.items.extend(argv[4:])
        old.invalidate()
    else:
        items = list(to_list(old)) if old is not None else []
        items.extend(argv[4:])
        td.d[key] = make_list(items)
    td.invalidate()
    return td


def _dict_map(interp, argv):
    if len(argv) != 5:
        raise wrong_args("dict map {keyVarName valueVarName} dictionary script")
    names = _two_vars(argv[2], "map")
    out = {}
    for _, _, result in _each_entry(interp, names, to_dict(argv[3]), argv[4], '"dict map" body'):
        if result.__class__ is Sig:
            if result is CONTINUE:
                continue
            return loop_exit(result)
        # the key is what the key variable holds after the body
        out[to_str(interp.get_value(names[0]))] = result
    return make_dict(out)


def _dict_merge(interp, argv):
    if len(argv) == 2:
        return ""
    out = dict(to_dict(argv[2]))
    changed = False
    for value in argv[3:]:
        d = to_dict(value)
        if d:
            out.update(d)
            changed = True
    # tclsh returns the first dict itself (its string form kept) if nothing
    # was merged into it
    return make_dict(out) if changed else argv[2]


def _dict_remove(interp, argv):
    if len(argv) < 3:
        raise wrong_args("dict remove dictionary ?key ...?")
    d = dict(to_dict(argv[2]))
    for key in argv[3:]:
        d.pop(to_str(key), None)
    return make_dict(d)


def _dict_replace(interp, argv):
    if len(argv) < 3 or len(argv) % 2 == 0:
        raise wrong_args("dict replace dictionary ?key value ...?")
    d = dict(to_dict(argv[2]))
    for k in range(3, len(argv), 2):
        d[to_str(argv[k])] = argv[k + 1]
    return make_dict(d)


def _dict_set(interp, argv):
    if len(argv) < 5:
        raise wrong_args("dict set dictVarName key ?key ...? value")
    keys = argv[3:-1]
    check = (lambda d: _check_path(d, keys)) if len(keys) > 1 else None
    td = _var_dict(interp, argv[2], check)
    _set_path(td.d, keys, argv[-1])
    td.invalidate()
    return td


def _dict_size(interp, argv):
    if len(argv) != 3:
        raise wrong_args("dict size dictionary")
    return len(to_dict(argv[2]))


def _dict_unset(interp, argv):
    if len(argv) < 4:
        raise wrong_args("dict unset dictVarName key ?key ...?")
    keys = argv[3:]

    def check(d):
        for key in keys[:-1]:
            k = to_str(key)
            if k not in d:
                raise _not_known(k)
            d = to_dict(d[k])
    td = _var_dict(interp, argv[2], check if len(keys) > 1 else None)
    d = td.d
    for key in keys[:-1]:
        k = to_str(key)
        if k not in d:
            raise _not_known(k)
        sub = TclDict(dict(to_dict(d[k])))
        d[k] = sub
        d = sub.d
    d.pop(to_str(keys[-1]), None)
    td.invalidate()
    return td


def _dict_values(interp, argv):
    if len(argv) not in (3, 4):
        raise wrong_args("dict values dictionary ?pattern?")
    d = to_dict(argv[2])
    if len(argv) == 4:
        pat = to_str(argv[3])
        return make_list([v for v in d.values() if string_match(pat, to_str(v))])
    return make_list(list(d.values()))


def _dict_update(interp, argv):
    if len(argv) < 6 or len(argv) % 2 == 1:
        raise wrong_args("dict update dictVarName key varName ?key varName ...? script")
    name = to_str(argv[2])
    d = to_dict(interp.get_value(name))
    pairs = [(to_str(argv[k]), to_str(argv[k + 1])) for k in range(3, len(argv) - 1, 2)]
    for key, var in pairs:
        if key in d:
            interp.set_value(var, d[key])
    try:
        result = _eval_body(interp, argv[-1], '(body of "dict update")')
    finally:
        if interp.var_exists(name):
            # read first: a variable may be the dictionary variable itself
            values = [(key, interp.get_value(var) if interp.var_exists(var) else None)
                      for key, var in pairs]
            td = interp.update_dict(name)
            for key, v in values:
                if v is not None:
                    td.d[key] = v
                else:
                    td.d.pop(key, None)
            td.invalidate()
    return result


def _dict_with(interp, argv):
    if len(argv) < 4:
        raise wrong_args("dict with dictVarName ?key ...? script")
    name = to_str(argv[2])
    keys = argv[3:-1]
    inner = to_dict(_get_path(interp.get_value(name), keys))
    original_keys = list(inner)
    for key, value in inner.items():
        interp.set_value(key, value)
    try:
        result = _eval_body(interp, argv[-1], '(body of "dict with")')
    finally:
        if interp.var_exists(name) and _has_path(interp.get_value(name), keys):
            # read first: a key's variable may be the dictionary variable itself
            values = [(key, interp.get_value(key) if interp.var_exists(key) else None)
                      for key in original_keys]
            td = interp.update_dict(name)
            target = td.d
            holder = None
            for key in keys:
                k = to_str(key)
                sub = TclDict(dict(to_dict(target.get(k, ""))))
                target[k] = sub
                holder = sub
                target = sub.d
            for key, v in values:
                if v is not None:
                    target[key] = v
                else:
                    target.pop(key, None)
            if holder is not None:
                holder.invalidate()
            td.invalidate()
    return result


_SUBCOMMANDS = {
    "append": _dict_append, "create": _dict_create, "exists": _dict_exists,
    "filter": _dict_filter, "for": _dict_for, "get": _dict_get, "incr": _dict_incr,
    "info": _dict_info, "keys": _dict_keys, "lappend": _dict_lappend, "map": _dict_map,
    "merge": _dict_merge, "remove": _dict_remove, "replace": _dict_replace,
    "set": _dict_set, "size": _dict_size, "unset": _dict_unset, "update": _dict_update,
    "values": _dict_values, "with": _dict_with,
}
cmd_dict = make_ensemble("dict", _SUBCOMMANDS)


COMMANDS = {"dict": cmd_dict}
