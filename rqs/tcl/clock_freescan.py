"""Free-form `clock scan` (no -format), as Tcl 8.6 does it.

Tcl parses the string with a yacc grammar (generic/tclGetDate.y, the old
getdate.y) and assembles the parsed fields in clock.tcl's FreeScan.  This is a
port of both: the lexer and its word tables as they are, and a parser that
takes the same steps as yacc's LALR(1) automaton on this grammar -- one token
of lookahead, a shift preferred to a reduction, an error reported at the
lookahead token with its columns (`syntax error (characters 5-8)`).  Dates
before 14 September 1752 are Julian, as clock.tcl's default changeover.
"""

import datetime
import time as _time

from rqs.tcl.errors import TclError
from rqs.tcl.clock_zone import LOCALTIME, WideOffset, beyond_rules

# ---------------------------------------------------------------- tokens

AGO, DAY, DAYZONE, ID, MERIDIAN, MONTH, MONTH_UNIT, STARDATE, SEC_UNIT = range(1, 10)
UNUMBER, ZONE, EPOCH, DST, ISOBASE, DAY_UNIT, NEXT, EOF = range(10, 18)
_UNITS = (SEC_UNIT, DAY_UNIT, MONTH_UNIT)
_MER24, _MERAM, _MERPM = 0, 1, 2
_DST_ON, _DST_OFF, _DST_MAYBE = 0, 1, 2


def _hour(x):
    return 60 * x


_MONTH_DAY = [
    ("january", MONTH, 1), ("february", MONTH, 2), ("march", MONTH, 3),
    ("april", MONTH, 4), ("may", MONTH, 5), ("june", MONTH, 6), ("july", MONTH, 7),
    ("august", MONTH, 8), ("september", MONTH, 9), ("sept", MONTH, 9),
    ("october", MONTH, 10), ("november", MONTH, 11), ("december", MONTH, 12),
    ("sunday", DAY, 0), ("monday", DAY, 1), ("tuesday", DAY, 2), ("tues", DAY, 2),
    ("wednesday", DAY, 3), ("wednes", DAY, 3), ("thursday", DAY, 4), ("thur", DAY, 4),
    ("thurs", DAY, 4), ("friday", DAY, 5), ("saturday", DAY, 6),
]
_UNIT_TABLE = {
    "year": (MONTH_UNIT, 12), "month": (MONTH_UNIT, 1), "fortnight": (DAY_UNIT, 14),
    "week": (DAY_UNIT, 7), "day": (DAY_UNIT, 1), "hour": (SEC_UNIT, 3600),
    "minute": (SEC_UNIT, 60), "min": (SEC_UNIT, 60), "second": (SEC_UNIT, 1),
    "sec": (SEC_UNIT, 1),
}
_OTHER = {
    "tomorrow": (DAY_UNIT, 1), "yesterday": (DAY_UNIT, -1), "today": (DAY_UNIT, 0),
    "now": (SEC_UNIT, 0), "last": (UNUMBER, -1), "this": (SEC_UNIT, 0), "next": (NEXT, 1),
    "ago": (AGO, 1), "epoch": (EPOCH, 0), "stardate": (STARDATE, 0),
}
# (C's integer division: HOUR(7/2) is three hours)
_ZONES = {
    "gmt": (ZONE, 0), "ut": (ZONE, 0), "utc": (ZONE, 0), "uct": (ZONE, 0),
    "wet": (ZONE, 0), "bst": (DAYZONE, 0), "wat": (ZONE, 1), "at": (ZONE, 2),
    "nft": (ZONE, 3), "nst": (ZONE, 3), "ndt": (DAYZONE, 3), "ast": (ZONE, 4),
    "adt": (DAYZONE, 4), "est": (ZONE, 5), "edt": (DAYZONE, 5), "cst": (ZONE, 6),
    "cdt": (DAYZONE, 6), "mst": (ZONE, 7), "mdt": (DAYZONE, 7), "pst": (ZONE, 8),
    "pdt": (DAYZONE, 8), "yst": (ZONE, 9), "ydt": (DAYZONE, 9), "hst": (ZONE, 10),
    "hdt": (DAYZONE, 10), "cat": (ZONE, 10), "ahst": (ZONE, 10), "nt": (ZONE, 11),
    "idlw": (ZONE, 12), "cet": (ZONE, -1), "cest": (DAYZONE, -1), "met": (ZONE, -1),
    "mewt": (ZONE, -1), "mest": (DAYZONE, -1), "swt": (ZONE, -1), "sst": (DAYZONE, -1),
    "fwt": (ZONE, -1), "fst": (DAYZONE, -1), "eet": (ZONE, -2), "bt": (ZONE, -3),
    "it": (ZONE, -3), "zp4": (ZONE, -4), "zp5": (ZONE, -5), "ist": (ZONE, -5),
    "zp6": (ZONE, -6), "wast": (ZONE, -7), "wadt": (DAYZONE, -7), "jt": (ZONE, -7),
    "cct": (ZONE, -8), "jst": (ZONE, -9), "jdt": (DAYZONE, -9), "kst": (ZONE, -9),
    "kdt": (DAYZONE, -9), "cast": (ZONE, -9), "cadt": (DAYZONE, -9), "east": (ZONE, -10),
    "eadt": (DAYZONE, -10), "gst": (ZONE, -10), "nzt": (ZONE, -12), "nzst": (ZONE, -12),
    "nzdt": (DAYZONE, -12), "idle": (ZONE, -12), "dst": (DST, 0),
}
_ZONES = {k: (t, _hour(v)) for k, (t, v) in _ZONES.items()}
_MILITARY = {c: (ZONE, _hour(v) + _hour(100)) for c, v in zip(
    "abcdefghiklmnopqrstuvwxyz",
    [-1, -2, -3, -4, -5, -6, -7, -8, -9, -10, -11, -12, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11,
     12, 0])}
_T_ZONE = _hour(7) + _hour(100)         # the military zone 't': the ISO 8601 "T"


def _wrap(n):
    """n as C's time_t (64 bits) holds it."""
    n &= (1 << 64) - 1
    return n - (1 << 64) if n >> 63 else n


def _lookup_word(buff):
    """LookupWord: the token for a word (buff is lower-cased and, as in C,
    changed in place by the abbreviation and plural steps)."""
    buff = buff.lower()
    if buff in ("am", "a.m."):
        return MERIDIAN, _MERAM
    if buff in ("pm", "p.m."):
        return MERIDIAN, _MERPM
    abbrev = len(buff) == 3
    if len(buff) == 4 and buff[3] == ".":
        abbrev, buff = True, buff[:3]
    for name, kind, value in _MONTH_DAY:
        if (name[:3] == buff) if abbrev else (name == buff):
            return kind, value
    if buff in _ZONES:
        return _ZONES[buff]
    if buff in _UNIT_TABLE:
        return _UNIT_TABLE[buff]
    if len(buff) > 1 and buff[-1] == "s":
        buff = buff[:-1]
        if buff in _UNIT_TABLE:
            return _UNIT_TABLE[buff]
    if buff in _OTHER:
        return _OTHER[buff]
    if len(buff) == 1 and buff in _MILITARY:
        return _MILITARY[buff]
    if "." in buff and buff.replace(".", "") in _ZONES:
        return _ZONES[buff.replace(".", "")]
    return ID, 0


class _Lexer:
    """TclDatelex over the string: (kind, value, first column, last column)."""

    def __init__(self, text):
        self.s = text
        self.i = 0
        self.digits = 0         # yyDigitCount: of the last number read (lookahead too)

    def next(self):
        s, i = self.s, self.i
        first = i
        n = len(s)
        while True:
            while i < n and s[i] in " \t\n\v\f\r":
                i += 1
            c = s[i] if i < n else "\0"
            if "0" <= c <= "9":
                j = i
                while j < n and "0" <= s[j] <= "9":
                    j += 1
                self.i = j
                self.digits = j - i
                kind = ISOBASE if j - i >= 6 else UNUMBER
                return kind, _wrap(int(s[i:j])), first, j - 1
            if c.isascii() and c.isalpha():
                j = i
                while j < n and ((s[j].isascii() and s[j].isalpha()) or s[j] == "."):
                    j += 1
                self.i = j
                kind, value = _lookup_word(s[i:j][:19])
                return kind, value, first, j - 1
            if c == "\0" or c >= "\x80":
                # the end, or a byte C's signed char makes negative: yacc's end of input
                self.i = i
                return EOF, 0, first, i
            if c != "(":
                self.i = i + 1
                return c, 0, first, i
            depth = 0
            while True:             # a comment in parentheses, nested
                c = s[i] if i < n else "\0"
                i += 1
                if c == "\0":
                    self.i = i - 1
                    return EOF, 0, first, i - 1
                if c == "(":
                    depth += 1
                elif c == ")":
                    depth -= 1
                if depth <= 0:
                    break


class _SyntaxError(Exception):
    pass


class _Abort(Exception):
    pass


class _Parse:
    """The grammar's actions on DateInfo's fields, driven by one lookahead token."""

    def __init__(self, text, year, month, day):
        self.lex = _Lexer(text)
        self.tok = self.lex.next()
        self.year, self.month, self.day = year, month, day
        self.have_date = self.have_time = self.have_zone = 0
        self.have_ord_month = self.have_day = self.have_rel = 0
        self.hour = self.minutes = self.seconds = 0
        self.meridian = _MER24
        self.timezone, self.dst = 0, _DST_MAYBE
        self.month_ordinal = self.day_ordinal = self.day_number = 0
        self.rel = {MONTH_UNIT: 0, DAY_UNIT: 0, SEC_UNIT: 0}
        self.error_at = None

    # -- tokens
    def kind(self):
        return self.tok[0]

    def take(self, *kinds):
        if self.tok[0] not in kinds:
            self.error_at = self.tok
            raise _SyntaxError
        tok = self.tok
        self.tok = self.lex.next()
        return tok[1]

    def take_if(self, kind):
        if self.tok[0] == kind:
            return self.take(kind)
        return None

    # -- the grammar: spec : spec item
    def run(self):
        while self.kind() != EOF:
            self.item()

    def item(self):
        k = self.kind()
        if k == UNUMBER:
            self.after_number(self.take(UNUMBER))
        elif k == ISOBASE:
            self.after_isobase(self.take(ISOBASE))
        elif k == MONTH:
            self.month = self.take(MONTH)
            self.day = self.take(UNUMBER)
            if self.take_if(",") is not None:
                self.year = self.take(UNUMBER)
            self.have_date += 1
        elif k == DAY:
            self.day_number = self.take(DAY)
            self.take_if(",")
            self.day_ordinal = 1
            self.have_day += 1
        elif k == ZONE:
            self.timezone = self.take(ZONE)
            if self.timezone > _hour(12):
                self.timezone -= _hour(100)
            self.dst = _DST_ON if self.take_if(DST) is not None else _DST_OFF
            self.have_zone += 1
        elif k == DAYZONE:
            self.timezone = self.take(DAYZONE)
            self.dst = _DST_ON
            self.have_zone += 1
        elif k in ("-", "+"):
            self.take("-", "+")
            sign = -1 if k == "-" else 1
            n = self.take(UNUMBER)
            if self.kind() == DAY:
                self.day_ordinal = sign * n
                self.day_number = self.take(DAY)
                self.have_day += 1
            elif self.kind() in _UNITS:
                self.relspec(sign * n)
            else:
                self.timezone = -sign * (_c_mod(n, 100) + _c_div(n, 100) * 60)
                self.dst = _DST_OFF
                self.have_zone += 1
        elif k == NEXT:
            self.take(NEXT)
            if self.kind() == DAY:
                self.day_ordinal = 2
                self.day_number = self.take(DAY)
                self.have_day += 1
            elif self.kind() == MONTH:
                self.month_ordinal = 1
                self.month = self.take(MONTH)
                self.have_ord_month += 1
            elif self.kind() == UNUMBER:
                n = self.take(UNUMBER)
                if self.kind() == MONTH:
                    self.month_ordinal = n
                    self.month = self.take(MONTH)
                    self.have_ord_month += 1
                else:
                    self.relspec(n)
            else:
                self.relspec(1)
        elif k == EPOCH:
            self.take(EPOCH)
            self.month, self.day, self.year = 1, 1, 1970
            self.have_date += 1
        elif k == STARDATE:
            self.take(STARDATE)
            n = self.take(UNUMBER)
            self.take(".")
            m = self.take(UNUMBER)
            self.year = _c_div(n, 1000) + 2323 - 377
            self.day = self.month = 1
            leap = 1 if _leap(self.year) else 0
            self.rel[DAY_UNIT] += _c_div(_c_mod(n, 1000) * (365 + leap), 1000)
            self.rel[SEC_UNIT] += m * 144 * 60
            self.have_time += 1
            self.have_date += 1
            self.have_rel += 1
        elif k in _UNITS:
            self.relspec(1)
        else:
            self.error_at = self.tok
            raise _SyntaxError

    def relspec(self, count):
        """relunits ?ago?: count times the unit that comes next."""
        kind = self.kind()
        value = self.take(*_UNITS)
        self.rel[kind] += count * value
        if self.take_if(AGO) is not None:
            for key in self.rel:
                self.rel[key] *= -1
        self.have_rel += 1

    def after_number(self, n):
        k = self.kind()
        if k == MERIDIAN:
            self.set_time(n, 0, 0, self.take(MERIDIAN))
        elif k == ":":
            self.take(":")
            m = self.take(UNUMBER)
            s = 0
            if self.take_if(":") is not None:
                s = self.take(UNUMBER)
            mer = self.take(MERIDIAN) if self.kind() == MERIDIAN else _MER24
            self.set_time(n, m, s, mer)
        elif k == DAY:
            self.day_ordinal = n
            self.day_number = self.take(DAY)
            self.have_day += 1
        elif k == "/":
            self.take("/")
            self.month, self.day = n, self.take(UNUMBER)
            if self.take_if("/") is not None:
                self.year = self.take(UNUMBER)
            self.have_date += 1
        elif k == "-":
            self.take("-")
            if self.kind() == MONTH:
                month = self.take(MONTH)
                self.take("-")
                self.day, self.month, self.year = n, month, self.take(UNUMBER)
                self.have_date += 1
                return
            m = self.take(UNUMBER)
            self.take("-")
            d = self.take(UNUMBER)
            if self.kind() == ZONE:         # iso: Y-M-D T h:m:s
                zone = self.take(ZONE)
                h = self.take(UNUMBER)
                self.take(":")
                mi = self.take(UNUMBER)
                self.take(":")
                s = self.take(UNUMBER)
                if zone != _T_ZONE:
                    raise _Abort
                self.year, self.month, self.day = n, m, d
                self.hour, self.minutes, self.seconds = h, mi, s
                self.have_time += 1
                self.have_date += 1
                return
            self.year, self.month, self.day = n, m, d
            self.have_date += 1
        elif k == MONTH:
            self.day, self.month = n, self.take(MONTH)
            if self.kind() == UNUMBER:
                self.year = self.take(UNUMBER)
            self.have_date += 1
        elif k in _UNITS:
            self.relspec(n)
        else:
            # number: a year after a date and a time, else a time of day (HH or HHMM)
            if self.have_time and self.have_date and not self.have_rel:
                self.year = n
            else:
                self.have_time += 1
                if self.lex.digits <= 2:
                    self.hour, self.minutes = n, 0
                else:
                    self.hour, self.minutes = _c_div(n, 100), _c_mod(n, 100)
                self.seconds = 0
                self.meridian = _MER24

    def set_time(self, h, m, s, meridian):
        self.hour, self.minutes, self.seconds, self.meridian = h, m, s, meridian
        self.have_time += 1

    def after_isobase(self, n):
        def set_date(v):
            self.year, self.month, self.day = (_c_div(v, 10000), _c_div(_c_mod(v, 10000), 100),
                                               _c_mod(v, 100))
        k = self.kind()
        if k == ZONE:
            zone = self.take(ZONE)
            if self.kind() == ISOBASE:
                t = self.take(ISOBASE)
                h, mi, s = _c_div(t, 10000), _c_div(_c_mod(t, 10000), 100), _c_mod(t, 100)
            else:
                h = self.take(UNUMBER)
                self.take(":")
                mi = self.take(UNUMBER)
                self.take(":")
                s = self.take(UNUMBER)
            if zone != _T_ZONE:
                raise _Abort
            set_date(n)
            self.hour, self.minutes, self.seconds = h, mi, s
            self.have_time += 1
        elif k == ISOBASE:
            t = self.take(ISOBASE)
            set_date(n)
            self.hour = _c_div(t, 10000)
            self.minutes = _c_div(_c_mod(t, 10000), 100)
            self.seconds = _c_mod(t, 100)
            self.have_time += 1
        else:
            set_date(n)
        self.have_date += 1


def _int(n):
    """n as a C int (32 bits) holds it."""
    n &= 0xFFFFFFFF
    return n - (1 << 32) if n >> 31 else n


def _c_div(a, b):
    q = abs(a) // abs(b)
    return q if (a >= 0) == (b >= 0) else -q


def _c_mod(a, b):
    return a - b * _c_div(a, b)


def _leap(y):
    return y % 4 == 0 and (y % 100 != 0 or y % 400 == 0)


def _to_seconds(h, m, s, meridian):
    if m < 0 or m > 59 or s < 0 or s > 59:
        return -1
    if meridian == _MER24:
        if h < 0 or h > 23:
            return -1
        return (h * 60 + m) * 60 + s
    if h < 1 or h > 12:
        return -1
    return ((h % 12 + (12 if meridian == _MERPM else 0)) * 60 + m) * 60 + s


def oldscan(text, year, month, day):
    """clock.tcl's Oldscan: [date time zone rel weekday ordinal-month], each
    a list (empty where the string had none), or TclError with the parser's
    message."""
    p = _Parse(text, year, month, day)
    try:
        p.run()
    except _SyntaxError:
        tok = p.error_at
        raise TclError(f"syntax error (characters {tok[2]}-{tok[3]})") from None
    except _Abort:
        raise TclError("") from None
    for count, what in ((p.have_date, "date"), (p.have_time, "time of day"),
                        (p.have_zone, "time zone"), (p.have_day, "weekday"),
                        (p.have_ord_month, "ordinal month")):
        if count > 1:
            raise TclError(f"more than one {what} in string")
    # (each field goes back through Tcl_NewIntObj: a C int)
    return ([_int(p.year), _int(p.month), _int(p.day)] if p.have_date else [],
            _int(_to_seconds(p.hour, p.minutes, p.seconds, p.meridian))
            if p.have_time else None,
            [_int(-p.timezone), 1 - p.dst] if p.have_zone else [],
            [_int(p.rel[MONTH_UNIT]), _int(p.rel[DAY_UNIT]), _int(p.rel[SEC_UNIT])]
            if p.have_rel else [],
            [_int(p.day_ordinal), _int(p.day_number)] if p.have_day and not p.have_date else [],
            [_int(p.month_ordinal), _int(p.month)] if p.have_ord_month else [])


# ---------------------------------------------------------------- calendar

_CHANGEOVER = 2361222           # 14 September 1752: FreeScan's own dates
# [clock add]'s, the C locale's GREGORIAN_CHANGE_DATE (15 October 1582); FreeScan's
# relative items go through [clock add] and so use it too
ADD_CHANGEOVER = 2299161
_PRIOR = ([0, 31, 59, 90, 120, 151, 181, 212, 243, 273, 304, 334],
          [0, 31, 60, 91, 121, 152, 182, 213, 244, 274, 305, 335])
_DAYS_IN = ([31, 28, 31, 30, 31, 30, 31, 31, 30, 31, 30, 31],
            [31, 29, 31, 30, 31, 30, 31, 31, 30, 31, 30, 31])


def julian_day(year, month, day, changeover=_CHANGEOVER):
    """GetJulianDayFromEraYearMonthDay: the month reduced into the year, the
    day counted on from the month's first."""
    q, r = divmod(month - 1, 12)
    year = _int(year + q)
    month = r + 1
    ym1 = _int(year - 1)
    # (C ints: the day number wraps at 32 bits as Tcl's does)
    jd = _int(1721425 + day + _PRIOR[_leap(year)][month - 1] + 365 * ym1 + ym1 // 4
              - ym1 // 100 + ym1 // 400)
    if jd < changeover:
        jd = _int(1721423 + day + _PRIOR[year % 4 == 0][month - 1] + 365 * ym1 + ym1 // 4)
    return jd


def ymd(jd, changeover=_CHANGEOVER):
    """The (year, month, day) of a Julian day number, Julian before the changeover."""
    if jd >= changeover:
        a = jd + 32044
        b = (4 * a + 3) // 146097
        c = a - 146097 * b // 4
    else:
        b = 0
        c = jd + 32082
    d = (4 * c + 3) // 1461
    e = c - 1461 * d // 4
    m = (5 * e + 2) // 153
    return (100 * b + d - 4800 + m // 10, m + 3 - 12 * (m // 10),
            e - (153 * m + 2) // 5 + 1)


def _offset(utc, tz):
    """Seconds east of Greenwich in zone tz at time utc (tz: an int offset, a
    tzinfo, or None for the local zone)."""
    if isinstance(tz, int):
        return tz
    if isinstance(tz, WideOffset):
        return tz.offset
    if tz is None or tz is LOCALTIME:
        return _time.localtime(utc).tm_gmtoff
    if isinstance(tz, datetime.timezone):        # fixed: good for any year
        return int(tz.utcoffset(None).total_seconds())
    fixed = beyond_rules(tz, utc)
    if fixed is not tz:
        return int(fixed.utcoffset(None).total_seconds())
    # before datetime's years: before a zone's first entry, that entry holds
    utc = max(utc, _Y1000)
    return int(datetime.datetime.fromtimestamp(utc, tz).utcoffset().total_seconds())


_Y1000 = -30610224000           # 1000-01-01 UTC


def local_seconds(utc, tz):
    return utc + _offset(utc, tz)


def to_utc(local, tz):
    """ConvertLocalToUTC."""
    guess = local - _offset(local, tz)
    return local - _offset(guess, tz)


def add_months(utc, months, tz, changeover=ADD_CHANGEOVER):
    """AddMonths: the same day and time of day, months on (the day clamped)."""
    local = local_seconds(utc, tz)
    jd, second_of_day = divmod(local, 86400)
    jd += 2440588
    year, month, day = ymd(jd, changeover)
    q, r = divmod(month - 1 + months, 12)
    # clock.tcl adds the years to the era's year: before 1 CE (a BCE year, counted
    # backwards) they go the other way
    year = year + q if year >= 1 else year - q
    month = r + 1
    # IsGregorianLeapYear, with the calendar of the date it started from
    leap = year % 4 == 0 and (jd < changeover or year % 400 == 0 or year % 100 != 0)
    day = min(day, _DAYS_IN[leap][month - 1])
    return to_utc((julian_day(year, month, day, changeover) - 2440588) * 86400
                  + second_of_day, tz)


def add_days(utc, days, tz):
    """AddDays: the same local time of day, days on."""
    return to_utc(local_seconds(utc, tz) + 86400 * days, tz)


# ---------------------------------------------------------------- FreeScan

def free_scan(text, base, tz):
    """clock scan STRING without -format: the seconds it stands for, the
    fields missing taken from `base` in zone tz."""
    try:
        return _free_scan(text, base, tz)
    except (OverflowError, ValueError, OSError):
        raise TclError(f'unable to convert date-time string "{text}": integer value '
                       "too large to represent", "CLOCK dateTooLarge") from None


def _free_scan(text, base, tz):
    local = local_seconds(base, tz)
    jd = local // 86400 + 2440588
    year, month, day = ymd(jd)
    second_of_day = local % 86400
    try:
        date, time_, zone, rel, weekday, ord_month = oldscan(text, year, month, day)
    except TclError as e:
        raise TclError(f'unable to convert date-time string "{text}": {e.message}') from None
    if date:
        year, month, day = date
        if year < 100:
            year += 1900 if year >= 39 else 2000
        if time_ is None:
            time_ = 0
    if zone:
        min_east, dst = zone
        tz = 60 * min_east + 3600 * dst
    jd = julian_day(year, month, day)
    if time_ is not None:
        second_of_day = time_
    elif weekday or ord_month or (rel and (rel[0] != 0 or rel[1] != 0)):
        second_of_day = 0
    seconds = to_utc(-210866803200 + 86400 * jd + second_of_day, tz)
    if rel:
        seconds = add_days(add_months(seconds, rel[0], tz), rel[1], tz) + rel[2]
    if weekday:
        ordinal, day_of_week = weekday
        jd2 = local_seconds(seconds, tz) // 86400 + 2440588 + 6
        k = (day_of_week + 6) % 7
        jd2 = jd2 - (jd2 - k) % 7 + 7 * ordinal
        if ordinal > 0:
            jd2 -= 7
        # (clock.tcl takes the time of day assembled before the relative items)
        seconds = to_utc(-210866803200 + 86400 * jd2 + second_of_day, tz)
    if ord_month:
        ordinal, number = ord_month
        if ordinal > 0:
            diff = number - month
            if diff <= 0:
                diff += 12
            ordinal -= 1
        else:
            diff = month - number
            if diff >= 0:
                diff -= 12
            ordinal += 1
        seconds = add_months(add_months(seconds, 12 * ordinal, tz), diff, tz)
    return seconds
