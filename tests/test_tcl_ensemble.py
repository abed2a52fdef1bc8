"""Ensembles, tcl::prefix and package beyond the differential scripts
(tests/tcl_scripts/core/{ensemble,prefix,package,library}_*.tcl): the
built-in ensembles against tclsh's, and the state being per interpreter."""

import shutil
import subprocess

import pytest

from rqs import Interp
from rqs.tcl import TclError

TCLSH = shutil.which("tclsh")
BUILTIN = ["array", "binary", "chan", "clock", "dict", "encoding", "file", "info",
           "namespace", "string"]


def tclsh(script):
    out = subprocess.run([TCLSH], input=script, capture_output=True, text=True, timeout=30)
    return out.stdout.strip()


@pytest.mark.skipif(TCLSH is None, reason="tclsh not installed")
def test_builtin_ensembles_are_tclsh_ensembles():
    """Each built-in ensemble maps subcommands tclsh has, to ::tcl::NAME::SUB
    commands that exist, and answers configure as tclsh does."""
    script = "".join(f"puts [lsort [dict keys [namespace ensemble configure {n} -map]]]\n"
                     for n in BUILTIN)
    theirs = tclsh(script).splitlines()
    interp = Interp()
    for name, tcl_subs in zip(BUILTIN, theirs):
        ours = interp.eval(f"lsort [dict keys [namespace ensemble configure {name} -map]]")
        assert set(ours.split()) <= set(tcl_subs.split()), name
        for sub in ours.split():
            assert interp.eval(f"info commands ::tcl::{name}::{sub}") == f"::tcl::{name}::{sub}"
        assert interp.eval(f"namespace ensemble configure {name} -namespace") == f"::tcl::{name}"
        assert interp.eval(f"namespace ensemble exists {name}") == "1"


def test_configuring_a_builtin_ensemble_is_per_interpreter():
    a, b = Interp(), Interp()
    a.eval("proc ::tcl::string::shout s {string toupper $s}; namespace ensemble configure string"
           " -map [dict replace [namespace ensemble configure string -map] shout"
           " ::tcl::string::shout]")
    assert a.eval("string shout hi") == "HI"
    assert a.eval("string length abcd") == "4"
    with pytest.raises(TclError, match='unknown or ambiguous subcommand "shout"'):
        b.eval("string shout hi")
    assert b.eval("string length abcd") == "4"


def test_bad_configuration_changes_nothing():
    interp = Interp()
    interp.eval("namespace eval ns {namespace export *; proc a {} {return A}; "
                "namespace ensemble create}")
    before = interp.eval("namespace ensemble configure ns")
    for bad in ("-prefixes maybe", "-map {x {}}", "-map odd", "-prefixes 0 -bogus 1",
                "-unknown \\{"):
        with pytest.raises(TclError):
            interp.eval(f"namespace ensemble configure ns {bad}")
        assert interp.eval("namespace ensemble configure ns") == before
    assert interp.eval("ns a") == "A"


def test_packages_are_per_interpreter():
    a, b = Interp(), Interp()
    a.eval("package provide mine 1.2")
    assert a.eval("package require mine") == "1.2"
    with pytest.raises(TclError, match="can't find package mine"):
        b.eval("package require mine")
    assert b.eval("package require Tcl 8.6") == a.eval("info patchlevel")
