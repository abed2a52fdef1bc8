"""Argument checking shared by the GL commands."""

from rqs.modules.datatypes import parse_point, parse_rgba
from rqs.tcl.errors import TclError
from rqs.tcl.options import STR as STR_KIND  # noqa: F401  (string options)
from rqs.tcl.options import choice_list
from rqs.tcl.values import get_bool, get_double, get_int, split_list


def nargs(argv, counts, usage):
    """Check the number of words after the command name."""
    if len(argv) - 1 not in counts:
        raise TclError(f'wrong # args: should be "{argv[0]}{" " + usage if usage else ""}"')


def enum(word, names, what, command):
    """One of `names` (OpenGL enums, in lower case as C.5.2 writes them)."""
    if word in names:
        return word
    # OpenGL enums are exact names: no abbreviations, unlike Tcl subcommands
    raise TclError(f'{command}: bad {what} "{word}": must be {choice_list(sorted(names))}')


def numbers(words, count, what):
    """A list of exactly `count` numbers, given as one list or as separate words."""
    items = split_list(words[0]) if len(words) == 1 else list(words)
    if len(items) not in (count if isinstance(count, tuple) else (count,)):
        raise TclError(f'expected {what} but got "{" ".join(words)}"')
    return [get_double(x) for x in items]


def vertex(words):
    """glVertex's position: a point (C.1) as one list or as 2 to 4 words -> [x, y, z, w]."""
    text = words[0] if len(words) == 1 else " ".join(words)
    p = parse_point(text)
    if len(p) == 2:
        p = p + [0.0, 1.0]
    return p


def rgba(word):
    return list(parse_rgba(word))


def color_index(word):
    try:
        return get_double(word)
    except TclError:
        raise TclError(f'expected a colour index (the active buffer is in colour-index '
                       f'mode) but got "{word}"') from None


def boolean(word):
    return get_bool(word)


def integer(word):
    return get_int(word)


def double(word):
    return get_double(word)
