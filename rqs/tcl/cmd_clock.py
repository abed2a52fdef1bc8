"""Time commands: clock, time, after.

- `clock seconds|milliseconds|microseconds|clicks ?-milliseconds|-microseconds?`
- `clock format clockval ?-format fmt? ?-gmt bool? ?-timezone zone? ?-locale l?`
  with Tcl's % codes in the C locale (a A b B c C d D e g G h H I j J k l m M n
  N p P Q r R s S t T u U V w W x X y Y z Z %, the E and O modifiers, %+);
  zones by clock.tcl's rules (rqs.tcl.clock_zone).
- `clock add clockval ?count unit ...? ?-gmt bool? ?-timezone zone?`
- `clock scan`: free-form strings by Tcl's own date grammar (rqs.tcl.clock_freescan),
  `-format` with the numeric codes (see docs/tcl-library.md).
- `time script ?count?` gives "N microseconds per iteration" as tclsh.
- `after ms` sleeps; `after ms script` and `after idle script` queue events
  (returned as after#N, visible to `after info`, removed by `after cancel`);
  they run when `run_after_events(interp)` is called (by `update`/`vwait`).
"""

import calendar
import datetime
import re
import time as _time

from rqs.tcl.errors import TclError, TclBreak, TclContinue
from rqs.tcl.values import (_bool_word, format_double, join_list, make_list, parse_int, to_bool,
                             to_c_int, to_int, to_str)
from rqs.tcl.cmd_interp import background_error
from rqs.tcl.clock_freescan import add_days, add_months, free_scan, to_utc
from rqs.tcl.clock_zone import LOCALTIME, WideOffset, beyond_rules, zone
from rqs.tcl.cmdargs import get_index, make_ensemble, wrong_args


# ---------------------------------------------------------------- zones

_DAYS = ["Monday", "Tuesday", "Wednesday", "Thursday", "Friday", "Saturday", "Sunday"]
_MONTHS = ["January", "February", "March", "April", "May", "June", "July", "August",
           "September", "October", "November", "December"]


def _datetime(seconds, tz):
    if tz is None or tz is LOCALTIME:
        return datetime.datetime.fromtimestamp(seconds).astimezone()
    if isinstance(tz, WideOffset):
        # the wall time, in a zone that only names it
        return datetime.datetime.fromtimestamp(
            seconds + tz.offset, datetime.timezone(datetime.timedelta(0), tz.name))
    return datetime.datetime.fromtimestamp(seconds, beyond_rules(tz, seconds))


def _zone_name(dt, tz=None):
    if tz is LOCALTIME:
        return _offset(dt)
    name = dt.tzname()
    return name if name else _offset(dt, tz)


def _offset(dt, tz=None):
    off = tz.offset if isinstance(tz, WideOffset) else int(dt.utcoffset().total_seconds())
    sign = "-" if off < 0 else "+"
    off = abs(off)
    text = "%s%02d%02d" % (sign, off // 3600, off % 3600 // 60)
    if off % 60:
        text += "%02d" % (off % 60)
    return text


# ---------------------------------------------------------------- format

def _julian_day(dt):
    return dt.toordinal() + 1721425


def clock_format(seconds, fmt, tz):
    """Format `seconds` with Tcl's clock format codes."""
    dt = _datetime(seconds, tz)
    out = []
    i = 0
    n = len(fmt)
    iso = dt.isocalendar()
    while i < n:
        c = fmt[i]
        if c != "%" or i + 1 >= n:
            out.append(c)
            i += 1
            continue
        code = fmt[i + 1]
        i += 2
        if code in "EO" and i < n:
            code = fmt[i]
            i += 1
            if code not in "cCxXyYdeHIkmMSuwlsOy":
                out.append("%" + fmt[i - 2:i])
                continue
        hour12 = dt.hour % 12 or 12
        values = {
            "a": _DAYS[dt.weekday()][:3], "A": _DAYS[dt.weekday()],
            "b": _MONTHS[dt.month - 1][:3], "B": _MONTHS[dt.month - 1],
            "h": _MONTHS[dt.month - 1][:3],
            "c": None, "C": "%02d" % (dt.year // 100), "d": "%02d" % dt.day,
            "D": "%02d/%02d/%04d" % (dt.month, dt.day, dt.year), "e": "%2d" % dt.day,
            "g": "%02d" % (iso[0] % 100), "G": "%04d" % iso[0], "H": "%02d" % dt.hour,
            "I": "%02d" % hour12, "j": "%03d" % dt.timetuple().tm_yday,
            "J": str(_julian_day(dt)), "k": "%2d" % dt.hour, "l": "%2d" % hour12,
            "m": "%02d" % dt.month, "M": "%02d" % dt.minute, "n": "\n",
            "N": "%2d" % dt.month, "p": "AM" if dt.hour < 12 else "PM",
            "P": "am" if dt.hour < 12 else "pm",
            "Q": _stardate(dt), "r": None, "R": "%02d:%02d" % (dt.hour, dt.minute),
            "s": str(int(seconds)), "S": "%02d" % dt.second, "t": "\t",
            "T": "%02d:%02d:%02d" % (dt.hour, dt.minute, dt.second),
            "u": str(dt.isoweekday()), "U": dt.strftime("%U"), "V": "%02d" % iso[1],
            "w": str(dt.isoweekday() % 7), "W": dt.strftime("%W"),
            "x": "%02d/%02d/%04d" % (dt.month, dt.day, dt.year),
            "X": "%02d:%02d:%02d" % (dt.hour, dt.minute, dt.second),
            "y": "%02d" % (dt.year % 100), "Y": "%04d" % dt.year, "z": _offset(dt, tz),
            "Z": _zone_name(dt, tz), "%": "%", "+": None,
        }
        if code not in values:
            out.append("%" + code)
            continue
        value = values[code]
        if code == "c":
            value = "%s %s %2d %02d:%02d:%02d %04d" % (
                _DAYS[dt.weekday()][:3], _MONTHS[dt.month - 1][:3], dt.day, dt.hour,
                dt.minute, dt.second, dt.year)
        elif code == "r":
            value = "%02d:%02d:%02d %s" % (hour12, dt.minute, dt.second,
                                           "am" if dt.hour < 12 else "pm")
        elif code == "+":
            value = clock_format(seconds, "%a %b %e %H:%M:%S %Z %Y", tz)
        out.append(value)
    return "".join(out)


def _stardate(dt):
    # Tcl: Stardate YYDDD.F counted from 1946 (the year 2000 gives 54000).
    year_len = 366 if calendar.isleap(dt.year) else 365
    frac = (dt.timetuple().tm_yday - 1) / year_len
    day_part = int(frac * 1000)
    tenth = int((dt.hour * 3600 + dt.minute * 60 + dt.second) / 8640)
    return "Stardate %02d%03d.%d" % (dt.year - 1946, day_part, tenth)


_FORMAT_USAGE = ("clock format clockval ?-format string? ?-gmt boolean? "
                 "?-locale LOCALE? ?-timezone ZONE?")


def _clock_options(argv, start, allowed, usage):
    opts = {}
    if (len(argv) - start) % 2:
        raise wrong_args(usage, "CLOCK wrongNumArgs")
    for k in range(start, len(argv), 2):
        word = get_index(to_str(argv[k]), allowed, exact=True,
                         code=f"CLOCK badOption {to_str(argv[k])}")
        opts[word] = argv[k + 1]
    return opts


def _zone_from(opts, empty_is_local=True, strict=False):
    """The zone of the options; `strict`: -gmt checked as clock.tcl's scan and add
    check it, `string is boolean -strict` (format, in C, takes any number)."""
    gmt = _strict_bool(opts["-gmt"]) if strict and "-gmt" in opts else \
        to_bool(opts["-gmt"]) if "-gmt" in opts else False
    tz = to_str(opts["-timezone"]) if "-timezone" in opts else None
    return zone(gmt, tz, empty_is_local)


def _strict_bool(v):
    s = to_str(v)
    b = _bool_word(s) if s not in ("0", "1") else s == "1"
    if b is None or s != s.strip():
        raise TclError(f'expected boolean value but got "{s}"')
    return b


def _clock_format(interp, argv):
    if len(argv) < 3:
        raise wrong_args(_FORMAT_USAGE, "CLOCK wrongNumArgs")
    seconds = to_int(argv[2])
    opts = _clock_options(argv, 3, ["-format", "-gmt", "-locale", "-timezone"],
                          _FORMAT_USAGE)
    fmt = to_str(opts.get("-format", "%a %b %d %H:%M:%S %Z %Y"))
    try:
        return clock_format(seconds, fmt, _zone_from(opts))
    except (OverflowError, ValueError, OSError):
        raise TclError('integer value too large to represent') from None


# ---------------------------------------------------------------- scan

_MONTH_ABBR = {m[:3].lower(): k + 1 for k, m in enumerate(_MONTHS)}

def _to_seconds(year, month, day, hour, minute, second, tz, text):
    # Tcl normalizes an out-of-range month (13 -> January of the next year)
    year += (month - 1) // 12
    month = (month - 1) % 12 + 1
    try:
        if tz is None or tz is LOCALTIME:
            dt = datetime.datetime(year, month, day, hour, minute, second)
            return int(_time.mktime(dt.timetuple()))
        # clock.tcl's ConvertLocalToUTC, as free-form scans do
        local = datetime.datetime(year, month, day, hour, minute, second,
                                  tzinfo=datetime.timezone.utc)
        return to_utc(int(local.timestamp()), tz)
    except (ValueError, OverflowError):
        raise TclError(f'unable to convert date-time string "{text}": invalid date',
                       "CLOCK invalidDate") from None


_SCAN_CODES = {"Y": r"(\d{4})", "y": r"(\d\d)", "m": r"(\d\d?)", "d": r"(\d\d?)",
               "e": r"\s*(\d\d?)", "H": r"(\d\d?)", "k": r"\s*(\d\d?)", "I": r"(\d\d?)",
               "l": r"\s*(\d\d?)", "M": r"(\d\d?)", "S": r"(\d\d?)",
               "j": r"(\d{1,3})", "s": r"(-?\d+)", "b": r"([A-Za-z]+)",
               "B": r"([A-Za-z]+)", "h": r"([A-Za-z]+)", "a": r"[A-Za-z]+",
               "A": r"[A-Za-z]+", "p": r"([AaPp][Mm])", "P": r"([AaPp][Mm])",
               "Z": r"[A-Za-z]+", "z": r"[+-]\d{4}", "%": "%"}


def _scan_format(text, fmt, base, tz):
    pattern = []
    fields = []
    i = 0
    while i < len(fmt):
        c = fmt[i]
        if c == "%" and i + 1 < len(fmt):
            code = fmt[i + 1]
            i += 2
            if code == "T":
                fmt = fmt[:i] + "%H:%M:%S" + fmt[i:]
                continue
            if code == "D":
                fmt = fmt[:i] + "%m/%d/%Y" + fmt[i:]
                continue
            if code not in _SCAN_CODES:
                raise TclError(f'unable to scan "%{code}" in clock scan format')
            pattern.append(_SCAN_CODES[code])
            if "(" in _SCAN_CODES[code]:
                fields.append(code)
            continue
        pattern.append(r"\s+" if c.isspace() else re.escape(c))
        i += 1
    m = re.fullmatch("".join(pattern), text.strip(), re.I)
    if not m:
        raise TclError("input string does not match supplied format",
                       "CLOCK badInputString")
    got = dict(zip(fields, m.groups()))
    if "s" in got:
        return int(got["s"])
    base_dt = _datetime(base, tz)
    year = int(got["Y"]) if "Y" in got else (
        (int(got["y"]) + (2000 if int(got["y"]) < 38 else 1900)) if "y" in got else base_dt.year)
    month = base_dt.month if "j" not in got else 1
    day = base_dt.day if "j" not in got else 1
    for key in ("b", "B", "h"):
        if key in got:
            month = _MONTH_ABBR.get(got[key][:3].lower(), 0)
    if "m" in got:
        month = int(got["m"])
    for key in ("d", "e"):
        if key in got:
            day = int(got[key])
    hour = 0
    for key in ("H", "k", "I", "l"):
        if key in got:
            hour = int(got[key])
    for key in ("p", "P"):
        if key in got:
            hour = hour % 12 + (12 if got[key].lower() == "pm" else 0)
    minute = int(got.get("M", 0))
    second = int(got.get("S", 0))
    seconds = _to_seconds(year, month or 1, day, hour, minute, second, tz, text)
    if "j" in got:
        seconds += (int(got["j"]) - 1) * 86400
    return seconds


def _clock_scan(interp, argv):
    usage = ("clock scan string ?-base seconds? ?-format string? ?-gmt boolean? "
             "?-locale LOCALE? ?-timezone ZONE?")
    if len(argv) < 3:
        raise wrong_args(usage, "CLOCK wrongNumArgs")
    if (len(argv) - 3) % 2:
        raise wrong_args(usage, "CLOCK wrongNumArgs")
    opts = {}
    for k in range(3, len(argv), 2):
        # clock.tcl's switch: any prefix of two letters or more, its own message
        word = to_str(argv[k])
        hits = [o for o in ("-base", "-format", "-gmt", "-locale", "-timezone")
                if len(word) >= 2 and o.startswith(word)]
        if not hits:
            raise TclError(f'bad option "{word}", must be -base, -format, -gmt, -locale or '
                           "-timezone", join_list(["CLOCK", "badOption", word]))
        opts[hits[0]] = argv[k + 1]
    tz = _zone_from(opts, strict=True)
    base = _base(opts["-base"]) if "-base" in opts else int(_time.time())
    text = to_str(argv[2])
    if "-format" in opts:
        return _scan_format(text, to_str(opts["-format"]), base, tz)
    return free_scan(text, base, tz)


# ---------------------------------------------------------------- add

_UNITS = {"second": "seconds", "seconds": "seconds", "minute": "minutes",
          "minutes": "minutes", "hour": "hours", "hours": "hours", "day": "days",
          "days": "days", "week": "weeks", "weeks": "weeks", "month": "months",
          "months": "months", "year": "years", "years": "years"}


def _base(word):
    """clock scan's -base: clock.tcl's `string is wide -strict` test and its
    own error (errorCode NONE)."""
    n = parse_int(word)
    if n is None or not -2**63 <= n < 2**63:
        raise TclError(f'expected integer but got "{to_str(word)}"', "NONE")
    return n


def _is_count(word):
    """`string is integer -strict`, as clock.tcl tests a count."""
    n = parse_int(word)
    return n is not None and -0xFFFFFFFF <= n <= 0xFFFFFFFF


def _add_option(word):
    """An option of clock add, abbreviated as clock.tcl allows."""
    for opt in ("-gmt", "-locale", "-timezone"):
        if len(word) >= 2 and opt.startswith(word):
            return opt
    raise TclError(f'bad option "{word}", must be -gmt, -locale or -timezone',
                   f"CLOCK badOption {word}")


def _clock_add(interp, argv):
    usage = ("clock add clockval ?number units?... ?-gmt boolean? ?-locale LOCALE? "
             "?-timezone ZONE?")
    if len(argv) < 3:
        raise wrong_args(usage, "CLOCK wrongNumArgs")
    seconds = to_int(argv[2])
    rest = list(argv[3:])
    pairs = []
    opts = {}
    while rest:
        word = to_str(rest[0])
        if not _is_count(word):
            # as clock.tcl: a word that is no 32-bit integer is an option
            if len(rest) < 2:
                raise wrong_args(usage, "CLOCK wrongNumArgs")
            word = _add_option(word)
            opts[word] = rest[1]
            rest = rest[2:]
            continue
        if len(rest) < 2:
            raise wrong_args(usage, "CLOCK wrongNumArgs")
        count = to_int(rest[0])
        unit = to_str(rest[1])
        if unit not in _UNITS:
            raise TclError(f'unknown unit "{unit}", must be  years, months, weeks, days, '
                           "hours, minutes or seconds",
                           f"CLOCK badUnit {unit}")
        pairs.append((count, _UNITS[unit]))
        rest = rest[2:]
    tz = _zone_from(opts, empty_is_local=False, strict=True)
    # clock.tcl's AddMonths and AddDays, on its calendar (C ints, Julian before
    # the change date)
    for count, unit in pairs:
        if unit in ("seconds", "minutes", "hours"):
            seconds += count * {"seconds": 1, "minutes": 60, "hours": 3600}[unit]
        elif unit in ("days", "weeks"):
            seconds = add_days(seconds, count * (7 if unit == "weeks" else 1), tz)
        else:
            seconds = add_months(seconds, count * (12 if unit == "years" else 1), tz)
    return seconds


# ---------------------------------------------------------------- clock

def _clock_clicks(interp, argv):
    if len(argv) > 3:
        raise wrong_args("clock clicks ?-switch?")
    unit = to_str(argv[2]) if len(argv) == 3 else ""
    if unit == "-milliseconds":
        return _time.time_ns() // 1_000_000
    if unit in ("", "-microseconds"):
        return _time.time_ns() // 1000
    raise TclError(f'bad option "{unit}": must be -milliseconds or -microseconds')


def _simple(name, scale):
    def sub(interp, argv):
        if len(argv) != 2:
            raise wrong_args(f"clock {name}")
        return _time.time_ns() // scale
    return sub


_CLOCK = {
    "add": _clock_add, "clicks": _clock_clicks, "format": _clock_format,
    "microseconds": _simple("microseconds", 1000),
    "milliseconds": _simple("milliseconds", 1_000_000), "scan": _clock_scan,
    "seconds": _simple("seconds", 1_000_000_000),
}
cmd_clock = make_ensemble("clock", _CLOCK)


# ---------------------------------------------------------------- time

def cmd_time(interp, argv):
    """time script ?count?: 'N microseconds per iteration'."""
    if len(argv) not in (2, 3):
        raise wrong_args("time command ?count?")
    count = to_c_int(argv[2]) if len(argv) == 3 else 1
    if count <= 0:
        return "0 microseconds per iteration"
    script = argv[1]
    start = _time.perf_counter_ns()
    for _ in range(count):
        try:
            interp.eval_body(script)
        except (TclBreak, TclContinue):
            break
    total = (_time.perf_counter_ns() - start) // 1000
    if count == 1:
        return f"{total} microseconds per iteration"
    return f"{format_double(total / count)} microseconds per iteration"


# ---------------------------------------------------------------- after

class _AfterQueue:
    def __init__(self):
        self.events = {}        # id -> (kind, due time or None, script)
        self.next_id = 0

    def add(self, kind, due, script):
        name = f"after#{self.next_id}"
        self.next_id += 1
        self.events[name] = (kind, due, script)
        return name


def _after_queue(interp):
    q = interp.assoc.get("rqs.tcl.after")
    if q is None:
        q = interp.assoc["rqs.tcl.after"] = _AfterQueue()
    return q


def run_after_events(interp, wait=False):
    """Run the queued `after` scripts that are due (all idle ones first);
    with wait=True sleep until the earliest timer is due.  Returns how many ran."""
    q = _after_queue(interp)
    ran = 0
    files = _file_events(interp)        # file events (rqs.tcl.chan_events), when any
    delay = 0
    if wait and (q.events or files):
        timers = [e[1] for e in q.events.values() if e[0] == "timer"]
        if not any(e[0] == "idle" for e in q.events.values()):
            delay = max(min(timers) - _time.monotonic(), 0) if timers else None
    if files:
        ran += files.poll(interp, delay)
    elif delay:
        _time.sleep(delay)
    now = _time.monotonic()
    for name, (kind, due, script) in sorted(q.events.items(),
                                           key=lambda kv: int(kv[0][6:])):
        if kind == "idle" or due <= now:
            q.events.pop(name, None)
            try:
                interp.eval(script)
            except TclError as e:
                # a background error goes to the bgerror handler, not to update's caller
                e.errorinfo += '\n    ("after" script)'
                background_error(interp, e)
            ran += 1
    return ran


def _file_events(interp):
    """The interpreter's file events if it waits on any (None: none)."""
    fe = interp.assoc.get("rqs.tcl.file_events")
    return fe if fe is not None and fe.active(interp) else None


def queue_idle(interp, script):
    """Queue `script` as an idle event (for fcopy -command and the like)."""
    return _after_queue(interp).add("idle", None, script)


def cmd_update(interp, argv):
    """update ?idletasks?: run the queued events that are due."""
    if len(argv) > 2:
        raise wrong_args("update ?idletasks?")
    if len(argv) == 2:
        word = to_str(argv[1])
        if not word or not "idletasks".startswith(word):
            raise TclError(f'bad option "{word}": must be idletasks',
                           join_list(["TCL", "LOOKUP", "INDEX", "option", word]))
    run_after_events(interp)
    return None


def cmd_vwait(interp, argv):
    """vwait name: run events until the variable is written."""
    if len(argv) != 2:
        raise wrong_args("vwait name")
    name = to_str(argv[1])
    q = _after_queue(interp)

    def state():
        if not interp.var_exists(name):
            return None
        try:
            return id(interp.get_value(name)), interp.get_var(name)
        except TclError:
            return ("array",)
    before = state()
    while True:
        if not q.events and _file_events(interp) is None:
            raise TclError(f'can\'t wait for variable "{name}": would wait forever',
                           "TCL EVENT NO_SOURCES")
        run_after_events(interp, wait=True)
        if state() != before:
            return None


def _sleep_ms(ms):
    """Sleep ms milliseconds, in steps a platform's sleep() can take."""
    end = _time.monotonic() + max(ms, 0) / 1000.0
    while True:
        left = end - _time.monotonic()
        if left <= 0:
            return
        _time.sleep(min(left, 86400.0))


def cmd_after(interp, argv):
    """after ms ?script ...? | after cancel id|script | after idle script | after info ?id?"""
    if len(argv) < 2:
        raise wrong_args("after option ?arg ...?")
    word = to_str(argv[1])
    q = _after_queue(interp)
    ms = parse_int(word)
    if ms is not None and not -0xFFFFFFFFFFFFFFFF <= ms <= 0xFFFFFFFFFFFFFFFF:
        ms = None               # not a Tcl wide integer: a bad option
    if ms is not None:
        # a wide integer as Tcl 8.6 reads it (64 bits of magnitude, wrapped)
        ms = ((ms + (1 << 63)) & ((1 << 64) - 1)) - (1 << 63)
        if len(argv) == 2:
            _sleep_ms(ms)
            return None
        script = " ".join(to_str(a) for a in argv[2:]) if len(argv) > 3 else to_str(argv[2])
        return q.add("timer", _time.monotonic() + max(ms, 0) / 1000.0, script)
    options = ["cancel", "idle", "info"]
    hits = [o for o in options if o.startswith(word)] if word else []
    if word not in options and len(hits) != 1:
        raise TclError(f'bad argument "{word}": must be cancel, idle, info, or an integer',
                       join_list(["TCL", "LOOKUP", "INDEX", "argument", word]))
    word = word if word in options else hits[0]
    if word == "cancel":
        if len(argv) < 3:
            raise wrong_args("after cancel id|command")
        target = " ".join(to_str(a) for a in argv[2:])
        # as Tcl: a script first, the newest event with it, then an id
        for name in reversed(list(q.events)):
            if q.events[name][2] == target:
                del q.events[name]
                return None
        q.events.pop(target, None)
        return None
    if word == "idle":
        if len(argv) < 3:
            raise wrong_args("after idle script ?script ...?")
        return q.add("idle", None, " ".join(to_str(a) for a in argv[2:]))
    if len(argv) == 2:
        return make_list(list(reversed(list(q.events))))
    if len(argv) != 3:
        raise wrong_args("after info ?id?")
    name = to_str(argv[2])
    if name not in q.events:
        raise TclError(f'event "{name}" doesn\'t exist',
                       join_list(["TCL", "LOOKUP", "EVENT", name]))
    kind, _, script = q.events[name]
    return make_list([script, kind])


COMMANDS = {"clock": cmd_clock, "time": cmd_time, "after": cmd_after,
            "update": cmd_update, "vwait": cmd_vwait}
