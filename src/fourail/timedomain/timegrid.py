"""The time instants of a run: coarse lead-in, fine lead-in and the analysis window.

The window ``t >= 0`` is a whole number of periods of the fundamental
frequency ``f1``, each a whole number of fine time steps; the lead-in before
it is stepped first with a coarse step (`lead_in_max_frequency`), then with
the fine one, the roughness faded in over its start.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

import numpy as np

from ..errors import InputError
from ..validation import check_integer
from .settings import TimeDomainSettings

__all__ = ["TimeGrid", "roughness_period", "time_grid", "ramp", "fundamental", "fixed_lead_in", "STANDING_LEAD_IN"]


def roughness_period(roughness: Any, sleeper_spacing: float) -> int:
    """Number of bays ``N`` [bays] after which track and roughness repeat together.

    Parameters
    ----------
    roughness : fourail roughness, callable or None
        Anything with ``period_bays(L)`` (every `fourail.roughness` type); a
        plain callable raises `InputError` (give the fundamental frequency);
        None: a smooth rail, ``N = 1``.
    sleeper_spacing : float
        ``L`` [m].

    Returns
    -------
    int
    """
    if roughness is None:
        return 1
    method = getattr(roughness, "period_bays", None)
    if method is None:
        raise InputError(
            "roughness: a plain callable has no known period; pass fundamental_frequency "
            "(c / (N L) for a profile repeating every N bays)"
        )
    return int(method(sleeper_spacing))


@dataclass(frozen=True)
class TimeGrid:
    """Time instants of a run.

    Attributes
    ----------
    time : numpy.ndarray
        Instants [s]: coarse lead-in, fine lead-in, analysis window ``t >= 0``.
    window_start, coarse_steps : int
        Index of ``t = 0`` in `time`; number of coarse lead-in steps.
    time_step : float
        Fine time step [s].
    fundamental_frequency : float or None
        ``f1`` [Hz] (None for a standing wheel).
    periods : int
        Periods of ``1/f1`` in the window (0 for a standing wheel).
    """

    time: np.ndarray
    window_start: int
    time_step: float
    fundamental_frequency: float | None
    periods: int
    coarse_steps: int

    @property
    def ramp_length(self) -> float:
        """Length [s] of the lead-in part over which the roughness is faded in (coarse part, else all)."""
        t = self.time
        return float((t[self.coarse_steps] - t[0]) if self.coarse_steps else (t[self.window_start] - t[0]))


#: Lead-in [s] of a standing wheel when `TimeDomainSettings.lead_in_time` is None.
STANDING_LEAD_IN = 2.0


def fixed_lead_in(settings: TimeDomainSettings) -> float:
    """The fixed lead-in [s]: `settings.lead_in_time`, or `STANDING_LEAD_IN` when it is None.

    Parameters
    ----------
    settings : TimeDomainSettings

    Returns
    -------
    float
    """
    return STANDING_LEAD_IN if settings.lead_in_time is None else float(settings.lead_in_time)


def fundamental(speed: float, sleeper_spacing: float, roughness: Any, fundamental_frequency: float | None) -> float:
    """The fundamental frequency ``f1`` [Hz] of a moving run: given, or ``c / (N L)`` from the roughness period.

    Parameters
    ----------
    speed, sleeper_spacing, roughness, fundamental_frequency : As `time_grid`.

    Returns
    -------
    float
    """
    return _fundamental(speed, sleeper_spacing, roughness, fundamental_frequency)


def _fundamental(speed: float, sleeper_spacing: float, roughness: Any, fundamental_frequency: float | None) -> float:
    if fundamental_frequency is None:
        return speed / (roughness_period(roughness, sleeper_spacing) * sleeper_spacing)
    f1 = fundamental_frequency
    if not (isinstance(f1, (int, float)) and math.isfinite(f1) and f1 > 0):
        raise InputError(f"fundamental_frequency must be a finite number > 0 Hz, got {f1!r}")
    return float(f1)


def _moving_steps(speed: float, L: float, f1: float, periods: int | None, settings: TimeDomainSettings):
    """``(dt, periods, n_window, n_fine_lead, n_coarse, coarse_len)`` for a moving wheel."""
    dt_target = 1.0 / (settings.steps_per_period * settings.max_frequency)
    steps_per_f1 = max(1, int(math.ceil(1.0 / (f1 * dt_target) - 1e-9)))
    dt = 1.0 / (f1 * steps_per_f1)
    if periods is None:
        periods = max(2, int(math.ceil(10.0 * L / speed * f1 - 1e-9)))
    periods = check_integer("periods", periods)
    n_window = periods * steps_per_f1
    lead = fixed_lead_in(settings)
    dt_coarse = 1.0 / (settings.steps_per_period * settings.lead_in_max_frequency)
    if dt_coarse <= dt:
        n_fine_lead = int(math.ceil(lead / dt - 1e-9))
        n_coarse, coarse_len = 0, 0.0
    else:
        n_fine_lead = int(math.ceil(min(settings.fine_lead_in_time, lead) / dt - 1e-9))
        coarse_len = max(lead - n_fine_lead * dt, 0.0)
        n_coarse = int(math.ceil(coarse_len / dt_coarse - 1e-9))
    return dt, periods, n_window, n_fine_lead, n_coarse, coarse_len


def time_grid(
    speed: float,
    sleeper_spacing: float,
    roughness: Any,
    fundamental_frequency: float | None,
    periods: int | None,
    duration: float | None,
    settings: TimeDomainSettings,
) -> TimeGrid:
    """The time instants of a run (`InputError` beyond ``settings.max_steps`` steps).

    Parameters
    ----------
    speed : float
        ``c`` [m/s], >= 0.
    sleeper_spacing : float
        ``L`` [m].
    roughness : fourail roughness, callable or None
        Sets the default ``f1 = c / (N L)`` (`roughness_period`).
    fundamental_frequency : float or None
        ``f1`` [Hz]; default from the roughness.
    periods : int or None
        Periods of ``1/f1`` in the window (default: enough for 10 bays, >= 2).
    duration : float or None
        Window [s] for ``speed = 0`` (required then, refused otherwise).
    settings : TimeDomainSettings

    Returns
    -------
    TimeGrid
    """
    if speed > 0:
        if duration is not None:
            raise InputError("duration is only for speed = 0; give periods for a moving load")
        f1 = _fundamental(speed, sleeper_spacing, roughness, fundamental_frequency)
        dt, periods, n_window, n_fine_lead, n_coarse, coarse_len = _moving_steps(
            speed, sleeper_spacing, f1, periods, settings
        )
    else:
        f1 = None
        if duration is None or not (isinstance(duration, (int, float)) and math.isfinite(duration) and duration > 0):
            raise InputError(f"duration must be a finite number > 0 s when speed = 0, got {duration!r}")
        dt = 1.0 / (settings.steps_per_period * settings.max_frequency)
        n_window = int(math.ceil(duration / dt))
        n_fine_lead = int(math.ceil(fixed_lead_in(settings) / dt - 1e-9))
        n_coarse, coarse_len, periods = 0, 0.0, 0
    n_total = n_coarse + n_fine_lead + n_window
    if n_total > settings.max_steps:
        raise InputError(
            f"the run would take {n_total} time steps, more than settings.max_steps = {settings.max_steps}: "
            f"reduce periods or duration, raise the speed, or lower settings.max_frequency"
        )
    t_fine0 = -n_fine_lead * dt
    t = t_fine0 + dt * np.arange(n_fine_lead + n_window + 1)
    if n_coarse:
        t_coarse = t_fine0 - (coarse_len / n_coarse) * np.arange(n_coarse, 0, -1)
        t = np.concatenate([t_coarse, t])
    return TimeGrid(t, n_coarse + n_fine_lead, dt, f1, int(periods), n_coarse)


def ramp(t: np.ndarray, t0: float, duration: float) -> np.ndarray:
    """Half-cosine weights in [0, 1] fading in from 0 at `t0` to 1 at ``t0 + duration``.

    Parameters
    ----------
    t : numpy.ndarray
        Instants [s].
    t0, duration : float
        Start and length [s] of the ramp; ``duration <= 0`` gives 1 everywhere.

    Returns
    -------
    numpy.ndarray
    """
    if duration <= 0:
        return np.ones_like(t)
    s = np.clip((t - t0) / duration, 0.0, 1.0)
    return 0.5 - 0.5 * np.cos(math.pi * s)
