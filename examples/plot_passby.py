"""
Pass-by: what the track feels
=============================

As a train passes, a point on the rail and a sleeper see the wheel loads
arrive and leave. ``fourail.compute_passby(case, positions, sleepers)``
(``fourail passby``) solves the interaction and gives at fixed points the
rail displacement, velocity and acceleration, the
rail-pad force and, for each chosen sleeper, its motion and the ballast force
(total elastic + damping force, positive in compression) over the whole pass,
with 1/3-octave levels. This example passes the paper's four-wheel
locomotive at 40 m/s over a rail with a 5 um harmonic roughness at 500 Hz.

``FOURAIL_EXAMPLES_QUICK=1`` (the test suite and the site build) samples the
pass at 24 points per bay, gives bands up to 630 Hz and starts and ends it 10
bays from the wheels (default: the sampling the solution needs up to 5 kHz,
30 bays): those options belong to ``fourail.track_response.passby``, which
evaluates a solved interaction (``fourail.solve(case)``) at the fixed
points, the step that ``compute_passby`` runs with its defaults.
"""

import os

import fourail
from fourail.plotting import plot_passby_bands, save
from fourail.roughness import Harmonic
from fourail.track_response import passby

roughness = Harmonic(amplitude=5e-6, wavelength=40.0 / 500.0)  # 500 Hz at 40 m/s
case = fourail.Case(fourail.paper_track(), fourail.paper_locomotive(), 40.0, roughness,
                    solver=fourail.SolverSettings(harmonics=30), title="Paper locomotive, 5 um roughness at 500 Hz")
quick = os.environ.get("FOURAIL_EXAMPLES_QUICK") == "1"
if quick:
    pb = passby(case.track, fourail.solve(case), positions=[0.3], sleepers=[0], settings=case.solver,
                samples_per_bay=24, margin_bays=10.0, fmax=630.0)
else:
    pb = fourail.compute_passby(case, positions=[0.3], sleepers=[0])  # mid-span x = 0.3 m; sleeper j = 0
print(pb)
data = pb.to_dict()
rail, sleeper = data["rail"][0], data["sleepers"][0]
print(f"rail at x = 0.3 m: peak displacement {1e3 * rail['peak_displacement_m']:.3f} mm, "
      f"rms velocity {1e3 * rail['rms_velocity_m_s']:.2f} mm/s")
print(f"sleeper 0: peak ballast force {sleeper['peak_ballast_force_n'] / 1e3:.1f} kN "
      f"({sleeper['ballast_force_amplification']:.3f} x the static {sleeper['static_peak_ballast_force_n'] / 1e3:.1f} kN)")

# %%
# The rail displacement at mid-span and the ballast force under sleeper 0
# during the pass: the four wheels (two bogies) are marked, and the force
# figure shows the sleeper's static peak (``c -> 0``) beside the dynamic one.
# ``index=None`` draws every rail point (or sleeper) asked for, a panel each,
# as ``fourail passby --out`` does.

save(pb.plot(quantity="rail_displacement", title=case.title), "passby_rail_displacement.png")
save(pb.plot(quantity="ballast_force", title=case.title), "passby_ballast_force.png")

# %%
# 1/3-octave velocity levels over the pass (dB re 1e-9 m/s) of the rail and
# the sleeper. The roughness line at 500 Hz stands out in both (the dotted
# line marks it: the roughness's cut-off, its shortest wavelength at 40 m/s);
# above it (with the full settings, up to 5 kHz) only the moving axle load
# excites the track, and the sleeper, isolated by the pad, moves far less
# than the rail.

save(plot_passby_bands(pb, title=case.title), "passby_bands.png")
