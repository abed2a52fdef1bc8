"""The order in which a Tcl hash table lists its keys (Tcl_FirstHashEntry /
Tcl_NextHashEntry over tclHash.c's table), which is the order of `array
names`, `array get` and array searches in tclsh.

A table starts with 4 buckets and grows 4 times when it holds 3 entries per
bucket; a new entry goes to the head of its bucket's chain (hash & mask,
TclHashObjKey's hash); growing moves the chains, bucket by bucket and head
first, to the heads of the new chains.  The keys are replayed in the order
they were added: exact for a table that never lost an entry, and close to it
otherwise (a table that grew and then shrank keeps its size in Tcl)."""

from functools import lru_cache


@lru_cache(maxsize=1 << 16)
def tcl_hash(key):
    """TclHashObjKey: h = h*9 + c over the bytes of Tcl's UTF-8 (32 bits)."""
    h = 0
    for c in key.encode("utf-8", "surrogatepass").replace(b"\0", b"\xc0\x80"):
        h = (h * 9 + c) & 0xFFFFFFFF
    return h


def hash_order(keys):
    """`keys` (in the order they were added) as the table lists them."""
    keys = list(keys)
    if len(keys) < 2:
        return keys
    if len(keys) >= 512:
        return hash_order_large(keys)
    size = 4
    chains = [[] for _ in range(size)]      # each chain with its head last
    for count, key in enumerate(keys, 1):
        h = tcl_hash(key)
        chains[h & (size - 1)].append((h, key))
        if count >= size * 3:
            old, size = chains, size * 4
            chains = [[] for _ in range(size)]
            for chain in old:
                for entry in reversed(chain):
                    chains[entry[0] & (size - 1)].append(entry)
    return [key for chain in chains for _, key in reversed(chain)]


def hash_order_large(keys):
    """hash_order for many keys, vectorised: each entry's place in the end
    follows from its bucket, the growth epoch it was added in and when.  A
    growth reverses every chain, so after K growths a chain holds (head
    first) the entries of epoch K newest first, then of K-2, K-4, ... newest
    first, then of ..., K-3, K-1 oldest first."""
    import numpy as np
    keys = list(keys)
    n = len(keys)
    data = [k.encode("utf-8", "surrogatepass").replace(b"\0", b"\xc0\x80") for k in keys]
    lens = np.fromiter(map(len, data), dtype=np.int64, count=n)
    buf = np.frombuffer(b"".join(data) or b"\0", dtype=np.uint8)
    starts = np.cumsum(lens) - lens
    by_len = np.argsort(-lens, kind="stable")
    slens, sstarts = lens[by_len], starts[by_len]
    h = np.zeros(n, dtype=np.uint32)
    for p in range(int(slens[0]) if n else 0):
        m = int(np.searchsorted(-slens, -p, side="left"))   # keys longer than p
        h[:m] = h[:m] * np.uint32(9) + buf[sstarts[:m] + p]
    hashes = np.empty(n, dtype=np.uint32)
    hashes[by_len] = h
    t = np.arange(1, n + 1)
    epoch = np.zeros(n, dtype=np.int64)
    size, growths = 4, 0
    while n >= size * 3:
        epoch[size * 3:] += 1           # added after the table grew at size*3 entries
        size *= 4
        growths += 1
    bucket = hashes & np.uint32(size - 1)
    d = growths - epoch
    odd = d % 2
    rank = np.where(odd == 1, epoch, d // 2)
    within = np.where(odd == 1, t, -t)
    order = np.lexsort((within, rank, odd, bucket))
    return [keys[i] for i in order]
