"""`chan pipe`: an operating-system pipe as two channels, {readChannel
writeChannel}, as tclsh makes them (TclChanPipe): file channels on the
pipe's two descriptors, whose other options are a file's.
"""

import os

from rqs.tcl.channels import FileChannel, channel_table, posix_errorcode, posix_message
from rqs.tcl.cmdargs import wrong_args
from rqs.tcl.errors import TclError
from rqs.tcl.values import make_list


def chan_pipe(interp, argv):
    if len(argv) != 2:
        raise wrong_args("chan pipe ")      # (sic: tclsh's usage ends in a space)
    try:
        rfd, wfd = os.pipe()
    except OSError as e:
        raise TclError(f"can't create pipe: {posix_message(e)}", posix_errorcode(e)) from None
    table = channel_table(interp)
    names = []
    for fd, readable in ((rfd, True), (wfd, False)):
        chan = FileChannel(table.new_name(), fd, readable, not readable, "")
        names.append(table.add(chan))
    return make_list(names)
