"""The reference paper's Tables 2 and 3 from ``data/paper_tables.toml``: comparison targets, read by no computation."""

from __future__ import annotations

import tomllib
from functools import lru_cache
from importlib import resources
from typing import Any

__all__ = ["paper_table2", "paper_table3", "PAPER_TABLES_SOURCE"]


@lru_cache(maxsize=1)
def _tables() -> dict[str, Any]:
    path = resources.files("fourail") / "data" / "paper_tables.toml"
    with path.open("rb") as fh:
        return tomllib.load(fh)


#: Where the numbers come from.
PAPER_TABLES_SOURCE = "Reference paper, Table 2 (Sec. 4.2.1) and Table 3 (Sec. 4.2.2)"


def paper_table2() -> dict[float, tuple[float, float, float]]:
    """Table 2: speed [m/s] -> first three smooth-rail force components [% of the static load].

    Returns
    -------
    dict
        ``{20.0: (1.4, 0.4, 0.0), 40.0: (2.0, 0.6, 0.4), ...}``.
    """
    return {float(r[0]): (float(r[1]), float(r[2]), float(r[3])) for r in _tables()["table2"]["rows"]}


def paper_table3() -> dict[tuple[float, float], tuple[float, int, int, int] | None]:
    """Table 3: (frequency [Hz], speed [m/s]) -> (wavelength [m], k, N, n), None where the paper prints "-".

    Returns
    -------
    dict
    """
    t = _tables()["table3"]
    out: dict[tuple[float, float], tuple[float, int, int, int] | None] = {
        (float(r[0]), float(r[1])): (float(r[2]), int(r[3]), int(r[4]), int(r[5])) for r in t["rows"]
    }
    for f, c in t["missing"]:
        out[(float(f), float(c))] = None
    return out
