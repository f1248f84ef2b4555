"""Time stepping of wheels rolling over the finite-element track.

Method
------
Newmark average-acceleration rule (trapezoidal, unconditionally stable,
no numerical damping) on ``M u'' + C u' + K u = sum_l n_l(t) P_l(t)``, with
``n_l`` the consistent load vector of a unit downward load at the contact
point ``x_l = a_l + c t`` of wheel ``l``, and for each wheel the rigid-mass
equation ``m_W w_W'' = P - W`` (paper Eq. 1c, ``w_W`` upwards).

The effective matrix ``S = K + 4 M / dt^2 + 2 C / dt`` of the track does not
depend on the wheel positions; it is factorised once per time step size
(banded Cholesky, bandwidth 4 with the DOFs numbered node by node). In
each step the track is first advanced without contact forces (one banded
solve), and the response ``S^-1 n_l`` to a unit contact force is added with
the contact forces as unknowns. Because ``S^-1`` decays within a few metres
(faster the smaller ``dt``), ``S^-1 n_l`` is taken from a table computed for one bay and
shifted to the wheel's bay, truncated where it falls below
``influence_tolerance`` relative to its peak. The contact forces then solve
``M`` scalar equations (linear, or Hertz with Newton's method and
Gauss-Seidel coupling between wheels), implicitly at the new time level.

The rail displacement at a contact point is read with the same shape
functions that distribute the force, plus the static flexibility of the
clamped element under the load (the shear kink that cubic interpolation
cannot represent), which acts in series with the contact spring.

The model follows the wheels: when they have rolled one bay the state
vectors are shifted by one bay's DOFs (the track is periodic), the rear bay
is dropped and an undisturbed bay is added ahead. The lead-in is stepped
first with a coarse time step (`lead_in_max_frequency`), then with the fine
one; the analysis window ``t >= 0`` is a whole number of periods of the
fundamental frequency, each a whole number of fine steps.
"""

from __future__ import annotations

import math
import time as _time
from typing import Callable, Sequence

import numpy as np
import scipy.sparse as sp

from ..components.track import Track
from ..validation import InputError, check_nonnegative
from ..components.wheel import Wheel
from .contact import CONTACT_LAWS, make_contact
from .elements import element_bubble_flexibility, shape_functions
from .history import TimeDomainResult
from .model import BandedSPD, TrackModel, check_track
from .profiles import Roughness, roughness_period
from .settings import SimulationError, TimeDomainSettings

__all__ = ["simulate", "build_model"]


def _check_wheels(wheels: Wheel | Sequence[Wheel]) -> tuple[Wheel, ...]:
    if isinstance(wheels, Wheel):
        wheels = (wheels,)
    wheels = tuple(wheels)
    if not wheels or not all(isinstance(w, Wheel) for w in wheels):
        raise InputError("wheels must be a Wheel or a non-empty sequence of Wheel")
    for i, w in enumerate(wheels):
        if w.receptance is not None:
            raise InputError(
                f"wheels[{i}].receptance: the time-domain model represents wheels as rigid masses; "
                "a tabulated receptance is not supported"
            )
    return wheels


def build_model(track: Track, start_positions: np.ndarray, settings: TimeDomainSettings) -> TrackModel:
    """Finite track around the wheels at `start_positions` [m].

    The rail extends `settings.margin_bays` beyond the outermost wheels on
    each side (one more bay ahead, since the model is moved on by whole
    bays), plus the absorbing layers.
    """
    L = track.sleeper_spacing
    nl = settings.absorbing_layer.bays
    first = int(math.floor(float(np.min(start_positions)) / L + 1e-9)) - settings.margin_bays - nl
    last = int(math.ceil(float(np.max(start_positions)) / L - 1e-9)) + 1 + settings.margin_bays + nl
    return TrackModel(
        track,
        first_sleeper=first,
        bays=max(last - first, 2 * nl + 1),
        elements_per_bay=settings.elements_per_bay,
        absorbing_layer=settings.absorbing_layer,
        undamped=settings.undamped,
    )


class _Influence:
    """``S^-1 n`` for a unit load in any element, from a table for one bay shifted by whole bays."""

    def __init__(self, model: TrackModel, solver: BandedSPD, tol: float, elements_needed: np.ndarray) -> None:
        self.model = model
        self.solver = solver
        epb = model.elements_per_bay
        self.epb = epb
        self.dofs_per_bay = 2 * epb + 1
        self.local = False
        if tol <= 0:
            return
        # uniform region: elements and sleepers outside the absorbing layers
        uniform = model.layer_weight == 0.0
        n_el = uniform.size
        ref_bay = model.bays // 2
        e0 = ref_bay * epb
        if not np.all(uniform[e0 : e0 + epb]):
            return
        nodes = np.arange(e0, e0 + epb + 1)
        cols = np.concatenate([model.w_dof[nodes], model.psi_dof[nodes]])
        rhs = np.zeros((model.n_dof, cols.size))
        rhs[cols, np.arange(cols.size)] = 1.0
        g = solver.solve(rhs)
        # how far the columns reach before falling below tol (relative to their peak)
        reach = 0
        for c in range(cols.size):
            mag = np.abs(g[model.w_dof, c]) + np.abs(g[model.psi_dof, c])
            big = np.flatnonzero(mag > tol * mag.max())
            reach = max(reach, int(big.max() - nodes[0]), int(nodes[-1] - big.min()))
        radius = reach + 2
        lo_node = e0 - radius
        hi_node = e0 + epb + radius
        if lo_node < 0 or hi_node >= model.x_nodes.size:
            return
        # the reference bay and every element on the wheels' path must have their window
        # inside the uniform region (outside the absorbing layers)
        el = np.unique(np.append(np.ravel(elements_needed), e0))
        win_lo = el - (e0 - lo_node) - (el % epb)
        win_hi = win_lo + (hi_node - lo_node)
        if win_lo.min() < 0 or win_hi.max() >= n_el:
            return
        uniform_prefix = np.concatenate([[0], np.cumsum(~uniform)])
        if np.any(uniform_prefix[win_hi] - uniform_prefix[win_lo] > 0):
            return
        self.lo_dof = int(model.w_dof[lo_node])
        self.hi_dof = int(model.w_dof[hi_node])  # exclusive: DOFs of nodes lo_node..hi_node-1
        self.ref_bay = ref_bay
        col_index = {int(d): i for i, d in enumerate(cols)}
        self.table = []
        for q in range(epb):
            ed = model.element_dofs[e0 + q]
            gq = g[self.lo_dof : self.hi_dof][:, [col_index[int(d)] for d in ed]]
            self.table.append(np.ascontiguousarray(gq))
        self.local = True

    def column(self, element: int, values: np.ndarray) -> tuple[int, np.ndarray]:
        """``(lo, g)`` with ``S^-1 n = g`` on DOFs ``lo .. lo + len(g) - 1`` (zero elsewhere)."""
        if self.local:
            q = element % self.epb
            shift = (element // self.epb - self.ref_bay) * self.dofs_per_bay
            return self.lo_dof + shift, self.table[q] @ values
        f = np.zeros(self.model.n_dof)
        f[self.model.element_dofs[element]] = values
        return 0, self.solver.solve(f)


def _ramp(t: np.ndarray, t0: float, duration: float) -> np.ndarray:
    if duration <= 0:
        return np.ones_like(t)
    s = np.clip((t - t0) / duration, 0.0, 1.0)
    return 0.5 - 0.5 * np.cos(math.pi * s)


def _time_grid(
    c: float,
    L: float,
    roughness: Roughness | None,
    fundamental_frequency: float | None,
    periods: int | None,
    duration: float | None,
    settings: TimeDomainSettings,
) -> tuple[np.ndarray, int, float, float | None, int, int]:
    """Time instants (coarse lead-in, fine lead-in, window), index of t = 0, fine step, f1, periods, coarse steps."""
    dt_target = 1.0 / (settings.steps_per_period * settings.max_frequency)
    if c > 0:
        if duration is not None:
            raise InputError("duration is only for speed = 0; give periods for a moving load")
        if fundamental_frequency is None:
            f1 = c / (roughness_period(roughness, L) * L)
        else:
            f1 = fundamental_frequency
            if not (isinstance(f1, (int, float)) and math.isfinite(f1) and f1 > 0):
                raise InputError(f"fundamental_frequency must be a finite number > 0 Hz, got {f1!r}")
            f1 = float(f1)
        steps_per_f1 = max(1, int(math.ceil(1.0 / (f1 * dt_target) - 1e-9)))
        dt = 1.0 / (f1 * steps_per_f1)
        if periods is None:
            periods = max(2, int(math.ceil(10.0 * L / c * f1 - 1e-9)))
        if not isinstance(periods, int) or isinstance(periods, bool) or periods < 1:
            raise InputError(f"periods must be an integer >= 1, got {periods!r}")
        n_window = periods * steps_per_f1
        lead = settings.lead_in_time
        dt_coarse = 1.0 / (settings.steps_per_period * settings.lead_in_max_frequency)
        if dt_coarse <= dt:
            n_fine_lead = int(math.ceil(lead / dt - 1e-9))
            n_coarse, coarse_len = 0, 0.0
        else:
            n_fine_lead = int(math.ceil(min(settings.fine_lead_in_time, lead) / dt - 1e-9))
            coarse_len = max(lead - n_fine_lead * dt, 0.0)
            n_coarse = int(math.ceil(coarse_len / dt_coarse - 1e-9))
    else:
        f1 = None
        if duration is None or not (isinstance(duration, (int, float)) and math.isfinite(duration) and duration > 0):
            raise InputError(f"duration must be a finite number > 0 s when speed = 0, got {duration!r}")
        dt = dt_target
        n_window = int(math.ceil(duration / dt))
        n_fine_lead = int(math.ceil(settings.lead_in_time / dt - 1e-9))
        n_coarse = 0
        coarse_len = 0.0
        periods = 0
    n_total = n_coarse + n_fine_lead + n_window
    if n_total > settings.max_steps:
        raise InputError(
            f"the run would take {n_total} time steps, more than settings.max_steps = {settings.max_steps}: "
            f"reduce periods or duration, raise the speed, or lower settings.max_frequency"
        )
    t_fine0 = -n_fine_lead * dt
    t_fine = t_fine0 + dt * np.arange(n_fine_lead + n_window + 1)
    if n_coarse:
        t_coarse = t_fine0 - (coarse_len / n_coarse) * np.arange(n_coarse, 0, -1)
        t = np.concatenate([t_coarse, t_fine])
    else:
        t = t_fine
    return t, n_coarse + n_fine_lead, dt, f1, int(periods), n_coarse


def simulate(
    track: Track,
    wheels: Wheel | Sequence[Wheel],
    speed: float,
    *,
    roughness: Roughness | None = None,
    contact: str = "linear",
    fundamental_frequency: float | None = None,
    periods: int | None = None,
    duration: float | None = None,
    settings: TimeDomainSettings | None = None,
    progress: Callable[[float], None] | None = None,
) -> TimeDomainResult:
    """Simulate wheels rolling at constant speed over the discretely supported rail.

    Parameters
    ----------
    track : Track
        Track with a `DiscreteSupport` and ``viscous`` damping (the only kind
        that maps exactly to dashpots; see `fourail.Damping`).
    wheels : Wheel or sequence of Wheel
        Rigid wheels; wheel ``l`` is at ``x = position_l + c t``.
    speed : float
        ``c`` [m/s], >= 0 (0 needs `duration`).
    roughness : callable, optional
        ``z(x)`` [m -> m], positive upwards (`HarmonicRoughness`,
        `PeriodicProfile` or any vectorised callable); None for a smooth rail.
    contact : {"linear", "hertz"}
        Linear spring ``k_H`` (never separates) or Hertz ``C_H delta^1.5``
        with the same tangent stiffness at the static load, with loss of
        contact.
    fundamental_frequency : float, optional
        ``f1`` [Hz] of the steady state; default ``c / (N L)`` with ``N``
        the roughness period in bays (1 for a smooth rail). The time step is
        chosen so that ``1 / f1`` is a whole number of steps.
    periods : int, optional
        Periods of ``1/f1`` in the analysis window (default: enough for 10
        bays, at least 2).
    duration : float, optional
        Analysis window [s] when ``speed = 0`` (then the whole lead-in uses
        the fine time step; roughness under the standing wheels is faded in).
    settings : TimeDomainSettings, optional
        Mesh, time step, lead-in, absorbing layer and run guards.
    progress : callable, optional
        Called with the completed fraction (0..1) about every 2 % of the steps.

    Returns
    -------
    TimeDomainResult
        Histories over the lead-in and the analysis window ``t >= 0``.

    Raises
    ------
    InputError
        For invalid input (field and accepted range named).
    SimulationError
        If the run produces non-finite values, its energy grows beyond the
        limit, or reflections from the model ends could reach the wheels.

    Notes
    -----
    The run starts from the static deflection under the wheels, convected at
    speed ``c`` (velocity ``-c dw/dx``), with the wheels in static contact;
    the roughness is faded in during the lead-in.
    """
    settings = TimeDomainSettings() if settings is None else settings
    if not isinstance(settings, TimeDomainSettings):
        raise InputError("settings must be a TimeDomainSettings")
    check_track(track, settings.undamped)
    wheels = _check_wheels(wheels)
    c = check_nonnegative("speed", speed, "m/s")
    if contact not in CONTACT_LAWS:
        raise InputError(f"contact must be one of {', '.join(CONTACT_LAWS)}, got {contact!r}")
    if roughness is not None and not callable(roughness):
        raise InputError("roughness must be a callable z(x) [m -> m] or None")
    L = track.sleeper_spacing
    t, n_lead, dt_fine, f1, periods, n_coarse = _time_grid(
        c, L, roughness, fundamental_frequency, periods, duration, settings
    )
    n_steps = t.size - 1
    n_w = len(wheels)
    pos0 = np.array([w.position for w in wheels])
    x = pos0[:, None] + c * t[None, :]  # (M, n) positions along the track

    model = build_model(track, x[:, 0], settings)
    dpb = 2 * model.elements_per_bay + 1  # DOFs per bay: the state shifts by this per bay rolled
    shift = np.floor(c * (t - t[0]) / L + 1e-9).astype(int)
    x_model = x - (shift * L)[None, :]  # positions in the model, which moves on by whole bays
    element, xi = model.locate(x_model.ravel())
    element = element.reshape(x.shape)
    xi = xi.reshape(x.shape)
    values = shape_functions(xi.ravel(), model.h, model.phi)[0].reshape(n_w, -1, 4)
    bubble = element_bubble_flexibility(
        xi.ravel(), model.bending_stiffness, model.shear_stiffness, model.h
    ).reshape(x.shape)
    if roughness is None:
        z = np.zeros_like(x)
    else:
        z = np.asarray(roughness(x.ravel()), dtype=float)
        if z.shape != (x.size,) or not np.all(np.isfinite(z)):
            raise InputError("roughness(x) must return finite heights [m], one per position")
        z = z.reshape(x.shape)
    ramp_len = settings.ramp_fraction * ((t[n_coarse] - t[0]) if n_coarse else (t[n_lead] - t[0]))
    ramp = _ramp(t, float(t[0]), ramp_len)
    z = z * ramp[None, :]

    mass = np.array([w.mass for w in wheels])
    load = np.array([w.static_load for w in wheels])
    laws = [make_contact(contact, w.contact_stiffness, w.static_load) for w in wheels]
    K, M, C = model.K, model.M, model.C
    KC = -sp.hstack([K, C], format="csr")  # one product -(K u~ + C v~) per step

    # -- initial state: static deflection convected at speed c -----------------
    ks = BandedSPD(K)

    def static_state(xq: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        dofs, vals, bub = model.load_vectors(xq)
        f = np.zeros(model.n_dof)
        np.add.at(f, dofs.ravel(), (vals * load[:, None]).ravel())
        u_s = ks.solve(f)
        return u_s, np.einsum("ij,ij->i", vals, u_s[dofs]) + bub * load

    x_init = x_model[:, 0]
    u, wc0 = static_state(x_init)
    if c > 0:
        eps = 1e-3 * model.h
        u_p, wc_p = static_state(x_init + eps)
        u_m, wc_m = static_state(x_init - eps)
        v = c * (u_p - u_m) / (2 * eps)
        dwc = c * (wc_p - wc_m) / (2 * eps)
        if roughness is not None and ramp[0] > 0:
            zp = np.asarray(roughness(x[:, 0] + eps), dtype=float)
            zm = np.asarray(roughness(x[:, 0] - eps), dtype=float)
            dz = c * ramp[0] * (zp - zm) / (2 * eps)
        else:
            dz = np.zeros(n_w)
    else:
        v = np.zeros(model.n_dof)
        dwc = dz = np.zeros(n_w)
    acc = -BandedSPD(M).solve(C @ v)
    delta0 = np.array([law.static_compression(w.static_load) for law, w in zip(laws, wheels)])
    ww = z[:, 0] - wc0 - delta0
    vw = dz - dwc
    aw = np.zeros(n_w)

    # -- storage and guards --------------------------------------------------
    force = np.empty((n_w, n_steps + 1))
    wheel_disp = np.empty((n_w, n_steps + 1))
    rail_disp = np.empty((n_w, n_steps + 1))
    force[:, 0] = load
    wheel_disp[:, 0] = ww
    rail_disp[:, 0] = wc0
    k_h = np.array([w.contact_stiffness for w in wheels])
    zmax = float(np.max(np.abs(z))) if z.size else 0.0
    e_scale = float(np.sum(0.5 * load * wc0 + 0.5 * k_h * zmax**2))
    e_limit = settings.energy_limit * max(e_scale, 1e-300)
    layer_len = model.layer.bays * L
    probe_nodes = np.array(
        [np.argmin(np.abs(model.x_nodes - (model.x_left + layer_len))),
         np.argmin(np.abs(model.x_nodes - (model.x_right - layer_len)))]
    )
    probe_dofs = model.w_dof[probe_nodes]
    energy_hist = np.full(n_steps + 1, np.nan) if settings.record_energy else None

    def total_energy(u_: np.ndarray, v_: np.ndarray, pw: Sequence[float], n: int) -> float:
        e_tot = model.energy(u_, v_)
        for l in range(n_w):
            p_l = max(pw[l], 0.0) if contact == "hertz" else pw[l]
            if contact == "hertz":
                spring = 0.4 * laws[l].coefficient * (p_l / laws[l].coefficient) ** (5.0 / 3.0)
            else:
                spring = 0.5 * p_l * p_l / laws[l].stiffness
            e_tot += 0.5 * mass[l] * vw[l] ** 2 + load[l] * ww[l] + spring + 0.5 * bubble[l, n] * p_l * p_l
        return e_tot

    probe = np.zeros((2, n_steps + 1))
    probe[:, 0] = u[probe_dofs]

    pf = [float(p) for p in load]
    load_max = float(np.max(load))
    ww, vw, aw = [float(q) for q in ww], [float(q) for q in vw], [float(q) for q in aw]
    elem_dofs = model.element_dofs[element]  # (M, n, 4)
    n_d = model.n_dof
    pq = np.empty(2 * n_d)
    ut, vt = pq[:n_d], pq[n_d:]  # predictors, stored side by side for the product with [K C]
    tmp = np.empty(n_d)
    if energy_hist is not None:
        energy_hist[0] = total_energy(u, v, pf, 0)
    report_every = max(1, n_steps // 50)
    dt = math.nan
    clock = _time.perf_counter()
    for k in range(n_steps):
        n1 = k + 1
        step = t[n1] - t[k]
        if not abs(step - dt) <= 1e-9 * step:
            # new time step: factorise the effective matrix once for this segment
            dt = step
            a0, a1 = 4.0 / dt**2, 2.0 / dt
            solver = BandedSPD(K + a0 * M + a1 * C)
            seg_end = n1
            while seg_end < n_steps and abs((t[seg_end + 1] - t[seg_end]) - dt) <= 1e-9 * dt:
                seg_end += 1
            influence = _Influence(model, solver, settings.influence_tolerance, element[:, n1 : seg_end + 1])
            beta_w = dt * dt / (4.0 * mass)
        moved = shift[n1] - shift[k]
        if moved:
            s = moved * dpb
            for arr in (u, v, acc):
                arr[:-s] = arr[s:]
                arr[-s:] = 0.0
        # Newmark predictors u~ = u + dt v + dt^2/4 a, v~ = v + dt/2 a; then
        # S (u_new - u~) = f - K u~ - C v~ with S = K + 4 M/dt^2 + 2 C/dt
        np.multiply(v, dt, out=ut)
        ut += u
        np.multiply(acc, 0.25 * dt * dt, out=tmp)
        ut += tmp
        np.multiply(acc, 0.5 * dt, out=vt)
        vt += v
        x0 = solver.solve(KC @ pq)  # u_new - u~ without contact forces
        # contact point quantities; flex[l][j] = rail displacement at wheel l per unit force at wheel j
        cols = []
        wfree = [0.0] * n_w
        for l in range(n_w):
            ed = elem_dofs[l, n1]
            vals = values[l, n1]
            cols.append(influence.column(element[l, n1], vals))
            wfree[l] = float(vals @ (x0[ed] + ut[ed]))
        flex = [[0.0] * n_w for _ in range(n_w)]
        for l in range(n_w):
            ed = elem_dofs[l, n1]
            vals = values[l, n1]
            for j in range(n_w):
                lo, g = cols[j]
                if ed[0] >= lo and ed[3] < lo + g.size:
                    flex[l][j] = float(vals @ g[ed - lo])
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
                if change <= 1e-12 * load_max:
                    break
        for l in range(n_w):
            lo, g = cols[l]
            x0[lo : lo + g.size] += g * pf[l]
        # correctors: a_new = 4/dt^2 (u_new - u~), v_new = v~ + dt/2 a_new, with x0 = u_new - u~
        np.multiply(x0, a0, out=acc)
        np.multiply(x0, a1, out=v)
        v += vt
        x0 += ut
        u = x0
        for l in range(n_w):
            aw_new = (pf[l] - load[l]) / mass[l]
            ww[l] = wpred[l] + h2 * aw_new
            vw[l] = vw[l] + 0.5 * dt * (aw[l] + aw_new)
            aw[l] = aw_new
            force[l, n1] = pf[l]
            wheel_disp[l, n1] = ww[l]
            rail_disp[l, n1] = wfree[l] + sum(flex[l][j] * pf[j] for j in range(n_w)) + bubble[l, n1] * pf[l]
        probe[:, n1] = u[probe_dofs]
        if energy_hist is not None:
            energy_hist[n1] = total_energy(u, v, pf, n1)

        if not all(math.isfinite(p) for p in pf):
            raise SimulationError(f"contact force became non-finite at t = {t[n1]:.6g} s (step {n1})")
        if n1 % settings.check_every == 0 or n1 == n_steps:
            energy = model.energy(u, v)
            if not math.isfinite(energy) or energy > e_limit:
                raise SimulationError(
                    f"track energy {energy:.3g} J at t = {t[n1]:.6g} s exceeds {settings.energy_limit:g} times "
                    f"the reference {e_scale:.3g} J: the run is unstable (check speed, time step, contact)"
                )
        if progress is not None and (n1 % report_every == 0 or n1 == n_steps):
            progress(n1 / n_steps)
    runtime = _time.perf_counter() - clock

    # -- reflection guard ----------------------------------------------------
    warnings: list[str] = []
    win = slice(n_lead, None)
    dyn = 0.5 * (rail_disp[:, win].max(axis=1) - rail_disp[:, win].min(axis=1))
    # waves that reached the layers during the fine lead-in and the window (earlier ones, such as
    # the start-up transient, have been absorbed or have died out by the window)
    probe_max = float(np.max(np.abs(probe[:, n_coarse:])))
    if model.layer.bays > 0 and not settings.undamped and c > 0:
        # upper bound: the reflected wave is not attenuated on its way back to the wheels
        estimate = settings.layer_reflection * probe_max / max(float(dyn.min()), 1e-300)
        message = (
            f"waves reaching the absorbing layers ({probe_max:.3g} m) could reflect back to the wheels "
            f"with up to {100 * estimate:.3g} % of the dynamic rail displacement there ({dyn.min():.3g} m)"
        )
        if estimate > settings.reflection_tolerance:
            raise SimulationError(
                message + f", more than {100 * settings.reflection_tolerance:g} %; increase "
                "settings.margin_bays or settings.absorbing_layer.bays"
            )
        if estimate > 0.5 * settings.reflection_tolerance:
            warnings.append(message)
    result = TimeDomainResult(
        time=t,
        positions=x,
        contact_force=force,
        wheel_displacement=wheel_disp,
        rail_displacement=rail_disp,
        roughness=z,
        wheels=wheels,
        speed=c,
        contact=contact,
        fundamental_frequency=f1,
        periods=periods,
        window_start=n_lead,
        time_step=dt_fine,
        dofs=model.n_dof,
        model_extent=(model.x_left, model.x_right),
        runtime_s=runtime,
        warnings=warnings,
        layer_entrance_displacement=probe,
        energy=energy_hist,
        mesh_frequency=(c * model.elements_per_bay / L) if c > 0 else None,
    )
    if contact == "hertz":
        for l in range(n_w):
            frac = result.loss_of_contact(l)
            if frac > 0:
                warnings.append(f"wheel {l + 1}: loss of contact during {100 * frac:.3g} % of the analysis window")
    if c > 0 and periods >= 2:
        change = result.steady_state_change(f1, 8)
        if change > 0.01:
            warnings.append(
                f"harmonics differ by {100 * change:.3g} % between the two halves of the analysis window: "
                "the start-up transient has not decayed; increase settings.lead_in_time or the periods"
            )
    return result
