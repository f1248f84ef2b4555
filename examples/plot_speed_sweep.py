"""
Speed sweep at a harmonic roughness
===================================

How does the dynamic force at one roughness frequency change with speed? A
harmonic sweep solves, for each excitation frequency ``f``, a harmonic
roughness of wavelength ``c/f`` (1 um amplitude here) and keeps the force
component at ``f``. The frequencies are grouped by their roughness period
(``L f / c = k + n/N``), so each group shares one set of factorised block
systems. Force levels are dB of the rms re 1 N, ``20 log10(F_rms / 1 N)``.

``fourail.sweep(case)`` is ``fourail sweep``: the speeds, frequencies and
amplitude are the case's ``[sweep]`` table (here built in Python with
``fourail.io.sweep_table.sweep_setup``, which checks it as the case-file
reader does), and it runs ``fourail.solver.sweep_speeds`` over the speeds.

``FOURAIL_EXAMPLES_QUICK=1`` (the test suite and the site build) uses 16
frequencies instead of 120.
"""

import os

import numpy as np

import fourail
from fourail import plotting
from fourail.io.sweep_table import sweep_setup

quick = os.environ.get("FOURAIL_EXAMPLES_QUICK") == "1"
frequencies = np.geomspace(100.0, 3000.0, 16 if quick else 120)  # Hz
table = {"speeds": [20.0, 40.0, 80.0], "frequencies": frequencies.tolist(), "amplitude": 1e-6}  # m/s, Hz, m
case = fourail.Case(fourail.paper_track(), fourail.paper_wheel(), 40.0, sweep=sweep_setup(table, 40.0),
                    title="Paper track and wheel, 1 um harmonic roughness")
result = fourail.sweep(case, jobs=1)  # jobs=2: the speeds in two worker processes
print(result)
sweeps = result.sweeps  # one HarmonicSweep per speed
for sw in sweeps:
    level = sw.level_db_rms(0)
    i = int(level.argmax())
    print(f"{sw.speed:4.0f} m/s: largest {level[i]:.1f} dB re 1 N at {sw.frequency_hz[i]:.0f} Hz")

# %%
# Below 1 kHz the speeds give nearly the same curve: a broad peak near 230 Hz
# (the wheel mass bouncing on the track) and a trough near 500 Hz. The force
# there is set by the wheel and the track's receptance; the speed enters only
# through the moving load. Near the pinned-pinned frequency of the rail
# (about 1 kHz on this track) the curves part: there the discrete supports
# matter and the wheel sees the bay pass at a rate that depends on the speed.

ax = plotting.plot_sweep(sweeps, wheel=0, title=case.title)
plotting.save(ax, "speed_sweep.png")
