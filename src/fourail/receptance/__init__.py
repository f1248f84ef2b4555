"""Receptances of the infinite rail on periodic discrete supports.

* :mod:`.beam` -- free-beam dynamic stiffness in the wavenumber domain and its
  closed-form lattice sum.
* :mod:`.stationary` -- stationary harmonic point load (transfer matrices with
  Floquet waves; no wavenumber integral).
* :mod:`.moving` -- moving harmonic load: the quasi-receptance Fourier
  coefficients ``r_m(Omega; d)`` of paper Eq. (12).
* :mod:`.continuous` -- closed forms for a continuously supported beam (checks).
"""
