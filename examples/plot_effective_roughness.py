"""
Equivalent roughness and total effective roughness in bands
===========================================================

A rolling-noise prediction needs the 1/3-octave spectrum of the roughness
that excites the wheel and rail. Two parts add up (in energy):

* the *actual* roughness, here random-phase realisations of the ISO 3095
  limit spectrum, periodic over 4 bays and cut at 2 cm;
* the roughness *equivalent* to the moving axle load on discrete supports
  (paper Sec. 4.1, Eq. 33): the parametric excitation at the sleeper-passing
  frequency and its harmonics.

The sum is the *total effective roughness*. The force they cause is given in
1/3-octave bands (dB of the rms re 1 N), as mean and standard deviation over
the realisations. ``fourail.compute_bands(case)`` computes both for every
roughness realisation of a case; it is what ``fourail bands`` prints.
"""

import fourail
from fourail.plotting import save
from fourail.roughness import load_spectrum_preset, spectrum_realisations

track, wheel, speed = fourail.paper_track(), fourail.paper_wheel(), 40.0
iso = load_spectrum_preset("iso3095")
profiles = spectrum_realisations(iso, 4, track.sleeper_spacing, seed=1, realisations=3, shortest_wavelength=0.02)
title = "Paper track, ISO 3095 roughness, 3 realisations"
case = fourail.Case(track, wheel, speed, profiles[0], roughness_realisations=tuple(profiles),
                    solver=fourail.SolverSettings(harmonics=40), title=title)

# %%
# One solver, three realisations: the receptance blocks are computed and
# factorised once, each realisation is then a pair of triangular solves. The
# force bands of each realisation are ``levels.forces``, their mean and
# standard deviation ``levels.statistics``.

levels = fourail.compute_bands(case)
print(levels)
stats = levels.statistics
for band in stats.to_dict()["bands"][:: 3]:
    print(f"{band['nominal_hz']:7g} Hz  {band['mean_db']:6.1f} dB re 1 N  (s.d. {band['std_db']:.1f} dB)")
save(stats.plot(title=title), "force_bands.png")

# %%
# The total effective roughness (energy mean over the realisations) with its
# two parts. In the band of the sleeper spacing (63 cm, the sleeper-passing
# frequency 66.7 Hz at 40 m/s) the equivalent roughness of the moving axle
# load is the total; at shorter wavelengths it lies 10 to 40 dB below the
# ISO 3095 roughness, which then sets the total.

total = levels.effective_roughness
print(total)
save(total.plot(title=title), "effective_roughness.png")
