"""Sound power of rail, sleepers and wheels, the ISO 3095 pass-by level and the CNOSSOS-EU transfer functions.

All from a solved interaction.

Sound power while the wheels run at ``c`` (``docs/noise.md``), per 1/3-octave band, one rail and its wheels:

- rail: ``W_R = rho0 c0 sigma_R P c <int v_R^2 dt>_x``: the energy radiated per metre of rail over a pass, times
  the metres passed per second; ``<int v_R^2 dt>_x`` is exact from the series (`fourail.receptance.passage`);
- sleepers: ``W_S = rho0 c0 sigma_S A_S (c/L) <int v_S^2 dt>_j`` (``c/L`` sleepers passed per second);
- wheels: ``W_W = sum_l rho0 c0 sigma_W A_W <v_W,l^2>``, the wheel's vertical velocity at the contact;
- the decay-rate estimate of the rail beside the exact integral, ``W_R ~ sum_l rho0 c0 sigma_R P <v_0,l^2>
  2 (10 lg e)/Delta``: the rail's velocity under each wheel, its vibration assumed to fall at the EN 15461 decay
  rate ``Delta`` [dB/m] on both sides.

The track and the vehicle are symmetric: both rails, and both wheels of each axle, radiate alike (powers x2).
The pass-by level at the ISO 3095 position (``receiver_distance`` from the track centre, ``receiver_height``
above the rail head) takes each wheel as a moving, incoherent point source at its rail carrying ``1/M`` of each
component's power of that rail, over a reflecting ground (hemispherical spreading, ``p^2 = rho0 c0 W / (2 pi
r^2)``): a source passing at ``c`` at the closest distance ``r0`` gives the exposure ``rho0 c0 W / (2 pi c r0)
[arctan(c t / r0)]`` between the window's ends; ``L_pAeq,Tp`` over ``T_p`` from the train's front to its rear
passing the receiver. Levels: dB re 1e-12 W and re 20 uPa.
"""

from __future__ import annotations

import math
import os
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Callable

import numpy as np
from numpy.typing import ArrayLike

from ..bands import REFERENCE_ROUGHNESS, band_centre, band_edges, level_db, nominal
from ..components.track import DiscreteSupport, Track
from ..errors import FourailWarning, InputError, TruncationWarning, WarningMessage
from ..export import Column, finite_or_none, jsonable, write_csv
from ..outputs import Inputs, Outputs, write_json
from ..receptance.passage import pass_energies
from .cnossos import CNOSSOS_BANDS, REFERENCE_POWER, REFERENCE_PRESSURE, a_weighting_db
from .radiation import Radiation

__all__ = ["NoiseSetup", "RollingNoise", "rolling_noise", "LOG10_E"]

#: ``10 lg e`` = 4.343 dB per neper of energy.
LOG10_E = 10.0 / math.log(10.0)


@dataclass(frozen=True)
class NoiseSetup:
    """How the sound is computed: radiation, receiver, train and bands (the ``[noise]`` table of a case).

    Parameters
    ----------
    radiation : Radiation
    receiver_distance, receiver_height : float
        The ISO 3095 microphone: 7.5 m from the track centre, 1.2 m above the rail head [m].
    gauge : float
        Distance between the rails' centres [m] (1.5 m: standard gauge).
    vehicle_length : float or None
        Length of the vehicle the case's wheels carry [m] (None: the wheels' span plus 5 m).
    vehicles : int
        Vehicles of the train passing (each the case's wheels, their interaction through the rail neglected).
    train_length : float or None
        A measured train length [m]: the train is as many vehicles as fit (at least one) and ``T_p`` is its
        length over the speed (instead of `vehicles`).
    fmin, fmax : float
        Bands [Hz] whose centres lie in ``[fmin, fmax]`` (nominal centres accepted); default the CNOSSOS-EU
        50 Hz .. 10 kHz.
    rtol : float
        Relative tolerance of each band's vibration integral (1e-2: 0.04 dB).
    patch_half_length : float or None
        Half-length of the contact patch [m] over which each wheel's force is spread; None: the case's contact
        filter's (or point forces without one).
    """

    radiation: Radiation = field(default_factory=Radiation)
    receiver_distance: float = 7.5
    receiver_height: float = 1.2
    gauge: float = 1.5
    vehicle_length: float | None = None
    vehicles: int = 1
    train_length: float | None = None
    fmin: float = 50.0
    fmax: float = 10000.0
    rtol: float = 1e-2
    patch_half_length: float | None = None

    def __post_init__(self) -> None:
        from ..validation import check_integer, check_range

        if not isinstance(self.radiation, Radiation):
            raise InputError(f"noise radiation must be a Radiation, got {type(self.radiation).__name__}")
        check_range("noise.receiver_distance", self.receiver_distance, 1.0, 1000.0, "m")
        check_range("noise.receiver_height", self.receiver_height, -10.0, 100.0, "m")
        check_range("noise.gauge", self.gauge, 0.5, 3.0, "m")
        if self.receiver_distance <= self.gauge / 2:
            raise InputError("noise.receiver_distance must be beyond the near rail (more than gauge/2 from the "
                             "track centre)")
        if self.vehicle_length is not None:
            check_range("noise.vehicle_length", self.vehicle_length, 1.0, 1000.0, "m")
        check_integer("noise.vehicles", self.vehicles, 1, 1000)
        if self.train_length is not None:
            check_range("noise.train_length", self.train_length, 1.0, 20000.0, "m")
        check_range("noise.fmin", self.fmin, 50.0, 10000.0, "Hz (the CNOSSOS-EU bands)")
        check_range("noise.fmax", self.fmax, self.fmin, 10000.0, "Hz (the CNOSSOS-EU bands)")
        check_range("noise.rtol", self.rtol, 1e-6, 0.05)
        if self.patch_half_length is not None:
            check_range("noise.patch_half_length", self.patch_half_length, 1e-4, 0.1, "m")

    def to_table(self) -> dict[str, Any]:
        """The resolved ``[noise]`` table (every value filled in)."""
        r = self.radiation
        out: dict[str, Any] = {
            "rail_perimeter": r.rail_perimeter, "sleeper_length": r.sleeper_length, "sleeper_width": r.sleeper_width,
            "wheel_radius": r.wheel_radius, "wheel_rim_width": r.wheel_rim_width, "air_density": r.air_density,
            "sound_speed": r.sound_speed, "receiver_distance": self.receiver_distance,
            "receiver_height": self.receiver_height, "gauge": self.gauge, "vehicles": int(self.vehicles),
            "fmin": self.fmin, "fmax": self.fmax, "rtol": self.rtol}
        if self.vehicle_length is not None:
            out["vehicle_length"] = self.vehicle_length
        if self.train_length is not None:
            out["train_length"] = self.train_length
        if self.patch_half_length is not None:
            out["patch_half_length"] = self.patch_half_length
        for name in ("rail", "sleeper", "wheel"):
            t = getattr(r, name)
            if t is not None:
                out[f"{name}_radiation"] = {"frequency_hz": [float(v) for v in t.frequency_hz],
                                            "efficiency": [float(v) for v in t.efficiency]}
        return out


@dataclass(frozen=True, eq=False)
class RollingNoise(Outputs):
    """Rolling-noise sound power per band of rail, sleepers and wheels, the pass-by level and the transfer functions.

    Attributes
    ----------
    band_numbers : numpy.ndarray (1/3-octave bands computed)
    rail_w, sleeper_w, wheel_w : numpy.ndarray
        Sound power [W] of the vehicle (both rails, both wheels of each axle) per band.
    rail_decay_estimate_w : numpy.ndarray
        The decay-rate estimate of the rail's power [W] (NaN where the band has no decay rate).
    decay_rate_db_per_m : numpy.ndarray (the EN 15461 rates it used)
    efficiency : dict (``rail``, ``sleeper``, ``wheel``: the radiation efficiencies at the band centres)
    roughness_db : numpy.ndarray
        ``L_R,TOT``: the roughness solved for (contact-filtered) [dB re 1 um] at ``lambda = c/f`` (-inf: none, or
        120 dB below the roughest band).
    axles : int (``N_a``: the case's wheels on one rail)
    passby_band_db, passby_laeq_db : numpy.ndarray, float
        ``L_peq,Tp`` per band [dB re 20 uPa] and the A-weighted total ``L_pAeq,Tp``.
    passby_time_s : float (``T_p``)
    speed : float ([m/s])
    setup : NoiseSetup
    models : dict (one line per component's radiation model)
    notes, inputs : tuple of WarningMessage, Inputs or None
    cnossos_roughness_db : numpy.ndarray or None
        A combined roughness ``L_R,TOT`` given per band (`with_cnossos_roughness`), for `cnossos_power`.
    """

    FILES = {".json": "noise.json", ".csv": "noise_bands.csv", ".png": "sound_power.png"}
    COMMAND = "noise"

    band_numbers: np.ndarray
    rail_w: np.ndarray
    sleeper_w: np.ndarray
    wheel_w: np.ndarray
    rail_decay_estimate_w: np.ndarray
    decay_rate_db_per_m: np.ndarray
    efficiency: dict
    roughness_db: np.ndarray
    axles: int
    passby_band_db: np.ndarray
    passby_laeq_db: float
    passby_time_s: float
    speed: float
    setup: NoiseSetup
    models: dict
    notes: tuple = ()
    inputs: Inputs | None = field(default=None, repr=False, compare=False)
    cnossos_roughness_db: np.ndarray | None = None

    def with_cnossos_roughness(self, levels: dict) -> "RollingNoise":
        """The result with a combined effective roughness ``L_R,TOT`` of the Directive's kind, for `cnossos_power`.

        Parameters
        ----------
        levels : dict
            Band number -> ``L_R,TOT`` [dB re 1 um] (`fourail.io.read_band_levels`); the bands computed but not
            given have none.

        Returns
        -------
        RollingNoise
        """
        from dataclasses import replace

        if not isinstance(levels, dict) or not levels:
            raise InputError("the combined roughness must be a non-empty {band number: level} mapping")
        missing = [int(b) for b in self.band_numbers if int(b) not in levels]
        notes = self.notes
        if missing:
            names = ", ".join(f"{float(nominal(band_centre(b))):g}" for b in missing)
            from ..errors import issue

            notes = notes + (issue(f"noise: the combined roughness given has no level in the bands {names} Hz: no "
                                   "CNOSSOS-EU sound power there", FourailWarning, stacklevel=2),)
        lr = np.array([levels.get(int(b), np.nan) for b in self.band_numbers], dtype=float)
        return replace(self, cnossos_roughness_db=lr, notes=notes)

    def cnossos_power(self) -> dict[str, np.ndarray] | None:
        """``L_W,0,tr`` and ``L_W,0,veh`` [dB re 1e-12 W] per band from the transfer functions and the combined roughness
        given (`with_cnossos_roughness`): ``L_R,TOT + L_H + 10 lg N_a``; None without one."""
        from .cnossos import sound_power_levels

        if self.cnossos_roughness_db is None:
            return None
        tf = self.transfer_functions()
        return {"track_db": sound_power_levels(tf["track_db_per_axle"], self.cnossos_roughness_db, self.axles),
                "vehicle_db": sound_power_levels(tf["vehicle_db_per_axle"], self.cnossos_roughness_db, self.axles)}

    def __repr__(self) -> str:
        return (f"RollingNoise({self.axles} axle(s) at {self.speed:g} m/s, {self.band_numbers.size} bands: "
                f"L_WA = {self.total_dba('total'):.1f} dB, L_pAeq,Tp = {self.passby_laeq_db:.1f} dB)")

    @property
    def frequency_hz(self) -> np.ndarray:
        """Nominal band centres [Hz]."""
        return np.atleast_1d(nominal(band_centre(self.band_numbers))).astype(float)

    @property
    def total_w(self) -> np.ndarray:
        """Rail + sleepers + wheels [W] per band."""
        return self.rail_w + self.sleeper_w + self.wheel_w

    def levels_db(self, component: str) -> np.ndarray:
        """Sound power level per band [dB re 1e-12 W] (``-inf`` where there is none).

        Parameters
        ----------
        component : {"rail", "sleeper", "wheel", "total", "rail_decay_estimate"}

        Returns
        -------
        numpy.ndarray
        """
        w = self._power(component)
        return level_db(w, math.sqrt(REFERENCE_POWER))

    def _power(self, component: str) -> np.ndarray:
        names = {"rail": self.rail_w, "sleeper": self.sleeper_w, "wheel": self.wheel_w, "total": self.total_w,
                 "rail_decay_estimate": self.rail_decay_estimate_w}
        if component not in names:
            raise InputError(f"component must be one of {', '.join(names)}, got {component!r}")
        return np.asarray(names[component], dtype=float)

    def total_dba(self, component: str = "total") -> float:
        """A-weighted total sound power level of a component over the bands [dB(A) re 1e-12 W].

        Parameters
        ----------
        component : {"rail", "sleeper", "wheel", "total", "rail_decay_estimate"}

        Returns
        -------
        float
        """
        w = self._power(component)
        a = a_weighting_db(band_centre(self.band_numbers))
        ok = np.isfinite(w)
        return float(level_db(np.sum(w[ok] * 10.0 ** (a[ok] / 10.0)), math.sqrt(REFERENCE_POWER)))

    def transfer_functions(self) -> dict[str, np.ndarray]:
        """CNOSSOS-EU ``L_H,TR`` and ``L_H,VEH`` per axle [dB] per band (NaN where the roughness is none)."""
        lr = np.where(np.isfinite(self.roughness_db), self.roughness_db, np.nan)
        per_axle = 10.0 * math.log10(self.axles)
        tr = level_db(self.rail_w + self.sleeper_w, math.sqrt(REFERENCE_POWER))
        veh = level_db(self.wheel_w, math.sqrt(REFERENCE_POWER))
        return {"track_db_per_axle": tr - lr - per_axle, "vehicle_db_per_axle": veh - lr - per_axle}

    def to_dict(self) -> dict[str, Any]:
        """The JSON form of ``fourail noise --json``.

        Returns
        -------
        dict
            ``bands`` (``frequency_hz``, ``rail_db``, ``sleeper_db``, ``wheel_db``, ``total_db``,
            ``rail_decay_estimate_db``, ``decay_rate_db_per_m``, ``roughness_db``, ``passby_db``, the radiation
            efficiencies), ``total_dba`` (and per component), ``passby_laeq_db``, ``passby_time_s``,
            ``transfer_functions`` (``frequency_hz``, ``track_db_per_axle``, ``vehicle_db_per_axle``), ``axles``,
            ``speed_m_per_s``, ``models``, ``setup``; with a combined roughness given, ``cnossos_sound_power``
            (``frequency_hz``, ``roughness_db``, ``track_db``, ``vehicle_db``); levels not finite are null.
        """
        tf = self.transfer_functions()
        L = {k: self.levels_db(k) for k in ("rail", "sleeper", "wheel", "total", "rail_decay_estimate")}
        bands = [{"frequency_hz": float(f), "rail_db": L["rail"][i], "sleeper_db": L["sleeper"][i],
                  "wheel_db": L["wheel"][i], "total_db": L["total"][i],
                  "rail_decay_estimate_db": L["rail_decay_estimate"][i],
                  "decay_rate_db_per_m": self.decay_rate_db_per_m[i], "roughness_db": self.roughness_db[i],
                  "passby_db": self.passby_band_db[i],
                  "rail_efficiency": self.efficiency["rail"][i], "sleeper_efficiency": self.efficiency["sleeper"][i],
                  "wheel_efficiency": self.efficiency["wheel"][i]}
                 for i, f in enumerate(self.frequency_hz)]
        return jsonable({
            "bands": bands,
            "total_dba": self.total_dba("total"),
            "component_dba": {k: self.total_dba(k) for k in ("rail", "sleeper", "wheel")},
            "passby_laeq_db": self.passby_laeq_db, "passby_time_s": self.passby_time_s,
            "transfer_functions": {"frequency_hz": [float(f) for f in self.frequency_hz],
                                   "track_db_per_axle": list(tf["track_db_per_axle"]),
                                   "vehicle_db_per_axle": list(tf["vehicle_db_per_axle"])},
            "axles": int(self.axles), "speed_m_per_s": float(self.speed), "models": dict(self.models),
            "setup": self.setup.to_table(), **self._cnossos_dict()})

    def _cnossos_dict(self) -> dict[str, Any]:
        power = self.cnossos_power()
        if power is None:
            return {}
        return {"cnossos_sound_power": {"frequency_hz": [float(f) for f in self.frequency_hz],
                                        "roughness_db": list(self.cnossos_roughness_db),
                                        "track_db": list(power["track_db"]), "vehicle_db": list(power["vehicle_db"])}}

    def warnings(self) -> list:
        """The notes of the computation (omitted bands, truncation, radiation assumptions)."""
        return list(self.notes)

    def text(self) -> str:
        """The table ``fourail noise`` prints."""
        L = {k: self.levels_db(k) for k in ("rail", "sleeper", "wheel", "total", "rail_decay_estimate")}
        tf = self.transfer_functions()
        lines = [repr(self), "sound power of the vehicle (both rails and wheels) [dB re 1e-12 W]; "
                 "L_H per axle [dB] (CNOSSOS-EU)",
                 f"{'band [Hz]':>10} {'rail':>7} {'sleeper':>7} {'wheel':>7} {'total':>7} {'rail DR':>7} "
                 f"{'L_R,TOT':>7} {'L_H,TR':>7} {'L_H,VEH':>7}"]

        def fmt(v):
            return f"{v:7.1f}" if np.isfinite(v) else f"{'-':>7}"

        for i, f in enumerate(self.frequency_hz):
            lines.append(f"{f:10g} " + " ".join(fmt(v) for v in (
                L["rail"][i], L["sleeper"][i], L["wheel"][i], L["total"][i], L["rail_decay_estimate"][i],
                self.roughness_db[i], tf["track_db_per_axle"][i], tf["vehicle_db_per_axle"][i])))
        power = self.cnossos_power()
        if power is not None:
            a = a_weighting_db(band_centre(self.band_numbers))
            tot = [float(level_db(np.nansum(10.0 ** ((v + a) / 10.0)), 1.0)) for v in power.values()]
            lines.append(f"CNOSSOS-EU with the combined roughness given: L_WA,0 track {tot[0]:.1f}, vehicle "
                         f"{tot[1]:.1f} dB(A)")
        lines.append(f"L_WA: rail {self.total_dba('rail'):.1f}, sleepers {self.total_dba('sleeper'):.1f}, wheels "
                     f"{self.total_dba('wheel'):.1f}, total {self.total_dba('total'):.1f} dB(A)")
        s = self.setup
        lines.append(f"pass-by at {s.receiver_distance:g} m, {s.receiver_height:g} m high: L_pAeq,Tp = "
                     f"{self.passby_laeq_db:.1f} dB(A) over T_p = {self.passby_time_s:.3g} s "
                     f"({self.models['pass-by'].split(' over a reflecting ground (hemispherical), ')[-1]})")
        return "\n".join(lines)

    def table(self) -> list[Column]:
        """The per-band table as CSV columns."""
        tf = self.transfer_functions()
        L = {k: self.levels_db(k) for k in ("rail", "sleeper", "wheel", "total", "rail_decay_estimate")}
        col = finite_or_none
        return [
            Column("frequency_hz", col(self.frequency_hz), "Hz", "nominal one-third-octave centre"),
            Column("rail_db", col(L["rail"]), "dB re 1e-12 W", "rail sound power, both rails, exact spatial integral"),
            Column("sleeper_db", col(L["sleeper"]), "dB re 1e-12 W", "sleepers, both halves"),
            Column("wheel_db", col(L["wheel"]), "dB re 1e-12 W", "wheels, both of each axle"),
            Column("total_db", col(L["total"]), "dB re 1e-12 W", "rail + sleepers + wheels"),
            Column("rail_decay_estimate_db", col(L["rail_decay_estimate"]), "dB re 1e-12 W",
                   "rho0 c0 sigma P <v0^2> 2 (4.343)/DR, per wheel, summed"),
            Column("decay_rate_db_per_m", col(self.decay_rate_db_per_m), "dB/m", "EN 15461 decay rate used"),
            Column("roughness_db", col(self.roughness_db), "dB re 1 um", "L_R,TOT: the roughness solved for"),
            Column("track_transfer_db_per_axle", col(tf["track_db_per_axle"]), "dB", "CNOSSOS-EU L_H,TR"),
            Column("vehicle_transfer_db_per_axle", col(tf["vehicle_db_per_axle"]), "dB", "CNOSSOS-EU L_H,VEH"),
            Column("passby_db", col(self.passby_band_db), "dB re 20 uPa", "L_peq,Tp at the ISO 3095 position"),
        ]

    def to_csv(self, path: str | os.PathLike) -> Path:
        """Write the per-band table with the fourail CSV header.

        Parameters
        ----------
        path : path-like

        Returns
        -------
        Path
        """
        notes = [f"{k}: {v}" for k, v in self.models.items()]
        notes.append(f"L_pAeq,Tp = {self.passby_laeq_db:.2f} dB(A), total L_WA = {self.total_dba():.2f} dB(A)")
        return write_csv(path, self.table(), title=self.inputs.title if self.inputs else "",
                         source="fourail.noise.rolling_noise", notes=notes)

    def cnossos_csv(self, path: str | os.PathLike) -> Path:
        """Write the transfer functions in the Directive's layout: a row per band, ``L_H,TR`` and ``L_H,VEH`` per axle.

        Parameters
        ----------
        path : path-like

        Returns
        -------
        Path
        """
        tf = self.transfer_functions()
        f = self.frequency_hz

        def col(v):
            return [None if x is None else round(x, 1) for x in finite_or_none(v)]

        cols = [Column("frequency_hz", [float(x) for x in f], "Hz", "CNOSSOS-EU one-third-octave band"),
                Column("L_H_TR_db", col(tf["track_db_per_axle"]), "dB", "track transfer function per axle"),
                Column("L_H_VEH_db", col(tf["vehicle_db_per_axle"]), "dB", "vehicle transfer function per axle")]
        missing = [float(nominal(band_centre(b))) for b in CNOSSOS_BANDS if b not in set(self.band_numbers.tolist())]
        notes = [f"Directive (EU) 2015/996 Annex II 2.3.2: L_W,0 = L_R,TOT + L_H + 10 lg N_a; N_a = {self.axles}",
                 f"at {self.speed:g} m/s"]
        if missing:
            notes.append("bands not computed: " + ", ".join(f"{m:g}" for m in missing) + " Hz")
        return write_csv(path, cols, title=self.inputs.title if self.inputs else "",
                         source="fourail.noise.rolling_noise", notes=notes)

    def _write_files(self, folder: Path, wanted: Callable[[str], bool]) -> None:
        write_json(folder / "noise.json", self.to_dict())
        self.to_csv(folder / "noise_bands.csv")
        self.cnossos_csv(folder / "cnossos_transfer.csv")
        from .. import plotting
        from ..plotting.noise import plot_sound_power, plot_transfer_functions

        title = self.inputs.title if self.inputs and self.inputs.title else None
        if wanted("sound_power.png"):
            plotting.save(plot_sound_power(self, title=title), folder / "sound_power.png")
        if wanted("transfer_functions.png"):
            plotting.save(plot_transfer_functions(self, title=title), folder / "transfer_functions.png")

    def plot(self, ax: Any = None, **kwargs: Any) -> Any:
        """Component sound-power spectra (`fourail.plotting.noise.plot_sound_power`).

        Parameters
        ----------
        ax, **kwargs : As `fourail.plotting.noise.plot_sound_power` (``title`` defaults to the case's title).

        Returns
        -------
        matplotlib.axes.Axes
        """
        from ..plotting.noise import plot_sound_power

        if "title" not in kwargs and self.inputs is not None and self.inputs.title:
            kwargs["title"] = self.inputs.title
        return plot_sound_power(self, ax=ax, **kwargs)


def _model_bands(result, setup: NoiseSetup) -> tuple[np.ndarray, list[str]]:
    """The bands of ``[fmin, fmax]`` inside the truncation ``K c/L`` and the roughness cut-off, and notes."""
    from ..bands import band_numbers
    from ..results.band_roughness import shortest_roughness_wavelength

    asked = band_numbers(setup.fmin, setup.fmax)
    limit = result.harmonics * result.speed / result.sleeper_spacing
    why = [f"K c/L = {limit:.4g} Hz (raise solver.harmonics)"]
    from ..roughness.periodic import Harmonic, HarmonicSum, Smooth

    # a profile or spectrum goes on beyond its shortest wavelength kept; discrete harmonics are all there is
    lam = (math.nan if isinstance(result.roughness, (Smooth, Harmonic, HarmonicSum))
           else shortest_roughness_wavelength(result))
    if math.isfinite(lam) and result.speed / lam < limit:
        limit = result.speed / lam
        why = [f"the roughness cut-off c/lambda_min = {limit:.4g} Hz (lower roughness.shortest_wavelength and "
               "raise solver.harmonics)"]
    hi = np.atleast_1d(band_edges(np.atleast_1d(band_centre(asked)))[1])
    keep = asked[hi <= limit * (1 + 1e-9)]
    notes = []
    if keep.size < asked.size:
        dropped = asked[~np.isin(asked, keep)]
        first, last = (float(nominal(band_centre(b))) for b in (dropped[0], dropped[-1]))
        which = f"band {first:g} Hz" if first == last else f"bands {first:g} .. {last:g} Hz"
        notes.append(WarningMessage(f"noise: {which} omitted, "
                                    "above " + why[0], TruncationWarning))
    return keep, notes


def rolling_noise(track: Track, result, setup: NoiseSetup | None = None, *, contact_half_length: float | None = None,
                  contact_weighting: str = "uniform", progress: Callable[[float], None] | None = None,
                  jobs: int = 1) -> RollingNoise:
    """Sound power of rail, sleepers and wheels, pass-by level and CNOSSOS-EU transfer functions (see the module).

    Parameters
    ----------
    track : Track or SupercellTrack
        The track the interaction was solved on (a super-cell track: its sleepers one by one, its dampers in
        the rail's response).
    result : InteractionResult
        A solved interaction (its wheels form one vehicle on one rail).
    setup : NoiseSetup, optional
        Radiation, receiver, train and bands (default `NoiseSetup()`).
    contact_half_length : float, optional
        Contact patch half-length [m] used when ``setup.patch_half_length`` is None (the case's contact filter).
    contact_weighting : {"uniform", "pressure"}
        How the force is spread over the patch (the contact filter's weighting).
    progress : callable, optional (called with the fraction done)
    jobs : int
        Worker processes of the vibration integrals (`fourail.receptance.pass_energies`; 1: this process).

    Returns
    -------
    RollingNoise
    """
    from ..results.band_roughness import roughness_lines
    from ..track_response.decay import shear_cut_on_frequency, track_decay_rates

    setup = NoiseSetup() if setup is None else setup
    if not isinstance(setup, NoiseSetup):
        raise InputError(f"setup must be a NoiseSetup, got {type(setup).__name__}")
    from ..components.supercell import SupercellTrack

    cell = isinstance(track, SupercellTrack)
    if abs(track.period - result.sleeper_spacing) > 1e-12 * track.period:
        raise InputError(f"track period {track.period:g} m differs from the result's {result.sleeper_spacing:g} m")
    bays = track.cell.bays if cell else 1  # sleepers per period
    base = track.track if cell else track
    bands, notes = _model_bands(result, setup)
    if bands.size == 0:
        raise InputError(f"noise: no band of {setup.fmin:g} .. {setup.fmax:g} Hz lies inside the model's range: "
                         + notes[0].split("above ", 1)[1])
    rad = setup.radiation
    rho_c = rad.air_density * rad.sound_speed
    centres = np.atleast_1d(band_centre(bands))
    eff = rad.efficiencies(centres)
    c, L = result.speed, result.sleeper_spacing
    patch = setup.patch_half_length if setup.patch_half_length is not None else contact_half_length
    if patch is None:
        notes.append("noise: point contact forces (no contact filter, no noise.patch_half_length): the shear kink "
                     "under each wheel reaches every band; give the patch to spread the forces over it")
    energies = pass_energies(track, result, bands, patch_half_length=patch, rtol=setup.rtol,
                             patch_weighting=contact_weighting if setup.patch_half_length is None else "pressure",
                             progress=None if progress is None else (lambda x: progress(0.1 + 0.8 * x)),
                             jobs=jobs)
    if progress is not None:
        progress(0.9)
    if not energies.converged:
        notes.append(WarningMessage("noise: a band's vibration integral did not meet noise.rtol (the panel limit "
                                    "was reached)", TruncationWarning))
    sides = 2.0
    rail = sides * rho_c * eff["rail"] * rad.rail_perimeter * c * energies.rail
    if energies.sleeper is None:
        sleeper = np.zeros(bands.size)
        notes.append("noise: the support has no sleepers (pad, sleeper, ballast): no sleeper sound power")
    else:
        sleeper = sides * rho_c * eff["sleeper"] * rad.sleeper_area_per_rail * (bays * c / L) * energies.sleeper
    f = result.frequencies()
    om = 2 * math.pi * f
    vw = result.wheel_velocity()
    vr = 1j * om[:, None, :] * result.rail_displacement()
    M = len(result.wheels)
    wheel_ms = np.zeros(bands.size)
    rail_contact_ms = np.zeros(bands.size)
    for l in range(M):
        wheel_ms += _band_mean_squares(f, vw[:, l, :], bands)
        rail_contact_ms += _band_mean_squares(f, vr[:, l, :], bands)
    wheel = sides * rho_c * eff["wheel"] * rad.wheel_area * wheel_ms
    # the decay-rate estimate, where EN 15461 gives a rate
    decay = np.full(bands.size, np.nan)
    if cell or isinstance(track.support, DiscreteSupport):
        lo, hi = float(np.min(centres)), min(float(np.max(centres)), shear_cut_on_frequency(base))
        try:
            dr = track_decay_rates(track, fmin=lo, fmax=hi)
            idx = {int(b): i for i, b in enumerate(dr.band_numbers)}
            for i, b in enumerate(bands):
                if int(b) in idx:
                    decay[i] = dr.decay_rate_db_per_m[idx[int(b)]]
        except InputError:
            pass
    with np.errstate(divide="ignore", invalid="ignore"):
        estimate = sides * rho_c * eff["rail"] * rad.rail_perimeter * rail_contact_ms * 2.0 * LOG10_E / decay
    # roughness L_R,TOT per band at the running speed
    lam, ms = roughness_lines(result)
    rough_ms = _band_mean_squares(c / lam, np.sqrt(ms), bands) if lam.size else np.zeros(bands.size)
    # a band whose roughness is 120 dB below the roughest band's carries none (beyond the spectrum's table)
    rough_ms = np.where(rough_ms > 1e-12 * np.max(rough_ms, initial=0.0), rough_ms, 0.0)
    roughness_db = level_db(rough_ms, REFERENCE_ROUGHNESS)
    passby_db, laeq, tp = _passby(result, setup, rail + sleeper, wheel, centres)
    models = rad.models()
    models["sound power"] = ("both rails and both wheels of each axle alike; rail from the exact spatial integral of "
                             "the series, sleepers over every sleeper of the period, wheels at the contact")
    models["pass-by"] = ("incoherent moving point sources at the wheels over a reflecting ground (hemispherical), "
                         f"{_vehicles(result, setup)} vehicle(s) of {_vehicle_length(result, setup):g} m"
                         + ("" if setup.train_length is None else f" in a train of {setup.train_length:g} m"))
    messages = tuple(n if isinstance(n, WarningMessage) else WarningMessage(n, FourailWarning) for n in notes)
    return RollingNoise(bands, rail, sleeper, wheel, estimate, decay, {k: np.asarray(v) for k, v in eff.items()},
                        np.asarray(roughness_db, dtype=float), M, passby_db, laeq, tp, c, setup, models, messages)


def _vehicles(result, setup: NoiseSetup) -> int:
    """The vehicles of the train: `NoiseSetup.vehicles`, or as many as fit in its `train_length`."""
    if setup.train_length is None:
        return int(setup.vehicles)
    return max(1, int(setup.train_length // _vehicle_length(result, setup)))


def _vehicle_length(result, setup: NoiseSetup) -> float:
    a = result.positions
    return setup.vehicle_length if setup.vehicle_length is not None else float(np.ptp(a)) + 5.0


def _passby(result, setup: NoiseSetup, track_w: np.ndarray, wheel_w: np.ndarray, centres: np.ndarray):
    """``(L_peq,Tp per band, L_pAeq,Tp, T_p)`` from the powers (see the module)."""
    c = result.speed
    a = result.positions
    lv = _vehicle_length(result, setup)
    front = float(a.max()) + 0.5 * (lv - float(np.ptp(a)))
    n = _vehicles(result, setup)
    wheels = np.concatenate([a - i * lv for i in range(n)])
    rear = front - (setup.train_length if setup.train_length is not None else n * lv)
    t1, t2 = -front / c, -rear / c  # the receiver at x = 0: the front passes at t1, the rear at t2
    tp = t2 - t1
    tl = -wheels / c  # wheel l passes the receiver at tl
    rad = setup.radiation
    rho_c = rad.air_density * rad.sound_speed
    M = a.size
    exposure = np.zeros(centres.size)  # Pa^2 s per band
    for y in (setup.receiver_distance - setup.gauge / 2, setup.receiver_distance + setup.gauge / 2):
        r0 = math.hypot(y, setup.receiver_height)
        share = np.sum(np.arctan(c * (t2 - tl) / r0) - np.arctan(c * (t1 - tl) / r0))
        # one side's power per wheel, (W_track + W_wheel) / 2 / M, hemispherical spreading
        exposure += rho_c * (0.5 * (track_w + wheel_w) / M) / (2 * math.pi * c * r0) * share
    band = level_db(exposure / tp, REFERENCE_PRESSURE)
    aw = a_weighting_db(centres)
    laeq = float(level_db(np.sum(exposure / tp * 10.0 ** (aw / 10.0)), REFERENCE_PRESSURE))
    return np.asarray(band, dtype=float), laeq, tp


def _band_mean_squares(frequency_hz: ArrayLike, coefficients: ArrayLike, band_numbers: ArrayLike) -> np.ndarray:
    """``sum |X|^2`` over the lines ``sum X e^{i 2 pi f t}`` (two-sided) with ``|f|`` in each band."""
    f = np.abs(np.ravel(np.asarray(frequency_hz, dtype=float)))
    x2 = np.abs(np.ravel(np.asarray(coefficients))) ** 2
    bands = np.atleast_1d(np.asarray(band_numbers, dtype=int))
    lo, hi = band_edges(np.atleast_1d(band_centre(bands)))
    out = np.zeros(bands.size)
    for i, (a, b) in enumerate(zip(np.atleast_1d(lo), np.atleast_1d(hi))):
        out[i] = float(np.sum(x2[(f >= a) & (f < b)]))
    return out
