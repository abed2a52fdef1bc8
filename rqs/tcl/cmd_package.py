"""The `package` command (cf. tclPkg.c): provide, require, present,
ifneeded, versions, names, forget, unknown, prefer, vcompare, vsatisfies.

Versions are Tcl's: integers joined by `.`, or by `a`/`b` for alpha and
beta releases (8.6b1 < 8.6.0); a requirement is `min` (same major version,
at least min), `min-` (at least min) or `min-max` (min up to, not
including, max; exactly min when min == max).  `Tcl` is provided at its
patchlevel, so `package require Tcl 8.6` answers 8.6.13 as tclsh does.
"""

import re

import rqs.tcl.interp_record as interp_record
from rqs.tcl.cmdargs import get_index, wrong_args
from rqs.tcl.errors import TclError
from rqs.tcl.execute import BREAK, CONTINUE, Sig
from rqs.tcl.values import join_list, make_list, to_list, to_str

_VERSION = re.compile(r"[0-9]+(?:[.ab][0-9]+)*\Z")


def parse_version(s):
    """The list of integers version `s` stands for (a -> -2, b -> -1), or
    Tcl's error; at most one of a/b."""
    if not _VERSION.match(s) or s.count("a") + s.count("b") > 1:
        raise TclError(f'expected version number but got "{s}"', "TCL VALUE VERSION")
    return [int(x) for x in re.sub(r"([ab])", lambda m: " -2 " if m.group(1) == "a"
                                   else " -1 ", s).replace(".", " ").split()]


def compare(v1, v2):
    """-1, 0 or 1, missing components counting as 0; and whether they
    differ in the major (first) component."""
    n = max(len(v1), len(v2))
    a = v1 + [0] * (n - len(v1))
    b = v2 + [0] * (n - len(v2))
    for i in range(n):
        if a[i] != b[i]:
            return (-1 if a[i] < b[i] else 1), i == 0
    return 0, False


def check_requirement(req):
    """Validate a requirement; returns (min, max or None, has_dash)."""
    if req.count("-") > 1:
        raise TclError(f'expected versionMin-versionMax but got "{req}"',
                       "TCL VALUE VERSIONRANGE")
    lo, dash, hi = req.partition("-")
    vmin = parse_version(lo)
    vmax = parse_version(hi) if hi else None
    return vmin, vmax, bool(dash)


def satisfies(version, req):
    """Whether parsed `version` meets requirement string `req`."""
    vmin, vmax, dash = check_requirement(req)
    # a bound that is not an exact version means "from its first alpha on"
    lo = vmin + [-2, 0]
    if not dash:
        c, major = compare(version, lo)
        return c >= 0 and not major
    if vmax is None:
        return compare(version, lo)[0] >= 0
    if compare(vmin, vmax)[0] == 0:
        return compare(version, vmin)[0] == 0
    return compare(lo, version)[0] <= 0 and compare(version, vmax + [-2, 0])[0] < 0


def satisfies_all(version, reqs):
    """Tcl's rule: a version satisfies a list of requirements when it meets any."""
    v = parse_version(version)
    return not reqs or any(satisfies(v, r) for r in reqs)


class Packages:
    """An interpreter's packages: provided versions and ifneeded scripts."""

    def __init__(self, interp):
        cell = interp.global_ns.vars.get("tcl_patchLevel")
        tcl = to_str(cell.value) if cell is not None and cell.value is not None else "8.6.13"
        self.provided = {"Tcl": tcl}
        if interp.lookup_command("::oo::class") is not None:
            self.provided["TclOO"] = "1.1.0"
        self.ifneeded = {}          # name -> {version: script}
        # tclsh's handler: Tcl modules on tcl::tm's paths (rqs.tcl.tcl_tm), then the
        # pkgIndex.tcl files on ::auto_path (rqs.tcl.library); a safe interpreter has
        # none (no file access), as in tclsh
        self.unknown = ("" if interp_record.record(interp).safe
                        else "::tcl::tm::UnknownHandler ::tclPkgUnknown")
        self.prefer = "stable"


def _state(interp):
    p = interp.assoc.get("package")
    if p is None:
        p = interp.assoc["package"] = Packages(interp)
    return p


def _need(reqs, exact):
    return ("exactly " if exact else "") + " ".join(reqs)


def _conflict(name, have, reqs, exact):
    return TclError(f'version conflict for package "{name}": have {have}, '
                    f"need {_need(reqs, exact)}", "TCL PACKAGE VERSIONCONFLICT")


def _name_and_reqs(a, what):
    """(exact, name, requirements) of `package require|present`."""
    args = [to_str(x) for x in a[2:]]
    usage = f"package {what} ?-exact? package ?requirement ...?"
    exact = bool(args) and args[0] == "-exact"
    if exact:
        args = args[1:]
        if len(args) != 2:
            raise wrong_args(usage)
    if not args:
        raise wrong_args(usage)
    name, reqs = args[0], args[1:]
    for r in reqs:
        parse_version(r) if exact else check_requirement(r)
    if exact:
        reqs = [f"{reqs[0]}-{reqs[0]}"]
    return exact, name, reqs, args[1:]


def _present(interp, a):
    exact, name, reqs, shown = _name_and_reqs(a, "present")
    have = _state(interp).provided.get(name)
    if have is None:
        what = " ".join([name] + shown)
        raise TclError(f"package {what} is not present",
                       join_list(["TCL", "LOOKUP", "PACKAGE", name]))
    if not satisfies_all(have, reqs):
        raise _conflict(name, have, shown, exact)
    return have


def _best(pk, name, reqs):
    """The version of `name` to load: among the ifneeded versions that meet
    `reqs`, the highest stable one (prefer stable) or the highest."""
    ok = [v for v in pk.ifneeded.get(name, {}) if satisfies_all(v, reqs)]
    if not ok:
        return None
    key = parse_version
    if pk.prefer == "stable":
        stable = [v for v in ok if "a" not in v and "b" not in v]
        if stable:
            ok = stable
    best = ok[0]
    for v in ok[1:]:
        if compare(key(v), key(best))[0] > 0:
            best = v
    return best


def _script_error(e, context):
    """An error of a package script, with the script named in ::errorInfo."""
    e.errorinfo += f"\n    ({context})"
    e.logged = False
    return e


def _load(interp, pk, name, version):
    """Run the ifneeded script of `name` `version` at the global level; on
    failure the package is not provided (a later require runs it again)."""
    try:
        _run_ifneeded(interp, pk, name, version)
    except TclError:
        pk.provided.pop(name, None)
        raise


def _run_ifneeded(interp, pk, name, version):
    context = f'"package ifneeded {name} {version}" script'
    script = pk.ifneeded[name][version]
    try:
        r = interp.eval_in(script, interp.global_frame)
    except TclError as e:
        raise _script_error(e, context)
    if r.__class__ is Sig:
        code = 3 if r is BREAK else 4 if r is CONTINUE else 2
        e = TclError(f"attempt to provide package {name} {version} failed: "
                     f"bad return code: {code}", "TCL PACKAGE BADRESULT")
        raise _script_error(e, context)
    have = pk.provided.get(name)
    if have is None:
        e = TclError(f"attempt to provide package {name} {version} failed: "
                     f"no version of package {name} provided", "TCL PACKAGE UNPROVIDED")
        raise _script_error(e, context)
    if compare(parse_version(have), parse_version(version))[0] != 0:
        e = TclError(f"attempt to provide package {name} {version} failed: "
                     f"package {name} {have} provided instead", "TCL PACKAGE WRONGPROVIDE")
        raise _script_error(e, context)


def _require(interp, a):
    exact, name, reqs, shown = _name_and_reqs(a, "require")
    pk = _state(interp)
    asked_unknown = False
    while True:
        have = pk.provided.get(name)
        if have is not None:
            if not satisfies_all(have, reqs):
                raise _conflict(name, have, shown, exact)
            return have
        version = _best(pk, name, reqs)
        if version is not None:
            _load(interp, pk, name, version)      # provides it, or raises
            continue
        if asked_unknown or not pk.unknown:
            break
        asked_unknown = True
        words = list(to_list(pk.unknown)) + [name] + (reqs or ["0-"])
        try:
            interp.eval_in(join_list(words), interp.global_frame)
        except TclError as e:
            raise _script_error(e, '"package unknown" script')
    what = " ".join([name] + ([_need(shown, exact)] if shown else []))
    raise TclError(f"can't find package {what}", "TCL PACKAGE UNFOUND")


def _provide(interp, a):
    if len(a) not in (3, 4):
        raise wrong_args("package provide package ?version?")
    pk = _state(interp)
    name = to_str(a[2])
    if len(a) == 3:
        return pk.provided.get(name, "")
    version = to_str(a[3])
    parse_version(version)
    have = pk.provided.get(name)
    if have is not None and compare(parse_version(have), parse_version(version))[0] != 0:
        raise TclError(f'conflicting versions provided for package "{name}": {have}, '
                       f"then {version}", "TCL PACKAGE VERSIONCONFLICT")
    pk.provided[name] = version
    return ""


def _ifneeded(interp, a):
    if len(a) not in (4, 5):
        raise wrong_args("package ifneeded package version ?script?")
    pk = _state(interp)
    name, version = to_str(a[2]), to_str(a[3])
    parse_version(version)
    scripts = pk.ifneeded.get(name, {})
    if len(a) == 4:
        return scripts.get(version, "")
    pk.ifneeded.setdefault(name, {})[version] = to_str(a[4])
    return ""


def _versions(interp, a):
    if len(a) != 3:
        raise wrong_args("package versions package")
    return make_list(list(_state(interp).ifneeded.get(to_str(a[2]), {})))


def _names(interp, a):
    if len(a) != 2:
        raise wrong_args("package names")
    pk = _state(interp)
    return make_list(list(dict.fromkeys(list(pk.provided) + list(pk.ifneeded))))


def _forget(interp, a):
    pk = _state(interp)
    for x in a[2:]:
        name = to_str(x)
        pk.provided.pop(name, None)
        pk.ifneeded.pop(name, None)
    return ""


def _unknown(interp, a):
    if len(a) > 3:
        raise wrong_args("package unknown ?command?")
    pk = _state(interp)
    if len(a) == 2:
        return pk.unknown
    pk.unknown = to_str(a[2])
    return ""


def _prefer(interp, a):
    if len(a) > 3:
        raise wrong_args("package prefer ?latest|stable?")
    pk = _state(interp)
    if len(a) == 3:
        # once `latest`, always latest (tclsh's rule)
        if get_index(to_str(a[2]), ["latest", "stable"], "preference") == "latest":
            pk.prefer = "latest"
    return pk.prefer


def _vcompare(interp, a):
    if len(a) != 4:
        raise wrong_args("package vcompare version1 version2")
    v1, v2 = parse_version(to_str(a[2])), parse_version(to_str(a[3]))
    return compare(v1, v2)[0]


def _vsatisfies(interp, a):
    if len(a) < 4:
        raise wrong_args("package vsatisfies version ?requirement ...?")
    v = parse_version(to_str(a[2]))
    reqs = [to_str(x) for x in a[3:]]
    for r in reqs:
        check_requirement(r)
    return 1 if any(satisfies(v, r) for r in reqs) else 0


_SUBCOMMANDS = {
    "forget": _forget, "ifneeded": _ifneeded, "names": _names, "prefer": _prefer,
    "present": _present, "provide": _provide, "require": _require, "unknown": _unknown,
    "vcompare": _vcompare, "versions": _versions, "vsatisfies": _vsatisfies,
}


def cmd_package(interp, argv):
    if len(argv) < 2:
        raise wrong_args("package option ?arg ...?")
    sub = get_index(to_str(argv[1]), sorted(_SUBCOMMANDS), "option")
    return _SUBCOMMANDS[sub](interp, argv)


COMMANDS = {"package": cmd_package}
