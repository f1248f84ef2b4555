"""The solved cases of the reproduction, computed once and shared by figures, tables and checks.

`Cases` keeps one `fourail.solver.interaction.InteractionSolver` per (speed, wheel set), so that every
roughness at that speed reuses its factorised blocks: the sweeps lie on the grid ``(k + n/N) c/L``,
where all frequencies with the same ``n/N`` share one block.
"""

from __future__ import annotations

import math
import time
from fractions import Fraction
from typing import Callable

import numpy as np
from numpy.typing import ArrayLike

from .. import paper_track, paper_wheel
from ..components.presets import load_preset
from ..receptance.stationary import stationary_receptance
from ..roughness.periodic import Coefficients, Harmonic
from ..solver.interaction import InteractionSolver
from ..solver.sweep import HarmonicSweep, sweep_frequencies
from .settings import ROUGHNESS_AMPLITUDE, ReproductionSettings

__all__ = ["Cases", "WHEEL_SETS"]

#: Wheel sets: one locomotive wheel at a = 0, the front bogie's two wheels (0, -3.3 m), or the
#: locomotive's four wheels (Sec. 4.3).
WHEEL_SETS = ("single", "bogie", "locomotive")


class Cases:
    """Lazily solved cases of the paper's track and locomotive wheels.

    Parameters
    ----------
    settings : ReproductionSettings
    progress : callable, optional
        Receives one-line progress messages.
    """

    def __init__(self, settings: ReproductionSettings, progress: Callable[[str], None] | None = None) -> None:
        self.settings = settings
        self.track = paper_track()
        self.sleeper_spacing = self.track.sleeper_spacing
        self.log = progress or (lambda message: None)
        self._solvers: dict[tuple[float, str], InteractionSolver] = {}
        self._built: dict[tuple[float, str], set[float]] = {}
        self._results: dict[tuple, object] = {}
        self._sweeps: dict[tuple, HarmonicSweep] = {}
        self._existence: dict[tuple, dict] = {}
        self.block_seconds = 0.0
        self.blocks_built = 0

    # -- wheel sets and solvers ---------------------------------------------
    def wheels(self, wheel_set: str = "single") -> list:
        """The wheels of ``wheel_set`` (paper Sec. 4: 1350 kg, 100 kN, k_H = 1.4e9 N/m).

        Parameters
        ----------
        wheel_set : {"single", "bogie", "locomotive"}
            One wheel at 0, the front bogie (0, -3.3 m) or the four wheels.

        Returns
        -------
        list of Wheel
        """
        if wheel_set == "single":
            return [paper_wheel(position=0.0)]
        if wheel_set in ("locomotive", "bogie"):
            positions = load_preset("paper")["locomotive"]["positions"]
            positions = positions[:2] if wheel_set == "bogie" else positions
            return [paper_wheel(position=float(a)) for a in positions]
        raise ValueError(f"unknown wheel set {wheel_set!r}")

    def solver(self, speed: float, wheel_set: str = "single") -> InteractionSolver:
        """The cached solver of ``speed`` and ``wheel_set``.

        Parameters
        ----------
        speed, wheel_set : float, str
            Wheel speed ``c`` [m/s] and one of `WHEEL_SETS` (see `wheels`).

        Returns
        -------
        InteractionSolver
        """
        key = (float(speed), wheel_set)
        if key not in self._solvers:
            s = self.settings
            self._solvers[key] = InteractionSolver(self.track, self.wheels(wheel_set), float(speed),
                                                   settings=s.solver)
            self._built[key] = set()
        return self._solvers[key]

    def factorise(self, speed: float, wheel_set: str, sigmas: ArrayLike) -> InteractionSolver:
        """The cached solver with the blocks ``sigmas`` built (progress reported).

        Parameters
        ----------
        speed, wheel_set : As `solver`.
        sigmas : array_like
            Blocks ``n/N`` [fractions of c/L] needed.

        Returns
        -------
        InteractionSolver
        """
        solver = self.solver(speed, wheel_set)
        built = self._built[(float(speed), wheel_set)]
        todo = sorted({round(float(s), 12) for s in np.atleast_1d(sigmas)} - built)
        if todo:
            t0 = time.perf_counter()
            solver.prepare(todo)  # all receptance blocks in one pass
            dt = time.perf_counter() - t0
            built.update(todo)
            self.block_seconds += dt
            self.blocks_built += len(todo)
            fracs = ", ".join(str(Fraction(sg).limit_denominator(64)) for sg in todo)
            self.log(
                f"  {speed:g} m/s, {len(solver.wheels)} wheel(s): {len(todo)} block(s) sigma = {fracs} "
                f"{dt:.1f} s"
            )
        return solver

    # -- single cases -----------------------------------------------------------
    def smooth(self, speed: float, wheel_set: str = "single"):
        """Smooth railhead: the moving-axle-load excitation alone (Figs. 2, 4, 5, 12; Table 2).

        Parameters
        ----------
        speed, wheel_set : As `solver`.

        Returns
        -------
        InteractionResult
        """
        key = ("smooth", float(speed), wheel_set)
        if key not in self._results:
            solver = self.factorise(speed, wheel_set, [0.0])
            self._results[key] = solver.solve(None, axle_load=True)
        return self._results[key]

    def harmonic_roughness(self, speed: float, frequency_hz: float) -> Harmonic:
        """``z = 10 um cos(2 pi x / lambda)``, ``lambda = c/f``, ``x = 0`` on a sleeper (Sec. 4.2.2).

        Parameters
        ----------
        speed, frequency_hz : float
            Wheel speed ``c`` [m/s] and excitation frequency ``f`` [Hz].

        Returns
        -------
        Harmonic
        """
        return Harmonic(amplitude=ROUGHNESS_AMPLITUDE, wavelength=float(speed) / float(frequency_hz), phase=0.0)

    def harmonic(self, speed: float, frequency_hz: float, *, axle_load: bool = True, wheel_set: str = "single"):
        """Harmonic roughness of excitation frequency ``frequency_hz`` at ``speed`` (Figs. 6-11).

        Parameters
        ----------
        speed, frequency_hz : As `harmonic_roughness`.
        axle_load : bool
            Include the moving-axle-load excitation.
        wheel_set : As `solver`.

        Returns
        -------
        InteractionResult
        """
        key = ("harmonic", float(speed), float(frequency_hz), axle_load, wheel_set)
        if key not in self._results:
            rough = self.harmonic_roughness(speed, frequency_hz)
            N = rough.period_bays(self.sleeper_spacing)
            Z = rough.coefficients(self.sleeper_spacing, self.settings.harmonics)
            sig = [0.0] + [n / N for n in range(1, N) if np.any(Z[n])]
            solver = self.factorise(speed, wheel_set, sig)
            self._results[key] = solver.solve(rough, axle_load=axle_load)
        return self._results[key]

    # -- sweeps -----------------------------------------------------------------
    def sweep_grid(self, speed: float, bays: int) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Excitation frequencies ``(k + n/N) c/L`` [Hz] of a sweep, ascending, with ``k`` and ``n``.

        Up to ``sweep_max_frequency``, with the highest order (``k``, or ``k + 1`` for the conjugate of a block
        ``n > 0``) ``sweep_order_margin`` below ``K``.

        Parameters
        ----------
        speed : As `solver`.
        bays : int
            ``N`` of the grid.

        Returns
        -------
        frequency_hz, k, n : numpy.ndarray
        """
        s = self.settings
        f0 = float(speed) / self.sleeper_spacing
        kmax = s.harmonics - s.sweep_order_margin
        k, n = np.meshgrid(np.arange(0, kmax + 1), np.arange(bays), indexing="ij")
        k, n = k.ravel(), n.ravel()
        f = (k + n / bays) * f0
        sel = (f > 0) & (f <= s.sweep_max_frequency * (1 + 1e-12)) & (k + (n > 0) <= kmax)
        order = np.argsort(f[sel])
        return f[sel][order], k[sel][order], n[sel][order]

    def sweep(self, speed: float, wheel_set: str = "single", bays: int | None = None) -> HarmonicSweep:
        """The component at the excitation frequency for every frequency of the grid (Figs. 9, 13-16).

        Parameters
        ----------
        speed, wheel_set : As `solver`.
        bays : int, optional
            ``N`` of the grid (default ``settings.sweep_bays``).

        Returns
        -------
        HarmonicSweep
            10 um roughness; ``order``, ``block``, ``bays`` in lowest terms (`grid_block`: ``n`` on the grid).
        """
        bays = self.settings.sweep_bays if bays is None else int(bays)
        key = (float(speed), wheel_set, bays)
        if key not in self._sweeps:
            f, _, _ = self.sweep_grid(speed, bays)
            solver = self.factorise(speed, wheel_set, np.arange(bays) / bays)
            self._sweeps[key] = sweep_frequencies(self.track, solver.wheels, float(speed), f,
                                               amplitude=ROUGHNESS_AMPLITUDE, max_bays=bays, solver=solver)
        return self._sweeps[key]

    @staticmethod
    def grid_block(sweep: HarmonicSweep, bays: int) -> np.ndarray:
        """Block ``n`` of every frequency of ``sweep`` on the grid of ``N = bays`` (``n/N`` not reduced).

        Parameters
        ----------
        sweep, bays : HarmonicSweep, int
            A sweep on that grid, and its ``N``.

        Returns
        -------
        numpy.ndarray of int
        """
        return np.asarray(sweep.block) * (bays // np.asarray(sweep.bays))

    # -- the errata's alternative ----------------------------------------------
    def static_deflection_harmonics(self, samples: int = 1024) -> np.ndarray:
        """Fourier coefficients ``a_k`` [m/N], ``k = -K..K``, of the static point receptance ``alpha(x, x; 0)``.

        A load moving without dynamic amplification deflects the rail under it by ``W sum_k a_k exp(i k beta0 c t)``.

        Parameters
        ----------
        samples : int
            Load positions per bay.

        Returns
        -------
        numpy.ndarray
        """
        key = ("static_harmonics", samples)
        if key not in self._results:
            L, K = self.sleeper_spacing, self.settings.harmonics
            x = np.arange(samples) * L / samples
            alpha = stationary_receptance(self.track, np.array([0.0]), x)[0]
            a = np.fft.fft(alpha) / samples
            self._results[key] = a[np.arange(-K, K + 1) % samples]
        return self._results[key]

    def quasi_static(self, speed: float):
        """Errata hypothesis, not the method: one wheel, smooth rail, excitation ``-a_k W`` for ``-r_{-k}(0) W`` (Eq. 20).

        Parameters
        ----------
        speed : As `solver`.

        Returns
        -------
        InteractionResult
        """
        key = ("quasi_static", float(speed))
        if key not in self._results:
            K = self.settings.harmonics
            W = self.wheels("single")[0].static_load
            Z = (-W * self.static_deflection_harmonics())[None, :].copy()
            Z[0, K] = 0.0
            solver = self.factorise(speed, "single", [0.0])
            self._results[key] = solver.solve(Coefficients(Z), axle_load=False)
        return self._results[key]

    # -- existence (Eq. 32) ---------------------------------------------------------
    def existence(self, speed: float, wheel_set: str = "single") -> dict:
        """Eq. (32) check of a solver: all its built blocks, or `existence_points` values of sigma.

        Parameters
        ----------
        speed, wheel_set : As `solver`.

        Returns
        -------
        The result of `InteractionSolver.existence_check`.
        """
        key = (float(speed), wheel_set)
        if key not in self._existence:
            solver = self.solver(speed, wheel_set)
            built = self._built[key]
            points = max(self.settings.existence_points, 1)
            # sample the sigma grid of the blocks already factorised when it is at least as fine
            n_built = len(built)
            if n_built > points and all(math.isclose(s * n_built, round(s * n_built), abs_tol=1e-9) for s in built):
                points = n_built
            t0 = time.perf_counter()
            res = solver.existence_check(points)
            self.log(f"  existence check (Eq. 32), {speed:g} m/s, {len(solver.wheels)} wheel(s), "
                     f"{points} values of sigma: {time.perf_counter() - t0:.1f} s")
            self._existence[key] = res
        return self._existence[key]

    def solved_keys(self) -> list[tuple[float, str]]:
        """(speed, wheel set) of every solver created so far."""
        return sorted(self._solvers)
