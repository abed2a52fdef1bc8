"""Math functions of expr (::tcl::mathfunc) and operator commands (::tcl::mathop).

Each function takes the argument values and returns an int or float with
Tcl 8.6's semantics: int() and wide() keep the low 64 bits, entier() and
round() give exact integers (round halves away from zero), rand() is Tcl's
Park-Miller generator so `srand(n)` repeats tclsh's sequence.
"""

import math
import time

import rqs.tcl.arith as E
from rqs.tcl.cmdargs import wrong_args
from rqs.tcl.errors import TclError
from rqs.tcl.values import number_text, octal_hint, parse_number, to_bool, to_str

def _wrong(name, few):
    return TclError(f'{"not enough" if few else "too many"} arguments for math function '
                    f'"{name}"', "TCL WRONGARGS")


def _dbl(v):
    c = v.__class__
    if c is float:
        if v != v:
            raise E.not_a_number()
        return v
    if c is int:
        try:
            return float(v)
        except OverflowError:
            return math.inf if v > 0 else -math.inf
    r = parse_number(to_str(v))
    if r is None:
        raise TclError(f'expected floating-point number but got "{number_text(to_str(v))}"'
                       + octal_hint(to_str(v)), "TCL VALUE NUMBER")
    return _dbl(r)


_FP = "floating-point number"


def _numv(v, what="number"):
    """A number (int kept int); `what` names the expected kind in the error
    ("floating-point number" for min, max and the like, as tclsh says)."""
    c = v.__class__
    if c is int:
        return v
    if c is float:
        if v != v:
            raise E.not_a_number()
        return v
    r = parse_number(to_str(v))
    if r is None:
        raise TclError(f'expected {what} but got "{number_text(to_str(v))}"'
                       + octal_hint(to_str(v)),
                       "TCL VALUE NUMBER")
    if r != r:
        raise E.not_a_number()
    return r


def _math_error(e):
    """The Tcl error for the exception a Python math function raised."""
    if isinstance(e, OverflowError):
        return TclError("floating-point value too large to represent",
                        "ARITH OVERFLOW {floating-point value too large to represent}")
    return E._domain()


def _f1(fn):
    def g(args):
        x = _dbl(args[0])
        try:
            r = fn(x)
        except (ValueError, ZeroDivisionError, OverflowError) as e:
            raise _math_error(e)
        return E._check(r)
    return g


def _f2(fn):
    def g(args):
        x = _dbl(args[0])
        y = _dbl(args[1])
        try:
            r = fn(x, y)
        except (ValueError, ZeroDivisionError, OverflowError) as e:
            raise _math_error(e)
        return E._check(r)
    return g


def _wrap64(i):
    i &= (1 << 64) - 1
    return i - (1 << 64) if i >= (1 << 63) else i


def _trunc(v):
    x = _numv(v)
    if x.__class__ is int:
        return x
    if x != x or x in (math.inf, -math.inf):
        raise TclError("integer value too large to represent" if x == x else
                       "domain error: argument not in valid range",
                       "ARITH IOVERFLOW {integer value too large to represent}")
    return int(x)


def f_int(args):
    return _wrap64(_trunc(args[0]))


def f_entier(args):
    return _trunc(args[0])


def f_round(args):
    x = _numv(args[0])
    if x.__class__ is int:
        return x
    if x != x or x in (math.inf, -math.inf):
        raise TclError("integer value too large to represent",
                       "ARITH IOVERFLOW {integer value too large to represent}")
    # as Tcl's ExprRoundFunc: the integer part, one further out when the
    # fraction is a half or more (x + 0.5 would round 0.49999999999999994 up)
    frac, whole = math.modf(x)
    r = int(whole)
    if frac >= 0.5:
        return r + 1
    if frac <= -0.5:
        return r - 1
    return r


def f_abs(args):
    x = _numv(args[0])
    if x.__class__ is int:
        return -x if x < 0 else x
    return math.fabs(x)


def _abs_cmd(interp, argv):
    """::tcl::mathfunc::abs as a command: a value that is not negative
    comes back as it was given (ExprAbsFunc's unChanged: " 0x10" stays)."""
    if len(argv) != 2:
        return call_func(interp, "abs", list(argv[1:]))
    v = argv[1]
    x = _numv(v)
    if x.__class__ is int:
        if x > 0 or (x == 0 and "-" not in to_str(v).split("0", 1)[0]):
            return v
        return -x
    if x > 0 or (x == 0 and math.copysign(1.0, x) > 0):
        return v
    return -x


def f_double(args):
    return _dbl(args[0])


def f_bool(args):
    v = args[0]
    if v.__class__ is float and v != v:
        raise E.not_a_number()
    return 1 if to_bool(v) else 0


def f_isqrt(args):
    x = _numv(args[0])
    if x < 0:
        raise TclError("square root of negative argument",
                       "ARITH DOMAIN {square root of negative argument}")
    if x.__class__ is float:
        if x == math.inf:
            raise E._domain()
        x = int(x)
    if x < 0:
        raise TclError("square root of negative argument",
                       "ARITH DOMAIN {square root of negative argument}")
    return math.isqrt(x)


def f_sqrt(args):
    x = args[0]
    if x.__class__ is not int and x.__class__ is not float:
        x = parse_number(to_str(x))
        if x is None:
            _dbl(args[0])
    if x.__class__ is int and x >= 0:
        try:
            return math.sqrt(x)
        except OverflowError:
            return float(math.isqrt(x))
    x = _dbl(x)
    if x < 0:
        return -math.nan        # C's sqrt: a NaN (printed -NaN), not an error
    return math.sqrt(x)


def _minmax(name, pick):
    def g(args):
        if not args:
            raise TclError(f'not enough arguments to math function "{name}"',
                           "TCL WRONGARGS")
        try:
            best = _numv(args[0], _FP)
            for a in args[1:]:
                v = _numv(a, _FP)
                if pick(v, best):
                    best = v
        except TclError as e:
            if e.errorcode == "TCL VALUE NUMBER":
                e.errorcode = "NONE"        # tclsh's min and max leave no error code
            raise
        return best
    return g


def f_pow(args):
    """pow() is C's pow on doubles (unlike the ** operator)."""
    x, y = _dbl(args[0]), _dbl(args[1])
    try:
        r = math.pow(x, y)
    except ValueError:
        if x == 0.0 and y < 0:
            return math.inf if (y % 2 != 1 or math.copysign(1.0, x) > 0) else -math.inf
        raise E._domain()
    except OverflowError:
        return math.inf if x > 0 or float(y) % 2 == 0 else -math.inf
    return E._check(r)


def _int_round(args, fn, direction):
    """floor/ceil: of an integer, the nearest double on that side of it
    (Tcl rounds a bignum toward -Inf for floor, +Inf for ceil)."""
    x = _numv(args[0], _FP)
    if x.__class__ is int:
        try:
            d = float(x)
        except OverflowError:
            return math.inf if x > 0 else -math.inf
        if direction < 0 and d > x:
            d = math.nextafter(d, -math.inf)
        elif direction > 0 and d < x:
            d = math.nextafter(d, math.inf)
        return d
    return _f1(fn)([x])


def _ceil(x):
    if not math.isfinite(x):
        return x
    r = float(math.ceil(x))
    return math.copysign(r, x) if r == 0.0 else r


def _floor(x):
    if not math.isfinite(x):
        return x
    r = float(math.floor(x))
    return math.copysign(r, x) if r == 0.0 else r


def f_fmod(args):
    x, y = _dbl(args[0]), _dbl(args[1])
    if y == 0.0 or math.isinf(x):
        raise E._domain()
    return E._check(math.fmod(x, y))


def _logarithm(log, x):
    # tclsh: log(0) is -Inf, a negative argument a domain error
    if x <= 0:
        if x == 0:
            return -math.inf
        raise E._domain()
    return log(x)


def f_log(args):
    return _logarithm(math.log, _dbl(args[0]))


def f_log10(args):
    return _logarithm(math.log10, _dbl(args[0]))


def f_exp(args):
    x = _dbl(args[0])
    try:
        return math.exp(x)
    except OverflowError:
        return math.inf


def _cosh(x):
    try:
        return math.cosh(x)
    except OverflowError:
        return math.inf


def _sinh(x):
    try:
        return math.sinh(x)
    except OverflowError:
        return math.copysign(math.inf, x)


def f_wide(args):
    return _wrap64(_trunc(args[0]))


_RAND_IA = 16807
_RAND_IM = 2147483647
_RAND_IQ = 127773
_RAND_IR = 2836
_RAND_MASK = 123459876


def f_rand(interp):
    if interp.rand_seed is None:
        seed = (int(time.time() * 1000003) + id(interp)) & 0x7FFFFFFF
        if seed == 0 or seed == 0x7FFFFFFF:
            seed ^= _RAND_MASK
        interp.rand_seed = seed
    s = interp.rand_seed
    tmp = s // _RAND_IQ
    s = _RAND_IA * (s - tmp * _RAND_IQ) - _RAND_IR * tmp
    if s < 0:
        s += _RAND_IM
    interp.rand_seed = s
    return s * (1.0 / _RAND_IM)


def f_srand(interp, args):
    v = _numv(args[0], "integer")
    if v.__class__ is float:
        raise TclError(f'expected integer but got "{number_text(to_str(args[0]))}"',
                       "TCL VALUE NUMBER")
    s = v & 0x7FFFFFFF
    if s == 0 or s == 0x7FFFFFFF:
        s ^= _RAND_MASK
    interp.rand_seed = s
    return f_rand(interp)


# name -> (min args, max args or None, function of the argument list)
FUNCS = {
    "abs": (1, 1, f_abs), "acos": (1, 1, _f1(math.acos)), "asin": (1, 1, _f1(math.asin)),
    "atan": (1, 1, _f1(math.atan)), "atan2": (2, 2, _f2(math.atan2)),
    "bool": (1, 1, f_bool), "ceil": (1, 1, lambda args: _int_round(args, _ceil, 1)),
    "cos": (1, 1, _f1(math.cos)), "cosh": (1, 1, _f1(_cosh)), "double": (1, 1, f_double),
    "entier": (1, 1, f_entier), "exp": (1, 1, f_exp),
    "floor": (1, 1, lambda args: _int_round(args, _floor, -1)),
    "fmod": (2, 2, f_fmod), "hypot": (2, 2, _f2(math.hypot)), "int": (1, 1, f_int),
    "isqrt": (1, 1, f_isqrt), "log": (1, 1, f_log), "log10": (1, 1, f_log10),
    "max": (0, None, _minmax("max", lambda v, b: v > b)),
    "min": (0, None, _minmax("min", lambda v, b: v < b)),
    "pow": (2, 2, f_pow), "round": (1, 1, f_round), "sin": (1, 1, _f1(math.sin)),
    "sinh": (1, 1, _f1(_sinh)), "sqrt": (1, 1, f_sqrt), "tan": (1, 1, _f1(math.tan)),
    "tanh": (1, 1, _f1(math.tanh)), "wide": (1, 1, f_wide),
}


def call_func(interp, name, args):
    """Apply math function `name` to the argument values."""
    if name == "rand":
        if args:
            raise _wrong("rand", False)
        return f_rand(interp)
    if name == "srand":
        if len(args) != 1:
            raise _wrong("srand", len(args) < 1)
        return f_srand(interp, args)
    lo, hi, fn = FUNCS[name]
    if len(args) < lo:
        raise _wrong(name, True)
    if hi is not None and len(args) > hi:
        raise _wrong(name, False)
    return fn(args)


# command function -> direct evaluator, so expr skips building argv
DIRECT = {}


def _make_func_cmd(name):
    def cmd(interp, argv):
        return call_func(interp, name, list(argv[1:]))
    if name == "abs":
        cmd = _abs_cmd
    DIRECT[cmd] = lambda interp, n, args, name=name: call_func(interp, name, args)
    return cmd


def _opcmd(op):
    """::tcl::mathop::OP as a command (n-ary where Tcl's is)."""
    fn = E.BINOPS.get(op)

    def wrong(argv, usage):
        # Tcl_WrongNumArgs: the command as invoked (`!` through a namespace path)
        return wrong_args(f"{to_str(argv[0])} {usage}")

    if op in ("+", "*", "&", "|", "^"):
        ident = {"+": 0, "*": 1, "&": -1, "|": 0, "^": 0}[op]

        def nary(interp, argv):
            args = argv[1:]
            if not args:
                return ident
            acc = E.num(args[0], op) if op in "+*" else E.intarg(args[0], op)
            for a in args[1:]:
                acc = fn(acc, a)
            return acc
        return nary
    if op in ("-", "/"):
        # one argument: its negation, or its reciprocal
        if op == "-":
            unary = E.un_minus
        else:
            def unary(x):
                return E.op_div(1.0, x)

        def minus_or_div(interp, argv):
            args = argv[1:]
            if not args:
                raise wrong(argv, "value ?value ...?")
            if len(args) == 1:
                return unary(args[0])
            acc = args[0]
            for a in args[1:]:
                acc = fn(acc, a)
            return acc
        return minus_or_div
    if op == "**":
        def pw(interp, argv):
            args = argv[1:]
            if not args:
                return 1
            acc = E.num(args[-1], op)
            for a in reversed(args[:-1]):
                acc = fn(a, acc)
            return acc
        return pw
    if op in ("<", ">", "<=", ">=", "==", "eq"):
        def chain(interp, argv):
            args = argv[1:]
            for i in range(len(args) - 1):
                if not fn(args[i], args[i + 1]):
                    return 0
            return 1
        return chain
    if op in ("%", "<<", ">>", "!=", "ne", "in", "ni"):

        def binary(interp, argv):
            if len(argv) != 3:
                raise wrong(argv, "value list" if op in ("in", "ni") else
                            "integer integer" if op == "%" else
                            "integer shift" if op in ("<<", ">>") else "value value")
            return fn(argv[1], argv[2])
        return binary
    if op in ("!", "~"):
        un = E.UNOPS[op]

        def unary(interp, argv):
            if len(argv) != 2:
                raise wrong(argv, "boolean" if op == "!" else "integer")
            return un(argv[1])
        return unary
    raise AssertionError(op)


MATHOPS = ["+", "-", "*", "/", "%", "**", "<<", ">>", "&", "|", "^", "<", ">", "<=", ">=",
           "==", "!=", "eq", "ne", "in", "ni", "!", "~"]


def install(interp):
    for name in list(FUNCS) + ["rand", "srand"]:
        interp.add_command("::tcl::mathfunc::" + name, _make_func_cmd(name))
    for op in MATHOPS:
        interp.add_command("::tcl::mathop::" + op, _opcmd(op))
    interp.find_namespace("::tcl::mathop").exports = ["*"]
