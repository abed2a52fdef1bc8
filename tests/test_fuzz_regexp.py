"""Regular expressions without exponential backtracking (issue 18).

RE2 (google-re2) takes every pattern without back-references, lookahead or
word constraints, in time linear in the text; Python's re, which the rest
still use, is bounded by a time limit that becomes a Tcl error. The two
engines must give the same answers: random patterns over Tcl's ARE syntax are
matched by both (regex.CompiledRegex with and without its RE2 program).
tclsh's own answers are checked by the Tcl suite (regexp.test, regexpComp.test).
"""

import random
import time

import pytest

from rqs.tcl import Interp, regex, regex_engine
from rqs.tcl.errors import TclError

needs_re2 = pytest.mark.skipif(not regex_engine.available(), reason="google-re2 not installed")

ATOMS = ["a", "b", "c", ".", "[ab]", "[^a]", r"\w", r"\d", r"\s", r"\W", r"\S", "[[:alpha:]]",
         "[[:digit:]x]", "é", "x", "\\.", "[a-c]", "1", "\\u0663"]
QUANTIFIERS = ["", "", "", "*", "+", "?", "*?", "+?", "??", "{1,2}", "{2}", "{0,3}?"]
TEXT = "abcé1 _.xA\n٣\t"


def random_pattern(rng, depth=0):
    out = []
    for _ in range(rng.randint(1, 4)):
        r = rng.random()
        if r < 0.15 and depth < 3:
            atom = "(" + random_pattern(rng, depth + 1) + ")"
        elif r < 0.22 and depth < 3:
            atom = "(?:" + random_pattern(rng, depth + 1) + "|" + random_pattern(rng, depth + 1) + ")"
        else:
            atom = rng.choice(ATOMS)
        out.append(atom + rng.choice(QUANTIFIERS))
    pattern = "".join(out)
    if rng.random() < 0.2:
        pattern = "^" + pattern
    if rng.random() < 0.2:
        pattern += "$"
    if rng.random() < 0.15:
        pattern += "|" + random_pattern(rng, depth + 1)
    return pattern


@needs_re2
@pytest.mark.parametrize("seed", range(2))
def test_the_linear_engine_agrees_with_the_backtracking_one(seed):
    rng = random.Random(seed)
    compared = 0
    for _ in range(300):
        pattern = random_pattern(rng)
        options = dict(nocase=rng.random() < 0.2, linestop=rng.random() < 0.2,
                       lineanchor=rng.random() < 0.2)
        try:
            rx = regex.compile_regex(pattern, **options)
        except TclError:
            continue
        assert rx.re2 is not None, pattern        # every such pattern goes to RE2
        for _ in range(3):
            text = "".join(rng.choice(TEXT) for _ in range(rng.randint(0, 14)))
            offset = rng.randint(0, len(text))
            linear = rx.search_at(text, offset)
            program, rx.re2 = rx.re2, None
            try:
                backtracking = rx.search_at(text, offset)
            finally:
                rx.re2 = program
            assert (linear and linear.spans) == (backtracking and backtracking.spans), \
                (pattern, options, text, offset)
            compared += 1
    assert compared > 600


@needs_re2
def test_nested_quantifiers_take_linear_time():
    interp = Interp()
    start = time.perf_counter()
    assert interp.eval("regexp {(a*)*b} [string repeat a 20000]c") == "0"
    assert interp.eval("regexp -all {(x+x+)+y} [string repeat x 5000]") == "0"
    assert interp.eval("regsub -all {(a|aa)*c} [string repeat a 3000]b {} r") == "0"
    assert time.perf_counter() - start < 5      # Python's re: centuries


def test_patterns_only_the_backtracking_engine_takes_still_match():
    interp = Interp()
    assert interp.eval(r"regexp -inline {(a+)b\1} xaabaa") == "aabaa aa"
    assert interp.eval(r"regexp -inline {\mfoo\M} {a foo b}") == "foo"
    assert interp.eval(r"regexp -inline {a(?=b)} ab") == "a"


def test_a_backtracking_match_past_the_limit_is_a_tcl_error(monkeypatch):
    monkeypatch.setattr(regex_engine, "BACKTRACK_LIMIT_S", 0.2)
    interp = Interp()
    start = time.perf_counter()
    interp.eval(r"set code [catch {regexp {(a*)*\1b} [string repeat a 40]c} msg]")
    assert time.perf_counter() - start < 5
    assert interp.eval("set code") == "1"
    assert "couldn't execute regular expression" in interp.eval("set msg")
    assert interp.eval("regexp {a+} aaa") == "1"      # the interpreter goes on
