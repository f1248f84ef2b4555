"""Benchmark: every performance target, with accuracy against a converged reference.

For each target prints the median wall time of several runs (one process,
one BLAS thread), the accuracy reached against a tightly converged run and
the ratio measured / target (below 1 meets a time target; for the rates and
the time-domain ratio, above 1 meets it). Run from the repository root:

    python benchmarks/run.py [--repeat 7] [--skip-timedomain]

Accuracy columns:

* ``block``: the 101 x 101 receptance block (sigma = 0, 40 m/s) against
  the residue evaluation with 80 extra zones (itself checked against the
  adaptive quadrature to 2e-9 of max|r| by the tests), relative to max|r|.
* ``force``: the largest difference of any force coefficient from a run at
  the same truncation K with tightly converged receptances (80 extra zones,
  quadrature tolerance 1e-11), relative to the largest dynamic component
  (for sweeps: relative to each component). This is the accuracy the fast
  evaluation holds (target 1e-5).
* ``K``: the same against a run with K + 30 harmonics as well: the
  truncation error of the chosen K, for information.
"""

from __future__ import annotations

import os

from _timing import median_time, one_blas_thread  # noqa: E402

one_blas_thread()

import argparse  # noqa: E402
import json  # noqa: E402
import shutil  # noqa: E402
import statistics  # noqa: E402
import subprocess  # noqa: E402
import sys  # noqa: E402
import time  # noqa: E402

import numpy as np  # noqa: E402

import fourail  # noqa: E402
from fourail.settings import SolverSettings
from fourail.components.presets import load_preset  # noqa: E402
from fourail.receptance.moving import residue_block  # noqa: E402
from fourail.solver.interaction import InteractionSolver  # noqa: E402
from fourail.solver.sweep import default_frequencies, sweep_frequencies  # noqa: E402

ROWS: list[tuple] = []


def report(name: str, value: float, target: float, unit: str, accuracy: str, higher_is_better: bool = False):
    ratio = value / target
    ok = ratio >= 1.0 if higher_is_better else ratio <= 1.0
    ROWS.append((name, value, target, unit, ratio, "met" if ok else "NOT met", accuracy))
    print(f"{name:58s} {value:10.4g} {unit:8s} target {target:g} {unit}: ratio {ratio:6.3f} "
          f"({'met' if ok else 'NOT met'})   {accuracy}", flush=True)


def force_error(P, ref, K, Kref):
    """Largest |P - P_ref| over the common orders / largest dynamic |P_ref| (orders != 0 of block 0)."""
    a = P[..., :]
    b = ref[..., Kref - K:Kref + K + 1]
    dyn = np.abs(b).copy()
    dyn[0, :, K] = 0.0  # the static load
    return float(np.max(np.abs(a - b)) / np.max(dyn))


def single_and_four(repeat: int) -> None:
    track = fourail.paper_track()
    wheel = fourail.paper_wheel()
    idx = np.arange(-50, 51)
    Eref = residue_block(track, 40.0, 0.0, idx, extra_segments=80)
    E = residue_block(track, 40.0, 0.0, idx)
    block_err = float(np.max(np.abs(E - Eref)) / np.max(np.abs(Eref)))
    t, res = median_time(lambda: InteractionSolver(track, [wheel], 40.0, 50).solve(), repeat)
    tight = InteractionSolver(track, [wheel], 40.0, 50, settings=SolverSettings(extra_segments=80, rtol=1e-11)).solve()
    ref = InteractionSolver(track, [wheel], 40.0, 80, settings=SolverSettings(extra_segments=80, rtol=1e-11)).solve()
    err = force_error(res.coefficients, tight.coefficients, 50, 50)
    trunc = force_error(res.coefficients, ref.coefficients, 50, 80)
    report("single wheel, smooth rail, K = 50, 40 m/s (receptances incl.)", t * 1e3, 20.0, "ms",
           f"block {block_err:.1e}, force {err:.1e} (K: {trunc:.1e})")

    pos = load_preset("paper")["locomotive"]["positions"]
    wheels = [fourail.paper_wheel(a) for a in pos]
    t, res = median_time(lambda: InteractionSolver(track, wheels, 40.0, 50).solve(), max(3, repeat // 2))
    tight = InteractionSolver(track, wheels, 40.0, 50, settings=SolverSettings(extra_segments=80, rtol=1e-11)).solve()
    ref = InteractionSolver(track, wheels, 40.0, 80, settings=SolverSettings(extra_segments=80, rtol=1e-11)).solve()
    err = force_error(res.coefficients, tight.coefficients, 50, 50)
    trunc = force_error(res.coefficients, ref.coefficients, 50, 80)
    report("four-wheel locomotive, N = 1, K = 50, 40 m/s", t * 1e3, 60.0, "ms",
           f"force {err:.1e} (K: {trunc:.1e})")

    s = InteractionSolver(track, [wheel], 40.0, 50)
    s.solve()
    rng = np.random.default_rng(1)
    Z = np.zeros((1000, 1, 101), dtype=complex)
    Z[:, 0, 51:] = (rng.standard_normal((1000, 50)) + 1j * rng.standard_normal((1000, 50))) * 1e-6
    Z[:, 0, :50] = np.conj(Z[:, 0, 51:][:, ::-1])
    t, _ = median_time(lambda: s.solve_many(Z), repeat)
    report("new roughness, 1000 inputs at once (factorisations reused)", 1000 / t, 1e4, "solves/s",
           "same blocks as above", higher_is_better=True)
    from fourail.roughness.periodic import Harmonic

    h = Harmonic(amplitude=1e-5, wavelength=0.6 / 7.25)
    s.solve(h)
    t, _ = median_time(lambda: [s.solve(h) for _ in range(100)], repeat)
    print(f"{'(information) new roughness, one solve() call at a time, N = 4':58s} {100 / t:10.4g} solves/s "
          "(each call builds a result object)")


def sweeps(repeat: int) -> None:
    track = fourail.paper_track()
    wheel = fourail.paper_wheel()
    f0 = 40.0 / track.sleeper_spacing
    # 100 frequencies (k + n/2) c/L from 1 to 50.5 c/L (66.7-3367 Hz): blocks 0 and 1/2
    f100 = np.arange(2, 102) / 2 * f0
    t, sw = median_time(lambda: sweep_frequencies(track, wheel, 40.0, f100, max_bays=2, harmonics=60), repeat)
    tight = sweep_frequencies(track, wheel, 40.0, f100, max_bays=2, harmonics=60, settings=SolverSettings(extra_segments=80, rtol=1e-11))
    ref = sweep_frequencies(track, wheel, 40.0, f100, max_bays=2, harmonics=90, settings=SolverSettings(extra_segments=80, rtol=1e-11))
    err = float(np.max(np.abs(sw.force - tight.force) / np.abs(tight.force)))
    trunc = float(np.max(np.abs(sw.force - ref.force) / np.abs(ref.force)))
    report("100 harmonic-roughness frequencies, 40 m/s, K = 60 (N <= 2)", t * 1e3, 50.0, "ms",
           f"force {err:.1e} (each component; K: {trunc:.1e})")

    f = default_frequencies(50.0, 3000.0, 300)

    def fig9():
        return [sweep_frequencies(track, wheel, c, f, max_bays=8) for c in (40.0, 80.0)]

    t, out = median_time(fig9, max(3, repeat // 2))
    errs, truncs = [], []
    for sw in out:
        tight = sweep_frequencies(track, wheel, sw.speed, f, max_bays=8, harmonics=sw.harmonics,
                               settings=SolverSettings(extra_segments=80, rtol=1e-11))
        ref = sweep_frequencies(track, wheel, sw.speed, f, max_bays=8, harmonics=sw.harmonics + 30,
                             settings=SolverSettings(extra_segments=80, rtol=1e-11))
        errs.append(float(np.max(np.abs(sw.force - tight.force) / np.abs(tight.force))))
        truncs.append(float(np.max(np.abs(sw.force - ref.force) / np.abs(ref.force))))
    Ks = "/".join(str(sw.harmonics) for sw in out)
    report(f"Fig. 9 sweep: 300 frequencies 50-3000 Hz at 40 and 80 m/s (N <= 8, K = {Ks})", t, 0.5, "s",
           f"force {max(errs):.1e} (each component; K: {max(truncs):.1e})")


def timedomain_ratio() -> None:
    """Fourier series (K = 16) against the time-domain model (defaults) on the same viscous case."""
    from fourail.timedomain import TimeDomainSettings, simulate

    track = fourail.paper_track().with_damping("viscous")
    wheel = fourail.paper_wheel()
    f1 = 40.0 / track.sleeper_spacing
    ref = InteractionSolver(track, [wheel], 40.0, 80, settings=SolverSettings(extra_segments=60)).solve().coefficients[0, 0, 81:89]
    K = 16
    t_fs, fs = median_time(lambda: InteractionSolver(track, [wheel], 40.0, K).solve(), 7)
    p_fs = fs.coefficients[0, 0, K + 1:K + 9]
    t0 = time.perf_counter()
    td = simulate(track, [wheel], 40.0, contact="linear", fundamental_frequency=f1,
                  settings=TimeDomainSettings())
    t_td = time.perf_counter() - t0
    p_td = np.array([c.amplitude for c in td.harmonics(f1, 8)[0]])
    e_fs = float(np.max(np.abs(p_fs - ref) / np.abs(ref)))
    e_td = float(np.max(np.abs(p_td - ref) / np.abs(ref)))
    report(f"time-domain / Fourier series, first 8 harmonics (FS {1e3 * t_fs:.1f} ms, TD {t_td:.1f} s)",
           t_td / t_fs, 1000.0, "x", f"FS {e_fs:.1e}, TD {e_td:.1e} vs converged (target 1e-2)",
           higher_is_better=True)


def process() -> None:
    exe = shutil.which("fourail", path=os.path.dirname(sys.executable)) or shutil.which("fourail")
    if exe is None:
        print("fourail console script not found: skipping the process timing")
        return
    ts = []
    doc = None
    for _ in range(5):
        t0 = time.perf_counter()
        out = subprocess.run([exe, "run", "--json"], capture_output=True, text=True, check=True)
        ts.append(time.perf_counter() - t0)
        doc = json.loads(out.stdout)
    tim = doc["timing_s"]
    report("`fourail run --json` whole process (import included)", statistics.median(ts), 0.8, "s",
           f"reports timing_s: receptances {tim['receptances'] * 1e3:.1f} ms, solve {tim['solve'] * 1e3:.1f} ms, "
           f"total {tim['total'] * 1e3:.1f} ms")


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--repeat", type=int, default=7, help="timed runs per target (median)")
    ap.add_argument("--skip-timedomain", action="store_true", help="skip the time-domain ratio (about 10 s)")
    args = ap.parse_args()
    print(f"one process, one BLAS thread; medians of {args.repeat} runs; machine load "
          f"{os.getloadavg()[0]:.2f} on {os.cpu_count()} cores\n")
    single_and_four(args.repeat)
    sweeps(args.repeat)
    process()
    if not args.skip_timedomain:
        timedomain_ratio()
    bad = [r for r in ROWS if r[5] != "met"]
    print(f"\n{len(ROWS) - len(bad)} of {len(ROWS)} targets met")


if __name__ == "__main__":
    main()
