"""Roughness of a case file: spectrum realisations and the contact filter.

A case file may ask for several random realisations of a roughness spectrum
(``[roughness] type = "spectrum"``, ``realisations = R``) and for the contact
filter of the finite patch (a ``[contact_filter]`` table). This module turns
those tables into the `Roughness` objects the solver takes, one per
realisation, with the filter applied to the roughness before solving, as the
reference paper's Eq. (5) intends ("roughness expressed in Eq. (4) is
understood to be the filtered roughness").

``[contact_filter]`` keys
-------------------------
model : "1d" (default) or "2d"
    `fourail.components.hertz.contact_filter_1d` or the Remington/Thompson
    `fourail.components.hertz.contact_filter_2d`.
weighting : "uniform" (default) or "pressure"
    Patch averaging of the one-dimensional filter.
half_length : float
    Patch semi-axis along the rail ``a`` [m], given directly. Otherwise ``a``
    (and ``b``) follow from Hertz theory for the wheel load and radii:
rail_radius, wheel_radius, wheel_transverse_radius, load, youngs_modulus, poisson
    Hertz inputs [m, m, m, N, Pa, -]; ``load`` and ``wheel_radius`` default
    to the case's wheel, ``rail_radius`` (crown radius of the rail head) to
    the wheel's ``rail_radius`` when it has one.
half_width : float
    Patch semi-axis across the rail ``b`` [m] (``"2d"``; default: Hertz ``b``).
alpha : float
    Lateral correlation parameter of the ``"2d"`` filter [-] (required there).

How the filter acts on each roughness type: a sampled profile (``spectrum``,
``profile``) is filtered line by line by FFT (`fourail.components.hertz.apply_contact_filter`);
a harmonic's amplitude is multiplied by ``H(2 pi / lambda)`` (a negative
``H`` of the one-dimensional filter, beyond its first zero, turns the phase by
``pi``); a smooth rail stays smooth.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, replace
from pathlib import Path
from typing import Any

import numpy as np
from numpy.typing import ArrayLike

from . import case as config
from ..components.hertz import (
    apply_contact_filter,
    contact_filter_1d,
    contact_filter_2d,
    contact_filter_band_db,
    contact_filter_transfer,
    contact_semi_axes,
)
from ..roughness.periodic import Harmonic, HarmonicSum, Profile, Roughness, Smooth
from ..components.track import Track
from ..validation import InputError, check_finite, check_positive

__all__ = [
    "CONTACT_FILTER_KEYS",
    "ContactFilter",
    "contact_filter_from_mapping",
    "roughness_realisations",
    "case_contact_filter",
    "case_roughness",
]

#: Keys accepted in ``[contact_filter]``.
CONTACT_FILTER_KEYS = frozenset({
    "model", "weighting", "half_length", "half_width", "alpha",
    "rail_radius", "wheel_radius", "wheel_transverse_radius", "load", "youngs_modulus", "poisson",
})
_HERTZ_KEYS = frozenset({"rail_radius", "wheel_radius", "wheel_transverse_radius", "load", "youngs_modulus",
                         "poisson"})
_ROUGHNESS_KEYS = frozenset(config._ROUGHNESS_KEYS) | {"realisations"}


@dataclass(frozen=True, kw_only=True)
class ContactFilter:
    """The contact filter of a finite patch, ready to apply.

    Attributes
    ----------
    half_length : float
        Patch semi-axis along the rail ``a`` [m].
    model : str
        ``"1d"`` or ``"2d"``.
    weighting : str
        ``"uniform"`` or ``"pressure"`` (``"1d"`` only).
    half_width : float or None
        Patch semi-axis across the rail ``b`` [m] (``"2d"``).
    alpha : float or None
        Lateral correlation parameter [-] (``"2d"``).
    source : str
        How ``a`` was obtained (free text).
    """

    half_length: float
    model: str = "1d"
    weighting: str = "uniform"
    half_width: float | None = None
    alpha: float | None = None
    source: str = ""

    def __post_init__(self) -> None:
        check_positive("contact_filter.half_length", self.half_length, "m")
        if self.model not in ("1d", "2d"):
            raise InputError(f"contact_filter.model must be '1d' or '2d', got {self.model!r}")
        if self.weighting not in ("uniform", "pressure"):
            raise InputError(f"contact_filter.weighting must be 'uniform' or 'pressure', got {self.weighting!r}")
        if self.model == "2d":
            if self.half_width is None or self.alpha is None:
                raise InputError("contact_filter.model = '2d' needs half_width [m] (or Hertz inputs) and alpha [-]")
            check_positive("contact_filter.half_width", self.half_width, "m")
            check_positive("contact_filter.alpha", self.alpha)

    def power(self, wavenumber: ArrayLike) -> np.ndarray:
        """Power transfer ``|H(k)|^2`` [-] at wavenumbers ``k`` [rad/m]."""
        if self.model == "1d":
            return contact_filter_1d(wavenumber, self.half_length, weighting=self.weighting)  # type: ignore[arg-type]
        return contact_filter_2d(wavenumber, self.half_length, self.half_width, self.alpha)  # type: ignore[arg-type]

    def transfer(self, wavenumber: ArrayLike) -> np.ndarray:
        """Amplitude factor applied to a roughness line of wavenumber ``k`` [rad/m] [-].

        The signed ``H(k)`` of the one-dimensional filter; ``sqrt(|H|^2)`` of the
        two-dimensional one (a power filter without phase).
        """
        if self.model == "1d":
            return contact_filter_transfer(wavenumber, self.half_length, weighting=self.weighting)  # type: ignore[arg-type]
        return np.sqrt(self.power(wavenumber))

    def band_db(self, wavelength_m: ArrayLike) -> np.ndarray:
        """Attenuation in 1/3-octave wavelength bands [dB] (<= 0; see `contact_filter_band_db`)."""
        return contact_filter_band_db(wavelength_m, self.half_length, model=self.model,  # type: ignore[arg-type]
                                      weighting=self.weighting, half_width=self.half_width,  # type: ignore[arg-type]
                                      alpha=self.alpha)

    def apply_samples(self, z: ArrayLike, period_length: float) -> np.ndarray:
        """Filter sampled periodic profiles (last axis: one period of ``period_length`` [m])."""
        return apply_contact_filter(z, period_length, self.half_length, model=self.model,  # type: ignore[arg-type]
                                    weighting=self.weighting, half_width=self.half_width,  # type: ignore[arg-type]
                                    alpha=self.alpha)

    def apply(self, roughness: Roughness) -> Roughness:
        """The filtered roughness (same type): profiles by FFT, harmonics by their amplitude."""
        if isinstance(roughness, Smooth):
            return roughness
        if isinstance(roughness, Profile):
            period = roughness.period_bays_ * roughness.sleeper_spacing
            z = self.apply_samples(np.asarray(roughness.z), period)
            return replace(roughness, z=tuple(z))
        if isinstance(roughness, Harmonic):
            h = float(self.transfer(2.0 * math.pi / roughness.wavelength))
            return replace(roughness, amplitude=roughness.amplitude * h)
        if isinstance(roughness, HarmonicSum):
            return HarmonicSum(tuple(self.apply(h) for h in roughness.harmonics))
        raise InputError(f"the contact filter cannot be applied to roughness of type {type(roughness).__name__}")


def _optional(spec: Mapping[str, Any], key: str, default: Any) -> Any:
    value = spec.get(key, default)
    return default if value is None else value


def contact_filter_from_mapping(
    spec: Mapping[str, Any],
    *,
    wheel_load: float | None = None,
    wheel_radius: float | None = None,
    rail_radius: float | None = None,
) -> ContactFilter:
    """Build a `ContactFilter` from a ``[contact_filter]`` table.

    Parameters
    ----------
    spec : mapping
        The table (keys in `CONTACT_FILTER_KEYS`, see the module notes).
    wheel_load : float, optional
        Static wheel load [N] used by Hertz theory unless ``load`` is given.
    wheel_radius : float, optional
        Wheel rolling radius [m] unless ``wheel_radius`` is given.
    rail_radius : float, optional
        Crown radius of the rail head [m] unless ``rail_radius`` is given.

    Raises
    ------
    InputError
        Naming an unknown key, a missing Hertz input or a bad value.
    """
    config.check_keys("contact_filter", spec, set(CONTACT_FILTER_KEYS))
    model = spec.get("model", "1d")
    weighting = spec.get("weighting", "uniform")
    if model not in ("1d", "2d"):
        raise InputError(f"contact_filter.model must be '1d' or '2d', got {model!r}")
    if model == "2d" and "weighting" in spec:
        raise InputError("contact_filter.weighting applies to model = '1d' only")
    if model == "1d" and ("alpha" in spec or "half_width" in spec):
        bad = "alpha" if "alpha" in spec else "half_width"
        raise InputError(f"contact_filter.{bad} applies to model = '2d' only")
    alpha = spec.get("alpha")
    if model == "2d":
        if alpha is None:
            raise InputError("contact_filter.model = '2d' needs alpha (lateral correlation parameter [-])")
        alpha = check_positive("contact_filter.alpha", alpha)
    half_width = spec.get("half_width")
    if "half_length" in spec:
        given = sorted(_HERTZ_KEYS & set(spec))
        if given:
            raise InputError(
                f"[contact_filter]: give half_length or the Hertz inputs ({', '.join(given)}), not both"
            )
        a = check_positive("contact_filter.half_length", spec["half_length"], "m")
        if model == "2d" and half_width is None:
            raise InputError("contact_filter.model = '2d' with half_length needs half_width [m] too")
        source = f"half-length a = {a:g} m (given)"
    else:
        load = _optional(spec, "load", wheel_load)
        rw = _optional(spec, "wheel_radius", wheel_radius)
        rr = _optional(spec, "rail_radius", rail_radius)
        for key, value in (("load", load), ("wheel_radius", rw), ("rail_radius", rr)):
            if value is None:
                raise InputError(
                    f"[contact_filter] needs half_length [m], or {key} for the Hertz patch "
                    "(rail_radius: crown radius of the rail head [m])"
                )
        load = check_positive("contact_filter.load", load, "N")
        rw = check_positive("contact_filter.wheel_radius", rw, "m")
        rr = check_positive("contact_filter.rail_radius", rr, "m")
        kwargs = {}
        for key in ("wheel_transverse_radius", "youngs_modulus", "poisson"):
            if key in spec:
                kwargs[key] = check_finite(f"contact_filter.{key}", spec[key])
        try:
            a_h, b_h = contact_semi_axes(load, rw, rr, **kwargs)
        except InputError as exc:
            raise InputError(f"contact_filter: {exc}") from None
        a = float(a_h)
        if half_width is None:
            half_width = float(b_h)
        source = (f"Hertz half-length a = {a * 1e3:.4g} mm (W = {load:g} N, R_w = {rw:g} m, "
                  f"R_r = {rr:g} m)")
    if half_width is not None:
        half_width = check_positive("contact_filter.half_width", half_width, "m")
    return ContactFilter(half_length=a, model=model, weighting=weighting,
                         half_width=half_width if model == "2d" else None, alpha=alpha, source=source)


def _realisations(spec: Mapping[str, Any]) -> int:
    r = spec.get("realisations", 1)
    if not isinstance(r, int) or isinstance(r, bool) or r < 1:
        raise InputError(f"roughness.realisations must be an integer >= 1, got {r!r}")
    return r


def roughness_realisations(
    spec: Mapping[str, Any],
    contact_filter: Mapping[str, Any] | ContactFilter | None = None,
    *,
    speed: float,
    track: Track,
    folder: str | Path = ".",
    wheel_load: float | None = None,
    wheel_radius: float | None = None,
    rail_radius: float | None = None,
) -> list[Roughness]:
    """The roughness of a case, one object per realisation, contact-filtered.

    Parameters
    ----------
    spec : mapping
        The ``[roughness]`` table: every key `fourail.io.case.load_case`
        accepts, plus ``realisations`` (integer >= 1, ``type = "spectrum"``
        only; default 1).
    contact_filter : mapping or ContactFilter, optional
        The ``[contact_filter]`` table (see the module notes); ``None`` or an
        absent table: no filter.
    speed : float
        Running speed [m/s] (harmonics given by frequency).
    track : Track
        Gives the sleeper spacing ``L`` [m].
    folder : str or Path
        Folder of the case file (relative ``file`` paths).
    wheel_load, wheel_radius, rail_radius : float, optional
        Static wheel load [N], wheel rolling radius [m] and rail-head crown
        radius [m] for the Hertz patch (see `contact_filter_from_mapping`).

    Returns
    -------
    list of Roughness
        ``R`` profiles for a spectrum with ``realisations = R`` (realisation
        ``i`` uses the ``i``-th row of phases drawn from ``seed``, so the
        first one is the profile a single realisation with that seed gives),
        otherwise one roughness.

    Raises
    ------
    InputError
        Naming the offending key.
    """
    config.check_keys("roughness", spec, set(_ROUGHNESS_KEYS))
    R = _realisations(spec)
    kind = spec.get("type", "smooth")
    if R > 1 and kind != "spectrum":
        raise InputError(f"roughness.realisations applies to type = 'spectrum' only, got type = {kind!r}")
    if isinstance(contact_filter, ContactFilter) or contact_filter is None:
        filt = contact_filter
    else:
        filt = contact_filter_from_mapping(contact_filter, wheel_load=wheel_load, wheel_radius=wheel_radius,
                                           rail_radius=rail_radius)
    base = {k: v for k, v in spec.items() if k != "realisations"}
    if kind != "spectrum":
        rough = config._roughness_from_mapping(base, speed, track, Path(folder))
        return [filt.apply(rough) if filt is not None else rough]

    from ..roughness.spectrum import RoughnessSpectrum, load_spectrum_preset, realise_profile

    # The checks of config.py for this type, with the same messages.
    N = spec.get("period_bays")
    if not isinstance(N, int) or isinstance(N, bool) or N < 1:
        raise InputError(f"roughness.period_bays must be an integer >= 1, got {N!r}")
    if ("file" in spec) == ("preset" in spec):
        raise InputError("roughness.type = 'spectrum' needs exactly one of file or preset")
    unused = sorted(set(spec) & {"amplitude", "wavelength", "frequency", "phase", "components"})
    if unused:
        raise InputError(f"roughness.type = 'spectrum' does not take {', '.join(unused)}")
    lam_min = check_positive("roughness.shortest_wavelength", spec.get("shortest_wavelength", 0.02), "m")
    seed = spec.get("seed")
    if seed is not None and (not isinstance(seed, int) or isinstance(seed, bool) or seed < 0):
        raise InputError(f"roughness.seed must be an integer >= 0, got {seed!r}")
    if "preset" in spec:
        spectrum = load_spectrum_preset(spec["preset"])
    else:
        path = Path(folder) / spec["file"]
        if not path.is_file():
            raise InputError(f"roughness.file not found: {path}")
        spectrum = RoughnessSpectrum.from_csv(path)
    L = track.sleeper_spacing
    x, z = realise_profile(spectrum, N * L, seed=seed, realisations=R)
    z = np.atleast_2d(z)
    if filt is not None:
        z = filt.apply_samples(z, N * L)
    return [Profile.from_samples(x, zi, N, L, lam_min) for zi in z]


def case_contact_filter(case_spec: Mapping[str, Any], wheels: Sequence[Any]) -> ContactFilter | None:
    """The `ContactFilter` of a whole case-file mapping, or ``None`` without ``[contact_filter]``.

    The Hertz patch uses the static load of the first wheel, the
    ``wheel_radius`` and ``rail_radius`` of the first ``[[wheels]]`` table
    when given, and otherwise the ``radius`` of the track preset's wheel;
    keys of ``[contact_filter]`` take precedence.

    Raises
    ------
    InputError
        Also when a Hertz patch is asked for but the wheels carry different
        static loads: the solver takes one roughness for all wheels, so one
        filter must serve them all (give ``half_length`` or ``load``).
    """
    filt = case_spec.get("contact_filter")
    if filt is None:
        return None
    if not isinstance(filt, Mapping):
        raise InputError(f"[contact_filter] must be a table, got {type(filt).__name__}")
    wheels_spec = case_spec.get("wheels") or [{}]
    first = wheels_spec[0] if isinstance(wheels_spec, list) and isinstance(wheels_spec[0], Mapping) else {}
    loads = [float(w.static_load) for w in wheels]
    if "half_length" not in filt and "load" not in filt and max(loads) > min(loads) * (1.0 + 1e-12):
        raise InputError(
            "[contact_filter]: the wheels carry different static loads, so their Hertz patches differ; "
            "give half_length or load (one filter for the rail roughness all wheels see)"
        )
    from ..components.presets import load_preset

    track = case_spec.get("track")
    preset = track.get("preset", "paper") if isinstance(track, Mapping) else "paper"
    preset_wheel = load_preset(preset).get("wheel") or {}
    return contact_filter_from_mapping(
        filt,
        wheel_load=loads[0],
        wheel_radius=first.get("wheel_radius", preset_wheel.get("radius")),
        rail_radius=first.get("rail_radius"),
    )


def case_roughness(
    case_spec: Mapping[str, Any],
    *,
    speed: float,
    track: Track,
    wheels: Sequence[Any],
    folder: str | Path = ".",
) -> list[Roughness]:
    """`roughness_realisations` for a whole case-file mapping.

    Takes ``[roughness]`` (default smooth) and ``[contact_filter]`` (optional,
    see `case_contact_filter`) from ``case_spec``; ``wheels`` are the case's
    `Wheel` objects (their static loads set the Hertz patch).

    Raises
    ------
    InputError
        Naming the offending key.
    """
    spec = case_spec.get("roughness", {"type": "smooth"})
    filt = case_contact_filter(case_spec, wheels)
    return roughness_realisations(spec, filt, speed=speed, track=track, folder=folder)
