"""Case files (TOML) to a `Case`: one reader for every table, with errors that name the key.

A case file has the tables below. Every table may be omitted and takes the
default case's values (`DEFAULT_CASE`); an unknown key anywhere is an error
naming it and listing the accepted keys.

``title`` : str
    Free text, reported with the results.
``[track]``
    ``preset`` (default ``"paper"``) and overrides ``sleeper_spacing`` [m],
    ``damping`` (``"hysteretic"``, ``"viscous"``, ...),
    ``damping_reference_frequency`` [Hz], ``[track.rail]``, ``[track.pad]``,
    ``[track.sleeper]``, ``[track.ballast]`` (see
    `fourail.components.presets.track_from_mapping`).
``[[wheels]]`` (array of tables; default one wheel at ``x = 0``)
    ``position`` [m] (default 0; positions along the direction of travel),
    ``mass`` [kg], ``static_load`` [N] (both default to the preset's wheel),
    either ``contact_stiffness`` [N/m] (default: the preset's) or
    ``wheel_radius`` and ``rail_radius`` [m] (linearised Hertz stiffness at the
    static load, `fourail.components.hertz.hertz_stiffness`), and
    ``receptance_file`` (CSV ``frequency_hz,real_m_per_n,imag_m_per_n``,
    relative to the case file; default: rigid wheel mass).
``[motion]``
    ``speed`` [m/s], > 0 (default 40).
``[roughness]``, ``[contact_filter]``
    See `fourail.io.roughness_table` (default: a smooth rail, no filter).
``[solver]``
    ``harmonics`` ``K`` (integer 1..400, default 50), ``rtol`` (receptance
    quadrature tolerance, 0 < rtol < 0.01, default 1e-8), ``extra_segments``
    (integer 2..400, default: the method's own).
``[timedomain]`` (used by ``fourail simulate`` and ``fourail crosscheck``)
    ``elements_per_bay``, ``max_frequency`` [Hz], ``steps_per_period``,
    ``lead_in_time`` [s], ``fine_lead_in_time`` [s], ``lead_in_tolerance``, ``max_lead_in_time`` [s],
    ``lead_in_max_frequency`` [Hz], ``margin_bays`` (keyword arguments of
    `fourail.timedomain.TimeDomainSettings`, defaults there),
    ``absorbing_bays`` (length of the absorbing end layers [bays], default
    that of `TimeDomainSettings`), ``periods`` (steady-state periods
    simulated, integer >= 1, default: the model's), ``harmonics``
    (harmonics reported, integer >= 1, default: automatic) and ``contact``
    (contact law of ``fourail simulate``, ``"linear"`` or ``"hertz"``,
    default ``"linear"``; ``fourail crosscheck`` is linear).
``[wear]``, ``[[traffic]]`` (used by ``fourail growth``)
    See `fourail.io.growth_table`.
``[sweep]`` (used by ``fourail sweep``)
    Speeds, frequencies and amplitude of the harmonic-roughness sweep, see
    `fourail.io.sweep_table`.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Mapping

from ..components.presets import load_preset, track_from_mapping, track_from_preset, wheel_from_preset
from ..components.track import Track
from ..components.wheel import Wheel
from ..validation import InputError, check_keys, check_positive, check_wheel_spacing
from ._toml import read_toml

__all__ = [
    "Case",
    "TimeDomainOptions",
    "case_from_mapping",
    "load_case",
    "timedomain_options",
    "read_toml",
    "track_from_mapping",
    "track_from_preset",
    "wheel_from_preset",
    "DEFAULT_CASE",
    "TIMEDOMAIN_SETTINGS_KEYS",
    "TIMEDOMAIN_KEYS",
]

_TOP_KEYS = {"track", "wheels", "motion", "roughness", "solver", "title", "contact_filter", "timedomain",
             "wear", "traffic", "sweep"}
_WHEEL_KEYS = {
    "position", "mass", "static_load", "contact_stiffness", "wheel_radius", "rail_radius",
    "receptance_file",
}
_SOLVER_KEYS = {"harmonics", "rtol", "extra_segments"}
#: Keys of ``[timedomain]`` passed to `fourail.timedomain.TimeDomainSettings`.
TIMEDOMAIN_SETTINGS_KEYS = (
    "elements_per_bay", "max_frequency", "steps_per_period", "lead_in_time", "fine_lead_in_time",
    "lead_in_max_frequency", "margin_bays", "lead_in_tolerance", "max_lead_in_time",
)
#: All keys of ``[timedomain]``.
TIMEDOMAIN_KEYS = frozenset(TIMEDOMAIN_SETTINGS_KEYS) | {"absorbing_bays", "periods", "harmonics", "contact"}
#: Contact laws of ``[timedomain] contact``.
CONTACT_LAWS = ("linear", "hertz")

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
class TimeDomainOptions:
    """The ``[timedomain]`` table of a case, checked.

    Parameters
    ----------
    settings : tuple of (str, object)
        Keyword arguments of `fourail.timedomain.TimeDomainSettings` (an
        ``absorbing_bays`` key becomes ``absorbing_layer``).
    periods : int or None
        Steady-state periods to simulate (None: the model's default).
    harmonics : int or None
        Harmonics of the fundamental to report (None: automatic).
    contact : {"linear", "hertz"}
        Contact law of ``fourail simulate``.
    """

    settings: tuple = ()
    periods: int | None = None
    harmonics: int | None = None
    contact: str = "linear"

    def settings_kwargs(self) -> dict[str, Any]:
        """Keyword arguments of `fourail.timedomain.TimeDomainSettings`.

        Returns
        -------
        dict
        """
        return dict(self.settings)


def timedomain_options(td: Mapping[str, Any]) -> tuple[dict[str, Any], int | None, int | None]:
    """Check a ``[timedomain]`` table (keys in `TIMEDOMAIN_KEYS`, see the module notes).

    Parameters
    ----------
    td : mapping
        The table.

    Returns
    -------
    settings : dict
        Keyword arguments of `fourail.timedomain.TimeDomainSettings`.
    periods : int or None
        Steady-state periods to simulate.
    harmonics : int or None
        Harmonics to report.

    Raises
    ------
    InputError
        Naming an unknown key, or a bad ``absorbing_bays``.
    """
    check_keys("timedomain", td, TIMEDOMAIN_KEYS)
    settings = {k: td[k] for k in TIMEDOMAIN_SETTINGS_KEYS if k in td}
    if "absorbing_bays" in td:
        from ..timedomain.model import AbsorbingLayer
        from ..timedomain.settings import TimeDomainSettings

        layer = TimeDomainSettings().absorbing_layer
        settings["absorbing_layer"] = AbsorbingLayer(
            bays=td["absorbing_bays"], mass_damping=layer.mass_damping, stiffness_damping=layer.stiffness_damping
        )
    return settings, td.get("periods"), td.get("harmonics")


@dataclass(frozen=True)
class Case:
    """A complete interaction case (see the module notes for the case file).

    Parameters
    ----------
    track : Track
        The track.
    wheels : tuple of Wheel
        The wheels (positions along the direction of travel).
    speed : float
        Running speed [m/s].
    roughness : Roughness
        The (first) roughness, contact-filtered.
    harmonics : int
        Truncation ``K``.
    rtol : float
        Receptance quadrature tolerance.
    extra_segments : int or None
        Extra Brillouin-zone segments in the receptance integrals (None: the method's default).
    title : str
        The case's title.
    roughness_realisations : tuple of Roughness
        Every realisation of a spectrum roughness (the first is ``roughness``).
    timedomain : tuple of (str, object)
        The raw ``[timedomain]`` table (key, value pairs).
    timedomain_options : TimeDomainOptions
        The checked ``[timedomain]`` table.
    spec : dict
        The resolved case-file tables (every default filled in, file names
        absolute; `fourail.io.resolved.resolved_case`): what the outputs
        carry, and `case_from_mapping` of it gives this case again.
    notes : tuple of WarningMessage
        Warnings issued while reading (e.g. a resampled profile), listed in
        the results of the commands.
    growth : GrowthSetup
        ``[wear]`` and ``[[traffic]]`` (`fourail.io.growth_table`).
    sweep : SweepSetup or None
        ``[sweep]`` (`fourail.io.sweep_table`), None when the case has none.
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
    timedomain: tuple = ()
    timedomain_options: TimeDomainOptions = field(default_factory=TimeDomainOptions)
    spec: dict = field(default_factory=dict, repr=False, compare=False)
    notes: tuple = ()
    growth: Any = None
    sweep: Any = None

    def __repr__(self) -> str:
        return (f"Case({self.title or 'untitled'!r}: {len(self.wheels)} wheel(s) at {self.speed:g} m/s, "
                f"{type(self.roughness).__name__} roughness, K = {self.harmonics})")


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
        from .csv import read_receptance_table

        receptance = read_receptance_table(folder / spec["receptance_file"], f"{name}.receptance_file")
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


def _solver(spec: Mapping[str, Any]) -> tuple[int, float, int | None]:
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
    return K, rtol, extra


def case_from_mapping(spec: Mapping[str, Any], folder: str | Path = ".") -> Case:
    """Build a `Case` from a case-file mapping; omitted tables take the default case's values.

    Parameters
    ----------
    spec : mapping
        The case file's tables (see the module notes).
    folder : str or Path
        Folder that relative file names (``receptance_file``, ``[roughness]
        file``) refer to: the case file's folder.

    Returns
    -------
    Case

    Raises
    ------
    InputError
        Naming the offending table and key.
    """
    from .roughness_table import case_roughness

    check_keys("case", spec, _TOP_KEYS)
    folder = Path(folder)
    track = track_from_mapping(spec.get("track", DEFAULT_CASE["track"]))
    wheel_base = load_preset(spec.get("track", {}).get("preset", "paper")).get("wheel") or load_preset("paper")["wheel"]
    wheels_spec = spec.get("wheels", DEFAULT_CASE["wheels"])
    if not isinstance(wheels_spec, list) or not wheels_spec:
        raise InputError("[[wheels]] must be a non-empty array of tables")
    wheels = tuple(_wheel_from_mapping(i, w, wheel_base, folder) for i, w in enumerate(wheels_spec))
    check_wheel_spacing("[[wheels]] position", [w.position for w in wheels])
    motion = spec.get("motion", DEFAULT_CASE["motion"])
    check_keys("motion", motion, {"speed"})
    speed = check_positive("motion.speed", motion.get("speed", DEFAULT_CASE["motion"]["speed"]), "m/s")
    K, rtol, extra = _solver(spec)
    from ..errors import noted_warnings
    from .resolved import resolved_case

    with noted_warnings() as notes:
        realised = case_roughness({**spec, "roughness": spec.get("roughness", DEFAULT_CASE["roughness"])},
                                  speed=speed, track=track, wheels=wheels, folder=folder)
    td = spec.get("timedomain", {})
    if not isinstance(td, Mapping):
        raise InputError("[timedomain] must be a table")
    settings, periods, n_harm = timedomain_options(td)
    contact = td.get("contact", "linear")
    if contact not in CONTACT_LAWS:
        raise InputError(f"timedomain.contact must be one of {', '.join(map(repr, CONTACT_LAWS))}, got {contact!r}")
    from dataclasses import replace

    from .growth_table import growth_setup

    growth = growth_setup(spec, wheels, speed)
    from .sweep_table import sweep_setup

    sweep = sweep_setup(_table(spec, "sweep"), speed) if "sweep" in spec else None
    case = Case(track=track, wheels=wheels, speed=speed, roughness=realised[0], harmonics=K,
                rtol=rtol, extra_segments=extra, title=str(spec.get("title", "")),
                roughness_realisations=tuple(realised), timedomain=tuple(sorted(td.items())),
                timedomain_options=TimeDomainOptions(tuple(sorted(settings.items())), periods, n_harm, contact),
                notes=tuple(notes), growth=growth, sweep=sweep)
    return replace(case, spec=resolved_case(spec, case, folder))


def _table(spec: Mapping[str, Any], name: str) -> Mapping[str, Any]:
    """The table ``[name]`` of a case (empty when absent); `InputError` when it is not a table."""
    value = spec.get(name, {})
    if not isinstance(value, Mapping):
        raise InputError(f"[{name}] must be a table, got {type(value).__name__} {value!r}")
    return value


def load_case(path: str | Path | None = None, *, speed: float | None = None, harmonics: int | None = None,
              overrides: Mapping[str, Mapping[str, Any]] | None = None) -> Case:
    """Read a TOML case file (see the module notes for its tables and keys).

    Parameters
    ----------
    path : str or Path, optional
        The case file; ``None``: the embedded default case (`DEFAULT_CASE`).
        A ``.json`` or ``.csv`` output file of fourail is read for the
        resolved case it carries (`fourail.io.resolved.case_from_output`), so
        ``fourail run out/result.json`` repeats a computation.
    speed : float, optional
        Replaces ``[motion] speed`` [m/s] before the roughness is built, so a
        harmonic given by ``frequency`` keeps that frequency.
    harmonics : int, optional
        Replaces ``[solver] harmonics`` (integer 1..400).
    overrides : mapping, optional
        Table name -> keys replacing those of the table (a None value
        removes the key; a table not in the case is added), e.g.
        ``{"track": {"damping": "viscous"}}``: the command-line options that
        replace case values, so that the resolved case (`Case.spec`) is the
        case solved and an output read back repeats the computation.

    Returns
    -------
    Case

    Raises
    ------
    InputError
        With a one-line message naming the file, table and key.
    """
    if path is None:
        spec: dict[str, Any] = dict(DEFAULT_CASE)
        folder = Path(".")
    elif Path(path).suffix.lower() in (".json", ".csv"):
        from .resolved import case_from_output

        spec, folder = case_from_output(path), Path(path).parent
    else:
        spec = read_toml(path)
        folder = Path(path).parent
        if not spec:
            raise InputError(f"case file {path} is empty (no table or key); give at least one table, "
                             "e.g. [motion] speed = 40.0, or run without a case file for the default case")
    if speed is not None:
        spec = dict(spec)
        spec["motion"] = dict(_table(spec, "motion"), speed=speed)
    if harmonics is not None:
        if not isinstance(harmonics, int) or not (1 <= harmonics <= 400):
            raise InputError(f"--harmonics must be an integer in 1..400, got {harmonics!r}")
        spec = dict(spec)
        spec["solver"] = dict(_table(spec, "solver"), harmonics=harmonics)
    for name, keys in (overrides or {}).items():
        table = dict(_table(spec, name))
        for key, value in keys.items():
            if value is None:
                table.pop(key, None)
            else:
                table[key] = value
        spec = {**spec, name: table}
    return case_from_mapping(spec, folder)
