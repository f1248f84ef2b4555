"""The numbers of one figure of the reproduction: its curves and its CSV table."""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from ..export import Column, write_csv

__all__ = ["Series", "FigureData", "history_positions", "unit_of", "HISTORY_SAMPLES", "PEAK_LEVEL_SUFFIX",
           "PEAK_LEVEL_NOTE"]

#: Column-name suffix of the force levels of the paper's figures (of the peak amplitude, not the rms).
PEAK_LEVEL_SUFFIX = "_db_peak_re_1n"
#: Added to the caption of every figure with such a column.
PEAK_LEVEL_NOTE = ("Force levels as in the paper's figures: dB re 1 N of the peak amplitude 2|P|, "
                   "20 log10(2|P| / 1 N), 3.01 dB above the rms level of fourail's other outputs.")

#: Samples per bay of the position histories.
HISTORY_SAMPLES = 600


@dataclass
class Series:
    """One curve of a figure.

    Attributes
    ----------
    label, style : str
        Legend text, and key of its line style (``"20"``, ``"wheel1"``, ...).
    x, y : numpy.ndarray
        The curve's abscissae and ordinates (units as the figure's axes).
    """

    label: str
    x: np.ndarray
    y: np.ndarray
    style: str

@dataclass
class FigureData:
    """The numbers of one figure.

    Attributes
    ----------
    name, caption : str
        ``"fig02"`` ... ``"fig16"``, and the paper's caption (what is drawn).
    header, rows : list
        CSV column names (SI units in the names) and rows.
    series : list of Series
        Curves of the plot.
    meta : dict
        Figure-specific extras (marked frequencies, notes).
    """

    name: str
    caption: str
    header: list
    rows: list = field(default_factory=list)
    series: list = field(default_factory=list)
    meta: dict = field(default_factory=dict)

    def __post_init__(self) -> None:
        if any(name.endswith(PEAK_LEVEL_SUFFIX) for name in self.header) and PEAK_LEVEL_NOTE not in self.caption:
            self.caption = f"{self.caption} {PEAK_LEVEL_NOTE}"

    def write_csv(self, folder: Path) -> Path:
        """Write the figure's table as ``<folder>/<name>.csv`` (`fourail.export` header; floats to 10 digits).

        Parameters
        ----------
        folder : Path

        Returns
        -------
        Path
        """
        return write_csv(Path(folder) / f"{self.name}.csv", self.columns(), title=f"{self.name}: {self.caption}",
                         source="fourail reproduce (the reference paper's figure)", float_format=".10g")

    def columns(self) -> list[Column]:
        """The table as `fourail.export.Column` (units read from the column-name suffixes).

        Returns
        -------
        list of Column
        """
        rows = list(self.rows)
        return [Column(name, [r[i] for r in rows], unit_of(name)) for i, name in enumerate(self.header)]


def history_positions(cases, bays: int = 1) -> np.ndarray:
    """Wheel positions ``x`` [m] of the position-history figures: ``bays * HISTORY_SAMPLES + 1`` from a sleeper.

    Parameters
    ----------
    cases : Cases
        For the sleeper spacing ``L``.
    bays : int
        Number of bays.

    Returns
    -------
    numpy.ndarray
    """
    L = cases.sleeper_spacing
    return np.linspace(0.0, bays * L, bays * HISTORY_SAMPLES + 1)


#: Units of the column-name suffixes of the reproduction's tables.
_SUFFIX_UNITS = (("_hz", "Hz"), ("_m_s", "m/s"), ("_m_n", "m/N"), (PEAK_LEVEL_SUFFIX, "dB re 1 N (peak 2|P|)"),
                 ("_db_re_1n", "dB re 1 N"), ("_db", "dB"),
                 ("_n", "N"), ("_m", "m"), ("_rad", "rad"), ("_percent", "%"), ("_s", "s"))


def unit_of(name: str) -> str:
    """Unit of a table column from its name's suffix (``frequency_hz`` -> ``Hz``), ``-`` if none.

    Parameters
    ----------
    name : str

    Returns
    -------
    str
    """
    for suffix, unit in _SUFFIX_UNITS:
        if name.endswith(suffix):
            return unit
    return "-"
