"""Control and error commands: if while for foreach lmap break continue switch,
catch error throw return try (cf. tclCmdIL.c, tclCmdMZ.c).

Loops exchange break/continue/return with compiled code as the signals of
rqs.tcl.execute.  The inline compilations of the same commands are in
rqs.tcl.compile_control; they share catch_result and run_try with these.
"""

from rqs.tcl.cmdargs import get_index, wrong_args
from rqs.tcl.errors import TclControl, TclError
import rqs.tcl.errorstack as errorstack
from rqs.tcl.execute import BREAK, CONTINUE, RETURN, Sig, complete_return, loop_exit, step_exit
from rqs.tcl.regex import compile_regex
from rqs.tcl.strmatch import string_match
from rqs.tcl.values import TclDict, make_list, parse_int, to_dict, to_list, to_str


def cmd_if(interp, argv):
    """if: conditions are tested in order up to the first true one; the rest
    of the command is still checked for syntax before the body runs."""
    n = len(argv)
    i = 1
    chosen = None
    while True:
        if i >= n:
            raise TclError(f'wrong # args: no expression after "{to_str(argv[i - 1])}" argument',
                           "TCL WRONGARGS")
        # as Tcl's IfConditionCallback: the condition is tested before the
        # words after it are looked at (its error comes before theirs)
        true = chosen is None and _truth(interp, argv[i])
        i += 1
        if i < n and to_str(argv[i]) == "then":
            i += 1
        if i >= n:
            raise TclError(f'wrong # args: no script following "{to_str(argv[i - 1])}" argument',
                           "TCL WRONGARGS")
        body = argv[i]
        i += 1
        if true:
            chosen = (body, None)
        if i >= n:
            break
        kw = to_str(argv[i])
        if kw == "elseif":
            i += 1
            continue
        if kw == "else":
            i += 1
            if i >= n:
                raise TclError('wrong # args: no script following "else" argument',
                               "TCL WRONGARGS")
        if i != n - 1:
            raise TclError("wrong # args: extra words after \"else\" clause in \"if\" command",
                           "TCL WRONGARGS")
        if chosen is None:
            chosen = (argv[i], None)
        break
    if chosen is None:
        return ""
    return interp.eval_in(to_str(chosen[0]), interp.frame, chosen[1])


def _truth(interp, cond):
    try:
        return interp.compiler.cond(to_str(cond))(interp.frame)
    except TclError as e:
        e.logged = False        # the expression was its own evaluation unit
        raise


class _Script:
    """A script a runtime loop runs many times: compiled once, recompiled
    only when the interpreter's epoch changes (a command was redefined)."""

    __slots__ = ("interp", "src", "context", "run", "epoch", "lines")

    def __init__(self, interp, src, context, lines=True):
        self.interp = interp
        self.src = src
        self.context = context
        self.lines = lines          # the context line names the line ("for" body line 2)
        self.epoch = -1
        self.run = None

    def __call__(self, f):
        comp = self.interp.compiler
        if self.epoch != comp.epoch[0]:
            self.run = comp.unit(self.src)
            self.epoch = comp.epoch[0]
        try:
            return self.run(f)
        except TclError as e:
            if self.context is not None:
                at = f" line {e.line}" if self.lines else ""
                e.errorinfo += f"\n    ({self.context}{at})"
            e.logged = False
            raise
        except TclControl as e:
            return self.interp.control_signal(e)


class _Cond:
    """A loop condition evaluated many times (compiled once)."""

    __slots__ = ("interp", "src", "fn", "epoch")

    def __init__(self, interp, src):
        self.interp = interp
        self.src = src
        self.epoch = -1
        self.fn = None

    def __call__(self, f):
        comp = self.interp.compiler
        if self.epoch != comp.epoch[0]:
            self.fn = comp.cond(self.src)
            self.epoch = comp.epoch[0]
        try:
            return self.fn(f)
        except TclError as e:
            e.logged = False
            raise


def cmd_while(interp, argv):
    if len(argv) != 3:
        raise wrong_args("while test command")
    cond = _Cond(interp, to_str(argv[1]))
    body = _Script(interp, to_str(argv[2]), '"while" body')
    f = interp.frame
    while cond(f):
        r = body(f)
        if r.__class__ is Sig and r is not CONTINUE:
            return loop_exit(r)
        r = None
    return ""


def cmd_for(interp, argv):
    if len(argv) != 5:
        raise wrong_args("for start test next command")
    start, cond, nxt, body = (to_str(a) for a in argv[1:])
    f = interp.frame
    try:
        r = interp.eval_in(start, f)
    except TclError as e:
        e.errorinfo += '\n    ("for" initial command)'
        raise
    if r.__class__ is Sig:
        return r
    cond = _Cond(interp, cond)
    body = _Script(interp, body, '"for" body')
    nxt = _Script(interp, nxt, '"for" loop-end command', lines=False)
    while cond(f):
        r = body(f)
        if r.__class__ is Sig and r is not CONTINUE:
            return loop_exit(r)
        r = None
        r = nxt(f)
        if r.__class__ is Sig:
            return step_exit(r)
        r = None
    return ""


def _foreach_setup(interp, argv, usage):
    if len(argv) < 4 or len(argv) % 2 != 0:
        raise wrong_args(usage)
    varlists = []
    lists = []
    for k in range(1, len(argv) - 1, 2):
        names = [to_str(x) for x in to_list(argv[k])]
        if not names:
            raise TclError(f"{to_str(argv[0])} varlist is empty", "TCL OPERATION FOREACH NEEDVARS")
        varlists.append(names)
        lists.append(to_list(argv[k + 1]))
    rounds = 0
    for names, items in zip(varlists, lists):
        rounds = max(rounds, (len(items) + len(names) - 1) // len(names))
    return varlists, lists, rounds


def loop_var_error(e, kind, name):
    """A foreach/lmap loop variable that cannot be set: tclsh's context line."""
    e.errorinfo = f'{e.message}\n    (setting {kind} loop variable "{name}")'
    e.logged = False
    return e


def _assign_round(interp, varlists, lists, r_i, kind):
    f = interp.frame
    for names, items in zip(varlists, lists):
        for j, nm in enumerate(names):
            idx = r_i * len(names) + j
            try:
                interp.write_var(f, nm, items[idx] if idx < len(items) else "")
            except TclError as e:
                raise loop_var_error(e, kind, nm)


def cmd_foreach(interp, argv):
    varlists, lists, rounds = _foreach_setup(
        interp, argv, "foreach varList list ?varList list ...? command")
    body = _Script(interp, to_str(argv[-1]), '"foreach" body')
    f = interp.frame
    for r_i in range(rounds):
        _assign_round(interp, varlists, lists, r_i, "foreach")
        r = body(f)
        if r.__class__ is Sig and r is not CONTINUE:
            return loop_exit(r)
        r = None    # (held, the body's last value is shared: lappend would copy it)
    return ""


def cmd_lmap(interp, argv):
    varlists, lists, rounds = _foreach_setup(
        interp, argv, "lmap varList list ?varList list ...? command")
    body = _Script(interp, to_str(argv[-1]), '"lmap" body')
    f = interp.frame
    out = []
    for r_i in range(rounds):
        _assign_round(interp, varlists, lists, r_i, "lmap")
        r = body(f)
        if r.__class__ is not Sig:
            out.append(r)
        elif r is not CONTINUE:
            return loop_exit(r, make_list(out))
        r = None
    return make_list(out)


def cmd_break(interp, argv):
    if len(argv) != 1:
        raise wrong_args("break")
    interp.sig_value = ""
    return BREAK


def cmd_continue(interp, argv):
    if len(argv) != 1:
        raise wrong_args("continue")
    interp.sig_value = ""
    return CONTINUE


_SWITCH_OPTS = ["-exact", "-glob", "-indexvar", "-matchvar", "-nocase", "-regexp", "--"]


def cmd_switch(interp, argv):
    i = 1
    mode = "-exact"
    nocase = False
    matchvar = indexvar = None
    mode_given = False
    n = len(argv)
    # the last two words are never options (switch -- x is string "--", patterns "x")
    while i < n - 2:
        a = to_str(argv[i])
        if not a.startswith("-"):
            break
        a = get_index(a, _SWITCH_OPTS)
        if a == "--":
            i += 1
            break
        if a in ("-exact", "-glob", "-regexp"):
            if mode_given:
                raise TclError(f'bad option "{a}": {mode} option already found',
                               "TCL OPERATION SWITCH DOUBLEOPT")
            mode = a
            mode_given = True
        elif a == "-nocase":
            nocase = True
        elif a == "-matchvar":
            i += 1
            if i >= n:
                raise TclError('missing variable name argument to -matchvar option',
                               "TCL OPERATION SWITCH NOVAR")
            matchvar = to_str(argv[i])
        elif a == "-indexvar":
            i += 1
            if i >= n:
                raise TclError('missing variable name argument to -indexvar option',
                               "TCL OPERATION SWITCH NOVAR")
            indexvar = to_str(argv[i])
        i += 1
    if (matchvar or indexvar) and mode != "-regexp":
        opt = "-matchvar" if matchvar else "-indexvar"
        raise TclError(f"{opt} option requires -regexp option", "TCL OPERATION SWITCH MODERX")
    if n - i < 2:
        raise wrong_args("switch ?-option ...? string ?pattern body ...? ?default body?")
    string = to_str(argv[i])
    i += 1
    split = n - i == 1
    if split:
        pairs = list(to_list(argv[i]))
        if len(pairs) == 0:
            raise wrong_args("switch ?-option ...? string {?pattern body ...? ?default body?}")
    else:
        pairs = list(argv[i:])
    if len(pairs) % 2:
        msg = "extra switch pattern with no body"
        if split and any(to_str(p).startswith("#") for p in pairs[::2]):
            # tclsh's guess at the usual cause
            msg += (", this may be due to a comment incorrectly placed outside of a"
                    ' switch body - see the "switch" documentation')
        raise TclError(msg, "TCL OPERATION SWITCH BADARM")
    if to_str(pairs[-1]) == "-":
        raise TclError(f'no body specified for pattern "{to_str(pairs[-2])}"',
                       "TCL OPERATION SWITCH FALLTHROUGH")
    cmp_s = string.lower() if nocase else string
    for k in range(0, len(pairs), 2):
        pat = to_str(pairs[k])
        hit = False
        if k == len(pairs) - 2 and pat == "default":
            hit = True
            # the default arm empties the match variables (no match: untouched)
            if indexvar:
                interp.write_var(interp.frame, indexvar, "")
            if matchvar:
                interp.write_var(interp.frame, matchvar, "")
        elif mode == "-exact":
            hit = (pat.lower() if nocase else pat) == cmp_s
        elif mode == "-glob":
            hit = string_match(pat, string, nocase)
        else:
            m = _regex_match(interp, pat, string, nocase)
            if m is not None:
                hit = True
                ng = getattr(m, "ngroups", None)
                if ng is None:
                    ng = m.re.groups
                if indexvar:        # (set before matchvar, as tclsh)
                    spans = [m.span(g) for g in range(ng + 1)]
                    interp.write_var(interp.frame, indexvar, make_list(
                        [make_list([a, b - 1 if a >= 0 else -1]) for a, b in spans]))
                if matchvar:
                    interp.write_var(interp.frame, matchvar,
                                     make_list([m.group(g) or "" for g in range(ng + 1)]))
        if hit:
            j = k + 1
            while j < len(pairs) and to_str(pairs[j]) == "-":
                j += 2
            if j >= len(pairs):
                raise TclError(f'no body specified for pattern "{to_str(pairs[j - 1])}"',
                               "TCL OPERATION SWITCH FALLTHROUGH")
            return interp.eval_in(to_str(pairs[j]), interp.frame,
                                  f'"{_trunc(to_str(pairs[k]), 50)}" arm')
    return ""


def _trunc(s, n):
    return s if len(s) <= n else s[:n] + "..."


def _regex_match(interp, pat, s, nocase):
    return compile_regex(pat, nocase=nocase).search(s)


def _options_dict(d):
    return TclDict(dict(d))


def error_options(interp, e):
    # those of the return that raised it first (each key below that is among
    # them keeps its place and takes its value, as Tcl_DictObjPut)
    opts = dict(getattr(e, "return_opts", None) or ())
    opts["-code"] = 1
    opts["-level"] = 0
    opts["-errorstack"] = errorstack.final(interp, e)
    opts["-errorcode"] = e.errorcode
    opts["-errorinfo"] = e.errorinfo if e.errorinfo is not None else e.message
    opts["-errorline"] = e.line
    during = getattr(e, "during", None)     # set by try (run_try)
    if during is not None:
        opts["-during"] = TclDict(dict(during))
    return opts


def return_options(ropts, code, level):
    """Tcl_GetReturnOptions for a return: its own options in their order, then
    -code and -level (TclMergeReturnOptions took those two out)."""
    opts = {k: v for k, v in (ropts or {}).items() if k not in ("-code", "-level")}
    opts["-code"] = code
    opts["-level"] = level
    if code == 1 and "-errorcode" not in opts:
        opts["-errorcode"] = "NONE"
    return opts


def ok_options(interp, value, code=0, consume=True):
    """The options of an ok (break, continue) result: those of the return that
    completed with this very value (Tcl keeps them with the result,
    iPtr->returnOpts; a try that passes the outcome on leaves them there)."""
    kept = interp.assoc.pop("return_opts", None) if consume else interp.assoc.get("return_opts")
    if kept is not None and kept[0] is value:
        return return_options(kept[1], code, 0)
    return {"-code": code, "-level": 0}


def catch_result(interp, f, r, rvar, ovar):
    """Store catch's result/options for r (value, signal or TclError); return the code."""
    if isinstance(r, TclError):
        interp.record_error(r)
        interp.assoc["errorline"] = r.line
        code = 1
        value = r.message
        opts = error_options(interp, r)
    elif r.__class__ is Sig:
        if r is BREAK or r is CONTINUE:
            code = 3 if r is BREAK else 4
            value = interp.sig_value
            opts = ok_options(interp, value, code)
        else:
            value, rcode, level, ropts = interp.ret
            code = rcode if level == 0 else 2
            if ropts and "-errorstack" in ropts:
                interp.assoc["errorstack"] = ropts["-errorstack"]   # as Tcl's return does
            opts = return_options(ropts, rcode, level)
    else:
        code, value, opts = 0, r, ok_options(interp, r)
    # a variable that cannot be set gives set's own error, as in Tcl 8.6
    if rvar is not None:
        interp.write_var(f, rvar, value)
    if ovar is not None:
        interp.write_var(f, ovar, _options_dict(opts))
    return code


def cmd_catch(interp, argv):
    if len(argv) < 2 or len(argv) > 4:
        raise wrong_args("catch script ?resultVarName? ?optionVarName?")
    rvar = to_str(argv[2]) if len(argv) > 2 else None
    ovar = to_str(argv[3]) if len(argv) > 3 else None
    f = interp.frame
    try:
        r = interp.eval_unit(to_str(argv[1]), f)
    except TclError as e:
        return catch_result(interp, f, e, rvar, ovar)
    except TclControl as e:
        return catch_result(interp, f, interp.control_signal(e), rvar, ovar)
    return catch_result(interp, f, r, rvar, ovar)


def cmd_error(interp, argv):
    if len(argv) < 2 or len(argv) > 4:
        raise wrong_args("error message ?errorInfo? ?errorCode?")
    e = TclError(to_str(argv[1]), to_str(argv[3]) if len(argv) > 3 else "NONE")
    # as Tcl's error command, the options it sets (so catch lists them first)
    if len(argv) > 2:
        e.return_opts = {"-errorinfo": argv[2]}
        if len(argv) > 3:
            e.return_opts["-errorcode"] = argv[3]
    if len(argv) > 2 and to_str(argv[2]) != "":
        e.errorinfo = to_str(argv[2])
        e.logged = True
        errorstack.already_logged(e)    # its frame logs it no more
        # already logged: its line is the interpreter's last error line, as Tcl's
        e.line = interp.assoc.get("errorline", 1)
    raise e


def cmd_throw(interp, argv):
    if len(argv) != 3:
        raise wrong_args("throw type message")
    if not to_list(argv[1]):
        raise TclError("type must be non-empty list", "TCL OPERATION THROW BADEXCEPTION")
    e = TclError(to_str(argv[2]), to_str(argv[1]))
    e.return_opts = {"-errorcode": argv[1]}     # throw is return -code error -errorcode
    raise e


_CODES = {"ok": 0, "error": 1, "return": 2, "break": 3, "continue": 4}


def _code_value(v):
    s = to_str(v)
    if s in _CODES:
        return _CODES[s]
    i = parse_int(s)
    if i is None or not -0xFFFFFFFF <= i <= 0xFFFFFFFF:
        raise TclError(f'bad completion code "{s}": must be ok, error, return, break, '
                       f'continue, or an integer', "TCL RESULT ILLEGAL_CODE")
    return ((i + 0x80000000) & 0xFFFFFFFF) - 0x80000000      # a C int, as Tcl reads it


def _list_option(value, name, code):
    try:
        to_list(value)
    except TclError:
        raise TclError(f'bad {name} value: expected a list but got "{to_str(value)}"',
                       f"TCL RESULT {code}") from None


def parse_return_options(args):
    """(options dict, value) for `return`'s arguments."""
    opts = {}
    n = len(args)
    i = n - 1 if n % 2 else n
    # `return -options X Y` alone is Tcl's runtime special case (TclCompileReturnCmd's
    # INST_RETURN_STK), whose bad dictionary is 'expected dict'; every other form goes
    # through TclMergeReturnOptions' 'bad -options value'
    short = n == 3 and to_str(args[0]) == "-options"
    _merge_return_options(opts, [(to_str(args[k]), args[k + 1]) for k in range(0, i, 2)], short)
    value = args[i] if i < n else ""
    # checked in TclMergeReturnOptions' order: -code, -level, -errorcode, -errorstack
    code = _code_value(opts.get("-code", 0))
    lv = opts.get("-level", 1)
    level = parse_int(to_str(lv))
    if level is None or level < 0:
        raise TclError(f'bad -level value: expected non-negative integer but got "{to_str(lv)}"',
                       "TCL RESULT ILLEGAL_LEVEL")
    if "-errorcode" in opts:
        _list_option(opts["-errorcode"], "-errorcode", "ILLEGAL_ERRORCODE")
    if "-errorstack" in opts:
        errorstack.check_option(opts["-errorstack"])
    if code == 2:           # -code return is one more level of plain return (Tcl's rule)
        code, level = 0, level + 1
    return opts, code, level, value


def _merge_return_options(opts, items, short=False):
    """Add return's option words to `opts`; an -options dictionary's
    entries count as options given there (its own -options too)."""
    for k, v in items:
        if k != "-options":
            opts[k] = v
            continue
        try:
            d = to_dict(v)
        except TclError:
            what = "expected dict" if short else "bad -options value: expected dictionary"
            raise TclError(f'{what} but got "{to_str(v)}"', "TCL RESULT ILLEGAL_OPTIONS") from None
        _merge_return_options(opts, list(d.items()))


def cmd_return(interp, argv):
    opts, code, level, value = parse_return_options(argv[1:])
    extra = {k: v for k, v in opts.items() if k not in ("-code", "-level")}
    if level == 0:
        return complete_return(interp, value, code, extra)
    interp.ret = (value, code, level, extra)
    return RETURN


def parse_try(argv):
    """(body, handlers, finally) of a try command's words (values): handlers
    are (kind, code or pattern list, variable names, script word)."""
    n = len(argv)
    if n < 2:
        raise wrong_args("try body ?handler ...? ?finally script?")
    handlers = []
    fin = None
    i = 2
    while i < n:
        kw = get_index(to_str(argv[i]), ["finally", "on", "trap"], "handler type")
        if kw == "on" or kw == "trap":
            if i + 4 > n:
                raise TclError(f'wrong # args to {kw} clause: must be "... {kw} '
                               f'{"code" if kw == "on" else "pattern"} variableList script"',
                               "TCL OPERATION TRY ON ARGUMENT" if kw == "on" else
                               "TCL OPERATION TRY TRAP ARGUMENT")
            what = argv[i + 1]
            if kw == "on":
                what = _code_value(what)
            else:
                what = [to_str(x) for x in to_list(what)]
            vars_ = [to_str(x) for x in to_list(argv[i + 2])]
            handlers.append((kw, what, vars_, i + 3))
            i += 4
        elif kw == "finally":
            if i + 2 != n:
                if i + 1 >= n:
                    raise TclError('wrong # args to finally clause: must be "... finally script"',
                                   "TCL OPERATION TRY FINALLY ARGUMENT")
                raise TclError("finally clause must be last", "TCL OPERATION TRY FINALLY NONTERMINAL")
            fin = i + 1
            i += 2
    if handlers and to_str(argv[handlers[-1][3]]) == "-":
        raise TclError('last non-finally clause must not have a body of "-"',
                       "TCL OPERATION TRY BADFALLTHROUGH")
    return 1, handlers, fin


def cmd_try(interp, argv):
    body, handlers, fin = parse_try(argv)
    name = to_str(argv[0])

    def runner(k, context):
        src = to_str(argv[k])

        def run(f):
            try:
                return interp.eval_unit(src, f)
            except TclError as e:
                # each script is its own unit: Tcl's TryPostBody/Handler/Final line;
                # try returns the error with its options (logged, its line kept)
                e.errorinfo += f"\n    ({context} line {e.line})"
                e.logged = True
                raise
        return run
    hs = [(kw, what, vars_, None if to_str(argv[k]) == "-" else
           runner(k, f'"{name} ... {kw}" handler'))
          for kw, what, vars_, k in handlers]
    return run_try(interp, interp.frame, runner(body, f'"{name}" body'), hs,
                   None if fin is None else runner(fin, f'"{name} ... finally" body'))


def run_try(interp, f, body, handlers, fin):
    """Run try's body, the first matching handler and the finally script;
    each is a callable frame -> value | signal (a handler None falls through).
    An error in a handler or in the finally script carries the options of
    the outcome it replaced as -during, as Tcl's does."""
    r = _attempt(body, f, interp)
    code, value, opts = _outcome(interp, r)
    result = r
    result_opts = opts
    for idx, (kw, what, vars_, script) in enumerate(handlers):
        if kw == "on":
            match = what == code
        else:
            if code != 1:
                continue
            ec = [to_str(x) for x in to_list(opts.get("-errorcode", "NONE"))]
            match = ec[:len(what)] == what
        if not match:
            continue
        j = idx
        while handlers[j][3] is None:
            j += 1
        script = handlers[j][3]

        def handler(f, script=script, vars_=vars_):
            if vars_:
                interp.write_var(f, vars_[0], value)
            if len(vars_) > 1:
                interp.write_var(f, vars_[1], TclDict(dict(opts)))
            return script(f)
        result = _attempt(handler, f, interp)
        if isinstance(result, TclError):
            result.during = opts
        result_opts = None
        break
    if fin is not None:
        saved_ret = interp.ret
        if result_opts is None:
            result_opts = _outcome(interp, result)[2]
        fr = _attempt(fin, f, interp)
        if isinstance(fr, TclError):
            fr.during = result_opts
            raise fr
        if fr.__class__ is Sig:
            return fr
        interp.ret = saved_ret
    if isinstance(result, TclError):
        raise result
    return result


def _attempt(run, f, interp):
    """run(f)'s value or signal, or the TclError it raised."""
    try:
        return run(f)
    except TclError as e:
        return e
    except TclControl as e:
        return interp.control_signal(e)


def _outcome(interp, r):
    if isinstance(r, TclError):
        interp.record_error(r)
        return 1, r.message, error_options(interp, r)
    if r.__class__ is Sig:
        if r is BREAK or r is CONTINUE:
            code = 3 if r is BREAK else 4
            return code, interp.sig_value, ok_options(interp, interp.sig_value, code, False)
        value, rcode, level, ropts = interp.ret
        return rcode if level == 0 else 2, value, return_options(ropts, rcode, level)
    return 0, r, ok_options(interp, r, 0, False)


COMMANDS = {
    "if": cmd_if, "while": cmd_while, "for": cmd_for, "foreach": cmd_foreach,
    "lmap": cmd_lmap, "break": cmd_break, "continue": cmd_continue, "switch": cmd_switch,
    "catch": cmd_catch, "error": cmd_error, "throw": cmd_throw, "return": cmd_return,
    "try": cmd_try,
}
