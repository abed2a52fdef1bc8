"""Tab completion at the rqs> prompt that knows what comes next.

What a word can be is read from the command's synopsis in the help table
(rqs.modules.help), the one source the usage messages and `help` use:

  first word            commands, object handles, raster paths
  after a handle        its widget subcommands (`sph0 con<TAB>` -> configure),
                        then that subcommand's options (`vol0 write -<TAB>`)
  a command's argument  handles of the kind its synopsis names (volumeName:
                        volumes, surfaceName/meshName/splineName: surfaces,
                        functionName: functions, and volumes where a
                        reference is meant, objectName: any), file names for
                        fileName, the words of a choice (get|put, ply|obj|stl),
                        module handles for moduleHandle
  "-..."                the options of the command, or of its subcommand form
                        (`glImage get -<TAB>`), not yet given
  after an option       what its argument is, as above
  "$..."                variables

Nothing here imports numpy: the completer runs at every Tab.
"""

import os
import re

from rqs.tcl.errors import TclError

PROBE = "?"   # no subcommand starts with it, so `handle ?` lists them in its error


def split_words(text):
    """The words of the command being typed at the end of `text` (a line up to the cursor):
    after the last unclosed `[` or the last `;`/newline; braces and quotes group."""
    start, stack, depth, quoted = 0, [], 0, False
    for i, ch in enumerate(text):
        if ch == "\\":
            continue
        if quoted:
            quoted = ch != '"'
        elif ch == "{":
            depth += 1
        elif ch == "}":
            depth = max(0, depth - 1)
        elif depth:
            continue
        elif ch == '"':
            quoted = True
        elif ch == "[":
            stack.append(start)
            start = i + 1
        elif ch == "]" and stack:
            start = stack.pop()
        elif ch in ";\n":
            start = i + 1
    return re.findall(r'\{[^}]*\}?|"[^"]*"?|\S+', text[start:])


class Completer:
    """readline's completer: complete(text, state) over candidates(line, begidx, text)."""

    def __init__(self, interp):
        self.interp = interp
        self.matches = []
        self._subcommands = {}

    # --- what the session holds ----------------------------------------------------

    def objects(self):
        from rqs.modules.registry import registry

        return registry(self.interp).objects

    def rasters(self):
        from rqs.gl.session import session

        return list(session(self.interp).rasters)

    def handles(self, *kinds):
        """Handles of objects of these kinds (function, volume, surface, mesh, spline)."""
        out = []
        for handle, obj in self.objects().items():
            kind = obj.kind
            if kind == "surface" and ("mesh" in kinds or "spline" in kinds):
                kind = obj.name
            if not kinds or kind in kinds:
                out.append(handle)
        return out

    def widget_kind(self, word):
        obj = self.objects().get(word)
        if obj is not None:
            return obj.kind
        return "raster" if word in self.rasters() else None

    def subcommands(self, handle, kind):
        """A widget's subcommands, from the list its error for a bad one gives."""
        key = (kind, type(self.objects().get(handle)).__name__)
        if key not in self._subcommands:
            names = []
            try:
                self.interp.eval(f"{handle} {{{PROBE}}}")
            except TclError as err:
                m = re.search(r"must be (.*)$", err.message)
                if m:
                    names = re.split(r",\s*(?:or\s+)?|\s+or\s+", m.group(1))
            self._subcommands[key] = [n.strip() for n in names if n.strip()]
        return self._subcommands[key]

    def modules(self):
        from rqs.tcl.values import split_list

        if not self.interp.has_command("module_info"):
            return []
        return [split_list(item)[0] for item in split_list(self.interp.eval("module_info"))]

    # --- values of a placeholder ---------------------------------------------------

    def values(self, placeholder, command, text):
        """Completions for one argument the synopsis calls `placeholder`."""
        if "|" in placeholder and not placeholder.startswith("-"):
            return placeholder.strip("{}").split("|")
        if placeholder == "volumeName":
            return self.handles("volume")
        if placeholder == "surfaceName":
            return self.handles("surface")
        if placeholder == "meshName":
            return self.handles("mesh")
        if placeholder == "splineName":
            return self.handles("spline")
        if placeholder == "functionName":
            # a metric's (or snapshot's) reference may be a volume; volume -function may not
            return self.handles("function") if command == "volume" else \
                self.handles("function", "volume")
        if placeholder == "objectName":
            return self.handles()
        if placeholder == "moduleHandle":
            return self.modules()
        if placeholder == "pathName" and command == "destroy":
            return self.rasters()
        if placeholder == "colormap" and command != "glAddColors":
            return ["rqs", "viridis", "cividis", "coolwarm"]
        if placeholder == "command" and command == "help":
            from rqs.modules.help import WIDGET_KINDS

            return self.interp.command_names() + list(WIDGET_KINDS)
        if placeholder == "fileName":
            names = files(text)
            if command == "load_module":
                from rqs.modules import BUILTIN

                names += sorted(BUILTIN)
            return names
        return []

    # --- arguments against a synopsis ------------------------------------------------

    def arguments(self, syn, command, args, text):
        """Completions of the word after `args`, the arguments typed so far."""
        expect, count = None, 0
        for word in args:
            if expect is not None:
                expect = None
                continue
            option = _option(word, syn.options)
            if option is not None:
                expect = syn.options[option]
                continue
            count += 1
        if expect is not None:
            return self.values(expect, command, text)
        options = [o for o in syn.options if o not in args]
        if text.startswith("-"):
            return options
        slots = syn.positional
        for i, (placeholder, repeats) in enumerate(slots):
            if repeats:
                following = slots[i + 1][0] if i + 1 < len(slots) else None
                out = self.values(placeholder, command, text)
                return out + (self.values(following, command, text) if following else [])
            if count == 0:
                return self.values(placeholder, command, text)
            count -= 1
        return options

    def candidates(self, line, begidx, text):
        if text.startswith("$"):
            names = self.interp.eval("info vars").split()
            return ["$" + n for n in names if n.startswith(text[1:])]
        words = split_words(line[:begidx])
        if not words:
            return self.interp.command_names()
        from rqs.modules import help

        command, args = words[0], words[1:]
        kind = self.widget_kind(command)
        if kind is not None:
            subs = self.subcommands(command, kind)
            if not args:
                return subs
            sub = _option("-" + args[0], ["-" + s for s in subs])   # exact or unique prefix
            if sub == "-configure" and len(args) % 2 == 1:   # its options, from its query
                from rqs.tcl.values import split_list

                return [split_list(pair)[0] for pair in
                        split_list(self.interp.eval(f"{command} configure"))]
            syn = help.synopsis(None, sub[1:], kind) if sub else None
            return self.arguments(syn, command, args[1:], text) if syn else []
        syn = help.synopsis(command, args[0]) if args else None
        if syn is not None and help.entry(f"{command} {args[0]}") is not None:
            return self.arguments(syn, command, args[1:], text)
        syn = help.synopsis(command)
        if syn is not None:
            return self.arguments(syn, command, args, text)
        return self.handles() + files(text)     # a Tcl command: objects or files

    def complete(self, text, state):
        if state == 0:
            import readline

            # (an exception here is dropped by readline: the Tab just offers nothing)
            found = self.candidates(readline.get_line_buffer(), readline.get_begidx(), text)
            # Python's readline appends nothing after a unique match: the space is ours
            # (none after a directory, whose names go on)
            self.matches = sorted({c if c.endswith("/") else c + " "
                                   for c in found if c.startswith(text)})
        return self.matches[state] if state < len(self.matches) else None


def _option(word, options):
    """The option `word` names (exactly or by a unique prefix), or None."""
    if not word.startswith("-") or len(word) < 2:
        return None
    if word in options:
        return word
    found = [o for o in options if o.startswith(word)]
    return found[0] if len(found) == 1 else None


def files(text):
    """File names that complete `text`; directories end with /."""
    head, tail = os.path.split(text)
    where = os.path.expanduser(head) or "."
    try:
        names = os.listdir(where)
    except OSError:
        return []
    out = []
    for name in names:
        if name.startswith(tail) and (tail.startswith(".") or not name.startswith(".")):
            path = os.path.join(head, name)
            out.append(path + "/" if os.path.isdir(os.path.join(where, name)) else path)
    return out
