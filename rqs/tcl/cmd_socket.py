"""The `socket` command (cf. tclUnixSock.c): TCP client channels and
servers.

    socket ?-myaddr addr? ?-myport myport? ?-async? host port
    socket -server command ?-myaddr addr? port

A client socket is a file channel on the connection (default -translation
{auto crlf}, as tclsh's) with the read-only options -peername and
-sockname; with -blocking 0 a read takes what has come and `gets` of a
partial line returns -1 (not at end of file), as Tcl's.  A server listens
on the event loop (rqs.tcl.chan_events): each connection becomes a channel
and `command channel address port` runs at the global level.  -async
connects at once (a loopback connection does not wait anyway).
"""

import select
import socket

import rqs.tcl.chan_events as chan_events
from rqs.tcl.channels import (_DATA_LF, Channel, FileChannel, channel_table, posix_errorcode,
                              posix_message)
from rqs.tcl.cmd_interp import background_error
from rqs.tcl.cmdargs import get_index
from rqs.tcl.errors import TclError
from rqs.tcl.values import make_list, to_c_int, to_str

USAGE = ('wrong # args: should be "socket ?-myaddr addr? ?-myport myport? ?-async? host port" '
         'or "socket -server command ?-myaddr addr? port"')
OPTIONS = ["-async", "-myaddr", "-myport", "-server"]


class _WouldBlock(Exception):
    """A non-blocking channel has no input now."""


def _address(addr):
    """Tcl's {address hostname port} of a socket address."""
    host, port = addr[0], addr[1]
    try:
        name = socket.getnameinfo((host, port), socket.NI_NAMEREQD)[0]
    except OSError:
        name = host
    return make_list([host, name, port])


def _name(obj):
    return f"sock{id(obj):x}"


class SocketChannel(FileChannel):
    """A connected TCP socket."""

    def __init__(self, sock):
        self.peer, self.local = sock.getpeername(), sock.getsockname()
        super().__init__(_name(self), sock.detach(), True, True, "")
        self.out_translation = "crlf"
        self.blocked = False

    def extra_options(self):
        return {"-peername": _address(self.peer), "-sockname": _address(self.local)}

    def _fill(self):
        if not self.blocking:
            ready, _, _ = select.select([self.raw.fileno()], [], [], 0)
            if not ready:
                self.blocked = True
                raise _WouldBlock
        self.blocked = False
        return super()._fill()

    def gets(self):
        try:
            return super().gets()
        except _WouldBlock:
            return None

    def read(self, count=None):
        if self.blocking:
            return super().read(count)
        self._check_readable()
        try:
            while count is None or len(self.text) < count:
                if not self._fill():
                    self.at_eof = True
                    break
        except _WouldBlock:
            pass
        n = len(self.text) if count is None else min(count, len(self.text))
        data, self.text = self.text[:n], self.text[n:]
        return data.replace(_DATA_LF, "\n")


class ServerChannel(Channel):
    """A listening socket: neither readable nor writable; closing it stops
    the listening."""

    def __init__(self, interp, sock, command):
        super().__init__(_name(self), False, False)
        self.sock, self.command, self.interp = sock, command, interp
        chan_events.add_source(interp, self, sock.fileno(), self._accept)

    def extra_options(self):
        return {"-sockname": _address(self.sock.getsockname())}

    def _accept(self, interp):
        try:
            conn, addr = self.sock.accept()
        except OSError:
            return
        chan = SocketChannel(conn)
        channel_table(interp).add(chan)
        script = to_str(self.command) + " " + to_str(make_list([chan.name, addr[0], addr[1]]))
        try:
            interp.eval_in(script, interp.global_frame)
        except TclError as e:
            background_error(interp, e)

    def _write_text(self, s):
        raise TclError(f'channel "{self.name}" wasn\'t opened for writing')

    def _fill(self):
        return False

    def close(self):
        chan_events.remove_source(self.interp, self)
        self.sock.close()


def _port(word):
    """A port number as TclSockGetPort reads it."""
    port = to_c_int(word)
    if port > 0xFFFF:
        raise TclError("couldn't open socket: port number too high")
    if port < 0:
        raise TclError(f'expected integer but got "{to_str(word)}"', "TCL VALUE INTEGER")
    return port


def _open_error(e):
    if isinstance(e, socket.gaierror):      # a name not found: Tcl's errorCode NONE
        return TclError(f"couldn't open socket: {e.strerror}")
    return TclError(f"couldn't open socket: {posix_message(e)}", posix_errorcode(e))


def _listen(myaddr, port):
    """A listening TCP socket (Python's create_server rewords its errors)."""
    family, kind, proto, _, address = socket.getaddrinfo(
        myaddr or None, port, socket.AF_INET if not myaddr else socket.AF_UNSPEC,
        socket.SOCK_STREAM, 0, socket.AI_PASSIVE)[0]
    sock = socket.socket(family, kind, proto)
    try:
        sock.setsockopt(socket.SOL_SOCKET, socket.SO_REUSEADDR, 1)   # as Tcl does
        sock.bind(address)
        sock.listen(socket.SOMAXCONN)
    except OSError:
        sock.close()
        raise
    return sock


def cmd_socket(interp, argv):
    args = list(argv[1:])
    opts = {}
    i = 0
    while i < len(args) and to_str(args[i]).startswith("-"):
        opt = get_index(to_str(args[i]), OPTIONS, "option")
        if opt == "-async":
            opts[opt] = True
            i += 1
            continue
        if i + 1 >= len(args):
            raise TclError(f"no argument given for {opt} option")
        opts[opt] = args[i + 1]
        i += 2
    rest = args[i:]
    server = "-server" in opts
    if server and "-async" in opts:
        raise TclError("cannot set -async option for server sockets")
    if server and "-myport" in opts:
        raise TclError("option -myport is not valid for servers")
    if len(rest) != (1 if server else 2):
        raise TclError(USAGE, "TCL WRONGARGS")
    myaddr = to_str(opts["-myaddr"]) if "-myaddr" in opts else ""
    table = channel_table(interp)
    if server:
        port = _port(rest[0])
        try:
            sock = _listen(myaddr, port)
        except OSError as e:
            raise _open_error(e) from None
        return table.add(ServerChannel(interp, sock, opts["-server"]))
    host, port = to_str(rest[0]), _port(rest[1])
    myport = _port(opts["-myport"]) if "-myport" in opts else 0
    try:
        sock = socket.create_connection((host, port), None,
                                        (myaddr, myport) if myaddr or myport else None)
    except OSError as e:
        raise _open_error(e) from None
    return table.add(SocketChannel(sock))


COMMANDS = {"socket": cmd_socket}
