"""The on-screen window of a glRaster, under a private Xvfb server.

The interactive shell runs in a pseudo-terminal with DISPLAY set to an Xvfb
server started here; `xwd -root` screenshots (read by the small XWD reader
below) show whether the window is there and holds the raster's pixels, is
repainted by the input hook while the prompt waits (after a covering window
goes away, after Ctrl-C), follows a resize, goes away with `destroy`, and
shows a double-buffered raster's front buffer.  A batch run with the same
display shows no window at all (design note 13).

Needs the Debian packages xvfb and x11-apps (xwd, xlogo); skipped without them.
"""

import os
import shutil
import struct
import subprocess
import sys
import time

import numpy as np
import pytest

pexpect = pytest.importorskip("pexpect")
pytest.importorskip("glfw")

if not (shutil.which("Xvfb") and shutil.which("xwd")):
    pytest.skip("needs Xvfb and xwd (apt-get install xvfb x11-apps)", allow_module_level=True)

PROMPT = "rqs> "
ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
W, H = 200, 150


# --- the X server and screenshots ------------------------------------------------------


@pytest.fixture(scope="module")
def display():
    """A private Xvfb on a free display number (-displayfd); killed at the end."""
    read_end, write_end = os.pipe()
    server = subprocess.Popen(
        ["Xvfb", "-displayfd", str(write_end), "-screen", "0", "640x480x24",
         "-br", "-nolisten", "tcp"],
        pass_fds=(write_end,), stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    os.close(write_end)
    number = b""
    deadline = time.monotonic() + 10
    with os.fdopen(read_end, "rb", buffering=0) as pipe:
        while not number.endswith(b"\n") and time.monotonic() < deadline:
            chunk = pipe.read(16)
            if not chunk:
                break
            number += chunk
    if not number.strip().isdigit():
        server.kill()
        server.wait()
        pytest.skip("Xvfb did not start")
    try:
        yield f":{int(number)}"
    finally:
        server.terminate()
        try:
            server.wait(timeout=5)
        except subprocess.TimeoutExpired:
            server.kill()
            server.wait()


def read_xwd(data):
    """An XWD dump (as `xwd` writes it) as an (h, w, 3) uint8 array, top row first."""
    fields = struct.unpack(">25I", data[:100])
    (header_size, _version, pixmap_format, _depth, width, height, _xoffset, byte_order,
     _unit, _bit_order, _pad, bits_per_pixel, bytes_per_line, _visual_class,
     red_mask, green_mask, blue_mask, _bits_rgb, _entries, ncolors) = fields[:20]
    assert pixmap_format == 2 and bits_per_pixel in (24, 32), "expects a true-colour ZPixmap"
    start = header_size + 12 * ncolors
    size = bits_per_pixel // 8
    rows = np.frombuffer(data, np.uint8, count=height * bytes_per_line, offset=start)
    raw = rows.reshape(height, bytes_per_line)[:, :width * size].reshape(height, width, size)
    raw = raw.astype(np.uint32)
    order = range(size) if byte_order == 0 else range(size - 1, -1, -1)   # LSBFirst: byte 0 low
    pixels = sum(raw[..., i] << (8 * k) for k, i in enumerate(order))
    out = np.empty((height, width, 3), np.uint8)
    for channel, mask in enumerate((red_mask, green_mask, blue_mask)):
        shift = (mask & -mask).bit_length() - 1
        out[..., channel] = (pixels & mask) >> shift
    return out


def screenshot(display):
    dump = subprocess.run(["xwd", "-root", "-silent", "-display", display],
                          capture_output=True, check=True, timeout=10).stdout
    return read_xwd(dump)


def colour_box(shot, colour):
    """(x0, y0, x1, y1) bounding the pixels of exactly `colour`, or None."""
    mask = np.all(shot == np.array(colour, np.uint8), axis=2)
    if not mask.any():
        return None
    ys, xs = np.nonzero(mask)
    return xs.min(), ys.min(), xs.max() + 1, ys.max() + 1


def wait_for(display, check, timeout=6.0):
    """Screenshots until `check(shot)` holds; the last one is returned either way."""
    deadline = time.monotonic() + timeout
    while True:
        shot = screenshot(display)
        if check(shot) or time.monotonic() > deadline:
            return shot
        time.sleep(0.05)


def solid(shot, box, colour):
    x0, y0, x1, y1 = box
    return bool(np.all(shot[y0:y1, x0:x1] == np.array(colour, np.uint8)))


# --- the shell ----------------------------------------------------------------------------


def spawn(display, home, args=()):
    env = dict(os.environ, DISPLAY=display, HOME=str(home), TERM="dumb",
               PYTHONPATH=ROOT + os.pathsep + os.environ.get("PYTHONPATH", ""))
    for name in ("RQS_NO_WINDOW", "RQS_HISTORY", "WAYLAND_DISPLAY"):
        env.pop(name, None)
    return pexpect.spawn(sys.executable, ["-m", "rqs", *args], env=env, cwd=ROOT,
                         encoding="utf-8", timeout=30, dimensions=(24, 200))


def send(child, line):
    child.sendline(line)
    child.expect_exact(PROMPT)
    return child.before.replace("\r\n", "\n").split("\n", 1)[-1]


def test_window_shows_the_raster_and_stays_responsive(display, tmp_path):
    child = spawn(display, tmp_path)
    transcript = []
    child.logfile_read = _Collect(transcript)
    child.expect_exact(PROMPT)
    try:
        assert send(child, f"glRaster .r -width {W} -height {H}").strip() == ".r"
        send(child, "glClearColor -color {1 0 0 1}")
        red = (255, 0, 0)
        shot = wait_for(display, lambda s: colour_box(s, red) is not None
                        and solid(s, colour_box(s, red), red)
                        and _size(colour_box(s, red)) == (W, H))
        box = colour_box(shot, red)
        assert box is not None and _size(box) == (W, H), f"no {W}x{H} red window: {box}"
        x0, y0 = box[:2]
        region = (x0, y0, x0 + W, y0 + H)
        assert not solid(shot, (x0 + W, y0, x0 + W + 1, y0 + H), red)   # nothing beyond it

        # A triangle drawn at the prompt: the window holds exactly the raster's pixels.
        send(child, "glBegin triangles; glColor {0 1 0}; glVertex {-1 -1 0}; "
                    "glVertex {1 -1 0}; glVertex {0 1 0}; glEnd")
        picture = tmp_path / "raster.png"
        send(child, f"glImage get {picture}")
        from PIL import Image

        raster = np.asarray(Image.open(picture).convert("RGB"))
        assert raster.shape == (H, W, 3)
        assert tuple(raster[H // 2, W // 2]) == (0, 255, 0) and tuple(raster[5, 5]) == red

        def shows_raster(s):
            return np.array_equal(s[y0:y0 + H, x0:x0 + W], raster)

        shot = wait_for(display, shows_raster)
        assert shows_raster(shot), "the window does not show the raster's pixels"

        if shutil.which("xlogo"):
            # Cover the window; uncover it while a command runs: nothing repaints
            # then (so the X server keeps no copy), and the input hook repaints
            # once the prompt waits again.
            cover = subprocess.Popen(["xlogo", "-display", display, "-geometry",
                                      f"{W + 40}x{H + 40}+{x0}+{y0}"],
                                     stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
            try:
                covered = wait_for(display, lambda s: not shows_raster(s))
                assert not shows_raster(covered)
                child.sendline("after 2500; puts woke")
                time.sleep(0.3)
            finally:
                cover.kill()
                cover.wait()
            time.sleep(0.4)
            assert not shows_raster(screenshot(display)), "repainted while busy?"
            child.expect_exact("woke")
            child.expect_exact(PROMPT)
            shot = wait_for(display, shows_raster)
            assert shows_raster(shot), "not repainted after the cover went away"

        # Ctrl-C at the prompt still interrupts, and the window still repaints after.
        child.sendline("set x {unfinished")
        child.expect_exact("> ")
        time.sleep(0.3)
        child.sendintr()
        child.expect_exact(PROMPT, timeout=5)
        assert send(child, "info exists x").strip() == "0"
        send(child, "glClearColor -color {0 0 1 1}")
        blue = (0, 0, 255)
        shot = wait_for(display, lambda s: solid(s, region, blue))
        assert solid(shot, region, blue)

        # A resize resizes the window.
        send(child, ".r configure -width 120 -height 90")
        send(child, "glViewport 0 0 120 90; glClearColor -color {1 1 0 1}")
        yellow = (255, 255, 0)
        shot = wait_for(display, lambda s: colour_box(s, yellow) is not None
                        and _size(colour_box(s, yellow)) == (120, 90))
        assert colour_box(shot, yellow) == (x0, y0, x0 + 120, y0 + 90)

        # destroy takes the window away.
        send(child, "destroy .r")
        shot = wait_for(display, lambda s: colour_box(s, yellow) is None)
        assert colour_box(shot, yellow) is None
        assert np.all(shot[y0:y0 + H, x0:x0 + W] == 0)      # the black root shows again

        # A double-buffered raster shows its front buffer: the drawing after glSwap.
        send(child, "glRaster .d -width 64 -height 48 -db 1")
        send(child, "glClearColor -color {1 0 1 1}")
        magenta = (255, 0, 255)
        time.sleep(0.5)                                      # five prompt-time polls
        assert colour_box(screenshot(display), magenta) is None
        send(child, "glSwap")
        shot = wait_for(display, lambda s: colour_box(s, magenta) is not None)
        box = colour_box(shot, magenta)
        assert box is not None and _size(box) == (64, 48) and solid(shot, box, magenta)

        child.sendline("exit")
        child.expect(pexpect.EOF)
        child.close()
        assert child.exitstatus == 0
    finally:
        if child.isalive():
            child.terminate(force=True)
    text = "".join(transcript)
    assert "Traceback" not in text and "Exception" not in text, text
    assert "no window" not in text, text


def test_batch_run_stays_offscreen(display, tmp_path):
    """A script file run from a terminal, display set: no window (tcl_interactive 0)."""
    script = tmp_path / "draw.rqs"
    picture = tmp_path / "batch.png"
    script.write_text(f"glRaster .r -width {W} -height {H}\n"
                      "glClearColor -color {1 0 1 1}\nglFlush\n"
                      f"glImage get {picture}\n"
                      "puts \"drawn [.r mapped]\"\nafter 1500\nputs done\n")
    child = spawn(display, tmp_path, [str(script)])
    try:
        child.expect_exact("drawn 1")
        time.sleep(0.5)
        shot = screenshot(display)
        child.expect_exact("done")
        child.expect(pexpect.EOF)
        child.close()
    finally:
        if child.isalive():
            child.terminate(force=True)
    assert child.exitstatus == 0
    assert colour_box(shot, (255, 0, 255)) is None, "a batch run opened a window"
    from PIL import Image

    assert np.all(np.asarray(Image.open(picture).convert("RGB")) == (255, 0, 255))


CLOSE_BY_USER = r"""
import glfw
from rqs.gl import window
from rqs.shell import make_interp

interp = make_interp("rqs", [], interactive=True)
interp.eval("glRaster .r -width 40 -height 30")
win = window._windows[0]
print("opened", interp.eval(".r mapped"), win.glfw.get_window_size(win.handle))
glfw.set_window_should_close(win.handle, True)   # what the close button does
window.poll()
print("after close:", repr(interp.eval("info commands .r")), len(window._windows))
interp.eval("glRaster .s -width 40 -height 30")  # a new window opens after that
print("reopened", len(window._windows))
"""


def test_closing_the_window_destroys_the_raster(display, tmp_path):
    """The window manager's close button (glfw's should-close flag) destroys the raster."""
    env = dict(os.environ, DISPLAY=display, HOME=str(tmp_path),
               PYTHONPATH=ROOT + os.pathsep + os.environ.get("PYTHONPATH", ""))
    env.pop("RQS_NO_WINDOW", None)
    child = pexpect.spawn(sys.executable, ["-c", CLOSE_BY_USER], env=env, cwd=ROOT,
                          encoding="utf-8", timeout=30)   # a terminal on stdin, as at the prompt
    child.expect(pexpect.EOF)
    child.close()
    out = child.before
    assert child.exitstatus == 0, out
    assert "opened 1 (40, 30)" in out
    assert "after close: '' 0" in out
    assert "reopened 1" in out


def _size(box):
    return box[2] - box[0], box[3] - box[1]


class _Collect:
    def __init__(self, parts):
        self.parts = parts

    def write(self, text):
        self.parts.append(text)

    def flush(self):
        pass
