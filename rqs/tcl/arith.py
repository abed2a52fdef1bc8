"""Tcl's operators on values (the arithmetic of tclExecute.c).

Each `op_X(a, b)` / `un_X(a)` takes values and returns a value with tclsh's
numeric rules (integer overflow to bignum, double formatting, domain and
division errors); rqs.tcl.expr calls them, and rqs.tcl.mathfunc exposes
them as ::tcl::mathop commands.
"""

import math

from rqs.tcl.errors import TclError
from rqs.tcl.values import (_bool_word, format_double, looks_octal, parse_number, to_bool,
                             to_list, to_str)


def _nonnum(v, op):
    s = to_str(v)
    if s == "":
        return TclError(f'can\'t use empty string as operand of "{op}"',
                        "ARITH DOMAIN {empty string}")
    if looks_octal(s):
        return TclError(f'can\'t use invalid octal number as operand of "{op}"',
                        "ARITH DOMAIN {invalid octal number}")
    return TclError(f'can\'t use non-numeric string as operand of "{op}"',
                    "ARITH DOMAIN {non-numeric string}")


def _nan_operand(op):
    return TclError(f'can\'t use non-numeric floating-point value as operand of "{op}"',
                    "ARITH DOMAIN {non-numeric floating-point value}")


def num(v, op):
    c = v.__class__
    if c is int:
        return v
    if c is float:
        if v != v:
            raise _nan_operand(op)
        return v
    r = parse_number(v if c is str else to_str(v))
    if r is None:
        raise _nonnum(v, op)
    if r != r:
        raise _nan_operand(op)
    return r


def num_or_none(v):
    c = v.__class__
    if c is int or c is float:
        return v
    return parse_number(v if c is str else to_str(v))


def intarg(v, op):
    r = num(v, op)
    if r.__class__ is float:
        raise TclError(f'can\'t use floating-point value as operand of "{op}"',
                       "ARITH DOMAIN {floating-point value}")
    return r


def _domain():
    return TclError("domain error: argument not in valid range",
                    "ARITH DOMAIN {domain error: argument not in valid range}")


def _check(r):
    if r.__class__ is float and r != r:
        raise _domain()
    return r


def to_float(x):
    """float(x), an integer too large for a double being +-Inf as in Tcl."""
    try:
        return float(x)
    except OverflowError:
        return math.inf if x > 0 else -math.inf


def _fadd(a, b):
    try:
        return _check(a + b)
    except OverflowError:
        return _check(to_float(a) + to_float(b))


def op_add(a, b):
    return _fadd(num(a, "+"), num(b, "+"))


def op_sub(a, b):
    a = num(a, "-")
    b = num(b, "-")
    try:
        return _check(a - b)
    except OverflowError:
        return _check(to_float(a) - to_float(b))


def op_mul(a, b):
    a = num(a, "*")
    b = num(b, "*")
    try:
        return _check(a * b)
    except OverflowError:
        return _check(to_float(a) * to_float(b))


def _divzero():
    return TclError("divide by zero", "ARITH DIVZERO {divide by zero}")


def op_div(a, b):
    a = num(a, "/")
    b = num(b, "/")
    if a.__class__ is int and b.__class__ is int:
        if b == 0:
            raise _divzero()
        return a // b
    a = to_float(a) if a.__class__ is int else a
    b = to_float(b) if b.__class__ is int else b
    if b == 0.0:
        if a == 0.0 or a != a:
            raise _domain()
        return math.copysign(math.inf, a) * math.copysign(1.0, b)
    return _check(a / b)


def op_mod(a, b):
    a = intarg(a, "%")
    b = intarg(b, "%")
    if b == 0:
        raise _divzero()
    return a % b


def op_pow(a, b):
    a0 = a
    a = num(a, "**")
    b = num(b, "**")
    if b.__class__ is int and b == 1 and a.__class__ is int:
        return a0           # Tcl returns the base operand itself
    if a.__class__ is int and b.__class__ is int:
        if b < 0:
            if a == 0:
                raise TclError("exponentiation of zero by negative power",
                               "ARITH DOMAIN {exponentiation of zero by negative power}")
            if a == 1:
                return 1
            if a == -1:
                return -1 if b % 2 else 1
            return 0
        if a in (0, 1):
            return a if b else 1
        if a == -1:
            return -1 if b % 2 else 1
        # an exponent past one mp_digit (2**28 - 1) Tcl refuses; so a result
        # of over a billion bits here, which Tcl could not hold either
        if b > 0x0FFFFFFF or b * (abs(a).bit_length() - 1) > 2 ** 30:
            raise TclError("exponent too large")     # no error code, as tclsh
        try:
            return a ** b
        except MemoryError:
            raise TclError("exponent too large")     # no error code, as tclsh
    if a == 0 and b < 0:
        raise TclError("exponentiation of zero by negative power",
                       "ARITH DOMAIN {exponentiation of zero by negative power}")
    try:
        return _check(math.pow(to_float(a), to_float(b)))
    except OverflowError:
        return math.inf
    except ValueError:
        raise _domain()


_INT_MAX = 2 ** 31 - 1


def _too_large():
    return TclError("integer value too large to represent",
                    "ARITH IOVERFLOW {integer value too large to represent}")


def _shift_too_large():
    # tclsh leaves ::errorCode NONE for this one
    return TclError("integer value too large to represent", "NONE")


def op_shl(a, b):
    a = intarg(a, "<<")
    b = intarg(b, "<<")
    if b < 0:
        raise TclError("negative shift argument", "NONE")
    if a == 0:
        return 0
    if b > _INT_MAX:
        raise _shift_too_large()
    try:
        return a << b
    except MemoryError:
        raise _shift_too_large()


def op_shr(a, b):
    a = intarg(a, ">>")
    b = intarg(b, ">>")
    if b < 0:
        raise TclError("negative shift argument", "NONE")
    if b > a.bit_length():
        return -1 if a < 0 else 0
    return a >> b


def op_band(a, b):
    return intarg(a, "&") & intarg(b, "&")


def op_bor(a, b):
    return intarg(a, "|") | intarg(b, "|")


def op_bxor(a, b):
    return intarg(a, "^") ^ intarg(b, "^")


def op_lt(a, b):
    if a.__class__ is int and b.__class__ is int:
        return 1 if a < b else 0
    x, y = num_or_none(a), num_or_none(b)
    if x is not None and y is not None:
        return 1 if x < y else 0
    return 1 if to_str(a) < to_str(b) else 0


def op_gt(a, b):
    x, y = num_or_none(a), num_or_none(b)
    if x is not None and y is not None:
        return 1 if x > y else 0
    return 1 if to_str(a) > to_str(b) else 0


def op_le(a, b):
    x, y = num_or_none(a), num_or_none(b)
    if x is not None and y is not None:
        return 1 if x <= y else 0
    return 1 if to_str(a) <= to_str(b) else 0


def op_ge(a, b):
    x, y = num_or_none(a), num_or_none(b)
    if x is not None and y is not None:
        return 1 if x >= y else 0
    return 1 if to_str(a) >= to_str(b) else 0


def op_eq(a, b):
    x, y = num_or_none(a), num_or_none(b)
    if x is not None and y is not None:
        return 1 if x == y else 0
    return 1 if to_str(a) == to_str(b) else 0


def op_ne(a, b):
    return 1 - op_eq(a, b)


def op_seq(a, b):
    return 1 if to_str(a) == to_str(b) else 0


def op_sne(a, b):
    return 0 if to_str(a) == to_str(b) else 1


def op_in(a, b):
    s = to_str(a)
    for x in to_list(b):
        if to_str(x) == s:
            return 1
    return 0


def op_ni(a, b):
    return 1 - op_in(a, b)


BINOPS = {
    "+": op_add, "-": op_sub, "*": op_mul, "/": op_div, "%": op_mod, "**": op_pow,
    "<<": op_shl, ">>": op_shr, "&": op_band, "|": op_bor, "^": op_bxor,
    "<": op_lt, ">": op_gt, "<=": op_le, ">=": op_ge, "==": op_eq, "!=": op_ne,
    "eq": op_seq, "ne": op_sne, "in": op_in, "ni": op_ni,
}


def un_minus(a):
    a = num(a, "-")
    return -a


def un_plus(a):
    return num(a, "+")


def un_not(a):
    c = a.__class__
    if c is int:
        return 0 if a else 1
    if c is float:
        if a != a:
            raise _nan_operand("!")
        return 0 if a else 1
    s = to_str(a)
    r = parse_number(s)
    if r is not None:
        if r != r:
            raise _nan_operand("!")     # the string NaN as well as a NaN value
        return 0 if r else 1
    b = _bool_word(s)
    if b is None:
        raise _nonnum(a, "!")
    return 0 if b else 1


def un_bnot(a):
    return ~intarg(a, "~")


UNOPS = {"-": un_minus, "+": un_plus, "!": un_not, "~": un_bnot}


def not_a_number():
    return TclError("floating point value is Not a Number",
                    "ARITH DOMAIN {floating point value is Not a Number}")


def truth(v):
    """Boolean value of an operand of && || ?: (tclsh's messages)."""
    c = v.__class__
    if c is int:
        return v != 0
    if c is float:
        if v != v:
            raise not_a_number()
        return v != 0.0
    return to_bool(v)


def shimmer(cell, s):
    """The number a variable's string s denotes when s is that number's
    canonical form (then the cell keeps the number); else s unchanged."""
    r = parse_number(s)
    if r is None:
        return s
    if r.__class__ is int:
        if str(r) != s:
            return s
    elif format_double(r) != s:
        return s
    # (not for a traced variable: keeping the number is no Tcl read or write)
    if cell is not None and not cell.traced and cell.value is s:
        cell.value = r
    return r


def result_value(v):
    """expr's result: numeric strings become numbers (expr {"0x10"} is 16)."""
    c = v.__class__
    if c is int:
        return v
    if c is float:
        if v != v:
            raise _domain()
        return v
    s = to_str(v)
    r = parse_number(s)
    if r is None:
        return v
    if r.__class__ is float and r != r:
        raise _domain()
    return r
