"""Case files (TOML) to a `Case`: one reader for every table, with errors that name the key.

An omitted table takes the values of `DEFAULT_CASE`; an unknown key is an error listing the accepted ones.
Every table and key, with units and defaults: ``docs/cases.md``.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Mapping

from ..components.presets import (load_preset, supercell_from_mapping, track_from_mapping, track_from_preset,
                                  wheel_from_preset)
from ..components.track import Track
from ..components.wheel import Wheel
from ..settings import SolverSettings
from ..errors import InputError
from ..validation import check_integer, check_keys, check_positive, check_wheel_spacing
from ._toml import read_toml

__all__ = [
    "Case",
    "TimeDomainOptions",
    "case_from_mapping",
    "load_case",
    "timedomain_options",
    "timedomain_table",
    "read_toml",
    "track_from_mapping",
    "track_from_preset",
    "wheel_from_preset",
    "DEFAULT_CASE",
    "TIMEDOMAIN_SETTINGS_KEYS",
    "TIMEDOMAIN_KEYS",
]

_TOP_KEYS = {"track", "wheels", "motion", "roughness", "solver", "title", "contact_filter", "timedomain",
             "wear", "traffic", "sweep", "noise"}
_WHEEL_KEYS = {
    "position", "mass", "static_load", "contact_stiffness", "wheel_radius", "rail_radius",
    "receptance_file", "modes",
}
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
        Keyword arguments of `fourail.timedomain.TimeDomainSettings` (``absorbing_bays`` as ``absorbing_layer``).
    periods : int or None
        Steady-state periods to simulate (None: the model's default).
    harmonics : int or None
        Harmonics of the fundamental to report (None: automatic).
    contact : {"linear", "hertz"} (contact law of ``fourail simulate``)
    table : tuple of (str, object)
        The ``[timedomain]`` table as given.
    """

    settings: tuple = ()
    periods: int | None = None
    harmonics: int | None = None
    contact: str = "linear"
    table: tuple = ()

    @classmethod
    def of(cls, settings: Any = None, *, periods: int | None = None, harmonics: int | None = None,
           contact: str = "linear") -> TimeDomainOptions:
        """The options of a `fourail.timedomain.TimeDomainSettings` (for a case built from components).

        Parameters
        ----------
        settings : TimeDomainSettings, optional
            Mesh, time step, lead-in (default: the model's).
        periods, harmonics, contact
            As the attributes.

        Returns
        -------
        TimeDomainOptions
        """
        from dataclasses import fields

        kwargs = {} if settings is None else {f.name: getattr(settings, f.name) for f in fields(settings)}
        if contact not in CONTACT_LAWS:
            raise InputError(f"timedomain.contact must be one of {', '.join(map(repr, CONTACT_LAWS))}, "
                             f"got {contact!r}")
        return cls(tuple(sorted(kwargs.items())), periods, harmonics, contact)

    def settings_kwargs(self) -> dict[str, Any]:
        """Keyword arguments of `fourail.timedomain.TimeDomainSettings` (a dict)."""
        return dict(self.settings)


def timedomain_options(td: Mapping[str, Any]) -> tuple[dict[str, Any], int | None, int | None]:
    """Check a ``[timedomain]`` table (keys in `TIMEDOMAIN_KEYS`).

    Parameters
    ----------
    td : mapping

    Returns
    -------
    settings : dict
        Keyword arguments of `fourail.timedomain.TimeDomainSettings`.
    periods, harmonics : int or None
        Steady-state periods to simulate, harmonics to report.
    """
    check_keys("timedomain", td, TIMEDOMAIN_KEYS)
    settings = {k: td[k] for k in TIMEDOMAIN_SETTINGS_KEYS if k in td}
    if settings or "absorbing_bays" in td:  # the time-domain package (it imports scipy) only when they are set
        from ..timedomain.settings import TimeDomainSettings

        if "absorbing_bays" in td:
            from ..timedomain.model import AbsorbingLayer

            layer = TimeDomainSettings().absorbing_layer
            settings["absorbing_layer"] = AbsorbingLayer(
                bays=td["absorbing_bays"], mass_damping=layer.mass_damping, stiffness_damping=layer.stiffness_damping
            )
        try:  # checked here, where the case is read, though only fourail simulate and crosscheck use them
            TimeDomainSettings(**settings)
        except InputError as err:
            raise InputError(str(err).replace("settings.", "timedomain.", 1)) from None
    for key in ("periods", "harmonics"):  # as `fourail simulate` takes them: at least one of each
        if td.get(key) is not None:
            check_integer(f"timedomain.{key}", td[key])
    return settings, td.get("periods"), td.get("harmonics")


def timedomain_table(given: Mapping[str, Any], settings: Any, **used: Any) -> dict[str, Any]:
    """The ``[timedomain]`` table of a time-domain run: `given` with the settings used filled in.

    Parameters
    ----------
    given : mapping (the case's ``[timedomain]`` table)
    settings : fourail.timedomain.TimeDomainSettings (the settings of the run)
    **used
        Further keys as used (``contact``, ``harmonics``; None values left out).

    Returns
    -------
    dict
    """
    out = dict(given)
    for key in TIMEDOMAIN_SETTINGS_KEYS:
        value = getattr(settings, key)
        if value is not None:
            out[key] = value
    out["absorbing_bays"] = int(settings.absorbing_layer.bays)
    out.update({k: v for k, v in used.items() if v is not None})
    return out


@dataclass(frozen=True)
class Case:
    """A complete interaction case: what every workflow of `fourail` takes.

    Read by `load_case`, or built from components: ``Case(paper_track(), paper_wheel(), 40.0, Harmonic(...))``.

    Parameters
    ----------
    track : Track
    wheels : Wheel or tuple of Wheel
        The wheels (positions along the direction of travel).
    speed : float (running speed [m/s])
    roughness : Roughness, optional
        The (first) roughness, contact-filtered (default: a smooth rail).
    solver : SolverSettings (truncation ``K``, receptance method and tolerances)
    title : str
    roughness_realisations : tuple of Roughness
        Every realisation of a spectrum roughness, the first being ``roughness`` (empty: the one roughness;
        `realisations` gives them).
    timedomain_options : TimeDomainOptions (the checked ``[timedomain]`` table)
    spec : dict, optional
        The resolved case-file tables carried by the outputs (default: those of the components).
    notes : tuple of WarningMessage
        Warnings issued while reading (e.g. a resampled profile), listed with the results.
    growth : GrowthSetup or None (``[wear]`` and ``[[traffic]]``)
    sweep : SweepSetup or None (``[sweep]``)
    noise : NoiseSetup or None (``[noise]``: radiation, receiver and train of ``fourail noise``)
    contact_filter : ContactFilter or None
        ``[contact_filter]`` (already applied to the roughness).
    tables : dict, optional
        The case-file tables as read (overrides applied, a drawn seed set, file names absolute): what
        `with_tables` changes, so that the values `spec` computes from them follow (default: `spec`).
    layout : Supercell or None
        ``[track.supercell]`` and ``[[track.dampers]]``: the supports and rail dampers repeating every ``S`` bays
        (`fourail.components.SupercellTrack`); None: every bay the same.
    """

    track: Track
    wheels: tuple
    speed: float
    roughness: Any = None
    solver: SolverSettings = field(default_factory=SolverSettings)
    title: str = ""
    roughness_realisations: tuple = ()
    timedomain_options: TimeDomainOptions = field(default_factory=TimeDomainOptions)
    spec: dict | None = field(default=None, repr=False, compare=False)
    notes: tuple = ()
    growth: Any = None
    sweep: Any = None
    noise: Any = None
    contact_filter: Any = None
    tables: dict | None = field(default=None, repr=False, compare=False)
    layout: Any = None

    def __post_init__(self) -> None:
        from ..roughness.periodic import Smooth

        if not isinstance(self.title, str):
            raise InputError(f"title must be a string (free text), got {self.title!r}")
        wheels = (self.wheels,) if isinstance(self.wheels, Wheel) else tuple(self.wheels)
        if not wheels or not all(isinstance(w, Wheel) for w in wheels):
            raise InputError("case wheels must be a Wheel or a non-empty sequence of Wheel")
        object.__setattr__(self, "wheels", wheels)
        if not isinstance(self.solver, SolverSettings):
            raise InputError(f"case solver must be a SolverSettings, got {type(self.solver).__name__}")
        if self.layout is not None:
            from ..components.supercell import Supercell, SupercellTrack

            if not isinstance(self.layout, Supercell):
                raise InputError(f"case layout must be a Supercell, got {type(self.layout).__name__}")
            SupercellTrack(track=self.track, cell=self.layout)  # positions inside the super-cell, discrete support
        given = tuple(self.roughness_realisations)
        if self.roughness is None:
            object.__setattr__(self, "roughness", given[0] if given else Smooth())
        if given and given[0] is not self.roughness:
            raise InputError("case roughness_realisations must start with the case's roughness (give both, or "
                             "roughness_realisations alone)")
        object.__setattr__(self, "roughness_realisations", given if len(given) > 1 else ())
        if self.spec is None:
            from .resolved import tables_of_components

            tables, missing = tables_of_components(self)
            object.__setattr__(self, "spec", tables)
            object.__setattr__(self, "_built", True)
            if missing:
                from ..errors import InputDroppedWarning, issue

                why = "; ".join(missing)
                object.__setattr__(self, "notes", tuple(self.notes) + (issue(
                    f"the case's outputs cannot carry all of it ({why}): they do not repeat the computation",
                    InputDroppedWarning, stacklevel=4),))

    @property
    def layout_track(self) -> Any:
        """The track with its layout: a `fourail.components.SupercellTrack` if the case has ``[track.supercell]``
        or ``[[track.dampers]]``, else `track`."""
        if self.layout is None:
            return self.track
        from ..components.supercell import SupercellTrack

        return SupercellTrack(track=self.track, cell=self.layout)

    @property
    def realisations(self) -> tuple:
        """Every roughness realisation (``roughness`` alone unless the case asks for several)."""
        return self.roughness_realisations or (self.roughness,)

    @property
    def harmonics(self) -> int:
        """The truncation ``K`` (``solver.harmonics``)."""
        return self.solver.harmonics

    def with_tables(self, **tables: Mapping[str, Any] | Any) -> Case:
        """This case with case-file tables replaced, read again (as `load_case` ``overrides``).

        An `InputError` for a case built from components: change its fields with `dataclasses.replace`.

        Parameters
        ----------
        **tables
            Table name -> keys replacing those of the table (None removes a key), e.g.
            ``with_tables(motion={"speed": 60.0})``; a value that is not a table (``title``) replaces the entry.

        Returns
        -------
        Case
        """
        if getattr(self, "_built", False):
            raise InputError("this case was built from components, not read from a case file: change its fields "
                             "with dataclasses.replace")
        return case_from_mapping(_overridden(self.spec if self.tables is None else self.tables, tables))

    def __repr__(self) -> str:
        return (f"Case({self.title or 'untitled'!r}: {len(self.wheels)} wheel(s) at {self.speed:g} m/s, "
                f"{type(self.roughness).__name__} roughness, K = {self.harmonics})")


def _wheel_from_mapping(i: int, spec: Mapping[str, Any], base: Mapping[str, Any], folder: Path) -> Wheel:
    name = f"wheels[{i}]"
    check_keys(name, spec, _WHEEL_KEYS)
    load = spec.get("static_load", base["static_load"])
    if "wheel_radius" in spec or "rail_radius" in spec:
        if not ("wheel_radius" in spec and "rail_radius" in spec):
            raise InputError(f"[{name}]: Hertz contact needs both wheel_radius and rail_radius [m]")
        from ..components.hertz import hertz_stiffness

        check_positive(f"{name}.static_load", load, "N")
        kh = float(hertz_stiffness(load, spec["wheel_radius"], spec["rail_radius"]))
        if "contact_stiffness" in spec:  # a resolved case records the stiffness the radii give
            given = check_positive(f"{name}.contact_stiffness", spec["contact_stiffness"], "N/m")
            if not math.isclose(given, kh, rel_tol=1e-9):
                raise InputError(f"[{name}]: give either contact_stiffness or wheel_radius and rail_radius, not both "
                                 f"(contact_stiffness = {given:g} N/m; the radii give {kh:g} N/m at static_load "
                                 f"{load:g} N)")
    else:
        kh = spec.get("contact_stiffness", base["contact_stiffness"])
    receptance = None
    if "receptance_file" in spec:
        from .csv import read_receptance_table

        receptance = read_receptance_table(folder / spec["receptance_file"], f"{name}.receptance_file")
    modes = spec.get("modes", [])
    if not isinstance(modes, list) or not all(isinstance(m, Mapping) for m in modes):
        raise InputError(f"[[{name}.modes]] must be an array of tables (frequency, modal_mass, loss_factor)")
    from ..components.wheel import WheelMode

    parsed = []
    for m in modes:
        check_keys(f"{name}.modes", m, {"frequency", "modal_mass", "loss_factor"})
        for key in ("frequency", "modal_mass"):
            if key not in m:
                raise InputError(f"[[{name}.modes]] needs key {key!r}")
        try:
            parsed.append(WheelMode(**m))
        except InputError as exc:
            raise InputError(str(exc).replace("wheels.modes.", f"{name}.modes.")) from None
        except TypeError as exc:
            raise InputError(f"[[{name}.modes]]: {exc}") from None
    try:
        return Wheel(
            position=spec.get("position", 0.0),
            mass=spec.get("mass", base["mass"]),
            static_load=load,
            contact_stiffness=kh,
            receptance=receptance,
            modes=tuple(parsed),
        )
    except InputError as exc:
        raise InputError(str(exc).replace("wheel.", f"{name}.")) from None


def _solver(spec: Mapping[str, Any]) -> SolverSettings:
    return SolverSettings.from_table(_table(spec, "solver") if "solver" in spec else DEFAULT_CASE["solver"])


def case_from_mapping(spec: Mapping[str, Any], folder: str | Path = ".") -> Case:
    """Build a `Case` from a case-file mapping; omitted tables take the default case's values.

    Parameters
    ----------
    spec : mapping (the case file's tables)
    folder : str or Path
        The folder relative file names refer to (the case file's).

    Returns
    -------
    Case
    """
    from .roughness_table import case_roughness

    check_keys("case", spec, _TOP_KEYS)
    folder = Path(folder)
    track = track_from_mapping(spec.get("track", DEFAULT_CASE["track"]))
    layout = supercell_from_mapping(spec.get("track", {}), track)
    wheel_base = load_preset(spec.get("track", {}).get("preset", "paper")).get("wheel") or load_preset("paper")["wheel"]
    wheels_spec = spec.get("wheels", DEFAULT_CASE["wheels"])
    if not isinstance(wheels_spec, list) or not wheels_spec:
        raise InputError("[[wheels]] must be a non-empty array of tables")
    wheels = tuple(_wheel_from_mapping(i, w, wheel_base, folder) for i, w in enumerate(wheels_spec))
    check_wheel_spacing("[[wheels]] position", [w.position for w in wheels])
    motion = spec.get("motion", DEFAULT_CASE["motion"])
    check_keys("motion", motion, {"speed"})
    speed = check_positive("motion.speed", motion.get("speed", DEFAULT_CASE["motion"]["speed"]), "m/s")
    settings = _solver(spec)
    spec = _seeded(spec)
    from ..errors import noted_warnings
    from .resolved import resolved_case

    with noted_warnings() as notes:
        realised = case_roughness({**spec, "roughness": spec.get("roughness", DEFAULT_CASE["roughness"])},
                                  speed=speed, track=track, wheels=wheels, folder=folder)
    td = spec.get("timedomain", {})
    if not isinstance(td, Mapping):
        raise InputError("[timedomain] must be a table")
    td_settings, periods, n_harm = timedomain_options(td)
    contact = td.get("contact", "linear")
    if contact not in CONTACT_LAWS:
        raise InputError(f"timedomain.contact must be one of {', '.join(map(repr, CONTACT_LAWS))}, got {contact!r}")
    from dataclasses import replace

    from .growth_table import growth_setup

    growth = growth_setup(spec, wheels, speed)
    from .sweep_table import sweep_setup

    sweep = sweep_setup(_table(spec, "sweep"), speed) if "sweep" in spec else None
    from .noise_table import noise_setup

    noise = noise_setup(_table(spec, "noise")) if "noise" in spec else None
    from .roughness_table import case_contact_filter

    case = Case(track=track, wheels=wheels, speed=speed, roughness=realised[0], solver=settings, spec={},
                title=spec.get("title", ""), roughness_realisations=tuple(realised),
                timedomain_options=TimeDomainOptions(tuple(sorted(td_settings.items())), periods, n_harm, contact,
                                                     tuple(sorted(td.items()))),
                notes=tuple(notes), growth=growth, sweep=sweep, noise=noise, contact_filter=case_contact_filter(spec, wheels),
                layout=layout)
    from .resolved import given_tables

    return replace(case, spec=resolved_case(spec, case, folder), tables=given_tables(spec, folder))


def _seeded(spec: Mapping[str, Any]) -> Mapping[str, Any]:
    """`spec` with a random ``[roughness] seed`` drawn for a spectrum that has none (the outputs record it)."""
    rough = spec.get("roughness")
    if not (isinstance(rough, Mapping) and rough.get("type") == "spectrum" and "seed" not in rough):
        return spec
    import secrets

    return {**spec, "roughness": {**rough, "seed": secrets.randbits(32)}}


def _table(spec: Mapping[str, Any], name: str) -> Mapping[str, Any]:
    """The table ``[name]`` of a case (empty when absent)."""
    value = spec.get(name, {})
    if not isinstance(value, Mapping):
        raise InputError(f"[{name}] must be a table, got {type(value).__name__} {value!r}")
    return value


def load_case(path: str | Path | None = None, *, speed: float | None = None, harmonics: int | None = None,
              overrides: Mapping[str, Mapping[str, Any]] | None = None) -> Case:
    """Read a TOML case file; every error is one line naming the file, table and key.

    Parameters
    ----------
    path : str or Path, optional
        The case file; None: `DEFAULT_CASE`. A ``.json`` or ``.csv`` output of fourail is read for the case it
        carries, so ``fourail run out/result.json`` repeats a computation.
    speed : float, optional
        Replaces ``[motion] speed`` [m/s] before the roughness is built (a ``frequency`` harmonic keeps it).
    harmonics : int, optional
        Replaces ``[solver] harmonics`` (1..400).
    overrides : mapping, optional
        Table name -> keys replacing those of the table (None removes a key), e.g.
        ``{"track": {"damping": "viscous"}}``; `Case.spec` is then the case solved.

    Returns
    -------
    Case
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
    return case_from_mapping(_overridden(spec, overrides or {}), folder)


def _overridden(spec: Mapping[str, Any], overrides: Mapping[str, Any]) -> dict[str, Any]:
    spec = dict(spec)
    for name, keys in overrides.items():
        if not isinstance(keys, Mapping):
            spec[name] = keys
            continue
        table = dict(_table(spec, name))
        for key, value in keys.items():
            if value is None:
                table.pop(key, None)
            else:
                table[key] = value
        spec[name] = table
    return spec
