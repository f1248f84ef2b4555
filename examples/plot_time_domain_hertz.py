"""
Time-domain cross-check, Hertz contact and loss of contact
==========================================================

The Fourier-series method is linear: the contact spring pulls as well as
pushes. fourail also contains an independent finite-element time-domain model
of the same wheel and track (Timoshenko rail elements, discrete pads,
sleepers and ballast, absorbing ends) that can use the nonlinear Hertz law
``P = C_H delta^1.5`` and lets the wheel leave the rail.

1. At a small roughness both methods agree (linear contact; both with
   viscous damping, the one kind that maps exactly to dashpots).
2. At a large roughness the Fourier series predicts a negative (tensile)
   contact force and warns that the linear model is not valid; the Hertz
   time-domain run shows how long the wheel is off the rail.

``FOURAIL_EXAMPLES_QUICK=1`` (the test suite and the site build) uses a coarse
mesh (6 elements per bay, 1 kHz resolved, 0.02 s lead-in, 2 periods); the
full settings (20 elements per bay, 3 kHz, 0.3 s lead-in, 4 periods) take
about 20 s.
"""

import os

import fourail
from fourail import plotting
from fourail.io import TimeDomainOptions
from fourail.roughness import Harmonic

quick = os.environ.get("FOURAIL_EXAMPLES_QUICK") == "1"
if quick:
    mesh = dict(elements_per_bay=6, max_frequency=1000.0, lead_in_time=0.02, lead_in_max_frequency=1000.0,
                margin_bays=10)
    periods = 2
else:
    mesh = dict(elements_per_bay=20, max_frequency=3000.0, lead_in_time=0.3)
    periods = 4
# the [timedomain] table of a case: keyword arguments of fourail.TimeDomainSettings and the periods run
timedomain = TimeDomainOptions(settings=tuple(sorted(mesh.items())), periods=periods)
track = fourail.paper_track().with_damping("viscous")  # dashpots c = eta k / omega_ref, f_ref = 1 kHz
wheel = fourail.paper_wheel()
speed = 20.0
wavelength = speed / 250.0  # 250 Hz at 20 m/s; L / lambda = 7.5: a period of 2 bays


def case_with(amplitude):
    """The wheel at 20 m/s on a harmonic roughness of `amplitude` [m], K = 20."""
    return fourail.Case(track, wheel, speed, Harmonic(amplitude=amplitude, wavelength=wavelength),
                        solver=fourail.SolverSettings(harmonics=20), timedomain_options=timedomain,
                        title=f"{amplitude * 1e6:g} um roughness at 250 Hz, 20 m/s")


# %%
# A 20 um roughness: the three largest force components of both methods
# (linear contact), by ``fourail.cross_check`` (``fourail crosscheck``). With
# the full settings they differ by 0.0 %, 0.1 % and 4.4 % (the 33 Hz
# component, the roughness period, still carries some of the start-up
# transient); the quick run's coarse mesh and short lead-in give 0.7 %, 2.8 %
# and about 30 %.

check = fourail.cross_check(case_with(20e-6))
rows = sorted(check.components(0), key=lambda r: -r["fourier_amplitude_n"])
for row in rows[:3]:
    print(f"{row['frequency_hz']:7.1f} Hz  Fourier {row['fourier_amplitude_n']:8.0f} N  "
          f"time domain {row['timedomain_amplitude_n']:8.0f} N  difference {100 * row['relative_difference']:.1f} %")

# %%
# A 120 um roughness: the Fourier series (linear contact) against the
# time-domain model with Hertz contact (``fourail simulate --contact
# hertz``). The linear solution goes far below zero (a
# ``ContactLossWarning`` is issued); with Hertz contact the force stays at
# zero while the wheel is off the rail.

large = case_with(120e-6)
linear = fourail.solve(large)
hertz = fourail.simulate(large, contact="hertz").result  # the TimeDomainResult of the run
x, p_hertz = hertz.position_history(0)
last = x >= x[-1] - linear.period_bays * track.sleeper_spacing  # the last roughness period (2 bays)
x, p_hertz = x[last], p_hertz[last]
p_linear = linear.position_history(x, 0)
print(f"Fourier series, linear contact: {p_linear.min() / 1e3:.1f} to {p_linear.max() / 1e3:.1f} kN")
print(f"time domain, Hertz contact:     {p_hertz.min() / 1e3:.1f} to {p_hertz.max() / 1e3:.1f} kN, "
      f"off the rail {100 * hertz.loss_of_contact(0):.0f} % of the time")
ax = plotting.new_axes()
ax.plot(x, p_linear / 1e3, "-", label="Fourier series, linear contact")
ax.plot(x, p_hertz / 1e3, "--", label="time domain, Hertz contact")
plotting.mark_sleepers(ax, x[0], x[-1], track.sleeper_spacing)
ax.set_xlabel("wheel position x [m]")
ax.set_ylabel("contact force P [kN]")
ax.set_title(large.title)
ax.legend(loc="upper left", bbox_to_anchor=(1.01, 1.0))
plotting.save(ax, "hertz_contact.png")
