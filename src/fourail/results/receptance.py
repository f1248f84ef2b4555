"""Receptances of a track as a result (``fourail receptance``): stationary point or transfer, or moving-load.

Time factor ``exp(+i omega t)``; displacement and load positive downwards; receptances [m/N].
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Callable

import numpy as np

from ..export import Column, write_csv
from ..outputs import Inputs, Outputs, write_json

__all__ = ["Receptances"]


@dataclass(frozen=True, eq=False)
class Receptances(Outputs):
    """Receptances against frequency: stationary at rail points, or the moving-load coefficients ``r_m``.

    Made by `fourail.compute_receptance`.

    Attributes
    ----------
    frequency_hz : numpy.ndarray (frequencies [Hz])
    values : numpy.ndarray
        Complex [m/N]: stationary ``alpha[i, j]`` at ``positions[j]``, or
        moving ``r[i, j] = r_{orders[j]}(2 pi f_i; offset)``.
    positions : numpy.ndarray or None (response points [m] of the stationary receptance)
    force_position : float or None
        Load point [m] of a stationary transfer receptance (None: point receptance).
    speed : float or None
        Load speed [m/s] of the moving-load receptance (None: stationary).
    orders : numpy.ndarray or None (orders ``m`` of the moving-load receptance)
    offset : float (observation point ``d`` [m] ahead of the moving load)
    inputs : Inputs or None (the case)
    supercell_length : float or None
        Of a super-cell track's moving-load receptance: ``S_L`` [m], the orders ``m`` are harmonics of ``c/S_L``.
    """

    frequency_hz: np.ndarray
    values: np.ndarray
    positions: np.ndarray | None = None
    force_position: float | None = None
    speed: float | None = None
    orders: np.ndarray | None = None
    offset: float = 0.0
    inputs: Inputs | None = field(default=None, repr=False)
    supercell_length: float | None = None

    FILES = {".json": "receptance.json", ".csv": "receptance.csv", ".png": "receptance.png"}
    COMMAND = "receptance"

    @property
    def moving(self) -> bool:
        """Whether these are moving-load quasi-receptances."""
        return self.speed is not None

    def __repr__(self) -> str:
        f = self.frequency_hz
        what = (f"moving load {self.speed:g} m/s, orders {self.orders.tolist()}" if self.moving
                else f"stationary, {self.positions.size} point(s)")
        return f"Receptances({what}, {f.size} frequencies {f.min():.4g}-{f.max():.4g} Hz)"

    def warnings(self) -> list:
        """None of their own (the case's are listed with their files)."""
        return []

    @property
    def title(self) -> str:
        """What these receptances are, in words."""
        if self.moving:
            return f"Moving-load quasi-receptance, {self.speed:g} m/s, offset d = {self.offset:g} m"
        return "Stationary point receptance" if self.force_position is None else "Stationary transfer receptance"

    def to_dict(self) -> dict[str, Any]:
        """JSON-ready: ``frequency_hz`` and the ``real``, ``imag`` parts of each curve, with its point or order."""
        f = self.frequency_hz.tolist()
        r = self.values
        if self.moving:
            cell = {} if self.supercell_length is None else {"supercell_length_m": self.supercell_length}
            return {"frequency_hz": f, "speed_m_s": float(self.speed), "offset_m": float(self.offset), **cell,
                    "orders": self.orders.tolist(), "real": r.real.tolist(), "imag": r.imag.tolist()}
        return {"frequency_hz": f,
                "force_position_m": None if self.force_position is None else float(self.force_position),
                "curves": [{"position_m": float(x), "real": r[:, i].real.tolist(), "imag": r[:, i].imag.tolist()}
                           for i, x in enumerate(self.positions)]}

    def table(self) -> list[Column]:
        """Frequency, then the real and imaginary part of each curve."""
        f, r = self.frequency_hz, self.values
        if self.moving:
            cols = [Column("frequency_hz", f.tolist(), "Hz", "frequency of the moving load")]
            for j, m in enumerate(self.orders):
                cols += [Column(f"real_r{m}_m_per_n", r[:, j].real.tolist(), "m/N", f"real part of r_m, m = {m}"),
                         Column(f"imag_r{m}_m_per_n", r[:, j].imag.tolist(), "m/N",
                                f"imaginary part of r_m, m = {m}")]
            return cols
        load = "the response point" if self.force_position is None else f"x = {self.force_position:g} m"
        cols = [Column("frequency_hz", f.tolist(), "Hz", "frequency")]
        for i, xi in enumerate(self.positions):
            cols += [Column(f"real_x{i}_m_per_n", r[:, i].real.tolist(), "m/N",
                            f"real part of alpha at x = {xi:g} m, load at {load}"),
                     Column(f"imag_x{i}_m_per_n", r[:, i].imag.tolist(), "m/N",
                            f"imaginary part of alpha at x = {xi:g} m")]
        return cols

    def curves(self) -> dict[str, np.ndarray]:
        """Legend label -> complex curve."""
        if self.moving:
            return {f"r_{m}": self.values[:, j] for j, m in enumerate(self.orders)}
        where = "" if self.force_position is None else f", load at {self.force_position:g} m"
        return {f"response at x = {xi:g} m{where}": self.values[:, i] for i, xi in enumerate(self.positions)}

    def text(self) -> str:
        """The table ``fourail receptance`` prints (magnitudes; phases of the stationary receptance)."""
        f, v = self.frequency_hz, self.values
        if self.moving:
            cell = ("" if self.supercell_length is None else
                    f"; orders m of c/S_L = {self.speed / self.supercell_length:.4g} Hz (super-cell "
                    f"{self.supercell_length:g} m)")
            lines = [f"speed {self.speed:g} m/s, offset d = {self.offset:g} m{cell}; |r_m| [m/N]",
                     f"{'frequency [Hz]':>15}" + "".join(f"{'m=' + str(m):>14}" for m in self.orders)]
            lines += [f"{fi:15.4f}" + "".join(f"{abs(x):14.4e}" for x in v[i]) for i, fi in enumerate(f)]
            return "\n".join(lines)
        head = "".join(f"  |alpha(x={xi:g} m)| [m/N]   phase [deg]" for xi in self.positions)
        lines = [f"{'frequency [Hz]':>15}{head}"]
        for i, fi in enumerate(f):
            lines.append(f"{fi:15.4f}" + "".join(f"  {abs(v[i, j]):22.6e} {math.degrees(np.angle(v[i, j])):13.2f}"
                                                 for j in range(self.positions.size)))
        return "\n".join(lines)

    def plot(self, ax: Any = None, **kwargs: Any) -> Any:
        """Magnitude and phase of every curve (`fourail.plotting.plot_receptance`).

        Parameters
        ----------
        ax : pair of matplotlib Axes, optional
            ``(magnitude, phase)`` Axes to draw on.
        **kwargs : Passed to `fourail.plotting.plot_receptance`.

        Returns
        -------
        tuple of matplotlib Axes
        """
        from .. import plotting

        options = {"title": self.title, "case_title": (self.inputs.title if self.inputs else "") or None}
        if self.moving:
            options["ylabel"] = "Moving-load receptance $|r_m|$ [m/N]"
        return plotting.plot_receptance(self.frequency_hz, self.curves(), ax=ax, **{**options, **kwargs})

    def _write_files(self, folder: Path, wanted: Callable[[str], bool]) -> None:
        from .. import plotting

        write_json(folder / "receptance.json", self.to_dict())
        write_csv(folder / "receptance.csv", self.table(), title=self.title.lower(), source="fourail receptance",
                  notes=["time factor exp(+i omega t); displacement and load positive downwards"])
        if wanted("receptance.png"):
            plotting.save(self.plot(), folder / "receptance.png")
