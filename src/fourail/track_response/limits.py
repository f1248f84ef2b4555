"""ISO 3095 minimum limits of the vertical track decay rate, read from ``fourail/data/iso3095_decay_limits.csv``.

The data file names its source (edition and figure of the standard) and the
status of every value; an empty cell is an unknown limit and reads as None.
Units: band centres in Hz (nominal), limits in dB/m.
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
        Nominal one-third-octave centre [Hz] -> minimum vertical decay rate
        [dB/m], None where the data file gives no value.
    """
    text = (resources.files("fourail") / "data" / _FILE).read_text(encoding="utf-8")
    out: dict[float, float | None] = {}
    rows = [r for r in text.splitlines() if r.strip() and not r.startswith("#")]
    for row in rows[1:]:
        f, _, v = row.partition(",")
        out[float(f)] = float(v) if v.strip() else None
    return out


def limit_at(nominal_hz: float) -> float | None:
    """The vertical limit [dB/m] of the band with nominal centre `nominal_hz`, or None.

    Parameters
    ----------
    nominal_hz : float
        Nominal band centre [Hz] (e.g. 1000, 1250).

    Returns
    -------
    float or None
        The limit, None outside the tabulated bands or where it is unknown.
    """
    return iso3095_decay_limits().get(float(nominal_hz))
