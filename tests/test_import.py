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
    track = fourail.paper_track()
    result = fourail.solve(track, [fourail.paper_wheel()], speed=40.0, harmonics=10)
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
    """Every name ``import fourail`` advertises resolves (lazily) to an object."""
    import fourail

    missing = [name for name in fourail.__all__ if getattr(fourail, name, None) is None]
    assert not missing
    for name in ("solve", "InteractionSolver", "harmonic_sweep", "Harmonic", "Smooth", "Profile",
                 "load_case", "paper_track", "paper_wheel", "paper_locomotive"):
        assert name in fourail.__all__


def test_old_readme_import_paths_keep_working():
    """The paths of the README before the package layout still give the same objects."""
    import fourail
    from fourail.roughness import Harmonic
    from fourail.solver import InteractionSolver
    from fourail.sweep import harmonic_sweep, sweep_speeds

    assert InteractionSolver is fourail.InteractionSolver and Harmonic is fourail.Harmonic
    assert harmonic_sweep is fourail.harmonic_sweep and sweep_speeds is fourail.sweep_speeds
