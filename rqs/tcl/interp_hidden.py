"""Hidden commands: `interp hide`, `interp expose`, `interp invokehidden`
(tclInterp.c).  A hidden command lives in the child's record, out of every
namespace, until it is exposed again.
"""

from rqs.tcl.cmdargs import get_index, wrong_args
from rqs.tcl.errors import TclError
from rqs.tcl.execute import log_error
from rqs.tcl.interp_alias import _alias_of
from rqs.tcl.interp_eval import run_in
from rqs.tcl.interp_record import _child_error, _unsafe, record
from rqs.tcl.state import Command, Frame
from rqs.tcl.values import join_list, to_str

def _add_hidden(interp, token, func):
    record(interp).hidden[token] = Command(token, func, interp.global_ns)


def hide_command(child, name, token, interp=None):
    """Move global command `name` of child into its hidden table as `token`."""
    if "::" in token:
        raise _child_error(interp, child, "cannot use namespace qualifiers in hidden "
                           "command token (rename)", "TCL VALUE HIDDENTOKEN")
    cmd = child.lookup_command(name, child.global_ns)
    if cmd is None:
        raise _child_error(interp, child, f'unknown command "{name}"',
                           join_list(["TCL", "LOOKUP", "COMMAND", name]))
    if cmd.ns is not child.global_ns:
        raise _child_error(interp, child, "can only hide global namespace commands "
                           "(use rename then hide)", "TCL HIDE NON_GLOBAL")
    rec = record(child)
    if token in rec.hidden:
        raise _child_error(interp, child, f'hidden command named "{token}" already exists',
                           "TCL HIDE ALREADY_HIDDEN")
    hidden = Command(token, cmd.func, child.global_ns, cmd.proc)
    hidden.strargs = cmd.strargs
    hidden.ondelete = cmd.ondelete
    cmd.ondelete = None     # hiding is no deletion: the hook goes with the command
    child.delete_command(cmd)
    rec.hidden[token] = hidden
    alias = _alias_of(cmd)
    if alias is not None:
        alias.cmd = hidden
    return ""


def expose_command(child, token, name, interp=None):
    """Move hidden command `token` of child back as global command `name`."""
    if "::" in name:
        raise _child_error(interp, child, "cannot expose to a namespace (use expose to "
                           "toplevel, then rename)", "TCL EXPOSE NON_GLOBAL")
    rec = record(child)
    hidden = rec.hidden.get(token)
    if hidden is None:
        raise _child_error(interp, child, f'unknown hidden command "{token}"',
                           join_list(["TCL", "LOOKUP", "HIDDENTOKEN", token]))
    if name in child.global_ns.commands:
        raise _child_error(interp, child, f'exposed command "{name}" already exists',
                           "TCL EXPOSE COMMAND_EXISTS")
    del rec.hidden[token]
    cmd = child.add_command("::" + name, hidden.func, hidden.proc)
    cmd.strargs = hidden.strargs
    cmd.ondelete = hidden.ondelete
    if hidden.proc is not None:
        hidden.proc.ns_cmd = cmd
    alias = _alias_of(cmd)
    if alias is not None:
        alias.cmd = cmd
    return ""


def _invokehidden(interp, child, args, usage):
    if record(interp).safe:
        raise _unsafe("not allowed to invoke hidden commands from safe interpreter")
    namespace = None
    from_global = False
    i = 0
    while i < len(args):
        word = to_str(args[i])
        if not word.startswith("-"):
            break
        opt = get_index(word, ["-global", "-namespace", "--"], "option")
        i += 1
        if opt == "--":
            break
        if opt == "-global":
            from_global = True
        else:
            if i >= len(args):
                raise wrong_args(usage)
            # Tcl makes the namespace if it is not there
            namespace = child.find_namespace(to_str(args[i]), child.global_ns, create=True)
            i += 1
    if i >= len(args):
        raise wrong_args(usage)
    words = list(args[i:])
    token = to_str(words[0])
    cmd = record(child).hidden.get(token)
    if cmd is None:
        raise _child_error(interp, child, f'invalid hidden command name "{token}"',
                           join_list(["TCL", "LOOKUP", "HIDDENTOKEN", token]))

    def invoke():
        try:
            return child.invoke(cmd, words)
        except TclError as e:
            if not e.logged:
                # the hidden command is the child's command (Tcl_LogCommandInfo)
                log_error(e, join_list([to_str(w) for w in words]), 1)
            raise

    def run():
        if namespace is None and not from_global:
            return invoke()
        # -namespace / -global: a call frame of that namespace, one level above
        # the current one (or the global one), as Tcl pushes for it
        old = child.frame
        ns = namespace or child.global_ns
        base = child.global_frame if from_global else old
        child.frame = Frame(ns.vars, ns, base.level + 1, base, False, None)
        try:
            return invoke()
        finally:
            child.frame = old
    return run_in(interp, child, run, False)     # the code as it is, as Tcl's


def _hide(interp, child, args, usage):
    if len(args) not in (1, 2):
        raise wrong_args(usage)
    if record(interp).safe:
        raise _unsafe("permission denied: safe interpreter cannot hide commands")
    name = to_str(args[0])
    token = to_str(args[1]) if len(args) == 2 else name
    return hide_command(child, name, token, interp)


def _expose(interp, child, args, usage):
    if len(args) not in (1, 2):
        raise wrong_args(usage)
    if record(interp).safe:
        raise _unsafe("permission denied: safe interpreter cannot expose commands")
    token = to_str(args[0])
    name = to_str(args[1]) if len(args) == 2 else token
    return expose_command(child, token, name, interp)
