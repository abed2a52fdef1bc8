"""`help`: the RQS commands' synopses, options, results and examples, from one table.

The table is rqs/modules/help_text.py, grouped as Appendix C groups the
commands.  It is the one source of truth for a command's synopsis: the
usage messages of the commands that read it (`usage(name)`), the shell's
completion (`Synopsis`: which handles, files or words fit each argument),
and `help`.  tests/test_shell_help.py checks that every registered RQS
command has an entry whose synopsis is the one its `wrong # args` message
shows.

    help                 the loaded modules and the commands by App. C group
    help COMMAND         synopsis, every option with its default, result, an example
    help HANDLE|KIND     an object's widget subcommands (help vol0, help volume)
    help TCLCOMMAND      the Tcl manual page that documents it
"""

import re
import textwrap
from functools import cache

from rqs.tcl.errors import TclError

WIDGET_KINDS = ("function", "volume", "surface", "raster")


class Entry:
    """One command (or widget subcommand) of the table."""

    def __init__(self, group, header):
        self.group = group
        self.kind = None          # for a widget subcommand: its kind
        self.form = header.startswith("+ ")    # a subcommand form: "glImage get ..."
        if self.form:
            header = header[2:]
        kind = re.match(r"<(\w+)> ", header)
        if kind:
            self.kind, header = kind.group(1), header[kind.end():]
        self.synopsis = header
        words = header.split()
        self.name = " ".join(words[:2]) if self.form else words[0]
        self.text = []          # description lines
        self.options = []       # (spelling, description) in table order
        self.result = ""
        self.example = ""

    @property
    def usage(self):
        """The synopsis after the name: the arguments."""
        return self.synopsis[len(self.name):].strip()

    def render(self, handle=None):
        synopsis = self.synopsis if handle is None else f"{handle} {self.synopsis}"
        lines = [synopsis] + ["    " + t for t in self.text]
        if self.options:
            width = max(len(o) for o, _ in self.options)
            lines += [f"    {o:<{width}}  {d}" for o, d in self.options]
        if self.result:
            lines.append(f"    Result: {self.result}")
        if self.example:
            lines.append(f"    Example: {self.example}")
        return "\n".join(lines)


@cache
def table():
    """(commands {name: Entry}, widgets {kind: [Entry]}, groups [(group, [names])])."""
    from rqs.modules.help_text import TEXT

    commands, widgets, groups = {}, {k: [] for k in WIDGET_KINDS}, []
    entry, group = None, None
    for line in TEXT.splitlines():
        if not line.strip():
            continue
        if line.startswith("== "):
            group = line[3:].strip()
            groups.append((group, []))
        elif not line.startswith(" "):
            entry = Entry(group, line.strip())
            if entry.kind:
                widgets[entry.kind].append(entry)
            else:
                commands[entry.name] = entry
                if not entry.form:
                    groups[-1][1].append(entry.name)
        else:
            body = line.strip()
            m = re.match(r"(-\S+(?: \S.*?)?)\s{2,}(.*)", body)
            if m:
                entry.options.append((m.group(1), m.group(2)))
            elif body.startswith("Result: "):
                entry.result = body[len("Result: "):]
            elif body.startswith("Example: "):
                entry.example = body[len("Example: "):]
            else:
                entry.text.append(body)
    return commands, widgets, groups


def entry(name):
    return table()[0].get(name)


def usage(name):
    """`wrong # args: should be "NAME USAGE"` for a command of the table."""
    return f'wrong # args: should be "{table()[0][name].synopsis}"'


def widget_entry(kind, sub):
    return next((e for e in table()[1].get(kind, ()) if e.name == sub), None)


# --- synopses as completion reads them --------------------------------------------------


def _tokens(text):
    """Top-level words of a synopsis; ?...? and {...} groups stay whole."""
    return re.findall(r"\?[^?]*\?|\{[^}]*\}|\S+", text)


class Synopsis:
    """What a synopsis says of each argument: positional placeholders and options.

    positional  [(placeholder, repeats)]; a placeholder is a word like volumeName
                or a choice "get|put"
    options     {"-name": placeholder or None (a flag)}
    """

    # words that stand for "the options listed below" or for anything
    GENERIC = ("options", "arg ...", "-option value ...")

    def __init__(self, entry):
        self.positional, self.options = [], {}
        words = _tokens(entry.usage)
        i = 0
        while i < len(words):
            word = words[i]
            inner = word[1:-1] if word.startswith("?") and word.endswith("?") else word
            head, _, arg = inner.partition(" ")
            if inner in self.GENERIC:
                pass
            elif head.startswith("-"):
                if not arg and inner == word and i + 1 < len(words) \
                        and not words[i + 1].startswith(("?", "-")):
                    arg, i = words[i + 1], i + 1      # a required pair: -vdf|-raw fileName
                for name in head.split("|"):
                    self.options[name] = arg or None
            else:
                self.positional.append((head, inner.endswith("...")))
            i += 1
        for spelling, _ in entry.options:             # the options listed below it
            name, _, arg = spelling.partition(" ")
            for n in name.split("|"):
                self.options.setdefault(n, arg or None)


def synopsis(name, sub=None, kind=None):
    """The Synopsis of a command, of one of its subcommand forms, or of a widget's."""
    e = widget_entry(kind, sub) if kind else None
    if e is None and sub is not None and not kind:
        e = entry(f"{name} {sub}")
    if e is None and not kind:
        e = entry(name)
    return Synopsis(e) if e is not None else None


# --- the help command -------------------------------------------------------------------


@cache
def tcl_commands():
    from rqs.tcl.interp import Interp

    return frozenset(Interp().command_names())


def widget_kind(interp, name):
    """The widget kind of a handle or raster path, or None."""
    from rqs.modules.registry import registry

    obj = registry(interp).find(name)
    if obj is not None:
        return obj.kind
    if name.startswith(".") and interp.has_command(name):
        return "raster"
    return None


def _modules(interp):
    """[(handle, [commands])] of the loaded modules."""
    from rqs.tcl.values import split_list

    if not interp.has_command("module_info"):
        return []
    out = []
    for item in split_list(interp.eval("module_info")):
        handle, commands = split_list(item)
        out.append((handle, split_list(commands)))
    return out


def overview(interp):
    commands, _, groups = table()
    lines = ["RQS commands, grouped as Appendix C groups them (help COMMAND for one):"]
    for group, names in groups:
        have = [n for n in names if interp.has_command(n)]
        lack = [n for n in names if n not in have]
        if not have and not lack:
            continue
        line = f"  {group}: " + " ".join(have)
        if lack:
            line += ("; " if have else "") + "not loaded: " + " ".join(lack)
        lines.append(line)
    modules = _modules(interp)
    lines.append("Loaded modules: " + ("; ".join(f"{h} ({' '.join(c)})" for h, c in modules)
                                       if modules else "none (load_module march, ...)"))
    lines.append("Object widgets: help HANDLE or help " + "|".join(WIDGET_KINDS) +
                 " lists their subcommands.")
    other = sorted(n for n in interp.command_names()
                   if n not in commands and n not in tcl_commands() and widget_kind(interp, n)
                   is None)
    if other:
        lines.append("Other commands: " + " ".join(other))
    tcl = sorted(n for n in tcl_commands() if interp.has_command(n) and "::" not in n)
    lines.append("Tcl 8.6 commands (help NAME names the manual page): " + " ".join(tcl))
    return "\n".join(textwrap.fill(line, 100, subsequent_indent="      ") for line in lines)


def widget_help(kind, handle=None):
    entries = table()[1][kind]
    label = handle or f"<{kind}>"
    head = f"{label}: the widget command of a {kind} object; subcommands:"
    return "\n".join([head] + [e.render(handle) for e in entries])


def tcl_page(name):
    page = name.split("::")[-1]
    return (f"{name} is a Tcl 8.6 command: its manual page is {page}(n) "
            f"(man {page}, or https://www.tcl.tk/man/tcl8.6/TclCmd/{page}.htm)")


def cmd_help(interp, argv):
    if len(argv) > 2:
        raise TclError(usage("help"))
    if len(argv) == 1:
        return overview(interp)
    name = argv[1]
    kind = widget_kind(interp, name)
    if kind is not None:
        return widget_help(kind, name)
    e = entry(name)
    if e is not None:
        text = [e.render()]
        text += [sub.render() for full, sub in table()[0].items() if full.startswith(name + " ")]
        if name in WIDGET_KINDS:
            text.append(widget_help(name))
        return "\n".join(text)
    if name in WIDGET_KINDS:
        return widget_help(name)
    if name in tcl_commands():
        return tcl_page(name)
    if interp.has_command(name):
        return f'"{name}" has no help entry (a command of a user module?)'
    raise TclError(f'no help for "{name}": not a command, object handle or widget kind '
                   f'(type "help" for the list)')


def install(interp):
    interp.register("help", cmd_help)
