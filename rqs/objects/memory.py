"""How much memory this process may still allocate, for size checks made
before allocating (a volume's samples, a whole file read at once).

The machine's MemAvailable is not the whole answer: a process limited by
RLIMIT_AS (`ulimit -v`, a batch system, a fuzzer's sandbox) gets MemoryError
long before, so the room left under that limit counts too.
"""

import os
import resource


def available_memory():
    """Bytes of memory available to allocate, or None if unknown."""
    avail = _machine_available()
    room = _address_space_room()
    if room is not None:
        avail = room if avail is None else min(avail, room)
    return avail


def _machine_available():
    try:
        with open("/proc/meminfo") as f:
            for line in f:
                if line.startswith("MemAvailable:"):
                    return int(line.split()[1]) * 1024
    except OSError:
        pass
    try:
        return os.sysconf("SC_AVPHYS_PAGES") * os.sysconf("SC_PAGE_SIZE")
    except (ValueError, OSError, AttributeError):
        return None


def _address_space_room():
    """Bytes left under RLIMIT_AS (the soft limit), or None if unlimited or unknown."""
    try:
        limit = resource.getrlimit(resource.RLIMIT_AS)[0]
    except (OSError, ValueError):
        return None
    if limit == resource.RLIM_INFINITY:
        return None
    try:
        with open("/proc/self/statm") as f:
            used = int(f.read().split()[0]) * os.sysconf("SC_PAGE_SIZE")
    except (OSError, ValueError, IndexError):
        return None
    return max(0, limit - used)
