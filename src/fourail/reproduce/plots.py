"""Drawing of the reproduced figures: their data handed to `fourail.plotting.paper` (matplotlib lives there)."""

from __future__ import annotations

from pathlib import Path

from .figure_data import FigureData

__all__ = ["draw", "TITLES"]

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
    """Draw the figure ``fd`` (``fig02`` ... ``fig16``) and save it as PNG.

    Parameters
    ----------
    fd : FigureData
        The figure's numbers.
    path : Path
    sleeper_spacing : float
        ``L`` [m] (sleepers marked in the position-histories).

    Returns
    -------
    Path
    """
    from ..plotting import paper
    from ..plotting import save

    name = fd.name
    if name in ("fig06", "fig07", "fig08"):
        return save(paper.plot_spectrum_panels(fd.series, fd.meta.get("excitation_hz"), TITLES[name],
                                               note=fd.meta.get("note")), path)
    ax = paper.paper_axes(TITLES.get(name, name))
    if name == "fig02":
        paper.plot_equivalent_roughness_levels(fd.series, ax=ax)
    elif name == "fig03":
        paper.plot_receptances(fd.series, fd.meta["features"]["letters"], ax=ax)
    elif name == "fig04":
        paper.plot_spectra(fd.series, fd.meta.get("excitation_hz"), ax=ax)
    elif name in ("fig05", "fig10", "fig11", "fig12"):
        paper.plot_histories(fd.series, sleeper_spacing, dynamic=name in ("fig10", "fig11"), ax=ax,
                             note=fd.meta.get("note"))
    elif name == "fig09":
        paper.plot_excitation_sweep(fd.series, ax=ax)
    else:
        paper.plot_four_wheel_sweep(fd.series, ax=ax)
    return save(ax.figure, path)
