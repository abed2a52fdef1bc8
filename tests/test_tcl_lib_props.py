"""Property tests of the Tcl library against Python equivalents: lsort and
lsearch on random lists, format %d/%x/%o/%e/%f/%g against Python's %
operator, string map/replace/first/last/range against str methods."""

import fnmatch

from hypothesis import given, settings, strategies as st

from rqs.tcl import Interp
from rqs.tcl.values import join_list, split_list

settings.register_profile("rqs", max_examples=60, deadline=None)
settings.load_profile("rqs")

_interp = Interp()

words = st.text(alphabet=st.characters(min_codepoint=33, max_codepoint=126,
                                       blacklist_characters="{}[]\\\"$;"),
                min_size=0, max_size=6)
ints = st.integers(min_value=-10**6, max_value=10**6)
wide = st.integers(min_value=-(2**63), max_value=2**63 - 1)


def tcl(script):
    return _interp.eval(script)


def tcl_call(*words_):
    """Run one command with each argument passed literally."""
    return _interp.eval(join_list([str(w) for w in words_]))


@given(st.lists(words, max_size=30))
def test_lsort_ascii_matches_sorted(items):
    assert split_list(tcl_call("lsort", join_list(items))) == sorted(items)


@given(st.lists(ints, max_size=30))
def test_lsort_integer_matches_sorted(items):
    got = split_list(tcl_call("lsort", "-integer", join_list([str(i) for i in items])))
    assert [int(x) for x in got] == sorted(items)


@given(st.lists(ints, max_size=30))
def test_lsort_integer_decreasing_unique(items):
    got = split_list(tcl_call("lsort", "-integer", "-decreasing", "-unique",
                              join_list([str(i) for i in items])))
    assert [int(x) for x in got] == sorted(set(items), reverse=True)


@given(st.lists(st.floats(allow_nan=False, allow_infinity=False, width=32), max_size=20))
def test_lsort_real_matches_sorted(items):
    text = [repr(x) for x in items]
    got = split_list(tcl_call("lsort", "-real", join_list(text)))
    assert [float(x) for x in got] == sorted(float(x) for x in text)


@given(st.lists(st.tuples(st.integers(0, 5), words), max_size=20))
def test_lsort_index_is_stable(pairs):
    rows = [join_list([str(k), w]) for k, w in pairs]
    got = split_list(tcl_call("lsort", "-integer", "-index", "0", join_list(rows)))
    want = [r for _, r in sorted(zip([k for k, _ in pairs], rows), key=lambda t: t[0])]
    assert got == want


@given(st.lists(words, max_size=20), words)
def test_lsearch_exact(items, target):
    want = items.index(target) if target in items else -1
    assert int(tcl_call("lsearch", "-exact", join_list(items), target)) == want
    all_hits = [i for i, x in enumerate(items) if x == target]
    got = split_list(tcl_call("lsearch", "-exact", "-all", join_list(items), target))
    assert [int(x) for x in got] == all_hits


@given(st.lists(words, max_size=20),
       st.text(alphabet="ab*?", min_size=1, max_size=4))
def test_lsearch_glob_matches_fnmatch(items, pattern):
    items = [w for w in items if "[" not in w]
    hits = [x for x in items if fnmatch.fnmatchcase(x, pattern)]
    got = split_list(tcl_call("lsearch", "-all", "-inline", join_list(items), pattern))
    assert got == hits


@given(st.lists(ints, min_size=1, max_size=30), ints)
def test_lsearch_sorted_and_bisect(items, target):
    items = sorted(items)
    text = join_list([str(i) for i in items])
    found = int(tcl_call("lsearch", "-sorted", "-integer", text, str(target)))
    if target in items:
        assert found == items.index(target)
    else:
        assert found == -1
    below = [i for i, x in enumerate(items) if x <= target]
    assert int(tcl_call("lsearch", "-bisect", "-integer", text, str(target))) == \
        (below[-1] if below else -1)


@given(wide, st.sampled_from(["%d", "%5d", "%-8d|", "%+d", "%010d", "% d", "%.3d"]))
def test_format_d_matches_python(value, spec):
    assert tcl_call("format", spec, value) == spec % value


@given(st.integers(min_value=0, max_value=2**63 - 1),
       st.sampled_from(["%x", "%X", "%o", "%#x", "%08x", "%-6x|", "%.4x"]))
def test_format_hex_octal_matches_python(value, spec):
    assert tcl_call("format", spec, value) == spec % value


@given(st.floats(allow_nan=False, allow_infinity=False),
       st.sampled_from(["%e", "%E", "%.3e", "%f", "%.2f", "%g", "%G", "%.10g", "%12.4e",
                        "%-12.1f|", "%+e", "%#g"]))
def test_format_float_matches_python(value, spec):
    assert tcl_call("format", spec, repr(value)) == spec % value


@given(st.text(alphabet="abc", max_size=20), st.text(alphabet="abc", min_size=1, max_size=3),
       st.text(alphabet="xyz", max_size=3))
def test_string_map_single_key_is_replace(s, key, value):
    assert tcl_call("string", "map", join_list([key, value]), s) == s.replace(key, value)


def _reference_map(pairs, s):
    """Tcl's string map rule, written independently: at each position the
    first key in list order that matches is replaced."""
    out = []
    i = 0
    while i < len(s):
        for key, value in pairs:
            if key and s.startswith(key, i):
                out.append(value)
                i += len(key)
                break
        else:
            out.append(s[i])
            i += 1
    return "".join(out)


@given(st.text(alphabet="abc", max_size=20),
       st.lists(st.tuples(st.text(alphabet="abc", min_size=1, max_size=3),
                          st.text(alphabet="xyz", max_size=2)), max_size=4))
def test_string_map_many_keys(s, pairs):
    mapping = join_list([x for kv in pairs for x in kv])
    assert tcl_call("string", "map", mapping, s) == _reference_map(pairs, s)


@given(st.text(alphabet="abcdé", max_size=15), st.integers(-3, 18), st.integers(-3, 18),
       st.text(alphabet="XY", max_size=3))
def test_string_replace_matches_slicing(s, first, last, new):
    n = len(s)
    if last < first or first >= n or last < 0:
        want = s
    else:
        f, l_ = max(first, 0), min(last, n - 1)
        want = s[:f] + new + s[l_ + 1:]
    assert tcl_call("string", "replace", s, first, last, new) == want


@given(st.text(alphabet="abc", max_size=15), st.text(alphabet="abc", min_size=1, max_size=2))
def test_string_first_last_match_find(s, needle):
    assert int(tcl_call("string", "first", needle, s)) == s.find(needle)
    assert int(tcl_call("string", "last", needle, s)) == s.rfind(needle)


@given(st.text(alphabet="abcdef", max_size=12), st.integers(-3, 14), st.integers(-3, 14))
def test_string_range_matches_slicing(s, first, last):
    f, l_ = max(first, 0), min(last, len(s) - 1)
    want = s[f:l_ + 1] if f <= l_ else ""
    assert tcl_call("string", "range", s, first, last) == want


@given(st.lists(words, max_size=10), st.integers(-2, 12), st.integers(-2, 12))
def test_lrange_matches_slicing(items, first, last):
    f, l_ = max(first, 0), min(last, len(items) - 1)
    want = items[f:l_ + 1] if f <= l_ else []
    assert split_list(tcl_call("lrange", join_list(items), first, last)) == want


@given(st.lists(ints, max_size=40))
def test_dict_incr_counts_like_counter(keys):
    tcl("unset -nocomplain counts; set counts {}")
    for k in keys:
        tcl_call("dict", "incr", "counts", k)
    got = dict(zip(*[iter(split_list(tcl("set counts")))] * 2))
    want = {}
    for k in keys:
        want[str(k)] = want.get(str(k), 0) + 1
    assert {k: int(v) for k, v in got.items()} == want
    assert list(got) == list(want)


@given(st.text(alphabet="aAbB019 0_-.zZ", max_size=8), st.text(alphabet="aAbB019 0_-.zZ", max_size=8))
def test_dictionary_sort_key_agrees_with_compare(a, b):
    # lsort -dictionary sorts by dictionary_key; dictionary_compare is the
    # direct transcription of Tcl's DictionaryCompare (checked against tclsh
    # by the differential scripts): both must order every pair alike.
    from rqs.tcl.cmd_list import dictionary_compare, dictionary_key
    c = dictionary_compare(a, b)
    ka, kb = dictionary_key(a), dictionary_key(b)
    assert ((c > 0) - (c < 0)) == ((ka > kb) - (ka < kb))
