"""
A measured roughness profile
============================

A railhead roughness measurement (a trolley record along the rail) is a list
of positions and heights. fourail treats the roughness as periodic over ``N``
sleeper bays, so one measured stretch of ``N L`` becomes one period.

This example has no measurement file to ship, so it first *makes* one: a
random-phase realisation of the ISO 3095 limit spectrum raised by 6 dB,
sampled every 2 mm over 8 bays (4.8 m), starting off a sleeper and including
the end point as a real record would. It writes it as a two-column CSV
``x_m,z_m`` and from then on uses only that file, as you would with your own.
"""

import dataclasses

import numpy as np

import fourail
from fourail import plotting
from fourail.io import read_profile_csv, write_profile_csv
from fourail.roughness import Profile, RoughnessSpectrum, analyse_profile, load_spectrum_preset, realise_profile

L, N = 0.6, 8  # sleeper spacing [m], bays in the measured stretch
iso = load_spectrum_preset("iso3095")
rougher = RoughnessSpectrum(wavelength_m=iso.wavelength_m, level_db=tuple(v + 6.0 for v in iso.level_db),
                            source="ISO 3095 limit + 6 dB")
x_grid, z_grid = realise_profile(rougher, N * L, seed=7)
x_meas = 0.137 + np.arange(0.0, N * L + 1e-9, 0.002)  # a record from x = 0.137 m, end point included
z_meas = np.interp(x_meas, x_grid, z_grid, period=N * L)
write_profile_csv("measured_profile.csv", x_meas, z_meas, source="synthetic record (ISO 3095 + 6 dB)")

# %%
# Read the record and make it one period of the roughness. The samples are
# not on fourail's grid (``x_i = i N L / n`` from a sleeper), so they are
# resampled (periodic cubic spline); wavelengths shorter than 2 cm (the
# contact patch, paper Eq. 5) are removed, and the solver warns how much of
# the record's rms that leaves out (``InputDroppedWarning``).

x, z = read_profile_csv("measured_profile.csv")
profile = Profile.from_samples(x, z, N, L, shortest_wavelength=0.02, resample=True)
print(f"{x.size} samples over {x[-1] - x[0]:.3f} m, rms {1e6 * np.sqrt(np.mean(z ** 2)):.2f} um")

# %%
# Its 1/3-octave spectrum against the ISO 3095 limit (the analysis of the
# samples themselves, before the 2 cm cut).

measured = analyse_profile(x[:-1], z[:-1], N * L, source="measured record")
limit = dataclasses.replace(iso, source="ISO 3095 limit")  # a short legend label
ax = plotting.plot_spectrum([measured, limit], speed=40.0)  # each line labelled by its source
plotting.save(ax, "measured_spectrum.png")

# %%
# The contact force over the measured stretch at 40 m/s. ``K`` must reach the
# 2 cm wavelength: ``L/(K+1) < 0.02 m`` needs ``K >= 30``.

case = fourail.Case(fourail.paper_track(), fourail.paper_wheel(), 40.0, profile,
                    solver=fourail.SolverSettings(harmonics=40), title="Measured roughness, 40 m/s")
result = fourail.solve(case)
pmin, pmax = result.force_extremes(0)
print(result)
print(f"contact force between {pmin / 1e3:.1f} and {pmax / 1e3:.1f} kN over {N} bays")
plotting.save(result.plot(kind="history", bays=N, title=case.title), "measured_history.png")
