"""`rqs --version`: the version, and which optional extras are installed.

The extras are read from the installed distribution's metadata (its
Provides-Extra and Requires-Dist lines), so this list cannot drift from
pyproject.toml; an extra is present when every distribution it requires is
installed.  Nothing here imports numpy or the extras themselves.
"""

import re
import sys

from rqs import __version__

DISTRIBUTION = "rqs-shell"   # the name on the package index; the import name is rqs


def _installed(name):
    from importlib import metadata

    try:
        metadata.version(name)
        return True
    except metadata.PackageNotFoundError:
        return False


def extras_present(dist=DISTRIBUTION):
    """{extra: bool} of the installed distribution, or None when it is not installed."""
    from importlib import metadata

    try:
        meta = metadata.metadata(dist)
    except metadata.PackageNotFoundError:
        return None
    needs = {extra: [] for extra in meta.get_all("Provides-Extra") or []}
    for req in meta.get_all("Requires-Dist") or []:
        m = re.search(r"""extra\s*==\s*["']([^"']+)["']""", req)
        if m and m.group(1) in needs:
            needs[m.group(1)].append(req.split(";")[0].strip())
    done = {}

    def present(extra):
        if extra not in done:
            done[extra] = False          # a cycle of extras counts as missing
            ok = True
            for req in needs[extra]:
                name = re.match(r"[A-Za-z0-9._-]+", req).group(0)
                inner = re.search(r"\[([^\]]+)\]", req)
                if re.sub(r"[-_.]+", "-", name).lower() == dist:
                    ok = ok and all(present(e.strip()) for e in inner.group(1).split(","))
                else:
                    ok = ok and _installed(name)
            done[extra] = ok
        return done[extra]
    return {extra: present(extra) for extra in sorted(needs)}


def version_text():
    py = ".".join(str(n) for n in sys.version_info[:3])
    head = f"rqs {__version__} ({DISTRIBUTION}; the Tcl 8.6 language in pure Python; Python {py})"
    lines = [head]
    extras = extras_present()
    if extras is None:
        lines.append(f"extras: unknown ({DISTRIBUTION} is not installed: "
                     "sh scripts/install.sh installs it)")
    else:
        have = [e for e, ok in extras.items() if ok]
        lack = [e for e, ok in extras.items() if not ok]
        lines.append("extras present: " + (" ".join(have) or "none"))
        if lack:
            lines.append(f'extras missing: {" ".join(lack)}  (pip install "{DISTRIBUTION}[NAME]")')
    return "\n".join(lines)
