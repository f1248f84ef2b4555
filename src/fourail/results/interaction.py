"""Results of the Fourier-series solver: force spectra and histories, equivalent roughness, validity checks.

``P_l(t) = sum_n sum_k P[n, l, k] exp(i (k + n/N) Omega0 t)``, compressive force positive, ``t = 0`` when
wheel ``l`` is at its initial position; components are reported as ``2|P|`` and ``angle(P)``.
"""

from __future__ import annotations

import json
import math
import os
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Callable

import numpy as np
from numpy.typing import ArrayLike

from ..lines import line_orders, single_sided
from ..bands import REFERENCE_ROUGHNESS, level_db
from ..errors import (
    ContactLossWarning,
    ExistenceWarning,
    TruncationWarning,
    WarningMessage,
    warning_message,
    warnings_json,
)
from ..export import Column, jsonable, write_csv
from ..outputs import Inputs, Outputs, write_json
from ..roughness.periodic import Roughness
from ..errors import InputError
from ._sizes import dynamic_size

__all__ = ["InteractionResult", "Component", "Existence", "ILL_CONDITIONED"]

#: Condition number above which the Eq. (32) matrices count as ill-conditioned.
ILL_CONDITIONED = 1e10


@dataclass(frozen=True)
class Existence:
    """Existence and uniqueness check of the periodic solution (paper Eq. 32), and its verdict.

    Attributes
    ----------
    sigma : tuple of float (fractional frequencies ``n/N`` of the matrices checked)
    smallest_singular_value, condition_number : tuple of float
        Per matrix, rows scaled by their diagonal (``sigma = 0``: the reduced matrix of Eq. 27, ``k != 0``).
    limit : float
        Condition number above which a matrix counts as ill-conditioned.
    """

    sigma: tuple
    smallest_singular_value: tuple
    condition_number: tuple
    limit: float = ILL_CONDITIONED

    @property
    def worst_condition_number(self) -> float:
        """The largest condition number."""
        return max(self.condition_number)

    @property
    def passed(self) -> bool:
        """Whether every matrix is regular: the periodic solution exists and is unique."""
        return self.worst_condition_number <= self.limit

    def describe(self) -> str:
        """The outcome in one line."""
        verdict = ("passed: the periodic solution exists and is unique" if self.passed
                   else "FAILED: ill-conditioned, the periodic solution may not be unique")
        return (f"existence/uniqueness check (Eq. 32) over {len(self.sigma)} values of sigma in [0, 1): {verdict} "
                f"(worst condition number {self.worst_condition_number:.3g}, limit {self.limit:.0e})")

    def to_dict(self) -> dict[str, Any]:
        """``passed``, ``limit``, the per-matrix values and their worst."""
        return {"passed": self.passed, "limit": self.limit, "sigma": list(self.sigma),
                "smallest_singular_value": list(self.smallest_singular_value),
                "condition_number": list(self.condition_number),
                "worst_smallest_singular_value": min(self.smallest_singular_value),
                "worst_condition_number": self.worst_condition_number}


@dataclass(frozen=True)
class Component:
    """One harmonic component of a wheel/rail force.

    Attributes
    ----------
    frequency_hz : float
        Frequency ``(k + n/N) c/L`` [Hz] (> 0).
    amplitude_n : float (single-sided amplitude ``2|P|`` [N])
    phase_rad : float
        Phase ``angle(P)`` [rad], time origin at the wheel's initial position.
    block, order : int (``n`` and ``k``)
    """

    frequency_hz: float
    amplitude_n: float
    phase_rad: float
    block: int
    order: int

    def to_dict(self) -> dict[str, float]:
        """``{"frequency_hz", "amplitude_n", "phase_rad"}`` (the JSON form of ``fourail run``)."""
        return {"frequency_hz": self.frequency_hz, "amplitude_n": self.amplitude_n, "phase_rad": self.phase_rad}


@dataclass(frozen=True, eq=False)
class InteractionResult(Outputs):
    """Solved Fourier coefficients of the wheel/rail forces and what follows from them: frozen data, no solver.

    Attributes
    ----------
    speed, sleeper_spacing : float (running speed ``c`` [m/s] and the track's period ``L`` [m]: the sleeper
        spacing, or the super-cell's length ``S_L`` of a super-cell track)
    harmonics, period_bays : int (truncation ``K`` and roughness period ``N`` [periods ``L``: bays, or super-cells])
    wheels : tuple of Wheel (the wheels, with their initial positions ``a_l`` [m])
    roughness : Roughness
    coefficients, roughness_coefficients : numpy.ndarray
        Complex force ``P[n, l, k + K]`` [N] (``P[0, l, K] = W_l`` with the axle load), roughness ``Z[n, k + K]`` [m].
    axle_load : bool (whether the moving-axle-load excitation is included)
    supercell_bays : int (``S``: bays in the track's period; 1 unless the track is a super-cell track)
    mean_rail_displacement : numpy.ndarray
        Complex ``(M,)``: mean downward rail displacement at each contact point [m] (Eq. 19).
    equivalent_orders, equivalent_coefficients : numpy.ndarray
        ``k = 1..K``, and the complex ``(M, K)`` roughness ``Z^l_{0k}`` [m] equivalent to the axle load (Eq. 33).
    truncation : dict or None
        The truncation check (`convergence`); None if not made.
    existence : Existence or None
        The existence/uniqueness check (Eq. 32); None unless asked for.
    notes : tuple of WarningMessage
        Warnings of the solve that the result cannot recompute (receptance fallback, roughness dropped, memory).
    timing_s : dict (wall seconds of ``receptances``, ``solve`` and ``total``)
    inputs : Inputs or None
        The case solved (`fourail.solve`), carried into its files.
    """

    FILES = {".json": "result.json", ".csv": "spectrum.csv", ".png": "force_spectrum.png"}
    COMMAND = "run"

    speed: float
    sleeper_spacing: float
    harmonics: int
    wheels: tuple
    roughness: Roughness
    period_bays: int
    coefficients: np.ndarray
    roughness_coefficients: np.ndarray
    axle_load: bool = True
    supercell_bays: int = 1
    mean_rail_displacement: np.ndarray = field(default_factory=lambda: np.zeros(0, dtype=complex))
    equivalent_orders: np.ndarray = field(default_factory=lambda: np.zeros(0, dtype=int))
    equivalent_coefficients: np.ndarray = field(default_factory=lambda: np.zeros((0, 0), dtype=complex))
    truncation: dict | None = None
    existence: Existence | None = None
    notes: tuple = ()
    timing_s: dict = field(default_factory=dict, compare=False)
    inputs: Inputs | None = field(default=None, compare=False, repr=False)
    _cache: dict = field(default_factory=dict, repr=False, compare=False)

    def __repr__(self) -> str:
        return (f"InteractionResult({len(self.wheels)} wheel(s), {self.speed:g} m/s, N = {self.period_bays}, "
                f"K = {self.harmonics}, axle_load={self.axle_load})")

    # -- basic properties ---------------------------------------------------
    @property
    def positions(self) -> np.ndarray:
        """Initial wheel positions ``a_l`` [m]."""
        return np.array([w.position for w in self.wheels])

    @property
    def sleeper_passing_frequency(self) -> float:
        """``c/L`` [Hz] (of a super-cell track ``c/S_L``, the super-cell passing frequency)."""
        return self.speed / self.sleeper_spacing

    def frequencies(self) -> np.ndarray:
        """``f[n, k + K] = (k + n/N) c/L`` [Hz], shape ``(N, 2K+1)``."""
        return line_orders(self.period_bays, self.harmonics) * self.sleeper_passing_frequency

    def amplitudes(self) -> np.ndarray:
        """Single-sided amplitudes ``2|P[n, l, k + K]|`` [N], shape ``(N, M, 2K+1)`` (``W`` at ``f = 0``)."""
        return single_sided(self.coefficients, line_orders(self.period_bays, self.harmonics)[:, None, :])

    def _wheel_index(self, wheel: int) -> int:
        M = len(self.wheels)
        if not isinstance(wheel, (int, np.integer)) or not (0 <= wheel < M):
            raise InputError(f"wheel index must be in 0..{M - 1}, got {wheel!r}")
        return int(wheel)

    # -- spectra --------------------------------------------------------------
    def spectrum(self, wheel: int = 0, *, positive_only: bool = True) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Force spectrum of `wheel`, ascending in frequency.

        Parameters
        ----------
        wheel : int (wheel index, 0-based)
        positive_only : bool
            True: the components at ``f > 0``, with ``2|P|``; False: every solved component, with ``|P|``.

        Returns
        -------
        frequency_hz, amplitude_n, phase_rad : numpy.ndarray
            [Hz], [N] and ``angle(P)`` [rad] (time origin at the wheel's initial position).
        """
        l = self._wheel_index(wheel)
        f = self.frequencies().ravel()
        P = self.coefficients[:, l, :].ravel()
        order = np.argsort(f, kind="stable")
        f, P = f[order], P[order]
        if positive_only:
            sel = f > 0
            return f[sel], single_sided(P[sel]), np.angle(P[sel])
        return f, np.abs(P), np.angle(P)

    def components(self, wheel: int = 0) -> list[Component]:
        """Every solved component of `wheel` at ``f > 0``, ascending in frequency.

        Parameters
        ----------
        wheel : int (wheel index, 0-based)

        Returns
        -------
        list of Component
        """
        l = self._wheel_index(wheel)
        N, K = self.period_bays, self.harmonics
        f = self.frequencies()
        amp = self.amplitudes()[:, l, :]
        out = []
        for n in range(N):
            for i, k in enumerate(range(-K, K + 1)):
                if f[n, i] > 0:
                    P = self.coefficients[n, l, i]
                    out.append(Component(float(f[n, i]), float(amp[n, i]), float(np.angle(P)), n, k))
        out.sort(key=lambda c: c.frequency_hz)
        return out

    def component_at(self, frequency_hz: float, wheel: int = 0) -> Component:
        """The solved component nearest to `frequency_hz`.

        Parameters
        ----------
        frequency_hz : float (frequency [Hz])
        wheel : int (wheel index, 0-based)

        Returns
        -------
        Component
        """
        comps = self.components(wheel)
        i = int(np.argmin([abs(c.frequency_hz - frequency_hz) for c in comps]))
        return comps[i]

    # -- time/position histories ---------------------------------------------
    def force_history(self, t: ArrayLike, wheel: int = 0) -> np.ndarray:
        """Compressive force ``P_l(t)`` [N] (Eq. 9), real, static load included when the axle load is.

        Parameters
        ----------
        t : array_like
            Times [s]; ``t = 0`` when the wheel is at its initial position ``a_l``.
        wheel : int (wheel index, 0-based)

        Returns
        -------
        numpy.ndarray
        """
        from ..resources import HISTORY_CHUNK_ENTRIES, check_memory, estimate_history

        l = self._wheel_index(wheel)
        t = np.asarray(t, dtype=float)
        w = 2 * math.pi * self.frequencies().ravel()
        P = self.coefficients[:, l, :].ravel()
        nz = P != 0
        w, P = w[nz], P[nz]
        check_memory(f"the force history of wheel {l} at {t.size} times", estimate_history(t.size, P.size),
                     "ask for fewer times (bays, samples per bay)")
        flat = t.ravel()
        out = np.empty(flat.size)
        step = max(1, HISTORY_CHUNK_ENTRIES // max(1, P.size))  # the phases of a chunk of times at once
        for i in range(0, flat.size, step):
            out[i:i + step] = np.real(np.exp(1j * np.multiply.outer(flat[i:i + step], w)) @ P)
        return out.reshape(t.shape)

    def position_history(self, x: ArrayLike, wheel: int = 0) -> np.ndarray:
        """Compressive force [N] of `wheel` when it is at track positions `x` (``t = (x - a_l)/c``).

        Parameters
        ----------
        x : array_like
            Positions of the wheel along the track [m], sleepers at ``x = jL``.
        wheel : int (wheel index, 0-based)

        Returns
        -------
        numpy.ndarray
        """
        l = self._wheel_index(wheel)
        x = np.asarray(x, dtype=float)
        return self.force_history((x - self.wheels[l].position) / self.speed, l)

    def force_extremes(self, wheel: int = 0, samples_per_bay: int = 400) -> tuple[float, float]:
        """Minimum and maximum force ``(min, max)`` [N] over one period (``N`` bays), sampled.

        Parameters
        ----------
        wheel : int (wheel index, 0-based)
        samples_per_bay : int
            Samples per bay (at least ``8 (2K+1)`` are taken).

        Returns
        -------
        tuple of float
        """
        from ..resources import check_memory, estimate_period_samples

        key = ("ext", wheel, samples_per_bay)
        if key not in self._cache:
            l = self._wheel_index(wheel)
            N, K = self.period_bays, self.harmonics
            nsamp = max(samples_per_bay * N, 8 * (2 * K + 1) * N)
            check_memory(f"the force extremes of wheel {l} ({nsamp} samples over N = {N} bays)",
                         estimate_period_samples(nsamp), "lower roughness.period_bays (or max_period_bays) or "
                         "solver.harmonics")
            # over the period N L/c every component (k + n/N) c/L is the harmonic k N + n of the sampling:
            # the samples are one inverse FFT (nsamp > 2 (K N + N) leaves no alias)
            m = np.arange(-K, K + 1)[None, :] * N + np.arange(N)[:, None]
            spec = np.zeros(nsamp, dtype=complex)
            spec[(m % nsamp).ravel()] = self.coefficients[:, l, :].ravel()
            p = np.fft.ifft(spec).real * nsamp
            self._cache[key] = (float(p.min()), float(p.max()))
        return self._cache[key]

    # -- displacements -------------------------------------------------------
    def wheel_displacement(self) -> np.ndarray:
        """Upward wheel displacement coefficients ``g P`` [m], shaped as `coefficients` (0 for the static term)."""
        out = np.zeros_like(self.coefficients)
        om = 2 * math.pi * self.frequencies()
        for l, w in enumerate(self.wheels):
            nz = om != 0
            out[:, l][nz] = w.wheel_receptance(om[nz]) * self.coefficients[:, l][nz]
        return out

    def wheel_velocity(self) -> np.ndarray:
        """Upward wheel velocity coefficients at the contact ``i omega g P`` [m/s], shaped as `coefficients`.

        With `fourail.components.WheelMode` s the wheel's own vibration at the contact is in it (the velocity
        a wheel radiation model starts from); a rigid wheel gives ``P / (i omega m)``.

        Returns
        -------
        numpy.ndarray
        """
        om = 2 * math.pi * self.frequencies()  # (N, 2K+1); the coefficients are (N, wheels, 2K+1)
        return 1j * om[:, None, :] * self.wheel_displacement()

    def rail_displacement(self) -> np.ndarray:
        """Downward rail displacement coefficients [m] at the contact points, of the shape of `coefficients`.

        From the contact condition (Eq. 14), ``w_R = Z e^{i(k+n/N) beta0 a_l} - g P - P/k_H``; the mean is
        `mean_rail_displacement` (Eq. 19).
        """
        K = self.harmonics
        b0 = 2.0 * math.pi / self.sleeper_spacing
        kk = np.arange(-K, K + 1)
        N = self.period_bays
        out = np.zeros_like(self.coefficients)
        g = self.wheel_displacement()
        for l, w in enumerate(self.wheels):
            for n in range(N):
                z = self.roughness_coefficients[n] * np.exp(1j * (kk + n / N) * b0 * w.position)
                out[n, l] = z - g[n, l] - self.coefficients[n, l] / w.contact_stiffness
        out[0, :, K] = self.mean_rail_displacement
        return out

    # -- equivalent roughness (Eqs. 33-34) ------------------------------------
    def equivalent_roughness(self, wheel: int = 0) -> tuple[np.ndarray, np.ndarray]:
        """Roughness equivalent to the moving-axle-load excitation at `wheel` (Eq. 33).

        Parameters
        ----------
        wheel : int (wheel index, 0-based)

        Returns
        -------
        orders, Z : numpy.ndarray
            ``k = 1..K`` (wavelength ``L/k``), and the complex ``Z^l_{0k}`` [m], positive upwards.
        """
        l = self._wheel_index(wheel)
        return self.equivalent_orders.copy(), self.equivalent_coefficients[l].copy()

    def equivalent_roughness_levels(self, wheel: int = 0) -> tuple[np.ndarray, np.ndarray]:
        """Levels of the equivalent roughness (Eq. 33) at its wavelengths ``L/k``.

        Parameters
        ----------
        wheel : int (wheel index, 0-based)

        Returns
        -------
        wavelength_m, level_db : numpy.ndarray
            ``L/k`` [m] (long to short), and ``20 log10(sqrt(2) |Z| / 1 um)`` [dB re 1 um] (-inf where Z = 0).
        """
        k, z = self.equivalent_roughness(wheel)
        lam = self.sleeper_spacing / k
        return lam, np.asarray(level_db(2.0 * np.abs(z) ** 2, REFERENCE_ROUGHNESS))

    # -- validity -------------------------------------------------------------
    def convergence(self, reduced: int | None = None) -> dict[str, Any]:
        """Truncation check made at solve time: change of the dynamic force when ``K`` is reduced to ``K_r``.

        Per wheel, the RMS change of the components ``|k| <= K_r`` relative to the RMS dynamic force; an
        `InputError` if the result was solved without the check.

        Parameters
        ----------
        reduced : int, optional
            ``K_r``, that of the stored check (others: `fourail.solver.InteractionSolver.truncation_checks`).

        Returns
        -------
        dict
            ``reduced_harmonics``, ``relative_change`` (per wheel) and ``max_relative_change``.
        """
        if self.truncation is None:
            raise InputError("this result was solved without the truncation check (check_truncation=False or K = 1)")
        if reduced is not None and int(reduced) != self.truncation["reduced_harmonics"]:
            raise InputError(
                f"the stored truncation check is for K = {self.truncation['reduced_harmonics']}, not {reduced}; "
                "use InteractionSolver.truncation_checks for another one"
            )
        return {k: (list(v) if isinstance(v, list) else v) for k, v in self.truncation.items()}

    def _surely_in_contact(self, wheel: int) -> bool:
        """True when ``W_l - sum |P|`` over the dynamic components is > 0: spares the sampled `force_extremes`."""
        if not self.axle_load:
            return False
        P = self.coefficients[:, wheel, :]
        static = float(np.real(P[0, self.harmonics]))
        dynamic = float(np.sum(np.abs(P))) - abs(static)
        return static - dynamic > 0.0

    def warnings(self, *, convergence_tol: float = 0.01) -> list[str]:
        """Where the linear periodic model is not valid or not converged.

        Parameters
        ----------
        convergence_tol : float
            Largest relative change of the truncation check accepted (checked for ``K >= 5``).

        Returns
        -------
        list of WarningMessage
            Those of the case (`inputs`), then contact loss, truncation, a failed existence check, then `notes`.
        """
        out = [] if self.inputs is None else [warning_message(m) for m in self.inputs.notes]
        for l, w in enumerate(self.wheels):
            if self._surely_in_contact(l):
                continue
            pmin, _ = self.force_extremes(l)
            if pmin <= 0:
                out.append(WarningMessage(
                    f"wheel {l} (a = {w.position:g} m): minimum contact force {pmin:.4g} N <= 0: "
                    "loss of contact, the linear model is not valid", ContactLossWarning))
        if self.harmonics >= 5 and self.truncation is not None:
            conv = self.truncation
            if conv["max_relative_change"] > convergence_tol:
                l = int(np.argmax(conv["relative_change"]))
                out.append(WarningMessage(
                    f"not converged in K: the dynamic force changes by "
                    f"{100 * conv['max_relative_change']:.2g}% (RMS) from K = {conv['reduced_harmonics']} "
                    f"to K = {self.harmonics}{dynamic_size(self, l)}; raise solver.harmonics", TruncationWarning))
        if self.existence is not None and not self.existence.passed:
            out.append(WarningMessage(
                f"existence/uniqueness check (Eq. 32): coefficient matrix ill-conditioned "
                f"(condition number {self.existence.worst_condition_number:.3g}); the periodic solution may not "
                "be unique", ExistenceWarning))
        out.extend(m for m in (warning_message(m) for m in self.notes) if m not in out)
        return out

    def to_dict(self) -> dict[str, Any]:
        """JSON-ready summary, the schema of ``fourail run --json`` (never solves).

        Keys ``speed_m_s``, ``period_bays``, ``harmonics``, ``wheels`` (position, static load, force extremes and
        components ``2|P|`` of each), ``warnings``, and ``existence`` and ``timing_s`` when known.
        """
        wheels = []
        for l, w in enumerate(self.wheels):
            pmin, pmax = self.force_extremes(l)
            wheels.append({
                "wheel": l,
                "position_m": w.position,
                "static_load_n": w.static_load,
                "min_force_n": pmin,
                "max_force_n": pmax,
                "components": [c.to_dict() for c in self.components(l)],
            })
        doc = {
            "speed_m_s": self.speed,
            "period_bays": self.period_bays,
            **({"supercell_bays": self.supercell_bays, "period_unit": "super-cell"} if self.supercell_bays > 1
               else {}),
            "harmonics": self.harmonics,
            "wheels": wheels,
            "warnings": warnings_json(self.warnings()),
        }
        if self.existence is not None:
            doc["existence"] = self.existence.to_dict()
        if self.timing_s:
            doc["timing_s"] = dict(self.timing_s)
        return jsonable(doc)

    def to_json(self, **kwargs: Any) -> str:
        """`to_dict` as indented JSON text.

        Parameters
        ----------
        **kwargs : Passed to `to_dict`.

        Returns
        -------
        str
        """
        return json.dumps(self.to_dict(**kwargs), indent=2)

    def table(self, name: str = "spectrum", **options: Any) -> list[Column]:
        """The columns of one of the result's tables.

        Parameters
        ----------
        name : {"spectrum", "history", "equivalent_roughness"}
            ``spectrum``: every wheel's components at ``f >= 0`` (amplitude, phase, real and imaginary part);
            ``history``: the force against position ``x_m``; ``equivalent_roughness``: Eq. (33).
        **options
            For ``history``: ``bays`` (default 1) and ``samples_per_bay`` (200).

        Returns
        -------
        list of fourail.export.Column
        """
        return table_columns(self, name, **options)

    def to_csv(self, path: str | os.PathLike, table: str = "spectrum", **options: Any) -> Path:
        """Write one table as CSV with the self-describing header of `fourail.export`.

        Parameters
        ----------
        path : path-like (the file to write)
        table, **options : As ``name`` and ``**options`` of `table`.

        Returns
        -------
        Path
        """
        title, notes = TABLES[table] if table in TABLES else (None, ())
        cols = self.table(table, **options)
        source = (f"fourail Fourier-series solution, {len(self.wheels)} wheel(s), {self.speed:g} m/s, "
                  f"N = {self.period_bays}, K = {self.harmonics}"
                  + (f", super-cell of {self.supercell_bays} bays ({self.sleeper_spacing:g} m): N and K in "
                     "super-cells" if self.supercell_bays > 1 else ""))
        return write_csv(path, cols, title=title, source=source, notes=notes)

    def plot(self, ax: Any = None, kind: str = "spectrum", **kwargs: Any) -> Any:
        """Draw the result with `fourail.plotting`.

        Parameters
        ----------
        ax : matplotlib Axes, optional (default: a new figure)
        kind : {"spectrum", "history", "equivalent_roughness"}
            `fourail.plotting.plot_force_spectrum`, `plot_position_history` or `plot_equivalent_roughness`.
        **kwargs : Passed to the plot function.

        Returns
        -------
        matplotlib.axes.Axes
        """
        from .. import plotting

        funcs = {"spectrum": plotting.plot_force_spectrum, "history": plotting.plot_position_history,
                 "equivalent_roughness": plotting.plot_equivalent_roughness}
        if kind not in funcs:
            raise InputError(f"plot kind must be one of {', '.join(funcs)}, got {kind!r}")
        return funcs[kind](self, ax=ax, **kwargs)

    def text(self, listed: int = 8) -> str:
        """The table ``fourail run`` prints: per wheel the force extremes and the largest components.

        Parameters
        ----------
        listed : int
            Components listed per wheel (the largest).

        Returns
        -------
        str
        """
        lines = [self.inputs.title] if self.inputs is not None and self.inputs.title else []
        S = self.supercell_bays
        if S > 1:
            lines.append(
                f"speed {self.speed:g} m/s, super-cell ({S} bays, {self.sleeper_spacing:g} m) passing frequency "
                f"{self.sleeper_passing_frequency:.4g} Hz, roughness period N = {self.period_bays} super-cell(s), "
                f"K = {self.harmonics} harmonics of it")
        else:
            lines.append(
                f"speed {self.speed:g} m/s, sleeper-passing frequency {self.sleeper_passing_frequency:.4g} Hz, "
                f"roughness period N = {self.period_bays} bays, K = {self.harmonics}")
        if self.existence is not None:
            lines.append(self.existence.describe())
        for l, w in enumerate(self.wheels):
            pmin, pmax = self.force_extremes(l)
            lines += ["", f"wheel {l}: position {w.position:g} m, static load {w.static_load:.6g} N",
                      f"  force min {pmin:.6g} N, max {pmax:.6g} N"]
            every = self.components(l)
            comps = sorted(sorted(every, key=lambda c: -c.amplitude_n)[:listed], key=lambda c: c.frequency_hz)
            shown = f"the {len(comps)} largest of {len(every)}" if len(comps) < len(every) else f"all {len(every)}"
            lines.append(f"  {shown} components (single-sided amplitude 2|P|); all in spectrum.csv (--out) or --json")
            lines.append(f"  {'frequency [Hz]':>15} {'amplitude [N]':>14} {'% of static':>12} {'phase [rad]':>12}")
            lines += [f"  {c.frequency_hz:15.4f} {c.amplitude_n:14.6g} {100 * c.amplitude_n / w.static_load:12.4f} "
                      f"{c.phase_rad:12.4f}" for c in comps]
        n = len(self.warnings())
        if n:
            lines += ["", f"{n} warning{'s' if n > 1 else ''} (printed on standard error)"]
        return "\n".join(lines)

    def _write_files(self, folder: Path, wanted: Callable[[str], bool]) -> None:
        """The result's JSON, its three tables (history over the roughness period) and their figures."""
        write_json(folder / "result.json", self.to_dict())
        self.to_csv(folder / "spectrum.csv", "spectrum")
        self.to_csv(folder / "history.csv", "history", bays=self.period_bays)
        self.to_csv(folder / "equivalent_roughness.csv", "equivalent_roughness")
        from .. import plotting

        title = (self.inputs.title if self.inputs else "") or None
        history = {"bays": self.period_bays, "panels": len(self.wheels) > 1}  # a panel per wheel: each readable
        for name, kind, options in (("force_spectrum.png", "spectrum", {}),
                                    ("position_history.png", "history", history),
                                    ("equivalent_roughness.png", "equivalent_roughness", {})):
            if wanted(name):
                plotting.save(self.plot(kind=kind, title=title, **options), folder / name)


_CONVENTIONS = (
    "conventions: SI units; time factor exp(+i omega t); compressive wheel/rail force positive; "
    "t = 0 when the wheel is at its initial position",
)

#: title and notes of each table
TABLES: dict[str, tuple[str, tuple[str, ...]]] = {
    "spectrum": ("wheel/rail force spectrum (Fourier-series solution)",
                 _CONVENTIONS + (
                     "P(t) = sum over all f (negative f included) of P~ exp(i 2 pi f t): real_n, imag_n are "
                     "the two-sided coefficient P~ at f (the one at -f is its conjugate);",
                     "amplitude_n = 2|P~| is the single-sided amplitude for f > 0 (P(t) = W + sum_f>0 "
                     "amplitude_n cos(2 pi f t + phase_rad)), and W for f = 0",
                     "wheels numbered from 0 in the order of [[wheels]] (the library's wheel index)")),
    "history": ("wheel/rail force against the position of the wheel along the track", _CONVENTIONS
                + ("sleepers at x = jL, x = 0 on a sleeper",)),
    "equivalent_roughness": ("roughness equivalent to the moving axle load (paper Eq. 33)",
                             ("roughness positive upwards; level_db = 20 log10(sqrt(2)|Z| / 1 um)",)),
}


def _spectrum(result: InteractionResult) -> list[Column]:
    cols: dict[str, list] = {k: [] for k in ("wheel", "position_m", "frequency_hz", "amplitude_n", "phase_rad",
                                            "real_n", "imag_n")}
    f = result.frequencies().ravel()
    o = np.argsort(f, kind="stable")
    amps = result.amplitudes()
    for l, w in enumerate(result.wheels):
        P = result.coefficients[:, l, :].ravel()
        for fi, Pi, amp in zip(f[o], P[o], amps[:, l, :].ravel()[o]):
            if fi < 0:
                continue
            for name, v in zip(cols, (l, w.position, float(fi), float(amp), float(np.angle(Pi)),
                                      float(Pi.real), float(Pi.imag))):
                cols[name].append(v)
    meta = {
        "wheel": ("-", "wheel index (0-based, order of [[wheels]])"),
        "position_m": ("m", "initial position a_l of the wheel"),
        "frequency_hz": ("Hz", "frequency f = (k + n/N) c/L >= 0"),
        "amplitude_n": ("N", "single-sided amplitude 2|P~| for f > 0 (|P~| = W at f = 0)"),
        "phase_rad": ("rad", "phase angle(P~)"),
        "real_n": ("N", "real part of the two-sided coefficient P~ at +f (not halved, not doubled)"),
        "imag_n": ("N", "imaginary part of the two-sided coefficient P~ at +f"),
    }
    return [Column(k, v, *meta[k]) for k, v in cols.items()]


def _history(result: InteractionResult, bays: int = 1, samples_per_bay: int = 200) -> list[Column]:
    if not isinstance(bays, (int, np.integer)) or bays < 1:
        raise InputError(f"history bays must be an integer >= 1, got {bays!r}")
    if not isinstance(samples_per_bay, (int, np.integer)) or samples_per_bay < 1:
        raise InputError(f"history samples_per_bay must be an integer >= 1, got {samples_per_bay!r}")
    from ..resources import check_memory, estimate_table

    L = result.sleeper_spacing
    rows = bays * samples_per_bay + 1
    check_memory(f"the force history table ({bays} bays x {samples_per_bay} samples, {rows} rows)",
                 estimate_table(rows, 1 + len(result.wheels)),
                 "ask for fewer bays or samples per bay (fourail run --out writes one roughness period: lower "
                 "roughness.period_bays or max_period_bays)")
    x = np.arange(rows) * L / samples_per_bay
    cols = [Column("x_m", [float(v) for v in x], "m", "position of the wheel along the track")]
    for l in range(len(result.wheels)):
        p = result.position_history(x, l)
        cols.append(Column(f"force_wheel{l}_n", [float(v) for v in p], "N",
                           f"compressive force of wheel {l} (0-based) at x"))
    return cols


def _equivalent(result: InteractionResult) -> list[Column]:
    rows: list[tuple] = []
    for l in range(len(result.wheels)):
        k, z = result.equivalent_roughness(l)
        lam, lev = result.equivalent_roughness_levels(l)
        rows.extend((l, int(ki), float(li), float(vi), float(zi.real), float(zi.imag))
                    for ki, zi, li, vi in zip(k, z, lam, lev))
    names = [("wheel", "-", "wheel index (0-based, order of [[wheels]])"), ("order", "-", "order k (wavelength L/k)"),
             ("wavelength_m", "m", "wavelength L/k"), ("level_db", "dB re 1 um", "20 log10(sqrt(2)|Z| / 1 um)"),
             ("real_m", "m", "real part of Z_0k"), ("imag_m", "m", "imaginary part of Z_0k")]
    return [Column(n, [r[i] for r in rows], u, d) for i, (n, u, d) in enumerate(names)]


def table_columns(result: InteractionResult, name: str, **options: Any) -> list[Column]:
    """The columns of table `name` of `result`.

    Parameters
    ----------
    result : InteractionResult (the solved case)
    name, **options : As `InteractionResult.table`.

    Returns
    -------
    list of fourail.export.Column
    """
    if name == "spectrum":
        return _spectrum(result, **options)
    if name == "history":
        return _history(result, **options)
    if name == "equivalent_roughness":
        return _equivalent(result, **options)
    raise InputError(f"table must be one of {', '.join(TABLES)}, got {name!r}")
