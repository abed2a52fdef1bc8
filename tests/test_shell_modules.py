"""load_module / unload_module: the plugin life cycle and every bad input (design note 3)."""

import os
import textwrap

import pytest

from rqs.shell import make_interp
from rqs.tcl.errors import TclError

HERE = os.path.dirname(os.path.abspath(__file__))
PLUGINS = os.path.join(os.path.dirname(HERE), "scripts", "plugins")
HELLO = os.path.join(PLUGINS, "hello.py")


@pytest.fixture
def interp():
    return make_interp("rqs", [])


def commands(interp, pattern):
    return interp.eval(f"info commands {pattern}").split()


def test_example_plugin_life_cycle(interp):
    assert interp.eval(f"load_module {HELLO}") == "module0"
    assert interp.eval("hello world") == "Hello, world!"
    assert interp.eval("hello -count 2 you") == "Hello, you! Hello, you!"
    assert interp.eval("unload_module module0") == ""
    assert commands(interp, "hello") == []
    with pytest.raises(TclError, match='invalid command name "hello"'):
        interp.eval("hello world")
    # A new load gets a new handle: handles are never reused.
    assert interp.eval(f"load_module {HELLO}") == "module1"


def test_loading_twice_returns_the_same_handle(interp):
    first = interp.eval(f"load_module {HELLO}")
    assert interp.eval(f"load_module {HELLO}") == first


def test_unload_removes_only_the_module_commands(interp):
    interp.eval("proc mine {} {return 1}")
    handle = interp.eval(f"load_module {HELLO}")
    interp.eval(f"unload_module {handle}")
    assert interp.eval("mine") == "1"
    assert commands(interp, "load_module") == ["load_module"]


def test_module_path_resolution(interp, monkeypatch):
    monkeypatch.setenv("RQS_MODULE_PATH", os.pathsep.join(["/nonexistent", PLUGINS]))
    assert interp.eval("load_module hello.py") == "module0"
    assert interp.eval("hello x") == "Hello, x!"
    # The same file by its other spelling is the same module.
    assert interp.eval("load_module hello") == "module0"


def test_init_function_by_name(interp, tmp_path):
    plugin = tmp_path / "greet.py"
    plugin.write_text(textwrap.dedent("""
        def InstallGreet(interp):
            interp.register("greet", lambda interp, argv: "hi " + argv[1])
    """))
    handle = interp.eval(f"load_module {plugin} InstallGreet")
    assert interp.eval("greet bob") == "hi bob"
    interp.eval(f"unload_module {handle}")
    assert commands(interp, "greet") == []


@pytest.mark.parametrize("source, message", [
    ("def install(:\n", "SyntaxError"),
    ("raise RuntimeError('broken plugin')\n", "RuntimeError: broken plugin"),
    ("def setup(interp):\n    pass\n", 'has no init function "install"'),
])
def test_bad_plugin_files(interp, tmp_path, source, message):
    plugin = tmp_path / "bad.py"
    plugin.write_text(source)
    with pytest.raises(TclError, match=message):
        interp.eval(f"load_module {plugin}")
    assert interp.eval("expr {1 + 1}") == "2"  # the shell goes on


def test_failing_init_leaves_no_half_registered_commands(interp, tmp_path):
    plugin = tmp_path / "half.py"
    plugin.write_text(textwrap.dedent("""
        def install(interp):
            interp.register("half_one", lambda interp, argv: "1")
            interp.register("half_two", lambda interp, argv: "2")
            raise ValueError("second half missing")
    """))
    with pytest.raises(TclError, match="second half missing"):
        interp.eval(f"load_module {plugin}")
    assert commands(interp, "half_*") == []


def test_missing_file_and_unknown_handle(interp):
    with pytest.raises(TclError, match='couldn\'t load module "/no/such/plugin.py": no such file'):
        interp.eval("load_module /no/such/plugin.py")
    with pytest.raises(TclError, match="not a built-in module and not found on RQS_MODULE_PATH"):
        interp.eval("load_module nosuchmodule")
    with pytest.raises(TclError, match='unknown module "module7"'):
        interp.eval("unload_module module7")
    with pytest.raises(TclError, match='wrong # args: should be "load_module fileName'):
        interp.eval("load_module")
    with pytest.raises(TclError, match='wrong # args: should be "unload_module moduleHandle"'):
        interp.eval("unload_module a b")


def test_builtin_with_wrong_init_name(interp):
    with pytest.raises(TclError, match='has no init function "InstallNothing"'):
        interp.eval("load_module march.so InstallNothing")
    assert commands(interp, "march") == []


def test_dissertation_spelling_loads_builtins(interp):
    assert interp.eval("load_module march.so InstallMarch") == "module0"
    assert commands(interp, "march") == ["march"]
    assert interp.eval("load_module rqs.so InstallRQS") == "module1"
    for name in ("gsap", "vp", "pdp", "ivp", "pdpImage", "ivpImage"):
        assert commands(interp, name) == [name]
    interp.eval("unload_module module1")
    assert commands(interp, "gsap") == [] and commands(interp, "march") == ["march"]


def test_python_api_register_and_errors():
    from rqs import Interp

    interp = Interp()
    interp.register("twice", lambda interp, argv: argv[1] * 2)
    assert interp.eval("twice ab") == "abab"
    with pytest.raises(TclError) as info:
        interp.eval("error oops {} MYCODE")
    assert info.value.message == "oops"
    assert "while executing" in info.value.errorinfo
    assert info.value.errorcode == "MYCODE"


def test_wrong_init_name_is_refused_even_when_already_loaded(interp):
    handle = interp.eval("load_module track")
    with pytest.raises(TclError, match='has no init function "InstallFoo"'):
        interp.eval("load_module track.so InstallFoo")
    assert interp.eval("load_module track.so InstallTrack") == handle


def test_image_commands_load_with_their_metric(interp):
    handle = interp.eval("load_module pdpImage")
    assert sorted(commands(interp, "pdp*")) == ["pdp", "pdpImage"]
    assert interp.eval("load_module pdp.so InstallPdp") == handle


def test_a_path_to_a_builtin_plugin_is_that_builtin(interp):
    # QA I22: one plugin, one handle, whichever way it is named.
    import rqs.modules.march as march

    handle = interp.eval("load_module march")
    assert interp.eval(f"load_module {march.__file__}") == handle
