"""Receptances of the infinite rail on periodic discrete supports.

Public modules:

* `fourail.receptance.stationary` -- stationary harmonic load: point
  receptance and the Floquet multipliers of a bay (no wavenumber integral).
* `fourail.receptance.transfer` -- stationary harmonic load: transfer
  receptance, mobility and accelerance between any positions.
* `fourail.receptance.supercell` -- stationary harmonic load on a track whose
  supports and rail dampers repeat every ``S`` bays: transfer receptance and
  the Floquet multipliers of the super-cell.
* `fourail.receptance.moving` -- moving harmonic load: the quasi-receptances
  ``r_m(Omega; d)`` of paper Eq. (12), by Floquet-pole residues (fast,
  pad/sleeper/ballast supports) or wavenumber quadrature (reference, any
  support).
* `fourail.receptance.supercell_moving` -- moving harmonic load on a
  super-cell track: quasi-receptances in harmonics of ``c/S_L`` by
  wavenumber quadrature (the reference; theory Section 11; the residue
  method on super-cells is `quasi_receptance_block`'s default).
* `fourail.receptance.fields` -- moving-load blocks contracted with load
  amplitudes at many offsets (the response field around passing wheels).
* `fourail.receptance.passage` -- moving loads seen from the fixed track:
  the rail's and sleepers' fixed-frame spectra and their band energies over
  a pass, exact from the wavenumber representation (rolling noise).
* `fourail.receptance.continuous` -- closed forms for a continuously supported
  (Winkler) beam (checks) and the one critical speed of a track.

Private modules: `_bay`, `_loaded_bay` (stationary); `_kernel`,
`_gauss_kronrod` (shared by the two moving-load methods); `_quadrature`
(reference method); `_floquet`, `_pole_search`, `_completeness`, `_contour`,
`_residue_sums`, `_residues` (residue method); `_beam` (free rail and its
lattice sums); `_phased_lattice` (lattice sums with phases over a
super-cell); `_supercell_chain` (a super-cell's chain of segments);
`_supercell_quadrature` (its wavenumber quadrature); `_supercell_floquet`,
`_supercell_poles`, `_supercell_residues` (its residue method);
`_foundation` (Winkler foundations). Derivations:
``docs/theory.md`` Sections 2-4, 7 and 11.
"""

from __future__ import annotations

from ..lazy import lazy_exports

#: Public name -> submodule that defines it (imported on first use).
_EXPORTS = {
    "critical_speed": "continuous",
    "winkler_moving_receptance": "continuous",
    "winkler_stationary_receptance": "continuous",
    "moving_receptance": "moving",
    "quasi_receptance_block": "moving",
    "quasi_receptance_blocks": "moving",
    "quasi_receptance_blocks_batch": "moving",
    "receptance_scale": "moving",
    "quasi_receptance_fields": "fields",
    "floquet_multipliers": "stationary",
    "stationary_receptance": "stationary",
    "transfer_receptance": "transfer",
    "transfer_mobility": "transfer",
    "transfer_accelerance": "transfer",
    "supercell_transfer_receptance": "supercell",
    "supercell_floquet_multipliers": "supercell",
    "supercell_receptance_block": "supercell_moving",
    "supercell_critical_speed": "supercell_moving",
    "pass_energies": "passage",
    "PassEnergies": "passage",
}

__all__ = [
    "stationary_receptance",
    "transfer_receptance",
    "transfer_mobility",
    "transfer_accelerance",
    "floquet_multipliers",
    "supercell_transfer_receptance",
    "supercell_floquet_multipliers",
    "supercell_receptance_block",
    "supercell_critical_speed",
    "moving_receptance",
    "quasi_receptance_block",
    "quasi_receptance_blocks",
    "quasi_receptance_blocks_batch",
    "quasi_receptance_fields",
    "pass_energies",
    "PassEnergies",
    "receptance_scale",
    "critical_speed",
    "winkler_stationary_receptance",
    "winkler_moving_receptance",
]


__getattr__, __dir__ = lazy_exports(__name__, _EXPORTS, globals())
