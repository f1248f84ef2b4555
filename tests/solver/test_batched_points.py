"""Neighbouring points (a speed chain, a pad-stiffness chain) prepared together: the forces of each point's
own solve."""

from __future__ import annotations

import warnings

import numpy as np
import pytest

import fourail
from fourail.io.case import case_from_mapping
from fourail.solver.interaction import InteractionSolver, prepare_together

LOCO = [{"position": p} for p in (0.0, -2.0, -4.0, -11.0, -13.0, -15.0)]


def _cases(key, wheels):
    out = []
    for v in (np.linspace(20.0, 80.0, 5) if key == "speed" else np.geomspace(1e8, 1e9, 5)):
        spec = {"solver": {"harmonics": 12}, "motion": {"speed": float(v) if key == "speed" else 40.0},
                "roughness": {"type": "spectrum", "preset": "iso3095", "period_bays": 2, "seed": 3,
                              "shortest_wavelength": 0.1}}
        if key == "pad":
            spec["track"] = {"pad": {"stiffness": float(v)}}
        if wheels:
            spec["wheels"] = wheels
        out.append(case_from_mapping(spec))
    return out


@pytest.mark.parametrize("wheels", [None, LOCO], ids=["one wheel", "locomotive"])
@pytest.mark.parametrize("key", ["speed", "pad"])
def test_points_prepared_together_solve_as_alone(key, wheels):
    """Every point's forces within 1e-12 of its largest dynamic component of its own solve."""
    cases = _cases(key, wheels)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        alone = [InteractionSolver(c.track, c.wheels, c.speed, settings=c.solver).solve(c.roughness) for c in cases]
        solvers = [InteractionSolver(c.track, c.wheels, c.speed, settings=c.solver) for c in cases]
        prepare_together(solvers, [s.excited_blocks(c.roughness) for s, c in zip(solvers, cases)])
        assert all(len(s._cross_cache) == 2 for s in solvers)  # sigma 0 and 1/2, before any solve
        together = [s.solve(c.roughness) for s, c in zip(solvers, cases)]
    for a, b in zip(alone, together):
        dyn = a.coefficients.copy()
        dyn[0, :, a.harmonics] = 0.0
        assert np.max(np.abs(a.coefficients - b.coefficients)) <= 1e-12 * np.max(np.abs(dyn))


def test_excited_blocks_are_those_the_solve_evaluates():
    """Block 0 always (the axle load), and the blocks ``n/N`` the roughness excites."""
    case = case_from_mapping({"roughness": {"type": "harmonic", "wavelength": 0.25, "amplitude": 1e-6}})
    solver = InteractionSolver(case.track, case.wheels, case.speed, settings=case.solver)
    sig = solver.excited_blocks(case.roughness)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        solver.solve(case.roughness)
    assert sig[0] == 0.0 and set(round(s, 12) for s in sig) <= set(solver._cross_cache)
    assert len(sig) < case.roughness.period_bays(case.track.period)
    with pytest.raises(fourail.InputError, match="one list of blocks per solver"):
        prepare_together([solver], [])
