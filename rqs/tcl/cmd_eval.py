"""Evaluation: eval uplevel subst (cf. tclBasic.c, tclCmdMZ.c)."""


from rqs.tcl.cmdargs import get_index, wrong_args
from rqs.tcl.errors import TclControl
from rqs.tcl.errorstack import run_uplevel
from rqs.tcl.execute import BREAK, CONTINUE, Sig
from rqs.tcl.levels import get_frame
from rqs.tcl.parser import VarRef, _Parser
from rqs.tcl.values import backslash_seq, concat, to_str


def cmd_uplevel(interp, argv):
    if len(argv) < 2:
        raise wrong_args("uplevel ?level? command ?arg ...?")
    target, is_level = get_frame(interp, argv[1])
    args = argv[2:] if is_level else argv[1:]
    if not args:
        raise wrong_args("uplevel ?level? command ?arg ...?")
    script = to_str(args[0]) if len(args) == 1 else concat(args)
    return run_uplevel(interp, script, target)     # eval_in, noting UP in an error stack


def cmd_eval(interp, argv):
    if len(argv) < 2:
        raise wrong_args("eval arg ?arg ...?")
    script = to_str(argv[1]) if len(argv) == 2 else concat(argv[1:])
    return interp.eval_in(script, interp.frame, '"eval" body')


def subst(interp, s, backslashes=True, commands=True, variables=True):
    """Tcl's subst on string s."""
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
            if ref.index is None:
                out.append(to_str(interp.read_var(f, ref.name)))
            else:
                idx = "".join(_subst_part(interp, x) for x in ref.index)
                out.append(to_str(interp.read_var(f, ref.name, idx)))
            i = j
        elif c == "[" and commands:
            _, j = p.script(i + 1, True)
            try:
                r = interp.eval_unit(s[i + 1:j], f)
            except TclControl as e:
                r = interp.control_signal(e)
            i = j + 1
            if r.__class__ is Sig:
                if r is BREAK:
                    break
                if r is CONTINUE:
                    continue
                return r
            out.append(to_str(r))
        else:
            k = i + 1
            while k < n and s[k] not in "\\$[":
                k += 1
            out.append(s[i:k])
            i = k
    return "".join(out)


def _subst_part(interp, part):
    if type(part) is str:
        return part
    if type(part) is VarRef:
        if part.index is None:
            return to_str(interp.read_var(interp.frame, part.name))
        idx = "".join(_subst_part(interp, x) for x in part.index)
        return to_str(interp.read_var(interp.frame, part.name, idx))
    r = interp.eval_unit(part.script, interp.frame)
    return "" if r.__class__ is Sig else to_str(r)


_SUBST_OPTIONS = ["-nobackslashes", "-nocommands", "-novariables"]


def cmd_subst(interp, argv):
    opts = {get_index(to_str(a), _SUBST_OPTIONS) for a in argv[1:-1]}
    if len(argv) < 2:
        raise wrong_args("subst ?-nobackslashes? ?-nocommands? ?-novariables? string")
    return subst(interp, to_str(argv[-1]), "-nobackslashes" not in opts,
                 "-nocommands" not in opts, "-novariables" not in opts)


COMMANDS = {"uplevel": cmd_uplevel, "eval": cmd_eval, "subst": cmd_subst}
