"""What the track feels: EN 15461 decay rates and pass-by responses at fixed points.

`decay`: the EN 15461 decay rate per 1/3-octave band and the decay of the propagating Floquet wave
(`track_decay_rates`, `DecayRates`); `limits`: the ISO 3095 minimum vertical limits; `fixed_points`:
rail, pad, sleeper and ballast responses at fixed points during a pass-by of a solved interaction
(`passby`, `PassBy`); `supercell`: the same on a super-cell track, every sleeper with its own support
(`supercell_passby`). Derivations: ``docs/theory.md`` Sections 8 and 11; results: ``docs/track_response.md``.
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
    "supercell_passby": "supercell",
}

__all__ = list(_EXPORTS)


__getattr__, __dir__ = lazy_exports(__name__, _EXPORTS, globals())
