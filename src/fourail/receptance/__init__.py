"""Receptances of the infinite rail on periodic discrete supports.

Public modules:

* `fourail.receptance.stationary` -- stationary harmonic load: point and
  transfer receptance at any positions (transfer matrices with Floquet waves;
  no wavenumber integral) and the Floquet multipliers of a bay.
* `fourail.receptance.moving` -- moving harmonic load: the quasi-receptance
  Fourier coefficients ``r_m(Omega; d)`` of paper Eq. (12), by the Floquet-pole
  residues (fast, pad/sleeper/ballast supports) or the adaptive wavenumber
  quadrature (reference, any support).
* `fourail.receptance.continuous` -- closed forms for a continuously supported
  beam (checks) and the critical speed.

Private modules (`_beam`, `_gauss_kronrod`, `_floquet`, `_contour`,
`_residues`) hold the kernels of the two moving-load methods.
"""

from .continuous import winkler_moving_receptance, winkler_stationary_receptance
from .moving import moving_receptance, quasi_receptance_block, quasi_receptance_blocks, receptance_scale
from .stationary import floquet_multipliers, stationary_receptance, transfer_receptance

__all__ = [
    "stationary_receptance",
    "transfer_receptance",
    "floquet_multipliers",
    "moving_receptance",
    "quasi_receptance_block",
    "quasi_receptance_blocks",
    "receptance_scale",
    "winkler_stationary_receptance",
    "winkler_moving_receptance",
]
