"""sweep: a study of Chapter 6 from the shell -- the command over rqs.studies.

    sweep run OUTPUT ?-reference LIST? (-grid LIST | -resample LIST) ?-dense N?
              ?-datatype LIST? ?-tau LIST | -band LIST? ?-inside below|above?
              ?-algorithm LIST? ?-metric LIST? ?-seed S? ?-jobs N? ?-scheduler ADDR?
              ?-status?
    sweep plot TABLE OUTPUT -x COLUMN -y COLUMN ?-series COLUMN? ?-where DICT?
              ?-log auto|yes|no? ?-title TEXT?

Every axis option takes a Tcl list, one element per value, so a value with
options of its own is one braced element and survives any quoting:

    -reference {sphere {hyperboloid -radius 1 -height 1} {file brain.nii}}
    -algorithm {march track {tricon -npts 25} splcon}
    -metric {{gsap -abs} {pdp -nsamples 125000} ivp}
    -grid {16 24 32 {32 32 64}}      -tau {-0.5 0 0.5}     -band {{0 212}}

A reference is a function name (sphere, cylinder, hyperboloid, torus,
marschner-lobb, or the commands' spelling fsphere ...) with the function
command's options (-radius -point -height -tube -alpha -fm -world), or
`file PATH`.  A metric is gsap or vp (-relative, -abs), pdp (-nsamples) or
ivp (-nsamples -normalize -low -high); gsap, vp and pdp take -tau band|VALUE
(measure against F = tau, not F = 0); each takes -label NAME to name its
column (default: the name, plus _abs or _rel).  `sweep run` writes
OUTPUT.csv and OUTPUT.jsonl, resumes a study stopped part way, and returns
a dict: points, computed, reused, failed, csv, jsonl, seconds.
`sweep plot` draws Chapter 6's figure from a table and returns the files
written (OUTPUT.png and OUTPUT.svg, or the one OUTPUT names).
"""

from rqs.tcl.errors import TclError
from rqs.tcl.options import DOUBLE, FLAG, INT, STR, choice, parse_options
from rqs.tcl.values import format_double, join_list, split_list, to_double, to_int

USAGE = ('"sweep run OUTPUT ?option value ...?" or '
         '"sweep plot TABLE OUTPUT -x COLUMN -y COLUMN ?option value ...?"')
RUN_OPTIONS = {"-reference": STR, "-grid": STR, "-resample": STR, "-dense": INT,
               "-datatype": STR, "-tau": STR, "-band": STR, "-inside": choice("below", "above"),
               "-algorithm": STR, "-metric": STR, "-seed": INT, "-jobs": INT,
               "-scheduler": STR, "-status": FLAG}
PLOT_OPTIONS = {"-x": STR, "-y": STR, "-series": STR, "-where": STR,
                "-log": choice("auto", "yes", "no"), "-title": STR}
FUNCTION_NAMES = {"fsphere": "sphere", "fcylinder": "cylinder", "ftorus": "torus",
                  "fmarschnerlobb": "marschner-lobb"}
# Function options: how many points (or a number) each takes.
FUNCTION_OPTIONS = {"-radius": 0, "-height": 0, "-tube": 0, "-alpha": 0, "-fm": 0,
                    "-point": 1, "-world": 2}
METRIC_OPTIONS = {"gsap": {"-relative": FLAG, "-abs": FLAG, "-tau": STR},
                  "vp": {"-relative": FLAG, "-abs": FLAG, "-tau": STR},
                  "pdp": {"-nsamples": INT, "-tau": STR},
                  "ivp": {"-nsamples": INT, "-normalize": choice("tau", "range", "none"),
                          "-low": DOUBLE, "-high": DOUBLE}}
PYTHON_NAMES = {"-abs": "absolute"}


def _values(word, option):
    """An axis option's values.  A list whose second element is an option
    (`-algorithm {tricon -npts 25}`) is one value with options, not a list of
    values: no reference, algorithm or metric name starts with "-"."""
    values = split_list(word)
    if not values:
        raise TclError(f'{option} needs at least one value')
    if len(values) > 1 and values[1].startswith("-") and not _is_number(values[1]):
        return [word]
    return values


def _is_number(word):
    try:
        to_double(word)
    except TclError:
        return False
    return True


def _point(word):
    return [to_double(c) for c in split_list(word)]


def _reference(word):
    words = split_list(word)
    if not words:
        raise TclError("empty -reference value: give a function name or file PATH")
    name = FUNCTION_NAMES.get(words[0], words[0])
    if name == "file":
        if len(words) != 2:
            raise TclError(f'bad -reference "{word}": should be "file PATH"')
        return {"reference": "file", "file": words[1]}
    value = {"reference": name}
    i = 1
    while i < len(words):
        option = words[i]
        if option not in FUNCTION_OPTIONS:
            raise TclError(f'bad option "{option}" in -reference "{word}": must be '
                           f'{", ".join(FUNCTION_OPTIONS)}')
        count = max(1, FUNCTION_OPTIONS[option])
        if i + count >= len(words):
            raise TclError(f'value for "{option}" missing in -reference "{word}"')
        given = words[i + 1:i + 1 + count]
        if FUNCTION_OPTIONS[option] == 0:
            value[option[1:]] = to_double(given[0])
        elif count == 1:
            value[option[1:]] = _point(given[0])
        else:
            value[option[1:]] = [_point(w) for w in given]
        i += 1 + count
    return value


def _grid(word):
    sizes = split_list(word)
    return to_int(sizes[0]) if len(sizes) == 1 else [to_int(n) for n in sizes]


def _algorithm(word):
    words = split_list(word)
    if not words:
        raise TclError("empty -algorithm value: give march, track, tricon or splcon")
    opts = parse_options(words, {"-npts": INT}, start=1)
    return {"algorithm": words[0], "npts": opts["-npts"]} if opts else words[0]


def _metric(word):
    words = split_list(word)
    if not words or words[0] not in METRIC_OPTIONS:
        raise TclError(f'bad -metric "{word}": must start with one of '
                       f'{", ".join(METRIC_OPTIONS)}')
    name = words[0]
    opts = parse_options(words, {**METRIC_OPTIONS[name], "-label": STR}, start=1)
    label = opts.pop("-label", None)
    spec = {"metric": name}
    for option, value in opts.items():
        if option == "-tau" and value != "band":
            value = to_double(value)
        spec[PYTHON_NAMES.get(option, option[1:])] = value
    if label is None:
        label = name + ("_abs" if spec.get("absolute") else "_rel" if spec.get("relative") else "")
    return label, spec


def study_from_options(opts):
    """The Study that `sweep run`'s options describe."""
    from rqs.studies import Study
    from rqs.studies.measure import (
        DEFAULT_METRICS,
        check_point,
        reconstruct_and_measure,
    )

    if ("-grid" in opts) == ("-resample" in opts):
        raise TclError("sweep run needs -grid or -resample (one of them)")
    if "-tau" in opts and "-band" in opts:
        raise TclError("give -tau or -band, not both")
    axes = {"reference": [_reference(w) for w in _values(opts.get("-reference", "sphere"),
                                                          "-reference")]}
    if "-grid" in opts:
        axes["grid"] = [_grid(w) for w in _values(opts["-grid"], "-grid")]
    else:
        axes["resample"] = [to_double(w) for w in _values(opts["-resample"], "-resample")]
    axes["datatype"] = _values(opts.get("-datatype", "float"), "-datatype")
    if "-band" in opts:
        axes["band"] = [_point(w) for w in _values(opts["-band"], "-band")]
    else:
        axes["tau"] = [to_double(w) for w in _values(opts.get("-tau", "0.0"), "-tau")]
    axes["algorithm"] = [_algorithm(w) for w in _values(opts.get("-algorithm", "march"),
                                                         "-algorithm")]
    metrics = dict(DEFAULT_METRICS)
    if "-metric" in opts:
        metrics = {}
        for word in _values(opts["-metric"], "-metric"):
            label, spec = _metric(word)
            if label in metrics:
                raise TclError(f'two metrics are labelled "{label}": give one a -label')
            metrics[label] = spec
    fixed = {"metrics": metrics}
    if "-dense" in opts:
        fixed["dense"] = opts["-dense"]
    if "-inside" in opts:
        fixed["inside"] = opts["-inside"]
    study = Study(reconstruct_and_measure, axes, fixed=fixed, seed=opts.get("-seed", 0))
    for params in study.points():  # a bad name is an error now, not a table of failed rows
        check_point(params)
    return study


def _run(interp, argv):
    from rqs.modules.plugin import interactive
    from rqs.studies import run_study

    if len(argv) < 3:
        raise TclError(f'wrong # args: should be {USAGE}')
    opts = parse_options(argv, RUN_OPTIONS, start=3)
    study = study_from_options(opts)
    result = run_study(study, argv[2], jobs=opts.get("-jobs"),
                       scheduler=opts.get("-scheduler"),
                       status=bool(opts.get("-status") or interactive(interp)))
    return join_list(["points", str(len(result.rows)), "computed", str(result.computed),
                      "reused", str(result.reused), "failed", str(len(result.failed)),
                      "csv", result.csv, "jsonl", result.jsonl,
                      "seconds", format_double(round(result.seconds, 3))])


def _plot(interp, argv):
    from rqs.studies import plot_study

    if len(argv) < 4:
        raise TclError(f'wrong # args: should be {USAGE}')
    opts = parse_options(argv, PLOT_OPTIONS, start=4)
    for needed in ("-x", "-y"):
        if needed not in opts:
            raise TclError(f"sweep plot needs {needed} COLUMN")
    where = split_list(opts.get("-where", ""))
    if len(where) % 2:
        raise TclError(f'-where must be a dict of column value pairs, not "{opts["-where"]}"')
    log = {"auto": None, "yes": True, "no": False}[opts.get("-log", "auto")]
    paths = plot_study(argv[2], opts["-x"], opts["-y"], argv[3],
                       series=opts.get("-series", "algorithm"),
                       where=dict(zip(where[::2], where[1::2])), log=log,
                       title=opts.get("-title"))
    return join_list(paths)


def sweep_command(interp, argv):
    if len(argv) < 2:
        raise TclError(f'wrong # args: should be {USAGE}')
    subcommands = {"run": _run, "plot": _plot}
    if argv[1] not in subcommands:
        raise TclError(f'bad subcommand "{argv[1]}": must be plot or run')
    return subcommands[argv[1]](interp, argv)


def install(interp):
    from rqs.modules.registration import translated

    interp.register("sweep", translated(sweep_command))
