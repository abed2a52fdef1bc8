"""The layering of docs/internals.md, checked on the source (issue 11).

Every `import` statement in rqs/ counts, at module level and inside functions
alike: no import circle anywhere; rqs.tcl imports nothing else of rqs; the
library (objects, algorithms, metrics, studies, errors, progress) imports
neither the language (rqs.tcl), nor the drawing (rqs.gl), nor the command
layer (rqs.modules).  And every module imports on its own, in a fresh
interpreter state, so no module works only because another was imported first.
"""

import ast
import pathlib
import subprocess
import sys

ROOT = pathlib.Path(__file__).resolve().parent.parent
PACKAGE = ROOT / "rqs"

LIBRARY = ("rqs.objects", "rqs.algorithms", "rqs.metrics", "rqs.studies", "rqs.errors",
           "rqs.progress")
ABOVE_THE_LIBRARY = ("rqs.tcl", "rqs.gl", "rqs.modules", "rqs.shell")


def module_name(path):
    parts = list(path.relative_to(ROOT).with_suffix("").parts)
    if parts[-1] == "__init__":
        parts.pop()
    return ".".join(parts)


MODULES = {module_name(p): p for p in sorted(PACKAGE.rglob("*.py"))}


def within(name, prefixes):
    return any(name == p or name.startswith(p + ".") for p in prefixes)


def resolve(name):
    """The rqs module an imported name stands for: itself, or the package holding it."""
    while name and name not in MODULES:
        name = name.rpartition(".")[0]
    return name or None


def imports(name):
    """The rqs modules `name` imports anywhere in its source (sorted)."""
    path = MODULES[name]
    tree = ast.parse(path.read_text(encoding="utf-8"), str(path))
    package = name if path.name == "__init__.py" else name.rpartition(".")[0]
    found = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            targets = [alias.name for alias in node.names]
        elif isinstance(node, ast.ImportFrom):
            base = node.module or ""
            if node.level:
                anchor = package.split(".")[:len(package.split(".")) - node.level + 1]
                base = ".".join(anchor + ([base] if base else []))
            # `from rqs.modules import widgets` imports the module rqs.modules.widgets.
            targets = [f"{base}.{alias.name}" if f"{base}.{alias.name}" in MODULES else base
                       for alias in node.names]
        else:
            continue
        for target in targets:
            if target == "rqs" or target.startswith("rqs."):
                module = resolve(target)
                if module and module != name:
                    found.add(module)
    return sorted(found)


GRAPH = {name: imports(name) for name in MODULES}


def test_the_scan_sees_imports_at_module_and_function_level():
    # Known edges of both kinds, so an empty graph cannot pass the tests below.
    assert "rqs.modules.registry" in GRAPH["rqs.modules.obj_commands"]   # module level
    assert "rqs.modules.registration" in GRAPH["rqs.gl"]                 # inside install()
    assert "rqs.tcl.errors" in GRAPH["rqs.modules.registration"]


def cycles():
    """Every strongly connected set of more than one module (Tarjan), as sorted lists."""
    index, low, stack, on_stack, found = {}, {}, [], set(), []

    def visit(v):
        index[v] = low[v] = len(index)
        stack.append(v)
        on_stack.add(v)
        for w in GRAPH[v]:
            if w not in index:
                visit(w)
                low[v] = min(low[v], low[w])
            elif w in on_stack:
                low[v] = min(low[v], index[w])
        if low[v] == index[v]:
            group = []
            while True:
                w = stack.pop()
                on_stack.discard(w)
                group.append(w)
                if w == v:
                    break
            if len(group) > 1:
                found.append(sorted(group))

    for v in GRAPH:
        if v not in index:
            visit(v)
    return found


def test_no_import_circle_anywhere():
    assert cycles() == []


def test_the_language_imports_nothing_else_of_rqs():
    bad = {name: [m for m in deps if not within(m, ("rqs.tcl",))]
           for name, deps in GRAPH.items() if within(name, ("rqs.tcl",))}
    assert {name: deps for name, deps in bad.items() if deps} == {}


def test_the_library_imports_neither_the_language_nor_the_shell_layers():
    bad = {name: [m for m in deps if within(m, ABOVE_THE_LIBRARY)]
           for name, deps in GRAPH.items() if within(name, LIBRARY)}
    assert {name: deps for name, deps in bad.items() if deps} == {}


def test_every_module_imports_alone():
    # One interpreter; before each import every rqs module is forgotten, so each
    # starts from nothing of rqs (third-party packages stay loaded: they are not ours).
    # Two shortcuts keep this quick: importing any rqs.tcl module first runs
    # rqs/tcl/__init__.py, which loads the interpreter and its command families,
    # so one fresh start covers the whole package; and rqs.tcl stays loaded for
    # the other modules, as it imports nothing of theirs (the test above).
    names = [n for n in MODULES if not n.endswith("__main__")]
    code = (
        "import importlib, sys, traceback\n"
        f"names = {names!r}\n"
        "failed = []\n"
        "def forget(keep_tcl):\n"
        "    for key in [k for k in sys.modules if k == 'rqs' or k.startswith('rqs.')]:\n"
        "        if not (keep_tcl and (key == 'rqs.tcl' or key.startswith('rqs.tcl.'))):\n"
        "            del sys.modules[key]\n"
        "forget(False)\n"
        "for name in sorted(names, key=lambda n: not n.startswith('rqs.tcl')):\n"
        "    if not name.startswith('rqs.tcl'):\n"
        "        forget(True)\n"
        "    try:\n"
        "        importlib.import_module(name)\n"
        "    except Exception:\n"
        "        failed.append(name + ': ' + traceback.format_exc(limit=-1).strip())\n"
        "print('\\n'.join(failed))\n"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                         cwd=ROOT, check=True)
    assert out.stdout.strip() == ""
