"""File events: `fileevent channelId readable|writable ?script?` and `chan
event` (cf. tclIO.c), and the poll the event loop (rqs.tcl.cmd_clock's
update and vwait) calls to run them: a channel whose descriptor select()
finds ready, or that holds buffered input or is at end of file, runs its
script at the global level; an error in it is a background error, and the
handler is deleted (as Tcl does).

Event sources beside channels (a listening socket, rqs.tcl.cmd_socket) add
themselves with `add_source`.
"""

import select

from rqs.tcl.channels import channel_table, get_channel
from rqs.tcl.cmd_interp import background_error
from rqs.tcl.cmdargs import wrong_args
from rqs.tcl.errors import TclError
from rqs.tcl.values import join_list, to_str

_ASSOC_KEY = "rqs.tcl.file_events"
EVENTS = ("readable", "writable")


class FileEvents:
    """One interpreter's channel handlers and other sources of file events."""

    def __init__(self):
        self.handlers = {}      # (channel, event) -> script
        self.sources = {}       # key -> (fd, callback(interp))

    def live(self, interp):
        """The handlers whose channel is still open (closed ones are dropped)."""
        open_now = channel_table(interp).channels
        for chan, event in list(self.handlers):
            if open_now.get(chan.name) is not chan:
                del self.handlers[chan, event]
        return self.handlers

    def active(self, interp):
        return bool(self.live(interp) or self.sources)

    def poll(self, interp, timeout):
        """Wait up to `timeout` seconds (None: until one is ready) for a
        handler's channel or a source; run what is ready; how many ran."""
        handlers = self.live(interp)
        reads, writes, ready = [], [], []
        for (chan, event), script in handlers.items():
            fd = _fileno(chan)
            # nothing to wait on, or buffered input a read has not found short (Tcl's rule)
            if fd is None or (event == "readable" and (
                    chan.at_eof or (chan.text and not getattr(chan, "blocked", False)))):
                ready.append((chan, event))
            elif fd is not None:
                (reads if event == "readable" else writes).append(fd)
        for fd, _ in self.sources.values():
            reads.append(fd)
        if ready:
            timeout = 0
        if reads or writes:
            try:
                r, w, _ = select.select(reads, writes, [], timeout)
            except (OSError, ValueError):
                r, w = [], []
        else:
            r, w = [], []
        r, w = set(r), set(w)
        for (chan, event) in list(handlers):
            fd = _fileno(chan)
            if (chan, event) not in ready and fd in (r if event == "readable" else w):
                ready.append((chan, event))
        ran = 0
        for key, (fd, callback) in list(self.sources.items()):
            if fd in r and key in self.sources:
                callback(interp)
                ran += 1
        for chan, event in ready:
            script = self.handlers.get((chan, event))
            if script is None:
                continue        # removed by a handler that ran before it
            try:
                interp.eval_in(script, interp.global_frame)
            except TclError as e:
                # Tcl deletes a handler that fails, lest a buggy one loop forever,
                # before the error is reported
                if self.handlers.get((chan, event)) == script:
                    del self.handlers[chan, event]
                background_error(interp, e)
            ran += 1
        return ran


def _fileno(chan):
    raw = getattr(chan, "raw", None)
    try:
        return raw.fileno() if raw is not None else None
    except (OSError, ValueError, AttributeError):
        return None


def file_events(interp):
    fe = interp.assoc.get(_ASSOC_KEY)
    if fe is None:
        fe = interp.assoc[_ASSOC_KEY] = FileEvents()
    return fe


def add_source(interp, key, fd, callback):
    file_events(interp).sources[key] = (fd, callback)


def remove_source(interp, key):
    file_events(interp).sources.pop(key, None)


def _event(interp, argv, usage, skip):
    args = argv[skip:]
    if len(args) not in (2, 3):
        raise wrong_args(usage)
    chan = get_channel(interp, to_str(args[0]))
    word = to_str(args[1])
    if word not in EVENTS:
        raise TclError(f'bad event name "{word}": must be readable or writable',
                       join_list(["TCL", "LOOKUP", "INDEX", "event name", word]))
    if not (chan.readable if word == "readable" else chan.writable):
        raise TclError(f"channel is not {word}")
    fe = file_events(interp)
    fe.live(interp)
    if len(args) == 2:
        return fe.handlers.get((chan, word), "")
    script = to_str(args[2])
    if script:
        fe.handlers[chan, word] = script
    else:
        fe.handlers.pop((chan, word), None)
    return ""


def cmd_fileevent(interp, argv):
    return _event(interp, argv, "fileevent channelId event ?script?", 1)


def chan_event(interp, argv):
    return _event(interp, argv, "chan event channelId event ?script?", 2)


def cmd_fblocked(interp, argv):
    """fblocked channelId: whether the last input ran out of data (a non-blocking socket)."""
    if len(argv) != 2:
        raise wrong_args("fblocked channelId")
    chan = get_channel(interp, to_str(argv[1]))
    if not chan.readable:
        raise TclError(f'channel "{chan.name}" wasn\'t opened for reading')
    return 1 if getattr(chan, "blocked", False) else 0


COMMANDS = {"fileevent": cmd_fileevent, "fblocked": cmd_fblocked}
