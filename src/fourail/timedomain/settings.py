"""Numerical settings of the time-domain model."""

from __future__ import annotations

import math
from dataclasses import dataclass, field

from ..errors import SimulationError
from ..errors import InputError
from ..validation import check_integer
from .model import AbsorbingLayer

__all__ = ["TimeDomainSettings", "SimulationError"]


def _number(name: str, value: object, low: float, low_inclusive: bool = False) -> None:
    ok = isinstance(value, (int, float)) and not isinstance(value, bool) and math.isfinite(value)
    ok = ok and (value >= low if low_inclusive else value > low)
    if not ok:
        raise InputError(f"{name} must be a finite number {'>=' if low_inclusive else '>'} {low:g}, got {value!r}")


@dataclass(frozen=True, kw_only=True)
class TimeDomainSettings:
    """Discretisation and run-control parameters of the time-domain model.

    Attributes
    ----------
    elements_per_bay : int
        Rail elements per sleeper bay. Frequencies converge as ``h^2`` (the
        paper rail's first pinned-pinned frequency is 0.04 % high with 20 per
        0.6 m bay, 0.16 % with 10); the mesh couples force harmonic ``k`` of
        the sleeper-passing frequency to ``k - elements_per_bay``: keep it at
        least twice the highest harmonic analysed.
    max_frequency : float
        Highest frequency of interest ``f_max`` [Hz]; time step ``1 /
        (steps_per_period f_max)``, rounded down to whole steps per period of
        the fundamental.
    steps_per_period : int
        Time steps per period of `max_frequency`, >= 4 (the Newmark rule
        lengthens a period by ``(2 pi / n)^2 / 12``: 0.8 % at n = 20).
    lead_in_time : float or None
        Time [s] rolled before the analysis window. None: for a moving load
        chosen by convergence (`fourail.timedomain.leadin`), 2 s for a standing
        wheel. A fixed value is only checked by comparing the window's halves
        (the 40-80 Hz modes of the paper's track are damped at 2 % of
        critical: 2 s left 20 % of a 1.8 N component at 33 Hz, two wheels at
        40 m/s).
    lead_in_tolerance, max_lead_in_time : float
        Automatic lead-in: largest estimated transient left in the harmonics
        (relative to the largest), and longest lead-in [s] (then a warning).
    fine_lead_in_time : float
        The last part [s] of the lead-in, stepped with the fine time step.
    lead_in_max_frequency : float
        Highest frequency [Hz] resolved in the coarse part of the lead-in.
    ramp_fraction : float
        In [0, 1]: the part of the coarse lead-in (of the fine one without a
        coarse part; of `leadin.RAMP_BASE_TIME` with the automatic lead-in)
        over which the roughness is faded in.
    margin_bays : int
        Track [bays] between the wheels and each absorbing layer.
    absorbing_layer : AbsorbingLayer
    undamped : bool
        Drop all damping of track and layer (checks of the integrator).
    record_field_from : float or None
        Record the rail nodes and the sleepers at every step from this time
        [s] on (`TimeDomainResult.field`).
    record_energy : bool
        Record the total mechanical energy at every step.
    check_every : int
        Steps between energy checks.
    energy_limit : float
        A run stops when the track energy exceeds this many times the static
        strain energy plus ``k_H z_max^2 / 2`` per wheel.
    reflection_tolerance : float
        A run stops when waves reflected by the model ends could reach this
        fraction of the dynamic rail displacement at the wheels (warning above
        half of it); estimated as `layer_reflection` times the displacement at
        the layer entrances, a bound (paper wheel, 25 margin bays: 0.15 % at
        40 m/s, 0.8 % at 80 m/s, where a doubled margin changes the harmonics
        by 1e-5).
    layer_reflection : float
        Bound of the layer's amplitude reflection coefficient (the default
        layer reflects 0.3 % of a 0-3 kHz pulse on the paper's track).
    max_steps : int
        Largest number of time steps (about 140 bytes per wheel and step).
    influence_tolerance : float
        Relative level at which the response to a unit contact force is
        truncated to a local window (0: always the whole model).

    Notes
    -----
    Against the Fourier-series solver (``fourail crosscheck``, one wheel,
    smooth rail, 8 harmonics): 40 m/s within 0.5 % with 10 elements, 0.05 %
    with 20; at 80 m/s 10 elements are 2-60 % off at 800-1067 Hz (harmonic 8
    coupled to -2), 20 within 0.75 %, `fine` within 0.1 %. Near the
    pinned-pinned resonance (10 um at 1000 Hz), against 40 elements and 40
    steps: 0.8 % with 10 and 20, 0.5 % with 20 and 40.
    """

    elements_per_bay: int = 20
    max_frequency: float = 3000.0
    steps_per_period: int = 20
    lead_in_time: float | None = None
    lead_in_tolerance: float = 1e-4
    max_lead_in_time: float = 10.0
    fine_lead_in_time: float = 0.1
    lead_in_max_frequency: float = 300.0
    ramp_fraction: float = 0.5
    margin_bays: int = 25
    absorbing_layer: AbsorbingLayer = field(default_factory=lambda: AbsorbingLayer(bays=25, mass_damping=300.0, stiffness_damping=3e-5))
    undamped: bool = False
    record_energy: bool = False
    record_field_from: float | None = None
    check_every: int = 100
    energy_limit: float = 1e3
    reflection_tolerance: float = 0.01
    layer_reflection: float = 0.005
    influence_tolerance: float = 1e-15
    max_steps: int = 1_000_000

    @classmethod
    def fine(cls, **overrides: object) -> "TimeDomainSettings":
        """Settings for components near the pinned-pinned frequency: 20 elements per bay, 40 steps per period.

        Parameters
        ----------
        **overrides
            Further fields.

        Returns
        -------
        TimeDomainSettings
        """
        values: dict[str, object] = {"elements_per_bay": 20, "steps_per_period": 40}
        values.update(overrides)
        return cls(**values)  # type: ignore[arg-type]

    def __post_init__(self) -> None:
        check_integer("settings.elements_per_bay", self.elements_per_bay)
        _number("settings.max_frequency", self.max_frequency, 0.0)
        check_integer("settings.steps_per_period", self.steps_per_period, 4)
        if self.lead_in_time is not None:
            _number("settings.lead_in_time", self.lead_in_time, 0.0, low_inclusive=True)
        _number("settings.lead_in_tolerance", self.lead_in_tolerance, 0.0)
        _number("settings.max_lead_in_time", self.max_lead_in_time, 0.0)
        _number("settings.fine_lead_in_time", self.fine_lead_in_time, 0.0, low_inclusive=True)
        _number("settings.lead_in_max_frequency", self.lead_in_max_frequency, 0.0)
        _number("settings.ramp_fraction", self.ramp_fraction, 0.0, low_inclusive=True)
        if self.ramp_fraction > 1.0:
            raise InputError(f"settings.ramp_fraction must be in [0, 1], got {self.ramp_fraction!r}")
        check_integer("settings.margin_bays", self.margin_bays, 0)
        if not isinstance(self.absorbing_layer, AbsorbingLayer):
            raise InputError("settings.absorbing_layer must be an AbsorbingLayer")
        if self.record_field_from is not None:
            _number("settings.record_field_from", self.record_field_from, -math.inf)
        check_integer("settings.check_every", self.check_every)
        _number("settings.energy_limit", self.energy_limit, 1.0)
        _number("settings.reflection_tolerance", self.reflection_tolerance, 0.0)
        _number("settings.layer_reflection", self.layer_reflection, 0.0, low_inclusive=True)
        _number("settings.influence_tolerance", self.influence_tolerance, 0.0, low_inclusive=True)
        check_integer("settings.max_steps", self.max_steps)
