"""What every command needs: argument-count errors, unique-prefix lookup of
options and subcommands, and table-driven ensembles.

The models are Tcl's Tcl_WrongNumArgs and Tcl_GetIndexFromObj
(tclIndexObj.c) and TclMakeEnsemble (tclEnsemble.c):

    raise wrong_args("set varName ?newValue?")
        -> wrong # args: should be "set varName ?newValue?"    (TCL WRONGARGS)

    get_index(word, ["-ascii", "-command"], "option")
        -> the full name for an exact match or a unique prefix, else
           bad option "x": must be -ascii or -command           (TCL LOOKUP INDEX option x)
           ambiguous option "-a": must be ...

    ARRAY = Ensemble("array", {"exists": arr_exists, "get": arr_get, ...})
    COMMANDS = {"array": ARRAY}     # an Ensemble is a command function
        -> `array e a` calls arr_exists(interp, argv) with argv the whole
           command; `array` alone is a wrong # args error naming the
           ensemble and an unknown name is Tcl's
           unknown or ambiguous subcommand "x": must be ...  (TCL LOOKUP SUBCOMMAND x)
"""

from rqs.tcl.errors import TclError
from rqs.tcl.values import to_str


def wrong_args(usage):
    """Tcl's wrong-number-of-arguments error for a command's usage line."""
    return TclError(f'wrong # args: should be "{usage}"', "TCL WRONGARGS")


def choice_list(names):
    """Tcl's 'a, b, or c' rendering of a list of choices."""
    names = list(names)
    if len(names) == 1:
        return names[0]
    if len(names) == 2:
        return f"{names[0]} or {names[1]}"
    return ", ".join(names[:-1]) + ", or " + names[-1]


def prefix_matches(word, names):
    """The names `word` selects: itself if listed, else those it is a
    prefix of (the empty word is a prefix of nothing)."""
    if word in names:
        return [word]
    return [n for n in names if n.startswith(word)] if word else []


def get_index(word, names, what="option", code=None):
    """Resolve `word` to one of `names` (an exact match or a unique prefix),
    else raise Tcl_GetIndexFromObj's error: 'bad WHAT "word": must be ...'
    or 'ambiguous WHAT ...', errorcode TCL LOOKUP INDEX WHAT word (or
    `code` where a command reports another)."""
    hits = prefix_matches(word, names)
    if len(hits) == 1:
        return hits[0]
    kind = "ambiguous" if hits else "bad"
    raise TclError(f'{kind} {what} "{word}": must be {choice_list(names)}',
                   code if code is not None else f"TCL LOOKUP INDEX {what} {word}")


def unknown_subcommand(word, names):
    """The error of an ensemble for a word that selects none of `names`."""
    return TclError(f'unknown or ambiguous subcommand "{word}": must be '
                    f"{choice_list(names)}", f"TCL LOOKUP SUBCOMMAND {word}")


class Ensemble:
    """A command made of subcommands (TclMakeEnsemble): `table` maps each
    full subcommand name to `func(interp, argv)`, argv the whole command.
    `names` is the list the error message shows (default: sorted table
    keys); a name listed but not in the table is a subcommand Tcl has and
    rqs does not.  An instance is itself the command function.  With
    `skip`, a subcommand gets argv[skip:] instead of the whole command."""

    def __init__(self, name, table, names=None, skip=0):
        self.name = name
        self.skip = skip
        self.table = dict(table)
        self.names = sorted(self.table) if names is None else list(names)
        self.usage = f"{name} subcommand ?arg ...?"

    def lookup(self, word):
        """The function of subcommand `word` (full name or unique prefix)."""
        func = self.table.get(word)
        if func is not None:
            return func
        hits = prefix_matches(word, self.names)
        if len(hits) != 1:
            raise unknown_subcommand(word, self.names)
        func = self.table.get(hits[0])
        if func is None:
            raise TclError(f"{self.name} {hits[0]} is not supported by rqs", "RQS UNSUPPORTED")
        return func

    def __call__(self, interp, argv):
        if len(argv) < 2:
            raise wrong_args(self.usage)
        word = argv[1]
        func = self.lookup(word if word.__class__ is str else to_str(word))
        return func(interp, argv[self.skip:] if self.skip else argv)
