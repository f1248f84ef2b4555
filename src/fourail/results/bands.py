"""1/3-octave band outputs of a solved interaction: force levels and effective roughness.

Conventions
-----------
* Force levels in dB re 1 N: ``L_F = 10 log10(F_rms^2 / (1 N)^2)``. A solved
  component pair ``P, conj(P)`` at ``+-f`` (single-sided amplitude ``2|P|``)
  has ``F_rms^2 = 2 |P|^2``. The static load (``f = 0``) is not part of the
  dynamic force and is never counted.
* Frequency bands follow the IEC 61260-1 base-10 series: band ``n`` has the
  exact centre ``10^(n/10)`` Hz (1 kHz is ``n = 30``) and the edges
  ``10^((n -+ 1/2)/10)`` Hz. A line at ``f`` belongs to the band with
  ``lower <= f < upper`` (the low-frequency edge belongs to the band, as the
  long-wavelength edge does for the wavelength bands).
* Wavelength bands and roughness levels are those of `fourail.roughness.spectrum`:
  centres ``10^(n/10)`` m, a line at ``lambda`` belongs to the band with
  ``short < lambda <= long``, levels ``10 log10(z_rms^2 / (1 um)^2)``.
* Band levels are energy sums: the mean squares of all lines in a band are
  added. This is exact for the discrete spectra of the periodic solution.
  The roughness equivalent to the moving axle load (paper Eq. 33) has lines
  only at ``L/k`` (0.6, 0.3, 0.2, 0.15 ... m for ``L = 0.6`` m); each line is
  assigned to the band containing it, so some bands (e.g. 50, 40 and 25 cm)
  hold no equivalent roughness at all, while a short-wavelength band holds
  several lines.
* The total effective roughness is the energy sum, band by band, of the
  actual (contact-filtered) roughness and the equivalent roughness. Where the
  two share a line (``n = 0`` lines of the roughness, at ``L/k``) they are
  added in energy, not coherently: this is the incoherent addition used by
  moving-roughness rolling-noise models, which take a band spectrum.
"""

from __future__ import annotations

import io
import math
import os
from collections.abc import Sequence
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

import numpy as np

from ..bands import (
    HALF_BAND,
    REFERENCE_FORCE,
    REFERENCE_ROUGHNESS,
    band_energies,
    containing_band_number,
    band_number,
    frequency_band_centre,
    nominal_frequency,
)
from ..roughness.spectrum import RoughnessSpectrum, plot_spectrum
from ..validation import InputError, check_positive

if TYPE_CHECKING:  # pragma: no cover
    from .interaction import InteractionResult
    from ..roughness.periodic import Roughness
    from ..solver.interaction import InteractionSolver

__all__ = [
    "ForceBands",
    "force_lines",
    "force_bands",
    "ForceBandStatistics",
    "force_band_statistics",
    "solve_realisations",
    "roughness_lines",
    "equivalent_roughness_lines",
    "EffectiveRoughness",
    "effective_roughness",
    "plot_force_bands",
    "plot_effective_roughness",
]




# ---------------------------------------------------------------------------
# Bands and energy summation
# ---------------------------------------------------------------------------












def _db(energy: np.ndarray, reference: float) -> np.ndarray:
    with np.errstate(divide="ignore"):
        return 10.0 * np.log10(np.asarray(energy, dtype=float) / reference**2)


def _finite_or_none(values: Sequence[float]) -> list[float | None]:
    return [float(v) if math.isfinite(v) else None for v in values]


# ---------------------------------------------------------------------------
# Force bands
# ---------------------------------------------------------------------------


@dataclass(frozen=True)
class ForceBands:
    """Dynamic wheel/rail force in 1/3-octave frequency bands.

    Attributes
    ----------
    frequency_hz : tuple of float
        Exact band centres ``10^(n/10)`` [Hz], ascending.
    level_db : tuple of float
        Band levels [dB re 1 N], ``10 log10(F_rms^2 / (1 N)^2)``.
    mean_square : tuple of float
        Mean-square force of each band [N^2].
    lines : tuple of int
        Number of solved components in each band.
    speed : float
        Running speed [m/s].
    wheel : int
        Wheel index (0-based).
    source : str
        Free text naming the case.
    """

    frequency_hz: tuple
    level_db: tuple
    mean_square: tuple
    lines: tuple
    speed: float
    wheel: int = 0
    source: str = ""

    def __len__(self) -> int:
        return len(self.frequency_hz)

    def nominal_hz(self) -> list[float]:
        """Nominal band centres [Hz] (31.5, 40, 50 ... 1000, 1250 ...)."""
        return [float(v) for v in np.atleast_1d(nominal_frequency(np.asarray(self.frequency_hz)))]

    def total_mean_square(self) -> float:
        """Mean-square dynamic force over the listed bands [N^2]."""
        return float(np.sum(self.mean_square))

    def total_level_db(self) -> float:
        """Overall level of the listed bands [dB re 1 N]."""
        return float(_db(np.array(self.total_mean_square()), REFERENCE_FORCE))

    def to_dict(self) -> dict[str, Any]:
        """``{"speed_m_s", "wheel", "bands": [{"frequency_hz", "nominal_hz", "level_db", "lines"}]}``."""
        return {
            "speed_m_s": self.speed,
            "wheel": self.wheel + 1,
            "source": self.source,
            "bands": [
                {"frequency_hz": f, "nominal_hz": nom, "level_db": lev, "lines": int(n)}
                for f, nom, lev, n in zip(self.frequency_hz, self.nominal_hz(), self.level_db, self.lines)
            ],
        }

    def to_csv(self, path: str | os.PathLike | None = None) -> str:
        """CSV ``frequency_hz,nominal_hz,level_db,mean_square_n2,lines``; written to ``path`` if given."""
        buf = io.StringIO()
        buf.write(f"# source: {self.source or 'dynamic wheel/rail force'}\n")
        buf.write(f"# speed {self.speed!r} m/s, wheel {self.wheel + 1}; level_db re 1 N (F_rms)\n")
        buf.write("frequency_hz,nominal_hz,level_db,mean_square_n2,lines\n")
        for f, nom, lev, ms, n in zip(self.frequency_hz, self.nominal_hz(), self.level_db, self.mean_square,
                                      self.lines):
            buf.write(f"{f!r},{nom!r},{lev!r},{ms!r},{int(n)}\n")
        return _write(buf.getvalue(), path)


def _write(text: str, path: str | os.PathLike | None) -> str:
    if path is not None:
        try:
            with open(path, "w", encoding="utf-8", newline="") as fh:
                fh.write(text)
        except OSError as exc:
            raise InputError(f"cannot write {os.fspath(path)!r}: {exc.strerror}") from None
    return text


def force_lines(result: "InteractionResult", wheel: int = 0) -> tuple[np.ndarray, np.ndarray]:
    """Frequencies [Hz] and mean squares [N^2] of the dynamic force components of ``wheel``.

    Every solved component at ``f > 0`` with ``F_rms^2 = 2 |P|^2`` (its
    conjugate at ``-f`` is counted in it); ascending in frequency.
    """
    f, amp, _ = result.spectrum(wheel)
    return f, 0.5 * amp**2  # (2|P|)^2 / 2


def _top_frequency(result: "InteractionResult") -> float:
    """``K c/L`` [Hz]: every line up to it is solved together with its conjugate.

    A line ``(k + n/N) c/L`` with ``k = K`` and ``n > 0`` is solved, but its
    conjugate at ``-(K + 1) + (N - n)/N`` lies outside the truncation.
    """
    return result.harmonics * result.sleeper_passing_frequency


def force_bands(
    result: "InteractionResult",
    wheel: int = 0,
    *,
    complete: bool = True,
    fmin: float | None = None,
    fmax: float | None = None,
) -> ForceBands:
    """Dynamic force of ``wheel`` in 1/3-octave frequency bands, by energy summation.

    Parameters
    ----------
    result : InteractionResult
        A solved case.
    wheel : int
        Wheel index (0-based).
    complete : bool
        Keep only bands that lie wholly below the truncation, i.e. whose
        upper edge is at most ``K c/L`` [Hz]: every line of the band is solved
        together with its conjugate at ``-f``. With ``False`` every band
        holding a component is listed, including the lines between ``K c/L``
        and ``(K + 1) c/L`` (blocks ``n > 0``) whose conjugate lies outside the
        truncation; they are counted as pairs like all others.
    fmin, fmax : float, optional
        Keep only bands whose exact centre lies in ``[fmin, fmax]`` [Hz].

    Returns
    -------
    ForceBands
        Bands that hold at least one component of non-zero amplitude,
        ascending in frequency.

    Notes
    -----
    ``L_F = 10 log10(sum_band 2|P|^2 / (1 N)^2)``: the band's mean-square
    force, so that by Parseval the energies of the bands sum to the mean
    square of the part of ``P(t) - W`` they hold, over one period ``N L / c``.
    """
    f, ms = force_lines(result, wheel)
    band, energy, lines = band_energies(f, ms, "frequency")
    centre = np.asarray(frequency_band_centre(band), dtype=float).reshape(-1)
    keep = energy > 0.0  # e.g. the n = 0 block of a solution without axle load
    if complete:
        keep &= centre * HALF_BAND <= _top_frequency(result) * (1.0 + 1e-12)
    if fmin is not None:
        keep &= centre >= check_positive("fmin", fmin, "Hz") * (1.0 - 1e-12)
    if fmax is not None:
        keep &= centre <= check_positive("fmax", fmax, "Hz") * (1.0 + 1e-12)
    w = result.wheels[wheel]
    return ForceBands(
        frequency_hz=tuple(float(v) for v in centre[keep]),
        level_db=tuple(float(v) for v in _db(energy[keep], REFERENCE_FORCE)),
        mean_square=tuple(float(v) for v in energy[keep]),
        lines=tuple(int(v) for v in lines[keep]),
        speed=float(result.speed),
        wheel=int(wheel),
        source=f"dynamic force, wheel {wheel + 1} (a = {w.position:g} m), {result.speed:g} m/s",
    )


# ---------------------------------------------------------------------------
# Statistics over realisations
# ---------------------------------------------------------------------------


@dataclass(frozen=True)
class ForceBandStatistics:
    """Band levels of the dynamic force over several roughness realisations.

    Attributes
    ----------
    frequency_hz : tuple of float
        Exact band centres [Hz], ascending (bands present in every realisation).
    levels_db : numpy.ndarray
        Levels [dB re 1 N], shape ``(realisations, bands)``.
    speed : float
        Running speed [m/s].
    wheel : int
        Wheel index (0-based).
    """

    frequency_hz: tuple
    levels_db: np.ndarray
    speed: float
    wheel: int = 0

    @property
    def realisations(self) -> int:
        return int(self.levels_db.shape[0])

    @property
    def mean_db(self) -> np.ndarray:
        """Mean of the band levels over the realisations [dB re 1 N]."""
        return self.levels_db.mean(axis=0)

    @property
    def std_db(self) -> np.ndarray:
        """Sample standard deviation of the band levels (``ddof = 1``) [dB]; 0 for one realisation."""
        if self.realisations < 2:
            return np.zeros(self.levels_db.shape[1])
        return self.levels_db.std(axis=0, ddof=1)

    @property
    def energy_mean_db(self) -> np.ndarray:
        """Level of the mean-square force averaged over the realisations [dB re 1 N]."""
        return _db(np.mean(10.0 ** (self.levels_db / 10.0), axis=0), 1.0)

    def to_dict(self) -> dict[str, Any]:
        """``{"realisations", "bands": [{"frequency_hz", "nominal_hz", "mean_db", "std_db", ...}]}``."""
        nom = np.atleast_1d(nominal_frequency(np.asarray(self.frequency_hz))) if self.frequency_hz else []
        return {
            "speed_m_s": self.speed,
            "wheel": self.wheel + 1,
            "realisations": self.realisations,
            "bands": [
                {"frequency_hz": float(f), "nominal_hz": float(n), "mean_db": m, "std_db": s,
                 "energy_mean_db": e, "min_db": lo, "max_db": hi}
                for f, n, m, s, e, lo, hi in zip(
                    self.frequency_hz, nom, _finite_or_none(self.mean_db), _finite_or_none(self.std_db),
                    _finite_or_none(self.energy_mean_db), _finite_or_none(self.levels_db.min(axis=0)),
                    _finite_or_none(self.levels_db.max(axis=0)),
                )
            ],
        }

    def to_csv(self, path: str | os.PathLike | None = None) -> str:
        """CSV ``frequency_hz,nominal_hz,mean_db,std_db,energy_mean_db,min_db,max_db``."""
        d = self.to_dict()
        buf = io.StringIO()
        buf.write(f"# source: dynamic force, wheel {self.wheel + 1}, {self.speed!r} m/s, "
                  f"{self.realisations} roughness realisations; levels re 1 N\n")
        cols = ["frequency_hz", "nominal_hz", "mean_db", "std_db", "energy_mean_db", "min_db", "max_db"]
        buf.write(",".join(cols) + "\n")
        for b in d["bands"]:
            buf.write(",".join("-inf" if b[c] is None else repr(b[c]) for c in cols) + "\n")
        return _write(buf.getvalue(), path)


def force_band_statistics(
    results: Sequence["InteractionResult"] | Sequence[ForceBands],
    wheel: int = 0,
    *,
    complete: bool = True,
) -> ForceBandStatistics:
    """Mean and standard deviation of the force band levels over realisations.

    Parameters
    ----------
    results : sequence of InteractionResult or of ForceBands
        One solved case per roughness realisation (same speed); `ForceBands`
        are used as they are.
    wheel, complete
        As in `force_bands` (used for `InteractionResult` input).

    Returns
    -------
    ForceBandStatistics
        Over the bands present in every realisation.
    """
    if not results:
        raise InputError("force_band_statistics needs at least one result")
    bands = [r if isinstance(r, ForceBands) else force_bands(r, wheel, complete=complete) for r in results]
    speeds = {round(b.speed, 12) for b in bands}
    if len(speeds) != 1:
        raise InputError("force_band_statistics: the realisations must share one speed")
    common = set(bands[0].frequency_hz)
    for b in bands[1:]:
        common &= set(b.frequency_hz)
    centres = sorted(common)
    levels = np.array([[b.level_db[b.frequency_hz.index(c)] for c in centres] for b in bands])
    return ForceBandStatistics(frequency_hz=tuple(centres), levels_db=levels.reshape(len(bands), len(centres)),
                               speed=bands[0].speed, wheel=bands[0].wheel)


def solve_realisations(
    solver: "InteractionSolver", roughnesses: Sequence["Roughness"], *, axle_load: bool = True
) -> list["InteractionResult"]:
    """Solve several roughness realisations with one factorised solver.

    Realisations of the same period ``N`` are solved together
    (`InteractionSolver.solve_many`): the blocks are factorised once, every
    further realisation costs a triangular solve.

    Parameters
    ----------
    solver : InteractionSolver
    roughnesses : sequence of Roughness
    axle_load : bool
        Include the moving-axle-load excitation.

    Returns
    -------
    list of InteractionResult
        In the order of ``roughnesses``.
    """
    from .interaction import InteractionResult

    if not roughnesses:
        raise InputError("solve_realisations needs at least one roughness")
    L = solver.track.sleeper_spacing
    K = solver.harmonics
    out: list[Any] = [None] * len(roughnesses)
    groups: dict[int, list[int]] = {}
    coef = []
    for i, r in enumerate(roughnesses):
        coef.append(np.asarray(r.coefficients(L, K), dtype=complex))
        groups.setdefault(int(r.period_bays(L)), []).append(i)
    for N, idx in groups.items():
        Z = np.stack([coef[i] for i in idx])
        P = solver.solve_many(Z, axle_load=axle_load)
        for j, i in enumerate(idx):
            out[i] = InteractionResult(solver=solver, roughness=roughnesses[i], period_bays=N,
                                       coefficients=P[j], roughness_coefficients=Z[j], axle_load=axle_load)
    return out


# ---------------------------------------------------------------------------
# Roughness lines and the total effective roughness
# ---------------------------------------------------------------------------


def roughness_lines(result: "InteractionResult") -> tuple[np.ndarray, np.ndarray]:
    """Wavelengths [m] and mean squares [m^2] of the roughness the solver was given.

    Line ``Z[n, k]`` has wavenumber ``(k + n/N) 2 pi / L``; each line of
    positive wavenumber, with its conjugate, carries ``2 |Z|^2``. Sorted long
    to short. This is the roughness after any contact filter applied to the
    profile and after its wavelength limit.
    """
    Z = np.asarray(result.roughness_coefficients)
    N, nk = Z.shape
    K = (nk - 1) // 2
    nu = np.arange(-K, K + 1)[None, :] + np.arange(N)[:, None] / N
    sel = nu > 0
    lam = result.solver.track.sleeper_spacing / nu[sel]
    ms = 2.0 * np.abs(Z[sel]) ** 2
    order = np.argsort(lam)[::-1]
    return lam[order], ms[order]


def equivalent_roughness_lines(result: "InteractionResult", wheel: int = 0) -> tuple[np.ndarray, np.ndarray]:
    """Wavelengths ``L/k`` [m] and mean squares ``2 |Z_0k|^2`` [m^2] of Eq. (33), long to short."""
    k, z = result.equivalent_roughness(wheel)
    return result.solver.track.sleeper_spacing / k, 2.0 * np.abs(z) ** 2


@dataclass(frozen=True)
class EffectiveRoughness:
    """Total effective roughness in 1/3-octave wavelength bands, and its two parts.

    Attributes
    ----------
    wavelength_m : tuple of float
        Exact band centres [m], long to short (bands with energy only).
    level_db : tuple of float
        Total effective roughness [dB re 1 um]: energy sum of the parts.
    actual_db : tuple of float
        Actual (contact-filtered) roughness [dB re 1 um]; ``-inf`` where it has
        no line.
    equivalent_db : tuple of float
        Roughness equivalent to the moving axle load (Eq. 33) [dB re 1 um];
        ``-inf`` in bands holding no ``L/k``.
    speed : float
        Running speed [m/s] (the equivalent roughness depends on it).
    wheel : int
        Wheel index (0-based).
    wheel_position : float
        Initial position of the wheel ``a_l`` [m].
    source : str
        Description written into the CSV header.
    """

    wavelength_m: tuple
    level_db: tuple
    actual_db: tuple
    equivalent_db: tuple
    speed: float
    wheel: int = 0
    wheel_position: float = 0.0
    source: str = ""

    def __len__(self) -> int:
        return len(self.wavelength_m)

    def frequency(self) -> np.ndarray:
        """Band centre frequencies ``c / lambda`` [Hz] at the running speed."""
        return self.speed / np.asarray(self.wavelength_m)

    def equivalent_fraction(self) -> np.ndarray:
        """Share of each band's total mean square due to the moving axle load [-], in [0, 1]."""
        return 10.0 ** ((np.asarray(self.equivalent_db) - np.asarray(self.level_db)) / 10.0)

    def level_at(self, wavelength: float, part: str = "total") -> float:
        """Level [dB re 1 um] of the band containing ``wavelength`` [m] (``part``: total/actual/equivalent)."""
        n = int(containing_band_number(np.array([check_positive("wavelength", wavelength, "m")]), "wavelength")[0])
        levels = {"total": self.level_db, "actual": self.actual_db, "equivalent": self.equivalent_db}
        if part not in levels:
            raise InputError(f"part must be 'total', 'actual' or 'equivalent', got {part!r}")
        bands = [int(band_number(w)) for w in self.wavelength_m]
        if n not in bands:
            raise InputError(f"no band containing {wavelength:g} m carries roughness")
        return float(levels[part][bands.index(n)])

    def to_spectrum(self, part: str = "total") -> RoughnessSpectrum:
        """One part as a `RoughnessSpectrum` (bands where it is finite)."""
        levels = {"total": self.level_db, "actual": self.actual_db, "equivalent": self.equivalent_db}
        if part not in levels:
            raise InputError(f"part must be 'total', 'actual' or 'equivalent', got {part!r}")
        lev = np.asarray(levels[part])
        ok = np.isfinite(lev)
        if not ok.any():
            raise InputError(f"the {part} roughness is zero in every band")
        names = {"total": "total effective roughness", "actual": "actual roughness",
                 "equivalent": "equivalent roughness of the moving axle load"}
        return RoughnessSpectrum(tuple(np.asarray(self.wavelength_m)[ok]), tuple(lev[ok]),
                                 f"{names[part]}, {self._where()}")

    def _where(self) -> str:
        return f"{self.speed:g} m/s, wheel {self.wheel + 1} (a = {self.wheel_position:g} m)"

    def to_dict(self) -> dict[str, Any]:
        """JSON-ready: ``{"speed_m_s", "wheel", "bands": [{"wavelength_m", "level_db", ...}]}`` (-inf as null)."""
        return {
            "speed_m_s": self.speed,
            "wheel": self.wheel + 1,
            "source": self.source,
            "bands": [
                {"wavelength_m": w, "level_db": t, "actual_db": a, "equivalent_db": e}
                for w, t, a, e in zip(self.wavelength_m, self.level_db, _finite_or_none(self.actual_db),
                                      _finite_or_none(self.equivalent_db))
            ],
        }

    def to_csv(self, path: str | os.PathLike | None = None) -> str:
        """CSV ``wavelength_m,level_db,actual_db,equivalent_db`` (long to short, full precision).

        The first two columns are the total effective roughness in the format
        of `RoughnessSpectrum.to_csv`, so the file loads back with
        `RoughnessSpectrum.from_csv`; a ``# source:`` comment names the speed
        and the wheel. A part without roughness in a band is written ``-inf``.
        """
        buf = io.StringIO()
        buf.write(f"# source: {self.source or 'total effective roughness'}, {self._where()}\n")
        buf.write("# level_db = actual_db (+) equivalent_db (energy sum), dB re 1 um\n")
        buf.write("wavelength_m,level_db,actual_db,equivalent_db\n")
        for w, t, a, e in zip(self.wavelength_m, self.level_db, self.actual_db, self.equivalent_db):
            buf.write(f"{w!r},{t!r},{a!r},{e!r}\n")
        return _write(buf.getvalue(), path)


def _shortest_complete(result: "InteractionResult", profile_limit: bool = True) -> float:
    """Shortest wavelength [m] down to which every roughness line is in the solution."""
    L = result.solver.track.sleeper_spacing
    limit = L / (result.harmonics + 1)  # the first order not solved
    lam_min = getattr(result.roughness, "shortest_wavelength", None)
    if profile_limit and lam_min is not None:
        limit = max(limit, float(lam_min))
    return limit


def _spectrum_energy(spectrum: RoughnessSpectrum) -> dict[int, float]:
    try:
        n = np.atleast_1d(band_number(np.asarray(spectrum.wavelength_m)))
    except InputError as exc:
        raise InputError(f"actual roughness spectrum: {exc}") from None
    return {int(b): float(e) for b, e in zip(n, spectrum.mean_square)}


def effective_roughness(
    result: "InteractionResult",
    wheel: int = 0,
    *,
    actual: RoughnessSpectrum | Sequence[RoughnessSpectrum] | None = None,
    complete: bool = True,
    longest: float | None = None,
    shortest: float | None = None,
) -> EffectiveRoughness:
    """Total effective roughness = actual roughness (+) equivalent roughness of the axle load.

    Parameters
    ----------
    result : InteractionResult
        A solved case; it gives the equivalent roughness (Eq. 33) of
        ``wheel`` and, unless ``actual`` is given, the actual roughness (the
        roughness coefficients the solver was given, i.e. after the contact
        filter and the wavelength limit of the profile).
    wheel : int
        Wheel index (0-based).
    actual : RoughnessSpectrum or sequence of them, optional
        Actual roughness band levels to use instead (e.g. a filtered input
        spectrum reaching shorter wavelengths than the solution). Several
        spectra (realisations) are averaged in energy band by band. Band
        centres must be 1/3-octave centres.
    complete : bool
        Drop bands only partly represented, i.e. whose short edge lies below
        the first unsolved order ``L/(K+1)`` of the equivalent roughness or,
        without ``actual``, below the profile's ``shortest_wavelength``
        (``roughness.Profile`` drops the lines shorter than it). With
        ``False`` such bands are kept with the lines that were solved.
    longest, shortest : float, optional
        Keep only bands whose exact centre lies in ``[shortest, longest]`` [m].

    Returns
    -------
    EffectiveRoughness
        Every band (long to short) where the total is non-zero.

    Notes
    -----
    Lines are assigned to the band containing them (see the module notes);
    ``L_total = 10 log10(10^(L_actual/10) + 10^(L_equivalent/10))``. Bands of
    the actual roughness below ``1e-20`` of its mean square hold only the
    rounding noise of the profile's FFT and count as empty, as in
    `fourail.roughness.spectrum.analyse_profile`.
    """
    lam_eq, ms_eq = equivalent_roughness_lines(result, wheel)
    b_eq, e_eq, _ = band_energies(lam_eq, ms_eq, "wavelength")
    eq = dict(zip(b_eq.tolist(), e_eq.tolist()))
    given = actual is not None
    limit = _shortest_complete(result, profile_limit=not given)
    if given:
        spectra = [actual] if isinstance(actual, RoughnessSpectrum) else list(actual)
        if not spectra or not all(isinstance(s, RoughnessSpectrum) for s in spectra):
            raise InputError("actual must be a RoughnessSpectrum or a non-empty sequence of them")
        maps = [_spectrum_energy(s) for s in spectra]
        keys = set().union(*maps)
        act = {b: sum(m.get(b, 0.0) for m in maps) / len(maps) for b in keys}
    else:
        lam_a, ms_a = roughness_lines(result)
        b_a, e_a, _ = band_energies(lam_a, ms_a, "wavelength") if lam_a.size else (np.zeros(0, int),) * 3
        e_a = np.asarray(e_a, dtype=float)
        # Lines the profile does not excite carry FFT rounding noise (~1e-32 of
        # its mean square): treat bands below 1e-20 of the total as empty, as
        # `fourail.roughness.spectrum.analyse_profile` does.
        e_a = np.where(e_a > 1e-20 * e_a.sum(), e_a, 0.0) if e_a.size else e_a
        act = dict(zip(np.asarray(b_a).tolist(), e_a.tolist()))
    bands = sorted(set(eq) | set(act), reverse=True)
    rows = []
    for b in bands:
        centre = 10.0 ** (b / 10.0)
        short_edge = centre / HALF_BAND
        if complete and short_edge < limit * (1.0 - 1e-12):
            continue
        if longest is not None and centre > check_positive("longest", longest, "m") * (1.0 + 1e-12):
            continue
        if shortest is not None and centre < check_positive("shortest", shortest, "m") * (1.0 - 1e-12):
            continue
        ea, ee = act.get(b, 0.0), eq.get(b, 0.0)
        if ea + ee <= 0.0:
            continue
        rows.append((centre, ea, ee))
    if not rows:
        raise InputError("no band carries effective roughness (check longest/shortest)")
    arr = np.array(rows)
    w = result.wheels[wheel]
    r0 = REFERENCE_ROUGHNESS
    return EffectiveRoughness(
        wavelength_m=tuple(float(v) for v in arr[:, 0]),
        level_db=tuple(float(v) for v in _db(arr[:, 1] + arr[:, 2], r0)),
        actual_db=tuple(float(v) for v in _db(arr[:, 1], r0)),
        equivalent_db=tuple(float(v) for v in _db(arr[:, 2], r0)),
        speed=float(result.speed),
        wheel=int(wheel),
        wheel_position=float(w.position),
        source="total effective roughness (actual + equivalent to the moving axle load)",
    )


# ---------------------------------------------------------------------------
# Plots
# ---------------------------------------------------------------------------


def plot_effective_roughness(effective: EffectiveRoughness, ax: Any = None, *, parts: bool = True) -> Any:
    """Total effective roughness (and its parts) [dB re 1 um] against wavelength, long to short.

    Parameters
    ----------
    effective : EffectiveRoughness
    ax : matplotlib Axes, optional
        Axes to draw on; a new figure is made when omitted.
    parts : bool
        Also draw the actual and the equivalent roughness.

    Returns
    -------
    matplotlib.axes.Axes
        With a secondary axis of frequency ``c / lambda`` [Hz] at the running speed.

    Notes
    -----
    The equivalent roughness is drawn as markers only: it exists in the bands
    holding a wavelength ``L/k`` and nowhere between them.
    """
    spectra = [effective.to_spectrum("total")]
    if parts:
        for part in ("actual", "equivalent"):
            if np.isfinite(getattr(effective, f"{part}_db")).any():
                spectra.append(effective.to_spectrum(part))
    from matplotlib.ticker import NullFormatter

    ax = plot_spectrum(spectra, ax=ax, speed=effective.speed)
    for line, spectrum in zip(ax.get_lines()[-len(spectra):], spectra):
        if spectrum.source.startswith("equivalent"):
            line.set_linestyle("none")  # discrete lines at L/k: no level between them
        elif spectrum.source.startswith("actual"):
            line.set_linestyle("--")
    for axis in [ax.xaxis] + [c.xaxis for c in ax.child_axes]:
        axis.set_minor_formatter(NullFormatter())  # decade labels only: the minor ones overlap
    ax.legend(fontsize="small")
    return ax


def plot_force_bands(bands: ForceBands | ForceBandStatistics, ax: Any = None, **kwargs: Any) -> Any:
    """Force band levels [dB re 1 N] against band centre frequency [Hz] (log axis).

    For `ForceBandStatistics` the mean level is drawn with error bars of one
    standard deviation. ``ax=None`` makes a new figure; returns the Axes.
    """
    import matplotlib.pyplot as plt

    if ax is None:
        _, ax = plt.subplots()
    f = np.asarray(bands.frequency_hz)
    if isinstance(bands, ForceBandStatistics):
        ax.errorbar(f, bands.mean_db, yerr=bands.std_db, marker="o", capsize=3,
                    label=f"mean ± 1 s.d. of {bands.realisations} realisations", **kwargs)
        ax.legend(fontsize="small")
        speed = bands.speed
    else:
        ax.plot(f, bands.level_db, marker="o", **kwargs)
        speed = bands.speed
    ax.set_xscale("log")
    ax.set_xlabel("1/3-octave band centre frequency [Hz]")
    ax.set_ylabel("force level [dB re 1 N]")
    ax.set_title(f"Dynamic wheel/rail force, {speed:g} m/s")
    ax.grid(True, which="both", alpha=0.3)
    return ax
