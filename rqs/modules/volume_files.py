"""The file forms of the volume command and widget (issue 14), over rqs.objects.formats.

    volume byte|float -file FILE ?-format nifti|nrrd|dicom|tiff? ?-frame N? ?-resample?
                      ?-series UID? ?-bad value? ?-world point point?
    volume byte|float W H D -raw FILE ?-type uint8|int8|uint16|int16|uint32|int32|float32|float64?
                      ?-byteorder big|little? ?-offset bytes? ?-spacing {dx dy dz}?
                      ?-origin {x y z}?
    VOL read -file FILE ?...the options of volume -file...?
    VOL write -file FILE ?-format nifti|nrrd?

The file form takes the size, spacing and world box from the header, so the
dimensions are not repeated. -spacing and -origin are x, y, z, as -world's points.
A float volume holds the samples exactly (integers to 2**24); a byte volume
quantizes them from their own range and keeps the scale (design note 6).
"""

from rqs.modules.datatypes import POINT3, WORLD
from rqs.objects.formats import RAW_TYPES, read_raw, read_volume, volume_format
from rqs.objects.volume import Volume
from rqs.tcl.errors import TclError
from rqs.tcl.options import DOUBLE, FLAG, INT, STR, choice, parse_options

READERS = ("nifti", "nrrd", "dicom", "tiff")
FILE_OPTIONS = {"-file": STR, "-format": choice(*READERS), "-frame": INT, "-resample": FLAG,
                "-series": STR}
RAW_OPTIONS = {"-type": choice(*RAW_TYPES), "-offset": INT, "-spacing": POINT3,
               "-origin": POINT3}
_READER_OPTIONS = {"nifti": ("-frame", "-resample"), "nrrd": ("-frame", "-resample"),
                   "dicom": ("-series", "-resample"), "tiff": ("-frame",)}


def is_file_form(argv):
    """`volume TYPE -option ...`: no dimensions, so the volume comes from a file."""
    return len(argv) >= 3 and argv[2].startswith("-")


def volume_from_file(argv):
    """The volume of `volume TYPE -file FILE ?options?` (argv[1] is the checked TYPE)."""
    opts = parse_options(argv, {**FILE_OPTIONS, "-bad": DOUBLE, "-world": WORLD}, 2)
    if "-file" not in opts:
        raise TclError(f'wrong # args: should be "{argv[0]} type width height depth ?options?" '
                       f'or "{argv[0]} type -file fileName ?options?"')
    vol = read_file(opts, argv[1], opts.get("-bad", 0.0))
    if "-world" in opts:
        vol.set_world(opts["-world"])
    return vol


def read_file(opts, dtype, bad):
    """A Volume from the -file options `opts`."""
    path = opts["-file"]
    kind = volume_format(path, opts.get("-format"))
    for option in ("-frame", "-resample", "-series"):
        if option in opts and option not in _READER_OPTIONS[kind]:
            raise TclError(f"{option} is not an option of {kind} files "
                           f"(they take {' '.join(_READER_OPTIONS[kind])})")
    options = {option[1:]: opts[option] for option in _READER_OPTIONS[kind] if option in opts}
    return Volume.from_volume_data(read_volume(path, kind, **options), dtype, bad)


def wants_raw_options(opts):
    """Whether -type, -offset, -spacing or -origin ask for rqs.objects.formats' raw reader."""
    if any(option in opts for option in RAW_OPTIONS):
        if "-raw" not in opts:
            raise TclError("-type, -offset, -spacing and -origin are options of -raw files")
        return True
    return False


def raw_volume(opts, dtype, dims, bad):
    """The volume of `-raw FILE` with any of -type -offset -spacing -origin."""
    if "-world" in opts and ("-spacing" in opts or "-origin" in opts):
        raise TclError("give either -world or -spacing/-origin, not both")
    width, height, depth = dims
    data = read_raw(opts["-raw"], (depth, height, width), opts.get("-type", dtype),
                    opts.get("-byteorder", "little"), opts.get("-offset", 0),
                    tuple(opts.get("-spacing", (1.0, 1.0, 1.0)))[::-1],    # x y z -> z y x
                    tuple(opts.get("-origin", (0.0, 0.0, 0.0)))[::-1])
    return Volume.from_volume_data(data, dtype, bad)


WRITE_OPTIONS = {"-file": STR, "-format": choice("nifti", "nrrd")}


def write_file(vol, opts):
    """`VOL write -file FILE ?-format nifti|nrrd?`."""
    vol.write_file(opts["-file"], opts.get("-format"))
