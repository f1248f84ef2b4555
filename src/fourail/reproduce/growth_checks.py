"""The generated section of the validation report on roughness growth by wear (`fourail.growth`).

The fastest-growing patterns of the linearised wear map on the reference track (one wheel at 20, 40 and
80 m/s, the locomotive at 40 m/s), with relaxation length 0 and the default (the Hertz ``a``), beside the
moving-roughness rate of the same wear law. No value is compared with a target: the physics is in
``docs/growth.md``, the checks of the method are tests in ``tests/growth``.
"""

from __future__ import annotations

import time
from typing import Any

import numpy as np

__all__ = ["growth_lines", "GROWTH_WEAR"]

#: The wear law of the section: creepage, traction coefficient, wear coefficient [1/Pa].
GROWTH_WEAR = {"creepage": 0.003, "traction_coefficient": 0.3, "wear_coefficient": 1e-13}
#: Patterns at least this long [m] count as "long wavelength" in the table.
LONG_WAVELENGTH = 0.2


def _row(label: str, relaxation: str, rates: Any) -> str:
    f = rates.fastest()
    g = rates.fastest(LONG_WAVELENGTH)
    mr = np.asarray(rates.moving_roughness["midspan"], dtype=float)
    i = int(np.nanargmax(mr))
    return (f"| {label} | {relaxation} | {rates.speed:g} | {f['wavelength_m'] * 1e3:.1f} mm, "
            f"{f['frequency_hz']:.0f} Hz, {f['rate_db_per_million_passes']:.1f} | "
            f"{g['wavelength_m'] * 1e3:.0f} mm, {g['frequency_hz']:.1f} Hz, {g['rate_db_per_million_passes']:.1f} | "
            f"{rates.wavelength_m[i] * 1e3:.1f} mm, {rates.frequency_hz[i]:.0f} Hz, {mr[i]:.1f} | "
            f"{rates.mean_wear_mm_per_million_passes:.2f} |")


def growth_lines(quick: bool = False) -> list[str]:
    """Markdown lines of the report's section on roughness growth.

    Parameters
    ----------
    quick : bool
        ``K = 20`` and 40 m/s only (instead of ``K = 50`` and 20, 40, 80 m/s).

    Returns
    -------
    list of str
    """
    from ..components.presets import paper_locomotive, paper_track, paper_wheel
    from ..growth.model import GrowthModel, Traffic
    from ..growth.rates import growth_rates
    from ..growth.wear import WearLaw

    t0 = time.perf_counter()
    K, N = (20, 20) if quick else (50, 20)
    speeds = (40.0,) if quick else (20.0, 40.0, 80.0)
    track = paper_track()
    cases = [("one wheel", (paper_wheel(),), c) for c in speeds]
    cases.append(("locomotive (4 wheels)", tuple(paper_locomotive()), 40.0))
    rows, long_f = [], {}
    for ell, name in ((0.0, "0"), (None, "a")):
        law = WearLaw(relaxation_length=ell, **GROWTH_WEAR)
        for label, wheels, c in cases:
            rates = growth_rates(GrowthModel(track, Traffic(wheels, c), law, N, K))
            rows.append(_row(label, name, rates))
            if label == "one wheel":
                long_f.setdefault(name, []).append((c, rates.fastest(LONG_WAVELENGTH)))
    lines = ["## Roughness growth by wear", "",
             f"`fourail.growth` on the reference track (hysteretic damping), roughness period N = {N} bays, "
             f"K = {K}; wear law creepage {GROWTH_WEAR['creepage']}, traction coefficient "
             f"{GROWTH_WEAR['traction_coefficient']}, k_w = {GROWTH_WEAR['wear_coefficient']:g} 1/Pa (rates scale "
             "with k_w f_T ξ0); relaxation length 0 (steady tangential force) or a (the Hertz semi-axis along the "
             "rail). Rates in dB of amplitude per 10^6 axle passes, positive = growth; the classical moving-roughness "
             "rate of the same law (stationary receptance, one wheel at mid-span) beside the moving-wheel "
             "eigenvalues. Computed when this report was written; discussed in `docs/growth.md`.", "",
             f"| wheels | relaxation | speed [m/s] | fastest pattern | fastest with λ ≥ {LONG_WAVELENGTH * 1e3:.0f} mm "
             "| moving roughness, fastest | mean wear [mm/10^6] |",
             "|---|---|---|---|---|---|---|", *rows, ""]
    for name, found in long_f.items():
        if len(found) > 1:
            text = ", ".join(f"{c:g} m/s: {g['wavelength_m']:.3g} m at {g['frequency_hz']:.3g} Hz" for c, g in found)
            fr = [g["frequency_hz"] for _, g in found]
            verdict = (f"the frequency stays within {100 * (max(fr) / min(fr) - 1):.0f} % while the wavelength "
                       "follows the speed: a mechanism of constant frequency" if max(fr) < 1.1 * min(fr) else
                       "the frequency changes with the speed: not a mechanism of constant frequency")
            lines += [f"Fastest long-wavelength pattern of one wheel, relaxation {name}: {text} ({verdict}).", ""]
    lines += ["Checks of the method (tests in `tests/growth`): zero wear coefficient, creepage or traction leave the "
              "profile unchanged bit for bit; relaxation 0 equals the steady law; the nonlinear evolution follows "
              "the eigenvalue prediction (within 1e-3 from 500 pass groups per neper, first order in the group "
              "size); one pass equals the wear from the force history of `fourail run` and, within 1 %, from the "
              "time-domain model's force history (Hertz contact, small roughness).", "",
              f"(Section computed in {time.perf_counter() - t0:.1f} s.)", ""]
    return lines
