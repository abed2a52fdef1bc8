"""Traces (rqs.tcl.trace, rqs.tcl.cmd_trace): behaviour is checked against
tclsh by tests/tcl_scripts/core/trace_*.tcl; these check what tclsh cannot
show -- an untraced variable or command is left exactly as it was."""

from rqs.tcl import Interp
from rqs.tcl.state import Var


def _cell(interp, name):
    return interp.global_ns.vars[name]


def test_removing_the_last_trace_restores_a_plain_variable():
    interp = Interp()
    interp.eval("set a(1) x; proc tr args {}")
    interp.eval("trace add variable a {read write} tr; trace add variable a(1) unset tr")
    assert type(_cell(interp, "a")) is not Var
    interp.eval("trace remove variable a {read write} tr")
    assert type(_cell(interp, "a")) is not Var        # the element trace remains
    interp.eval("trace remove variable a(1) unset tr")
    cell = _cell(interp, "a")
    assert type(cell) is Var and type(cell.arr) is dict
    assert interp.eval("set a(1)") == "x"


def test_unset_drops_the_traces():
    interp = Interp()
    interp.eval("proc tr args {}; set v 1; trace add variable v write tr; unset v; set v 2")
    assert type(_cell(interp, "v")) is Var
    assert interp.eval("trace info variable v") == ""


def test_execution_trace_removal_restores_the_command_function():
    interp = Interp()
    interp.eval("proc p {} {return 1}; proc tr args {}")
    cmd = interp.lookup_command("p")
    func = cmd.func
    interp.eval("trace add execution p {enter leave} tr")
    assert cmd.func is not func
    interp.eval("trace remove execution p {enter leave} tr")
    assert cmd.func is func
    assert interp.eval("p") == "1"


def test_step_traces_leave_every_command_as_before():
    interp = Interp()
    interp.eval("proc p {} {set x 1; incr x}; proc tr args {}")
    funcs = {name: interp.lookup_command(name).func for name in ("set", "incr", "p")}
    interp.eval("trace add execution p enterstep tr; p")
    assert interp.lookup_command("set").func is funcs["set"]
    assert interp.lookup_command("incr").func is funcs["incr"]


def test_an_inlined_command_is_inlined_again_when_its_trace_goes():
    interp = Interp()
    interp.eval("proc tr args {}; trace add execution incr enter tr")
    assert "incr" in interp.compiler.shadowed
    interp.eval("trace remove execution incr enter tr")
    assert "incr" not in interp.compiler.shadowed
    assert interp.eval("set i 1; incr i") == "2"
