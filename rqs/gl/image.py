"""glImage get|put (C.5.4): the raster's pixels to and from image files.

`get` writes the active buffer: binary PPM (P6) from an RGBA buffer, binary
PGM (P5) of colour indices from a colour-index buffer (16-bit samples when
the buffer has more than 8 bits), PNG when the name ends in `.png` (RGB, or
a palette image carrying the colormap).  `-composite` (an addition) writes
the picture as shown, all buffers composited, as PPM or PNG.

`put` draws an image file at the current raster position with the pixel
zoom (glDrawPixels): PPM/PNG colour into an RGBA buffer, PGM/grey or
palette PNG indices into a colour-index buffer.  The unpack modes of
glPixelStore apply to the image in memory, whose rows are padded to
unpack_alignment: unpack_row_length, unpack_skip_rows and
unpack_skip_pixels select pixels as glDrawPixels does, unpack_swap_bytes
swaps the bytes of 16-bit samples, unpack_lsb_first only concerns bitmaps.
The pack modes only shape glReadPixels' memory, which `get` turns into a
file, so they do not change what `get` writes.
"""

import os

import numpy as np

from rqs.gl.session import pipeline, session
from rqs.errors import FileFormatError
from rqs.objects.fileio import read_bounded
from rqs.objects.formats.atomic import atomic_path
from rqs.tcl.channels import posix_message
from rqs.tcl.errors import TclError
from rqs.tcl.options import FLAG, INT, parse_options


# --- Netpbm ----------------------------------------------------------------------


def write_pnm(path, pixels, maxval=255):
    """pixels (h, w, 3) -> P6, (h, w) -> P5; top row first."""
    h, w = pixels.shape[:2]
    magic = b"P6" if pixels.ndim == 3 else b"P5"
    if maxval > 255:
        body = np.ascontiguousarray(pixels, dtype=">u2").tobytes()
    else:
        body = np.ascontiguousarray(pixels, dtype=np.uint8).tobytes()
    with open(path, "wb") as f:
        f.write(magic + b"\n%d %d\n%d\n" % (w, h, maxval) + body)


def read_pnm(path, blob):
    """(pixels top row first, maxval): (h, w, 3) for P3/P6, (h, w) for P2/P5."""
    magic = blob[:2]
    if magic not in (b"P2", b"P3", b"P5", b"P6"):
        raise TclError(f'"{path}" is not a PPM or PGM image')
    tokens, pos = [], 2
    while len(tokens) < 3:
        while pos < len(blob) and blob[pos:pos + 1].isspace():
            pos += 1
        if blob[pos:pos + 1] == b"#":
            while pos < len(blob) and blob[pos:pos + 1] not in (b"\n", b"\r"):
                pos += 1
            continue
        start = pos
        while pos < len(blob) and not blob[pos:pos + 1].isspace():
            pos += 1
        if start == pos or not blob[start:pos].isdigit():
            raise TclError(f'"{path}": bad or incomplete PNM header')
        tokens.append(int(blob[start:pos]))
    w, h, maxval = tokens
    if w < 1 or h < 1 or not 0 < maxval < 65536:
        raise TclError(f'"{path}": bad PNM header {w}x{h} maxval {maxval}')
    channels = 3 if magic in (b"P3", b"P6") else 1
    count = w * h * channels
    if magic in (b"P5", b"P6"):
        size = 2 if maxval > 255 else 1
        raw = blob[pos + 1:pos + 1 + count * size]
        if len(raw) < count * size:
            raise TclError(f'"{path}": expected {count * size} bytes of pixels, found {len(raw)}')
        values = np.frombuffer(raw, dtype=">u2" if size == 2 else np.uint8).astype(np.int64)
    else:
        words = blob[pos:].split()
        if len(words) < count:
            raise TclError(f'"{path}": expected {count} pixel values, found {len(words)}')
        try:
            values = np.array([int(x) for x in words[:count]], dtype=np.int64)
        except ValueError:
            raise TclError(f'"{path}": pixel values must be integers') from None
    shape = (h, w, 3) if channels == 3 else (h, w)
    return values.reshape(shape), maxval


def load_image(path):
    """('rgb', (h, w, 3) floats 0..1) or ('index', (h, w) ints), top row first."""
    try:
        with open(path, "rb") as f:
            blob = read_bounded(f, path, "image")
    except OSError as err:
        raise TclError(f'couldn\'t read image "{path}": {_reason(err)}') from None
    except FileFormatError as err:
        raise TclError(f'couldn\'t read image "{path}": {err.problem}') from None
    except ValueError:          # a NUL in the name
        raise TclError(f'couldn\'t read image "{path}": invalid argument') from None
    if blob[:8] == b"\x89PNG\r\n\x1a\n":
        from PIL import Image
        import io

        img = Image.open(io.BytesIO(blob))
        if img.mode in ("P", "L", "I;16", "I"):
            return "index", np.asarray(img).astype(np.int64), None
        rgb = np.asarray(img.convert("RGB")).astype(np.float64) / 255.0
        return "rgb", rgb, None
    pixels, maxval = read_pnm(path, blob)
    if pixels.ndim == 3:
        return "rgb", pixels / maxval, None
    return "index", pixels, maxval


# --- glImage get -------------------------------------------------------------------


def image_get(interp, argv):
    if len(argv) < 3:
        raise TclError('wrong # args: should be "glImage get fileName ?-x x? ?-y y? '
                       '?-width w? ?-height h? ?-composite?"')
    path = argv[2]
    opts = parse_options(argv, {"-x": INT, "-y": INT, "-width": INT, "-height": INT,
                                "-composite": FLAG}, 3)
    S = session(interp)
    layer = S.immediate("glImage get")
    raster = layer.raster
    x, y = opts.get("-x", 0), opts.get("-y", 0)
    w = opts.get("-width", raster.width - x)
    h = opts.get("-height", raster.height - y)
    png = _is_png(path)
    if opts.get("-composite"):
        full = raster.composite()
        if w <= 0 or h <= 0 or x < 0 or y < 0 or x + w > raster.width or y + h > raster.height:
            raise TclError(f"the region {x} {y} {w}x{h} is outside the "
                           f"{raster.width}x{raster.height} raster")
        pixels = full[y:y + h, x:x + w][::-1]
        _save(path, pixels, png)
        return None
    px = layer.read(x, y, w, h)[::-1]   # files hold the top row first
    if layer.index_mode:
        maxval = layer.index_size - 1
        if png:
            _save_index_png(path, px, layer)
        else:
            _write(lambda tmp: write_pnm(tmp, px, maxval=max(maxval, 1)), path)
    else:
        _save(path, px[..., :3], png)
    return None


PNM_SUFFIXES = (".ppm", ".pgm", ".pnm")


def _is_png(path):
    """PNG for a .png name, PNM for .ppm/.pgm/.pnm or no suffix; else an error (QA B4)."""
    import os

    suffix = os.path.splitext(path)[1].lower()
    if suffix == ".png":
        return True
    if suffix in PNM_SUFFIXES or suffix == "":
        return False
    raise TclError(f'cannot tell the image format of "{path}": use a name ending in '
                   ".ppm, .pgm, .pnm or .png")


def _write(fn, path):
    """`fn(name)` writes the image to a temporary file beside `path`, which then
    replaces it (formats.atomic): a write that fails midway keeps the old file."""
    try:
        with atomic_path(path) as tmp:
            fn(tmp)
    except OSError as err:
        cause = err.__cause__ if isinstance(err.__cause__, OSError) else err
        raise TclError(f'couldn\'t write image "{path}": {_reason(cause)}') from None


def _reason(err):
    """The system's reason as Tcl words it (EPERM: "not owner"), as the other file
    commands say it; a refusal without an errno (rqs --safe's) keeps its text."""
    return posix_message(err) if err.errno is not None else str(err)


def _save(path, rgb, png):
    if png:
        from PIL import Image

        _write(lambda tmp: Image.fromarray(np.ascontiguousarray(rgb, dtype=np.uint8),
                                          "RGB").save(tmp), path)
    else:
        _write(lambda tmp: write_pnm(tmp, rgb), path)


def _save_index_png(path, indices, layer):
    from PIL import Image

    if layer.index_size <= 256:
        img = Image.fromarray(indices.astype(np.uint8), "P")
        img.putpalette(layer.colormap.reshape(-1).tolist())
    else:
        img = Image.fromarray(indices.astype(np.uint16))
    _write(lambda tmp: img.save(tmp), path)


# --- glImage put ---------------------------------------------------------------------


def unpack(pixels, store, bytes_per_sample):
    """Apply glPixelStore's unpack modes to an image given bottom row first.

    Memory holds the rows padded to unpack_alignment; the pixels drawn start
    at (skip_pixels, skip_rows) in rows of row_length pixels (the image width
    when 0), and are as many as the image's memory holds.
    """
    h, w = pixels.shape[:2]
    channels = 1 if pixels.ndim == 2 else pixels.shape[2]
    if bytes_per_sample == 2 and store["unpack_swap_bytes"]:
        ints = pixels.astype(np.uint16)
        pixels = (ints >> 8) | ((ints & 0xFF) << 8)
    align = store["unpack_alignment"]
    group = channels * bytes_per_sample

    def row_samples(n_pixels):
        return -(-n_pixels * group // align) * align // bytes_per_sample

    memory = np.zeros((h, row_samples(w)))
    memory[:, :w * channels] = pixels.reshape(h, w * channels)
    memory = memory.reshape(-1)
    length = store["unpack_row_length"] or w
    stride = row_samples(length)
    start = store["unpack_skip_rows"] * stride + store["unpack_skip_pixels"] * channels
    draw_w = min(w, length - store["unpack_skip_pixels"])
    rows = []
    for r in range(h):
        begin = start + r * stride
        if draw_w <= 0 or begin + draw_w * channels > len(memory):
            break
        rows.append(memory[begin:begin + draw_w * channels])
    if not rows:
        return None
    out = np.array(rows)
    return out if channels == 1 else out.reshape(len(rows), draw_w, channels)


def image_put(interp, argv):
    if len(argv) != 3:
        raise TclError('wrong # args: should be "glImage put fileName"')
    path = argv[2]
    kind, pixels, maxval = load_image(path)
    S = session(interp)
    layer = S.layer()
    if (kind == "index") != layer.index_mode:
        have = "colour-index" if layer.index_mode else "RGBA"
        raise TclError(f'"{os.path.basename(path)}" holds {"colour indices" if kind == "index" else "colours"}'
                       f" but the active buffer is {have}: PPM/colour PNG go to RGBA buffers, "
                       "PGM/palette PNG to colour-index buffers")
    bottom_up = pixels[::-1]
    bytes_per_sample = 2 if (maxval or 0) > 255 else 1

    def op(layer):
        draw_image(layer, bottom_up, bytes_per_sample)
    S.submit("glImage put", op)


def draw_image(layer, bottom_up, bytes_per_sample=1):
    """glDrawPixels at the raster position: (h, w, 3) floats or (h, w) indices."""
    st = layer.state
    if not st.raster_pos_valid:
        return
    data = unpack(bottom_up, st.pixel_store, bytes_per_sample)
    if data is None:
        return
    if data.ndim == 3:
        data = np.dstack([data, np.ones(data.shape[:2])])
    x, y, z = st.raster_pos[:3]
    pipeline().draw_pixels(layer, data, x, y, z, st.pixel_zoom)


def gl_image(interp, argv):
    if len(argv) < 2:
        raise TclError('wrong # args: should be "glImage get|put fileName ?options?"')
    from rqs.tcl.options import match_choice

    sub = match_choice(argv[1], ("get", "put"), "command")
    return image_get(interp, argv) if sub == "get" else image_put(interp, argv)


COMMANDS = {"glImage": gl_image}
