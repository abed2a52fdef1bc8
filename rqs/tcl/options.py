"""Option parsing for RQS commands: `cmd fixed... ?-opt value? ?-flag?`.

    spec = {"-low": DOUBLE, "-high": DOUBLE, "-status": FLAG, "-npts": INT}
    opts = parse_options(argv, spec, start=2)   # {"-low": 0.0, "-status": True}

Only the options given appear in the result; callers supply defaults.
Kinds for RQS's datatypes (points, colours) live with the commands, in
rqs.modules.datatypes: the language knows nothing of geometry.
Errors follow Tcl's wording: `bad option "-x": must be -a, -b, or -c`
and `value for "-low" missing`.  An option may be abbreviated to any
unique prefix, as with Tcl_GetIndexFromObj.
"""

from rqs.tcl.cmdargs import choice_list, get_index  # noqa: F401 (choice_list: API)
from rqs.tcl.errors import TclError
from rqs.tcl.values import get_bool, get_double, get_int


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
