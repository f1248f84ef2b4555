"""Study files: a base case plus ``[sweep]`` of dotted case keys, expanded into points and checked.

Values are arrays, ``{start, stop, num, scale}`` or ``{range = [first, last(, step)]}`` tables; nothing is
evaluated, and every point's case is built before any work starts. Study files: ``docs/scaling.md``.
"""

from __future__ import annotations

import copy
import itertools
import json
import math
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Callable, Mapping, Sequence

from ..io.case import DEFAULT_CASE, Case, case_from_mapping, read_toml
from ..errors import InputError
from ..validation import check_keys

__all__ = ["StudySpec", "load_study", "study_from_mapping", "sweep_values", "set_dotted",
           "WHEEL_SETS", "KEY_UNITS"]

_STUDY_KEYS = {"case", "base", "sweep", "outputs", "mode", "title"}
_MODES = ("product", "zip")

#: Units of the usual swept keys (coordinate ``units`` attributes).
KEY_UNITS = {
    "motion.speed": "m/s",
    "track.sleeper_spacing": "m",
    "track.pad.stiffness": "N/m",
    "track.pad.loss_factor": "1",
    "track.sleeper.mass": "kg",
    "track.ballast.stiffness": "N/m",
    "track.ballast.loss_factor": "1",
    "track.rail.density": "kg/m^3",
    "track.rail.youngs_modulus": "Pa",
    "track.rail.shear_modulus": "Pa",
    "track.rail.area": "m^2",
    "track.rail.second_moment": "m^4",
    "track.rail.loss_factor": "1",
    "track.damping_reference_frequency": "Hz",
    "roughness.amplitude": "m",
    "roughness.wavelength": "m",
    "roughness.frequency": "Hz",
    "roughness.phase": "rad",
    "roughness.seed": "1",
    "roughness.period_bays": "1",
    "solver.harmonics": "1",
}


def _wheel_sets() -> dict[str, list[dict[str, float]]]:
    from ..components.presets import load_preset

    positions = load_preset("paper")["locomotive"]["positions"]
    return {"single": [{"position": 0.0}], "locomotive": [{"position": float(a)} for a in positions]}


#: Wheel-set presets accepted by a ``"wheels"`` sweep (names -> arrays of wheel tables).
WHEEL_SETS = ("single", "locomotive")


def _number(key: str, name: str, value: Any) -> float:
    if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value):
        raise InputError(f"sweep {key!r}: {name} must be a finite number, got {value!r}")
    return float(value)


def _integer(key: str, name: str, value: Any) -> int:
    if isinstance(value, bool) or not isinstance(value, int):
        raise InputError(f"sweep {key!r}: {name} must be an integer, got {value!r}")
    return int(value)


def _linspace_args(key: str, table: Mapping[str, Any]) -> tuple[float, float, int, str]:
    """The checked ``start, stop, num, scale`` of a ``{start, stop, num, scale}`` table."""
    check_keys(f"sweep.{key}", table, {"start", "stop", "num", "scale"})
    for name in ("start", "stop", "num"):
        if name not in table:
            raise InputError(f"sweep {key!r}: a range table needs start, stop and num (missing {name})")
    start = _number(key, "start", table["start"])
    stop = _number(key, "stop", table["stop"])
    num = _integer(key, "num", table["num"])
    if num <= 0:
        raise InputError(f"sweep {key!r}: num must be an integer >= 1, got {num}")
    scale = table.get("scale", "linear")
    if scale not in ("linear", "log"):
        raise InputError(f"sweep {key!r}: scale must be 'linear' or 'log', got {scale!r}")
    if scale == "log" and num > 1 and (start <= 0 or stop <= 0):
        raise InputError(f"sweep {key!r}: scale = 'log' needs start > 0 and stop > 0")
    return start, stop, num, scale


def _linspace(key: str, table: Mapping[str, Any]) -> list[float]:
    start, stop, num, scale = _linspace_args(key, table)
    if num == 1:
        return [start]
    if scale == "log":
        a, b = math.log(start), math.log(stop)
        vals = [math.exp(a + (b - a) * i / (num - 1)) for i in range(num)]
        vals[0], vals[-1] = start, stop
        return vals
    return [start + (stop - start) * i / (num - 1) for i in range(num)]


def _int_range(key: str, table: Mapping[str, Any]) -> range:
    check_keys(f"sweep.{key}", table, {"range"})
    r = table["range"]
    if not isinstance(r, list) or len(r) not in (2, 3):
        raise InputError(f"sweep {key!r}: range must be [first, last] or [first, last, step], got {r!r}")
    first, last = _integer(key, "range first", r[0]), _integer(key, "range last", r[1])
    step = _integer(key, "range step", r[2]) if len(r) == 3 else 1
    if step <= 0:
        raise InputError(f"sweep {key!r}: range step must be an integer >= 1, got {step}")
    if last < first:
        raise InputError(f"sweep {key!r}: range [{first}, {last}] is empty (last < first)")
    return range(first, last + 1, step)


def _count(key: str, spec: Any) -> int:
    """The number of values of one swept key, checked as `sweep_values` does, without making them."""
    if isinstance(spec, Mapping):
        return len(_int_range(key, spec)) if "range" in spec else _linspace_args(key, spec)[2]
    return len(sweep_values(key, spec))


def _check_size(counts: Sequence[tuple[str, int]], mode: str) -> None:
    """Refuse a sweep whose points could not be held, before any value is made (`check_study` sizes the rest).

    The estimate is that of the points' cases alone (`fourail.resources.estimate_study` without outputs), a
    lower bound of the whole study's.
    """
    from ..resources import check_memory, estimate_study

    if mode == "zip" and len({n for _, n in counts}) > 1:
        sizes = ", ".join(f"{k}: {n}" for k, n in counts)
        raise InputError(f"sweep mode = 'zip' needs arrays of equal length, got {sizes}")
    points = counts[0][1] if mode == "zip" and counts else math.prod(n for _, n in counts)
    sizes = ", ".join(f"{k!r}: {n}" for k, n in counts)
    check_memory(f"this study of {points} points ({mode}; {sizes} values)", estimate_study(points, 0.0),
                 "sweep fewer values (or split the study into several)")


def sweep_values(key: str, spec: Any) -> list[Any]:
    """The values of one swept key, in order (wheel-set names stay names).

    Parameters
    ----------
    key : str
        The dotted case key (for messages; ``"wheels"`` accepts preset names).
    spec : list or mapping
        An array of values, a ``{start, stop, num, scale}`` table or a ``{range}`` table.

    Returns
    -------
    list
    """
    if isinstance(spec, list):
        if not spec:
            raise InputError(f"sweep {key!r}: the list of values is empty")
        if key == "wheels":
            for v in spec:
                if isinstance(v, str) and v not in WHEEL_SETS:
                    raise InputError(f"sweep 'wheels': unknown wheel set {v!r}; known: {', '.join(WHEEL_SETS)}")
        return list(spec)
    if isinstance(spec, Mapping):
        return list(_int_range(key, spec)) if "range" in spec else _linspace(key, spec)
    raise InputError(f"sweep {key!r}: give an array of values, a {{start, stop, num}} table "
                     f"or a {{range = [first, last]}} table, got {spec!r}")


def set_dotted(mapping: dict[str, Any], key: str, value: Any) -> None:
    """Set `key` (dotted path, integer parts index arrays) in a nested case mapping, in place.

    Parameters
    ----------
    mapping : dict
        The case tables (modified).
    key : str
        E.g. ``"track.pad.stiffness"`` or ``"wheels.1.mass"``; missing tables are made.
    value : any
        The value (``"wheels"`` with a wheel-set name takes that set's tables).
    """
    if key == "wheels" and isinstance(value, str):
        value = _wheel_sets()[value]
    parts = key.split(".")
    if not all(parts):
        raise InputError(f"sweep key {key!r} is not a dotted path like 'track.pad.stiffness'")
    node: Any = mapping
    for i, part in enumerate(parts[:-1]):
        node = _child(node, part, key, parts[i + 1].isdigit())
    last = parts[-1]
    if isinstance(node, list):
        idx = _index(node, last, key)
        node[idx] = copy.deepcopy(value)
    elif isinstance(node, dict):
        node[last] = copy.deepcopy(value)
    else:
        raise InputError(f"sweep key {key!r}: {'.'.join(parts[:-1])} is not a table")


def _index(node: list, part: str, key: str) -> int:
    if not part.isdigit() or int(part) >= len(node):
        raise InputError(f"sweep key {key!r}: {part!r} is not an index of an array of {len(node)} tables")
    return int(part)


def _child(node: Any, part: str, key: str, want_list: bool) -> Any:
    if isinstance(node, list):
        return node[_index(node, part, key)]
    if not isinstance(node, dict):
        raise InputError(f"sweep key {key!r}: {part!r} is inside a value that is not a table")
    if part not in node:
        if part == "wheels":
            node[part] = copy.deepcopy(DEFAULT_CASE["wheels"])
        else:
            node[part] = [] if want_list else {}
    return node[part]


def label(value: Any) -> Any:
    """A coordinate label for a swept value: numbers and strings as they are, tables as JSON.

    Parameters
    ----------
    value : any (a swept value)

    Returns
    -------
    float, int or str
    """
    if isinstance(value, bool):
        return str(value).lower()
    if isinstance(value, (int, float, str)):
        return value
    return json.dumps(value, sort_keys=True)


@dataclass(frozen=True)
class StudySpec:
    """A checked study: base case, swept keys and values, outputs.

    Parameters
    ----------
    base : dict
        The base case's tables (a case-file mapping).
    sweep : tuple of (str, tuple)
        Swept dotted keys and their values, in file order.
    outputs : tuple of str (output variable names)
    mode : {"product", "zip"} (full factorial or paired values)
    folder : str (folder that relative file names of the base case refer to)
    title : str
    """

    base: dict
    sweep: tuple
    outputs: tuple = ("force_components",)
    mode: str = "product"
    folder: str = "."
    title: str = ""

    @property
    def keys(self) -> tuple[str, ...]:
        """The swept keys, in order."""
        return tuple(k for k, _ in self.sweep)

    @property
    def shape(self) -> tuple[int, ...]:
        """Points per dimension (``product``: one per key; ``zip``: one)."""
        if not self.sweep:
            return (1,)
        if self.mode == "zip":
            return (len(self.sweep[0][1]),)
        return tuple(len(v) for _, v in self.sweep)

    @property
    def size(self) -> int:
        """Number of points."""
        return math.prod(self.shape)

    def point_values(self) -> list[dict[str, Any]]:
        """Swept values ``{key: value}`` of every point, in C order of `shape`."""
        if not self.sweep:
            return [{}]
        if self.mode == "zip":
            return [dict(zip(self.keys, vals)) for vals in zip(*(v for _, v in self.sweep))]
        return [dict(zip(self.keys, vals)) for vals in itertools.product(*(v for _, v in self.sweep))]

    def point_mapping(self, values: Mapping[str, Any]) -> dict[str, Any]:
        """The case mapping of one point: the base case with the swept values set.

        Parameters
        ----------
        values : mapping (``{dotted key: value}``)

        Returns
        -------
        dict
        """
        spec = copy.deepcopy(self.base)
        for key, value in values.items():
            set_dotted(spec, key, value)
        return spec

    def _case(self, values: Mapping[str, Any]) -> Case:
        """The `Case` of the point of swept `values`; an error names the point."""
        try:
            case = case_from_mapping(self.point_mapping(values), self.folder)
            case.roughness.period_bays(case.layout_track.period)  # e.g. a wavelength of no period of this L
            if case.layout is not None:
                from .outputs import get_output

                refused = [n for n in self.outputs if not get_output(n).supercell]
                if refused:
                    raise InputError("[track.supercell] / [[track.dampers]]: the outputs "
                                     f"{', '.join(refused)} do not take a super-cell track")
            return case
        except InputError as exc:
            where = ", ".join(f"{k} = {label(v)}" for k, v in values.items())
            raise InputError(f"sweep point ({where}): {exc}") from None

    def cases(self, progress: Callable[[float], None] | None = None) -> list[Case]:
        """Every point's `Case` (C order of `shape`), built and checked before any work; errors name the point.

        Parameters
        ----------
        progress : callable, optional
            Called with the number of points built so far, every 1000 points and at the end.

        Returns
        -------
        list of Case
        """
        out, seen = [], {}
        for i, values in enumerate(self.point_values()):
            marker = json.dumps(self.point_mapping(values), sort_keys=True, default=str)
            if marker not in seen:
                seen[marker] = self._case(values)
            out.append(seen[marker])
            if progress is not None and (i + 1) % 1000 == 0:
                progress(i + 1)
        if progress is not None:
            progress(len(out))
        return out

    def sample_cases(self) -> list[Case]:
        """The cases of a few points: the first and the last, and each swept key at its first and last value.

        They give the study's output shape and memory (`fourail.studies.run.check_study`) before the cases of
        every point are built.

        Returns
        -------
        list of Case
        """
        if not self.sweep:
            return [self._case({})]
        first = {k: v[0] for k, v in self.sweep}
        points = [first, {k: v[-1] for k, v in self.sweep}]
        if self.mode == "product":
            points += [{**first, k: v[-1]} for k, v in self.sweep]
        return [self._case(values) for values in points]

    def to_dict(self) -> dict[str, Any]:
        """JSON-ready form (stored in the Dataset's attributes and the resume folder)."""
        return {"title": self.title, "base": self.base, "mode": self.mode, "outputs": list(self.outputs),
                "sweep": [[k, list(v)] for k, v in self.sweep]}


def study_from_mapping(spec: Mapping[str, Any], folder: str | Path = ".") -> StudySpec:
    """Check a study-file mapping and expand its sweep.

    Parameters
    ----------
    spec : mapping (the study file's tables)
    folder : str or Path
        The study file's folder (relative ``case`` and data file names).

    Returns
    -------
    StudySpec
    """
    from .outputs import check_outputs

    check_keys("study", spec, _STUDY_KEYS)
    folder = Path(folder)
    if "case" in spec and "base" in spec:
        raise InputError("study: give either case = \"file.toml\" or a [base] table, not both")
    if "case" in spec:
        if not isinstance(spec["case"], str):
            raise InputError(f"study.case must be a file name, got {spec['case']!r}")
        path = folder / spec["case"]
        base, case_folder = read_toml(path), path.parent
    else:
        base = spec.get("base", DEFAULT_CASE)
        if not isinstance(base, Mapping):
            raise InputError(f"study.base must be a table of case tables ([base.track], [base.solver], ...), "
                             f"got {base!r}")
        base = dict(base)
        case_folder = folder
    sweep = spec.get("sweep", {})
    if not isinstance(sweep, Mapping):
        raise InputError(f"[sweep] must be a table of swept keys, e.g. \"motion.speed\" = [20, 40], got {sweep!r}")
    sweep = dict(sweep)
    mode = sweep.pop("mode", spec.get("mode", "product"))
    if mode not in _MODES:
        raise InputError(f"sweep.mode must be 'product' or 'zip', got {mode!r}")
    _check_size([(str(k), _count(str(k), v)) for k, v in sweep.items()], mode)  # before the values are made
    items = tuple((str(k), tuple(sweep_values(str(k), v))) for k, v in sweep.items())
    outputs = spec.get("outputs", ["force_components"])
    outputs = check_outputs(outputs)
    title = spec.get("title", base.get("title", ""))
    if not isinstance(title, str):
        raise InputError(f"title must be a string (free text), got {title!r}")
    if not items:
        raise InputError("[sweep] has no swept key: a study needs at least one, e.g. \"motion.speed\" = [20, 40] "
                         "(fourail run solves a single case)")
    return StudySpec(base=base, sweep=items, outputs=outputs, mode=mode, folder=str(case_folder), title=title)


def load_study(path: str | Path) -> StudySpec:
    """Read a study file (TOML); errors are one line naming the file and key.

    Parameters
    ----------
    path : str or Path

    Returns
    -------
    StudySpec
    """
    path = Path(path)
    spec = read_toml(path, "study file")  # its errors name the file
    try:
        return study_from_mapping(spec, path.parent)
    except InputError as exc:
        raise InputError(f"{path}: {exc}") from None


def sweep_from_arguments(sweep: Mapping[str, Any] | Sequence[tuple[str, Any]], mode: str) -> dict[str, Any]:
    """Library form of ``[sweep]``: a mapping (or pairs) of dotted key -> values, plus the mode.

    Parameters
    ----------
    sweep : mapping or sequence of (str, values)
        As ``[sweep]`` of a study file.
    mode : {"product", "zip"} (full factorial or paired)

    Returns
    -------
    dict
    """
    table = dict(sweep.items() if isinstance(sweep, Mapping) else sweep)
    table["mode"] = mode
    return table
