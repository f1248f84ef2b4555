"""Hostile-input generators and checks shared by the fuzz tests (`test_fuzz`).

Every generated input goes through the command line (`fourail.cli.main`) as a
user would give it; an example passes when the command either succeeds with
finite numbers or refuses with exit status 2 and one line ``fourail: error:
...`` (argparse's own usage errors: its two-line message, status 2), prints
no traceback, and leaves no output behind when it refuses.
"""

from __future__ import annotations

import io
import json
import math
import os
import tempfile
from contextlib import redirect_stderr, redirect_stdout
from pathlib import Path

from hypothesis import strategies as st

from fourail.cli import main

#: Examples checked, per kind (read by the slow test to report the count).
COUNT: dict[str, int] = {}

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
    st.sampled_from(["hysteretic", "constant", "viscous", "viscus", "paper", "harmonic", "spectrum",
                     "profile", "smooth", "harmonics", "iso3095", "timoshenko", "none", ""]),
    st.lists(_NUMBERS, max_size=3),
)

_KEYS = {
    "": ["title", "track", "wheels", "motion", "roughness", "solver", "timedomain", "bogus"],
    "track": ["preset", "damping", "damping_reference_frequency", "sleeper_spacing", "rail", "pad", "ballast",
              "sleeper", "extra"],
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


# -- the check -----------------------------------------------------------------------------------

def _finite(obj) -> bool:
    if isinstance(obj, float):
        return math.isfinite(obj)
    if isinstance(obj, dict):
        return all(_finite(v) for v in obj.values())
    if isinstance(obj, list):
        return all(_finite(v) for v in obj)
    return True


def run_hostile(kind: str, argv: list[str], files: dict[str, bytes] | None = None) -> tuple[int, str, str]:
    """Run ``fourail argv`` in a fresh folder holding `files`; assert the robustness contract.

    An argument ``OUT/...`` is put under the output folder, and an argument
    equal to the name of one of `files` is that file's path.
    """
    COUNT[kind] = COUNT.get(kind, 0) + 1
    files = files or {}
    with tempfile.TemporaryDirectory() as d:
        folder = Path(d)
        for name, data in files.items():
            (folder / name).write_bytes(data)
        outdir = folder / "OUT"
        args = [str(folder / a) if a in files or a.startswith("OUT/") else a for a in argv]
        out, err = io.StringIO(), io.StringIO()
        cwd = os.getcwd()
        os.chdir(folder)
        try:
            with redirect_stdout(out), redirect_stderr(err):
                try:
                    code = main(args)
                except SystemExit as exc:  # argparse usage errors
                    code = exc.code
        finally:
            os.chdir(cwd)
        o, e = out.getvalue(), err.getvalue()
        assert "Traceback" not in e, (argv, e)
        assert code in (0, 2), (argv, code, e)
        if code == 2:
            lines = [ln for ln in e.splitlines() if ln.startswith("fourail: error:") or ": error:" in ln]
            assert lines, (argv, e)
            assert not outdir.exists() or not any(outdir.rglob("*")), (argv, "partial output", list(outdir.rglob("*")))
            left = {p.name for p in folder.iterdir()} - set(files)
            assert not left - {"OUT"}, (argv, "files left", left)
        elif o.lstrip().startswith(("{", "[")):
            assert _finite(json.loads(o)), (argv, "non-finite number in JSON")
        return code, o, e

