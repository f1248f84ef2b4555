"""``import fourail`` is light: no scipy, no matplotlib, and fast (the command line starts with it)."""

from __future__ import annotations

import json
import subprocess
import sys

#: Budget for ``import fourail`` in a fresh interpreter [s]. It imports only
#: `fourail.errors`; a few milliseconds are typical, the budget leaves room
#: for a loaded machine.
IMPORT_BUDGET_S = 0.25

_PROBE = r"""
import json, sys, time
t0 = time.perf_counter()
import fourail
dt = time.perf_counter() - t0
heavy = sorted({m.split('.')[0] for m in sys.modules if m.split('.')[0] in ('scipy', 'matplotlib', 'numpy')})
after_api = None
if len(sys.argv) > 1:
    case = fourail.Case(fourail.paper_track(), fourail.paper_wheel(), 40.0, solver=fourail.SolverSettings(10))
    result = fourail.solve(case)
    after_api = sorted({m.split('.')[0] for m in sys.modules if m.split('.')[0] in ('matplotlib', 'tqdm')})
print(json.dumps({"seconds": dt, "heavy": heavy, "after_solve": after_api}))
"""


def _probe(*args: str) -> dict:
    out = subprocess.run(
        [sys.executable, "-c", _PROBE, *args], check=True, capture_output=True, text=True, timeout=120
    )
    return json.loads(out.stdout.strip().splitlines()[-1])


def test_import_pulls_in_neither_scipy_nor_matplotlib():
    """``import fourail`` loads no scipy, no matplotlib (and not even numpy: the API is lazy)."""
    info = _probe()
    assert info["heavy"] == [], f"import fourail imported {info['heavy']}"


def test_import_stays_within_its_time_budget():
    """The best of three fresh-interpreter imports takes less than the budget."""
    best = min(_probe()["seconds"] for _ in range(3))
    assert best < IMPORT_BUDGET_S, f"import fourail took {best:.3f} s (budget {IMPORT_BUDGET_S} s)"


def test_solving_a_case_does_not_import_matplotlib():
    """The solver path (library use, no plots) never imports matplotlib."""
    info = _probe("solve")
    assert "matplotlib" not in info["after_solve"]


def test_public_names_resolve():
    """Every name ``import fourail`` advertises resolves (lazily) to an object; ``dir`` lists exactly them."""
    import fourail

    missing = [name for name in fourail.__all__ if getattr(fourail, name, None) is None]
    assert not missing
    for name in ("Case", "load_case", "SolverSettings", "solve", "sweep", "compute_bands", "compute_receptance",
                 "compute_decay_rates", "compute_passby", "compute_growth_rates", "evolve_roughness", "simulate",
                 "cross_check", "study", "InteractionSolver", "paper_track", "paper_wheel", "paper_locomotive"):
        assert name in fourail.__all__
    assert sorted(dir(fourail)) == sorted(fourail.__all__)
    for leaked in ("annotations", "lazy", "lazy_exports", "errors"):
        assert leaked not in dir(fourail)


def test_workflows_are_the_functions_the_commands_call():
    """The top-level workflow names are those of `fourail.workflows`; there is no `fourail.sweep` module."""
    import importlib.util

    import fourail
    import fourail.workflows as workflows

    for name in workflows.__all__:
        assert getattr(fourail, name) is getattr(workflows, name)
    assert importlib.util.find_spec("fourail.sweep") is None
    assert importlib.util.find_spec("fourail.crosscheck") is None


def test_fourail_run_of_the_default_case_does_not_import_numpy_ma():
    """``numpy.unique`` imports ``numpy.ma`` on its first call (11-18 ms of every first solve); the default
    case's path uses `fourail.arrays.sorted_unique` instead."""
    probe = ("import sys\nfrom fourail.cli import main\nmain(['run', '--json'])\n"
             "print('numpy.ma' in sys.modules, file=sys.stderr)")
    out = subprocess.run([sys.executable, "-c", probe], check=True, capture_output=True, text=True, timeout=120)
    assert out.stderr.strip().splitlines()[-1] == "False"
