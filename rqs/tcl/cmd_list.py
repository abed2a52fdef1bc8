"""List commands: list llength lindex lrange linsert lreplace lsearch lsort
lset lreverse lrepeat lassign concat join split.

Every command follows tclsh 8.6: the same results, the same list quoting
(through rqs.tcl.values) and the same error messages.  `lsort` is a stable
sort (as Tcl's merge sort); `-unique` keeps the last of equal elements.
"""

import math

from rqs.tcl.cmdargs import get_index, wrong_args
from rqs.tcl.errors import TclError
from rqs.tcl.values import (concat, TclList, to_str, to_list, make_list, to_int, to_double,
                     to_index, index_spec, join_list, to_c_int, to_wide)
from rqs.tcl.regex import compile_regex
from rqs.tcl.strmatch import string_match


def _call_prefix(interp, prefix, args):
    """Call the command prefix `prefix` (a list value) with extra `args`."""
    return interp.call_command(list(to_list(prefix)) + list(args))


# ---------------------------------------------------------------- basics

def cmd_list(interp, argv):
    """list ?arg ...?"""
    return make_list(list(argv[1:]))


def cmd_llength(interp, argv):
    """llength list"""
    if len(argv) != 2:
        raise wrong_args("llength list")
    return len(to_list(argv[1]))


def index_path(value, indices):
    """The element of `value` reached by the index list `indices` (lindex,
    as TclLindexFlat: each level's list parsed before its index is read; past
    the end, the indices left are still checked)."""
    for k, idx in enumerate(indices):
        items = to_list(value)
        end, off = index_spec(idx)
        i = len(items) - 1 + off if end else off
        if i < 0 or i >= len(items):
            for rest in indices[k + 1:]:
                index_spec(rest)
            return ""
        value = items[i]
    return value


def cmd_lindex(interp, argv):
    """lindex list ?index ...?"""
    if len(argv) == 3:
        # one word (TclLindexList): read as an index unless it is a list
        # value already, else as a list of indices
        idx = argv[2]
        if type(idx) is int:        # (a computed index: the common case)
            items = to_list(argv[1])
            return items[idx] if 0 <= idx < len(items) else ""
        try:
            if type(idx) is TclList:
                raise TclError("")
            end, off = index_spec(idx)
        except TclError:
            try:
                path = to_list(idx)
            except TclError:
                path = [idx]        # not a list of indices: the error is the bad index
            return index_path(argv[1], path)
        items = to_list(argv[1])
        i = len(items) - 1 + off if end else off
        return items[i] if 0 <= i < len(items) else ""
    if len(argv) < 2:
        raise wrong_args("lindex list ?index ...?")
    if len(argv) == 2:
        return argv[1]
    return index_path(argv[1], argv[2:])


def cmd_concat(interp, argv):
    """concat ?arg ...?: join the trimmed arguments with single spaces."""
    return concat(argv[1:])


def cmd_join(interp, argv):
    """join list ?joinString?"""
    if len(argv) not in (2, 3):
        raise wrong_args("join list ?joinString?")
    sep = to_str(argv[2]) if len(argv) == 3 else " "
    return sep.join(to_str(x) for x in to_list(argv[1]))


def cmd_split(interp, argv):
    """split string ?splitChars?"""
    if len(argv) not in (2, 3):
        raise wrong_args("split string ?splitChars?")
    s = to_str(argv[1])
    chars = to_str(argv[2]) if len(argv) == 3 else " \n\t\r"
    if not s:
        return make_list([])
    if not chars:
        return make_list(list(s))
    if len(chars) == 1:
        return make_list(s.split(chars))
    # every split character made the first one, then one split at C speed
    c0 = chars[0]
    return make_list(s.translate({ord(c): c0 for c in chars[1:]}).split(c0))


# ---------------------------------------------------------------- ranges

def cmd_lrange(interp, argv):
    """lrange list first last"""
    if len(argv) != 4:
        raise wrong_args("lrange list first last")
    items = to_list(argv[1])
    n = len(items)
    first = to_index(argv[2], n)
    last = to_index(argv[3], n)
    if first < 0:
        first = 0
    if last >= n:
        last = n - 1
    if first > last:
        return ""
    if first == 0 and last == n - 1:
        return argv[1] if type(argv[1]) is TclList else TclList(list(items))
    return TclList(items[first:last + 1])


def cmd_linsert(interp, argv):
    """linsert list index ?element ...?"""
    if len(argv) < 3:
        raise wrong_args("linsert list index ?element ...?")
    items = to_list(argv[1])
    n = len(items)
    # end (also written e or en) means after the last element for linsert
    i = to_index(argv[2], n + 1)
    i = min(max(i, 0), n)
    return make_list(items[:i] + list(argv[3:]) + items[i:])


def cmd_lreplace(interp, argv):
    """lreplace list first last ?element ...?"""
    if len(argv) < 4:
        raise wrong_args("lreplace list first last ?element ...?")
    items = to_list(argv[1])
    n = len(items)
    first = min(max(to_index(argv[2], n), 0), n)
    last = to_index(argv[3], n)
    if last < first:
        last = first - 1
    last = min(last, n - 1)
    return make_list(items[:first] + list(argv[4:]) + items[last + 1:])


def cmd_lreverse(interp, argv):
    """lreverse list"""
    if len(argv) != 2:
        raise wrong_args("lreverse list")
    return make_list(list(reversed(to_list(argv[1]))))


def cmd_lrepeat(interp, argv):
    """lrepeat count ?value ...?"""
    if len(argv) < 2:
        raise wrong_args("lrepeat count ?value ...?")
    count = to_c_int(argv[1])
    if count < 0:
        raise TclError(f'bad count "{count}": must be integer >= 0',
                       "TCL OPERATION LREPEAT NEGARG")
    if count * len(argv[2:]) > _LIST_MAX:
        raise TclError(f"max length of a Tcl list ({_LIST_MAX} elements) exceeded",
                       "TCL MEMORY")
    return make_list(list(argv[2:]) * count)


# tclsh 8.6 (64-bit): the most elements a list may hold
_LIST_MAX = 536870909


def cmd_lassign(interp, argv):
    """lassign list ?varName ...?: returns the unassigned elements."""
    if len(argv) < 2:
        raise wrong_args("lassign list ?varName ...?")
    items = to_list(argv[1])
    names = argv[2:]
    for k, name in enumerate(names):
        interp.set_value(to_str(name), items[k] if k < len(items) else "")
    return make_list(list(items[len(names):]))


# ---------------------------------------------------------------- lset

def _lset_path(value, indices, new):
    """A copy of list `value` with the element at `indices` replaced by `new`."""
    items = list(to_list(value))
    i = to_index(indices[0], len(items))
    if i < 0 or i > len(items):
        raise TclError("list index out of range", "TCL OPERATION LSET BADINDEX")
    if len(indices) > 1:
        if i == len(items):
            raise TclError("list index out of range", "TCL OPERATION LSET BADINDEX")
        new = _lset_path(items[i], indices[1:], new)
    if i == len(items):
        items.append(new)
    else:
        items[i] = new
    return make_list(items)


def cmd_lset(interp, argv):
    """lset listVar ?index? ?index ...? value"""
    if len(argv) < 3:
        raise wrong_args("lset listVar ?index? ?index ...? value")
    name = to_str(argv[1])
    new = argv[-1]
    if len(argv) == 3:
        indices = []
    elif len(argv) == 4:
        idx = argv[2]
        indices = [idx] if type(idx) is int else list(to_list(idx))
    else:
        indices = list(argv[2:-1])
    current = interp.get_value(name)      # raises "can't read" when unset
    if not indices:
        return interp.set_value(name, new)
    if len(indices) == 1:
        # Fast path: mutate the variable's own list in place.
        del current
        lst = interp.update_list(name)
        items = lst.items
        i = to_index(indices[0], len(items))
        if i < 0 or i > len(items):
            raise TclError("list index out of range", "TCL OPERATION LSET BADINDEX")
        if i == len(items):
            items.append(new)
        else:
            items[i] = new
        lst.invalidate()
        return lst
    result = _lset_path(current, indices, new)
    del current
    return interp.set_value(name, result)


# ---------------------------------------------------------------- comparison

def dictionary_compare(left, right):
    """Tcl's DictionaryCompare: case-insensitive, digit runs compared as numbers,
    case and leading zeros as tie-breakers.  Returns <0, 0 or >0."""
    secondary = 0
    i = j = 0
    nl, nr = len(left), len(right)
    while True:
        if i < nl and j < nr and left[i].isdigit() and right[j].isdigit() \
                and left[i].isascii() and right[j].isascii():
            zeros = 0
            while j + 1 < nr and right[j] == "0" and right[j + 1].isdigit():
                j += 1
                zeros -= 1
            while i + 1 < nl and left[i] == "0" and left[i + 1].isdigit():
                i += 1
                zeros += 1
            if secondary == 0:
                secondary = zeros
            diff = 0
            while True:
                if diff == 0:
                    diff = ord(left[i]) - ord(right[j])
                i += 1
                j += 1
                rd = j < nr and right[j].isdigit() and right[j].isascii()
                ld = i < nl and left[i].isdigit() and left[i].isascii()
                if not rd:
                    if ld:
                        return 1
                    if diff:
                        return diff
                    break
                elif not ld:
                    return -1
            continue
        if i >= nl or j >= nr:
            diff = (ord(left[i]) if i < nl else 0) - (ord(right[j]) if j < nr else 0)
            break
        cl, cr = left[i], right[j]
        diff = ord(cl.lower()[0]) - ord(cr.lower()[0])
        if diff:
            return diff
        if secondary == 0:
            if cl.isupper() and cr.islower():
                secondary = -1
            elif cr.isupper() and cl.islower():
                secondary = 1
        i += 1
        j += 1
    if diff == 0:
        diff = secondary
    return diff


def dictionary_key(s):
    """A sort key ordering strings exactly as dictionary_compare does: tokens
    are lower-cased characters or digit runs (compared by value, placed among
    the characters where digits are), then the tie-breakers (leading zeros,
    upper before lower case) in the order they occur."""
    primary = []
    secondary = []
    i = 0
    n = len(s)
    while i < n:
        c = s[i]
        if c.isdigit() and c.isascii():
            j = i
            while j < n and s[j].isdigit() and s[j].isascii():
                j += 1
            run = s[i:j]
            digits = run.lstrip("0") or "0"
            primary.append((48, len(digits), digits))
            secondary.append(len(run) - len(digits))
            i = j
        else:
            low = c.lower()
            primary.append((ord(low[0]),))
            secondary.append(0 if c.isupper() else 1)
            i += 1
    return (primary, secondary)


def _real_key(v):
    x = to_double(v)
    if math.isnan(x):
        raise TclError("floating point value is Not a Number", "TCL VALUE DOUBLE NAN")
    return x


_WIDE_MIN, _WIDE_MAX = -(1 << 63), (1 << 63) - 1


def _sort_key(kind, nocase):
    """A key function mapping an element value to a comparable key."""
    if kind == "integer":
        return to_wide                  # (Tcl_GetWideIntFromObj: 64 bits, wrapped)
    if kind == "real":
        return _real_key
    if kind == "dictionary":
        return lambda v: dictionary_key(to_str(v))
    if nocase:
        return lambda v: to_str(v).lower()
    return to_str


def _sublist_element(value, indices):
    """The element at nested `indices` of `value`, with lsort's error message."""
    for idx in indices:
        items = to_list(value)
        i = to_index(idx, len(items))
        if i < 0 or i >= len(items):
            raise TclError(f'element {i} missing from sublist "{to_str(value)}"',
                           "TCL OPERATION LSORT INDEXFAILED")
        value = items[i]
    return value


# ---------------------------------------------------------------- lsort

def tcl_merge_sort(items, compare, unique=False):
    """Tcl's lsort merge sort (tclCmdIL.c): the same comparisons in the same
    order, so a -command sees its arguments as tclsh passes them.  Stable;
    with `unique`, of two equal elements the earlier one is dropped."""
    sublists = []
    for item in items:
        merged = [item]
        j = 0
        while j < len(sublists) and sublists[j] is not None:
            merged = _merge(sublists[j], merged, compare, unique)
            sublists[j] = None
            j += 1
        if j == len(sublists):
            sublists.append(merged)
        else:
            sublists[j] = merged
    result = None
    for sub in sublists:
        if sub is not None:
            result = sub if result is None else _merge(sub, result, compare, unique)
    return result or []


def _merge(left, right, compare, unique):
    out = []
    i = j = 0
    while i < len(left) and j < len(right):
        c = compare(left[i], right[j])
        if c > 0:
            out.append(right[j])
            j += 1
        elif c == 0 and unique:
            # drop the left one, keep the right one (the later element)
            i += 1
            out.append(right[j])
            j += 1
        else:
            out.append(left[i])
            i += 1
    out += left[i:]
    out += right[j:]
    return out


_LSORT_OPTIONS = ["-ascii", "-command", "-decreasing", "-dictionary", "-increasing",
                  "-index", "-indices", "-integer", "-nocase", "-real", "-stride",
                  "-unique"]


def cmd_lsort(interp, argv):
    """lsort ?-option value ...? list"""
    if len(argv) < 2:
        raise wrong_args("lsort ?-option value ...? list")
    kind = "ascii"
    nocase = decreasing = unique = want_indices = False
    command = None
    index = None
    stride = 1
    i = 1
    last = len(argv) - 1
    while i < last:
        opt = get_index(to_str(argv[i]), _LSORT_OPTIONS)
        if opt in ("-ascii", "-dictionary", "-integer", "-real"):
            kind = opt[1:]
        elif opt == "-nocase":
            nocase = True
        elif opt == "-increasing":
            decreasing = False
        elif opt == "-decreasing":
            decreasing = True
        elif opt == "-unique":
            unique = True
        elif opt == "-indices":
            want_indices = True
        elif opt == "-command":
            if i + 1 >= last:
                raise TclError('"-command" option must be followed by comparison command',
                               "TCL ARGUMENT MISSING")
            i += 1
            command = argv[i]
            kind = "command"
        elif opt == "-index":
            index = _index_option(argv, i, last)
            i += 1
        elif opt == "-stride":
            if i + 1 >= last:
                raise TclError('"-stride" option must be followed by stride length',
                               "TCL ARGUMENT MISSING")
            i += 1
            stride = to_c_int(argv[i])     # (TclGetIntFromObj)
            if stride < 2:
                raise TclError("stride length must be at least 2",
                               "TCL OPERATION LSORT BADSTRIDE")
        i += 1
    items = to_list(argv[last])
    if stride > 1:
        if len(items) % stride:
            raise TclError("list size must be a multiple of the stride length",
                           "TCL OPERATION LSORT BADSTRIDE")
        if index:
            first = to_index(index[0], stride)
            if first < 0 or first >= stride:
                raise TclError('when used with "-stride", the leading "-index" value must '
                               "be within the group", "TCL OPERATION LSORT BADINDEX")
            index = [first] + index[1:]
        else:
            index = [0]
        groups = [items[k:k + stride] for k in range(0, len(items), stride)]
        elements = [make_list(g) for g in groups]
    else:
        groups = None
        elements = items
    if index:
        # element by element with the key conversion below: the first error met is Tcl's
        keys_src = (_sublist_element(e, index) for e in elements)
        if kind == "command":
            keys_src = list(keys_src)
    else:
        keys_src = elements
    order = list(range(len(elements)))
    if kind == "command":
        def compare(a, b):
            try:
                result = _call_prefix(interp, command, [keys_src[a], keys_src[b]])
            except TclError as e:
                if e.errorinfo is not None:
                    words = list(to_list(command)) + [keys_src[a], keys_src[b]]
                    e.errorinfo += (f'\n    invoked from within\n"{join_list(words)}"'
                                    "\n    (-compare command)")
                    e.logged = False
                raise
            try:
                return to_int(result)
            except TclError:
                raise TclError("-compare command returned non-integer result") from None
        sign = -1 if decreasing else 1
        order = tcl_merge_sort(order, lambda a, b: sign * compare(a, b), unique)
        unique = False      # done by the merge, as in tclsh
    else:
        keyf = _sort_key(kind, nocase)
        if groups is None and not index and not unique and not want_indices:
            # the elements themselves sorted by their keys: the same stable
            # order as the index sort below, without the index lists
            if kind == "integer" and all(x.__class__ is int and _WIDE_MIN <= x <= _WIDE_MAX
                                         for x in elements):
                return make_list(sorted(elements, reverse=decreasing))
            return make_list(sorted(elements, key=keyf, reverse=decreasing))
        keys = [keyf(k) for k in keys_src]
        order.sort(key=keys.__getitem__, reverse=decreasing)
        cmp_equal = lambda a, b: keys[a] == keys[b]
    if unique:
        kept = []
        for pos in order:
            if kept and cmp_equal(kept[-1], pos):
                kept[-1] = pos
            else:
                kept.append(pos)
        order = kept
    if want_indices:
        if groups is not None:
            return make_list([k * stride + m for k in order for m in range(stride)])
        return make_list(order)
    if groups is not None:
        return make_list([x for k in order for x in groups[k]])
    return make_list([elements[k] for k in order])


def _index_option(argv, i, last):
    """The checked list of indices given to the -index option at argv[i] (lsort, lsearch)."""
    if i + 1 >= last:
        raise TclError('"-index" option must be followed by list index', "TCL ARGUMENT MISSING")
    index = list(to_list(argv[i + 1]))
    for idx in index:
        # a negative index, or one past the end, selects from no list (Tcl checks first)
        at0, at_far = to_index(idx, 0), to_index(idx, 1000)
        if (at0 == at_far and at0 < 0) or (at0 != at_far and at_far > 999):
            raise TclError(f'index "{to_str(idx)}" cannot select an element from any list',
                           "TCL VALUE INDEXOUTOFRANGE")
    return index


# ---------------------------------------------------------------- lsearch

_LSEARCH_OPTIONS = ["-all", "-ascii", "-bisect", "-decreasing", "-dictionary", "-exact",
                    "-glob", "-increasing", "-index", "-inline", "-integer", "-nocase",
                    "-not", "-real", "-regexp", "-sorted", "-start", "-subindices"]


def cmd_lsearch(interp, argv):
    """lsearch ?-option value ...? list pattern"""
    usage = "lsearch ?-option value ...? list pattern"
    if len(argv) < 3:
        raise wrong_args(usage)
    mode = "glob"
    kind = "ascii"
    nocase = want_all = inline = negate = decreasing = subindices = bisect = False
    start = None
    index = None
    i = 1
    last = len(argv) - 2
    while i < last:
        opt = get_index(to_str(argv[i]), _LSEARCH_OPTIONS)
        if opt in ("-exact", "-glob", "-regexp", "-sorted"):
            mode = opt[1:]
        elif opt in ("-ascii", "-dictionary", "-integer", "-real"):
            kind = opt[1:]
        elif opt == "-all":
            want_all = True
        elif opt == "-inline":
            inline = True
        elif opt == "-not":
            negate = True
        elif opt == "-nocase":
            nocase = True
        elif opt == "-increasing":
            decreasing = False
        elif opt == "-decreasing":
            decreasing = True
        elif opt == "-subindices":
            subindices = True
        elif opt == "-bisect":
            bisect = True
            mode = "sorted"
        elif opt == "-start":
            if i + 1 >= last:
                raise TclError("missing starting index", "TCL ARGUMENT MISSING")
            i += 1
            start = argv[i]
        elif opt == "-index":
            index = _index_option(argv, i, last)
            i += 1
        i += 1
    if subindices and index is None:
        raise TclError("-subindices cannot be used without -index option",
                       "TCL OPERATION LSEARCH BAD_OPTION_MIX")
    if bisect and (want_all or negate):
        raise TclError("-bisect is not compatible with -all or -not",
                       "TCL OPERATION LSEARCH BAD_OPTION_MIX")
    items = to_list(argv[-2])
    pattern = argv[-1]
    n = len(items)
    first = 0
    if mode == "regexp":
        # tclsh compiles the pattern before anything else can end the search
        compile_regex(to_str(pattern), nocase=nocase)
    if start is not None:
        first = max(to_index(start, n), 0)
        if first > n - 1:
            # tclsh returns "no match" before looking at the pattern
            return "" if (inline or want_all) else -1
    if index:
        keys = lambda k: _sublist_element(items[k], index)
    else:
        keys = lambda k: items[k]

    def result_of(k):
        if inline:
            # tclsh 8.6 gives the sub-element only together with -all
            if subindices and want_all:
                return keys(k)
            return items[k]
        if subindices:
            return make_list([k] + [to_index(x, len(to_list(_sublist_element(items[k], index[:m]))))
                                    for m, x in enumerate(index)])
        return k

    if mode == "sorted" and not want_all and not negate:
        # Tcl's binary search over [first, n): the leftmost equal element,
        # or with -bisect the last element <= pattern (>= when decreasing),
        # else first - 1.
        keyf = _sort_key(kind, nocase)
        target = keyf(pattern)
        lower, upper = first - 1, n
        found = -1
        while lower + 1 < upper:
            mid = (lower + upper) // 2
            km = keyf(keys(mid))
            if km == target:
                found = mid
                if bisect:
                    lower = mid
                else:
                    upper = mid
            elif (km < target) != decreasing:
                lower = mid
            else:
                upper = mid
        if bisect and found < 0:
            found = lower
        if found < 0:
            return "" if inline else -1
        return result_of(found)

    matcher = _element_matcher(mode, kind, nocase, pattern)
    hits = []
    for k in range(first, n):
        if matcher(keys(k)) != negate:
            if not want_all:
                return result_of(k)
            hits.append(result_of(k))
    if want_all:
        return make_list(hits)
    return "" if inline else -1


def _element_matcher(mode, kind, nocase, pattern):
    """A predicate telling whether an element matches `pattern` under `mode`."""
    if mode == "regexp":
        rx = compile_regex(to_str(pattern), nocase=nocase)
        return lambda v: rx.search(to_str(v)) is not None
    if mode == "glob":
        pat = to_str(pattern)
        return lambda v: string_match(pat, to_str(v), nocase)
    # exact or sorted-with--all/-not
    # -integer and -real read the pattern and each element looked at as Tcl
    # does (Tcl_GetWideIntFromObj, Tcl_GetDoubleFromObj): a bad one is an error
    if kind == "integer":
        target = to_wide(pattern)
        return lambda v: to_wide(v) == target
    if kind == "real":
        target = _real_key(pattern)
        return lambda v: _real_key(v) == target
    if kind == "dictionary":
        pat = to_str(pattern)
        return lambda v: dictionary_compare(to_str(v), pat) == 0
    pat = to_str(pattern)
    if nocase:
        pat = pat.lower()
        return lambda v: to_str(v).lower() == pat
    return lambda v: to_str(v) == pat


COMMANDS = {
    "list": cmd_list,
    "llength": cmd_llength,
    "lindex": cmd_lindex,
    "lrange": cmd_lrange,
    "linsert": cmd_linsert,
    "lreplace": cmd_lreplace,
    "lreverse": cmd_lreverse,
    "lrepeat": cmd_lrepeat,
    "lassign": cmd_lassign,
    "lset": cmd_lset,
    "lsort": cmd_lsort,
    "lsearch": cmd_lsearch,
    "concat": cmd_concat,
    "join": cmd_join,
    "split": cmd_split,
}
