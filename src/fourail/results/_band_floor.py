"""The numerical floor of band levels: bands not listed, and why (see `fourail.results.band_forces`)."""

from __future__ import annotations

from typing import Any

import numpy as np

from ..bands import REFERENCE_FORCE, band_centre, level_db, nominal

#: Bands more than this many dB below the largest band are numerical noise, not levels [dB].
LEVEL_FLOOR_DB = 60.0


def omitted_dicts(omitted: tuple) -> list[dict[str, Any]]:
    if not omitted:
        return []
    labels = np.atleast_1d(nominal(np.array([c for c, _, _ in omitted])))
    return [{"frequency_hz": float(c), "nominal_hz": float(n), "reason": r, "level_db": lev}
            for (c, r, lev), n in zip(omitted, labels)]


def omitted_note(omitted: tuple) -> str:
    parts = [f"{d['nominal_hz']:g} Hz ({d['reason']}"
             + (f", {d['level_db']:.1f} dB" if d["level_db"] is not None else "") + ")"
             for d in omitted_dicts(omitted)]
    if not parts:
        return ""
    return (f"bands not listed: {', '.join(parts)}; empty: no solved component; below floor: more than "
            f"{LEVEL_FLOOR_DB:g} dB below the largest band (numerical noise, not a level)")


class OmittedBands:
    """The two views of a band result's ``omitted`` bands (``(centre_hz, reason, level_db or None)``)."""

    omitted: tuple = ()

    def omitted_dicts(self) -> list[dict[str, Any]]:
        """The omitted bands as ``{"frequency_hz", "nominal_hz", "reason", "level_db"}``."""
        return omitted_dicts(self.omitted)

    def omitted_note(self) -> str:
        """One line naming the omitted bands (empty when none)."""
        return omitted_note(self.omitted)


def above_floor(band: np.ndarray, energy: np.ndarray, keep: np.ndarray) -> tuple[np.ndarray, tuple]:
    """`keep` without the bands below the floor; the empty and below-floor bands of the kept range."""
    if not np.any(keep):
        return keep, ()
    floor = float(np.max(energy[keep])) * 10.0 ** (-LEVEL_FLOOR_DB / 10.0)
    low = keep & (energy < floor)
    lo, hi = int(band[keep].min()), int(band[keep].max())
    kept = set(band[keep & ~low].tolist())
    by_band = dict(zip(band.tolist(), energy.tolist()))
    low_bands = set(band[low].tolist())
    omitted = []
    for n in range(lo, hi + 1):
        if n in low_bands:
            lev = float(level_db(by_band[n], REFERENCE_FORCE))
            omitted.append((float(band_centre(n)), "below floor", lev))
        elif n not in kept:
            omitted.append((float(band_centre(n)), "empty", None))
    return keep & ~low, tuple(omitted)
