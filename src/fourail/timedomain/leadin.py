"""The lead-in of a run chosen by convergence: successive periods of the contact forces compared.

With ``settings.lead_in_time = None`` a moving run steps its lead-in one
period ``1/f1`` at a time, first with the coarse time step, then with the
fine one, and compares the Fourier coefficients of the contact forces with
those of the previous period. Their difference ``D_k`` decays geometrically,
``D_k ~ q^k``, at the rate of the least damped mode, so the transient left
is ``sum_{j > k} D_j = D_k q / (1 - q)``. Each phase ends when this, relative
to the largest harmonic, is at most ``settings.lead_in_tolerance`` (the
coarse one at `COARSE_FACTOR` times it: the switch of step leaves a
transient of the coarse step's error, 0.1-0.5 %, which the fine part lets
decay). ``q`` is taken over spans of periods (maxima of ``D`` over the last
span and the one before), as the transient beats when modes decay together.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

__all__ = ["LeadIn", "PeriodMonitor", "monitor_span", "RAMP_BASE_TIME", "NOISE_FRACTION", "COARSE_FACTOR"]

#: With the automatic lead-in the roughness is faded in over ``ramp_fraction`` times this [s].
RAMP_BASE_TIME = 2.0
#: The coarse part of the lead-in ends at this multiple of the tolerance.
COARSE_FACTOR = 10.0
#: Differences below this fraction of the tolerance count as converged whatever their ratio
#: (round-off and the mesh artefact leave a floor that does not decay).
NOISE_FRACTION = 0.01


@dataclass(frozen=True)
class LeadIn:
    """How long a run rolled before its analysis window, and why.

    Attributes
    ----------
    time_s, coarse_time_s, fine_time_s : float
        Lead-in before ``t = 0`` [s], and its coarse- and fine-step parts.
    automatic : bool
        Chosen by convergence (`settings.lead_in_time` None) or fixed.
    converged : bool
        The estimated transient is within the tolerance (True if fixed).
    transient_estimate : float
        Estimated transient left in the window's force harmonics, relative to
        the largest (nan if fixed).
    tolerance : float or None
        `settings.lead_in_tolerance` (None if fixed).
    periods_compared : int
        Periods of ``1/f1`` compared (coarse and fine).
    """

    time_s: float
    coarse_time_s: float
    fine_time_s: float
    automatic: bool
    converged: bool = True
    transient_estimate: float = math.nan
    tolerance: float | None = None
    periods_compared: int = 0

    def to_dict(self) -> dict:
        """JSON-ready fields (``transient_estimate`` None when not assessed)."""
        est = self.transient_estimate
        return {"time_s": self.time_s, "coarse_time_s": self.coarse_time_s, "fine_time_s": self.fine_time_s,
                "automatic": self.automatic, "converged": self.converged,
                "transient_estimate": est if math.isfinite(est) else None, "tolerance": self.tolerance,
                "periods_compared": self.periods_compared}


def monitor_span(period: float) -> int:
    """Periods per span of the ratio estimate: 3 for a period ``1/f1`` [s] under 0.1 s, else 1.

    Parameters
    ----------
    period : float

    Returns
    -------
    int
    """
    return 3 if period < 0.1 else 1


class PeriodMonitor:
    """Fourier coefficients of successive periods and the transient they leave (see the module).

    Parameters
    ----------
    orders : int
        Harmonics ``0..orders`` of ``f1`` compared.
    span : int
        Periods per span of the decay-ratio estimate.
    """

    def __init__(self, orders: int, span: int) -> None:
        self.orders = max(int(orders), 1)
        self.span = max(int(span), 1)
        self.previous: np.ndarray | None = None
        self.differences: list[float] = []
        self.scale = 0.0

    def add(self, force: np.ndarray) -> None:
        """Add one whole period of contact forces.

        Parameters
        ----------
        force : numpy.ndarray
            Forces [N] ``(M, n)`` at ``n`` uniform instants of one period (one end only).
        """
        n = force.shape[1]
        coef = np.fft.rfft(force, axis=1)[:, : min(self.orders, n // 2 - 1) + 1] / n
        self.scale = float(2.0 * np.max(np.abs(coef[:, 1:]))) if coef.shape[1] > 1 else 0.0
        if self.previous is not None and self.previous.shape == coef.shape:
            self.differences.append(float(2.0 * np.max(np.abs(coef - self.previous))))
        self.previous = coef

    def estimate(self, floor: float) -> float:
        """Transient left in the last period's harmonics, relative to its largest harmonic (inf: not known yet).

        Parameters
        ----------
        floor : float
            Relative difference below which the period counts as converged.

        Returns
        -------
        float
        """
        d, m = self.differences, self.span
        scale = max(self.scale, 1e-300)
        if not d:
            return math.inf
        recent = max(d[-m:])
        if recent <= floor * scale:
            return recent / scale
        if len(d) < 2 * m:
            return math.inf
        before = max(d[-2 * m : -m])
        q = (recent / before) ** (1.0 / m) if before > 0 else math.inf
        return recent * q / (1.0 - q) / scale if q < 1.0 else math.inf
