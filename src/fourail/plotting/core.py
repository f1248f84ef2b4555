"""Plots of results (matplotlib, imported only when a plot is made).

Every function takes ``ax=None`` (a new figure is made when none is given)
and returns the matplotlib ``Figure``. Frequencies are shown in Hz, forces in
N (kN for histories), roughness in dB re 1 um against wavelength (long to
short).
"""

from __future__ import annotations

from pathlib import Path
from typing import Sequence

import numpy as np

__all__ = [
    "pyplot",
    "save",
    "plot_force_spectrum",
    "plot_position_history",
    "plot_equivalent_roughness",
    "plot_receptance",
    "mark_sleepers",
]


def pyplot():
    """``matplotlib.pyplot`` with a non-interactive backend (imported on first use)."""
    return _mpl()


def _mpl():
    import matplotlib

    if matplotlib.get_backend().lower() not in ("agg", "module://matplotlib_inline.backend_inline"):
        try:
            matplotlib.use("Agg")
        except Exception:  # pragma: no cover - backend already fixed by the user
            pass
    import matplotlib.pyplot as plt

    return plt


def _axes(ax, nrows: int = 1, figsize=(7.0, 4.2)):
    plt = _mpl()
    if ax is None:
        fig, ax = plt.subplots(nrows, 1, figsize=figsize, squeeze=True, constrained_layout=True)
        return fig, ax
    return ax.figure if not isinstance(ax, (list, tuple, np.ndarray)) else np.ravel(ax)[0].figure, ax


def save(fig, path: str | Path, dpi: int = 150) -> Path:
    """Save `fig` as PNG at `path` and close it."""
    plt = _mpl()
    path = Path(path)
    fig.savefig(path, dpi=dpi)
    plt.close(fig)
    return path


def mark_sleepers(ax, x0: float, x1: float, spacing: float) -> None:
    """Sleepers ``j*spacing`` within ``[x0, x1]``: dashed lines and triangles on the axis, labelled once.

    The x-range is padded by 3% so that sleepers at the ends stay visible.
    """
    j0, j1 = int(np.ceil(x0 / spacing - 1e-9)), int(np.floor(x1 / spacing + 1e-9))
    xs = np.arange(j0, j1 + 1) * spacing
    for x in xs:
        ax.axvline(x, color="0.45", lw=0.9, ls="--", zorder=0)
    ax.plot(xs, np.zeros_like(xs), marker="^", ms=9, color="0.3", ls="none", clip_on=False,
            transform=ax.get_xaxis_transform(), label="sleeper", zorder=5)
    pad = 0.03 * (x1 - x0)
    ax.set_xlim(x0 - pad, x1 + pad)


def plot_force_spectrum(result, wheels: Sequence[int] | None = None, ax=None, labels: Sequence[str] | None = None,
                        fmax: float | None = None):
    """Single-sided amplitudes ``2|P|`` [N] of the dynamic force vs frequency [Hz] (log-log)."""
    fig, ax = _axes(ax)
    wheels = range(len(result.wheels)) if wheels is None else wheels
    for i, l in enumerate(wheels):
        f, a, _ = result.spectrum(l)
        if fmax is not None:
            f, a = f[f <= fmax], a[f <= fmax]
        lab = labels[i] if labels else (f"wheel {l + 1} (a = {result.wheels[l].position:g} m)" if len(result.wheels) > 1 else None)
        ax.loglog(f, np.maximum(a, 1e-6), marker=".", ms=3, lw=1, label=lab)
    ax.set_xlabel("Frequency [Hz]")
    ax.set_ylabel("Force amplitude 2|P| [N]")
    ax.grid(True, which="both", alpha=0.3)
    ax.set_title(f"Wheel/rail force spectrum, {result.speed:g} m/s")
    if ax.get_legend_handles_labels()[0]:
        ax.legend()
    return fig


def plot_position_history(result, bays: int = 1, wheels: Sequence[int] | None = None, ax=None,
                          labels: Sequence[str] | None = None, samples_per_bay: int = 300, dynamic_only: bool = False):
    """Force [kN] of each wheel against its position along the track over `bays` bays, sleepers marked."""
    fig, ax = _axes(ax)
    L = result.solver.track.sleeper_spacing
    x = np.linspace(0.0, bays * L, bays * samples_per_bay + 1)
    wheels = range(len(result.wheels)) if wheels is None else wheels
    for i, l in enumerate(wheels):
        p = result.position_history(x, l)
        if dynamic_only:
            p = p - result.wheels[l].static_load
        lab = labels[i] if labels else (f"wheel {l + 1}" if len(result.wheels) > 1 else None)
        ax.plot(x, p / 1e3, lw=1.2, label=lab)
    mark_sleepers(ax, x[0], x[-1], L)
    ax.set_xlabel("Position of the wheel along the track x [m] (sleepers at x = jL)")
    ax.set_ylabel("Dynamic force [kN]" if dynamic_only else "Wheel/rail force [kN]")
    ax.set_title(f"Wheel/rail force position-history, {result.speed:g} m/s")
    ax.grid(True, alpha=0.3)
    ax.legend(loc="best", fontsize="small")
    return fig


def plot_equivalent_roughness(result, wheels: Sequence[int] | None = None, ax=None,
                              labels: Sequence[str] | None = None, min_wavelength: float = 0.01):
    """Equivalent roughness levels (Eq. 33) [dB re 1 um] vs wavelength, long to short."""
    fig, ax = _axes(ax)
    wheels = range(len(result.wheels)) if wheels is None else wheels
    for i, l in enumerate(wheels):
        lam, lev = result.equivalent_roughness_levels(l)
        sel = lam >= min_wavelength
        lab = labels[i] if labels else (f"wheel {l + 1}" if len(result.wheels) > 1 else None)
        ax.semilogx(lam[sel], lev[sel], marker="o", ms=3, lw=1, label=lab)
    ax.invert_xaxis()
    ax.set_xlabel("Wavelength [m]")
    ax.set_ylabel("Equivalent roughness level [dB re 1 µm]")
    ax.grid(True, which="both", alpha=0.3)
    ax.set_title(f"Roughness equivalent to the moving axle load, {result.speed:g} m/s")
    if ax.get_legend_handles_labels()[0]:
        ax.legend()
    return fig


def plot_receptance(frequency_hz: np.ndarray, curves: dict[str, np.ndarray], ax=None, title: str | None = None,
                    marks: dict[str, float] | None = None):
    """Receptance magnitude [m/N] (log-log) and phase [deg] vs frequency [Hz].

    `curves` maps a label to complex receptances at `frequency_hz`; `marks`
    maps a label to a frequency [Hz] drawn as a vertical line.
    """
    plt = _mpl()
    if ax is None:
        fig, (am, ap) = plt.subplots(2, 1, figsize=(7.0, 6.0), sharex=True, constrained_layout=True,
                                     gridspec_kw={"height_ratios": [2, 1]})
    else:
        am, ap = ax
        fig = am.figure
    for lab, val in curves.items():
        am.loglog(frequency_hz, np.abs(val), lw=1.2, label=lab)
        ap.semilogx(frequency_hz, np.degrees(np.angle(val)), lw=1.0)
    for lab, f in (marks or {}).items():
        for a in (am, ap):
            a.axvline(f, color="0.4", lw=0.7, ls="--")
        am.annotate(lab, (f, am.get_ylim()[1]), textcoords="offset points", xytext=(2, -10), fontsize="small")
    am.set_ylabel("Receptance |α| [m/N]")
    ap.set_ylabel("Phase [°]")
    ap.set_xlabel("Frequency [Hz]")
    for a in (am, ap):
        a.grid(True, which="both", alpha=0.3)
    am.legend(fontsize="small")
    if title:
        am.set_title(title)
    return fig


def plot_sweep(sweeps, wheel: int = 0, ax=None, *, total: bool = False):
    """Force level at the excitation frequency [dB re 1 N] vs frequency [Hz], one line per speed.

    `sweeps` are `fourail.solver.sweep.HarmonicSweep` results; `total` adds the
    moving-axle-load component on the multiples of ``c/L``.
    """
    fig, ax = _axes(ax)
    for sw in sweeps:
        order = np.argsort(sw.frequency_hz)
        ax.semilogx(sw.frequency_hz[order], sw.level_db(wheel, total=total)[order], lw=1,
                    label=f"{sw.speed:g} m/s")
    amp = sweeps[0].amplitude if sweeps else 0.0
    ax.set_xlabel("Excitation frequency [Hz]")
    ax.set_ylabel("Force level [dB re 1 N]")
    ax.grid(True, which="both", alpha=0.3)
    ax.set_title(f"Force at the excitation frequency, roughness amplitude {amp * 1e6:g} um, wheel {wheel + 1}")
    if len(sweeps) > 1:
        ax.legend()
    return fig
