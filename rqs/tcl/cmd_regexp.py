"""The `regexp` and `regsub` commands over rqs.tcl.regex, and the compiled
form of `regexp` (which alone takes a prefix of -nocase)."""

from rqs.tcl.cmdargs import get_index, wrong_args
from rqs.tcl.errors import TclError
from rqs.tcl.parser import Word
from rqs.tcl.regex import compile_regex
from rqs.tcl.values import make_list, to_index, to_str


_REGEXP_OPTIONS = ["-all", "-about", "-indices", "-inline", "-expanded", "-line",
                   "-linestop", "-lineanchor", "-nocase", "-start", "--"]
_REGSUB_OPTIONS = ["-all", "-nocase", "-expanded", "-line", "-linestop", "-lineanchor",
                   "-start", "--"]


def _options(argv, names, usage, minimum):
    """Parse leading switches; returns (dict of switches, index of first arg)."""
    opts = {"start": None}
    i = 1
    while i < len(argv):
        word = to_str(argv[i])
        if not word.startswith("-"):
            break
        # Tcl_GetIndexFromObj(..., TCL_EXACT): no abbreviations at run time
        word = get_index(word, names, exact=True)
        i += 1
        if word == "--":
            break
        if word == "-start":
            if i >= len(argv):
                raise wrong_args(usage)
            to_index(argv[i], 0)        # checked here, before the arguments are counted
            opts["start"] = argv[i]
            i += 1
        elif word == "-line":
            opts["linestop"] = opts["lineanchor"] = True
        else:
            opts[word[1:]] = True
    if len(argv) - i < minimum:
        raise wrong_args(usage)
    return opts, i


def _compile_from(opts, pattern):
    return compile_regex(to_str(pattern), nocase=opts.get("nocase", False),
                         expanded=opts.get("expanded", False),
                         linestop=opts.get("linestop", False),
                         lineanchor=opts.get("lineanchor", False))


def _start_offset(opts, s):
    """(offset, notbol): the -start offset clamped to the string, and whether
    the match does not begin at the string's start (a -start past 0, as Tcl
    decides before clamping: `regexp -start 2 {^$} {}` is 0)."""
    if opts["start"] is None:
        return 0, False
    # for -start, "end" is the position after the last character
    k = to_index(opts["start"], len(s) + 1)
    return min(max(k, 0), len(s)), k > 0


def cmd_regexp(interp, argv):
    """regexp ?switches? exp string ?matchVar? ?subMatchVar ...?"""
    usage = "regexp ?-option ...? exp string ?matchVar? ?subMatchVar ...?"
    opts, i = _options(argv, _REGEXP_OPTIONS, usage, 1)
    if opts.get("about"):
        rx = _compile_from(opts, argv[i])
        return make_list([rx.groups, make_list(list(rx.about))])
    if len(argv) - i < 2:
        raise wrong_args(usage)
    rx = _compile_from(opts, argv[i])
    s = to_str(argv[i + 1])
    names = [to_str(a) for a in argv[i + 2:]]
    inline = opts.get("inline", False)
    if inline and names:
        raise TclError("regexp match variables not allowed when using -inline",
                       "TCL OPERATION REGEXP MIX_VAR_INLINE")
    indices = opts.get("indices", False)
    want_all = opts.get("all", False)
    offset, notbol = _start_offset(opts, s)
    count = 0
    results = []
    last = None
    nvalues = rx.groups + 1 if inline else len(names)
    while True:
        m = rx.search_at(s, offset, notbol)
        if m is None:
            break
        count += 1
        last = m
        if inline:
            results += _match_values(m, nvalues, indices)
        if not want_all:
            break
        offset = m.end() + (1 if m.end() == m.start() else 0)
        if offset >= len(s):
            break
    if inline:
        return make_list(results)
    if last is not None:
        for name, value in zip(names, _match_values(last, len(names), indices)):
            interp.set_value(name, value)
    return count if want_all else (1 if count else 0)


def _match_values(m, count, indices):
    """Match and group values (strings or index pairs) of one match."""
    values = []
    for g in range(count):
        if g > m.ngroups:
            values.append(make_list([-1, -1]) if indices else "")
            continue
        start, end = m.span(g)
        if indices:
            values.append(make_list([start, end - 1]) if start >= 0 else make_list([-1, -1]))
        else:
            values.append(m.group(g))
    return values


def _parse_subspec(spec):
    """Split a regsub replacement into literal strings and group numbers."""
    parts = []
    text = []
    i = 0
    n = len(spec)
    while i < n:
        c = spec[i]
        if c == "&":
            parts.append("".join(text))
            text = []
            parts.append(0)
        elif c == "\\" and i + 1 < n:
            d = spec[i + 1]
            if d.isdigit() and d.isascii():
                parts.append("".join(text))
                text = []
                parts.append(int(d))
                i += 1
            elif d in "&\\":
                text.append(d)
                i += 1
            else:
                text.append(c)
        else:
            text.append(c)
        i += 1
    parts.append("".join(text))
    return parts


def _expand(parts, m):
    out = []
    for part in parts:
        if type(part) is int:
            if part <= m.ngroups:
                out.append(m.group(part))
        else:
            out.append(part)
    return "".join(out)


def cmd_regsub(interp, argv):
    """regsub ?switches? exp string subSpec ?varName?"""
    usage = "regsub ?-option ...? exp string subSpec ?varName?"
    opts, i = _options(argv, _REGSUB_OPTIONS, usage, 3)
    if len(argv) - i > 4:
        raise wrong_args(usage)
    pattern = to_str(argv[i])
    rx = _compile_from(opts, pattern)
    s = to_str(argv[i + 1])
    spec = to_str(argv[i + 2])
    want_all = opts.get("all", False)
    offset, notbol = _start_offset(opts, s)
    if pattern == "" and want_all and offset == 0 and "&" not in spec and "\\" not in spec:
        # Tcl's literal fast path: an empty pattern inserts before each character.
        result = "".join(spec + c for c in s)
        count = len(s)
    else:
        parts = _parse_subspec(spec)
        out = [s[:offset]]
        count = 0
        n = len(s)
        while offset <= n:
            m = rx.search_at(s, offset, notbol)
            if m is None:
                break
            count += 1
            start, end = m.span()
            out.append(s[offset:start])
            out.append(_expand(parts, m))
            if end == offset:
                # an empty match at the offset: copy one character and move on
                out.append(s[offset:offset + 1])
                offset += 1
            else:
                offset = end
                if start == end:
                    out.append(s[offset:offset + 1])
                    offset += 1
            if not want_all:
                break
        out.append(s[offset:])
        result = "".join(out)
    if len(argv) - i == 4:
        interp.set_value(to_str(argv[i + 3]), result)
        return count
    return result


def compile_regexp(compiler, words, ctx, generic):
    """TclCompileRegexpCmd's shape, `regexp ?-nocase? ?--? RE STRING` with
    literal switches, takes any prefix of -nocase of two characters or more
    (the run-time command takes none): spell it out for the run-time call.
    Any other shape is left to the plain call."""
    if len(words) < 3:
        return None
    i, seen_last, nocase = 1, False, False
    while i < len(words) - 2:
        word = words[i].literal
        if word == "--":
            seen_last = True
            i += 1
            break
        if word is None or len(word) < 2 or not "-nocase".startswith(word):
            return None
        nocase = True
        i += 1
    pattern = words[i].literal if i < len(words) else None
    if len(words) - i != 2 or not nocase or (pattern is not None and
                                             pattern.startswith("-") and not seen_last):
        return None
    spelled = [w if w.literal is None or w.literal == "--" or k == 0 or k >= i
               else Word(["-nocase"], pos=w.pos) for k, w in enumerate(words)]
    return compiler.generic_command(spelled, ctx)


COMMANDS = {"regexp": cmd_regexp, "regsub": cmd_regsub}
