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

    cmd_array = make_ensemble("array", {"exists": arr_exists, "get": arr_get, ...})
        -> `array e a` calls arr_exists(interp, argv) with argv the whole
           command; `array` alone is a wrong # args error naming the
           ensemble and an unknown name is Tcl's
           unknown or ambiguous subcommand "x": must be ...  (TCL LOOKUP SUBCOMMAND x)
"""

from rqs.tcl.errors import TclError
from rqs.tcl.values import join_list, to_str


def wrong_args(usage, code="TCL WRONGARGS"):
    """Tcl's wrong-number-of-arguments error for a command's usage line
    (`clock`, written in Tcl, reports the code CLOCK wrongNumArgs)."""
    return TclError(f'wrong # args: should be "{usage}"', code)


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


def get_index(word, names, what="option", exact=False, code=None):
    """Resolve `word` to one of `names` (an exact match or, unless `exact`,
    a unique prefix), else raise Tcl_GetIndexFromObj's error:
    'bad WHAT "word": must be ...' or 'ambiguous WHAT ...', errorcode
    TCL LOOKUP INDEX WHAT word (or `code` where a command reports another)."""
    hits = [word] if word in names else [] if exact else prefix_matches(word, names)
    if len(hits) == 1:
        return hits[0]
    # (the empty word abbreviates every name: ambiguous when there are several)
    ambiguous = hits or (not word and not exact and len(names) > 1)
    raise index_error(word, names, what, "ambiguous" if ambiguous else "bad", code)


def get_switch(word, names):
    """The rule of string compare/equal/match/map (strncmp over the word's
    length, tclCmdMZ.c): a switch abbreviated to two characters or
    more that names one of `names`; anything else, ambiguous too, is a
    'bad option' error."""
    hits = prefix_matches(word, names) if len(word) > 1 else []
    if len(hits) != 1:
        raise index_error(word, names)
    return hits[0]


def index_error(word, names, what="option", kind="bad", code=None):
    """The error get_index raises, for commands with their own matching rule."""
    return TclError(f'{kind} {what} "{word}": must be {choice_list(names)}',
                    code if code is not None else
                    join_list(["TCL", "LOOKUP", "INDEX", what, word]))


def ensemble_choices(names):
    """An ensemble's list of choices (tclEnsemble.c): 'x', 'a, or b', 'a, b, or c'."""
    names = list(names)
    if len(names) == 1:
        return names[0]
    return ", ".join(names[:-1]) + ", or " + names[-1]


def unknown_subcommand(word, names):
    """The error of an ensemble for a word that selects none of `names`."""
    return TclError(f'unknown or ambiguous subcommand "{word}": must be '
                    f"{ensemble_choices(names)}", join_list(["TCL", "LOOKUP", "SUBCOMMAND", word]))


def make_ensemble(name, table, names=None, skip=0):
    """A command made of subcommands (TclMakeEnsemble).  `table` maps each
    full subcommand name to `func(interp, argv)`, argv the whole command
    (argv[skip:] with `skip`).  `names` is the list the error message shows
    (default: the sorted table keys); a name listed but not in the table
    is a subcommand Tcl has and rqs does not.  The result is the command
    function; rqs.tcl.ensemble adds each subcommand as ::tcl::NAME::SUB."""
    table = dict(table)
    names = sorted(table) if names is None else list(names)
    usage = f"{name} subcommand ?arg ...?"

    def lookup(word):
        hits = prefix_matches(word, names)
        if len(hits) != 1:
            raise unknown_subcommand(word, names)
        func = table.get(hits[0])
        if func is None:
            raise TclError(f"{name} {hits[0]} is not supported by rqs", "RQS UNSUPPORTED")
        return func

    def ensemble(interp, argv):
        if len(argv) < 2:
            raise wrong_args(usage)
        word = argv[1]
        func = table.get(word) if word.__class__ is str else None
        if func is None:
            func = lookup(to_str(word))
        return func(interp, argv[skip:] if skip else argv)

    ensemble.__name__ = ensemble.__qualname__ = "cmd_" + name
    # what rqs.tcl.ensemble reads to make it a real ensemble (::tcl::NAME::SUB)
    ensemble.ensemble_name = name
    ensemble.ensemble_table = table
    ensemble.ensemble_skip = skip
    return ensemble
