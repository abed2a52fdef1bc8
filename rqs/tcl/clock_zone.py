"""The -timezone option of clock format/scan/add, resolved by the rules of
clock.tcl's SetupTimeZone, in its order:

1. `:localtime`: the C library's local time, its zone named by its offset;
2. `^[-+]hh(:?mm(:?ss)?)?` at the start (the rest ignored): a fixed offset,
   named by the whole specification;
3. `:NAME`: a zone file (a name of letters, `-`, `_` and `/` only);
4. a POSIX TZ specification (`EST5`, `<+03>-3`; with a DST part, the system
   zone file of that name, as DST rules are not computed);
5. NAME: a zone file, else "time zone NAME not found" (no quotes; the
   errorCode is what clock.tcl's LoadZoneinfoFile leaves behind).

A zone is a tzinfo, None (the default local zone), LOCALTIME, or a
WideOffset (datetime refuses an offset of 24 hours or more; Tcl takes up to 99).
"""

import datetime
import re

from rqs.tcl.errors import TclError
from rqs.tcl.values import join_list


class _LocalTime:
    """`-timezone :localtime`: local time, with %Z the numeric offset."""


LOCALTIME = _LocalTime()


class WideOffset:
    """A fixed offset of 24 hours or more."""

    def __init__(self, offset, name):
        self.offset = offset
        self.name = name


_FIXED = re.compile(r"([-+])(\d\d)(?::?(\d\d)(?::?(\d\d))?)?", re.ASCII)
# clock.tcl's check that a zone file's name cannot leave the data directory
_FILE_NAME = re.compile(r"[-\w]+(?:/[-\w]+)*")
# ParsePosixTimeZone: a standard name and offset, then a DST part
_NAME = r"([A-Za-z]+|<[-+0-9A-Za-z]+>)"
_HMS = r"(\d{1,2})(?::(\d{1,2})(?::(\d{1,2}))?)?"
_RULE = r"(?:J?\d+|M\d+\.\d+\.\d+)(?:/\d{1,2}(?::\d{1,2}(?::\d{1,2})?)?)?"
_POSIX = re.compile(_NAME + r"([-+]?)" + _HMS
                    + rf"(?:{_NAME}(?:[-+]?\d{{1,2}}(?::\d{{1,2}}(?::\d{{1,2}})?)?)?"
                    + rf"(?:,{_RULE},{_RULE})?)?", re.ASCII | re.I)


def _valid_file_name(name):
    return _FILE_NAME.fullmatch(name) is not None and not any(c.isdigit() for c in name)


def _fixed(offset, name):
    if abs(offset) >= 86400:
        return WideOffset(offset, name)
    return datetime.timezone(datetime.timedelta(seconds=offset), name)


def _zone_file(name):
    """The zone file NAME, or None."""
    if not _valid_file_name(name):
        return None
    try:
        import zoneinfo
        return zoneinfo.ZoneInfo(name)
    except Exception:
        return None


def zone(gmt, timezone, empty_is_local=True):
    """The zone that -gmt and -timezone name (an empty name is the local zone
    for clock format and scan; clock add looks for a file of that name)."""
    if gmt:
        return datetime.timezone(datetime.timedelta(0), "GMT")
    if timezone is None or timezone == "" and empty_is_local:
        return None
    if timezone == ":localtime":
        return LOCALTIME
    m = _FIXED.match(timezone)
    if m:
        hh, mm, ss = (int(g or 0) for g in m.group(2, 3, 4))
        offset = (hh * 60 + mm) * 60 + ss
        return _fixed(-offset if m.group(1) == "-" else offset, timezone)
    if timezone.startswith(":"):
        found = _zone_file(timezone[1:])
        if found is None:
            raise TclError(f'time zone "{timezone}" not found',
                           join_list(["CLOCK", "badTimeZone", timezone]))
        return found
    m = _POSIX.fullmatch(timezone)
    if m:
        hh, mm, ss = (int(g or 0) for g in m.group(3, 4, 5))
        offset = (hh * 60 + mm) * 60 + ss
        if m.group(6) is None:
            return _fixed(offset if m.group(2) == "-" else -offset, m.group(1).strip("<>"))
        # DST rules are not computed here: the system's zone file of that name
        # (EST5EDT, CST6CDT, ...) where there is one, else standard time all year
        try:
            import zoneinfo
            return zoneinfo.ZoneInfo(timezone)
        except Exception:
            return _fixed(offset if m.group(2) == "-" else -offset, m.group(1).strip("<>"))
    found = _zone_file(timezone)
    if found is None:
        # LoadZoneinfoFile's errorCode: its literal `$:fileName` for a name it
        # refuses, else the unset variable it then reads
        code = ("CLOCK badTimeZone {$:fileName}" if not _valid_file_name(timezone)
                else "TCL READ VARNAME")
        raise TclError(f"time zone {timezone} not found", code)
    return found


_Y2100 = 4102444800             # 2100-01-01 UTC


def beyond_rules(tz, utc):
    """clock.tcl turns a zone file's closing rule into transitions up to 2099
    only: from 2100 on the offset (and name) of the end of 2099 holds. tz,
    else a fixed zone with that offset."""
    if utc < _Y2100 or tz is None or isinstance(tz, (datetime.timezone, _LocalTime, WideOffset)):
        return tz
    last = datetime.datetime.fromtimestamp(_Y2100 - 1, tz)
    return datetime.timezone(last.utcoffset(), last.tzname())

