"""Option parsing for RQS commands: `cmd fixed... ?-opt value? ?-flag?`.

    spec = {"-low": DOUBLE, "-high": DOUBLE, "-status": FLAG,
            "-world": points(2), "-npts": INT}
    opts = parse_options(argv, spec, start=2)   # {"-low": 0.0, "-status": True}

Only the options given appear in the result; callers supply defaults.
Errors follow Tcl's wording: `bad option "-x": must be -a, -b, or -c`
and `value for "-low" missing`.  An option may be abbreviated to any
unique prefix, as with Tcl_GetIndexFromObj.
"""

from rqs.tcl.cmdargs import choice_list, get_index  # noqa: F401 (choice_list: API)
from rqs.tcl.errors import TclError
from rqs.tcl.values import get_bool, get_double, get_int, split_list


class Kind:
    """How many words an option takes and how each is converted."""

    def __init__(self, nargs, convert, describe):
        self.nargs = nargs
        self.convert = convert
        self.describe = describe


def _double(word):
    return get_double(word)


def _int(word):
    return get_int(word)


def _bool(word):
    return get_bool(word)


def _str(word):
    return word


FLAG = Kind(0, None, "")
DOUBLE = Kind(1, _double, "a floating-point number")
INT = Kind(1, _int, "an integer")
BOOL = Kind(1, _bool, "a boolean")
STR = Kind(1, _str, "a string")


def parse_point(word, sizes=(3,), default_w=None):
    """A point datatype (C.1): a list of numbers whose length is in `sizes`."""
    items = split_list(word)
    if len(items) not in sizes:
        want = " or ".join(str(n) for n in sizes)
        raise TclError(f'expected a point of {want} numbers but got "{word}"')
    coords = [get_double(x) for x in items]
    if default_w is not None and len(coords) == 3:
        coords.append(default_w)
    return coords


POINT = Kind(1, parse_point, "a point {x y z}")


def points(n):
    """An option followed by n points, e.g. -world {x y z} {x y z}."""
    return Kind(n, parse_point, f"{n} points")


def choice(*words):
    """An option whose value is one of `words` (unique prefixes accepted)."""

    def convert(word):
        return match_choice(word, words, "value")

    return Kind(1, convert, "one of " + ", ".join(words))


def match_choice(word, names, what="option"):
    """Exact match or unique prefix of one of `names` (listed sorted in the
    error), else Tcl's 'bad ...' / 'ambiguous ...' error."""
    return get_index(word, sorted(names), what)


def parse_options(argv, spec, start=1):
    """Parse argv[start:] as options of `spec`; returns {option: value}."""
    result = {}
    i = start
    while i < len(argv):
        name = match_choice(argv[i], list(spec))
        kind = spec[name]
        if kind.nargs == 0:
            result[name] = True
            i += 1
            continue
        if i + kind.nargs >= len(argv):
            raise TclError(f'value for "{name}" missing')
        words = argv[i + 1 : i + 1 + kind.nargs]
        values = [kind.convert(w) for w in words]
        result[name] = values[0] if kind.nargs == 1 else values
        i += 1 + kind.nargs
    return result
