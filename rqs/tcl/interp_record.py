"""What the interp machinery knows about one interpreter (tclInterp.c).

It lives in the interpreter's `assoc` under ASSOC_KEY (`record(interp)`),
created on first use: an interpreter that never meets `interp` pays nothing.
Also the path look-ups and error helpers every part of `interp` shares.
"""

from rqs.tcl.errors import TclError
from rqs.tcl.values import integer_error, join_list, to_int, to_list, to_str

ASSOC_KEY = "rqs.tcl.interp"
STD_CHANNELS = ("stdin", "stdout", "stderr")


class Record:
    """The interp machinery's view of one interpreter."""

    def __init__(self, parent=None, name=""):
        self.parent = parent
        self.name = name
        self.children = {}          # name -> child Interp, in creation order
        self.hidden = {}            # token -> Command
        self.aliases = {}           # token -> Alias (aliases defined in this interp)
        self.targets = set()        # aliases elsewhere whose target is this interp
        self.safe = False
        self.deleted = False
        self.cmd = None             # the child's command in the parent
        self.bgerror = ["::tcl::Bgerror"]
        self.debug_frame = 0
        self.limits = None
        self.running = 0            # evaluations of this interp in progress
        self.cancel = None          # (message, errorcode) of a pending interp cancel


def record(interp):
    rec = interp.assoc.get(ASSOC_KEY)
    if rec is None:
        rec = interp.assoc[ASSOC_KEY] = Record()
    return rec


def tcl_hash_order(keys):
    """The order Tcl's string-keyed hash table iterates `keys` in (inserted in
    this order): tclHash.c's string hash, 4 buckets growing 4x at 3 per bucket."""
    nbuckets, rebuild, mask = 4, 12, 3
    buckets = [[] for _ in range(nbuckets)]

    def index(key):
        h = 0
        for i, b in enumerate(key.encode("utf-8", "surrogatepass")):    # (Tcl's bytes)
            h = b if i == 0 else (h + (h << 3) + b) & 0xFFFFFFFF
        return h & mask
    count = 0
    for key in keys:
        buckets[index(key)].insert(0, key)
        count += 1
        if count >= rebuild:
            old = buckets
            nbuckets *= 4
            rebuild *= 4
            mask = (mask << 2) + 3
            buckets = [[] for _ in range(nbuckets)]
            for chain in old:
                for key2 in chain:
                    buckets[index(key2)].insert(0, key2)
    return [k for chain in buckets for k in chain]


def _path_error(path):
    return TclError(f'could not find interpreter "{path}"',
                    join_list(["TCL", "LOOKUP", "INTERP", path]))


def get_interp(interp, path):
    """The interpreter a path (a list of child names) names from `interp`."""
    s = to_str(path)
    cur = interp
    for word in to_list(path):
        rec = cur.assoc.get(ASSOC_KEY)
        child = rec.children.get(to_str(word)) if rec is not None else None
        if child is None:
            raise _path_error(s)
        cur = child
    return cur


def path_of(interp, ancestor):
    """The path of `interp` seen from `ancestor`, or None if not below it."""
    names = []
    while interp is not ancestor:
        rec = interp.assoc.get(ASSOC_KEY)
        if rec is None or rec.parent is None:
            return None
        names.append(rec.name)
        interp = rec.parent
    return names[::-1]


def _from_child(e, opts=None):
    """An error of a child as its parent receives it (the trace kept, the
    parent's command to be added).  opts: the child's options for it, which
    the parent takes as a return's (TclTransferResult): their order, the
    error stack to go on from, the line."""
    out = TclError(e.message, e.errorcode)
    out.errorinfo = e.errorinfo
    out.logged = False
    if opts is not None:
        out.return_opts = {k: v for k, v in opts.items() if k != "-code" and k != "-level"}
        out.estack = list(to_list(opts["-errorstack"]))
        out.line = e.line
    return out


def _child_error(interp, child, message, code):
    """An error raised by an operation on `child`: as the child reports it,
    transferred to `interp` (so the trace reads 'invoked from within')."""
    e = TclError(message, code)
    if child is not interp:
        e.errorinfo = message
    return e


def _get_int(word):
    try:
        return to_int(word)
    except TclError:
        raise integer_error(word) from None


def _unsafe(message):
    return TclError(message, "TCL OPERATION INTERP UNSAFE")
