"""Roughness and corrugation growth by wear, pass after pass, with the factorised block systems reused.

`WearLaw` (frictional-power wear), `Traffic` (a wheel set at a speed, its passes per cycle) and
`GrowthModel` (the factorised systems of every traffic entry on one roughness period, the wear of a
cycle); `growth_rates` gives the eigenvalues of the linearised map of one cycle (`GrowthRates`), `evolve`
applies the full wear law pass group by pass group (`GrowthEvolution`). Theory: ``docs/theory.md``
Section 9; results: ``docs/growth.md``.
"""

from __future__ import annotations

from ..lazy import lazy_exports

#: Public name -> submodule that defines it (imported on first use).
_EXPORTS = {
    "WearLaw": "wear",
    "Traffic": "model",
    "GrowthModel": "model",
    "growth_rates": "rates",
    "moving_roughness_rates": "rates",
    "GrowthRates": "results",
    "GrowthEvolution": "results",
    "evolve": "evolution",
    "roughness_lines": "evolution",
}

__all__ = list(_EXPORTS)


__getattr__, __dir__ = lazy_exports(__name__, _EXPORTS, globals())
