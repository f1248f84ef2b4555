"""Railhead roughness periodic over N sleeper bays, in the form of paper Eqs. (4)-(8).

``z(x)`` [m] is positive upwards, ``x = 0`` on a sleeper, and
``z(x) = sum_{n<N} sum_k Z[n, k] exp(i (k + n/N) beta0 x)``, ``beta0 = 2 pi/L`` (Eq. 6), with ``Z[n, k]``
the paper's ``Z~_nk = Z_{kN+n}``; profiles stop at ``shortest_wavelength``, about 2 cm (Eq. 5).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np
from numpy.typing import ArrayLike

from ..errors import InputDroppedWarning, issue
from ..errors import InputError
from ..lines import line_orders
from ..validation import check_finite, check_finite_array, check_integer, check_positive
from ._base import MAX_PERIOD_BAYS, WAVELENGTH_RTOL, Roughness, decompose_wavelength

__all__ = [
    "Smooth",
    "Harmonic",
    "HarmonicSum",
    "Profile",
    "Coefficients",
    "decompose_wavelength",
    "Roughness",
    "WAVELENGTH_RTOL",
    "MAX_PERIOD_BAYS",
]

#: `Profile` warns (`InputDroppedWarning`) when the lines its wavelength limit removes
#: carry more than this fraction of its rms.
DROPPED_RMS_WARNING = 1e-3

@dataclass(frozen=True)
class Smooth(Roughness):
    """A perfectly smooth railhead (moving-axle-load excitation only)."""

    def period_bays(self, sleeper_spacing: float) -> int:
        return 1

    def coefficients(self, sleeper_spacing: float, harmonics: int) -> np.ndarray:
        return np.zeros((1, 2 * harmonics + 1), dtype=complex)

    def __call__(self, x: ArrayLike) -> np.ndarray:
        return np.zeros(np.shape(x))

    @property
    def max_height(self) -> float:
        """0 m."""
        return 0.0

    def is_smooth(self) -> bool:
        return True


@dataclass(frozen=True, kw_only=True)
class Harmonic(Roughness):
    """``z(x) = amplitude * cos(2 pi x / wavelength + phase)``.

    Parameters
    ----------
    amplitude, phase : float
        Amplitude [m] (10e-6 m is 17 dB re 1 um) and phase [rad] at ``x = 0``.
    wavelength : float
        Wavelength [m]; ``L/wavelength`` must be ``k + n/N`` (Eq. 8) with ``N <= max_bays`` within ``rtol``.
    rtol, max_bays : float, int
        Tolerance and cap of bays of the decomposition (see `decompose_wavelength`).
    """

    amplitude: float
    wavelength: float
    phase: float = 0.0
    rtol: float = WAVELENGTH_RTOL
    max_bays: int = MAX_PERIOD_BAYS

    def __post_init__(self) -> None:
        check_finite("roughness.amplitude", self.amplitude)
        check_positive("roughness.wavelength", self.wavelength, "m")
        check_finite("roughness.phase", self.phase)

    def decomposition(self, sleeper_spacing: float) -> tuple[int, int, int]:
        """``(k, N, n)`` with ``L/lambda = k + n/N`` (see `decompose_wavelength`).

        Parameters
        ----------
        sleeper_spacing : float
            Sleeper spacing ``L`` [m].

        Returns
        -------
        (k, N, n) : tuple of int
        """
        return decompose_wavelength(self.wavelength, sleeper_spacing, rtol=self.rtol, max_bays=self.max_bays)

    def period_bays(self, sleeper_spacing: float) -> int:
        return self.decomposition(sleeper_spacing)[1]

    def _add_to(self, Z: np.ndarray, sleeper_spacing: float, harmonics: int, N: int) -> None:
        k, Nh, n = self.decomposition(sleeper_spacing)
        scale = N // Nh
        n *= scale  # same wavenumber on the common period N
        half = 0.5 * self.amplitude
        # +wavenumber (k + n/N) beta0, and its conjugate at -(k + n/N) = -(k+1) + (N-n)/N
        pairs = [(n, k, half * np.exp(1j * self.phase))]
        if n == 0:
            pairs.append((0, -k, half * np.exp(-1j * self.phase)))
        else:
            pairs.append((N - n, -(k + 1), half * np.exp(-1j * self.phase)))
        for nn, kk, val in pairs:
            if abs(kk) > harmonics:
                raise InputError(
                    f"roughness.wavelength {self.wavelength:g} m needs harmonic order |k| = {abs(kk)} "
                    f"> solver.harmonics = {harmonics}; raise solver.harmonics"
                )
            Z[nn, kk + harmonics] += val

    def coefficients(self, sleeper_spacing: float, harmonics: int) -> np.ndarray:
        N = self.period_bays(sleeper_spacing)
        Z = np.zeros((N, 2 * harmonics + 1), dtype=complex)
        self._add_to(Z, sleeper_spacing, harmonics, N)
        return Z

    def __call__(self, x: ArrayLike) -> np.ndarray:
        return self.amplitude * np.cos(2 * math.pi * np.asarray(x) / self.wavelength + self.phase)

    @property
    def max_height(self) -> float:
        """``|amplitude|`` [m]."""
        return abs(float(self.amplitude))


@dataclass(frozen=True)
class HarmonicSum(Roughness):
    """A sum of harmonics; the period is the least common multiple of theirs.

    Parameters
    ----------
    harmonics : tuple of Harmonic
        The harmonics, at least one.
    """

    harmonics: tuple = field(default_factory=tuple)

    def __post_init__(self) -> None:
        if not self.harmonics or not all(isinstance(h, Harmonic) for h in self.harmonics):
            raise InputError("roughness.harmonics must be a non-empty list of harmonics")
        object.__setattr__(self, "harmonics", tuple(self.harmonics))

    def period_bays(self, sleeper_spacing: float) -> int:
        N = 1
        for h in self.harmonics:
            N = math.lcm(N, h.period_bays(sleeper_spacing))
        return N

    def coefficients(self, sleeper_spacing: float, harmonics: int) -> np.ndarray:
        N = self.period_bays(sleeper_spacing)
        Z = np.zeros((N, 2 * harmonics + 1), dtype=complex)
        for h in self.harmonics:
            h._add_to(Z, sleeper_spacing, harmonics, N)
        return Z

    def __call__(self, x: ArrayLike) -> np.ndarray:
        return sum(h(x) for h in self.harmonics)

    @property
    def max_height(self) -> float:
        """Sum of the amplitudes [m] (an upper bound of ``|z|``)."""
        return float(sum(h.max_height for h in self.harmonics))


@dataclass(frozen=True, kw_only=True)
class Profile(Roughness):
    """A sampled profile periodic over ``period_bays`` sleeper bays.

    Parameters
    ----------
    z : tuple of float
        Heights [m] at ``x_i = i N L / len(z)``, ``i < len(z)`` (uniform over one period from a sleeper);
        measured samples off this grid go through ``Profile.from_samples(..., resample=True)``.
    period_bays_, sleeper_spacing : int, float
        Period ``N`` [bays] (returned by the method `period_bays`) and the ``L`` [m] the samples refer to.
    shortest_wavelength : float
        Wavelengths shorter than this [m] are removed (contact-patch limit, paper Eq. 5).
    """

    z: tuple
    period_bays_: int
    sleeper_spacing: float
    shortest_wavelength: float = 0.02

    def __post_init__(self) -> None:
        z = check_finite_array("roughness profile z", self.z)
        if z.ndim != 1 or z.size < 4:
            raise InputError("roughness profile needs at least 4 samples")
        check_integer("roughness.period_bays", self.period_bays_)
        check_positive("track.sleeper_spacing", self.sleeper_spacing, "m")
        check_positive("roughness.shortest_wavelength", self.shortest_wavelength, "m")
        object.__setattr__(self, "z", tuple(float(v) for v in z))

    @classmethod
    def from_samples(
        cls,
        x: ArrayLike,
        z: ArrayLike,
        period_bays: int,
        sleeper_spacing: float,
        shortest_wavelength: float = 0.02,
        *,
        resample: bool = False,
        interpolation: str = "cubic",
        n_samples: int | None = None,
    ) -> "Profile":
        """Profile from samples ``(x, z)`` of one period ``N L``.

        Parameters
        ----------
        x, z : array_like
            Positions [m] (``x = 0`` on a sleeper) and heights [m], positive upwards. Without ``resample``,
            ``x`` is the grid ``x_i = i N L / n``, ``i < n``, ``n >= 4``; with it, any strictly increasing
            positions within one period (a last sample at ``x[0] + N L`` repeats the first and is dropped).
        period_bays, sleeper_spacing : int, float
            Period ``N`` [bays], >= 1, and sleeper spacing ``L`` [m], > 0.
        shortest_wavelength : float
            Wavelength limit [m] (see `Profile`).
        resample : bool
            Interpolate samples off the grid onto it (default False: they are refused).
        interpolation : {"cubic", "linear", "fourier"}
            Resampling. For a harmonic of amplitude ``A``, wavelength ``lambda``, largest sample spacing ``h``
            (the gap to ``x[0] + N L`` included): periodic cubic spline, error <= ``(5/384) A (2 pi h/lambda)^4``
            (``(5/384) h^4 max|z''''|``); linear, ``A (2 pi h/lambda)^2 / 8``; ``"fourier"``, trigonometric
            interpolation of uniform samples from any ``x[0]``, exact without lines at or above Nyquist.
        n_samples : int, optional
            Size of the resampled grid (>= 4); default: a power of two, at least 4 per ``shortest_wavelength``.

        Returns
        -------
        Profile
        """
        from ._resample import grid_heights

        z = grid_heights(x, z, period_bays, sleeper_spacing, shortest_wavelength,
                         resample=resample, interpolation=interpolation, n_samples=n_samples)
        return cls(z=tuple(z), period_bays_=int(period_bays), sleeper_spacing=sleeper_spacing,
                   shortest_wavelength=shortest_wavelength)

    def period_bays(self, sleeper_spacing: float) -> int:  # type: ignore[override]
        # any other period L' (a super-cell's length S_L): the number of L' in the profile's period N L, if whole
        if math.isclose(sleeper_spacing, self.sleeper_spacing, rel_tol=1e-12):
            return self.period_bays_
        P = self.period_bays_ * self.sleeper_spacing
        cells = P / sleeper_spacing
        if abs(cells - round(cells)) <= 1e-9 * cells and round(cells) >= 1:
            return int(round(cells))
        raise InputError(
            f"roughness.period_bays: the profile was sampled for L = {self.sleeper_spacing:g} m over "
            f"{self.period_bays_} bays ({P:g} m), not a whole number of the track's period {sleeper_spacing:g} m "
            "(its sleeper spacing, or its super-cell: then give a multiple of track.supercell.bays)"
        )

    def line_coefficients(self) -> tuple[np.ndarray, np.ndarray]:
        """Indices ``p`` and complex ``Z_p`` [m] of the lines of Eq. (4), after the wavelength limit.

        Returns
        -------
        (ndarray of int, ndarray of complex)
        """
        z = np.asarray(self.z)
        N = self.period_bays_
        P = N * self.sleeper_spacing
        Zf = np.fft.fft(z) / z.size
        p = np.fft.fftfreq(z.size, d=1.0 / z.size).astype(int)
        pmax = int(math.floor(P / self.shortest_wavelength + 1e-9))
        keep = (np.abs(p) <= pmax) & (p != 0) & (np.abs(p) < z.size // 2)
        return p[keep], Zf[keep]

    def dropped_content(self) -> tuple[float, float]:
        """What the wavelength limit removes.

        Returns
        -------
        (float, float)
            The rms of the removed lines relative to all lines (0 if none), and the shortest removed wavelength [m]
            among lines above 1e-6 of the largest (``inf`` if none).
        """
        z = np.asarray(self.z)
        P = self.period_bays_ * self.sleeper_spacing
        Zf = np.fft.fft(z) / z.size
        p = np.fft.fftfreq(z.size, d=1.0 / z.size).astype(int)
        pmax = int(math.floor(P / self.shortest_wavelength + 1e-9))
        a2 = np.abs(Zf) ** 2
        a2[p == 0] = 0.0
        total = float(np.sum(a2))
        gone = np.abs(p) > pmax
        if total == 0.0 or not np.any(gone):
            return 0.0, math.inf
        big = gone & (a2 > 1e-12 * float(np.max(a2)))
        shortest = P / float(np.max(np.abs(p[big]))) if np.any(big) else math.inf
        return math.sqrt(float(np.sum(a2[gone])) / total), shortest

    def coefficients(self, sleeper_spacing: float, harmonics: int) -> np.ndarray:
        N = self.period_bays(sleeper_spacing)
        fraction, shortest = self.dropped_content()
        if fraction > DROPPED_RMS_WARNING:
            issue(
                f"roughness profile: {100 * fraction:.3g} % of its rms lies at wavelengths from "
                f"{self.shortest_wavelength:g} m down to {shortest:.3g} m, shorter than roughness.shortest_wavelength "
                f"= {self.shortest_wavelength:g} m, and is not used; lower shortest_wavelength (and raise "
                "solver.harmonics) to keep it", InputDroppedWarning)
        p, Zp = self.line_coefficients()
        n = np.mod(p, N)
        k = (p - n) // N
        if np.any(np.abs(k) > harmonics):
            kmax = int(np.max(np.abs(k)))
            raise InputError(
                f"roughness profile has wavelengths down to {self.shortest_wavelength:g} m, "
                f"which need solver.harmonics >= {kmax} (got {harmonics}); raise it or the wavelength limit"
            )
        Z = np.zeros((N, 2 * harmonics + 1), dtype=complex)
        np.add.at(Z, (n, k + harmonics), Zp)
        return Z

    def __call__(self, x: ArrayLike) -> np.ndarray:
        # the wavelength-limited Fourier series of the samples, periodic
        p, Zp = self.line_coefficients()
        P = self.period_bays_ * self.sleeper_spacing
        x = np.asarray(x, dtype=float)
        ph = np.exp(2j * math.pi * np.multiply.outer(x, p) / P)
        return np.real(ph @ Zp)

    @property
    def max_height(self) -> float:
        """Sum of the line amplitudes ``sum |Z_p|`` [m] (an upper bound of ``|z|``)."""
        return float(np.sum(np.abs(self.line_coefficients()[1])))


class Coefficients(Roughness):
    """A roughness given directly by its coefficients ``Z[n, k + K]`` [m] (paper Eqs. 6-7).

    For an excitation that is not a profile (paper Eq. 33's equivalent roughness, a quasi-static
    deflection, a sweep's unit harmonic). A solver with more harmonics than ``K`` pads the array with
    zeros; one with fewer truncates it if the dropped coefficients are zero (else `InputError`).

    Parameters
    ----------
    values : array_like
        Complex ``(N, 2K+1)`` array; row ``n`` holds the wavenumbers ``(k + n/N) beta0``, ``k = -K .. K``.
    sleeper_spacing : float, optional
        ``L`` [m] the coefficients refer to, checked against the track; needed to evaluate ``z(x)``.
    """

    def __init__(self, values: ArrayLike, sleeper_spacing: float | None = None) -> None:
        Z = np.array(values, dtype=complex)
        if Z.ndim != 2 or Z.shape[0] < 1 or Z.shape[1] % 2 != 1:
            raise InputError(
                f"roughness coefficients must be an (N, 2K+1) array, got shape {Z.shape}"
            )
        if not np.all(np.isfinite(Z)):
            raise InputError("roughness coefficients must all be finite")
        if sleeper_spacing is not None:
            sleeper_spacing = check_positive("track.sleeper_spacing", sleeper_spacing, "m")
        Z.setflags(write=False)
        self._Z = Z
        self.sleeper_spacing = sleeper_spacing

    @property
    def values(self) -> np.ndarray:
        """The coefficient array ``Z[n, k + K]`` [m] (read-only)."""
        return self._Z

    @property
    def harmonics(self) -> int:
        """``K`` of the array."""
        return (self._Z.shape[1] - 1) // 2

    def __repr__(self) -> str:
        N, cols = self._Z.shape
        return f"Coefficients(N={N}, K={(cols - 1) // 2}, max|Z|={float(np.abs(self._Z).max()):.3g} m)"

    def __eq__(self, other: object) -> bool:
        return (
            isinstance(other, Coefficients)
            and self.sleeper_spacing == other.sleeper_spacing
            and self._Z.shape == other._Z.shape
            and bool(np.array_equal(self._Z, other._Z))
        )

    __hash__ = None  # type: ignore[assignment]

    def _check_spacing(self, sleeper_spacing: float) -> None:
        if self.sleeper_spacing is not None and not math.isclose(
            sleeper_spacing, self.sleeper_spacing, rel_tol=1e-12
        ):
            raise InputError(
                f"roughness coefficients refer to L = {self.sleeper_spacing:g} m, track has {sleeper_spacing:g} m"
            )

    def period_bays(self, sleeper_spacing: float) -> int:
        self._check_spacing(sleeper_spacing)
        return int(self._Z.shape[0])

    def coefficients(self, sleeper_spacing: float, harmonics: int) -> np.ndarray:
        self._check_spacing(sleeper_spacing)
        K = self.harmonics
        if harmonics == K:
            return self._Z
        if harmonics > K:
            Z = np.zeros((self._Z.shape[0], 2 * harmonics + 1), dtype=complex)
            Z[:, harmonics - K : harmonics + K + 1] = self._Z
            return Z
        dropped = np.concatenate([self._Z[:, : K - harmonics], self._Z[:, K + harmonics + 1 :]], axis=1)
        if np.any(dropped != 0):
            k = np.nonzero(np.any(dropped != 0, axis=0))[0]
            need = int(np.max(np.abs(np.concatenate([np.arange(-K, -harmonics), np.arange(harmonics + 1, K + 1)])[k])))
            raise InputError(
                f"roughness coefficients reach order |k| = {need} > solver.harmonics = {harmonics}; raise it"
            )
        return self._Z[:, K - harmonics : K + harmonics + 1]

    def __call__(self, x: ArrayLike) -> np.ndarray:
        # the real part of Eq. (6); needs sleeper_spacing
        if self.sleeper_spacing is None:
            raise InputError("roughness coefficients need sleeper_spacing to be evaluated as a profile z(x)")
        N, _ = self._Z.shape
        K = self.harmonics
        beta0 = 2.0 * math.pi / self.sleeper_spacing
        wn = line_orders(N, K) * beta0
        x = np.asarray(x, dtype=float)
        ph = np.exp(1j * np.multiply.outer(x, wn.ravel()))
        return np.real(ph @ self._Z.ravel())

    @property
    def max_height(self) -> float:
        """``sum |Z|`` [m] (an upper bound of ``|z|``)."""
        return float(np.sum(np.abs(self._Z)))
