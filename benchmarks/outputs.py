"""Record every command's outputs for a fixed set of small cases, or compare two records.

    python benchmarks/outputs.py record DIR [--src SRC]   # run the commands, keep their JSON/CSV files
    python benchmarks/outputs.py compare OLD NEW          # numbers equal to the last bits?

``--src`` runs the fourail of another source tree (e.g. a ``git worktree`` of
an earlier commit), so the outputs of two versions are recorded on one
machine. Timings, the version and the command line are not compared; numbers
are compared to a relative tolerance of 1e-12 (reported: the largest relative
difference of each file).
"""

from __future__ import annotations

import argparse
import csv
import io
import json
import math
import os
import subprocess
import sys
import time
from pathlib import Path

CASES = {
    "two_wheels.toml": """
title = "Two wheels, harmonic roughness"
[[wheels]]
position = 0.0
[[wheels]]
position = -2.5
[motion]
speed = 40.0
[roughness]
type = "harmonic"
amplitude = 10e-6
frequency = 500.0
[solver]
harmonics = 20
""",
    "bands.toml": """
title = "ISO 3095 roughness, two realisations, contact filter"
[roughness]
type = "spectrum"
preset = "iso3095"
period_bays = 2
seed = 1
realisations = 2
shortest_wavelength = 0.05
[contact_filter]
rail_radius = 0.3
[solver]
harmonics = 20
""",
    "growth.toml": """
[[wheels]]
position = 0.0
[solver]
harmonics = 8
[roughness]
type = "harmonics"
components = [{amplitude = 1e-6, wavelength = 0.26666666666666666}]
[wear]
period_bays = 4
[[traffic]]
passes = 1
""",
    "timedomain.toml": """
title = "Time domain, coarse"
[roughness]
type = "harmonic"
amplitude = 10e-6
frequency = 200.0
[solver]
harmonics = 20
[timedomain]
elements_per_bay = 8
max_frequency = 1500.0
periods = 2
""",
    "viscous.toml": """
[track]
damping = "viscous"
damping_reference_frequency = 100.0
[motion]
speed = 80.0
[solver]
harmonics = 20
""",
    "study.toml": """
outputs = ["force_components", "force_bands", "equivalent_roughness"]
[base.solver]
harmonics = 20
[base.roughness]
type = "spectrum"
preset = "iso3095"
period_bays = 2
shortest_wavelength = 0.05
[sweep]
"motion.speed" = [30.0, 50.0]
"roughness.seed" = [1, 2]
""",
}

#: name -> command-line arguments (``{c}`` is the folder of the case files, ``{o}`` the output folder).
COMMANDS = {
    "run_default": ["run", "--json", "--out", "{o}"],
    "run_two_wheels": ["run", "{c}/two_wheels.toml", "--existence", "--json", "--out", "{o}"],
    "sweep": ["sweep", "{c}/two_wheels.toml", "--speeds", "30,50", "--fmin", "100", "--fmax", "1000",
              "--points", "6", "--jobs", "1", "--no-progress", "--json", "--out", "{o}"],
    "bands": ["bands", "{c}/bands.toml", "--json", "--out", "{o}"],
    "receptance_stationary": ["receptance", "--frequencies", "100,500,1070", "--positions", "0,0.3",
                              "--json", "--out", "{o}"],
    "receptance_transfer": ["receptance", "--frequencies", "100,500", "--positions", "0,0.3,1.5",
                            "--force-at", "0.3", "--json"],
    "receptance_moving": ["receptance", "--speed", "40", "--orders=-3:3", "--offset=0", "--frequencies", "0,500",
                          "--json", "--out", "{o}"],
    "decay": ["decay", "--json", "--out", "{o}"],
    "passby": ["passby", "{c}/two_wheels.toml", "--positions", "0,0.3", "--sleepers", "0", "--json",
               "--out", "{o}"],
    "passby_viscous": ["passby", "{c}/viscous.toml", "--positions", "0.3", "--sleepers", "0,1", "--json"],
    "growth": ["growth", "{c}/growth.toml", "--passes", "1e5", "--updates", "10", "--at", "5e4,1e5",
               "--json", "--out", "{o}"],
    "growth_rates": ["growth", "{c}/growth.toml", "--rates", "--json"],
    "simulate": ["simulate", "{c}/timedomain.toml", "--json", "--out", "{o}"],
    "crosscheck": ["crosscheck", "{c}/timedomain.toml", "--json", "--out", "{o}"],
    "roughness": ["roughness", "--preset", "iso3095", "--json"],
    "study": ["study", "{c}/study.toml", "--jobs", "1", "--no-progress", "--out", "{o}/study.nc"],
    "reproduce": ["reproduce", "--quick", "--out", "{o}"],
}

#: Keys whose values are not compared (they differ from run to run or between versions).
IGNORED = {"timing_s", "fourail_version", "command", "seconds", "elapsed_s", "wall_s", "runtime_s"}
RTOL = 1e-12


def record(folder: Path, src: str | None) -> None:
    folder.mkdir(parents=True, exist_ok=True)
    cases = folder / "cases"
    cases.mkdir(exist_ok=True)
    for name, text in CASES.items():
        (cases / name).write_text(text.lstrip())
    env = dict(os.environ, MPLBACKEND="Agg", OPENBLAS_NUM_THREADS="1")
    if src:
        env["PYTHONPATH"] = str(Path(src).resolve())
    for name, argv in COMMANDS.items():
        out = folder / name
        out.mkdir(exist_ok=True)
        args = [a.format(c=cases, o=out) for a in argv]
        t0 = time.perf_counter()
        proc = subprocess.run([sys.executable, "-c", "import sys; from fourail.cli import main; sys.exit(main())",
                               *args], capture_output=True, text=True, env=env, cwd=folder)
        (out / "stdout.txt").write_text(proc.stdout)
        (out / "stderr.txt").write_text(proc.stderr)
        (out / "exit.txt").write_text(str(proc.returncode))
        print(f"{name:24s} exit {proc.returncode}  {time.perf_counter() - t0:6.1f} s", flush=True)


def _number(text: str) -> float | None:
    try:
        return float(text)
    except ValueError:
        return None


def _normal(value):
    """`value` with the ``[solver]`` keys that newer versions write at their defaults removed."""
    if isinstance(value, dict):
        out = {k: _normal(v) for k, v in value.items()}
        if "harmonics" in out and "rtol" in out:
            for key, default in SOLVER_DEFAULTS.items():
                if out.get(key) == default:
                    out.pop(key)
        return out
    if isinstance(value, (list, tuple)):
        return [_normal(v) for v in value]
    return value


#: ``[solver]`` keys an older version did not write, and their default.
SOLVER_DEFAULTS = {"method": "auto", "guard": "auto"}


def _diff(a, b, where: str, worst: list) -> list[str]:
    """Differences of two JSON values; the largest relative difference of numbers goes to ``worst``."""
    a, b = _normal(a), _normal(b)
    if isinstance(a, dict) and isinstance(b, dict):
        bad = []
        keys = set(a) | set(b)
        for k in sorted(keys):
            if k in IGNORED:
                continue
            if k not in a or k not in b:
                bad.append(f"{where}.{k}: only in {'new' if k in b else 'old'}")
                continue
            bad += _diff(a[k], b[k], f"{where}.{k}", worst)
        return bad
    if isinstance(a, list) and isinstance(b, list):
        if len(a) != len(b):
            return [f"{where}: {len(a)} items against {len(b)}"]
        return [m for i, (x, y) in enumerate(zip(a, b)) for m in _diff(x, y, f"{where}[{i}]", worst)]
    if isinstance(a, (int, float)) and isinstance(b, (int, float)) and not isinstance(a, bool):
        if a == b or (math.isnan(a) and math.isnan(b)):
            return []
        rel = abs(a - b) / max(abs(a), abs(b))
        worst[0] = max(worst[0], rel)
        return [] if rel <= RTOL else [f"{where}: {a!r} against {b!r} (relative {rel:.2g})"]
    if isinstance(a, str) and isinstance(b, str):
        na, nb = _number(a), _number(b)
        if na is not None and nb is not None:
            return _diff(na, nb, where, worst)
        return [] if a == b else [f"{where}: {a!r} against {b!r}"]
    return [] if a == b else [f"{where}: {a!r} against {b!r}"]


def _csv(path: Path):
    text = path.read_text()
    header = []
    rows = []
    for line in text.splitlines():
        if line.startswith("#"):
            if line.startswith(("# command:", "# fourail ")):
                continue
            if line.startswith("# case: "):
                header.append(json.loads(line[len("# case: "):]))
            else:
                header.append(line)
        else:
            rows.append(line)
    return header, list(csv.reader(io.StringIO("\n".join(rows))))


def _compare_file(old: Path, new: Path) -> tuple[list[str], float]:
    worst = [0.0]
    if old.suffix == ".json" or old.name == "stdout.txt" and old.read_text().lstrip().startswith("{"):
        try:
            a, b = json.loads(old.read_text()), json.loads(new.read_text())
        except json.JSONDecodeError:
            a, b = old.read_text(), new.read_text()
        return _diff(a, b, old.name, worst), worst[0]
    if old.suffix == ".csv":
        return _diff(_csv(old), _csv(new), old.name, worst), worst[0]
    if old.suffix in (".nc",):
        import xarray as xr

        with xr.open_dataset(old) as x, xr.open_dataset(new) as y:
            bad = []
            for v in sorted(set(x.variables) | set(y.variables)):
                if v not in x.variables or v not in y.variables:
                    bad.append(f"{old.name}:{v} only in one")
                    continue
                xa, ya = x[v].values, y[v].values
                if xa.dtype.kind in "fc":
                    import numpy as np

                    finite = np.isfinite(xa)
                    if not (finite == np.isfinite(ya)).all():
                        bad.append(f"{old.name}:{v} not finite at other entries")
                        continue
                    scale = np.abs(xa[finite]).max() if finite.any() else 0.0
                    d = float(np.abs(xa - ya)[finite].max()) / scale if scale else 0.0
                    worst[0] = max(worst[0], d)
                    if d > RTOL:
                        bad.append(f"{old.name}:{v} differs by {d:.2g} of its largest value")
                elif not (xa.shape == ya.shape and (xa == ya).all()):
                    bad.append(f"{old.name}:{v} differs")
            return bad, worst[0]
    if old.suffix == ".md":
        import re

        timings = re.compile(r"(Run time: |computed in )[0-9.]+ s")
        rows = re.compile(r"^\| ((?:fig|table)[0-9]+) \| [0-9.]+ \|$", re.M)  # seconds per target
        a, b = (rows.sub(r"| \1 | ? |", timings.sub(r"\1? s", p.read_text())) for p in (old, new))
        return ([] if a == b else [f"{old.name} differs"]), 0.0
    return [], 0.0


def compare(old: Path, new: Path) -> int:
    failed = 0
    for name in COMMANDS:
        a, b = old / name, new / name
        if not b.is_dir():
            print(f"{name:24s} MISSING in {new}")
            failed += 1
            continue
        problems = []
        if (a / "exit.txt").read_text() != (b / "exit.txt").read_text():
            problems.append("exit status differs")
        files_a = sorted(p.relative_to(a) for p in a.rglob("*") if p.is_file() and p.name != "stderr.txt")
        files_b = sorted(p.relative_to(b) for p in b.rglob("*") if p.is_file() and p.name != "stderr.txt")
        if files_a != files_b:
            problems.append(f"files differ: {sorted(set(map(str, files_a)) ^ set(map(str, files_b)))}")
        worst = 0.0
        for rel in files_a:
            if (b / rel).is_file():
                bad, w = _compare_file(a / rel, b / rel)
                problems += bad
                worst = max(worst, w)
        print(f"{name:24s} {'ok' if not problems else 'DIFFERENT'}  largest relative difference {worst:.2g}")
        for p in problems[:20]:
            print(f"    {p}")
        failed += bool(problems)
    return 1 if failed else 0


def main() -> int:
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = p.add_subparsers(dest="what", required=True)
    r = sub.add_parser("record")
    r.add_argument("folder", type=Path)
    r.add_argument("--src", help="source folder of the fourail to run (default: the installed one)")
    c = sub.add_parser("compare")
    c.add_argument("old", type=Path)
    c.add_argument("new", type=Path)
    args = p.parse_args()
    if args.what == "record":
        record(args.folder, args.src)
        return 0
    return compare(args.old, args.new)


if __name__ == "__main__":
    sys.exit(main())
