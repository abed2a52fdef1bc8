"""Seeded random differential tests of the library against /usr/bin/tclsh.

Each test generates a few hundred random commands (format specs and values,
scan formats and inputs, sorted-list searches, dict operations, binary
format/scan, file path operations), runs them all in one tclsh process and in
one rqs interpreter, and requires identical results line by line.  Skipped
when tclsh is not installed.
"""

import functools
import io
import random
import shutil
import subprocess

import pytest

from rqs.tcl import Interp
from rqs.tcl.cmd_list import dictionary_compare
from rqs.tcl.values import join_list

TCLSH = shutil.which("tclsh")
pytestmark = pytest.mark.skipif(TCLSH is None, reason="tclsh not installed")


def compare(commands, tmp_path, setup=""):
    """Run each command under catch in tclsh and rqs; return the mismatches."""
    body = "".join(
        'if {[catch {%s} r]} {set r "ERR $r"}; '
        'puts "%d [string map [list \\n <NL> \\x00 <0>] [list $r]]"\n' % (c, k)
        for k, c in enumerate(commands))
    script = "fconfigure stdout -encoding utf-8\n" + setup + body
    path = tmp_path / "fuzz.tcl"
    path.write_text(script, encoding="utf-8")
    ref = subprocess.run([TCLSH, str(path)], capture_output=True, timeout=120,
                         cwd=tmp_path).stdout.decode("utf-8", "replace").split("\n")
    interp = Interp()
    out = io.StringIO()
    interp.stdout = out
    interp.eval(script)
    mine = out.getvalue().split("\n")
    assert len(mine) == len(ref)
    return [(c, a, b) for c, a, b in zip(commands, mine, ref) if a != b]


def test_format_random_specs(tmp_path):
    rng = random.Random(11)
    values = ["0", "1", "-1", "42", "-42", "255", "3.5", "-2.25", "1e10", "1e-5",
              "123456789012", "-9223372036854775808", "18446744073709551615", "0x1f",
              "abc", "", "65", "inf", "-inf", "0.1", "1e300", "077"]
    commands = []
    for _ in range(600):
        spec = "%" + "".join(rng.sample("-+ 0#", rng.randint(0, 3)))
        width = rng.choice(["", "1", "5", "12", "*"])
        prec = rng.choice(["", ".0", ".1", ".3", ".10", ".*"])
        spec += width + prec + rng.choice(["", "", "l", "ll", "h"]) + rng.choice("diuxXobcseEfgG")
        args = ([rng.choice(["3", "-4", "10"])] if width == "*" else []) + \
               ([rng.choice(["2", "0", "-1"])] if prec == ".*" else []) + [rng.choice(values)]
        commands.append(join_list(["format", spec] + args))
    assert compare(commands, tmp_path) == []


def test_scan_random_formats(tmp_path):
    rng = random.Random(12)
    convs = ["d", "i", "u", "o", "x", "X", "b", "c", "s", "e", "f", "g", "[a-c]", "[^ ]", "n"]
    inputs = ["12 34", "-5 0x1f", "abc def", "  42xyz", "3.5e2 7", "077 08 0b1", "ff FF 0xFF",
              "", "   ", "a", "1,2,3", "-", "+7", ".5", "1e", "inf nan",
              "99999999999999999999 -99999999999999999999"]
    commands = []
    for _ in range(600):
        fmt = ""
        for _ in range(rng.randint(1, 3)):
            f = "%" + ("*" if rng.random() < 0.15 else "")
            f += str(rng.randint(1, 4)) if rng.random() < 0.3 else ""
            f += rng.choice(["l", "ll", "h", "L"]) if rng.random() < 0.15 else ""
            fmt += f + rng.choice(convs) + rng.choice([" ", "", ",", " x "])
        commands.append(join_list(["scan", rng.choice(inputs), fmt]))
    assert compare(commands, tmp_path) == []


def test_lsearch_sorted_random(tmp_path):
    rng = random.Random(13)
    commands = []
    for _ in range(600):
        kind = rng.choice(["ascii", "integer", "real", "dictionary", "nocase"])
        if kind == "integer":
            items = sorted(rng.choices(range(-5, 10), k=rng.randint(0, 8)))
        elif kind == "real":
            items = sorted(rng.choices([0.5, 1.0, 1.5, 2, 3.25, -1], k=rng.randint(0, 8)))
        elif kind == "dictionary":
            items = sorted(rng.choices(["a1", "a2", "a10", "b", "B", "x9", "x10"],
                                       k=rng.randint(0, 8)),
                           key=functools.cmp_to_key(dictionary_compare))
        elif kind == "nocase":
            items = sorted(rng.choices(["a", "B", "c", "D", "e", "A"], k=rng.randint(0, 8)),
                           key=str.lower)
        else:
            items = sorted(rng.choices(["a", "b", "c", "d", "e", "aa"], k=rng.randint(0, 8)))
        decreasing = rng.random() < 0.3
        if decreasing:
            items.reverse()
        opts = ["-sorted" if rng.random() < 0.6 else "-bisect",
                "-nocase" if kind == "nocase" else "-" + kind]
        if decreasing:
            opts.append("-decreasing")
        if rng.random() < 0.3:
            opts.append("-inline")
        if rng.random() < 0.2:
            opts += ["-start", str(rng.randint(0, 4))]
        pattern = rng.choice([str(x) for x in items] + ["0", "3", "a", "B", "x5", "1.5", "z"])
        commands.append(join_list(["lsearch"] + opts + [join_list([str(x) for x in items]),
                                                        pattern]))
    assert compare(commands, tmp_path) == []


def test_dict_random_operations(tmp_path):
    rng = random.Random(14)
    keys = ["a", "b", "c", "d e", "", "1", "01"]
    vals = ["1", "2", "x", "{p q}", "", "a 1", "-5"]

    def random_dict():
        return join_list([x for _ in range(rng.randint(0, 4))
                          for x in (rng.choice(keys), rng.choice(vals))])
    commands = []
    for _ in range(600):
        k, v, c = rng.choice(keys), rng.choice(vals), rng.random()
        if c < 0.15:
            cmd = ["dict", "set", "d", k, v]
        elif c < 0.25:
            cmd = ["dict", "unset", "d", k]
        elif c < 0.4:
            cmd = ["dict", "incr", "d", k] + rng.sample(["3", "-1", "x"], rng.randint(0, 1))
        elif c < 0.5:
            cmd = ["dict", "lappend", "d", k, v]
        elif c < 0.6:
            cmd = ["dict", "append", "d", k, v]
        elif c < 0.7:
            cmd = ["dict", "get", "$d"] + rng.sample(keys, rng.randint(0, 2))
        elif c < 0.8:
            cmd = ["dict", "merge", random_dict(), "$d"]
        elif c < 0.9:
            cmd = ["set", "d", random_dict()]
        else:
            cmd = ["dict", "filter", "$d", rng.choice(["key", "value"]), rng.choice(["*", "a*", "1"])]
        text = join_list(cmd).replace("\\$d", "$d")
        commands.append(text + "; set d")
    assert compare(commands, tmp_path, setup="set d {}\n") == []


def test_binary_random_fields(tmp_path):
    rng = random.Random(15)
    types = "aAbBhHcsStiInwWmfrRdqQxX@"
    strings = {"a": ["abc", ""], "A": ["ab", "xyz"], "b": ["1010", "111000111"],
               "B": ["0101"], "h": ["1f", "abc"], "H": ["ff00", "1"]}
    numbers = ["1", "-1", "255", "65536", "{1 2 3}", "{-5 7}", "x", "1.5", "{}"]
    commands = []
    for _ in range(400):
        fields, args = [], []
        for _ in range(rng.randint(1, 3)):
            t = rng.choice(types)
            count = rng.choice(["", "", "1", "2", "3", "*"])
            if t == "@" and not count:
                count = "2"
            fields.append(t + count)
            if t in strings:
                args.append(rng.choice(strings[t]))
            elif t not in "xX@":
                args.append(rng.choice(numbers))
        commands.append("binary scan [binary format %s] H* h; set h"
                        % join_list(["".join(fields)] + args))
        scan_fmt = "".join(rng.choice(types) + rng.choice(["", "u", ""]) +
                           rng.choice(["", "1", "2", "*"]) for _ in range(rng.randint(1, 3)))
        data = rng.choice(["abc", "\\x00\\x01\\x02\\x03\\x04\\x05\\x06\\x07", "\\xff\\xfe", ""])
        commands.append('set n [binary scan "%s" {%s} v1 v2 v3]; '
                        'list $n [info exists v1] [if {[info exists v1]} {set v1}]; '
                        'unset -nocomplain v1 v2 v3' % (data, scan_fmt))
    assert compare(commands, tmp_path) == []


def test_file_path_operations(tmp_path):
    rng = random.Random(16)
    parts = ["a", "b.c", "", ".", "..", ".d", "e.", "f.g.h", "/", "//", "x y"]

    def random_path():
        return "".join(rng.choice(parts) + rng.choice(["/", "", "/", "//"])
                       for _ in range(rng.randint(0, 4)))
    commands = []
    for _ in range(800):
        sub = rng.choice(["join", "split", "dirname", "tail", "extension", "rootname",
                          "pathtype", "nativename"])
        args = [random_path() for _ in range(rng.randint(1, 3) if sub == "join" else 1)]
        commands.append(join_list(["file", sub] + args))
    assert compare(commands, tmp_path) == []
