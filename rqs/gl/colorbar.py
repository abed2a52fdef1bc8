"""The colour bar of error images: glColorBar, also drawn by snapshot.

A vertical bar of the colormap's entries (the minimum at the bottom, each
entry one flat band, so the ends carry exactly the colours of the range's
ends), framed, with the maximum and minimum printed beside its ends and a
title (the metric's name) above it.  The bar is drawn with the emulated GL
pipeline into the active buffer in window coordinates, on a state of its
own, so the buffer's matrices, lighting and enables are left as they were;
the text is rendered by Pillow and blended over what the buffer holds.

    glColorBar minVal maxVal ?-colormap name|colormap? ?-label text?
               ?-x x? ?-y y? ?-width w? ?-height h?
"""

import numpy as np

from rqs.gl.session import pipeline, session
from rqs.tcl.errors import TclError
from rqs.tcl.options import DOUBLE, INT, STR, parse_options

BAR_WIDTH = 16
FONT_SIZE = 12
TEXT_COLOR = (0.9, 0.9, 0.9)


def format_value(value):
    """A range end as the bar prints it: three significant digits."""
    return f"{value:.3g}"


def _font(size):
    from PIL import ImageFont

    try:
        return ImageFont.load_default(size)
    except (TypeError, ImportError, OSError):  # a Pillow without FreeType: its bitmap font
        return ImageFont.load_default()


def text_mask(text, size=FONT_SIZE):
    """(h, w) coverage 0..1 of `text` set in Pillow's default font, top row first; the
    height is the font's line (ascent + descent), so labels share a baseline."""
    from PIL import Image, ImageDraw

    font = _font(size)
    ascent, descent = font.getmetrics()
    left, _, right, _ = font.getbbox(text)
    w, h = max(1, right - left + 2), ascent + descent + 2
    img = Image.new("L", (w, h), 0)
    ImageDraw.Draw(img).text((1 - left, 1), text, fill=255, font=font)
    return np.asarray(img, dtype=np.float64) / 255.0


def text_width(text, size=FONT_SIZE):
    return text_mask(text, size).shape[1]


def draw_text(layer, text, x, y, color=TEXT_COLOR, size=FONT_SIZE, align="left"):
    """Blend `text` over the buffer with its lower left corner at window (x, y)."""
    mask = text_mask(text, size)[::-1]           # bottom row first, as GL
    h, w = mask.shape
    if align == "right":
        x -= w
    elif align == "center":
        x -= w // 2
    fw, fh = layer.size
    x0, y0 = max(0, int(x)), max(0, int(y))
    x1, y1 = min(fw, int(x) + w), min(fh, int(y) + h)
    if x1 <= x0 or y1 <= y0:
        return
    mask = mask[y0 - int(y):y1 - int(y), x0 - int(x):x1 - int(x)]
    under = layer.read(x0, y0, x1 - x0, y1 - y0)[..., :3] / 255.0
    a = mask[..., None]
    pixels = np.dstack([under * (1 - a) + np.asarray(color) * a, np.ones(mask.shape)])
    pipeline().draw_pixels(layer, pixels, x0, y0, 0.0, (1.0, 1.0))


def _bar_geometry(table, x, y, width, height):
    """Triangles (position, colour) of one flat band per colormap entry, bottom to top."""
    n = len(table)
    edges = y + height * np.arange(n + 1) / n
    y0, y1 = edges[:-1], edges[1:]
    x0, x1 = np.full(n, float(x)), np.full(n, float(x + width))
    corners = [(x0, y0), (x1, y0), (x1, y1), (x0, y0), (x1, y1), (x0, y1)]
    pos = np.stack([np.stack([cx, cy, np.zeros(n), np.ones(n)], 1) for cx, cy in corners], 1)
    rgba = np.hstack([table / 255.0, np.ones((n, 1))])
    return pos.reshape(-1, 4), np.repeat(rgba, 6, axis=0)


def draw_colorbar(layer, table, vmin, vmax, label, x, y, width=BAR_WIDTH, height=None):
    """Draw the bar with its lower left corner at window (x, y); labels go to its right."""
    from rqs.gl import matrices
    from rqs.gl.state import GLState

    if layer.index_mode:
        raise TclError("the colour bar is drawn in RGBA buffers; this buffer is colour-index")
    fw, fh = layer.size
    height = int(0.6 * fh) if height is None else height
    if width < 1 or height < 1:
        raise TclError(f"bad colour bar size {width}x{height}: must be at least 1x1")
    saved = layer.state
    layer.state = GLState(fw, fh, False)    # window coordinates, nothing enabled
    try:
        layer.state.stacks["projection"].load(matrices.ortho(0, fw, 0, fh, -1, 1))
        pos, rgba = _bar_geometry(np.asarray(table, dtype=np.float64), x, y, width, height)
        normals = np.tile([0.0, 0.0, 1.0], (len(pos), 1))
        pipe = pipeline()
        pipe.draw_arrays(layer, "triangles", pos, rgba, normals)
        frame = np.array([[x - 1, y - 1], [x + width + 1, y - 1], [x + width + 1, y + height + 1],
                          [x - 1, y + height + 1]], dtype=np.float64) + 0.5
        loop = frame[[0, 1, 1, 2, 2, 3, 3, 0]]
        pos = np.hstack([loop, np.zeros((8, 1)), np.ones((8, 1))])
        grey = np.tile(list(TEXT_COLOR) + [1.0], (8, 1))
        pipe.draw_arrays(layer, "lines", pos, grey, np.tile([0.0, 0.0, 1.0], (8, 1)))
    finally:
        layer.state = saved
    gap = 6
    draw_text(layer, format_value(vmax), x + width + gap, y + height - FONT_SIZE)
    draw_text(layer, format_value(vmin), x + width + gap, y)
    if label:
        draw_text(layer, label, x + width / 2, y + height + gap, align="center")


def label_room(vmin, vmax):
    """Pixels the bar and its value labels take to the right of x."""
    return BAR_WIDTH + 6 + max(text_width(format_value(vmin)), text_width(format_value(vmax)))


def gl_colorbar(interp, argv):
    if len(argv) < 3:
        from rqs.modules.help import usage

        raise TclError(usage("glColorBar"))
    from rqs.gl import args as A
    from rqs.gl.colormaps import colormap_option

    vmin, vmax = A.double(argv[1]), A.double(argv[2])
    opts = parse_options(argv, {"-colormap": STR, "-label": STR, "-x": DOUBLE, "-y": DOUBLE,
                                "-width": INT, "-height": INT}, 3)
    table = colormap_option(opts.get("-colormap"))
    label = opts.get("-label", "")

    def op(layer):
        fw, fh = layer.size
        height = opts.get("-height", int(0.6 * fh))
        x = opts.get("-x", fw - label_room(vmin, vmax) - 8)
        y = opts.get("-y", (fh - height) / 2 - FONT_SIZE / 2)
        draw_colorbar(layer, table, vmin, vmax, label, x, y, opts.get("-width", BAR_WIDTH),
                      height)
    session(interp).submit("glColorBar", op)


COMMANDS = {"glColorBar": gl_colorbar}
