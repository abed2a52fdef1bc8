"""load_module and unload_module: plugins loaded at run time (design note 3).

A plugin is a Python file with an init function (by default `install`) that
receives the interpreter and registers commands with `interp.register`.
load_module records every command the init function registers, so that
unload_module removes exactly those.  FILE may be

  - a built-in name: `march`, or the dissertation's spelling `march.so`
    (init `InstallMarch`), or `rqs.so` (init `InstallRQS`, all metrics);
  - a bare file name found in one of the ABSOLUTE directories of
    RQS_MODULE_PATH (colon-separated, the role LD_LIBRARY_PATH plays in
    Sec. 5.2.2); relative entries are ignored, so what runs never depends on
    the current directory;
  - a path to a Python file (`./plugin.py`, `/opt/rqs/plugin.py`).

Only what the user named runs: a bare name is never looked up in the
current directory (a stray `gsap.py` there is not a module).
"""

import importlib
import importlib.util
import os
import sys

from rqs.modules import BUILTIN
from rqs.modules.registration import translated
from rqs.tcl.errors import TclError

ASSOC_KEY = "rqs.modules"


class LoadedModule:
    def __init__(self, handle, key, commands, modules):
        self.handle = handle
        self.key = key  # what identifies the same module loaded twice
        self.commands = commands
        self.modules = modules


class ModuleTable:
    def __init__(self):
        self.by_handle = {}
        self.by_key = {}
        self.count = 0


def _table(interp):
    table = interp.assoc.get(ASSOC_KEY)
    if table is None:
        table = interp.assoc[ASSOC_KEY] = ModuleTable()
    return table


_BUILTIN_DIR = os.path.dirname(os.path.abspath(__file__))


def _builtin_name(filename):
    """The BUILTIN name a load_module argument stands for, or None.

    A path to one of the built-in plugin files counts too, so the same
    plugin is never loaded twice under two handles.
    """
    if _is_path(filename):
        path = os.path.abspath(filename)
        stem = os.path.splitext(os.path.basename(path))[0]
        if os.path.dirname(path) == _BUILTIN_DIR and BUILTIN.get(stem, ((),))[0] == (stem,):
            return stem
        return None
    stem = filename[:-3] if filename.endswith(".so") else filename
    return stem if stem in BUILTIN else None


def _is_path(filename):
    return os.sep in filename or (os.altsep is not None and os.altsep in filename)


def _find_file(filename):
    """The path of a plugin file: a path as given, a bare name on RQS_MODULE_PATH."""
    if _is_path(filename):
        if os.path.isfile(filename):
            return os.path.abspath(filename)
        if os.path.isdir(filename):
            raise TclError(f'couldn\'t load module "{filename}": illegal operation on a directory')
        raise TclError(f'couldn\'t load module "{filename}": no such file')
    candidates = [filename] if filename.endswith(".py") else [filename, filename + ".py"]
    if filename.endswith(".so"):
        candidates.append(filename[:-3] + ".py")
    ignored = []
    for directory in os.environ.get("RQS_MODULE_PATH", "").split(os.pathsep):
        if not directory:
            continue
        if not os.path.isabs(directory):
            ignored.append(directory)
            continue
        for name in candidates:
            path = os.path.join(directory, name)
            if os.path.isfile(path):
                return path
    note = ""
    if ignored:
        note = f"; relative RQS_MODULE_PATH entries are ignored: {', '.join(ignored)}"
    hint = f"; a file here is loaded by its path: ./{filename}" if os.path.isfile(filename) else ""
    raise TclError(
        f'couldn\'t load module "{filename}": not a built-in module and not found '
        f"on RQS_MODULE_PATH (built-ins: {', '.join(sorted(BUILTIN))}){note}{hint}"
    )


def _import_file(path, serial):
    name = f"rqs_plugin_{serial}_{os.path.splitext(os.path.basename(path))[0]}"
    spec = importlib.util.spec_from_file_location(name, path)
    if spec is None or spec.loader is None:
        raise TclError(f'couldn\'t load module "{path}": not a Python file')
    module = importlib.util.module_from_spec(spec)
    try:
        spec.loader.exec_module(module)
    except Exception as exc:  # the plugin's own bug: report it, keep the shell
        raise TclError(
            f'couldn\'t load module "{path}": {type(exc).__name__}: {exc}'
        ) from exc
    return module


def _check_builtin_init(filename, builtin, init):
    dissertation_init = BUILTIN[builtin][1]
    if init not in (None, "install", dissertation_init):
        raise TclError(
            f'module "{filename}" has no init function "{init}": '
            f"use {dissertation_init} or leave it out"
        )


def _init_functions(filename, init):
    """[(python module, init callable)] for a load_module request."""
    builtin = _builtin_name(filename)
    if builtin is not None:
        _check_builtin_init(filename, builtin, init)
        result = []
        for name in BUILTIN[builtin][0]:
            module = importlib.import_module(f"rqs.modules.{name}")
            result.append((module, module.install))
        return _builtin_key(builtin), result
    path = _find_file(filename)
    module = _import_file(path, len(sys.modules))
    name = init or "install"
    func = getattr(module, name, None)
    if not callable(func):
        raise TclError(f'module "{filename}" has no init function "{name}"')
    return ("file", path), [(module, func)]


def _builtin_key(builtin):
    # Names that install the same plugin files (pdp, pdpImage) are one module.
    return ("builtin", BUILTIN[builtin][0])


def _already_loaded_key(filename):
    builtin = _builtin_name(filename)
    if builtin is not None:
        return _builtin_key(builtin)
    try:
        return ("file", _find_file(filename))
    except TclError:
        return None


def load_module(interp, filename, init=None):
    """Load a plugin and return its handle (`module0`, `module1`, ...)."""
    if interp.assoc.get("rqs.safe") is not None and _builtin_name(filename) is None:
        # an untrusted script (rqs --safe, rqs.sandbox) runs no code of its choosing
        raise TclError(f'couldn\'t load module "{filename}": a safe interpreter loads '
                       "built-in modules only")
    table = _table(interp)
    key = _already_loaded_key(filename)
    loaded = table.by_key.get(key)
    if loaded is not None:
        builtin = _builtin_name(filename)
        if builtin is not None:
            _check_builtin_init(filename, builtin, init)
        elif init and not callable(getattr(loaded.modules[0], init, None)):
            raise TclError(f'module "{filename}" has no init function "{init}"')
        return loaded.handle
    key, inits = _init_functions(filename, init)

    registered = []
    original_register = interp.register

    def recording_register(name, func):
        # A plugin's library calls raise rqs.errors; the user sees Tcl errors.
        original_register(name, translated(func))
        if name not in registered:
            registered.append(name)

    interp.register = recording_register
    try:
        for _module, func in inits:
            func(interp)
    except Exception as exc:
        # Leave no half-registered commands behind.
        for name in registered:
            if interp.has_command(name):
                interp.unregister(name)
        if isinstance(exc, TclError):
            raise TclError(f'couldn\'t load module "{filename}": {exc.message}') from exc
        raise TclError(
            f'couldn\'t load module "{filename}": init failed: {type(exc).__name__}: {exc}'
        ) from exc
    finally:
        del interp.register  # back to the class's method

    handle = f"module{table.count}"
    table.count += 1
    loaded = LoadedModule(handle, key, registered, [module for module, _ in inits])
    table.by_handle[handle] = loaded
    table.by_key[key] = loaded
    return handle


def unload_module(interp, handle):
    """Remove every command the module registered; objects it made stay."""
    table = _table(interp)
    loaded = table.by_handle.pop(handle, None)
    if loaded is None:
        known = ", ".join(table.by_handle) or "none loaded"
        raise TclError(f'unknown module "{handle}" (loaded: {known})')
    del table.by_key[loaded.key]
    for name in loaded.commands:
        if interp.has_command(name):
            interp.unregister(name)
    return ""


def cmd_load_module(interp, argv):
    if len(argv) not in (2, 3):
        raise TclError(f'wrong # args: should be "{argv[0]} fileName ?initFunction?"')
    return load_module(interp, argv[1], argv[2] if len(argv) == 3 else None)


def cmd_unload_module(interp, argv):
    if len(argv) != 2:
        raise TclError(f'wrong # args: should be "{argv[0]} moduleHandle"')
    return unload_module(interp, argv[1])


def cmd_info_modules(interp, argv):
    """module_info: {handle commands} for each loaded module."""
    if len(argv) != 1:
        raise TclError(f'wrong # args: should be "{argv[0]}"')
    from rqs.tcl.values import join_list

    table = _table(interp)
    return join_list(
        [join_list([h, join_list(m.commands)]) for h, m in table.by_handle.items()]
    )


def install(interp):
    interp.register("load_module", cmd_load_module)
    interp.register("unload_module", cmd_unload_module)
    interp.register("module_info", cmd_info_modules)
