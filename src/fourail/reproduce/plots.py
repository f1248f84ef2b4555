"""Drawing of the reproduced figures (matplotlib is imported here only, lazily)."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from .figures import FigureData

__all__ = ["draw", "STYLES"]

#: Line styles: the paper's captions use 20 m/s —, 40 m/s ---, 80 m/s ·····; the first to fourth
#: wheels —, ---, -·-, ·····.
STYLES: dict[str, dict] = {
    "20": dict(color="C0", ls="-", lw=1.6),
    "40": dict(color="C1", ls="--", lw=1.6),
    "60": dict(color="C4", ls="-.", lw=1.4),
    "80": dict(color="C2", ls=":", lw=2.2),
    "stat_mid": dict(color="black", ls="-", lw=1.5),
    "stat_sleeper": dict(color="black", ls="--", lw=1.5),
    "mov_mid": dict(color="C3", ls=(0, (9, 3)), lw=1.5),
    "mov_sleeper": dict(color="C0", ls=(0, (3, 2)), lw=1.5),
    "contact": dict(color="C2", ls=":", lw=2.0),
    "wheel": dict(color="C4", ls="-.", lw=1.4),
    "mr_sleeper": dict(color="0.45", ls="-", lw=1.1),
    "mr_mid": dict(color="0.45", ls="-.", lw=1.1),
    "wheel1": dict(color="C0", ls="-", lw=1.6),
    "wheel2": dict(color="C1", ls="--", lw=1.6),
    "wheel3": dict(color="C3", ls="-.", lw=1.6),
    "wheel4": dict(color="C2", ls=":", lw=2.2),
    "reference": dict(color="0.6", ls="-", lw=3.0, alpha=0.55, zorder=1),
}

FIGSIZE = (7.2, 4.4)


def _plt():
    from ..plotting import core as plotting

    return plotting.pyplot()


def _new(title: str, figsize=FIGSIZE):
    plt = _plt()
    fig, ax = plt.subplots(figsize=figsize, constrained_layout=True)
    ax.set_title(title, fontsize=10.5)
    ax.grid(True, which="both", alpha=0.3)
    return fig, ax


def _lines(ax, fd: FigureData, marker: str | None = None, semilog: str | None = None) -> None:
    for s in fd.series:
        st = dict(STYLES.get(s.style, {}))
        plot = {"x": ax.semilogx, "xy": ax.loglog}.get(semilog or "", ax.plot)
        plot(s.x, s.y, label=s.label, marker=marker, ms=2.5 if marker else None, **st)


def _freq_axis(ax, fmax: float) -> None:
    ax.set_xlim(0.0, fmax)
    ax.set_xlabel("Frequency [Hz]")


def _sleepers(ax, L: float, x1: float) -> None:
    from ..plotting.core import mark_sleepers

    mark_sleepers(ax, 0.0, x1, L)
    pad = 0.015 * x1  # keeps the sleeper lines at the ends visible
    ax.set_xlim(-pad, x1 + pad)
    ax.set_xlabel("Wheel position x along the track [m] (sleepers at x = 0 and 0.6 m)")


def _fig02(fd, ax, L):
    _lines(ax, fd, marker="o", semilog="x")
    ax.invert_xaxis()
    ticks = [0.6, 0.3, 0.2, 0.1, 0.05, 0.03, 0.02, 0.012]
    ax.set_xticks(ticks)
    ax.set_xticklabels([f"{t:g}" for t in ticks])
    ax.minorticks_off()
    ax.axhline(0.0, color="0.3", lw=0.8)
    ax.set_xlabel("Wavelength [m] (L/k, long to short)")
    ax.set_ylabel("Equivalent roughness level [dB re 1 µm]")
    ax.legend(title="wheel speed")


def _fig03(fd, ax, L):
    _lines(ax, fd, semilog="xy")
    ax.set_xlim(10, 5000)
    ax.set_ylim(1e-12, 1e-6)
    ax.set_xlabel("Frequency [Hz]")
    ax.set_ylabel("Displacement / force [m/N]")
    letters = fd.meta["features"]["letters"]
    for letter, (curve, f, kind) in letters.items():
        ax.axvline(f, color="0.35", lw=0.8, ls=(0, (1, 2)), zorder=0)
        ax.text(f, 1.4e-12, f" {letter}\n {f:.0f} Hz", fontsize=8, va="bottom", ha="left", color="0.2")
    ax.legend(fontsize=7.5, loc="upper right", ncol=2)


def _fig_spectrum(fd, ax, L):
    _lines(ax, fd, marker=".")
    _freq_axis(ax, 3000.0)
    ax.set_ylabel("Force amplitude 2|P| [dB re 1 N]")
    f_exc = fd.meta.get("excitation_hz")
    if f_exc:
        ax.axvline(f_exc, color="0.4", lw=0.8, ls=(0, (1, 2)), zorder=0)
        ax.annotate(f"excitation {f_exc:g} Hz", (f_exc, 0.03), xycoords=("data", "axes fraction"),
                    xytext=(4, 0), textcoords="offset points", fontsize=8, color="0.3")
    lo = min(np.min(s.y[s.x > 0]) for s in fd.series)
    hi = max(np.max(s.y) for s in fd.series)
    ax.set_ylim(max(lo - 5, -20.0), hi + 6)
    ax.legend(title="wheel speed")


def _spectrum_panels(fd: FigureData, path: Path, title: str) -> Path:
    """One panel per speed: the discrete spectra of a harmonic railhead interleave the blocks n/N,
    which a single panel of three speeds makes hard to read."""
    from ..plotting.core import save

    plt = _plt()
    n = len(fd.series)
    fig, axes = plt.subplots(n, 1, figsize=(7.2, 1.0 + 2.1 * n), sharex=True, sharey=True, constrained_layout=True)
    axes = np.atleast_1d(axes)
    f_exc = fd.meta.get("excitation_hz")
    lo = min(np.min(s.y[s.x > 0]) for s in fd.series)
    hi = max(np.max(s.y) for s in fd.series)
    for ax, s in zip(axes, fd.series):
        ax.plot(s.x, s.y, label=s.label, marker=".", ms=3, **STYLES.get(s.style, {}))
        ax.axvline(f_exc, color="0.4", lw=0.8, ls=(0, (1, 2)), zorder=0)
        ax.grid(True, alpha=0.3)
        ax.legend(loc="upper right", fontsize=8.5)
        ax.set_ylim(max(lo - 5, -20.0), hi + 6)
    axes[0].annotate(f"excitation {f_exc:g} Hz", (f_exc, 0.06), xycoords=("data", "axes fraction"),
                     xytext=(4, 0), textcoords="offset points", fontsize=8, color="0.3")
    axes[-1].set_xlim(0.0, 3000.0)
    axes[-1].set_xlabel("Frequency [Hz]")
    fig.supylabel("Force amplitude 2|P| [dB re 1 N]", fontsize=10)
    fig.suptitle(title, fontsize=10.5)
    return save(fig, path)


def _fig_history(fd, ax, L, dynamic: bool):
    _lines(ax, fd)
    _sleepers(ax, L, L)
    ax.axvline(0.5 * L, color="0.75", lw=0.8, ls="--")
    ax.annotate("mid-span", (0.5 * L, 0.02), xycoords=("data", "axes fraction"), xytext=(3, 0),
                textcoords="offset points", fontsize=8, color="0.4")
    ax.set_ylabel("Dynamic wheel/rail force [kN]" if dynamic else "Wheel/rail force [kN]")
    # below the axes: the histories fill the whole frame (Figs. 10-11 oscillate over the full height)
    entries = len(ax.get_legend_handles_labels()[0])
    ax.legend(fontsize=8, loc="upper center", bbox_to_anchor=(0.5, -0.16), ncol=4 if entries <= 4 else 3,
              frameon=False)


def _fig09(fd, ax, L):
    _lines(ax, fd)
    _freq_axis(ax, max(s.x.max() for s in fd.series))
    ax.set_ylabel("Component at the excitation frequency [dB re 1 N]")
    ax.legend(fontsize=8, loc="lower right")


def _fig_four(fd, ax, L):
    _lines(ax, fd, marker=".")
    _freq_axis(ax, max(s.x.max() for s in fd.series))
    ax.axvline(600.0, color="0.4", lw=0.8, ls=(0, (1, 2)))
    ax.annotate("600 Hz", (600.0, 0.03), xycoords=("data", "axes fraction"), xytext=(3, 0),
                textcoords="offset points", fontsize=8, color="0.3")
    ax.set_ylabel("Component at the excitation frequency [dB re 1 N]")
    ax.legend(fontsize=8, loc="lower right")


TITLES = {
    "fig02": "Fig. 2  Roughness equivalent to the moving axle load (one wheel)",
    "fig03": "Fig. 3  Displacement-to-force ratio at the loading point (moving load 80 m/s)",
    "fig04": "Fig. 4  Wheel/rail force spectrum, smooth railhead",
    "fig05": "Fig. 5  Wheel/rail force position-history, smooth railhead",
    "fig06": "Fig. 6  Force spectrum, 10 µm sinusoidal railhead, 500 Hz wavelength",
    "fig07": "Fig. 7  Force spectrum, 10 µm sinusoidal railhead, 1000 Hz wavelength",
    "fig08": "Fig. 8  Force spectrum, 10 µm sinusoidal railhead, 2000 Hz wavelength",
    "fig09": "Fig. 9  Force component at the excitation frequency, 10 µm roughness (roughness part)",
    "fig10": "Fig. 10  Dynamic force due to 10 µm roughness (1000 Hz), axle-load part subtracted",
    "fig11": "Fig. 11  Dynamic force due to 10 µm roughness (2000 Hz), axle-load part subtracted",
    "fig12": "Fig. 12  Four wheels at 40 m/s, smooth railhead, observation bay",
    "fig13": "Fig. 13  First wheel of four, 40 m/s: component at the excitation frequency",
    "fig14": "Fig. 14  Second wheel of four, 40 m/s: component at the excitation frequency",
    "fig15": "Fig. 15  Third wheel of four, 40 m/s: component at the excitation frequency",
    "fig16": "Fig. 16  Fourth wheel of four, 40 m/s: component at the excitation frequency",
}


def draw(fd: FigureData, path: Path, sleeper_spacing: float) -> Path:
    """Draw `fd` and save it as PNG at `path`."""
    from ..plotting.core import save

    name = fd.name
    if name in ("fig06", "fig07", "fig08"):
        return _spectrum_panels(fd, path, TITLES[name])
    fig, ax = _new(TITLES.get(fd.name, fd.name))
    L = sleeper_spacing
    if name == "fig02":
        _fig02(fd, ax, L)
    elif name == "fig03":
        _fig03(fd, ax, L)
    elif name == "fig04":
        _fig_spectrum(fd, ax, L)
    elif name == "fig05":
        _fig_history(fd, ax, L, dynamic=False)
    elif name in ("fig10", "fig11"):
        _fig_history(fd, ax, L, dynamic=True)
    elif name == "fig12":
        _fig_history(fd, ax, L, dynamic=False)
    elif name == "fig09":
        _fig09(fd, ax, L)
    else:
        _fig_four(fd, ax, L)
    return save(fig, path)
