"""
Roughness and corrugation growth by wear
========================================

Rail roughness is not fixed: every wheel that rolls over the rail with some
creepage wears it, and where the wear varies along the rail in step with
the roughness the roughness grows (or is worn away). fourail predicts this
with the wheels of the Fourier-series solution moving over the discrete
supports, so the moving-axle-load excitation and the coupling between
wheels are part of it. The wear law is frictional power (depth rate
``k_w τ v_slip``) with a steady creepage ``ξ0`` and a traction coefficient
``f_T``; the method is in the theory page (Section 9) and the physics of the
paper track in :doc:`../growth`.

First the growth rates: one pass of the traffic, linearised, is an affine
map of the roughness coefficients, and its eigenvalues give the rate at
which each roughness pattern grows, in dB per 10^6 axle passes. The same
wear law applied to the classical moving-roughness model (a stationary
wheel on a stationary track, the roughness pulled through the contact) is
drawn beside it. ``fourail.compute_growth_rates(case)`` is ``fourail growth
--rates``, ``fourail.evolve_roughness(case)`` is ``fourail growth``; the
wear law and the traffic are the case's ``[wear]`` and ``[[traffic]]``
tables (``fourail.io.growth_table``), here built in Python.

``FOURAIL_EXAMPLES_QUICK=1`` (the test suite and the site build) truncates
at ``K = 20`` instead of 50 (wavelengths down to 30 mm instead of 12 mm) and
runs the evolution in 10 pass groups instead of 50.
"""

import os

import fourail
from fourail.growth import Traffic, WearLaw
from fourail.io.growth_table import GrowthSetup
from fourail.plotting import save
from fourail.roughness import Profile, load_spectrum_preset, realise_profile

quick = os.environ.get("FOURAIL_EXAMPLES_QUICK") == "1"
K = 20 if quick else 50
updates = 10 if quick else 50
N = 20  # roughness period: 20 sleeper bays (12 m)
track = fourail.paper_track()
wheel = fourail.paper_wheel()
traffic = (Traffic((wheel,), 40.0),)  # one wheel at 40 m/s, one pass per traffic cycle


def growth_case(law, roughness=None, title=""):
    """The paper wheel at 40 m/s wearing the paper track by `law`, period N bays, truncation K."""
    return fourail.Case(track, wheel, 40.0, roughness, solver=fourail.SolverSettings(harmonics=K),
                        growth=GrowthSetup(wear=law, traffic=traffic, period_bays=N), title=title)


# The default relaxation length of the tangential force is the Hertz
# semi-axis a along the rail (the tangential force lags a fast change of the
# normal force); relaxation_length=0 makes the tangential force follow at once.
for relaxation in (0.0, None):
    law = WearLaw(wear_coefficient=1e-13, creepage=0.003, traction_coefficient=0.3,
                  relaxation_length=relaxation)
    title = "Paper track and wheel, relaxation length " + ("a" if relaxation is None else f"{relaxation:g} m")
    rates = fourail.compute_growth_rates(growth_case(law, title=title))
    fast = rates.fastest()
    print(law)
    print(f"  fastest growth {fast['rate_db_per_million_passes']:.1f} dB per 10^6 passes at "
          f"{fast['wavelength_m'] * 1e3:.1f} mm ({fast['frequency_hz']:.0f} Hz at 40 m/s)")
print(f"mean wear {rates.mean_wear_mm_per_million_passes:.2f} mm per 10^6 axle passes")
ax = rates.plot()  # titled with the case and its traffic
save(ax, "growth_rates.png")

# %%
# With the steady tangential force (relaxation length 0) a band near 1.1 kHz
# grows fast; the lag of the tangential force suppresses it.
#
# The evolution applies the full (nonlinear) wear law to a measured or
# realised profile, pass group by pass group, re-solving the interaction
# each time with the factorised systems kept. Here the initial profile is
# a random-phase realisation of the ISO 3095 limit spectrum over the 12 m
# period, kept down to the shortest wavelength the truncation resolves
# (``L / K``: the library warns that the shorter part is not used), and
# 10^6 axle passes are run.

L = track.sleeper_spacing
x, z = realise_profile(load_spectrum_preset("iso3095"), N * L, seed=3)
initial = Profile.from_samples(x, z, N, L, shortest_wavelength=L / K)
evolution = fourail.evolve_roughness(growth_case(law, initial, "Paper track and wheel, ISO 3095 roughness over 12 m"),
                                     passes=1e6, updates=updates, at=[2e5, 1e6])
print(evolution)
for w in evolution.warnings():
    print("warning:", w)
ax = evolution.plot()
save(ax, "growth_spectra.png")
