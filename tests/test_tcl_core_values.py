"""Unit tests of rqs.tcl.values and the in-place update protocol.

Expected strings come from tclsh (run in the test) where a formatting rule
is checked, and from the Tcl manual's definitions otherwise.
"""

import math
import shutil
import subprocess

import pytest

from rqs.tcl import Interp, TclError
from rqs.tcl.values import (TclList, format_double, split_list, to_bool,
                            to_double, to_index, to_int)

TCLSH = shutil.which("tclsh")

DOUBLES = [1.0, 0.1, 1e20, 1e16, 1e17, 1e-4, 1e-5, 123456789.123, 2.5e-300, -0.0,
           0.30000000000000004, 1e15, 12345678901234567890.0, 5e-324, 1.7976931348623157e308,
           -123.456, 100.0, 3.0e300]


@pytest.mark.skipif(TCLSH is None, reason="tclsh not installed")
def test_format_double_matches_tclsh():
    script = "".join(f"puts [expr {{{x!r} * 1.0}}]\n" for x in DOUBLES)
    out = subprocess.run([TCLSH], input=script.encode(), capture_output=True).stdout
    assert out.decode().split("\n")[:len(DOUBLES)] == [format_double(x) for x in DOUBLES]


def test_format_double_special_values():
    assert format_double(math.inf) == "Inf"
    assert format_double(-math.inf) == "-Inf"
    assert format_double(math.nan) == "NaN"


def test_integer_syntax():
    assert to_int("0x1F") == 31
    assert to_int("0o17") == 15
    assert to_int("0b101") == 5
    assert to_int("017") == 15              # Tcl 8.6: leading zero is octal
    assert to_int("  -42 ") == -42
    assert to_int(str(2 ** 100)) == 2 ** 100
    for bad in ("09", "1_0", "", "1.5", "abc", "0x"):
        with pytest.raises(TclError) as ei:
            to_int(bad)
        assert ei.value.message == f'expected integer but got "{bad}"'


def test_double_and_bool_syntax():
    assert to_double(" 1e3 ") == 1000.0
    assert to_double("0x10") == 16.0
    assert to_double("-Inf") == -math.inf
    with pytest.raises(TclError) as ei:
        to_double("1e")
    assert ei.value.message == 'expected floating-point number but got "1e"'
    for word, val in (("yes", True), ("NO", False), ("t", True), ("of", False), ("2", True),
                      ("0.0", False)):
        assert to_bool(word) is val
    for bad in ("o", "x", ""):
        with pytest.raises(TclError):
            to_bool(bad)


def test_index_forms():
    assert to_index("end", 5) == 4
    assert to_index("end-1", 5) == 3
    assert to_index("end+2", 5) == 6
    assert to_index("1+2", 5) == 3
    assert to_index("5-7", 5) == -2
    with pytest.raises(TclError) as ei:
        to_index("end-x", 5)
    assert ei.value.message == 'bad index "end-x": must be integer?[+-]integer? or end?[+-]integer?'


def test_list_errors():
    for text, msg in (("a {b", "unmatched open brace in list"),
                      ('a "b', "unmatched open quote in list"),
                      ("{a}b", 'list element in braces followed by "b" instead of space'),
                      ('"a"b', 'list element in quotes followed by "b" instead of space')):
        with pytest.raises(TclError) as ei:
            split_list(text)
        assert ei.value.message == msg


def test_lappend_updates_in_place_when_unshared():
    interp = Interp()
    interp.eval("set l {}; lappend l 0")
    assert isinstance(interp.get_value("l"), TclList)
    # hold the Python item list only: holding the TclList would share it
    items = interp.get_value("l").items
    interp.eval("for {set i 1} {$i < 100} {incr i} { lappend l $i }")
    assert interp.get_value("l").items is items     # no copy while unshared
    assert [str(x) for x in items] == [str(i) for i in range(100)]
    interp.eval("set m $l; lappend l x")
    assert interp.get_value("m").items is items     # the shared value is untouched
    assert interp.get_value("l").items is not items
    assert interp.eval("llength $m") == "100"
    assert interp.eval("llength $l") == "101"


def test_update_dict_copies_shared_values():
    interp = Interp()
    interp.eval("set d {a 1}")
    td = interp.update_dict("d")
    td.d["b"] = 2
    td.invalidate()
    assert interp.eval("set d") == "a 1 b 2"
    interp.eval("set e $d")
    td2 = interp.update_dict("d")
    assert td2 is not td
    td2.d["c"] = 3
    td2.invalidate()
    assert interp.eval("set e") == "a 1 b 2"
    assert interp.eval("set d") == "a 1 b 2 c 3"


def test_register_str_commands_and_results():
    interp = Interp()
    seen = []

    def cmd(interp, argv):
        seen.append(argv)
        return [1, 2.5, "a b"]

    interp.register("mycmd", cmd)
    assert interp.eval("mycmd [list x y] 3") == "1 2.5 {a b}"
    assert seen == [["mycmd", "x y", "3"]]
    assert interp.has_command("mycmd")
    interp.unregister("mycmd")
    assert not interp.has_command("mycmd")
    with pytest.raises(TclError) as ei:
        interp.eval("mycmd")
    assert ei.value.message == 'invalid command name "mycmd"'


def test_variable_api_and_errorinfo():
    interp = Interp()
    interp.set_var("a(k)", "v")
    assert interp.get_var("a(k)") == "v"
    assert interp.var_exists("a")
    interp.unset_var("a")
    assert not interp.var_exists("a")
    interp.eval("namespace eval ns {variable x 5}")
    assert interp.get_var("::ns::x") == "5"
    with pytest.raises(TclError) as ei:
        interp.eval("proc f {} {error boom}\nf")
    assert ei.value.errorinfo == ('boom\n    while executing\n"error boom"\n'
                                  '    (procedure "f" line 1)\n    invoked from within\n"f"')
    assert interp.get_var("errorInfo") == ei.value.errorinfo


def test_python_results_become_tcl_values():
    """internals.md: None is empty, numbers as Tcl formats them, lists as lists."""
    interp = Interp()
    interp.register("f", lambda interp, argv: [1e-5, 3, (1, 2.0), True, None, "a b"])
    assert interp.eval("f") == "1e-5 3 {1 2.0} 1 {} {a b}"
    interp.register("g", lambda interp, argv: None)
    assert interp.eval("g") == ""
    interp.register("h", lambda interp, argv: 1e20)
    assert interp.eval("h") == "1e+20"
