"""Several roughness realisations solved with one factorised solver."""

from __future__ import annotations

from typing import Sequence

import numpy as np

from ..results.interaction import InteractionResult
from ..roughness.periodic import Roughness
from ..errors import InputError
from .interaction import InteractionSolver

__all__ = ["solve_realisations"]


def solve_realisations(
    solver: InteractionSolver, roughnesses: Sequence[Roughness], *, axle_load: bool = True,
    check_truncation: bool = True,
) -> list[InteractionResult]:
    """Solve roughness realisations with one solver, those of one period together (`InteractionSolver.solve_many`).

    Parameters
    ----------
    solver : InteractionSolver (the solver of the track, wheels and speed)
    roughnesses : sequence of Roughness
    axle_load : bool (include the moving-axle-load excitation)
    check_truncation : bool
        Fill the truncation check of every result (`InteractionResult.convergence`).

    Returns
    -------
    list of InteractionResult
    """
    if not roughnesses:
        raise InputError("solve_realisations needs at least one roughness")
    L = solver.track.period
    K = solver.harmonics
    out: list[InteractionResult | None] = [None] * len(roughnesses)
    groups: dict[int, list[int]] = {}
    coef = []
    for i, r in enumerate(roughnesses):
        coef.append(np.asarray(r.coefficients(L, K), dtype=complex))
        groups.setdefault(int(r.period_bays(L)), []).append(i)
    for N, idx in groups.items():
        Z = np.stack([coef[i] for i in idx])
        P = solver.solve_many(Z, axle_load=axle_load)
        checks = (solver.truncation_checks(Z, P, axle_load=axle_load) if check_truncation
                  else [None] * len(idx))
        for j, i in enumerate(idx):
            out[i] = solver.build_result(roughnesses[i], Z[j], P[j], axle_load=axle_load, truncation=checks[j])
    return out  # type: ignore[return-value]
