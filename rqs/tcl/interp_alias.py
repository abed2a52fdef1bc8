"""Aliases (`interp alias`, `interp aliases`, `interp target`; tclInterp.c).

An alias is a command of the source interpreter that calls the target
command (with its prefix words) in the target interpreter; results, codes
and errors cross as interp_eval transfers them.
"""

import sys

from rqs.tcl.cmdargs import wrong_args
from rqs.tcl.ensemble import rewrite_usage
from rqs.tcl.errors import TclError
from rqs.tcl.execute import BREAK, CONTINUE
from rqs.tcl.interp_eval import _deleted_guard, run_in
from rqs.tcl.interp_record import get_interp, path_of, record, tcl_hash_order
from rqs.tcl.values import join_list, to_str

class Alias:
    """An alias: command `token` of `source` calling `words` in `target`."""

    def __init__(self, token, source, target, words):
        self.token = token
        self.source = source
        self.target = target
        self.words = words          # target command and prefix arguments
        self.cmd = None

    def __call__(self, interp, argv):
        words = self.words + list(argv[1:])
        try:
            r = self._invoke(interp, words)
        except TclError as e:
            raise self._rewrite(e, argv) from None
        srec = record(interp)
        if srec.deleted and srec.running:
            # the interpreter deleted itself: its next command fails (Tcl checks
            # before each command), but this one completes
            sys.setprofile(_deleted_guard)
        if srec.cancel is not None:
            message, code = srec.cancel
            srec.cancel = None
            raise TclError(message, code)
        return r

    def _invoke(self, interp, words):
        target = self.target
        if target is self.source:
            cmd = target.lookup_command(to_str(words[0]), target.global_ns)
            return target.invoke(cmd, words) if cmd is not None else target.unknown(words)
        trec = record(target)
        if trec.deleted:
            raise TclError("attempt to call eval in deleted interpreter", "TCL IDELETE")
        # a target at its top level (a child evaluating nothing) completes a
        # return there, as Tcl_EvalObjv at level 0; a busy one passes the code on
        top = trec.parent is not None and trec.running == 0
        # the target's commands do not count against the source's limits
        profile = sys.getprofile()
        if profile is not None:
            sys.setprofile(None)
        try:
            r = run_in(interp, target, lambda: _invoke_words(target, words), top)
            if top and (r is BREAK or r is CONTINUE):
                # Tcl's ProcessUnexpectedResult, in the target at level 0
                word = "break" if r is BREAK else "continue"
                e = TclError(f'invoked "{word}" outside of a loop',
                             f"TCL UNEXPECTED_RESULT_CODE {3 if r is BREAK else 4}")
                e.errorinfo = e.message
                raise e
            return r
        finally:
            if profile is not None:
                sys.setprofile(profile)

    def _rewrite(self, e, argv):
        """A wrong # args of the target names the alias, as Tcl rewrites it."""
        if e.errorcode == "TCL WRONGARGS":
            # its first words (the alias's target words) become the alias's name
            rewrite_usage(e, len(self.words), [argv[0]])
        return e

    def loops(self):
        """Whether following the alias (and the aliases it leads to) comes
        back to its own command: calling it would recurse for ever."""
        seen = self
        for _ in range(1000):
            nxt = seen.target.lookup_command(to_str(seen.words[0]), seen.target.global_ns)
            if nxt is None:
                return False
            if nxt is self.cmd:
                return True
            seen = _alias_of(nxt)
            if seen is None:
                return False
        return True

    def renamed(self, interp, cmd, oldfull):
        """After `rename` (Interp.rename_command's hook): a rename that makes
        a loop is undone and refused, as Tcl's TclPreventAliasLoop."""
        if self.loops():
            name = cmd.name
            interp.rename_command(cmd.fullname(), oldfull)
            raise _loop_error(name)

    def delete(self):
        """Remove the alias and its command (visible or hidden)."""
        srec = record(self.source)
        if srec.aliases.get(self.token) is self:
            del srec.aliases[self.token]
        record(self.target).targets.discard(self)
        cmd = self.cmd
        for token, hidden in list(srec.hidden.items()):
            if hidden is cmd:
                del srec.hidden[token]
        if cmd is not None and not cmd.deleted and cmd not in srec.hidden.values():
            cmd.ondelete = None
            self.source.delete_command(cmd)


def _loop_error(name):
    return TclError(f'cannot define or rename alias "{name}": would create a loop',
                    "TCL OPERATION INTERP ALIASLOOP")


def _invoke_words(interp, words):
    cmd = interp.lookup_command(to_str(words[0]), interp.global_ns)
    if cmd is None:
        return interp.unknown(words)
    return interp.invoke(cmd, words)


def _alias_of(cmd):
    func = cmd.func
    return func if isinstance(func, Alias) else None


def create_alias(source, token, target, words):
    """`interp alias source token target cmd ?arg ...?`; returns the token."""
    srec = record(source)
    given = token
    alias = Alias(token, source, target, list(words))
    name = token if token.startswith("::") else "::" + token
    cmd = source.add_command(name, alias)   # replaces (and so deletes) a same-named alias
    alias.cmd = cmd
    if record(target).deleted:
        # the replaced command was the target interpreter's own
        cmd.ondelete = None
        source.delete_command(cmd)
        raise TclError(f'cannot define or rename alias "{given}": interpreter deleted')
    while token in srec.aliases:
        # the token of a renamed alias is taken: Tcl makes this one unique
        token = "::" + token
    alias.token = token
    if alias.loops():
        cmd.ondelete = None
        source.delete_command(cmd)
        raise _loop_error(given)
    cmd.ondelete = alias.delete
    srec.aliases[token] = alias
    record(target).targets.add(alias)
    return given


def _alias_describe(source, token):
    alias = record(source).aliases.get(token)
    return join_list([to_str(w) for w in alias.words]) if alias is not None else ""


def _alias_delete(source, token):
    alias = record(source).aliases.get(token)
    if alias is None:
        raise TclError(f'alias "{token}" not found', join_list(["TCL", "LOOKUP", "ALIAS", token]))
    alias.delete()
    return ""


def _alias(interp, argv):
    if len(argv) < 4:
        raise wrong_args("interp alias slavePath slaveCmd ?masterPath masterCmd? ?arg ...?")
    source = get_interp(interp, argv[2])
    token = to_str(argv[3])
    if len(argv) == 4:
        return _alias_describe(source, token)
    if len(argv) == 5 and to_str(argv[4]) == "":
        return _alias_delete(source, token)
    if len(argv) > 5:
        target = get_interp(interp, argv[4])
        return create_alias(source, token, target, argv[5:])
    raise wrong_args("interp alias slavePath slaveCmd ?masterPath masterCmd? ?arg ...?")


def _aliases(child):
    return join_list(tcl_hash_order(record(child).aliases))


def _target(interp, argv):
    if len(argv) != 4:
        raise wrong_args("interp target path alias")
    path = to_str(argv[2])
    source = get_interp(interp, argv[2])
    token = to_str(argv[3])
    alias = record(source).aliases.get(token)
    if alias is None:
        raise TclError(f'alias "{token}" in path "{path}" not found',
                       join_list(["TCL", "LOOKUP", "ALIAS", token]))
    names = path_of(alias.target, interp)
    if names is None:
        raise TclError(f'target interpreter for alias "{token}" in path "{path}" is '
                       "not my descendant", "TCL OPERATION INTERP TARGETSHROUDED")
    return join_list(names)
