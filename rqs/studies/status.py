"""The one-line status of a running study on a terminal.

    study: 37/120 points  slowest stage: reconstruct 2.31 s  about 1m12s left

The estimate of the time left is the mean wall time per point finished in
this run (points reused from an earlier run took none) times the points left.
"""

import time

STAGE_PREFIX = "seconds_"


def _duration(seconds):
    seconds = round(seconds)
    if seconds < 60:
        return f"{seconds}s"
    minutes, seconds = divmod(seconds, 60)
    if minutes < 60:
        return f"{minutes}m{seconds:02d}s"
    hours, minutes = divmod(minutes, 60)
    return f"{hours}h{minutes:02d}m"


class StatusLine:
    def __init__(self, stream, total, done):
        self.stream = stream
        self.total = total
        self.done = done
        self.computed = 0
        self.start = time.monotonic()
        self.slowest = None  # (seconds, stage)
        self.width = 0
        self._show()

    def update(self, row):
        self.done += 1
        self.computed += 1
        for key, value in row.items():
            if (key.startswith(STAGE_PREFIX) and key != STAGE_PREFIX + "total"
                    and isinstance(value, (int, float))
                    and (self.slowest is None or value > self.slowest[0])):
                self.slowest = (value, key[len(STAGE_PREFIX):])
        self._show()

    def _show(self):
        text = f"study: {self.done}/{self.total} points"
        if self.slowest:
            text += f"  slowest stage: {self.slowest[1]} {self.slowest[0]:.2f} s"
        if self.computed:
            per_point = (time.monotonic() - self.start) / self.computed
            text += f"  about {_duration(per_point * (self.total - self.done))} left"
        self.stream.write("\r" + text.ljust(self.width))
        self.stream.flush()
        self.width = len(text)

    def close(self):
        self.stream.write("\n")
        self.stream.flush()
