"""What the track feels: EN 15461 decay rates and pass-by responses at fixed points.

Public modules:

* `fourail.track_response.decay` -- the EN 15461 track decay rate per
  one-third-octave band from the transfer mobility, with the decay of the
  propagating Floquet wave (`track_decay_rates`, `DecayRates`).
* `fourail.track_response.limits` -- the ISO 3095 minimum vertical limits
  (data file ``fourail/data/iso3095_decay_limits.csv`` with its source).
* `fourail.track_response.fixed_points` -- rail, pad, sleeper and ballast
  responses at fixed points during a pass-by, from a solved
  `fourail.results.InteractionResult` (`passby`, `PassBy`).
"""

from __future__ import annotations

from ..lazy import lazy_exports

#: Public name -> submodule that defines it (imported on first use).
_EXPORTS = {
    "DecayRates": "decay",
    "EN15461_POSITIONS_BAYS": "decay",
    "decay_rate": "decay",
    "track_decay_rates": "decay",
    "iso3095_decay_limits": "limits",
    "PassBy": "fixed_points",
    "passby": "fixed_points",
}

__all__ = list(_EXPORTS)


__getattr__, __dir__ = lazy_exports(__name__, _EXPORTS, globals())
