"""What a study is: the product of parameter axes, each point with its id and seed.

A point is a flat dict of parameters.  An axis contributes one key per point
(``"grid": [16, 32]``), or several when its values are dicts
(``"algorithm": ["march", {"algorithm": "tricon", "npts": 8}]``): an algorithm
with its options, a reference function with its own, moving together.

A point's id and seed come from its canonical form (JSON with sorted keys),
hashed with SHA-256, so they are the same in every process, on every machine
and in every run -- Python's ``hash()`` is salted per process and would not be.
"""

import hashlib
import itertools
import json
from collections.abc import Callable
from dataclasses import dataclass, field

from rqs.errors import InputError

ID = "point_id"  # the column a row's point id is in
# Columns every row has besides the parameters: no parameter may take their names.
RESERVED = (ID, "seed", "error", "seconds_total")


def canonical(params):
    """The point's parameters as one stable string (sorted keys, exact floats)."""
    try:
        return json.dumps(params, sort_keys=True, separators=(",", ":"), allow_nan=False)
    except (TypeError, ValueError) as exc:
        raise InputError(f"a study parameter must be a number, string, bool, "
                         f"list or dict of them (and finite): {exc}") from None


def _digest(params):
    return hashlib.sha256(canonical(params).encode()).digest()


def point_id(params):
    """The key a point's row is stored under: 16 hex digits of its hash."""
    return _digest(params).hex()[:16]


def point_seed(study_seed, params):
    """The point's Monte Carlo seed: SeedSequence of the study seed and the point's hash.

    A 32-bit integer, so it can be handed to any metric's ``seed`` (and to
    the shell's ``-seed``) and written in a table.
    """
    import numpy as np

    words = [int.from_bytes(_digest(params)[i:i + 4], "little") for i in range(0, 32, 4)]
    sequence = np.random.SeedSequence([int(study_seed), *words])
    return int(sequence.generate_state(1, np.uint32)[0])


def _axis_values(name, values):
    """An axis' values as the dicts they merge into a point."""
    if isinstance(values, (str, bytes, dict)) or not hasattr(values, "__iter__"):
        raise InputError(f'axis "{name}": give a list of values, not {values!r}')
    values = list(values)
    if not values:
        raise InputError(f'axis "{name}" has no values')
    result = []
    for value in values:
        if isinstance(value, dict):
            if name not in value:
                raise InputError(f'axis "{name}": the value {value!r} must set "{name}" '
                                 f'itself (the others are its options)')
            result.append(dict(value))
        else:
            result.append({name: value})
    return result


@dataclass(frozen=True)
class Study:
    """A study: ``point(params, seed) -> dict`` evaluated over the product of ``axes``.

    ``point`` must be a top-level function (it is pickled by name for the
    worker processes).  ``fixed`` holds the parameters every point shares;
    ``seed`` is the study seed from which every point's seed derives.
    """

    point: Callable[[dict, int], dict]
    axes: dict
    fixed: dict = field(default_factory=dict)
    seed: int = 0

    def __post_init__(self):
        if not callable(self.point):
            raise InputError(f"a study's point function must be callable, not {self.point!r}")
        if not isinstance(self.seed, int) or isinstance(self.seed, bool) or self.seed < 0:
            raise InputError(f"the study seed must be a non-negative integer, not {self.seed!r}")
        if not self.axes:
            raise InputError("a study needs at least one axis")
        for name, values in self.axes.items():
            _axis_values(name, values)

    @property
    def function_name(self):
        return f"{self.point.__module__}.{self.point.__qualname__}"

    def points(self):
        """Every point's parameters, in the order of the axes' product (last axis fastest)."""
        expanded = [_axis_values(name, values) for name, values in self.axes.items()]
        result = []
        for combination in itertools.product(*expanded):
            params = dict(self.fixed)
            owner = {key: "the fixed parameters" for key in params}
            for axis, part in zip(self.axes, combination):
                for key, value in part.items():
                    if key in owner:
                        raise InputError(f'parameter "{key}" is set by {owner[key]} '
                                         f'and by axis "{axis}"')
                    owner[key] = f'axis "{axis}"'
                    params[key] = value
            clash = sorted(set(params) & set(RESERVED))
            if clash:
                raise InputError(f"{', '.join(clash)} cannot be a parameter: every row has "
                                 f"that column ({', '.join(RESERVED)})")
            result.append(params)
        ids = [point_id(p) for p in result]
        if len(set(ids)) != len(ids):
            raise InputError("the study has the same point twice: an axis repeats a value")
        return result

    def describe(self):
        """What identifies the study's rows in an output file (checked on resume)."""
        return {"function": self.function_name, "seed": self.seed}

