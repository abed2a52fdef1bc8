"""The one progress protocol of the library.

Every long operation (sampling a function, reading a large file, an algorithm, a
metric, a study) takes an optional ``progress`` argument: a callable
``progress(done, total)`` called with the work done so far and the total, in the
operation's own units (slices, samples, points). It must be cheap and must not
raise; it is called at most a few hundred times per operation. ``None`` means
silence. The shell turns it into a status line on stderr; a study into its
progress bar.
"""

from typing import Optional, Protocol


class Progress(Protocol):
    def __call__(self, done: int, total: int, /) -> None: ...


def report(progress: Optional[Progress], done: int, total: int) -> None:
    """Call ``progress`` if there is one."""
    if progress is not None:
        progress(done, total)
