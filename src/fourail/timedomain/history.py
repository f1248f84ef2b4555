"""Result of a time-domain run: histories per wheel and their force harmonics.

``t = 0`` is the instant at which wheel ``l`` is at its ``position`` ``a_l``
(``x_l(t) = a_l + c t``); the run starts at negative time (lead-in) and the
analysis window is ``0 <= t <= t_end``.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Callable, Sequence

import numpy as np

from ..lines import single_sided
from ..outputs import Inputs, Outputs, write_json
from ..errors import InputError
from ..validation import check_integer
from .leadin import LeadIn

__all__ = ["ForceComponent", "TimeDomainResult", "Simulation"]


@dataclass(frozen=True)
class ForceComponent:
    """One harmonic of a wheel/rail force ``P(t) = sum_{+-omega} P~ exp(i omega t)``.

    Attributes
    ----------
    frequency_hz : float
        Frequency ``f`` [Hz].
    amplitude : complex
        Complex amplitude ``P~`` [N] (time origin: wheel at its ``position``).
    amplitude_n : float
        Single-sided amplitude ``2 |P~|`` [N] (``|P~|`` for the mean): the
        component is ``2 |P~| cos(2 pi f t + angle(P~))``.
    phase_rad : float
        ``angle(P~)`` [rad].
    """

    frequency_hz: float
    amplitude: complex
    amplitude_n: float
    phase_rad: float

    def to_dict(self) -> dict[str, float]:
        """``{"frequency_hz", "amplitude_n", "phase_rad"}`` (the JSON component format)."""
        return {"frequency_hz": self.frequency_hz, "amplitude_n": self.amplitude_n, "phase_rad": self.phase_rad}


def fourier_coefficients(t: np.ndarray, y: np.ndarray, f1: float, orders: np.ndarray, periods: int) -> np.ndarray:
    """Two-sided coefficients ``(1/T) int_0^T y exp(-i 2 pi m f1 t) dt``, ``T = periods / f1``, from ``t[0]``.

    Rectangle rule when ``T`` is a whole number of steps (exact for the
    trigonometric interpolant), else trapezoidal with the last partial step
    interpolated. A harmonic of amplitude ``A`` gives ``A/2`` at ``+m`` and ``-m``.

    Parameters
    ----------
    t, y : numpy.ndarray
        Uniform sample times [s] and samples (any unit, last axis along ``t``).
    f1 : float
        Fundamental frequency [Hz].
    orders : numpy.ndarray of int
    periods : int

    Returns
    -------
    numpy.ndarray
    """
    dt = t[1] - t[0]
    T = periods / f1
    nsteps = T / dt
    t0 = t[0]
    if abs(nsteps - round(nsteps)) < 1e-6 * max(1.0, nsteps):
        n = int(round(nsteps))
        tt, yy = t[:n], y[:n]
        w = np.full(n, dt)
    else:
        n = int(math.floor(nsteps))
        frac = nsteps - n
        y_end = y[n] + frac * (y[n + 1] - y[n])
        tt = np.append(t[: n + 1], t0 + T)
        yy = np.append(y[: n + 1], y_end)
        w = np.full(n + 2, dt)
        w[0] = w[n] = 0.5 * dt
        w[n] = 0.5 * dt + 0.5 * frac * dt
        w[n + 1] = 0.5 * frac * dt
    phase = np.exp(-2j * math.pi * f1 * np.multiply.outer(orders, tt))
    return phase @ (w * yy) / T


@dataclass(frozen=True, eq=False)
class TimeDomainResult:
    """Histories of a time-domain run (``M`` wheels, ``n`` instants).

    Attributes
    ----------
    time : numpy.ndarray, shape (n,)
        Time [s]; ``t = 0`` when every wheel is at its ``position``.
    positions, contact_force : numpy.ndarray, shape (M, n)
        Wheel positions ``a_l + c t`` [m] and compressive contact forces [N].
    wheel_displacement, rail_displacement : numpy.ndarray, shape (M, n)
        Wheel displacement [m, up; 0 where the undeformed wheel touches the
        undeformed smooth rail] and rail displacement under it [m, down; with
        the element flexibility].
    roughness : numpy.ndarray, shape (M, n)
        Roughness under each wheel as applied [m, up] (faded in).
    wheels : tuple of Wheel
    speed : float
        ``c`` [m/s].
    contact : str
        ``"linear"`` or ``"hertz"``.
    fundamental_frequency : float or None
        Frequency [Hz] whose whole periods fill the analysis window.
    periods, window_start, dofs : int
        Those periods in the window, index of ``t = 0``, DOFs of the model.
    time_step, runtime_s : float
        Fine time step and wall-clock time of the stepping [s].
    model_extent : tuple of float
        ``(x_left, x_right)`` of the model rail [m].
    warnings : list of str
    layer_entrance_displacement : numpy.ndarray, shape (2, n)
        Rail displacement [m, down] at the rear and the front layer entrance.
    mesh_frequency : float or None
        Element-passing frequency ``c elements_per_bay / L`` [Hz]: the mesh
        couples a component at ``f`` to ``f - mesh_frequency`` (with 10
        elements the 8th harmonic at 80 m/s is 60 % off); keep the analysed
        frequencies below half of it.
    energy : numpy.ndarray or None, shape (n,)
        Total mechanical energy [J] (with the loads' potential ``W w_W``).
    field : dict or None
        With ``settings.record_field_from``: ``time`` (n,) [s], ``shift`` (n,)
        bays, ``rail_w`` (n, nodes), ``sleeper_w``, ``sleeper_v`` (n, sleepers)
        [m, m/s, down]; node ``i`` at ``rail_x0[i] + shift L``, sleeper ``i``
        at ``sleeper_x0[i] + shift L`` (with bays of their own lengths: plus the length of ``shift`` bays,
        ``shift / S`` super-cells, `TrackModel.shift_length`).
    lead_in : LeadIn or None
        How long the lead-in was and whether it converged.
    """

    time: np.ndarray
    positions: np.ndarray
    contact_force: np.ndarray
    wheel_displacement: np.ndarray
    rail_displacement: np.ndarray
    roughness: np.ndarray
    wheels: tuple
    speed: float
    contact: str
    fundamental_frequency: float | None
    periods: int
    window_start: int
    time_step: float
    dofs: int
    model_extent: tuple
    runtime_s: float
    warnings: list = field(default_factory=list)
    layer_entrance_displacement: np.ndarray | None = None
    energy: np.ndarray | None = None
    mesh_frequency: float | None = None
    field: dict | None = None
    lead_in: LeadIn | None = None

    # -- selection --------------------------------------------------------
    @property
    def window(self) -> slice:
        """Slice of the analysis window ``t >= 0`` in the histories."""
        return slice(self.window_start, None)

    def _wheel_indices(self, wheel: int | None) -> list[int]:
        m = len(self.wheels)
        if wheel is None:
            return list(range(m))
        if not isinstance(wheel, (int, np.integer)) or not -m <= wheel < m:
            raise InputError(f"wheel must be an index in 0..{m - 1}, got {wheel!r}")
        return [int(wheel) % m]

    # -- derived quantities ------------------------------------------------
    def harmonics(
        self,
        fundamental_frequency: float | None = None,
        n_harmonics: int = 8,
        *,
        wheel: int | None = None,
        include_mean: bool = False,
        periods: int | None = None,
    ) -> list[list[ForceComponent]]:
        """Force harmonics ``result[l][k]`` per wheel from whole periods of the window.

        Components above half the `mesh_frequency` carry a mesh artefact.

        Parameters
        ----------
        fundamental_frequency : float, optional
            ``f1`` [Hz], e.g. ``c / (N L)``; defaults to the run's.
        n_harmonics : int
            Components at ``f1, 2 f1, ..., n_harmonics f1``.
        wheel : int, optional
            Only this wheel (still a one-element list).
        include_mean : bool
            Also the mean force (``f = 0``), first.
        periods : int, optional
            Periods used from ``t = 0``; default all whole periods in the window.

        Returns
        -------
        list of list of ForceComponent
        """
        f1 = self.fundamental_frequency if fundamental_frequency is None else fundamental_frequency
        if f1 is None or not (isinstance(f1, (int, float)) and math.isfinite(f1) and f1 > 0):
            raise InputError(f"fundamental_frequency must be a finite number > 0 Hz, got {f1!r}")
        n_harmonics = check_integer("n_harmonics", n_harmonics, 0)
        t = self.time[self.window]
        available = int(math.floor((t[-1] - t[0]) * f1 * (1 + 1e-9)))
        if periods is None:
            periods = available
        if not isinstance(periods, int) or not 1 <= periods <= max(available, 0):
            raise InputError(
                f"periods must be an integer in 1..{available} (whole periods of {f1:g} Hz "
                f"in the {t[-1] - t[0]:g} s analysis window), got {periods!r}"
            )
        orders = np.arange(0 if include_mean else 1, n_harmonics + 1)
        out = []
        for l in self._wheel_indices(wheel):
            coef = fourier_coefficients(t, self.contact_force[l, self.window], f1, orders, periods)
            comps = []
            amps = single_sided(np.asarray(coef), orders)
            for m, p, amp in zip(orders, coef, amps):
                comps.append(ForceComponent(float(m * f1), complex(p), float(amp), float(np.angle(p))))
            out.append(comps)
        return out

    def steady_state_change(self, fundamental_frequency: float | None = None, n_harmonics: int = 8) -> float:
        """Largest change of the harmonics between the two halves of the window, relative to the largest.

        The harmonics over the first and the last ``floor(n/2)`` of the ``n >= 2``
        whole periods, maximised over the wheels: the start-up transient left.

        Parameters
        ----------
        fundamental_frequency, n_harmonics : As `harmonics`.

        Returns
        -------
        float
        """
        f1 = self.fundamental_frequency if fundamental_frequency is None else fundamental_frequency
        if f1 is None:
            raise InputError("steady_state_change needs a fundamental frequency")
        t = self.time[self.window]
        n = int(math.floor((t[-1] - t[0]) * f1 * (1 + 1e-9)))
        if n < 2:
            raise InputError("steady_state_change needs at least two periods in the analysis window")
        half = n // 2
        orders = np.arange(1, n_harmonics + 1)
        k_last = int(round((n - half) / (f1 * self.time_step)))
        worst = 0.0
        for l in range(len(self.wheels)):
            y = self.contact_force[l, self.window]
            first = fourier_coefficients(t, y, f1, orders, half)
            last = fourier_coefficients(t[k_last:], y[k_last:], f1, orders, half)
            last = last * np.exp(2j * math.pi * f1 * orders * t[k_last])  # back to the time origin
            scale = max(np.max(np.abs(first)), np.max(np.abs(last)), 1e-300)
            worst = max(worst, float(np.max(np.abs(last - first)) / scale))
        return worst

    def force_range(self, wheel: int) -> tuple[float, float]:
        """``(min, max)`` contact force [N] of wheel `wheel` in the analysis window.

        Parameters
        ----------
        wheel : int

        Returns
        -------
        (float, float)
        """
        (l,) = self._wheel_indices(wheel)
        p = self.contact_force[l, self.window]
        return float(p.min()), float(p.max())

    def loss_of_contact(self, wheel: int) -> float:
        """Fraction of the analysis window in which wheel `wheel` has lost contact (``P = 0``).

        Parameters
        ----------
        wheel : int

        Returns
        -------
        float
        """
        (l,) = self._wheel_indices(wheel)
        return float(np.mean(self.contact_force[l, self.window] <= 0.0))

    def position_history(self, wheel: int) -> tuple[np.ndarray, np.ndarray]:
        """Position [m] and compressive contact force [N] of wheel `wheel` over the analysis window.

        Parameters
        ----------
        wheel : int

        Returns
        -------
        (numpy.ndarray, numpy.ndarray)
        """
        (l,) = self._wheel_indices(wheel)
        return self.positions[l, self.window], self.contact_force[l, self.window]

    # -- export -------------------------------------------------------------
    def __repr__(self) -> str:
        f1 = "none" if self.fundamental_frequency is None else f"{self.fundamental_frequency:.6g} Hz"
        li = self.lead_in
        lead = "" if li is None else (f"lead-in {li.time_s:.3g} s" + (" (converged), " if li.automatic and li.converged
                                                                      else " (not converged), " if li.automatic
                                                                      else ", "))
        return (
            f"TimeDomainResult({len(self.wheels)} wheel(s), {self.speed:g} m/s, {self.contact} contact, "
            f"f1 = {f1}, {self.periods} period(s), {self.time.size - 1} steps, fine step {self.time_step:.4g} s, "
            f"{self.dofs} DOFs, {lead}{len(self.warnings)} warning(s))"
        )

    def to_dict(self, n_harmonics: int = 8, fundamental_frequency: float | None = None) -> dict[str, Any]:
        """JSON-ready summary in the ``fourail simulate --json`` format.

        ``speed_m_s``, ``contact``, ``fundamental_frequency_hz``, ``time_step_s``,
        ``dofs``, ``runtime_s``, ``lead_in``, ``wheels`` (position, static load,
        force range [N], loss-of-contact fraction, components ``2|P~|`` [N] and
        phase [rad]) and ``warnings``.

        Parameters
        ----------
        n_harmonics, fundamental_frequency : As `harmonics`.

        Returns
        -------
        dict
        """
        comps = self.harmonics(fundamental_frequency, n_harmonics) if self.speed > 0 else [[] for _ in self.wheels]
        warnings = list(self.warnings)
        f_top = max((c.frequency_hz for cs in comps for c in cs), default=0.0)
        if self.mesh_frequency and f_top > 0.5 * self.mesh_frequency * (1 + 1e-9):
            warnings.append(
                f"harmonics up to {f_top:.4g} Hz exceed half the element-passing frequency "
                f"{self.mesh_frequency:.4g} Hz, where the mesh couples components to spurious ones; "
                "use more elements per bay"
            )
        wheels = []
        for l, w in enumerate(self.wheels):
            lo, hi = self.force_range(l)
            wheels.append(
                {
                    "position_m": w.position,
                    "static_load_n": w.static_load,
                    "min_force_n": lo,
                    "max_force_n": hi,
                    "loss_of_contact_fraction": self.loss_of_contact(l),
                    "components": [c.to_dict() for c in comps[l]],
                }
            )
        return {
            "speed_m_s": self.speed,
            "contact": self.contact,
            "fundamental_frequency_hz": self.fundamental_frequency,
            "time_step_s": self.time_step,
            "dofs": self.dofs,
            "runtime_s": self.runtime_s,
            "lead_in": None if self.lead_in is None else self.lead_in.to_dict(),
            "wheels": wheels,
            "warnings": warnings,
        }

    def to_csv(self, path: str | Path, window_only: bool = True) -> Path:
        """Write the histories as a CSV table (`fourail.export.write_csv`) and return its path.

        Parameters
        ----------
        path : str or Path
        window_only : bool
            Only the analysis window ``t >= 0``, or the whole run.

        Returns
        -------
        Path
        """
        from ..export import Column, write_csv

        sl = self.window if window_only else slice(None)
        columns = [Column("time_s", self.time[sl].tolist(), "s", "time; t = 0 when every wheel is at its position")]
        for l in range(len(self.wheels)):
            n = l
            columns += [
                Column(f"x{n}_m", self.positions[l, sl].tolist(), "m", f"position of wheel {n}"),
                Column(f"force{n}_n", self.contact_force[l, sl].tolist(), "N",
                       f"wheel/rail contact force of wheel {n}, compressive positive"),
                Column(f"wheel_disp{n}_m_up", self.wheel_displacement[l, sl].tolist(), "m",
                       f"displacement of wheel {n}, positive upwards"),
                Column(f"rail_disp{n}_m_down", self.rail_displacement[l, sl].tolist(), "m",
                       f"rail displacement under wheel {n}, positive downwards"),
                Column(f"roughness{n}_m_up", self.roughness[l, sl].tolist(), "m",
                       f"roughness under wheel {n} as applied (faded in during the lead-in), positive upwards"),
            ]
        return write_csv(path, columns, title="Time-domain histories (fourail.timedomain)", source=repr(self),
                         notes=[f"warning: {w}" for w in self.warnings])

    def plot(self, ax: Any = None, wheels: Sequence[int] | None = None, *, label: str | None = None,
             **kwargs: Any) -> Any:
        """Contact force against wheel position over the analysis window.

        Parameters
        ----------
        ax : matplotlib Axes, optional
            A new figure when None.
        wheels : sequence of int, optional
            Wheels to draw; default all.
        label : str, optional
            Name of this run in the legend (to tell runs on one Axes apart).
        **kwargs
            Passed to `fourail.plotting.timedomain.plot_contact_force`.

        Returns
        -------
        matplotlib Axes
        """
        from ..plotting.timedomain import plot_contact_force

        idx = range(len(self.wheels)) if wheels is None else [self._wheel_indices(w)[0] for w in wheels]
        curves = [self.position_history(l) for l in idx]
        names = [f"wheel {l} (a = {self.wheels[l].position:g} m)" for l in idx]
        if label:
            names = [f"{label}, {n}" for n in names] if len(self.wheels) > 1 else [label]
        kwargs.setdefault("labels", names)
        kwargs.setdefault("speed", self.speed)
        kwargs.setdefault("what", f"Wheel/rail contact force, time-domain model, {self.speed:g} m/s")
        return plot_contact_force([x for x, _ in curves], [p for _, p in curves], ax=ax, **kwargs)


@dataclass(frozen=True, eq=False)
class Simulation(Outputs):
    """A case run by the time-domain model (``fourail simulate``; `fourail.simulate`).

    Attributes
    ----------
    result : TimeDomainResult
    harmonics : int
        Harmonics of the fundamental reported (`to_dict`).
    damping : dict
        ``kind`` (``"viscous"``), ``reference_frequency_hz`` and ``converted``
        (the case's damping was of another kind).
    settings : dict
        Every `fourail.timedomain.TimeDomainSettings` field used.
    sleeper_spacing : float or None
        ``L`` [m] (marks of the figure).
    notes : tuple of WarningMessage
        The damping conversion, the warnings of reading the case.
    inputs : Inputs or None
        The case.
    """

    result: TimeDomainResult
    harmonics: int
    damping: dict
    settings: dict
    sleeper_spacing: float | None = None
    notes: tuple = ()
    inputs: Inputs | None = field(default=None, repr=False)

    FILES = {".json": "timedomain_harmonics.json", ".csv": "timedomain_history.csv", ".png": "contact_force.png"}
    COMMAND = "simulate"

    def __repr__(self) -> str:
        return f"Simulation({self.result!r})"

    @property
    def damping_text(self) -> str:
        """The damping in words."""
        f_ref = f"f_ref = {self.damping['reference_frequency_hz']:g} Hz"
        if self.damping["converted"]:
            return f"{self.damping['from']} damping converted to viscous at {f_ref}"
        return f"viscous damping, {f_ref}"

    def warnings(self) -> list:
        """The damping conversion and the warnings of the run."""
        from ..errors import warning_message

        return list(self.notes) + [warning_message(w) for w in self.result.warnings if w not in self.notes]

    def to_dict(self) -> dict[str, Any]:
        """JSON-ready (`TimeDomainResult.to_dict` with `harmonics`, the wheel index, damping, settings, warnings)."""
        from ..errors import warnings_json

        d = self.result.to_dict(n_harmonics=self.harmonics)
        d["wheels"] = [{"wheel": l, **w} for l, w in enumerate(d["wheels"])]
        d["damping"] = {k: v for k, v in self.damping.items() if k != "from"}
        d["timedomain_settings"] = dict(self.settings)
        d["warnings"] = warnings_json(self.notes) + warnings_json(d["warnings"])
        return d

    def text(self) -> str:
        """The summary ``fourail simulate`` prints: the force range and harmonics of each wheel."""
        r = self.result
        d = self.to_dict()
        lines = [f"speed {r.speed:g} m/s, {r.contact} contact, {self.damping_text}, "
                 f"fundamental {r.fundamental_frequency:.6g} Hz"]
        lines += [f"NOTE: {n}" for n in self.notes if "damping converted" in str(n)]
        for l, w in enumerate(d["wheels"]):
            lines.append(f"wheel {l} at a = {w['position_m']:g} m: W = {w['static_load_n'] / 1e3:g} kN, "
                         f"P = {w['min_force_n'] / 1e3:.4g} .. {w['max_force_n'] / 1e3:.4g} kN")
            lines.append("  frequency [Hz]   amplitude [N]   % of W   phase [rad]")
            lines += [f"  {c['frequency_hz']:14.4f} {c['amplitude_n']:15.2f} "
                      f"{100 * c['amplitude_n'] / w['static_load_n']:8.3f} {c['phase_rad']:13.4f}"
                      for c in w["components"]]
        lines += [f"warning: {m['message']}" for m in d["warnings"]]
        return "\n".join(lines)

    def _write_files(self, folder: Path, wanted: Callable[[str], bool]) -> None:
        from .. import plotting
        from ..plotting.timedomain import plot_contact_force

        r = self.result
        r.to_csv(folder / "timedomain_history.csv")
        write_json(folder / "timedomain_harmonics.json", self.to_dict())
        if wanted("contact_force.png"):
            curves = [r.position_history(l) for l in range(len(r.wheels))]
            labels = [f"wheel {l} (a = {w.position:g} m)" for l, w in enumerate(r.wheels)]
            title = " - ".join(t for t in ((self.inputs.title if self.inputs else ""), self.damping_text) if t)
            ax = plot_contact_force([x for x, _ in curves], [p for _, p in curves], labels,
                                    sleeper_spacing=self.sleeper_spacing, speed=r.speed,
                                    title=title or None,
                                    what=f"Wheel/rail contact force, time-domain model, {r.speed:g} m/s")
            plotting.save(ax, folder / "contact_force.png")
