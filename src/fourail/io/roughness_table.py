"""The ``[roughness]`` and ``[contact_filter]`` tables of a case file, to roughness objects.

Each key is checked here once and the roughness built once per realisation, contact-filtered before
solving (paper Eq. 5; `fourail.roughness.ContactFilter.apply`). Keys: ``docs/cases.md``.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any

from ..components.track import Track
from ..roughness.contact_filter import ContactFilter
from ..roughness.periodic import MAX_PERIOD_BAYS, WAVELENGTH_RTOL, Harmonic, HarmonicSum, Profile, Roughness, Smooth
from ..errors import InputError
from ..validation import check_finite, check_keys, check_positive
from .profile_table import SHORTEST_WAVELENGTH

__all__ = [
    "ROUGHNESS_KEYS",
    "ROUGHNESS_TYPES",
    "CONTACT_FILTER_KEYS",
    "ContactFilter",
    "roughness_from_table",
    "contact_filter_from_mapping",
    "roughness_realisations",
    "case_contact_filter",
    "case_roughness",
    "HERTZ_DEFAULTS",
    "contact_filter_inputs",
]

#: Defaults of the Hertz inputs of ``[contact_filter]`` (`fourail.components.hertz.hertz_contact`).
HERTZ_DEFAULTS = {"youngs_modulus": 2.1e11, "poisson": 0.3}

#: Keys accepted in ``[roughness]`` (see the module notes).
ROUGHNESS_KEYS = frozenset({
    "type", "amplitude", "wavelength", "frequency", "phase", "components", "file", "period_bays",
    "shortest_wavelength", "preset", "seed", "wavelength_rtol", "max_period_bays", "realisations", "resample",
})
#: Values of ``[roughness] type``.
ROUGHNESS_TYPES = ("smooth", "harmonic", "harmonics", "profile", "spectrum")
_HARMONIC_KEYS = frozenset({"amplitude", "wavelength", "frequency", "phase"})
#: Keys accepted in ``[contact_filter]``.
CONTACT_FILTER_KEYS = frozenset({
    "model", "weighting", "half_length", "half_width", "alpha",
    "rail_radius", "wheel_radius", "wheel_transverse_radius", "load", "youngs_modulus", "poisson",
})
_HERTZ_KEYS = frozenset({"rail_radius", "wheel_radius", "wheel_transverse_radius", "load", "youngs_modulus",
                         "poisson"})


def _count(spec: Mapping[str, Any], key: str, default: Any, minimum: int = 1) -> Any:
    """An integer key >= `minimum` (booleans refused), or `default` when absent."""
    value = spec.get(key, default)
    if value is default and value is None:
        return None
    if not isinstance(value, int) or isinstance(value, bool) or value < minimum:
        raise InputError(f"roughness.{key} must be an integer >= {minimum}, got {value!r}")
    return value


def _harmonic(h: Mapping[str, Any], where: str, speed: float, rtol: float, cap: int) -> Harmonic:
    if "wavelength" in h and "frequency" in h:
        raise InputError(f"{where}: give wavelength [m] or frequency [Hz], not both")
    if "frequency" in h:
        lam = speed / check_positive(f"{where}.frequency", h["frequency"], "Hz")
    elif "wavelength" in h:
        lam = h["wavelength"]
    else:
        raise InputError(f"{where} needs wavelength [m] or frequency [Hz]")
    if "amplitude" not in h:
        raise InputError(f"{where} needs amplitude [m]")
    return Harmonic(amplitude=h["amplitude"], wavelength=lam, phase=h.get("phase", 0.0), rtol=rtol, max_bays=cap)


def _harmonics(spec: Mapping[str, Any], kind: str, speed: float) -> Roughness:
    rtol = spec.get("wavelength_rtol", WAVELENGTH_RTOL)
    cap = _count(spec, "max_period_bays", MAX_PERIOD_BAYS)
    if kind == "harmonic":
        return _harmonic(spec, "roughness", speed, rtol, cap)
    comps = spec.get("components")
    if not isinstance(comps, list) or not comps:
        raise InputError("roughness.components must be a non-empty array of tables")
    hs = []
    for i, h in enumerate(comps):
        check_keys(f"roughness.components[{i}]", h, _HARMONIC_KEYS)
        hs.append(_harmonic(h, f"roughness.components[{i}]", speed, rtol, cap))
    return HarmonicSum(tuple(hs))


def _file(spec: Mapping[str, Any], folder: Path) -> Path:
    path = folder / spec["file"]
    if not path.is_file():
        raise InputError(f"roughness.file not found: {path}")
    return path


def _profile(spec: Mapping[str, Any], sleeper_spacing: float, folder: Path) -> Profile:
    from .profile_table import profile_from_table

    N = _count(spec, "period_bays", None)
    if N is None:
        raise InputError("roughness.period_bays must be an integer >= 1, got None")
    if "file" not in spec:
        raise InputError("roughness.type = 'profile' needs file (CSV with columns x_m,z_m)")
    return profile_from_table(spec, N, sleeper_spacing, _file(spec, folder))


def _spectrum(spec: Mapping[str, Any], sleeper_spacing: float, folder: Path, R: int,
              contact_filter: ContactFilter | None) -> list[Roughness]:
    from ..roughness.spectrum import RoughnessSpectrum, load_spectrum_preset
    from ..roughness.synthesis import spectrum_realisations

    N = _count(spec, "period_bays", None)
    if N is None:
        raise InputError("roughness.period_bays must be an integer >= 1, got None")
    if ("file" in spec) == ("preset" in spec):
        raise InputError("roughness.type = 'spectrum' needs exactly one of file or preset")
    unused = sorted(set(spec) & (_HARMONIC_KEYS | {"components"}))
    if unused:
        raise InputError(f"roughness.type = 'spectrum' does not take {', '.join(unused)}")
    lam_min = check_positive("roughness.shortest_wavelength", spec.get("shortest_wavelength", SHORTEST_WAVELENGTH),
                             "m")
    seed = _count(spec, "seed", None, minimum=0)
    spectrum = (load_spectrum_preset(spec["preset"]) if "preset" in spec
                else RoughnessSpectrum.from_csv(_file(spec, folder)))
    return list(spectrum_realisations(spectrum, N, sleeper_spacing, seed=seed, realisations=R,
                                      shortest_wavelength=lam_min, contact_filter=contact_filter))


def roughness_from_table(
    spec: Mapping[str, Any],
    *,
    speed: float,
    sleeper_spacing: float,
    folder: str | Path = ".",
    contact_filter: ContactFilter | None = None,
) -> list[Roughness]:
    """The roughness of a ``[roughness]`` table, one object per realisation, contact-filtered.

    Parameters
    ----------
    spec : mapping
        The ``[roughness]`` table (keys in `ROUGHNESS_KEYS`).
    speed : float
        Running speed [m/s] (for harmonics given by frequency).
    sleeper_spacing : float (sleeper spacing ``L`` [m] of the track)
    folder : str or Path
        Folder of the case file (relative ``file`` paths).
    contact_filter : ContactFilter, optional
        Applied to every roughness (None: no filter).

    Returns
    -------
    list of Roughness
        ``R`` profiles for ``type = "spectrum"`` with ``realisations = R``, otherwise one roughness.
    """
    check_keys("roughness", spec, ROUGHNESS_KEYS)
    R = _count(spec, "realisations", 1)
    kind = spec.get("type", "smooth")
    if R > 1 and kind != "spectrum":
        raise InputError(f"roughness.realisations applies to type = 'spectrum' only, got type = {kind!r}")
    if kind not in ROUGHNESS_TYPES:
        raise InputError(f"roughness.type must be one of {', '.join(ROUGHNESS_TYPES)}, got {kind!r}")
    folder = Path(folder)
    if kind == "spectrum":
        return _spectrum(spec, sleeper_spacing, folder, R, contact_filter)
    _count(spec, "max_period_bays", MAX_PERIOD_BAYS)
    if kind == "smooth":
        extra = set(spec) - {"type", "realisations"}
        if extra:
            raise InputError(f"roughness.type = 'smooth' takes no other keys, got {', '.join(sorted(extra))}")
        rough: Roughness = Smooth()
    elif kind == "profile":
        rough = _profile(spec, sleeper_spacing, folder)
    else:
        rough = _harmonics(spec, kind, speed)
    return [contact_filter.apply(rough) if contact_filter is not None else rough]


def _optional(spec: Mapping[str, Any], key: str, default: Any) -> Any:
    value = spec.get(key, default)
    return default if value is None else value


def _check_filter_model(spec: Mapping[str, Any]) -> tuple[str, str, float | None]:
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
    return model, weighting, alpha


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
        The table (keys in `CONTACT_FILTER_KEYS`).
    wheel_load, wheel_radius, rail_radius : float, optional
        Static wheel load [N], wheel rolling radius [m] and rail-head crown radius [m] of the Hertz patch,
        unless the table gives ``load``, ``wheel_radius`` or ``rail_radius``.

    Returns
    -------
    ContactFilter
    """
    check_keys("contact_filter", spec, CONTACT_FILTER_KEYS)
    model, weighting, alpha = _check_filter_model(spec)
    half_width = spec.get("half_width")
    if "half_length" in spec and _HERTZ_KEYS & set(spec):
        # a resolved case records both: the Hertz inputs and the half-length they give
        a = check_positive("contact_filter.half_length", spec["half_length"], "m")
        given = ", ".join(sorted(_HERTZ_KEYS & set(spec)))
        try:
            filt = contact_filter_from_mapping({k: v for k, v in spec.items() if k != "half_length"},
                                               wheel_load=wheel_load, wheel_radius=wheel_radius,
                                               rail_radius=rail_radius)
        except InputError:
            filt = None
        if filt is None or not math.isclose(a, filt.half_length, rel_tol=1e-9):
            hertz = "" if filt is None else f" (the Hertz half-length of these is {filt.half_length:g} m)"
            raise InputError(f"[contact_filter]: give half_length or the Hertz inputs ({given}), not both"
                             f"{hertz}; half_length = {a:g} m")
        return filt
    if "half_length" in spec:
        a = check_positive("contact_filter.half_length", spec["half_length"], "m")
        if model == "2d" and half_width is None:
            raise InputError("contact_filter.model = '2d' with half_length needs half_width [m] too")
        if half_width is not None:
            half_width = check_positive("contact_filter.half_width", half_width, "m")
        return ContactFilter(half_length=a, model=model, weighting=weighting,
                             half_width=half_width if model == "2d" else None, alpha=alpha,
                             source=f"half-length a = {a:g} m (given)")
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
    hertz = {key: check_finite(f"contact_filter.{key}", spec[key])
             for key in ("wheel_transverse_radius", "youngs_modulus", "poisson") if key in spec}
    if half_width is not None:
        half_width = check_positive("contact_filter.half_width", half_width, "m")
    return ContactFilter.from_hertz(load, rw, rr, model=model, weighting=weighting, alpha=alpha,
                                    half_width=half_width, **hertz)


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
    """The roughness of a ``[roughness]`` table with its ``[contact_filter]``, one object per realisation.

    Parameters
    ----------
    spec, speed, folder : As `roughness_from_table`.
    contact_filter : mapping or ContactFilter, optional
        The ``[contact_filter]`` table or a built filter (None: no filter).
    track : Track (gives the sleeper spacing ``L`` [m])
    wheel_load, wheel_radius, rail_radius : As `contact_filter_from_mapping`.

    Returns
    -------
    list of Roughness
    """
    if isinstance(contact_filter, ContactFilter) or contact_filter is None:
        filt = contact_filter
    else:
        filt = contact_filter_from_mapping(contact_filter, wheel_load=wheel_load, wheel_radius=wheel_radius,
                                           rail_radius=rail_radius)
    return roughness_from_table(spec, speed=speed, sleeper_spacing=track.sleeper_spacing, folder=folder,
                                contact_filter=filt)


def case_contact_filter(case_spec: Mapping[str, Any], wheels: Sequence[Any]) -> ContactFilter | None:
    """The `ContactFilter` of a whole case-file mapping, or None without ``[contact_filter]``.

    The Hertz patch takes the first wheel's static load and the radii of the first ``[[wheels]]`` table (else
    the preset wheel's ``radius``), unless ``[contact_filter]`` gives them; wheels of different static loads
    need ``half_length`` or ``load`` (one filter serves all).

    Parameters
    ----------
    case_spec : mapping
        The whole case file (its ``[contact_filter]``, ``[[wheels]]`` and ``[track] preset``).
    wheels : sequence of Wheel
        The case's wheels (their static loads [N]).

    Returns
    -------
    ContactFilter or None
    """
    filt = case_spec.get("contact_filter")
    if filt is None:
        return None
    if not isinstance(filt, Mapping):
        raise InputError(f"[contact_filter] must be a table, got {type(filt).__name__}")
    loads = [float(w.static_load) for w in wheels]
    if "half_length" not in filt and "load" not in filt and max(loads) > min(loads) * (1.0 + 1e-12):
        raise InputError(
            "[contact_filter]: the wheels carry different static loads, so their Hertz patches differ; "
            "give half_length or load (one filter for the rail roughness all wheels see)"
        )
    return contact_filter_from_mapping(filt, **contact_filter_inputs(case_spec, wheels))


def contact_filter_inputs(case_spec: Mapping[str, Any], wheels: Sequence[Any]) -> dict[str, Any]:
    """The Hertz inputs the rest of a case gives ``[contact_filter]``: the first wheel's load and radii.

    Parameters
    ----------
    case_spec : mapping (the whole case file)
    wheels : sequence of Wheel (the case's wheels)

    Returns
    -------
    dict
        ``wheel_load`` [N], ``wheel_radius`` and ``rail_radius`` [m] (None where the case has none).
    """
    from ..components.presets import load_preset

    wheels_spec = case_spec.get("wheels") or [{}]
    first = wheels_spec[0] if isinstance(wheels_spec, list) and isinstance(wheels_spec[0], Mapping) else {}
    track = case_spec.get("track")
    preset = track.get("preset", "paper") if isinstance(track, Mapping) else "paper"
    preset_wheel = load_preset(preset).get("wheel") or {}
    return {"wheel_load": float(wheels[0].static_load),
            "wheel_radius": first.get("wheel_radius", preset_wheel.get("radius")),
            "rail_radius": first.get("rail_radius")}


def case_roughness(
    case_spec: Mapping[str, Any],
    *,
    speed: float,
    track: Track,
    wheels: Sequence[Any],
    folder: str | Path = ".",
) -> list[Roughness]:
    """The contact-filtered roughness realisations of a whole case-file mapping.

    Parameters
    ----------
    case_spec : mapping
        The case file: its ``[roughness]`` (default smooth) and ``[contact_filter]`` (`case_contact_filter`).
    speed : float (running speed [m/s])
    track : Track (gives the sleeper spacing ``L`` [m])
    wheels : sequence of Wheel
        The case's wheels (their static loads set the Hertz patch).
    folder : str or Path
        Folder of the case file (relative ``file`` paths).

    Returns
    -------
    list of Roughness
    """
    spec = case_spec.get("roughness", {"type": "smooth"})
    filt = case_contact_filter(case_spec, wheels)
    return roughness_realisations(spec, filt, speed=speed, track=track, folder=folder)
