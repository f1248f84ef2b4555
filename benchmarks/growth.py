"""Benchmark: roughness growth — the rates of every block and 1000 nonlinear updates, against the targets.

Targets: growth rates of every block of a 20-bay period for the paper
locomotive (4 wheels) at K = 50 in <= 2 s (factorisation included); 1000
nonlinear updates of a 20-bay profile, locomotive, in <= 10 s with the
factorisations reused (the share of triangular solves and matrix products
is printed). Run:

    python benchmarks/growth.py [--bays 20] [--harmonics 50] [--updates 1000]
"""

from __future__ import annotations

import argparse
import time

import fourail
from fourail.growth import GrowthModel, Traffic, WearLaw, evolve, growth_rates
from fourail.roughness import Profile, load_spectrum_preset, realise_profile


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--bays", type=int, default=20)
    ap.add_argument("--harmonics", type=int, default=50)
    ap.add_argument("--updates", type=int, default=1000)
    args = ap.parse_args()
    t0 = time.perf_counter()
    WearLaw().semi_axes(1e5)  # imports of the Hertz solution (scipy.special, scipy.optimize)
    print(f"imports and first Hertz patch: {time.perf_counter() - t0:.2f} s (not counted below)")
    track = fourail.paper_track()
    traffic = Traffic(tuple(fourail.paper_locomotive()), 40.0, 1.0)
    t0 = time.perf_counter()
    model = GrowthModel(track, traffic, WearLaw(), args.bays, args.harmonics)
    rates = growth_rates(model)
    t_rates = time.perf_counter() - t0
    print(f"rates: {rates!r}")
    print(f"rates of every block (N = {args.bays}, K = {args.harmonics}, 4 wheels): {t_rates:.2f} s "
          f"(target 2 s, ratio {t_rates / 2.0:.2f}); factorise {model.timing['factorise']:.2f} s")
    spec = load_spectrum_preset("iso3095")
    L = track.sleeper_spacing
    x, z = realise_profile(spec, args.bays * L, None, seed=1)
    profile = Profile.from_samples(x, z, args.bays, L)
    t0 = time.perf_counter()
    ev = evolve(model, profile, 1e6 / 4, args.updates)
    t_evo = time.perf_counter() - t0
    solves, wear = ev.timing_s["solves"], ev.timing_s["wear"]
    print(f"evolution: {ev!r}")
    print(f"{args.updates} nonlinear updates: {t_evo:.2f} s (target 10 s, ratio {t_evo / 10.0:.2f}); "
          f"solves {solves:.2f} s ({100 * solves / t_evo:.0f} %), wear law {wear:.2f} s ({100 * wear / t_evo:.0f} %)")


if __name__ == "__main__":
    main()
