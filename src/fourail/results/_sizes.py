"""The size of a result's dynamic force, for the messages that judge it (e.g. the truncation warning)."""

from __future__ import annotations

from typing import Any

import numpy as np

__all__ = ["dynamic_size"]


def dynamic_size(result: Any, wheel: int) -> str:
    """`` (wheel l: dynamic force RMS x N, y % of the static load)``: RMS of ``P`` without the static term."""
    P = result.coefficients[:, wheel, :].copy()
    P[0, result.harmonics] = 0.0  # the static term
    rms = float(np.sqrt(np.sum(np.abs(P) ** 2)))
    where = f"wheel {wheel}: " if len(result.wheels) > 1 else ""
    text = f" ({where}dynamic force {rms:.3g} N RMS"
    W = result.wheels[wheel].static_load
    if result.axle_load and W > 0:
        text += f", {100 * rms / W:.2g} % of the static load"
    return text + ")"
