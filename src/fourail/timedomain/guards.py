"""Checks of a finished run: reflections from the model ends, loss of contact, start-up transient."""

from __future__ import annotations

import numpy as np

from ..errors import SimulationError
from .history import TimeDomainResult
from .model import TrackModel
from .settings import TimeDomainSettings

__all__ = ["layer_probe_dofs", "reflection_warnings", "result_warnings"]


def layer_probe_dofs(model: TrackModel) -> np.ndarray:
    """Displacement DOFs of the rail nodes at the entrances of the rear and the front absorbing layer.

    Parameters
    ----------
    model : TrackModel

    Returns
    -------
    numpy.ndarray of int, shape (2,)
    """
    layer_len = model.layer.bays * model.sleeper_spacing
    probe_nodes = np.array(
        [np.argmin(np.abs(model.x_nodes - (model.x_left + layer_len))),
         np.argmin(np.abs(model.x_nodes - (model.x_right - layer_len)))]
    )
    return model.w_dof[probe_nodes]


def reflection_warnings(
    model: TrackModel,
    settings: TimeDomainSettings,
    speed: float,
    rail_displacement: np.ndarray,
    probe: np.ndarray,
    window_start: int,
    coarse_steps: int,
) -> list[str]:
    """A warning if waves reaching the model ends could reflect back to the wheels above half the tolerance.

    A bound (no attenuation on the way back) from the waves reaching the layers
    in the fine lead-in and the window; `SimulationError` above the tolerance.

    Parameters
    ----------
    model : TrackModel
    settings : TimeDomainSettings
    speed : float
        ``c`` [m/s] (no check for a standing wheel).
    rail_displacement, probe : numpy.ndarray
        Rail displacement [m] under the wheels ``(M, n)`` and at the layer
        entrances ``(2, n)``.
    window_start, coarse_steps : int
        Index of ``t = 0`` and number of coarse lead-in steps.

    Returns
    -------
    list of str
    """
    if model.layer.bays == 0 or settings.undamped or speed <= 0:
        return []
    win = slice(window_start, None)
    dyn = 0.5 * (rail_displacement[:, win].max(axis=1) - rail_displacement[:, win].min(axis=1))
    probe_max = float(np.max(np.abs(probe[:, coarse_steps:])))
    estimate = settings.layer_reflection * probe_max / max(float(dyn.min()), 1e-300)
    message = (
        f"waves reaching the absorbing layers ({probe_max:.3g} m) could reflect back to the wheels "
        f"with up to {100 * estimate:.3g} % of the dynamic rail displacement there ({dyn.min():.3g} m)"
    )
    if estimate > settings.reflection_tolerance:
        raise SimulationError(
            message + f", more than {100 * settings.reflection_tolerance:g} %; increase "
            "settings.margin_bays or settings.absorbing_layer.bays"
        )
    return [message] if estimate > 0.5 * settings.reflection_tolerance else []


def result_warnings(result: TimeDomainResult) -> list[str]:
    """Warnings of a finished run: loss of contact (Hertz contact), start-up transient left in the window.

    Parameters
    ----------
    result : TimeDomainResult

    Returns
    -------
    list of str
    """
    out = []
    if result.contact == "hertz":
        for l in range(len(result.wheels)):
            frac = result.loss_of_contact(l)
            if frac > 0:
                out.append(f"wheel {l}: loss of contact during {100 * frac:.3g} % of the analysis window")
    if result.speed > 0 and result.periods >= 2:
        change = result.steady_state_change(result.fundamental_frequency, 8)
        if change > 0.01:
            out.append(
                f"harmonics differ by {100 * change:.3g} % between the two halves of the analysis window: "
                "the start-up transient has not decayed; increase settings.lead_in_time or the periods"
            )
    return out
