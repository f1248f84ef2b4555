"""
A hanging sleeper and rail dampers: the tracks engineers build
==============================================================

Real tracks are not perfectly periodic. A sleeper that has lost its ballast
support (a *hanging* or voided sleeper) lets the rail sag over it, and rail
dampers (tuned masses clipped to the rail) are bought for the decay rate they
add. fourail describes both as a *super-cell*: supports and dampers that
repeat every ``S`` bays (``[track.supercell]``, ``[[track.dampers]]`` in a
case file; `fourail.Supercell` in the library).

1. The EN 15461 decay rates with a 3 kg damper tuned to 1 kHz at every
   mid-span (``fourail.compute_decay_rates``).
2. A paper wheel at 40 m/s over a hanging sleeper every five bays, by the
   time-domain model (``fourail.simulate``): the force now repeats every
   super-cell, at c/(5L) = 13.3 Hz and its multiples.
3. The same by the Fourier series on the super-cell (``fourail.solve``),
   line by line against the time-domain model.
4. What the hanging sleeper's neighbours carry as the wheel passes
   (``fourail.compute_passby``): every sleeper with its own support.

``FOURAIL_EXAMPLES_QUICK=1`` (the test suite and the site build) uses 4
frequencies per decay band and a coarse mesh (5 elements per bay, 1 kHz).
"""

import os

import fourail
from fourail import plotting
from fourail.plotting import save

quick = os.environ.get("FOURAIL_EXAMPLES_QUICK") == "1"
per_band = 4 if quick else 24
plain = fourail.load_case()
dampers = fourail.load_case(overrides={"track": {"dampers": [
    {"position": 0.3, "mass": 3.0, "tuned_frequency": 1000.0, "loss_factor": 0.35}]}})
a = fourail.compute_decay_rates(plain, fmin=100.0, fmax=5000.0, per_band=per_band)
b = fourail.compute_decay_rates(dampers, fmin=100.0, fmax=5000.0, per_band=per_band)
print(f"{'band [Hz]':>9} {'paper track':>12} {'with dampers':>13}  [dB/m]")
for f, x, y in zip(a.nominal_hz, a.decay_rate_db_per_m, b.decay_rate_db_per_m):
    print(f"{f:9g} {x:12.2f} {y:13.2f}")
ax = a.plot(label="paper track", floquet=False)
b.plot(ax=ax, label="3 kg dampers, 1 kHz, every mid-span", floquet=False)
ax.set_title("EN 15461 decay rates, rail dampers")
save(ax, "decay_rates_dampers.png")

# %%
# The dampers act around their tuning: the 1 kHz band decays eight times
# faster, the low bands hardly change. A hanging sleeper is a ballast of
# almost no stiffness under one sleeper of the super-cell; the time-domain
# model builds every sleeper with its own support.

mesh = ({"elements_per_bay": 5, "max_frequency": 1000.0, "lead_in_max_frequency": 1000.0} if quick
        else {"elements_per_bay": 10, "max_frequency": 1500.0})
hanging_track = {"damping": "viscous", "supercell": {"bays": 5, "sleepers": [
    {"index": 0, "ballast": {"stiffness": 5e3}}]}}
hanging = fourail.load_case(overrides={
    "title": "A hanging sleeper every five bays, 40 m/s", "track": hanging_track,
    "timedomain": {**mesh, "margin_bays": 60, "absorbing_bays": 15, "periods": 2, "harmonics": 6}})
uniform = fourail.load_case(overrides={"track": {"damping": "viscous"},  # ten bays of 0.6 m: the same 6 m
                                      "timedomain": {**mesh, "margin_bays": 30, "absorbing_bays": 15, "periods": 10}})
runs = {"hanging sleeper every 5 bays": fourail.simulate(hanging).result,
        "every sleeper supported": fourail.simulate(uniform).result}
for name, r in runs.items():
    lines = ", ".join(f"{c.frequency_hz:.1f} Hz {c.amplitude_n / 1e3:.2f} kN" for c in r.harmonics(n_harmonics=5)[0]
                      if c.amplitude_n > 10.0)
    x, p = r.position_history(0)
    print(f"{name}: {p.min() / 1e3:.1f} .. {p.max() / 1e3:.1f} kN; {lines}")

ax = plotting.new_axes()
for name, r in runs.items():
    x, p = r.position_history(0)
    last = x >= x[-1] - 3.0  # the last super-cell (3 m)
    ax.plot(x[last], p[last] / 1e3, label=name)
plotting.mark_sleepers(ax, float(x[last][0]), float(x[last][-1]), 0.6)
ax.set_xlabel("wheel position x [m] (hanging sleepers at multiples of 3 m)")
ax.set_ylabel("contact force P [kN]")
ax.set_title(hanging.title)
ax.legend(loc="upper left", bbox_to_anchor=(1.01, 1.0), title="time-domain model,\nviscous damping, 1 kHz")
plotting.save(ax, "hanging_sleeper_force.png")

# %%
# The Fourier series solves the same wheel on the super-cell: its lines are
# harmonics of c/(5L) (``solver.harmonics`` counts them: 75 reach 1 kHz). They
# agree with the time-domain model's to a few newtons.

on_cell = fourail.load_case(overrides={"title": hanging.title, "track": hanging_track, "solver": {"harmonics": 75}})
series = fourail.solve(on_cell)
td = runs["hanging sleeper every 5 bays"]
td_lines = {round(c.frequency_hz, 3): c.amplitude_n for c in td.harmonics(n_harmonics=8)[0]}
print(f"{'line [Hz]':>9} {'Fourier [N]':>12} {'time domain [N]':>16}")
for comp in series.components(0):
    key = round(comp.frequency_hz, 3)
    if key in td_lines:
        print(f"{comp.frequency_hz:9.2f} {comp.amplitude_n:12.1f} {td_lines[key]:16.1f}")

# %%
# The pass-by: the hanging sleeper's ballast carries almost nothing, its
# neighbours take the load it sheds (their peak above the uniform track's).

passby = fourail.compute_passby(on_cell, positions=[0.3], sleepers=[0, 1, 2])
for j, peak, static in zip(passby.sleeper_index, passby.ballast_force.max(axis=1), passby.static_ballast_force):
    print(f"sleeper {j}: peak ballast force {peak / 1e3:.2f} kN (static {static / 1e3:.2f} kN)")
ax = passby.plot(quantity="ballast_force", index=None)
plotting.save(ax, "hanging_sleeper_ballast_forces.png")
