"""Packages whose names load their modules on first use (`import rqs` stays cheap).

    __getattr__, __dir__ = lazy_exports(__name__, {"march": "rqs.algorithms.marching_cubes"})

in a package's __init__ makes `package.march` import that module the first
time it is asked for, and then keeps the name in the package, so numpy and
friends load only when something needs them.  A subpackage or module of the
package loads the same way (`rqs.objects.formats.read_volume` after a plain
`import rqs`, as Python does once something has imported it).
"""

import importlib
import importlib.util
import sys


def lazy_exports(package, exports):
    """Module-level __getattr__ and __dir__ for `package`, exporting {name: module}."""
    namespace = sys.modules[package].__dict__

    def __getattr__(name):
        module = exports.get(name)
        if module is None:
            if name.startswith("_") or importlib.util.find_spec(f"{package}.{name}") is None:
                raise AttributeError(f"module {package!r} has no attribute {name!r}")
            return importlib.import_module(f"{package}.{name}")   # binds itself in package
        value = getattr(importlib.import_module(module), name)
        namespace[name] = value  # later look-ups skip this function
        return value

    def __dir__():
        return sorted(set(namespace) | set(exports))

    return __getattr__, __dir__
