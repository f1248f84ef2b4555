"""The tables of an `InteractionResult` (columns with units and conventions) for `fourail.export`."""

from __future__ import annotations

import json
import os
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np

from ..errors import warnings_json
from ..export import Column, jsonable, write_csv
from ..validation import InputError

if TYPE_CHECKING:  # pragma: no cover
    from .interaction import InteractionResult

_CONVENTIONS = (
    "conventions: SI units; time factor exp(+i omega t); compressive wheel/rail force positive; "
    "t = 0 when the wheel is at its initial position",
)

#: title and notes of each table
TABLES: dict[str, tuple[str, tuple[str, ...]]] = {
    "spectrum": ("wheel/rail force spectrum (Fourier-series solution)",
                 _CONVENTIONS + (
                     "P(t) = sum over all f (negative f included) of P~ exp(i 2 pi f t): real_n, imag_n are "
                     "the two-sided coefficient P~ at f (the one at -f is its conjugate);",
                     "amplitude_n = 2|P~| is the single-sided amplitude for f > 0 (P(t) = W + sum_f>0 "
                     "amplitude_n cos(2 pi f t + phase_rad)), and W for f = 0",
                     "wheels numbered from 0 in the order of [[wheels]] (the library's wheel index)")),
    "history": ("wheel/rail force against the position of the wheel along the track", _CONVENTIONS
                + ("sleepers at x = jL, x = 0 on a sleeper",)),
    "equivalent_roughness": ("roughness equivalent to the moving axle load (paper Eq. 33)",
                             ("roughness positive upwards; level_db = 20 log10(sqrt(2)|Z| / 1 um)",)),
}


def _spectrum(result: "InteractionResult") -> list[Column]:
    cols: dict[str, list] = {k: [] for k in ("wheel", "position_m", "frequency_hz", "amplitude_n", "phase_rad",
                                            "real_n", "imag_n")}
    f = result.frequencies().ravel()
    o = np.argsort(f, kind="stable")
    for l, w in enumerate(result.wheels):
        P = result.coefficients[:, l, :].ravel()
        for fi, Pi in zip(f[o], P[o]):
            if fi < 0:
                continue
            amp = abs(Pi) if fi == 0 else 2 * abs(Pi)
            for name, v in zip(cols, (l, w.position, float(fi), float(amp), float(np.angle(Pi)),
                                      float(Pi.real), float(Pi.imag))):
                cols[name].append(v)
    meta = {
        "wheel": ("-", "wheel index (0-based, order of [[wheels]])"),
        "position_m": ("m", "initial position a_l of the wheel"),
        "frequency_hz": ("Hz", "frequency f = (k + n/N) c/L >= 0"),
        "amplitude_n": ("N", "single-sided amplitude 2|P~| for f > 0 (|P~| = W at f = 0)"),
        "phase_rad": ("rad", "phase angle(P~)"),
        "real_n": ("N", "real part of the two-sided coefficient P~ at +f (not halved, not doubled)"),
        "imag_n": ("N", "imaginary part of the two-sided coefficient P~ at +f"),
    }
    return [Column(k, v, *meta[k]) for k, v in cols.items()]


def _history(result: "InteractionResult", bays: int = 1, samples_per_bay: int = 200) -> list[Column]:
    if not isinstance(bays, (int, np.integer)) or bays < 1:
        raise InputError(f"history bays must be an integer >= 1, got {bays!r}")
    if not isinstance(samples_per_bay, (int, np.integer)) or samples_per_bay < 1:
        raise InputError(f"history samples_per_bay must be an integer >= 1, got {samples_per_bay!r}")
    L = result.sleeper_spacing
    x = np.arange(bays * samples_per_bay + 1) * L / samples_per_bay
    cols = [Column("x_m", [float(v) for v in x], "m", "position of the wheel along the track")]
    for l in range(len(result.wheels)):
        p = result.position_history(x, l)
        cols.append(Column(f"force_wheel{l}_n", [float(v) for v in p], "N",
                           f"compressive force of wheel {l} (0-based) at x"))
    return cols


def _equivalent(result: "InteractionResult") -> list[Column]:
    rows: list[tuple] = []
    for l in range(len(result.wheels)):
        k, z = result.equivalent_roughness(l)
        lam, lev = result.equivalent_roughness_levels(l)
        rows.extend((l, int(ki), float(li), float(vi), float(zi.real), float(zi.imag))
                    for ki, zi, li, vi in zip(k, z, lam, lev))
    names = [("wheel", "-", "wheel index (0-based, order of [[wheels]])"), ("order", "-", "order k (wavelength L/k)"),
             ("wavelength_m", "m", "wavelength L/k"), ("level_db", "dB re 1 um", "20 log10(sqrt(2)|Z| / 1 um)"),
             ("real_m", "m", "real part of Z_0k"), ("imag_m", "m", "imaginary part of Z_0k")]
    return [Column(n, [r[i] for r in rows], u, d) for i, (n, u, d) in enumerate(names)]


def table_columns(result: "InteractionResult", name: str, **options: Any) -> list[Column]:
    """The columns of table ``name`` of ``result`` (see `InteractionResult.table`).

    Parameters
    ----------
    result : InteractionResult
        The solved case.
    name : {"spectrum", "history", "equivalent_roughness"}
        Which table.
    **options
        For ``history``: ``bays`` and ``samples_per_bay``.

    Returns
    -------
    list of fourail.export.Column

    Raises
    ------
    InputError
        If ``name`` is not a table.
    """
    if name == "spectrum":
        return _spectrum(result, **options)
    if name == "history":
        return _history(result, **options)
    if name == "equivalent_roughness":
        return _equivalent(result, **options)
    raise InputError(f"table must be one of {', '.join(TABLES)}, got {name!r}")


class ResultExport:
    """The export and plot methods of `InteractionResult` (JSON, CSV tables, figures)."""

    def to_dict(self, *, warnings: list[str] | None = None) -> dict[str, Any]:
        """JSON-ready summary (the schema of ``fourail run --json``); never solves.

        Parameters
        ----------
        warnings : list of str, optional
            Warnings to list (default `warnings`).

        Returns
        -------
        dict
            ``speed_m_s``, ``period_bays``, ``harmonics``, ``wheels`` (index
            ``wheel`` from 0, position, static load, force extremes and
            components of each; amplitudes single-sided ``2|P~|``) and ``warnings``
            (``{"category": <FourailWarning subclass name>, "message": <text>}`` each).
        """
        wheels = []
        for l, w in enumerate(self.wheels):
            pmin, pmax = self.force_extremes(l)
            wheels.append({
                "wheel": l,
                "position_m": w.position,
                "static_load_n": w.static_load,
                "min_force_n": pmin,
                "max_force_n": pmax,
                "components": [c.to_dict() for c in self.components(l)],
            })
        return jsonable({
            "speed_m_s": self.speed,
            "period_bays": self.period_bays,
            "harmonics": self.harmonics,
            "wheels": wheels,
            "warnings": warnings_json(self.warnings() if warnings is None else warnings),
        })

    def to_json(self, **kwargs: Any) -> str:
        """`to_dict` as indented JSON text.

        Parameters
        ----------
        **kwargs
            Passed to `to_dict`.

        Returns
        -------
        str
        """
        return json.dumps(self.to_dict(**kwargs), indent=2)

    def table(self, name: str = "spectrum", **options: Any) -> list[Column]:
        """The columns of one of the result's tables.

        Parameters
        ----------
        name : {"spectrum", "history", "equivalent_roughness"}
            ``spectrum``: every wheel's components at ``f >= 0`` (``wheel,
            position_m, frequency_hz, amplitude_n, phase_rad, real_n,
            imag_n``); ``history``: the force position-histories (``x_m`` and
            ``force_wheel<l>_n``); ``equivalent_roughness``: Eq. (33)
            (``wheel, order, wavelength_m, level_db, real_m, imag_m``).
        **options
            For ``history``: ``bays`` (default 1) and ``samples_per_bay`` (200).

        Returns
        -------
        list of fourail.export.Column
        """
        return table_columns(self, name, **options)  # type: ignore[arg-type]

    def to_csv(self, path: str | os.PathLike, table: str = "spectrum", **options: Any) -> Path:
        """Write one table (see `table`) as CSV with the self-describing header of `fourail.export`.

        Parameters
        ----------
        path : path-like
            File to write.
        table : {"spectrum", "history", "equivalent_roughness"}
            Which table.
        **options
            Passed to `table`.

        Returns
        -------
        Path
            The path written.
        """
        title, notes = TABLES[table] if table in TABLES else (None, ())
        cols = self.table(table, **options)
        source = (f"fourail Fourier-series solution, {len(self.wheels)} wheel(s), {self.speed:g} m/s, "
                  f"N = {self.period_bays}, K = {self.harmonics}")
        return write_csv(path, cols, title=title, source=source, notes=notes)

    def plot(self, ax: Any = None, kind: str = "spectrum", **kwargs: Any) -> Any:
        """Draw the result with `fourail.plotting`.

        Parameters
        ----------
        ax : matplotlib Axes, optional
            Axes to draw on; a new figure is made when omitted.
        kind : {"spectrum", "history", "equivalent_roughness"}
            `fourail.plotting.plot_force_spectrum`, `plot_position_history`
            or `plot_equivalent_roughness`.
        **kwargs
            Passed to the plot function.

        Returns
        -------
        matplotlib.axes.Axes
        """
        from .. import plotting

        funcs = {"spectrum": plotting.plot_force_spectrum, "history": plotting.plot_position_history,
                 "equivalent_roughness": plotting.plot_equivalent_roughness}
        if kind not in funcs:
            raise InputError(f"plot kind must be one of {', '.join(funcs)}, got {kind!r}")
        return funcs[kind](self, ax=ax, **kwargs)
