"""The RQS datatypes of Appendix C.1: point, RGB colour, RGBA colour, colormap.

Datatypes are plain Tcl lists with an interpretation (Sec. 5.2.2):

    point      {x y} | {x y z} | {x y z w}; w defaults to 1.0
    RGB        {r g b}, integers clamped to 0..255
    RGBA       {r g b ?a?}, floats clamped to 0..1; a defaults to 1.0
    colormap   {n {r0 g0 b0} ... {r(n-1) g(n-1) b(n-1)}}, entries as RGB

Every parser raises TclError naming the expected form.  This module also
holds the formatters that turn numbers and points back into Tcl values
(doubles as Tcl prints them, `format_double`), and the option kinds built on
the lead's shared parser (rqs.tcl.options.Kind).  It imports no numpy.
"""

from rqs.errors import FileFormatError
from rqs.objects.fileio import read_bounded
from rqs.tcl.channels import posix_message
from rqs.tcl.errors import TclError
from rqs.tcl.options import Kind
from rqs.tcl.values import format_double, get_double, get_int, join_list, split_list

POINT_FORM = "{x y ?z? ?w?}"


def _list(word, form):
    try:
        return split_list(word)
    except TclError as err:
        raise TclError(f'expected {form} but got "{word}": {err.message}') from None


def _numbers(items, word, form):
    out = []
    for item in items:
        try:
            out.append(get_double(item))
        except TclError:
            raise TclError(f'expected {form} but got "{word}": '
                           f'"{item}" is not a number') from None
    return out


def _coordinates(word, form, sizes):
    """The numbers of a point-like list whose length is in `sizes` (the one point parser)."""
    items = _list(word, form)
    if len(items) not in sizes:
        raise TclError(f'expected {form} but got "{word}"')
    return _numbers(items, word, form)


def parse_point(word, dims=(2, 3, 4)):
    """A point (C.1): 2 to 4 numbers; returns [x, y] or [x, y, z, w] (w = 1.0 if absent)."""
    coords = _coordinates(word, "a point " + POINT_FORM, dims)
    if len(coords) == 3:
        coords.append(1.0)
    return coords


def parse_point3(word):
    """A 3-D point {x y z ?w?} as Cartesian (x/w, y/w, z/w)."""
    form = "a 3-D point {x y z ?w?}"
    x, y, z, *rest = _coordinates(word, form, (3, 4))
    w = rest[0] if rest else 1.0
    if w == 0.0:
        raise TclError(f'expected {form} but got "{word}": w must not be 0')
    return (x / w, y / w, z / w)


def parse_voxel(word):
    """A grid node {i j k} of a volume, by its integer indices (track's -seed)."""
    form = "a voxel {x y z} of integers"
    coords = _coordinates(word, form, (3,))
    # NaN and Inf are not integers; nor is anything past 2**53 a float can hold exactly
    if any(not abs(c) < 2 ** 53 or c != int(c) for c in coords):
        raise TclError(f'expected {form} but got "{word}"')
    return [int(c) for c in coords]


def parse_rgb(word):
    """An RGB colour (C.1): three integers, each clamped to 0..255."""
    form = "an RGB colour {r g b} of integers 0..255"
    items = _list(word, form)
    if len(items) != 3:
        raise TclError(f'expected {form} but got "{word}"')
    out = []
    for item in items:
        try:
            value = get_int(item)
        except TclError:
            raise TclError(f'expected {form} but got "{word}": '
                           f'"{item}" is not an integer') from None
        out.append(min(255, max(0, value)))
    return tuple(out)


def parse_rgba(word):
    """An RGBA colour (C.1): 3 or 4 numbers, each clamped to 0..1; alpha defaults to 1.0."""
    form = "an RGBA colour {r g b ?a?} of numbers 0..1"
    items = _list(word, form)
    if len(items) not in (3, 4):
        raise TclError(f'expected {form} but got "{word}"')
    values = _numbers(items, word, form)
    if len(values) == 3:
        values.append(1.0)
    # NaN compares false both ways; clamp it to 0 rather than let it through.
    return tuple(min(1.0, max(0.0, v)) if v == v else 0.0 for v in values)


def parse_colormap(word):
    """A colormap (C.1): {n {r g b} ...} with exactly n RGB entries; returns a list of triples."""
    form = "a colormap {n {r g b} ...}"
    items = _list(word, form)
    if not items:
        raise TclError(f'expected {form} but got an empty list')
    try:
        n = get_int(items[0])
    except TclError:
        raise TclError(f'expected {form}: the count "{items[0]}" is not an integer') from None
    if n < 0 or n != len(items) - 1:
        raise TclError(f'expected {form}: the count says {n} entries '
                       f'but {len(items) - 1} follow')
    return [parse_rgb(item) for item in items[1:]]


def no_args(handle, sub, args):
    """A widget subcommand that takes no arguments (`sph0 radius`)."""
    if args:
        raise TclError(f'wrong # args: should be "{handle} {sub}"')


def format_colormap(colours):
    return join_list([str(len(colours))] + [join_list([str(c) for c in rgb]) for rgb in colours])


def format_number(x):
    """A double as Tcl prints it (1.0, 0.5, 1e+20, Inf)."""
    return format_double(float(x))


def format_point(coords):
    return join_list([format_number(c) for c in coords])


def format_points(*points):
    return join_list([format_point(p) for p in points])


# Option kinds for rqs.tcl.options.parse_options.
POINT3 = Kind(1, parse_point3, "a 3-D point {x y z ?w?}")
WORLD = Kind(2, parse_point3, "two points {xmin ymin zmin} {xmax ymax zmax}")
RGB = Kind(1, parse_rgb, "an RGB colour")
RGBA = Kind(1, parse_rgba, "an RGBA colour")
VOXEL = Kind(1, parse_voxel, "a voxel {x y z}")


def read_ppm_colormap(path):
    """The `colormap FILE` command (C.1): read an n×1 PPM (P3 or P6) as n RGB entries.

    Values are rescaled to 0..255 when the file's maxval is not 255.
    """
    try:
        with open(path, "rb") as f:
            blob = read_bounded(f, path, "colormap")
    except OSError as err:
        raise TclError(f'couldn\'t read colormap "{path}": {posix_message(err)}') from None
    except FileFormatError as err:
        raise TclError(f'couldn\'t read colormap "{path}": {err.problem}') from None
    except ValueError:          # a NUL in the name
        raise TclError(f'couldn\'t read colormap "{path}": invalid argument') from None
    magic = blob[:2]
    if magic not in (b"P3", b"P6"):
        raise TclError(f'colormap file "{path}" is not a PPM image (expected P3 or P6)')
    # Header tokens: magic, width, height, maxval; '#' starts a comment to end of line.
    tokens, pos = [], 2
    while len(tokens) < 3:
        while pos < len(blob) and blob[pos:pos + 1].isspace():
            pos += 1
        if pos < len(blob) and blob[pos:pos + 1] == b"#":
            while pos < len(blob) and blob[pos:pos + 1] not in (b"\n", b"\r"):
                pos += 1
            continue
        start = pos
        while pos < len(blob) and not blob[pos:pos + 1].isspace() and blob[pos:pos + 1] != b"#":
            pos += 1
        if start == pos:
            raise TclError(f'colormap file "{path}": PPM header is incomplete')
        token = blob[start:pos]
        if not token.isdigit():
            raise TclError(f'colormap file "{path}": bad PPM header field "{token.decode(errors="replace")}"')
        tokens.append(int(token))
    width, height, maxval = tokens
    if height != 1 or width < 1:
        raise TclError(f'colormap file "{path}" must be an n×1 image, not {width}×{height}')
    if not 0 < maxval < 65536:
        raise TclError(f'colormap file "{path}": bad PPM maxval {maxval}')
    count = 3 * width
    if magic == b"P6":
        pos += 1  # exactly one whitespace byte ends the header
        size = 2 if maxval > 255 else 1
        raw = blob[pos:pos + count * size]
        if len(raw) < count * size:
            raise TclError(f'colormap file "{path}": expected {count * size} bytes of pixel data, '
                           f'found {len(raw)}')
        if size == 1:
            values = list(raw)
        else:
            values = [raw[i] << 8 | raw[i + 1] for i in range(0, len(raw), 2)]
    else:
        words = blob[pos:].split()
        if len(words) < count:
            raise TclError(f'colormap file "{path}": expected {count} pixel values, found {len(words)}')
        try:
            values = [int(w) for w in words[:count]]
        except ValueError:
            raise TclError(f'colormap file "{path}": pixel values must be integers') from None
    if any(v > maxval for v in values):
        raise TclError(f'colormap file "{path}": a pixel value exceeds maxval {maxval}')
    if maxval != 255:
        values = [(v * 255 + maxval // 2) // maxval for v in values]
    return [tuple(values[i:i + 3]) for i in range(0, count, 3)]
