"""Evaluation: eval uplevel subst (cf. tclBasic.c, tclCmdMZ.c)."""


from rqs.tcl.cmdargs import get_index, wrong_args
from rqs.tcl.errors import TclControl
from rqs.tcl.errorstack import run_uplevel
from rqs.tcl.execute import BREAK, CONTINUE, Sig
from rqs.tcl.levels import get_frame
from rqs.tcl.parser import ParseError, VarRef, _Parser
from rqs.tcl.values import TclList, backslash_seq, concat, to_str


def cmd_uplevel(interp, argv):
    if len(argv) < 2:
        raise wrong_args("uplevel ?level? command ?arg ...?")
    target, is_level = get_frame(interp, argv[1])
    args = argv[2:] if is_level else argv[1:]
    if not args:
        raise wrong_args("uplevel ?level? command ?arg ...?")
    script = to_str(args[0]) if len(args) == 1 else concat(args)
    # eval_in, noting UP in an error stack
    return run_uplevel(interp, script, target, _pure_list(args))


def cmd_eval(interp, argv):
    if len(argv) < 2:
        raise wrong_args("eval arg ?arg ...?")
    script = to_str(argv[1]) if len(argv) == 2 else concat(argv[1:])
    return interp.eval_in(script, interp.frame, '"eval" body', _pure_list(argv[1:]))


def _pure_list(args):
    """A lone list value is one command that Tcl evaluates directly, not
    compiled (TclEvalObjEx's canonical-list path): `uplevel 1 $args`."""
    return len(args) == 1 and args[0].__class__ is TclList


def subst(interp, s, backslashes=True, commands=True, variables=True):
    """Tcl's subst on string s.  A command substitution that returns (any
    code but break, continue or error) gives its value; break ends the
    result before it; continue gives "" (Tcl's subst(n))."""
    p = _Parser(s)
    out = []
    i = 0
    n = len(s)
    f = interp.frame
    while i < n:
        c = s[i]
        if c == "\\" and backslashes:
            rep, i = backslash_seq(s, i)
            out.append(rep)
        elif c == "$" and variables:
            ref, j = p._var(i)
            if ref is None:
                out.append("$")
                i += 1
                continue
            i = j
            if ref.index is None:
                out.append(to_str(interp.read_var(f, ref.name)))
                continue
            idx = []
            for part in ref.index:
                r = _subst_part(interp, part)
                if r.__class__ is Sig:
                    break
                idx.append(to_str(r))
            else:
                out.append(to_str(interp.read_var(f, ref.name, "".join(idx))))
                continue
            # a signal in the index stands for the whole variable
            if r is BREAK:
                break
            if r is not CONTINUE:
                out.append(to_str(interp.ret[0]))
        elif c == "[" and commands:
            r, i = _command(interp, p, s, i)
            if r.__class__ is Sig:
                if r is BREAK:
                    break
                if r is CONTINUE:
                    continue
                r = interp.ret[0]       # the value returned
            out.append(to_str(r))
        else:
            k = i + 1
            while k < n and s[k] not in "\\$[":
                k += 1
            out.append(s[i:k])
            i = k
    return "".join(out)


def _command(interp, p, s, i):
    """Evaluate the command substitution at s[i] == '['; (its value or
    signal, the index after it).  As in tclsh, when its text has a syntax
    error the complete commands before the error run first."""
    try:
        _, j = p.script(i + 1, True)
    except ParseError:
        k = _complete_prefix(p, i + 1)
        if k > i + 1 and _eval(interp, s[i + 1:k]) is BREAK:
            return BREAK, k
        raise
    return _eval(interp, s[i + 1:j]), j + 1


def _complete_prefix(p, i):
    """End of the commands from i that parse and end in a separator."""
    good = i
    while True:
        k = p._skip_to_command(good)
        if k >= p.n:
            return good
        try:
            _, k2 = p._command_words(k, True)
        except ParseError:
            return good
        if k2 >= p.n or p.s[k2] == "]":
            return good
        good = k2 + 1


def _eval(interp, script):
    try:
        return interp.eval_unit(script, interp.frame)
    except TclControl as e:
        return interp.control_signal(e)


def _subst_part(interp, part):
    """A part of a variable's index: its value, or a command's signal."""
    if type(part) is str:
        return part
    if type(part) is VarRef:
        if part.index is None:
            return to_str(interp.read_var(interp.frame, part.name))
        idx = []
        for x in part.index:
            r = _subst_part(interp, x)
            if r.__class__ is Sig:
                return r
            idx.append(to_str(r))
        return to_str(interp.read_var(interp.frame, part.name, "".join(idx)))
    return _eval(interp, part.script)


_SUBST_OPTIONS = ["-nobackslashes", "-nocommands", "-novariables"]


def cmd_subst(interp, argv):
    opts = {get_index(to_str(a), _SUBST_OPTIONS) for a in argv[1:-1]}
    if len(argv) < 2:
        raise wrong_args("subst ?-nobackslashes? ?-nocommands? ?-novariables? string")
    return subst(interp, to_str(argv[-1]), "-nobackslashes" not in opts,
                 "-nocommands" not in opts, "-novariables" not in opts)


COMMANDS = {"uplevel": cmd_uplevel, "eval": cmd_eval, "subst": cmd_subst}
