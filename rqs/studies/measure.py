"""The point function of Chapter 6: sample a reference, reconstruct, measure.

`reconstruct_and_measure(params, seed)` is what every Chapter 6 study (and the
shell's `sweep`) evaluates at each point.  Its parameters:

reference   "sphere", "cylinder", "hyperboloid", "torus", "marschner-lobb" (App. A.1),
            with the function's own options as parameters (radius, point, height,
            tube, alpha, fm, world; world defaults to Chapter 6's box -1.5..1.5),
            or "file" with ``file`` a volume file (NIfTI, NRRD, TIFF, a DICOM folder)
            and optionally ``pad``, nodes of its minimum added around it, so that
            an object touching the file's box gets a closed surface inside it.
dense       optional: the reference is the function sampled on a dense³ float grid
            and the metrics compare with that volume (Sec. 6.3.1).
grid        nodes per axis of the volume reconstructed from: n, or [nx, ny, nz];
resample    or, for a volume reference, a factor on its nodes per axis (Sec. 6.3).
datatype    "float" (default) or "byte" (quantized as design note 6).
tau         the threshold in the reference's units (default 0.0); the band is the
            reference's values on the ``inside`` side of it: "below" (default,
            F <= tau, the inside of a sphere) or "above" (F >= tau, bright matter).
band        instead of tau: [low, high] in the volume's own units (byte levels).
algorithm   "march", "track", "tricon" or "splcon"; ``npts`` for the last two;
            ``track_from`` "largest" tracks the largest connected region of the band
            instead of the one holding the first inside node in scan order, which
            on real data is often a speck.
metrics     {label: {"metric": "gsap"|"vp"|"pdp"|"ivp", options}}: gsap and vp take
            relative/absolute, pdp nsamples, ivp nsamples/normalize/low/high; gsap, vp
            and pdp tau ("band", or a value): measure against F = tau, not F = 0.
            Default: gsap_abs (absolute), pdp and ivp with 125,000 samples.

Its results: for each metric label its value (and ``LABEL_error``, the 95%
half-width, for pdp and ivp; ``LABEL_estimate`` and ``LABEL_exact`` for gsap
and vp); ``polygons`` and ``components`` (connected sheets) of a mesh or
``patches`` of a spline surface; ``notes`` for a metric that does not apply
(vp of an open surface); ``band_low`` and ``band_high``, the band in the volume's units; and ``seconds_sample``, ``seconds_reconstruct`` and
``seconds_LABEL``.  Every Monte Carlo metric draws with the point's seed.
"""

import time
from contextlib import contextmanager

from rqs.errors import InputError

CHAPTER6_WORLD = ((-1.5, -1.5, -1.5), (1.5, 1.5, 1.5))  # Sec. 6.2's sampling box
FUNCTIONS = {"sphere": "Sphere", "cylinder": "Cylinder", "hyperboloid": "Hyperboloid",
             "torus": "Torus", "marschner-lobb": "MarschnerLobb"}
ALGORITHMS = {"march": (), "track": (), "tricon": ("npts",), "splcon": ("npts",)}
METRICS = {"gsap": ("relative", "absolute", "tau"), "vp": ("relative", "absolute", "tau"),
           "pdp": ("nsamples", "tau"), "ivp": ("nsamples", "normalize", "low", "high")}
DEFAULT_METRICS = {"gsap_abs": {"metric": "gsap", "absolute": True},
                   "pdp": {"metric": "pdp"}, "ivp": {"metric": "ivp"}}
# The parameters this function reads besides a function's own options.
POINT_KEYS = {"reference", "file", "pad", "dense", "grid", "resample", "datatype", "tau",
              "inside", "band", "algorithm", "npts", "track_from", "metrics"}


class _Stages:
    """Seconds spent in each named stage, as ``seconds_<stage>`` results."""

    def __init__(self):
        self.seconds = {}

    @contextmanager
    def __call__(self, stage):
        start = time.perf_counter()
        try:
            yield
        finally:
            self.seconds[f"seconds_{stage}"] = time.perf_counter() - start


def _function_class(name):
    from rqs.objects import functions

    return getattr(functions, FUNCTIONS[name])


def _function(params):
    """The point's reference function (Sec. 6.2's box unless it names a world); its
    parameters are checked as the function commands check them."""
    cls = _function_class(params["reference"])
    options = {key: params[key] for key in cls.defaults if key in params}
    options.setdefault("world", CHAPTER6_WORLD)
    return cls(**options)


def _positive_int(value, what):
    if isinstance(value, bool) or not isinstance(value, (int, float)) or value != int(value) \
            or value < 2:
        raise InputError(f"{what} must be a whole number of nodes >= 2, not {value!r}")
    return int(value)


def _grid_sizes(grid):
    sizes = grid if isinstance(grid, list) else [grid] * 3
    if len(sizes) != 3:
        raise InputError(f"grid must be n or [nx, ny, nz], not {grid!r}")
    return [_positive_int(n, "grid") for n in sizes]


def _check_metrics(metrics):
    if not isinstance(metrics, dict) or not metrics:
        raise InputError(f"metrics must be a dict of label: spec, not {metrics!r}")
    for label, spec in metrics.items():
        name = spec.get("metric", label)
        if name not in METRICS:
            raise InputError(f'metric "{label}": unknown metric "{name}": must be '
                             f'{", ".join(METRICS)}')
        unknown = set(spec) - {"metric"} - set(METRICS[name])
        if unknown:
            raise InputError(f'metric "{label}" ({name}) has no option '
                             f'{", ".join(sorted(unknown))}: its options are '
                             f'{", ".join(METRICS[name])}')


def check_point(params):
    """Raise InputError for a point that cannot be run (a bad name, a missing or
    misplaced parameter), before any work: a study checks all its points first."""
    name = params.get("reference")
    if name == "file":
        if "file" not in params:
            raise InputError('reference "file" needs the parameter "file", the volume to read')
        options = set()
    elif name in FUNCTIONS:
        options = set(_function_class(name).defaults)
    else:
        raise InputError(f'unknown reference "{name}": must be {", ".join(FUNCTIONS)} or file')
    unknown = set(params) - POINT_KEYS - options
    if unknown:
        raise InputError(f"unknown parameter {', '.join(sorted(unknown))} (reference {name} "
                         f"takes {', '.join(sorted(options)) or 'no options'})")
    if name != "file":
        _function(params)   # its values, with the function command's words (radius -1, ...)
    if ("grid" in params) == ("resample" in params):
        raise InputError("a point needs grid (nodes per axis) or resample, one of them")
    if "grid" in params:
        _grid_sizes(params["grid"])
    elif name != "file" and "dense" not in params:
        raise InputError("resample needs a volume reference (a file, or dense)")
    elif not isinstance(params["resample"], (int, float)) or not params["resample"] > 0:
        raise InputError(f"resample must be a factor > 0, not {params['resample']!r}")
    if "dense" in params:
        _positive_int(params["dense"], "dense")
    if params.get("datatype", "float") not in ("float", "byte"):
        raise InputError(f'datatype must be float or byte, not "{params["datatype"]}"')
    if "band" in params and "tau" in params:
        raise InputError("give tau or band, not both")
    given = params.get("band", [0, 0])
    if not (isinstance(given, list) and len(given) == 2
            and all(isinstance(v, (int, float)) for v in given)):
        raise InputError(f"band must be [low, high], not {given!r}")
    if params.get("inside", "below") not in ("below", "above"):
        raise InputError(f'inside must be below or above, not "{params["inside"]}"')
    algorithm = params.get("algorithm")
    if algorithm not in ALGORITHMS:
        raise InputError(f'unknown algorithm "{algorithm}": must be {", ".join(ALGORITHMS)}')
    if "npts" in params and "npts" not in ALGORITHMS[algorithm]:
        raise InputError(f"{algorithm} takes no npts (tricon and splcon do)")
    if params.get("track_from", "first") not in ("first", "largest"):
        raise InputError(f'track_from must be first or largest, not "{params["track_from"]}"')
    if "pad" in params and (name != "file" or not isinstance(params["pad"], int)
                            or params["pad"] < 0):
        raise InputError(f"pad must be a number of nodes >= 0 around a file reference, "
                         f"not {params['pad']!r}")
    _check_metrics(params.get("metrics", DEFAULT_METRICS))


def make_reference(params):
    """The reference a point measures against: a function, or a volume."""
    from rqs.objects.volume import Volume

    if params["reference"] == "file":
        import numpy as np

        from rqs.objects.formats import read_volume

        read = read_volume(params["file"])
        pad = params.get("pad", 0)
        data = np.asarray(read.data, dtype=np.float32)
        data = np.pad(data, pad, constant_values=data.min())
        origin = np.asarray(read.origin) - pad * np.asarray(read.spacing)
        return Volume.from_array(data, spacing=read.spacing, origin=origin)
    function = _function(params)
    if "dense" in params:
        n = params["dense"]
        return Volume.from_function(function, (n, n, n), "float")
    return function


def make_volume(reference, params):
    """The volume reconstructed from: the reference sampled (trilinearly, for a volume)."""
    from rqs.objects.volume import Volume

    if "resample" in params:
        shape = tuple(max(2, round((n - 1) * params["resample"]) + 1)
                      for n in reversed(reference.shape))
    else:
        shape = tuple(reversed(_grid_sizes(params["grid"])))
    return Volume.from_function(reference, shape, params.get("datatype", "float"))


def band(volume, params):
    """(low, high) in the volume's units."""
    if "band" in params:
        return tuple(float(v) for v in params["band"])
    tau = params.get("tau", 0.0)
    inside = params.get("inside", "below")
    if volume.scale is None:
        low, high = (volume.min(), tau) if inside == "below" else (tau, volume.max())
        return float(low), float(high)
    # A byte volume: tau and the function's extreme on that side, as byte levels
    # (scale holds the values of bytes 0 and 255, either way round: design note 6).
    end = min(volume.scale) if inside == "below" else max(volume.scale)
    low, high = sorted(volume.from_function_units(v) for v in (end, tau))
    return float(low), float(high)


def reconstruct(volume, low, high, params):
    import rqs.algorithms

    name = params["algorithm"]
    options = {key: params[key] for key in ALGORITHMS[name] if key in params}
    if name == "track" and params.get("track_from") == "largest":
        options["seed"] = _largest_region_seed(volume.require_data(), low, high)
    return getattr(rqs.algorithms, name)(volume, low, high, **options)


def _largest_region_seed(data, low, high):
    """(x, y, z) of the first node, in scan order, of the band's largest face-connected
    region: it has an outside neighbour below it, so track finds a boundary face there."""
    import numpy as np
    from scipy import ndimage

    labels, count = ndimage.label((data >= low) & (data <= high))
    if count == 0:
        raise InputError("no node is inside the band: there is nothing to track")
    largest = np.argmax(np.bincount(labels.ravel())[1:]) + 1
    z, y, x = np.unravel_index(np.argmax(labels == largest), data.shape)
    return int(x), int(y), int(z)


def _components(surface):
    """How many connected pieces (sheets) a mesh has.

    Union-find by hooking and pointer jumping in numpy (scipy.sparse's
    connected_components would cost every worker its import)."""
    import numpy as np

    faces = np.asarray(surface.faces)
    if len(faces) == 0:
        return 0
    a = faces.ravel()
    b = np.roll(faces, -1, axis=1).ravel()  # each polygon's edges join its corners
    root = np.arange(len(surface.vertices))
    while True:
        ra, rb = root[a], root[b]
        if np.array_equal(ra, rb):
            return len(np.unique(root[np.unique(faces)]))
        np.minimum.at(root, np.maximum(ra, rb), np.minimum(ra, rb))
        while True:  # point every node at its root
            jumped = root[root]
            if np.array_equal(jumped, root):
                break
            root = jumped


def counts(surface):
    if hasattr(surface, "patches"):
        return {"patches": len(surface.patches)}
    return {"polygons": len(surface.faces), "components": _components(surface)}


def measure(label, spec, reference, surface, seed):
    """One metric's results, or (None, its reason) when it does not apply to this surface."""
    import rqs.metrics

    spec = dict(spec)
    name = spec.pop("metric", label)
    if name in ("pdp", "ivp"):
        spec["seed"] = seed
    try:
        result = getattr(rqs.metrics, name)(reference, surface, **spec)
    except InputError as exc:  # e.g. vp of an open surface: a fact about the surface
        return {label: None}, f"{label}: {exc}"
    if name in ("gsap", "vp"):
        return {label: result.value, f"{label}_estimate": result.estimate,
                f"{label}_exact": result.exact}, None
    return {label: result.value, f"{label}_error": result.error}, None


def reconstruction(params, stages=None):
    """(reference, surface, (low, high)) of a point: what its metrics measure."""
    stages = stages or _Stages()
    check_point(params)
    with stages("sample"):
        reference = make_reference(params)
        volume = make_volume(reference, params)
    low, high = band(volume, params)
    with stages("reconstruct"):
        surface = reconstruct(volume, low, high, params)
    return reference, surface, (low, high)


def reconstruct_and_measure(params, seed):
    """Evaluate one Chapter 6 point (see the module docstring for params and results)."""
    stages = _Stages()
    reference, surface, (low, high) = reconstruction(params, stages)
    row = {"band_low": low, "band_high": high}
    row.update(counts(surface))
    notes = []
    for label, spec in params.get("metrics", DEFAULT_METRICS).items():
        with stages(label):
            results, note = measure(label, spec, reference, surface, seed)
        row.update(results)
        if note:
            notes.append(note)
    row["notes"] = "; ".join(notes) or None
    row.update(stages.seconds)
    return row


# run_study checks every point with this before any work (a bad name or value is an
# error up front, as the shell's sweep gives it, not a table of failed rows)
reconstruct_and_measure.check = check_point
