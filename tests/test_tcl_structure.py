"""The layering of rqs.tcl (docs/tcl.md, "How it works"): the package imports
nothing else of rqs, its imports (module-level and inside functions) form no
circle, and no command module imports the interpreter."""

import ast
from pathlib import Path

import pytest

PACKAGE = Path(__file__).resolve().parent.parent / "rqs" / "tcl"
MODULES = sorted(p.stem for p in PACKAGE.glob("*.py") if p.stem != "__init__")
assert MODULES, PACKAGE


def _imports(module):
    """The rqs modules `module` imports anywhere in its text (dotted names)."""
    tree = ast.parse((PACKAGE / f"{module}.py").read_text())
    found = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            found.update(a.name for a in node.names if a.name.split(".")[0] == "rqs")
        elif isinstance(node, ast.ImportFrom):
            base = node.module or ""
            if node.level:
                base = "rqs.tcl" + ("." + base if base else "")
            if base.split(".")[0] != "rqs":
                continue
            if base == "rqs.tcl":
                found.update(f"rqs.tcl.{a.name}" for a in node.names)
            else:
                found.add(base)
    return found


def test_imports_nothing_else_of_rqs():
    outside = {m: sorted(i for i in _imports(m) if not i.startswith("rqs.tcl"))
               for m in MODULES}
    assert {m: i for m, i in outside.items() if i} == {}


def test_imports_form_no_circle():
    graph = {m: {i.split(".")[2] for i in _imports(m) if i.count(".") >= 2} - {m}
             for m in MODULES}
    done, path = set(), []

    def visit(m):
        if m in path:
            pytest.fail("import circle: " + " -> ".join(path[path.index(m):] + [m]))
        if m in done:
            return
        path.append(m)
        for d in sorted(graph.get(m, ())):
            visit(d)
        path.pop()
        done.add(m)

    for m in MODULES:
        visit(m)


def test_command_modules_get_the_interpreter_passed_in():
    commands = [m for m in MODULES if m.startswith(("cmd_", "compile_"))]
    assert commands
    assert [m for m in commands if "rqs.tcl.interp" in _imports(m)] == []
