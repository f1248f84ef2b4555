"""Newmark time stepping of the track with the wheels' contact forces solved implicitly.

Each step advances the track without contact forces (one banded solve),
adds the responses to unit contact forces at the wheels (`influence`) with
the forces as unknowns, and solves for them at the new time level (linear,
or Hertz by Newton's method, wheels coupled by Gauss-Seidel). The rail
displacement at a contact point is read with the shape functions that
distribute the force, plus the clamped-element flexibility (the ``bubble``)
in series with the contact spring.
"""

from __future__ import annotations

import math
import time as _time
from dataclasses import dataclass
from typing import Callable, Sequence

import numpy as np
import scipy.sparse as sp

from ..errors import SimulationError
from .influence import Influence
from .model import BandedSPD, TrackModel
from .settings import TimeDomainSettings

__all__ = ["ContactPath", "History", "Run", "WheelSet", "static_start", "run_steps"]


@dataclass(frozen=True)
class ContactPath:
    """Where each wheel is in the model at every instant.

    Attributes
    ----------
    element, dofs : numpy.ndarray of int
        Element under the wheel ``(M, n)`` and its DOFs ``(M, n, 4)``.
    values : numpy.ndarray, shape (M, n, 4)
        Shape-function values (the consistent load vector of a unit load).
    bubble : numpy.ndarray, shape (M, n)
        Flexibility [m/N] of the clamped element under the load.
    roughness : numpy.ndarray, shape (M, n)
        Roughness [m, upwards] under the wheel as applied (faded in).
    shift : numpy.ndarray of int, shape (n,)
        Whole bays the model has moved on since the start.
    """

    element: np.ndarray
    values: np.ndarray
    dofs: np.ndarray
    bubble: np.ndarray
    roughness: np.ndarray
    shift: np.ndarray


@dataclass(frozen=True)
class WheelSet:
    """The rigid wheels and their contact laws.

    Attributes
    ----------
    mass, load : numpy.ndarray
        Wheel masses ``m_W`` [kg] and static loads ``W`` [N].
    laws : list
        Contact law of each wheel (`LinearLaw` or `HertzLaw`).
    """

    mass: np.ndarray
    load: np.ndarray
    laws: list

    @property
    def count(self) -> int:
        """Number of wheels ``M``."""
        return int(self.mass.size)


@dataclass
class History:
    """Histories recorded during the run (one column per instant).

    Attributes
    ----------
    force, wheel_displacement, rail_displacement : numpy.ndarray, shape (M, n)
        Contact force [N], wheel displacement [m, up], rail displacement under
        the wheel [m, down].
    probe : numpy.ndarray, shape (2, n)
        Rail displacement [m, down] at the entrances of the absorbing layers.
    energy : numpy.ndarray or None, shape (n,)
        Total mechanical energy [J], if recorded.
    field : dict or None
        Lists ``time``, ``shift``, ``rail_w``, ``sleeper_w``, ``sleeper_v``.
    runtime_s : float
        Wall-clock time of the stepping [s].
    """

    force: np.ndarray
    wheel_displacement: np.ndarray
    rail_displacement: np.ndarray
    probe: np.ndarray
    energy: np.ndarray | None
    runtime_s: float = 0.0
    field: dict | None = None


def static_start(
    model: TrackModel, x_model: np.ndarray, load: np.ndarray, speed: float
) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """Static deflection under the wheels, convected at the wheel speed (velocity ``-c du/dx``).

    Parameters
    ----------
    model : TrackModel
    x_model, load : numpy.ndarray, shape (M,)
        Wheel positions in the model [m] and static loads [N].
    speed : float
        ``c`` [m/s].

    Returns
    -------
    u, v : numpy.ndarray
        Displacement [m] and velocity [m/s] of every DOF.
    wc, dwc : numpy.ndarray, shape (M,)
        Rail displacement under each wheel [m, down, with the bubble] and its rate [m/s].
    """
    ks = BandedSPD(model.K)

    def static_state(xq: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        dofs, vals, bub = model.load_vectors(xq)
        f = np.zeros(model.n_dof)
        np.add.at(f, dofs.ravel(), (vals * load[:, None]).ravel())
        u_s = ks.solve(f)
        return u_s, np.einsum("ij,ij->i", vals, u_s[dofs]) + bub * load

    u, wc0 = static_state(x_model)
    if speed > 0:
        eps = 1e-3 * model.h
        u_p, wc_p = static_state(x_model + eps)
        u_m, wc_m = static_state(x_model - eps)
        v = speed * (u_p - u_m) / (2 * eps)
        dwc = speed * (wc_p - wc_m) / (2 * eps)
    else:
        v = np.zeros(model.n_dof)
        dwc = np.zeros(x_model.size)
    return u, v, wc0, dwc


class _Stepper:
    """State of the track and the wheels, advanced one Newmark step at a time."""

    def __init__(self, model: TrackModel, wheels: WheelSet, path: ContactPath, settings: TimeDomainSettings) -> None:
        self.model = model
        self.wheels = wheels
        self.path = path
        self.settings = settings
        self.KC = -sp.hstack([model.K, model.C], format="csr")  # one product -(K u~ + C v~) per step
        n_d = model.n_dof
        arms = model.arms
        # Maxwell arms (causal damping): states S_j, forces A_j S_j, all arms in one product per step
        self.arm_matrix = None if arms is None else sp.hstack(arms.matrices, format="csr")
        self.S = None if arms is None else np.zeros((arms.omega.size, n_d))
        self.pq = np.empty(2 * n_d)
        self.ut, self.vt = self.pq[:n_d], self.pq[n_d:]  # predictors side by side for the product with [K C]
        self.tmp = np.empty(n_d)
        self.dt = math.nan
        self.load_max = float(np.max(wheels.load))

    def start(self, u: np.ndarray, v: np.ndarray, ww: np.ndarray, vw: np.ndarray) -> None:
        """Initial state: track `u`, `v`; wheel displacement `ww` [m, up], velocity `vw`; static forces."""
        self.u, self.v = u, v
        f = self.model.C @ v
        if self.S is not None:  # a slowly convected field: each arm lags by dS/dt + omega S = du/dt, S ~ v/omega
            self.S[:] = v[None, :] / self.model.arms.omega[:, None]
            f += self.arm_matrix @ self.S.ravel()
        self.acc = -BandedSPD(self.model.M).solve(f)
        self.pf = [float(p) for p in self.wheels.load]
        self.ww = [float(q) for q in ww]
        self.vw = [float(q) for q in vw]
        self.aw = [0.0] * self.wheels.count

    def factorise(self, dt: float, elements: np.ndarray) -> None:
        """Factorise the effective matrix for the time step `dt` used over the path `elements`."""
        model = self.model
        self.dt = dt
        self.a0, self.a1 = 4.0 / dt**2, 2.0 / dt
        K = model.K
        if model.arms is not None:
            # S_j(new) = e_j S_j + c_j (u_new - u): the arms add sum_j c_j A_j to the stiffness of the step
            self.arm_e, self.arm_c = model.arms.step(dt)
            K = K + sum(c * A for c, A in zip(self.arm_c, model.arms.matrices))
            self.KC = -sp.hstack([K, model.C], format="csr")
        self.solver = BandedSPD(K + self.a0 * model.M + self.a1 * model.C)
        self.influence = Influence(model, self.solver, self.settings.influence_tolerance, elements)
        self.beta_w = dt * dt / (4.0 * self.wheels.mass)

    def shift(self, bays: int) -> None:
        """Move the state back by `bays` bays (the model follows the wheels)."""
        s = self.model.shift_dofs(bays)
        for arr in (self.u, self.v, self.acc):
            arr[:-s] = arr[s:]
            arr[-s:] = 0.0
        if self.S is not None:
            self.S[:, :-s] = self.S[:, s:]
            self.S[:, -s:] = 0.0

    def free_step(self) -> np.ndarray:
        """Newmark predictors ``u~``, ``v~`` and the step without contact forces, ``u_new - u~``."""
        dt, ut, vt, tmp = self.dt, self.ut, self.vt, self.tmp
        np.multiply(self.v, dt, out=ut)
        ut += self.u
        np.multiply(self.acc, 0.25 * dt * dt, out=tmp)
        ut += tmp
        np.multiply(self.acc, 0.5 * dt, out=vt)
        vt += self.v
        rhs = self.KC @ self.pq
        if self.S is not None:  # the arms' forces at the new level from their states: sum A_j (e_j S_j - c_j u)
            rhs -= self.arm_matrix @ (self.arm_e[:, None] * self.S - self.arm_c[:, None] * self.u[None, :]).ravel()
        return self.solver.solve(rhs)

    def contact_flexibility(self, n1: int, x0: np.ndarray) -> tuple[list, list, list]:
        """``(cols, wfree, flex)``: responses to unit forces, free rail displacement and coupling at the wheels."""
        n_w = self.wheels.count
        elem_dofs, values, element = self.path.dofs, self.path.values, self.path.element
        cols = []
        wfree = [0.0] * n_w
        for l in range(n_w):
            ed = elem_dofs[l, n1]
            vals = values[l, n1]
            cols.append(self.influence.column(element[l, n1], vals))
            wfree[l] = float(vals @ (x0[ed] + self.ut[ed]))
        flex = [[0.0] * n_w for _ in range(n_w)]
        for l in range(n_w):
            ed = elem_dofs[l, n1]
            vals = values[l, n1]
            for j in range(n_w):
                lo, g = cols[j]
                if ed[0] >= lo and ed[3] < lo + g.size:
                    flex[l][j] = float(vals @ g[ed - lo])
        return cols, wfree, flex

    def contact_forces(self, n1: int, wfree: list, flex: list) -> list:
        """Solve the contact forces at instant `n1` (into ``self.pf``); returns the wheel predictors."""
        n_w = self.wheels.count
        dt, ww, vw, aw, pf = self.dt, self.ww, self.vw, self.aw, self.pf
        load, laws, beta_w = self.wheels.load, self.wheels.laws, self.beta_w
        z, bubble = self.path.roughness, self.path.bubble
        h2 = 0.25 * dt * dt
        wpred = [ww[l] + dt * vw[l] + h2 * aw[l] for l in range(n_w)]
        e = [z[l, n1] - wfree[l] - wpred[l] + beta_w[l] * load[l] for l in range(n_w)]
        diag = [flex[l][l] + bubble[l, n1] + beta_w[l] for l in range(n_w)]
        if n_w == 1:
            pf[0] = laws[0].solve(e[0], diag[0])
        else:
            # Gauss-Seidel over wheels (their coupling through the rail within one step is weak)
            for _sweep in range(50):
                change = 0.0
                for l in range(n_w):
                    e_l = e[l] - sum(flex[l][j] * pf[j] for j in range(n_w) if j != l)
                    p_new = laws[l].solve(e_l, diag[l])
                    change = max(change, abs(p_new - pf[l]))
                    pf[l] = p_new
                if change <= 1e-12 * self.load_max:
                    break
        return wpred

    def correct(self, x0: np.ndarray, cols: list, wpred: list) -> None:
        """Add the contact responses to `x0` (= ``u_new - u~``) and update track and wheels."""
        pf = self.pf
        for l in range(self.wheels.count):
            lo, g = cols[l]
            x0[lo : lo + g.size] += g * pf[l]
        # correctors: a_new = 4/dt^2 (u_new - u~), v_new = v~ + dt/2 a_new
        np.multiply(x0, self.a0, out=self.acc)
        np.multiply(x0, self.a1, out=self.v)
        self.v += self.vt
        x0 += self.ut
        if self.S is not None:
            self.S *= self.arm_e[:, None]
            self.S += self.arm_c[:, None] * (x0 - self.u)[None, :]
        self.u = x0
        dt, h2 = self.dt, 0.25 * self.dt * self.dt
        mass, load, ww, vw, aw = self.wheels.mass, self.wheels.load, self.ww, self.vw, self.aw
        for l in range(self.wheels.count):
            aw_new = (pf[l] - load[l]) / mass[l]
            ww[l] = wpred[l] + h2 * aw_new
            vw[l] = vw[l] + 0.5 * dt * (aw[l] + aw_new)
            aw[l] = aw_new

    def energy(self, n: int) -> float:
        """Total mechanical energy [J]: track, wheels, contact springs, element bubbles, loads' potential."""
        e_tot = self.model.energy(self.u, self.v)
        mass, load, laws = self.wheels.mass, self.wheels.load, self.wheels.laws
        bubble = self.path.bubble
        for l in range(self.wheels.count):
            p_l = self.pf[l]
            spring = laws[l].stored_energy(p_l)
            e_tot += 0.5 * mass[l] * self.vw[l] ** 2 + load[l] * self.ww[l] + spring + 0.5 * bubble[l, n] * p_l * p_l
        return e_tot


def _segment_end(t: np.ndarray, n1: int, dt: float) -> int:
    """Last instant of the run of equal steps `dt` that starts at instant `n1`."""
    n_steps = t.size - 1
    seg_end = n1
    while seg_end < n_steps and abs((t[seg_end + 1] - t[seg_end]) - dt) <= 1e-9 * dt:
        seg_end += 1
    return seg_end


def _check_step(stepper: _Stepper, t: np.ndarray, n1: int, energy_limit: float, e_scale: float) -> None:
    """Stop a run whose force is non-finite or whose track energy exceeds the limit."""
    settings = stepper.settings
    if not all(math.isfinite(p) for p in stepper.pf):
        raise SimulationError(f"contact force became non-finite at t = {t[n1]:.6g} s (step {n1})")
    if n1 % settings.check_every == 0 or n1 == t.size - 1:
        energy = stepper.model.energy(stepper.u, stepper.v)
        if not math.isfinite(energy) or energy > energy_limit:
            raise SimulationError(
                f"track energy {energy:.3g} J at t = {t[n1]:.6g} s exceeds {settings.energy_limit:g} times "
                f"the reference {e_scale:.3g} J: the run is unstable (check speed, time step, contact)"
            )


def _record_field(rec: dict, model: TrackModel, stepper: "_Stepper", time: float, bays: int) -> None:
    """Append the rail node displacements and the sleeper states at one instant."""
    rec["time"].append(time)
    rec["shift"].append(bays)
    rec["rail_w"].append(stepper.u[model.w_dof].copy())
    rec["sleeper_w"].append(stepper.u[model.sleeper_dof].copy())
    rec["sleeper_v"].append(stepper.v[model.sleeper_dof].copy())


class Run:
    """A run in progress, advanced segment by segment: the stepper state and the recorded histories.

    Parameters
    ----------
    model, wheels, start, settings, probe_dofs, e_scale : As `run_steps`.
    path : ContactPath
        The wheels' path; only its first instant is used here.
    """

    def __init__(self, model: TrackModel, wheels: WheelSet, path: ContactPath,
                 start: tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray, np.ndarray],
                 settings: TimeDomainSettings, probe_dofs: Sequence[int], e_scale: float) -> None:
        u, v, ww, vw, wc0 = start
        self.model, self.wheels, self.settings = model, wheels, settings
        self.probe_dofs = probe_dofs
        self.e_scale = e_scale
        self.energy_limit = settings.energy_limit * max(e_scale, 1e-300)
        self.stepper = _Stepper(model, wheels, path, settings)
        self.stepper.start(u, v, ww, vw)
        self.chunks: list[tuple] = [(
            wheels.load[:, None].astype(float), np.asarray(ww, dtype=float)[:, None],
            np.asarray(wc0, dtype=float)[:, None], u[probe_dofs][:, None],
            np.array([self.stepper.energy(0)]) if settings.record_energy else None,
        )]
        self.field: dict | None = None
        if settings.record_field_from is not None:
            self.field = {"time": [], "shift": [], "rail_w": [], "sleeper_w": [], "sleeper_v": []}
        self.runtime_s = 0.0

    def advance(self, t: np.ndarray, path: ContactPath, progress: Callable[[float], None] | None = None,
                record_from: float | None = None) -> np.ndarray:
        """Step from the current instant ``t[0]`` through ``t[1:]``: the contact forces [N] ``(M, len(t) - 1)``.

        Parameters
        ----------
        t : numpy.ndarray
            Instants [s], ``t[0]`` the current one (already recorded).
        path : ContactPath
            The wheels' path at `t`; its ``shift`` counts bays from the start.
        progress : callable, optional
            Gets the completed fraction of this segment about every 2 % of it.
        record_from : float, optional
            Record the field (with ``settings.record_field_from``) from this time.

        Returns
        -------
        numpy.ndarray
        """
        stepper, model, wheels = self.stepper, self.model, self.wheels
        stepper.path = path
        n_steps = t.size - 1
        n_w = wheels.count
        force, wdisp, rdisp = (np.empty((n_w, n_steps)) for _ in range(3))
        probe = np.zeros((2, n_steps))
        energy = np.full(n_steps, np.nan) if self.settings.record_energy else None
        bubble, shift = path.bubble, path.shift
        report_every = max(1, n_steps // 50)
        clock = _time.perf_counter()
        for k in range(n_steps):
            n1 = k + 1
            step = t[n1] - t[k]
            if not abs(step - stepper.dt) <= 1e-9 * step:  # new time step: factorise once for this segment
                stepper.factorise(step, path.element[:, n1 : _segment_end(t, n1, step) + 1])
            moved = shift[n1] - shift[k]
            if moved:
                stepper.shift(moved)
            x0 = stepper.free_step()
            cols, wfree, flex = stepper.contact_flexibility(n1, x0)
            wpred = stepper.contact_forces(n1, wfree, flex)
            stepper.correct(x0, cols, wpred)
            pf = stepper.pf
            for l in range(n_w):
                force[l, k] = pf[l]
                wdisp[l, k] = stepper.ww[l]
                rdisp[l, k] = wfree[l] + sum(flex[l][j] * pf[j] for j in range(n_w)) + bubble[l, n1] * pf[l]
            probe[:, k] = stepper.u[self.probe_dofs]
            if self.field is not None and record_from is not None and t[n1] >= record_from:
                _record_field(self.field, model, stepper, float(t[n1]), int(shift[n1]))
            if energy is not None:
                energy[k] = stepper.energy(n1)
            _check_step(stepper, t, n1, self.energy_limit, self.e_scale)
            if progress is not None and (n1 % report_every == 0 or n1 == n_steps):
                progress(n1 / n_steps)
        self.runtime_s += _time.perf_counter() - clock
        self.chunks.append((force, wdisp, rdisp, probe, energy))
        return force

    def history(self) -> History:
        """The histories recorded so far, over every instant stepped through."""
        parts = list(zip(*self.chunks))
        return History(
            force=np.concatenate(parts[0], axis=1), wheel_displacement=np.concatenate(parts[1], axis=1),
            rail_displacement=np.concatenate(parts[2], axis=1), probe=np.concatenate(parts[3], axis=1),
            energy=None if parts[4][0] is None else np.concatenate(parts[4]),
            runtime_s=self.runtime_s, field=self.field,
        )


def run_steps(
    model: TrackModel,
    wheels: WheelSet,
    path: ContactPath,
    t: np.ndarray,
    start: tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray, np.ndarray],
    settings: TimeDomainSettings,
    probe_dofs: Sequence[int],
    e_scale: float,
    progress: Callable[[float], None] | None = None,
) -> History:
    """Step the model through the instants `t` (`SimulationError` for a non-finite force or excess energy).

    Parameters
    ----------
    model : TrackModel
    wheels : WheelSet
    path : ContactPath
    t : numpy.ndarray
        Instants [s].
    start : tuple
        ``(u, v, ww, vw, wc0)`` at ``t[0]``: track displacement and velocity,
        wheel displacement [m, up] and velocity, rail under the wheels [m, down].
    settings : TimeDomainSettings
    probe_dofs : sequence of int
        DOFs recorded (the layer entrances).
    e_scale : float
        Reference energy [J] of the energy guard.
    progress : callable, optional
        Gets the completed fraction about every 2 % of the steps.

    Returns
    -------
    History
    """
    run = Run(model, wheels, path, start, settings, probe_dofs, e_scale)
    run.advance(t, path, progress, settings.record_field_from)
    return run.history()
