"""Hostile-input generators and checks shared by the fuzz tests (`test_fuzz`).

Every generated input goes through the command line (`fourail.cli.main`) as a
user would give it; an example passes when the command either succeeds with
finite numbers or refuses with exit status 2 and one line ``fourail: error:
...`` (argparse's own usage errors: its two-line message, status 2), prints
no traceback, leaves no output behind when it refuses, and finishes within
`TIME_LIMIT` seconds (where ``os.fork`` exists, each example runs in a forked
child that is killed at the limit, so that a hang fails the example instead of
stopping the run).
"""

from __future__ import annotations

import io
import json
import math
import os
import signal
import tempfile
import time
import traceback
import warnings
from contextlib import redirect_stderr, redirect_stdout
from pathlib import Path
from typing import Callable

from hypothesis import strategies as st

from fourail.cli import main

#: Examples checked, per kind (read by the slow tests to report the count).
COUNT: dict[str, int] = {}
#: Wall time spent in the examples, per kind [s].
SECONDS: dict[str, float] = {}
#: Longest time an example may take [s]; beyond it the example fails as a hang.
TIME_LIMIT = 20.0
#: The same for `fourail growth`: its largest accepted run (``--updates`` at `fourail.growth.evolution.MAX_UPDATES`,
#: one solve and wear step each) takes 10 s on a quiet machine and twice that on a loaded one, which is not a hang.
GROWTH_TIME_LIMIT = 90.0

# -- values ------------------------------------------------------------------------------------

_NUMBERS = st.one_of(
    st.floats(allow_nan=True, allow_infinity=True),
    st.floats(min_value=-1e3, max_value=1e3),
    st.integers(min_value=-10**20, max_value=10**20),
    st.sampled_from([0, -1, 1e-300, 1e300, 0.6, 40.0, 1e9, 100e3, 1350.0]),
)
_TOML_VALUES = st.one_of(
    _NUMBERS,
    st.booleans(),
    st.text(max_size=12),
    st.sampled_from(["hysteretic", "constant", "viscous", "causal", "viscus", "paper", "harmonic", "spectrum",
                     "profile", "smooth", "harmonics", "iso3095", "timoshenko", "none", "static", ""]),
    st.lists(_NUMBERS, max_size=3),
)

_KEYS = {
    "": ["title", "track", "wheels", "motion", "roughness", "solver", "timedomain", "noise", "bogus"],
    "track": ["preset", "damping", "damping_reference_frequency", "damping_band", "damping_stiffness_at",
              "sleeper_spacing", "rail", "pad", "ballast", "sleeper", "extra", "supercell", "dampers"],
    "track.supercell": ["bays", "spacings", "sleepers", "extra"],
    "track.rail": ["density", "youngs_modulus", "shear_modulus", "loss_factor", "area", "second_moment",
                   "shear_coefficient", "theory"],
    "track.pad": ["stiffness", "loss_factor"],
    "track.ballast": ["stiffness", "loss_factor"],
    "track.sleeper": ["mass"],
    "motion": ["speed", "acceleration"],
    "solver": ["harmonics", "rtol", "extra_segments", "method"],
    "roughness": ["type", "amplitude", "wavelength", "frequency", "phase", "period_bays", "shortest_wavelength",
                  "preset", "seed", "realisations", "file", "components"],
    "timedomain": ["periods", "harmonics", "lead_in_time"],
    "noise": ["rail_perimeter", "sleeper_length", "wheel_radius", "receiver_distance", "vehicles", "train_length",
              "fmin", "fmax", "rtol", "patch_half_length", "rail_radiation", "extra"],
}


def _toml_value(v) -> str:
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, float):
        if math.isnan(v):
            return "nan"
        if math.isinf(v):
            return "inf" if v > 0 else "-inf"
        return repr(v)
    if isinstance(v, int):
        return str(v)
    if isinstance(v, str):
        return json.dumps(v)
    return "[" + ", ".join(_toml_value(x) for x in v) + "]"


@st.composite
def case_texts(draw) -> bytes:
    """A case file: random tables and keys of the case format with hostile values, or mangled bytes."""
    kind = draw(st.sampled_from(["tables", "tables", "tables", "bytes", "truncated"]))
    if kind == "bytes":
        return draw(st.binary(max_size=200))
    lines = []
    # small solves by default, so that a valid case runs in a moment
    base = {"solver": {"harmonics": draw(st.sampled_from([1, 3, 5]))}}
    for section in draw(st.lists(st.sampled_from(list(_KEYS)), max_size=4, unique=True)):
        keys = draw(st.lists(st.sampled_from(_KEYS[section]), max_size=3, unique=True))
        if section:
            lines.append(f"[{section}]")
        for k in keys:
            lines.append(f"{k} = {_toml_value(draw(_TOML_VALUES))}")
    if "solver" not in [ln.strip("[]") for ln in lines if ln.startswith("[")] and draw(st.booleans()):
        lines.append(f"[solver]\nharmonics = {base['solver']['harmonics']}")
    if draw(st.integers(0, 5)) == 0:  # a super-cell's sleeper or a rail damper with hostile keys
        header = draw(st.sampled_from(["[[track.supercell.sleepers]]", "[[track.dampers]]"]))
        keys = (["index", "pad", "ballast", "sleeper", "extra"] if "sleepers" in header else
                ["position", "mass", "stiffness", "tuned_frequency", "loss_factor", "extra"])
        lines.append(header)
        for k in draw(st.lists(st.sampled_from(keys), max_size=4, unique=True)):
            lines.append(f"{k} = {_toml_value(draw(_TOML_VALUES))}")
    if draw(st.booleans()):
        lines.append("[[wheels]]")
        lines.append(f"position = {_toml_value(draw(_NUMBERS))}")
    text = "\n".join(lines) + "\n"
    if kind == "truncated":
        text = text[: draw(st.integers(0, len(text)))]
    return text.encode()


_CELL = st.one_of(
    st.floats(allow_nan=True, allow_infinity=True).map(repr),
    st.floats(min_value=-5, max_value=5).map(repr),
    st.sampled_from(["", "x", "nan", "inf", "1e-6", "0", "-0.0", "0.6", "1,2", " "]),
)


@st.composite
def csv_texts(draw, header: str) -> bytes:
    """A two-column CSV: the right header or another, hostile rows, duplicates, unsorted, blank lines."""
    kind = draw(st.sampled_from(["rows", "rows", "grid", "bytes"]))
    if kind == "bytes":
        return draw(st.binary(max_size=200))
    lines = [draw(st.sampled_from([header, header, "a,b", "", "# comment", header + ",extra"]))]
    if kind == "grid":
        n = draw(st.integers(0, 40))
        dx = draw(st.sampled_from([0.01, 0.015, -0.01, 0.0, 0.6 / 7]))
        for i in range(n):
            z = draw(st.one_of(st.floats(min_value=-1e-4, max_value=1e-4), st.floats(allow_nan=True)))
            lines.append(f"{i * dx!r},{z!r}")
        if n and draw(st.booleans()):
            j = draw(st.integers(0, n - 1))
            lines[1 + j] = draw(st.sampled_from(["nan,0", "x,y", "", "1", "0,0,0"]))
    else:
        for _ in range(draw(st.integers(0, 12))):
            lines.append(",".join(draw(st.lists(_CELL, min_size=1, max_size=3))))
    return ("\n".join(lines) + "\n").encode()


_OPTION_VALUES = st.one_of(
    _NUMBERS.map(str),
    st.sampled_from(["1,2,3", "100,,500", "-3:3", "3:-3", "a:b", "0", "1e400", "nan", "", "--json", "10:5:1",
                     "20:80:10", "40", "0.0001", "1e9"]),
    st.text(max_size=8),
)
_COMMAND_OPTIONS = {
    "receptance": ["--frequencies", "--fmin", "--fmax", "--points", "--positions", "--speed", "--orders",
                   "--offset", "--damping"],
    "roughness": ["--preset", "--period-bays", "--sleeper-spacing", "--seed", "--samples"],
    "run": ["--speed", "--harmonics"],
    "bands": ["--speed", "--harmonics", "--wheel"],
}


@st.composite
def cli_arguments(draw) -> list[str]:
    """A command with random options and values (kept to commands that answer in a moment)."""
    cmd = draw(st.sampled_from(list(_COMMAND_OPTIONS)))
    argv = [cmd]
    for opt in draw(st.lists(st.sampled_from(_COMMAND_OPTIONS[cmd] + ["--json", "--bogus"]), max_size=4)):
        argv.append(opt)
        if opt not in ("--json",):
            argv.append(draw(_OPTION_VALUES))
    if cmd == "receptance" and "--frequencies" not in argv and "--points" not in argv:
        argv += ["--frequencies", draw(st.sampled_from(["100", "0,500", "1950", "5000"]))]
    if cmd == "run" and "--harmonics" not in argv:
        argv += ["--harmonics", "3"]
    if cmd == "roughness" and draw(st.booleans()):
        argv += ["--realise", "--out", "OUT/profile.csv"]
    if cmd in ("run", "bands") and draw(st.booleans()):
        argv += ["--out", "OUT/results"]
    return argv


# -- study files ------------------------------------------------------------------------------------

# swept keys and values a user would give (the hostile ones are mixed in by `_swept`)
_PLAUSIBLE = {
    "motion.speed": st.floats(10, 100),
    "track.sleeper_spacing": st.floats(0.5, 0.7),
    "track.pad.stiffness": st.floats(1e8, 2e9),
    "track.pad.loss_factor": st.floats(0.0, 0.5),
    "track.sleeper.mass": st.floats(50, 300),
    "track.ballast.stiffness": st.floats(1e7, 1e9),
    "track.rail.loss_factor": st.floats(0.0, 0.1),
    "track.damping": st.sampled_from(["hysteretic", "constant", "viscous", "causal"]),
    "track.damping_reference_frequency": st.floats(10, 5000),
    "roughness.amplitude": st.floats(1e-7, 1e-4),
    "roughness.wavelength": st.floats(0.3, 3.0),
    "solver.harmonics": st.integers(1, 4),  # small truncations: a valid K of hundreds is long, not hostile
    "wheels": st.sampled_from(["single", "locomotive"]),
    "wheels.0.mass": st.floats(500, 2000),
    "wheels.0.position": st.floats(-5, 5),
}
_ODD_KEYS = ["roughness.seed", "roughness.type", "roughness.period_bays", "solver.rtol", "wheels.1.position",
             "wheels.x.mass", "wheels.9.mass", "motion", "motion.speed.x", "track.bogus", "bogus", "", ".",
             "track..pad", "title", "mode", "track.pad"]
# a range's num: small valid sizes, non-positive and non-integers, and sizes no study can hold (the sizes in
# between are valid studies of thousands of points: long, not hostile)
_NUM = st.one_of(
    st.integers(1, 3),
    st.sampled_from([0, -1, -10**20, 2.5, 3.0, "3", True, math.nan, math.inf, 1e300, 10**6, 10**7, 10**9,
                     10**12, 10**18, 2**63 - 1, -2**63]),
)
_RANGE_ITEM = st.one_of(st.integers(-3, 3), st.sampled_from([10**6, 10**9, 10**18, 2**63 - 1, -2**63, 1.5,
                                                             math.nan, "1", False]))
_SWEEP_SCALAR = st.one_of(_NUMBERS, st.sampled_from(["single", "locomotive", "bogus", "", "40", "hysteretic",
                                                     "harmonic", "smooth", "nan"]), st.booleans())


def _inline(v) -> str:
    """A TOML inline value of numbers, strings, booleans, arrays and tables."""
    if isinstance(v, dict):
        return "{" + ", ".join(f"{json.dumps(k)} = {_inline(x)}" for k, x in v.items()) + "}"
    if isinstance(v, list):
        return "[" + ", ".join(_inline(x) for x in v) + "]"
    return _toml_value(v)


@st.composite
def _swept(draw, key: str, hostile: bool = True):
    """The value of one swept key: an array, a {start, stop, num(, scale)} table, a {range} table or junk.

    Without `hostile`, an array or a {start, stop, num} table of values a user would give.
    """
    good = _PLAUSIBLE.get(key, _SWEEP_SCALAR)
    if not hostile:
        if draw(st.integers(0, 3)):
            return draw(st.lists(good, min_size=1, max_size=3))
        start, stop = draw(good), draw(good)
        if isinstance(start, str) or isinstance(stop, str):
            return [start, stop]
        return {"start": start, "stop": stop, "num": draw(st.integers(1, 3))}
    value = st.one_of(good, good, good, _SWEEP_SCALAR)
    form = draw(st.sampled_from(["list"] * 4 + ["linspace"] * 3 + ["range", "scalar", "table"]))
    if form == "list":
        if key == "wheels" and draw(st.integers(0, 1)) == 0:
            wheel = st.fixed_dictionaries({}, optional={"position": _NUMBERS, "mass": _NUMBERS, "bogus": _NUMBERS})
            value = st.one_of(value, st.lists(wheel, max_size=2))
        return draw(st.lists(value, min_size=draw(st.sampled_from([0, 1, 1, 1, 1])), max_size=3))
    if form == "linspace":
        table = draw(st.fixed_dictionaries({}, optional={
            "start": value, "stop": value, "num": _NUM,
            "scale": st.sampled_from(["linear", "log", "Log", "", 1]), "step": _NUMBERS}))
        if draw(st.integers(0, 3)):  # mostly complete tables, so that the values are reached
            table.setdefault("start", draw(value))
            table.setdefault("stop", draw(value))
            table.setdefault("num", draw(_NUM))
            table.pop("step", None)
        return table
    if form == "range":
        r = draw(st.one_of(st.lists(_RANGE_ITEM, min_size=2, max_size=3), st.lists(_RANGE_ITEM, max_size=4),
                           _NUMBERS))
        return {"range": r, **({"num": draw(_NUM)} if not draw(st.integers(0, 5)) else {})}
    if form == "scalar":
        return draw(value)
    return {}


_FAULTS = ["value", "value", "value", "value", "key", "key", "top key", "outputs", "mode", "duplicate",
           "base keys", "base table", "case", "no sweep", "sweep type", "title", "order"]


@st.composite
def study_texts(draw) -> tuple[bytes, bytes | None]:
    """A study file and, when it names one, its base case file (``case.toml``).

    A quarter valid: a small base case (``harmonics`` 1 to 3), outputs and a ``[sweep]`` of one to three
    keys with values a user would give; a half with one fault: hostile swept values (arrays,
    ``{start, stop, num}`` and ``{range}`` tables with huge or non-positive ``num``, NaN, wrong types,
    swapped or empty ranges), an unknown or malformed key, a bad output, mode or title, a duplicate key, an
    empty table, hostile base-case keys, a missing case file; else several faults at once, random bytes or
    truncated text.
    """
    kind = draw(st.sampled_from(["valid"] * 4 + ["one"] * 8 + ["wild"] * 2 + ["bytes", "truncated"]))
    if kind == "bytes":
        return draw(st.binary(max_size=300)), None
    faults = {"valid": set(), "one": {draw(st.sampled_from(_FAULTS))}}.get(kind)
    if faults is None:
        faults = set(draw(st.lists(st.sampled_from(_FAULTS), min_size=2, max_size=5)))
    top, tables, case = [], [], None
    harmonics = draw(st.integers(1, 3))
    base = draw(st.sampled_from(["base"] * 3 + ["case"]))
    if "case" in faults:
        base = draw(st.sampled_from(["case", "both", "neither"]))
    if base in ("case", "both"):
        name = draw(st.sampled_from(["missing.toml", "", ".", 5, "case.toml"])) if "case" in faults else "case.toml"
        top.append(f"case = {_toml_value(name)}")
        case = f"[solver]\nharmonics = {harmonics}\n".encode()
        if "case" in faults and draw(st.booleans()):
            case = draw(case_texts())
    if base in ("base", "both"):
        base_tables = {"solver": [f"harmonics = {harmonics}"]}
        if draw(st.integers(0, 2)) == 0:  # a harmonic roughness, so that the roughness keys are used
            base_tables["roughness"] = ['type = "harmonic"', "amplitude = 1e-6", "wavelength = 0.6"]
        if "base keys" in faults:
            for section in draw(st.lists(st.sampled_from([k for k in _KEYS if k]), min_size=1, max_size=2,
                                         unique=True)):
                for k in draw(st.lists(st.sampled_from(_KEYS[section]), min_size=1, max_size=2, unique=True)):
                    base_tables.setdefault(section, []).append(f"{k} = {_toml_value(draw(_TOML_VALUES))}")
        if "base table" in faults:
            base_tables[draw(st.sampled_from(["bogus", "track.pad", "wear", "sweep"]))] = []
        for section, lines in base_tables.items():
            tables.append(f"[base.{section}]")
            tables += lines
    names = ["force_components", "force_bands", "equivalent_roughness"]
    if "outputs" in faults:
        outputs = draw(st.one_of(st.lists(st.sampled_from(names + ["bogus", "", 5]), max_size=3),
                                 st.sampled_from(["force_bands", 5, True, "bogus", []])))
        top.append(f"outputs = {_inline(outputs)}")
    elif draw(st.booleans()):
        top.append(f"outputs = {_inline(draw(st.lists(st.sampled_from(names), min_size=1, max_size=3, unique=True)))}")
    if "mode" in faults:
        top.append(f"mode = {_inline(draw(st.sampled_from(['product', 'zip', 'bogus', 1, 'Zip', ''])))}")
    if "title" in faults:
        top.append(f"title = {_inline(draw(st.sampled_from([5, '', True, [1], 'a study'])))}")
    elif draw(st.integers(0, 3)) == 0:
        top.append('title = "a study"')
    if "top key" in faults:
        top.append(f"{draw(st.sampled_from(['bogus', 'harmonics', 'outputs_', 'Sweep']))} = "
                   f"{_toml_value(draw(_TOML_VALUES))}")
    keys = list(_PLAUSIBLE) * 3 + _ODD_KEYS if "key" in faults else list(_PLAUSIBLE)
    chosen = draw(st.lists(st.sampled_from(keys), min_size=1, max_size=3, unique=True))
    if "key" in faults and not set(chosen) & set(_ODD_KEYS):
        chosen[0] = draw(st.sampled_from(_ODD_KEYS))
    hostile = draw(st.integers(0, len(chosen) - 1)) if "value" in faults else -1
    sweep = [f"{json.dumps(key)} = {_inline(draw(_swept(key, hostile=i == hostile or key in _ODD_KEYS)))}"
             for i, key in enumerate(chosen)]
    if "mode" in faults and draw(st.booleans()):
        sweep.append(f"mode = {_inline(draw(st.sampled_from(['product', 'zip', 'Zip', 0])))}")
    if "duplicate" in faults:
        sweep.append(draw(st.sampled_from(sweep)))
    if "no sweep" in faults:
        sweep = []
    if "sweep type" in faults:
        top.append("sweep = " + draw(st.sampled_from(["5", "[]", '"motion.speed"', "{}", "[1, 2]", "true",
                                                      '[["motion.speed", [40]]]'])))
    else:
        tables.append("[sweep]")
        tables += sweep
    lines = top + tables
    if "order" in faults:
        lines = draw(st.permutations(lines))
    text = "\n".join(lines) + "\n"
    if kind == "truncated":
        text = text[: draw(st.integers(0, len(text)))]
    return text.encode(), case


@st.composite
def study_arguments(draw) -> list[str]:
    """The options of ``fourail study study.toml``: in this process (``--jobs 1``), the outputs' forms."""
    argv = ["study", "study.toml", "--no-progress"]
    argv += ["--jobs", draw(st.sampled_from(["1"] * 20 + ["-1", "x", "1.5", ""]))]
    out = draw(st.sampled_from(["OUT/study.nc"] * 4 + ["OUT/study.zarr", "OUT", "OUT/res", "OUT/study.txt",
                                                       "OUT/study.csv", None, None]))
    if out:
        argv += ["--out", out]
    if draw(st.integers(0, 9)) == 0:
        argv += ["--points-per-task", draw(st.sampled_from(["1", "2", "0", "-1", "x", "1e9"]))]
    if draw(st.integers(0, 14)) == 0:
        argv.append("--resume")
    return argv


def check_study_output(folder: Path, out: str, err: str) -> None:
    """What a study that succeeded wrote: a readable file whose solved points hold finite numbers.

    Every point is solved (status 1) or failed with an input error naming why (status -1); no variable holds
    an infinity, and every solved point's force amplitudes are finite where defined.
    """
    import numpy as np

    from fourail.studies import open_study

    failed = [ln for ln in err.splitlines() if "points failed" in ln]
    for line in failed:
        first = line.split("first: ", 1)[-1]
        assert first.startswith("InputError:"), ("a point failed with an unexpected error", line)
    files = [p for p in (folder / "OUT").rglob("*") if p.suffix in (".nc", ".zarr")] if (folder / "OUT").exists() else []
    if not files:
        assert "Dimensions:" in out, ("a study without --out prints its Dataset", out[:500])
        return
    assert len(files) == 1, files
    assert not [p for p in (folder / "OUT").rglob("*.partial")], "the checkpoint was left"
    ds = open_study(files[0])
    status = ds["status"].values
    assert set(np.unique(status)) <= {-1, 1}, status
    for name, var in ds.data_vars.items():
        if np.issubdtype(var.dtype, np.number):
            assert not np.any(np.isinf(var.values)), (name, "infinity")
    for e in ds["error"].values.ravel():
        assert not e or str(e).startswith("InputError:"), ("a point failed with an unexpected error", e)
    if "force_amplitude" in ds:
        amp = ds["force_amplitude"].values.reshape(status.size, -1)
        solved = status.ravel() == 1
        assert np.all(np.any(np.isfinite(amp[solved]), axis=1)), "a solved point without any finite force"


def check_written(folder: Path, out: str, err: str) -> None:
    """What a command that succeeded wrote under ``OUT``: every JSON file readable, with finite numbers only.

    (CSV and PNG files are not read: a CSV may hold documented NaN cells, such as a band without a line.)
    """
    outdir = folder / "OUT"
    for path in outdir.rglob("*.json") if outdir.exists() else []:
        assert _finite(json.loads(path.read_text(encoding="utf-8"))), (path.name, "non-finite number")
    if outdir.exists():
        assert not [p for p in outdir.rglob(".fourail-*")], "a temporary file was left"


# -- the options of growth, passby and decay -------------------------------------------------------------

_OPTION_NUMBERS = st.one_of(
    _NUMBERS.map(str),
    st.sampled_from(["-1e6", "-1", "-0", "-0.0", "0", "1e-300", "-1e-300", "inf", "-inf", "nan", "-nan", "NaN",
                     "infinity", "1e400", "-1e400", "1e308", "1e10", "1e11", "100000", "100001", "2.5", "3.0",
                     "1_000", "0x10", "+5", "1e", "\u0663", " 7 ", "", " ", "x", "1,2", "--json", "-", "-x"]),
    st.text(max_size=6),
)


def _numbers_list(numbers) -> st.SearchStrategy[str]:
    """Comma-separated lists of `numbers` (strings), empty ones and odd separators among them."""
    return st.one_of(
        st.lists(numbers, min_size=1, max_size=4).map(",".join),
        st.lists(st.one_of(numbers, _OPTION_NUMBERS), max_size=4).map(",".join),
        st.sampled_from(["", ",", ",,", "0,0", "1,,2", "0:3", "-1e6,1e6", "0.3,0.3", "1e9", "-1e3,1e3",
                         "1;2", "1 2"]),
    )


def _plausible(low: float, high: float, integer: bool = False) -> st.SearchStrategy[str]:
    """Values a user would give, as text: in ``low..high``, a few of them at the ends."""
    if integer:
        return st.integers(int(low), int(high)).map(str)
    return st.one_of(st.floats(low, high).map(lambda v: f"{v:g}"), st.sampled_from([f"{low:g}", f"{high:g}"]))


def _either(good: st.SearchStrategy[str], hostile: st.SearchStrategy[str] = _OPTION_NUMBERS):
    return st.one_of(good, hostile)


# truncations: small valid ones (a run at K = 1-5 takes a moment) or invalid ones; valid K of hundreds are
# long computations the user asked for, not hostile input
_HARMONICS = st.one_of(st.sampled_from(["1", "2", "3", "5"]),
                       st.sampled_from(["0", "-1", "-1e6", "nan", "inf", "", "x", "3.0", "1e9", str(10**20),
                                        str(2**63), "-3", "1e400", "\u0661", "2.5"]))


def _option(draw, name: str, values) -> list[str]:
    """``--name value`` or ``--name=value`` (the form that gives a value starting with '-' to the option)."""
    value = draw(values)
    return [f"{name}={value}"] if draw(st.integers(0, 3)) == 0 else [name, value]


def _options(draw, options: dict[str, st.SearchStrategy[str]], flags: tuple[str, ...] = ()) -> list[str]:
    """Up to five of `options` (some twice) and `flags`, in any order, an unknown option in a few."""
    names = list(options) * 2 + list(flags)
    if draw(st.integers(0, 9)) == 0:
        names.append("--bogus")
    argv = []
    for name in draw(st.lists(st.sampled_from(names), max_size=5)):
        argv += [name] if name in flags else _option(draw, name, options.get(name, _OPTION_NUMBERS))
    return argv


def _outputs(draw) -> list[str]:
    """``--json`` and ``--out`` (a folder, a file by its suffix, a suffix not written; PNG figures seldom)."""
    argv = ["--json"] if draw(st.integers(0, 3)) else []
    out = draw(st.sampled_from(["OUT/r.json", "OUT/r.json", "OUT/r.csv", "OUT/r.txt", "OUT/r.png", "OUT",
                                "OUT/res", None, None, None]))
    if out in ("OUT/r.png", "OUT", "OUT/res") and draw(st.integers(0, 3)):
        out = "OUT/r.json"
    if out:
        argv += ["--out", out]
    return argv


_GROWTH_CASES = [
    None,
    b"[solver]\nharmonics = 2\n",
    b'[solver]\nharmonics = 2\n[roughness]\ntype = "harmonic"\namplitude = 1e-6\nwavelength = 0.6\n',
    b"[solver]\nharmonics = 2\n[wear]\nwear_coefficient = 1e-12\nperiod_bays = 4\n",
]


@st.composite
def growth_arguments(draw) -> tuple[list[str], dict[str, bytes]]:
    """``fourail growth [case.toml]`` with hostile ``--passes``, ``--updates``, ``--at``, ``--harmonics``."""
    case = draw(st.sampled_from(_GROWTH_CASES))
    argv, files = ["growth"], {}
    if case is not None:
        argv.append("case.toml")
        files["case.toml"] = case
    argv += _options(draw, {
        "--passes": _either(_plausible(1, 1e10)),
        "--updates": _either(st.one_of(_plausible(1, 100, integer=True), st.sampled_from(["100000", "100001"]))),
        "--at": _numbers_list(_plausible(0, 1e10)),
        "--harmonics": _HARMONICS,
    }, ("--rates",))
    if not any(a.startswith("--harmonics") for a in argv) and (case is None or draw(st.booleans())):
        argv += ["--harmonics", draw(st.sampled_from(["1", "2"]))]
    return argv + _outputs(draw), files


_PASSBY_CASES = [
    b"[solver]\nharmonics = 1\n",
    b"[solver]\nharmonics = 2\n[[wheels]]\nposition = 0.0\n[[wheels]]\nposition = -3.3\n",
    b'[solver]\nharmonics = 2\n[roughness]\ntype = "harmonic"\namplitude = 1e-6\nwavelength = 0.6\n',
    b'[solver]\nharmonics = 1\n[track]\npreset = "paper"\ndamping = "viscous"\n',
    b'[solver]\nharmonics = 1\n[track]\ndamping = "causal"\ndamping_band = [10, 2000]\ndamping_stiffness_at = 100.0\n',
]


@st.composite
def passby_arguments(draw) -> tuple[list[str], dict[str, bytes]]:
    """``fourail passby case.toml`` with hostile ``--positions``, ``--sleepers``, ``--extra-orders``."""
    files = {"case.toml": draw(st.sampled_from(_PASSBY_CASES))}
    argv = ["passby", draw(st.sampled_from(["case.toml"] * 14 + ["missing.toml"]))]
    argv += _options(draw, {
        "--positions": _numbers_list(_plausible(-20, 20)),
        "--sleepers": _numbers_list(_plausible(-30, 30, integer=True)),
        "--extra-orders": _either(_plausible(0, 12, integer=True)),
        "--damping": st.sampled_from(["hysteretic", "constant", "viscous", "causal", "viscus", ""]),
    })
    return argv + _outputs(draw), files


_NOISE_CASES = [
    b"[solver]\nharmonics = 2\n",
    b'[solver]\nharmonics = 4\n[roughness]\ntype = "harmonic"\namplitude = 1e-6\nwavelength = 0.15\n'
    b"[contact_filter]\nhalf_length = 0.006\n",
    b"[solver]\nharmonics = 3\n[[wheels]]\nposition = 0.0\n[[wheels]]\nposition = -2.5\n",
]


@st.composite
def noise_arguments(draw) -> tuple[list[str], dict[str, bytes]]:
    """``fourail noise case.toml`` with a hostile ``[noise]`` table, ``--vehicles``, ``--train-length`` and a
    hostile ``--cnossos-roughness`` CSV."""
    case = draw(st.sampled_from(_NOISE_CASES))
    if draw(st.integers(0, 2)) == 0:
        keys = draw(st.lists(st.sampled_from(_KEYS["noise"]), min_size=1, max_size=3, unique=True))
        case += b"[noise]\n" + "".join(f"{k} = {_toml_value(draw(_TOML_VALUES))}\n" for k in keys).encode()
    files = {"case.toml": case}
    argv = ["noise", draw(st.sampled_from(["case.toml"] * 14 + ["missing.toml"]))]
    argv += _options(draw, {
        "--vehicles": _either(_plausible(1, 20, integer=True)),
        "--train-length": _either(_plausible(1, 500)),
    })
    if draw(st.integers(0, 3)) == 0:
        files["lr.csv"] = draw(csv_texts("frequency_hz,level_db"))
        argv += ["--cnossos-roughness", draw(st.sampled_from(["lr.csv", "lr.csv", "nothing.csv"]))]
    return argv + _outputs(draw), files


@st.composite
def decay_arguments(draw) -> tuple[list[str], dict[str, bytes]]:
    """``fourail decay [case.toml]`` with hostile ``--fmin``, ``--fmax``, ``--per-band``, ``--damping``."""
    argv, files = ["decay"], {}
    if draw(st.integers(0, 3)) == 0:
        argv.append("case.toml")
        files["case.toml"] = draw(st.sampled_from([b'[track]\npreset = "paper"\n', b"[solver]\nharmonics = 1\n",
                                                   b'[track]\npreset = "paper"\ndamping = "constant"\n',
                                                   b"[track]\nsleeper_spacing = 0.7\n"]))
    argv += _options(draw, {
        "--fmin": _either(st.one_of(_plausible(10, 5000), st.sampled_from(["50", "100", "5000", "20", "1"]))),
        "--fmax": _either(st.one_of(_plausible(10, 5000), st.sampled_from(["5000", "1000", "50", "6300", "1e5"]))),
        "--per-band": _either(st.one_of(_plausible(1, 50, integer=True), st.sampled_from(["1000", "1001"]))),
        "--damping": st.sampled_from(["hysteretic", "constant", "viscous", "causal", "viscus", "", "nan"]),
    })
    if not any(a.startswith("--per-band") for a in argv) and draw(st.integers(0, 3)):
        argv += ["--per-band", draw(st.sampled_from(["1", "2", "4"]))]  # a quick run by default
    return argv + _outputs(draw), files


# -- the check -----------------------------------------------------------------------------------

def _finite(obj) -> bool:
    if isinstance(obj, float):
        return math.isfinite(obj)
    if isinstance(obj, dict):
        return all(_finite(v) for v in obj.values())
    if isinstance(obj, list):
        return all(_finite(v) for v in obj)
    return True


def _call(args: list[str], folder: Path) -> tuple[object, str, str]:
    """``fourail args`` run in `folder`: (exit status, stdout, stderr); an escaped exception as its traceback."""
    out, err = io.StringIO(), io.StringIO()
    cwd = os.getcwd()
    os.chdir(folder)
    try:
        with redirect_stdout(out), redirect_stderr(err):
            try:
                code = main(args)
            except SystemExit as exc:  # argparse usage errors
                code = exc.code
    except BaseException:  # noqa: BLE001 -- reported as a failure of the contract
        code = "exception"
        err.write(traceback.format_exc())
    finally:
        os.chdir(cwd)
    return code, out.getvalue(), err.getvalue()


_SMALL_CASE = b"[solver]\nharmonics = 1\n"
#: A cheap valid run of each command, made in this process before its first forked example: the modules it
#: imports on the way are then shared by every child instead of imported again in each.
_PRIMERS: dict[str, list[tuple[list[str], dict[str, bytes]]]] = {
    "run": [(["run", "--harmonics", "1", "--json", "--out", "OUT/a.png"], {})],
    "roughness": [(["roughness", "--json"], {}), (["roughness", "--file", "s.csv", "--json"],
                                                  {"s.csv": b"wavelength_m,level_db\n0.1,0\n0.05,-3\n"})],
    "receptance": [(["receptance", "--frequencies", "100", "--json"], {}),
                   (["receptance", "--speed", "40", "--frequencies", "100", "--json"], {})],
    "bands": [(["bands", "--harmonics", "1", "--json"], {})],
    "study": [(["study", "s.toml", "--jobs", "1", "--no-progress", "--out", f"OUT/s.{suffix}"],
               {"s.toml": b'[base.solver]\nharmonics = 1\n[sweep]\n"motion.speed" = [40]\n'})
              for suffix in ("nc", "zarr")],
    "growth": [(["growth", "--harmonics", "1", "--passes", "2", "--updates", "1", "--json"], {})],
    "passby": [(["passby", "c.toml", "--json"], {"c.toml": _SMALL_CASE})],
    "decay": [(["decay", "--per-band", "1", "--json"], {})],
}
_PRIMED: set[str] = set()


def _prime(command: str) -> None:
    """Run the `_PRIMERS` of `command` once in this process (their outcome is not checked)."""
    if command in _PRIMED:
        return
    _PRIMED.add(command)
    for argv, files in _PRIMERS.get(command, []):
        with tempfile.TemporaryDirectory() as d, warnings.catch_warnings():
            warnings.simplefilter("ignore")
            folder = Path(d)
            for name, data in files.items():
                (folder / name).write_bytes(data)
            _call([str(folder / a) if a in files or a.startswith("OUT/") else a for a in argv], folder)


def _call_limited(args: list[str], folder: Path, timeout: float) -> tuple[object, str, str]:
    """As `_call`, in a forked child killed after `timeout` seconds (an `AssertionError` then)."""
    if not hasattr(os, "fork"):
        return _call(args, folder)
    if args:
        _prime(args[0])
    fd, result = tempfile.mkstemp(prefix="fourail-fuzz-", suffix=".json")
    os.close(fd)
    try:
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", DeprecationWarning)  # fork of a process with BLAS threads
            pid = os.fork()
        if pid == 0:  # the child: run, write the outcome, leave without returning into the test
            try:
                Path(result).write_text(json.dumps(_call(args, folder)), encoding="utf-8")
            finally:
                os._exit(0)
        deadline, pause = time.monotonic() + timeout, 0.001
        while True:
            done, status = os.waitpid(pid, os.WNOHANG)
            if done:
                break
            if time.monotonic() > deadline:
                os.kill(pid, signal.SIGKILL)
                os.waitpid(pid, 0)
                raise AssertionError((args, f"hang: no answer within {timeout:g} s"))
            time.sleep(pause)
            pause = min(2 * pause, 0.02)
        if os.WIFSIGNALED(status):
            raise AssertionError((args, f"died of signal {os.WTERMSIG(status)}"))
        text = Path(result).read_text(encoding="utf-8")
        assert text, (args, "the command ended without an outcome (exit status "
                            f"{os.WEXITSTATUS(status)})")
        code, o, e = json.loads(text)
        return code, o, e
    finally:
        os.unlink(result)


def run_hostile(kind: str, argv: list[str], files: dict[str, bytes] | None = None, *,
                timeout: float = TIME_LIMIT, out_folder: bool = False,
                accept: Callable[[Path, str, str], None] | None = None) -> tuple[int, str, str]:
    """Run ``fourail argv`` in a fresh folder holding `files`; assert the robustness contract.

    An argument ``OUT/...`` is put under the output folder, and an argument
    equal to the name of one of `files` is that file's path; with
    `out_folder` the (empty) output folder exists beforehand, so that
    ``OUT/name.suffix`` names a file in an existing folder. The command must
    answer within `timeout` seconds. `accept`, if given, is called with the
    folder, stdout and stderr of a command that succeeded (before the folder
    is removed), to check what it wrote.
    """
    COUNT[kind] = COUNT.get(kind, 0) + 1
    start = time.perf_counter()
    files = files or {}
    try:
        with tempfile.TemporaryDirectory() as d:
            folder = Path(d)
            for name, data in files.items():
                (folder / name).write_bytes(data)
            outdir = folder / "OUT"
            if out_folder:
                outdir.mkdir()
            args = [str(folder / a) if a in files or a.startswith("OUT/") else a for a in argv]
            code, o, e = _call_limited(args, folder, timeout)
            assert "Traceback" not in e, (argv, e)
            assert code in (0, 2), (argv, code, e)
            if code == 2:
                lines = [ln for ln in e.splitlines() if ln.startswith("fourail: error:") or ": error:" in ln]
                assert len(lines) == 1, (argv, e)
                assert e.strip().splitlines()[-1] == lines[0].strip(), (argv, "the error is not the last line", e)
                assert not outdir.exists() or not any(outdir.rglob("*")), (argv, "partial output",
                                                                           list(outdir.rglob("*")))
                left = {p.name for p in folder.iterdir()} - set(files)
                assert not left - {"OUT"}, (argv, "files left", left)
            else:
                if o.lstrip().startswith(("{", "[")):
                    assert _finite(json.loads(o)), (argv, "non-finite number in JSON")
                if accept is not None:
                    accept(folder, o, e)
            return code, o, e
    finally:
        SECONDS[kind] = SECONDS.get(kind, 0.0) + time.perf_counter() - start
