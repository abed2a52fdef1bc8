"""An example rqs plugin: `load_module hello.py` adds the command `hello`.

    rqs> load_module scripts/plugins/hello.py
    module0
    rqs> hello world
    Hello, world!
    rqs> hello -count 2 you
    Hello, you! Hello, you!
"""

from rqs.tcl.errors import TclError
from rqs.tcl.options import INT, parse_options


def hello(interp, argv):
    if len(argv) < 2:
        raise TclError(f'wrong # args: should be "{argv[0]} ?-count n? name"')
    opts = parse_options(argv[:-1], {"-count": INT}, start=1)
    count = opts.get("-count", 1)
    if count < 1:
        raise TclError(f'bad count "{count}": must be at least 1')
    return " ".join([f"Hello, {argv[-1]}!"] * count)


def install(interp):
    interp.register("hello", hello)
