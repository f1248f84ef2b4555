"""Growth rates: eigenvalues of the linearised wear map of one traffic cycle, block by block.

A pattern ``B_n v = lambda v`` of block ``n`` (`GrowthModel.linear_block`) grows as ``exp(Re(lambda) p)``
after ``p`` cycles: ``20 log10(e) Re(lambda) 10^6 / A`` dB per million axle passes, ``A`` the axle passes
of a cycle, reported at the wavelength of its largest line and positive wavenumbers only. Block ``N - n``
is the conjugate mirror of block ``n``, so only ``n <= N/2`` are decomposed (``docs/theory.md`` Section 9).
"""

from __future__ import annotations

import math
import time

import numpy as np
from numpy.typing import ArrayLike

from ..solver.moving_roughness import moving_roughness_force
from .model import GrowthModel
from .results import GrowthRates

__all__ = ["growth_rates", "moving_roughness_rates", "DB_PER_NEPER"]

#: dB per neper of amplitude, ``20 log10(e)``.
DB_PER_NEPER = 20.0 / math.log(10.0)


def moving_roughness_rates(model: GrowthModel, wavenumber: ArrayLike, position: float = 0.0) -> np.ndarray:
    """Classical moving-roughness growth rate [dB per million passes of one wheel] of the same wear law.

    The first wheel of the first traffic entry held at ``position`` over a stationary track, the roughness
    moving under it at the entry's speed; the wear law linearised about the static load, no moving axle
    load, no other wheel.

    Parameters
    ----------
    model : GrowthModel
    wavenumber : array_like
        Wavenumbers ``k`` [rad/m], > 0.
    position : float
        Wheel position in the bay [m] (0: above a sleeper).

    Returns
    -------
    numpy.ndarray
    """
    k = np.asarray(wavenumber, dtype=float)
    t = model.traffic[0]
    w = t.wheels[0]
    f = k * t.speed / (2 * math.pi)
    P = moving_roughness_force(model.track, w, f, 1.0, position)
    lam = -model.wear.linear_transfer(k, w.static_load) * P
    return DB_PER_NEPER * lam.real * 1e6


def _content(model: GrowthModel, n: int, orders: np.ndarray, v: np.ndarray, lines: int = 6) -> tuple:
    """The largest lines of an eigenvector: ``(wavelength [m], signed wavenumber [rad/m], |v_k| / max |v|)``."""
    a = np.abs(v) / np.abs(v).max()
    top = np.argsort(-a)[:lines]
    beta = (orders[top] + n / model.period_bays) * model.track.beta0
    return tuple((float(2 * math.pi / abs(b)), float(b), float(x)) for b, x in zip(beta, a[top]))


def growth_rates(model: GrowthModel, *, about: str = "smooth", vectors: bool = False) -> GrowthRates:
    """Growth rates of every block of the model's period (eigenvalues of the linearised map).

    Parameters
    ----------
    model : GrowthModel
    about : {"smooth", "static"}
        Linearisation of the wear law (see `GrowthModel.linear_block`).
    vectors : bool
        Keep the eigenvectors (their line coefficients) in the result.

    Returns
    -------
    GrowthRates
    """
    t0 = time.perf_counter()
    solve0 = model.timing["solve"]
    N, L, K = model.period_bays, model.track.period, model.harmonics
    rows: list[tuple] = []
    vecs = []
    smooth = None
    best = (-np.inf, None)
    for n in range(N // 2 + 1):
        orders, B, c = model.linear_block(n, about=about)
        lam, V = np.linalg.eig(B)
        dom = np.argmax(np.abs(V), axis=0)
        beta = (orders[dom] + n / N) * model.track.beta0
        m = (N - n) % N
        for i in range(lam.size):
            if beta[i] > 0:
                entry = (n, orders, V[:, i], float(beta[i]), int(orders[dom[i]]))
            elif m != n:  # the conjugate mirror: block N - n, lines -q, eigenvalue conj(lambda)
                mo = -orders - 1
                entry = (m, mo, np.conj(V[:, i]), float(-beta[i]), int(mo[dom[i]]))
            else:
                continue  # a self-mirror block: the pattern of -q is the conjugate of one of +q
            rows.append((entry[3], entry[0], entry[4], complex(lam[i] if entry[0] == n else np.conj(lam[i]))))
            if lam[i].real > best[0]:
                best = (float(lam[i].real), _content(model, entry[0], entry[1], entry[2]))
            if vectors:
                vecs.append((entry[0], entry[1].copy(), entry[2].copy()))
        if c is not None:
            smooth = (orders.copy(), c.copy())
    order = np.argsort([r[0] for r in rows], kind="stable")
    beta = np.array([rows[i][0] for i in order])
    lam = np.array([rows[i][3] for i in order])
    per = 1e6 / model.axles_per_cycle
    speed = model.traffic[0].speed
    mr = {"sleeper": moving_roughness_rates(model, beta, 0.0),
          # mid-span of the first bay (of a super-cell track's first bay)
          "midspan": moving_roughness_rates(model, beta, 0.5 * (model.track.spacings[0] if hasattr(model.track, "cell")
                                                               else L))}
    so, sc = smooth
    pos = so > 0
    return GrowthRates(
        wavelength_m=2 * math.pi / beta, frequency_hz=beta * speed / (2 * math.pi),
        rate_db_per_million_passes=DB_PER_NEPER * lam.real * per, eigenvalues=lam,
        block=np.array([rows[i][1] for i in order]), order=np.array([rows[i][2] for i in order]),
        moving_roughness=mr, speed=speed, period_bays=N, sleeper_spacing=L, harmonics=K,
        smooth_rail_wavelength_m=L / so[pos], smooth_rail_depth_m_per_million=2 * np.abs(sc[pos]) * per,
        mean_wear_mm_per_million_passes=model.mean_depth_per_cycle() * per * 1e3,
        axles_per_cycle=model.axles_per_cycle, linearisation=about, traffic=tuple(model.traffic),
        eigenvectors=tuple(vecs[i] for i in order) if vectors else (), fastest_pattern=best[1] or (),
        timing_s={"rates": time.perf_counter() - t0, "solves": model.timing["solve"] - solve0,
                  "factorise": model.timing["factorise"]},
    )
