"""ISO 3095 minimum limits of the vertical track decay rate, read from ``fourail/data/iso3095_decay_limits.csv``.

The file names its source and the status of every value; an empty cell is an unknown limit (None).
"""

from __future__ import annotations

from importlib import resources

__all__ = ["iso3095_decay_limits", "limit_at"]

_FILE = "iso3095_decay_limits.csv"


def iso3095_decay_limits() -> dict[float, float | None]:
    """The vertical decay-rate limits per nominal band centre.

    Returns
    -------
    dict of float to float or None
        Nominal 1/3-octave centre [Hz] -> minimum vertical decay rate [dB/m], None where unknown.
    """
    text = (resources.files("fourail") / "data" / _FILE).read_text(encoding="utf-8")
    out: dict[float, float | None] = {}
    rows = [r for r in text.splitlines() if r.strip() and not r.startswith("#")]
    for row in rows[1:]:
        f, _, v = row.partition(",")
        out[float(f)] = float(v) if v.strip() else None
    return out


def limit_at(nominal_hz: float) -> float | None:
    """The vertical limit [dB/m] of the band with nominal centre ``nominal_hz`` [Hz], or None.

    Parameters
    ----------
    nominal_hz : float
        Nominal band centre [Hz] (e.g. 1000, 1250).

    Returns
    -------
    float or None
        None outside the tabulated bands or where unknown.
    """
    return iso3095_decay_limits().get(float(nominal_hz))
