"""Roughness and corrugation growth by wear, pass after pass, with the factorised block systems reused.

`WearLaw` is the frictional-power wear law (creepage, traction coefficient,
wear coefficient, non-steady tangential response); `Traffic` one wheel set
at one speed with its passes per cycle; `GrowthModel` keeps the factorised
systems of every traffic entry on one roughness period and gives the wear
of a cycle. `growth_rates` linearises one cycle into an affine map of the
roughness coefficients, block by block, and returns its eigenvalues as
growth rates (`GrowthRates`); `evolve` applies the full wear law pass group
by pass group (`GrowthEvolution`).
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
