"""Case files (TOML) and presets to objects, with validation that names the key.

A case file has the sections ``[track]`` (optional ``preset``, overrides
``sleeper_spacing``, ``damping``, ``damping_reference_frequency``,
``[track.rail]``, ``[track.pad]``, ``[track.sleeper]``, ``[track.ballast]``),
``[[wheels]]``, ``[motion]``, ``[roughness]`` and ``[solver]``. Every section
may be omitted and takes the default case's values. Unknown keys are errors.
"""

from __future__ import annotations

import tomllib
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Mapping

from ..components.presets import load_preset, track_from_mapping, track_from_preset, wheel_from_preset
from ..components.track import Track
from ..validation import InputError, check_keys, check_positive
from ..components.wheel import Wheel

__all__ = [
    "track_from_mapping",
    "track_from_preset",
    "wheel_from_preset",
    "read_toml",
    "check_keys",
    "Case",
    "case_from_mapping",
    "load_case",
    "DEFAULT_CASE",
]


def read_toml(path: str | Path) -> dict[str, Any]:
    """Read a TOML file, turning syntax errors into `InputError`."""
    path = Path(path)
    try:
        with path.open("rb") as fh:
            return tomllib.load(fh)
    except FileNotFoundError:
        raise InputError(f"case file not found: {path}") from None
    except tomllib.TOMLDecodeError as exc:
        raise InputError(f"{path}: invalid TOML: {exc}") from None



# ---------------------------------------------------------------------------
# whole case files
# ---------------------------------------------------------------------------
_TOP_KEYS = {"track", "wheels", "motion", "roughness", "solver", "title", "contact_filter", "timedomain"}
_WHEEL_KEYS = {
    "position", "mass", "static_load", "contact_stiffness", "wheel_radius", "rail_radius",
    "receptance_file",
}
_ROUGHNESS_KEYS = {
    "type", "amplitude", "wavelength", "frequency", "phase", "components", "file", "period_bays",
    "shortest_wavelength", "preset", "seed", "wavelength_rtol", "max_period_bays", "realisations",
}
_ROUGHNESS_TYPES = ("smooth", "harmonic", "harmonics", "profile", "spectrum")
_SOLVER_KEYS = {"harmonics", "rtol", "extra_segments"}

#: The embedded default case of ``fourail run``: one paper wheel at 40 m/s on a smooth rail.
DEFAULT_CASE: dict[str, Any] = {
    "title": "Default case: one paper wheel (1350 kg, 100 kN, 1.4e9 N/m) at 40 m/s on a smooth rail",
    "track": {"preset": "paper"},
    "wheels": [{"position": 0.0}],
    "motion": {"speed": 40.0},
    "roughness": {"type": "smooth"},
    "solver": {"harmonics": 50},
}


@dataclass(frozen=True)
class Case:
    """A complete interaction case.

    Attributes
    ----------
    track : Track
    wheels : tuple of Wheel
    speed : float
        Running speed [m/s].
    roughness : Roughness
    harmonics : int
        Truncation ``K``.
    rtol : float
        Receptance quadrature tolerance.
    extra_segments : int or None
        Extra Brillouin-zone segments in the receptance integrals (None: the method's default).
    title : str
    """

    track: Track
    wheels: tuple
    speed: float
    roughness: Any
    harmonics: int = 50
    rtol: float = 1e-8
    extra_segments: int | None = None
    title: str = ""
    roughness_realisations: tuple = ()
    timedomain: tuple = ()  # (key, value) pairs of the [timedomain] settings table


def _wheel_from_mapping(i: int, spec: Mapping[str, Any], base: Mapping[str, Any], folder: Path) -> Wheel:
    name = f"wheels[{i}]"
    check_keys(name, spec, _WHEEL_KEYS)
    load = spec.get("static_load", base["static_load"])
    if "contact_stiffness" in spec and ("wheel_radius" in spec or "rail_radius" in spec):
        raise InputError(f"[{name}]: give either contact_stiffness or wheel_radius and rail_radius, not both")
    if "wheel_radius" in spec or "rail_radius" in spec:
        if not ("wheel_radius" in spec and "rail_radius" in spec):
            raise InputError(f"[{name}]: Hertz contact needs both wheel_radius and rail_radius [m]")
        from ..components.hertz import hertz_stiffness

        check_positive(f"{name}.static_load", load, "N")
        kh = float(hertz_stiffness(load, spec["wheel_radius"], spec["rail_radius"]))
    else:
        kh = spec.get("contact_stiffness", base["contact_stiffness"])
    receptance = None
    if "receptance_file" in spec:
        receptance = _read_receptance_table(folder / spec["receptance_file"], name)
    try:
        return Wheel(
            position=spec.get("position", 0.0),
            mass=spec.get("mass", base["mass"]),
            static_load=load,
            contact_stiffness=kh,
            receptance=receptance,
        )
    except InputError as exc:
        raise InputError(str(exc).replace("wheel.", f"{name}.")) from None


def _read_receptance_table(path: Path, name: str):
    import numpy as np

    from ..components.wheel import TabulatedReceptance

    try:
        data = np.loadtxt(path, delimiter=",", skiprows=1, ndmin=2)
    except OSError:
        raise InputError(f"{name}.receptance_file not found: {path}") from None
    except ValueError as exc:
        raise InputError(f"{name}.receptance_file {path}: {exc}") from None
    if data.shape[1] != 3:
        raise InputError(f"{name}.receptance_file must have columns frequency_hz,real_m_per_n,imag_m_per_n")
    return TabulatedReceptance(frequency=tuple(data[:, 0]), receptance=tuple(data[:, 1] + 1j * data[:, 2]))


def _roughness_from_mapping(spec: Mapping[str, Any], speed: float, track: Track, folder: Path):
    from ..roughness import periodic as rg

    check_keys("roughness", spec, _ROUGHNESS_KEYS)
    kind = spec.get("type", "smooth")
    if kind not in _ROUGHNESS_TYPES:
        raise InputError(f"roughness.type must be one of {', '.join(_ROUGHNESS_TYPES)}, got {kind!r}")
    rtol = spec.get("wavelength_rtol", rg.WAVELENGTH_RTOL)
    cap = spec.get("max_period_bays", rg.MAX_PERIOD_BAYS)
    if not isinstance(cap, int) or cap < 1:
        raise InputError(f"roughness.max_period_bays must be an integer >= 1, got {cap!r}")

    def harmonic(h: Mapping[str, Any], where: str):
        if "wavelength" in h and "frequency" in h:
            raise InputError(f"{where}: give wavelength [m] or frequency [Hz], not both")
        if "frequency" in h:
            f = check_positive(f"{where}.frequency", h["frequency"], "Hz")
            lam = speed / f
        elif "wavelength" in h:
            lam = h["wavelength"]
        else:
            raise InputError(f"{where} needs wavelength [m] or frequency [Hz]")
        if "amplitude" not in h:
            raise InputError(f"{where} needs amplitude [m]")
        return rg.Harmonic(amplitude=h["amplitude"], wavelength=lam, phase=h.get("phase", 0.0),
                           rtol=rtol, max_bays=cap)

    if kind == "smooth":
        extra = set(spec) - {"type"}
        if extra:
            raise InputError(f"roughness.type = 'smooth' takes no other keys, got {', '.join(sorted(extra))}")
        return rg.Smooth()
    if kind == "harmonic":
        return harmonic(spec, "roughness")
    if kind == "harmonics":
        comps = spec.get("components")
        if not isinstance(comps, list) or not comps:
            raise InputError("roughness.components must be a non-empty array of tables")
        hs = []
        for i, h in enumerate(comps):
            check_keys(f"roughness.components[{i}]", h, {"amplitude", "wavelength", "frequency", "phase"})
            hs.append(harmonic(h, f"roughness.components[{i}]"))
        return rg.HarmonicSum(tuple(hs))
    N = spec.get("period_bays")
    if not isinstance(N, int) or N < 1:
        raise InputError(f"roughness.period_bays must be an integer >= 1, got {N!r}")
    lam_min = spec.get("shortest_wavelength", 0.02)
    L = track.sleeper_spacing
    if kind == "profile":
        if "file" not in spec:
            raise InputError("roughness.type = 'profile' needs file (CSV with columns x_m,z_m)")
        from ..roughness.spectrum import read_profile_csv

        path = folder / spec["file"]
        if not path.is_file():
            raise InputError(f"roughness.file not found: {path}")
        x, z = read_profile_csv(path)
        return rg.Profile.from_samples(x, z, N, L, lam_min)
    # spectrum: a seeded random-phase profile with the given band levels
    from ..roughness.spectrum import RoughnessSpectrum, load_spectrum_preset, realise_profile

    if ("file" in spec) == ("preset" in spec):
        raise InputError("roughness.type = 'spectrum' needs exactly one of file or preset")
    spectrum = (
        load_spectrum_preset(spec["preset"]) if "preset" in spec
        else RoughnessSpectrum.from_csv(folder / spec["file"])
    )
    x, z = realise_profile(spectrum, N * L, seed=spec.get("seed"))
    return rg.Profile.from_samples(x, z, N, L, lam_min)


def case_from_mapping(spec: Mapping[str, Any], folder: str | Path = ".") -> Case:
    """Build a `Case` from a case-file mapping; omitted sections take the default case's values."""
    check_keys("case", spec, _TOP_KEYS)
    folder = Path(folder)
    track = track_from_mapping(spec.get("track", DEFAULT_CASE["track"]))
    wheel_base = load_preset(spec.get("track", {}).get("preset", "paper")).get("wheel") or load_preset("paper")["wheel"]
    wheels_spec = spec.get("wheels", DEFAULT_CASE["wheels"])
    if not isinstance(wheels_spec, list) or not wheels_spec:
        raise InputError("[[wheels]] must be a non-empty array of tables")
    wheels = tuple(_wheel_from_mapping(i, w, wheel_base, folder) for i, w in enumerate(wheels_spec))
    motion = spec.get("motion", DEFAULT_CASE["motion"])
    check_keys("motion", motion, {"speed"})
    speed = check_positive("motion.speed", motion.get("speed", DEFAULT_CASE["motion"]["speed"]), "m/s")
    solver = spec.get("solver", DEFAULT_CASE["solver"])
    check_keys("solver", solver, _SOLVER_KEYS)
    K = solver.get("harmonics", 50)
    if not isinstance(K, int) or isinstance(K, bool) or not (1 <= K <= 400):
        raise InputError(f"solver.harmonics must be an integer in 1..400, got {K!r}")
    rtol = check_positive("solver.rtol", solver.get("rtol", 1e-8))
    if rtol >= 1e-2:
        raise InputError(f"solver.rtol must be < 0.01, got {rtol!r}")
    extra = solver.get("extra_segments")
    if extra is not None and (not isinstance(extra, int) or not (2 <= extra <= 400)):
        raise InputError(f"solver.extra_segments must be an integer in 2..400, got {extra!r}")
    from .roughness_table import case_roughness

    realised = case_roughness({**spec, "roughness": spec.get("roughness", DEFAULT_CASE["roughness"])},
                              speed=speed, track=track, wheels=wheels, folder=folder)
    title = spec.get("title", "")
    td = spec.get("timedomain", {})
    if not isinstance(td, Mapping):
        raise InputError("[timedomain] must be a table")
    return Case(track=track, wheels=wheels, speed=speed, roughness=realised[0], harmonics=K,
                rtol=rtol, extra_segments=extra, title=str(title), roughness_realisations=tuple(realised),
                timedomain=tuple(sorted(td.items())))


def load_case(path: str | Path | None = None, *, speed: float | None = None, harmonics: int | None = None) -> Case:
    """Read a TOML case file (``None``: the embedded default case).

    A ``speed`` override replaces ``[motion] speed`` before the roughness is
    built, so a harmonic given by ``frequency`` keeps that frequency; a
    ``harmonics`` override replaces ``[solver] harmonics``.
    """
    if path is None:
        spec: dict[str, Any] = dict(DEFAULT_CASE)
        folder = Path(".")
    else:
        spec = read_toml(path)
        folder = Path(path).parent
    if speed is not None:
        spec = dict(spec)
        spec["motion"] = dict(spec.get("motion", {}), speed=speed)
    if harmonics is not None:
        if not isinstance(harmonics, int) or not (1 <= harmonics <= 400):
            raise InputError(f"--harmonics must be an integer in 1..400, got {harmonics!r}")
        spec = dict(spec)
        spec["solver"] = dict(spec.get("solver", {}), harmonics=harmonics)
    return case_from_mapping(spec, folder)
