"""``[roughness] type = "profile"``: a measured profile file, on the period grid or resampled onto it."""

from __future__ import annotations

from collections.abc import Mapping
from pathlib import Path
from typing import Any

from ..roughness.periodic import Profile
from ..errors import InputError

__all__ = ["RESAMPLE_METHODS", "SHORTEST_WAVELENGTH", "profile_from_table"]

#: Default ``[roughness] shortest_wavelength`` [m] of a profile or spectrum (the contact-patch limit).
SHORTEST_WAVELENGTH = 0.02

#: Values of ``[roughness] resample`` (``true`` is ``"cubic"``, ``false`` refuses samples off the grid).
RESAMPLE_METHODS = ("cubic", "linear", "fourier")
_RESAMPLE_TEXT = {"cubic": "a periodic cubic spline (scipy CubicSpline, bc_type='periodic')",
                  "linear": "periodic piecewise-linear interpolation",
                  "fourier": "trigonometric (Fourier) interpolation"}


def profile_from_table(spec: Mapping[str, Any], N: int, sleeper_spacing: float, path: Path) -> Profile:
    """The `Profile` of a ``[roughness]`` table of ``type = "profile"``.

    Parameters
    ----------
    spec : mapping
        The table (``shortest_wavelength``, ``resample``).
    N : int (its ``period_bays``)
    sleeper_spacing : float (``L`` [m])
    path : Path (the profile file)

    Returns
    -------
    Profile
    """
    from .csv import read_profile_csv

    x, z = read_profile_csv(path)
    method = _resample_method(spec)
    lam = spec.get("shortest_wavelength", SHORTEST_WAVELENGTH)
    try:
        return Profile.from_samples(x, z, N, sleeper_spacing, lam)
    except InputError as exc:
        if method is None or "uniform samples" not in str(exc):
            if "resample" in str(exc):
                why = str(exc).split("; pass resample")[0]
                raise InputError(f"roughness.file {path.name}: {why}; set [roughness] resample = \"cubic\" "
                                 "(or \"linear\", \"fourier\") to interpolate measured samples onto that grid "
                                 "(see docs/cases.md)") from None
            raise
    profile = Profile.from_samples(x, z, N, sleeper_spacing, lam, resample=True, interpolation=method)
    from ..errors import ResampledInputWarning, issue

    P = N * sleeper_spacing
    issue(f"roughness.file {path.name}: {x.size} samples from x = {x[0]:g} to {x[-1]:g} m "
          f"({_off_grid_reason(x, P)}) resampled onto the uniform grid of {len(profile.z)} points over "
          f"{N} bays ({P:g} m) by {_RESAMPLE_TEXT[method]} ([roughness] resample = {method!r})",
          ResampledInputWarning)
    return profile


def _resample_method(spec: Mapping[str, Any]) -> str | None:
    """``[roughness] resample`` as an interpolation name, or None (refuse samples off the grid)."""
    value = spec.get("resample", False)
    if value is True:
        return "cubic"
    if value is False:
        return None
    if value not in RESAMPLE_METHODS:
        raise InputError(f"roughness.resample must be true, false or one of {', '.join(RESAMPLE_METHODS)}, "
                         f"got {value!r}")
    return value


def _off_grid_reason(x: Any, period: float) -> str:
    """Why samples are not the uniform grid from 0: end point, start, spacing."""
    import numpy as np

    reasons = []
    if abs(x[-1] - x[0] - period) <= 1e-9 * period:
        reasons.append("the end point x = N L included")
    if abs(x[0]) > 1e-9 * period:
        reasons.append(f"starting at x = {x[0]:g} m, not 0")
    d = np.diff(x)
    if np.ptp(d) > 1e-6 * np.mean(d):
        reasons.append(f"spacing {d.min():.4g} to {d.max():.4g} m, not uniform")
    return "; ".join(reasons) or "not on the grid"
