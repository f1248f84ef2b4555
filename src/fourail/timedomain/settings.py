"""Numerical settings of the time-domain model."""

from __future__ import annotations

import math
from dataclasses import dataclass, field

from ..errors import SimulationError
from ..errors import InputError
from .model import AbsorbingLayer

__all__ = ["TimeDomainSettings", "SimulationError"]


def _positive_int(name: str, value: object, minimum: int = 1) -> None:
    if not isinstance(value, int) or isinstance(value, bool) or value < minimum:
        raise InputError(f"{name} must be an integer >= {minimum}, got {value!r}")


def _number(name: str, value: object, low: float, low_inclusive: bool = False) -> None:
    ok = isinstance(value, (int, float)) and not isinstance(value, bool) and math.isfinite(value)
    ok = ok and (value >= low if low_inclusive else value > low)
    if not ok:
        raise InputError(f"{name} must be a finite number {'>=' if low_inclusive else '>'} {low:g}, got {value!r}")


@dataclass(frozen=True, kw_only=True)
class TimeDomainSettings:
    """Discretisation and run-control parameters.

    Attributes
    ----------
    elements_per_bay : int
        Rail elements per sleeper bay (element length ``L / elements_per_bay``).
        The Timoshenko element is exact for statics; its frequencies converge
        as ``h^2``: the first pinned-pinned frequency of the paper's rail is
        0.04 % high with 20 elements per 0.6 m bay (0.16 % with 10). The mesh
        is periodic with the element length, so it couples force harmonic
        ``k`` (of the sleeper-passing frequency) to ``k - elements_per_bay``:
        keep it at least twice the highest harmonic analysed (see
        `TimeDomainResult.mesh_frequency`).
    max_frequency : float
        Highest frequency of interest ``f_max`` [Hz]; the time step is
        ``1 / (steps_per_period f_max)``, rounded down so that one period of
        the fundamental frequency is a whole number of steps.
    steps_per_period : int
        Time steps per period of `max_frequency`. The Newmark average
        acceleration rule lengthens a period by about ``(2 pi / n)^2 / 12``
        (0.8 % at ``f_max`` for n = 20, 0.09 % at ``f_max / 3``).
    lead_in_time : float or None
        Time [s] the wheels roll before the analysis window (which starts at
        t = 0), for the start-up transient to decay. None (default): chosen
        by convergence for a moving load (`fourail.timedomain.leadin`): the
        lead-in is stepped one period ``1/f1`` at a time, first with the
        coarse and then with the fine time step, until the estimated
        transient left in the force harmonics is at most `lead_in_tolerance`
        of the largest harmonic; 2 s for a standing wheel. A number fixes it
        (the run then only checks the two halves of the window). With
        ``viscous`` damping the low-frequency modes of wheel and track
        (40-80 Hz for the paper's track) are lightly damped (about 2 % of
        critical, time constant ~0.3 s): a fixed 2 s lead-in left 0.4 N
        (20 %) in the 1.8 N component at 33 Hz of two paper wheels on a
        500 Hz roughness at 40 m/s.
    lead_in_tolerance : float
        Automatic lead-in: largest estimated transient left in the harmonics
        of the window, relative to the largest harmonic (default 1e-4).
    max_lead_in_time : float
        Automatic lead-in: longest lead-in [s]; a run that has not converged
        by then goes on with a warning naming the estimate.
    fine_lead_in_time : float
        The last part [s] of the lead-in, stepped with the fine time step
        (for the high-frequency response to settle after the switch).
    lead_in_max_frequency : float
        Highest frequency [Hz] resolved in the first, coarse part of the
        lead-in (time step ``1 / (steps_per_period * lead_in_max_frequency)``).
    ramp_fraction : float
        Fraction of the coarse lead-in (of the fine one if there is no coarse
        part) over which the roughness is faded in (half-cosine), in [0, 1];
        with the automatic lead-in, of `leadin.RAMP_BASE_TIME` (2 s).
    margin_bays : int
        Track [bays] between the wheels and each absorbing layer. The model
        follows the wheels: whenever they have rolled one bay, the state is
        shifted back by one bay (the track is periodic), so the model length
        does not grow with the distance travelled.
    absorbing_layer : AbsorbingLayer
        Graded damping layer at both ends of the model.
    undamped : bool
        Drop all damping of track and layer (for checks of the integrator).
    record_field_from : float or None
        Record the rail displacement at every node and the sleeper
        displacements and velocities at each step with ``t >=`` this time
        [s] (`TimeDomainResult.field`); None (default) records nothing.
    record_energy : bool
        Record the total mechanical energy at every step (track, wheels,
        contact springs and the wheel loads' potential; costs two sparse
        products per step).
    check_every : int
        Steps between energy checks.
    energy_limit : float
        A run stops when the track energy exceeds `energy_limit` times the
        reference energy (static strain energy plus ``k_H z_max^2 / 2`` per wheel).
    reflection_tolerance : float
        A run stops when the estimated amplitude of waves reflected by the
        model ends exceeds this fraction of the dynamic rail displacement at
        the wheels (and warns above half of it). The estimate,
        ``layer_reflection * A_entrance / A_wheel`` with ``A_entrance`` the
        largest displacement at the layer entrances during the fine lead-in
        and the window, ignores
        the attenuation on the way back and is conservative: for the paper's
        wheel with the default 25 margin bays it gives 0.15 % at 40 m/s and
        0.8 % at 80 m/s (where the wake behind the wheel is still 4.4 um at
        the rear layer, 15 m behind), while doubling the margin changes the
        harmonics by only 1e-5 of the largest at both speeds.
    layer_reflection : float
        Design upper bound of the amplitude reflection coefficient of the
        absorbing layer used in that estimate. The default layer reflects
        0.3 % of a broadband (0-3 kHz) pulse on the paper's track; the test
        suite checks that it stays below 0.5 %.
    max_steps : int
        Largest number of time steps a run may take (a guard against runs
        that would not finish, e.g. a very low speed with a fine time step;
        a run keeps about 140 bytes per wheel and step).
    influence_tolerance : float
        Relative size below which the rail's response to a unit contact force
        in one time step is truncated to a local window (set 0 to always
        solve the whole model for it).

    Notes
    -----
    Measured discretisation errors of the force harmonics (paper wheel,
    largest change relative to the largest component). Smooth rail at
    40 m/s, first 8 harmonics: 10 elements per bay and 20 steps per period
    against 20 and 40, 0.02 %. 10 um roughness at 1000 Hz, 40 m/s (next to
    the pinned-pinned resonance, where both the mesh's stiffening and the
    integrator's period error shift the peak), against 40 elements and 40
    steps: 0.8 % for 10 elements and 20 steps, 0.5 % for 20 and 40.

    Against the Fourier-series solver (``fourail crosscheck``, single paper
    wheel, smooth rail, first 8 harmonics): at 40 m/s 10 elements per bay
    agree within 0.5 %, 20 (the default) within 0.05 %. At 80 m/s 10 elements agree within 0.1 % up to
    533 Hz, but the harmonics 6-8 (800-1067 Hz) differ by 2-60 %, mostly in
    phase, through the mesh coupling of harmonic 8 to harmonic -2 (2.7 kN)
    next to the pinned-pinned resonance; 20 elements (the default) agree
    within 0.75 %, 20 elements with 40 steps per period (`fine`) within 0.1 %.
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
            Further fields of `TimeDomainSettings`.

        Returns
        -------
        TimeDomainSettings
        """
        values: dict[str, object] = {"elements_per_bay": 20, "steps_per_period": 40}
        values.update(overrides)
        return cls(**values)  # type: ignore[arg-type]

    def __post_init__(self) -> None:
        _positive_int("settings.elements_per_bay", self.elements_per_bay)
        _number("settings.max_frequency", self.max_frequency, 0.0)
        _positive_int("settings.steps_per_period", self.steps_per_period, 4)
        if self.lead_in_time is not None:
            _number("settings.lead_in_time", self.lead_in_time, 0.0, low_inclusive=True)
        _number("settings.lead_in_tolerance", self.lead_in_tolerance, 0.0)
        _number("settings.max_lead_in_time", self.max_lead_in_time, 0.0)
        _number("settings.fine_lead_in_time", self.fine_lead_in_time, 0.0, low_inclusive=True)
        _number("settings.lead_in_max_frequency", self.lead_in_max_frequency, 0.0)
        _number("settings.ramp_fraction", self.ramp_fraction, 0.0, low_inclusive=True)
        if self.ramp_fraction > 1.0:
            raise InputError(f"settings.ramp_fraction must be in [0, 1], got {self.ramp_fraction!r}")
        _positive_int("settings.margin_bays", self.margin_bays, 0)
        if not isinstance(self.absorbing_layer, AbsorbingLayer):
            raise InputError("settings.absorbing_layer must be an AbsorbingLayer")
        if self.record_field_from is not None:
            _number("settings.record_field_from", self.record_field_from, -math.inf)
        _positive_int("settings.check_every", self.check_every)
        _number("settings.energy_limit", self.energy_limit, 1.0)
        _number("settings.reflection_tolerance", self.reflection_tolerance, 0.0)
        _number("settings.layer_reflection", self.layer_reflection, 0.0, low_inclusive=True)
        _number("settings.influence_tolerance", self.influence_tolerance, 0.0, low_inclusive=True)
        _positive_int("settings.max_steps", self.max_steps)
