"""The numbers of one figure of the reproduction: its curves and its CSV table."""

from __future__ import annotations

import csv
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

__all__ = ["Series", "FigureData", "history_positions", "HISTORY_SAMPLES"]

#: Samples per bay of the position histories.
HISTORY_SAMPLES = 600


@dataclass
class Series:
    """One curve of a figure.

    Attributes
    ----------
    label : str
        Legend text.
    x, y : numpy.ndarray
        The curve's abscissae and ordinates (units as the figure's axes).
    style : str
        Key of its line style (``"20"``, ``"wheel1"``, ...).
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
    name : str
        ``"fig02"`` ... ``"fig16"``.
    caption : str
        The paper's caption (what is drawn).
    header : list of str
        Columns of the CSV (SI units in the names).
    rows : list of list
        CSV rows.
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

    def write_csv(self, folder: Path) -> Path:
        """Write the figure's table as ``<folder>/<name>.csv`` (header line, then rows; floats to 10 digits).

        Parameters
        ----------
        folder : Path
            Output folder.

        Returns
        -------
        Path
            The file written.
        """
        path = Path(folder) / f"{self.name}.csv"
        with path.open("w", newline="") as fh:
            wr = csv.writer(fh, lineterminator="\n")
            wr.writerow(self.header)
            for row in self.rows:
                wr.writerow([f"{v:.10g}" if isinstance(v, float) else v for v in row])
        return path


def history_positions(cases, bays: int = 1) -> np.ndarray:
    """Wheel positions ``x`` [m] of the position-history figures: ``bays`` bays from a sleeper.

    Parameters
    ----------
    cases : Cases
        The reproduction's cases (for the sleeper spacing ``L``).
    bays : int
        Number of bays.

    Returns
    -------
    numpy.ndarray
        ``bays * HISTORY_SAMPLES + 1`` positions from 0 to ``bays * L``.
    """
    L = cases.sleeper_spacing
    return np.linspace(0.0, bays * L, bays * HISTORY_SAMPLES + 1)
