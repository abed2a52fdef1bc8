"""help (issue 17): every RQS command and widget subcommand has an entry, and its
synopsis is the one the command's own `wrong # args` message shows."""

import re

import pytest

from rqs.tcl.errors import TclError

MODULES = ("march", "track", "rawcon", "tricon", "splcon", "rqs.so", "sweep")
JUNK = " x" * 9


@pytest.fixture(scope="module")
def interp():
    from rqs.shell import make_interp

    interp = make_interp("test", [])
    for m in MODULES:
        interp.eval(f"load_module {m}")
    return interp


def rqs_commands(interp):
    from rqs.modules.help import tcl_commands, widget_kind

    return sorted(n for n in interp.command_names()
                  if n not in tcl_commands() and widget_kind(interp, n) is None)


def wrong_args(interp, script):
    """The usage a `wrong # args` error of `script` gives, or None."""
    try:
        interp.eval(script)
    except TclError as err:
        m = re.fullmatch(r'wrong # args: should be "(.*)"', err.message, re.DOTALL)
        return m.group(1) if m else None
    return None


def test_every_registered_command_has_help_matching_its_usage(interp):
    from rqs.modules import help

    names = rqs_commands(interp)
    assert len(names) > 90
    missing = [n for n in names if help.entry(n) is None]
    assert not missing, f"no help for {missing}"
    interp.eval("glRaster .help_test")   # the GL commands check their words with a raster
    compared = 0
    for name in names:
        entry = help.entry(name)
        shown = wrong_args(interp, name) or wrong_args(interp, name + JUNK)
        if shown is not None and '" or "' in shown:   # one synopsis per subcommand form
            shown_forms = shown.split('" or "')
            forms = [help.entry(" ".join(form.split()[:2])) for form in shown_forms]
            if not any(forms):   # one command of several forms (volume): its text has each
                text = " ".join(" ".join(entry.text).split())
                assert shown_forms[0] == entry.synopsis, name
                assert all(form in text for form in shown_forms[1:]), name
            else:
                assert [f and f.synopsis for f in forms] == shown_forms, name
            compared += 1
        elif shown is not None:
            assert shown == entry.synopsis, name
            compared += 1
        else:   # it takes no arguments or only options: the synopsis must say so
            assert all(w.startswith("?") for w in help._tokens(entry.usage)), name
    interp.eval("destroy .help_test")
    assert compared > 70


def test_subcommand_forms_match_their_usage(interp):
    from rqs.modules import help

    interp.eval("glRaster .forms")
    for name in ("glImage get", "glImage put"):
        assert wrong_args(interp, name) or wrong_args(interp, name + JUNK) == \
            help.entry(name).synopsis
    interp.eval("destroy .forms")


@pytest.mark.parametrize("make, kind", [
    ("fsphere", "function"), ("hyperboloid", "function"), ("ftorus", "function"),
    ("fmarschnerlobb", "function"), ("volume byte 4 4 4", "volume"),
    ("march [volume float 6 6 6 -function [fsphere]] -low -1 -high 0", "surface"),
    ("splcon [volume float 8 8 8 -function [fsphere]] -low -1 -high 0", "surface"),
    ("glRaster .w", "raster"),
])
def test_every_widget_subcommand_has_help_matching_its_usage(interp, make, kind):
    from rqs.modules import help

    handle = interp.eval(make)
    try:
        interp.eval(f"{handle} ?")
    except TclError as err:
        subs = re.split(r",\s*(?:or\s+)?|\s+or\s+", err.message.split("must be ", 1)[1])
    for sub in subs:
        entry = help.widget_entry(kind, sub)
        assert entry is not None, f"no help for {kind} {sub}"
        if sub == "destroy":
            continue
        shown = wrong_args(interp, f"{handle} {sub}{JUNK}")
        if shown is not None:
            assert shown == f"{handle} {entry.synopsis}", (kind, sub)
    if kind == "raster":
        interp.eval("destroy .w")


def test_help_for_a_command_gives_synopsis_options_defaults_result_example(interp):
    text = interp.eval("help march")
    assert text.splitlines()[0] == "march volumeName ?-low value? ?-high value? ?-status? ?-close?"
    assert "-low value" in text and "(default 0)" in text and "(default 255)" in text
    assert "Result: " in text and "Example: march vol0" in text
    from rqs.modules import help

    commands, widgets, _ = help.table()
    for entry in list(commands.values()) + [e for es in widgets.values() for e in es]:
        assert entry.result and entry.example, entry.name
        assert entry.example.split()[0] in (entry.name.split()[0], "glAddColors", "volume",
                                             "glMeshErrorImage") or entry.kind, entry.name
        for spelling, text in entry.options:
            if " " in spelling:
                assert "default" in text or "required" in text, (entry.name, spelling)


def test_help_lists_modules_and_groups(interp):
    text = interp.eval("help")
    assert "C.3 Reconstruction algorithms: march track rawcon tricon splcon" in text
    assert "C.4 Metrics: gsap vp pdp ivp pdpImage ivpImage" in text
    assert re.search(r"Loaded modules: module0 \(march\)", text)
    assert "lsort" in text.split("Tcl 8.6 commands")[1]


def test_help_for_objects_tcl_commands_and_unknown_names(interp):
    vol = interp.eval("volume byte 4 4 4")
    assert interp.eval(f"help {vol}").splitlines()[0].startswith(f"{vol}: the widget command")
    assert f"{vol} write -vdf|-raw fileName" in interp.eval(f"help {vol}")
    assert "\nworld ?point point?" in interp.eval("help volume")
    assert "lsort(n)" in interp.eval("help lsort")
    with pytest.raises(TclError, match='no help for "nosuch"'):
        interp.eval("help nosuch")
    with pytest.raises(TclError, match=r'wrong # args: should be "help \?command\?"'):
        interp.eval("help a b")
