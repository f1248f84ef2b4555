"""Railhead roughness profiles for the time-domain model.

Any callable ``z(x)`` mapping a numpy array of positions [m] to heights [m]
(positive upwards) can be used as roughness; this module provides the two
built-ins: a single harmonic and a sampled profile repeated periodically.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from fractions import Fraction
from typing import Callable, Literal

import numpy as np
from numpy.typing import ArrayLike

from ..validation import InputError, check_finite, check_finite_array, check_nonnegative, check_positive

__all__ = ["HarmonicRoughness", "PeriodicProfile", "Roughness", "roughness_period"]

Roughness = Callable[[np.ndarray], np.ndarray]


@dataclass(frozen=True, kw_only=True)
class HarmonicRoughness:
    """Single-wavelength roughness ``z(x) = A cos(2 pi x / lambda + phase)``.

    Attributes
    ----------
    amplitude : float
        ``A`` [m], >= 0.
    wavelength : float
        ``lambda`` [m], > 0.
    phase : float
        ``phase`` [rad].
    """

    amplitude: float
    wavelength: float
    phase: float = 0.0

    def __post_init__(self) -> None:
        check_nonnegative("roughness.amplitude", self.amplitude, "m")
        check_positive("roughness.wavelength", self.wavelength, "m")
        check_finite("roughness.phase", self.phase)

    def __call__(self, x: ArrayLike) -> np.ndarray:
        x = np.asarray(x, dtype=float)
        return self.amplitude * np.cos(2.0 * math.pi * x / self.wavelength + self.phase)

    @property
    def max_height(self) -> float:
        """Largest ``|z|`` [m]."""
        return float(self.amplitude)

    def period_bays(self, sleeper_spacing: float, max_bays: int = 1000, rtol: float = 1e-9) -> int:
        """Smallest ``N`` such that ``N L`` is a whole number of wavelengths.

        Raises
        ------
        InputError
            If no ``N <= max_bays`` fits (``L / lambda`` not rational enough).
        """
        ratio = Fraction(sleeper_spacing / self.wavelength).limit_denominator(max_bays)
        if abs(float(ratio) - sleeper_spacing / self.wavelength) > rtol * max(1.0, sleeper_spacing / self.wavelength):
            raise InputError(
                f"roughness.wavelength {self.wavelength:g} m: L/lambda = {sleeper_spacing / self.wavelength:.12g} "
                f"is not a ratio of integers with denominator <= {max_bays}; the profile has no period of "
                "a whole number of sleeper bays"
            )
        return ratio.denominator


@dataclass(frozen=True, kw_only=True)
class PeriodicProfile:
    """A sampled roughness profile, repeated with period `period`.

    Attributes
    ----------
    x : tuple of float
        Sample positions [m], strictly increasing, within one period
        ``[x[0], x[0] + period)``.
    z : tuple of float
        Heights [m] (positive upwards) at `x`.
    period : float
        Repetition length [m], usually ``N`` sleeper spacings.
    interpolation : {"cubic", "linear", "fourier"}
        ``cubic``: periodic cubic spline; ``linear``: piecewise linear;
        ``fourier``: trigonometric interpolation (needs uniformly spaced
        samples), i.e. the band-limited profile that a Fourier series of the
        samples represents.
    """

    x: tuple
    z: tuple
    period: float
    interpolation: Literal["cubic", "linear", "fourier"] = "cubic"
    _eval: Callable[[np.ndarray], np.ndarray] = field(init=False, repr=False, compare=False)

    def __post_init__(self) -> None:
        x = check_finite_array("roughness.x", self.x)
        z = check_finite_array("roughness.z", self.z)
        period = check_positive("roughness.period", self.period, "m")
        if x.ndim != 1 or x.shape != z.shape or x.size < 2:
            raise InputError("roughness.x and roughness.z must be 1-D arrays of equal length >= 2")
        if np.any(np.diff(x) <= 0) or x[-1] - x[0] >= period:
            raise InputError(
                "roughness.x must increase strictly and span less than roughness.period "
                f"({period:g} m; do not repeat the first sample at x[0] + period)"
            )
        if self.interpolation not in ("cubic", "linear", "fourier"):
            raise InputError(
                f"roughness.interpolation must be cubic, linear or fourier, got {self.interpolation!r}"
            )
        object.__setattr__(self, "x", tuple(float(v) for v in x))
        object.__setattr__(self, "z", tuple(float(v) for v in z))
        x0 = float(x[0])
        if self.interpolation == "fourier":
            n = x.size
            if not np.allclose(np.diff(x), period / n, rtol=1e-9, atol=0.0):
                raise InputError(
                    "roughness.interpolation = 'fourier' needs uniform samples with spacing period/len(x)"
                )
            coef = np.fft.rfft(z) / n
            k = np.arange(coef.size)
            weight = np.full(coef.size, 2.0)
            weight[0] = 1.0
            if n % 2 == 0:
                weight[-1] = 1.0  # Nyquist term taken as the real cosine only

            def evaluate(xq: np.ndarray) -> np.ndarray:
                arg = 2.0 * math.pi * np.multiply.outer(xq - x0, k) / period
                return np.cos(arg) @ (weight * coef.real) - np.sin(arg) @ (weight * coef.imag)

        elif self.interpolation == "cubic":
            from scipy.interpolate import CubicSpline

            xs = np.append(x, x0 + period)
            zs = np.append(z, z[0])
            spline = CubicSpline(xs, zs, bc_type="periodic")

            def evaluate(xq: np.ndarray) -> np.ndarray:
                return spline(x0 + np.mod(xq - x0, period))

        else:
            xs = np.append(x, x0 + period)
            zs = np.append(z, z[0])

            def evaluate(xq: np.ndarray) -> np.ndarray:
                return np.interp(x0 + np.mod(xq - x0, period), xs, zs)

        object.__setattr__(self, "_eval", evaluate)

    def __call__(self, x: ArrayLike) -> np.ndarray:
        xq = np.asarray(x, dtype=float)
        return np.reshape(self._eval(np.atleast_1d(xq).ravel()), xq.shape)

    @property
    def max_height(self) -> float:
        """Largest ``|z|`` of the samples [m]."""
        return float(np.max(np.abs(self.z)))

    def period_bays(self, sleeper_spacing: float, rtol: float = 1e-9) -> int:
        """``N = period / L``, which must be a whole number.

        Raises
        ------
        InputError
            If the period is not a whole number of sleeper spacings.
        """
        n = self.period / sleeper_spacing
        if abs(n - round(n)) > rtol * n or round(n) < 1:
            raise InputError(
                f"roughness.period {self.period:g} m is not a whole number of sleeper spacings "
                f"({sleeper_spacing:g} m)"
            )
        return int(round(n))


def roughness_period(roughness: Roughness | None, sleeper_spacing: float) -> int:
    """Number of bays ``N`` after which track and roughness repeat together.

    1 for a smooth rail; from ``roughness.period_bays(L)`` for the built-ins.

    Raises
    ------
    InputError
        For a user callable without a ``period_bays`` method (give the
        fundamental frequency explicitly instead).
    """
    if roughness is None:
        return 1
    method = getattr(roughness, "period_bays", None)
    if method is None:
        raise InputError(
            "roughness: a plain callable has no known period; pass fundamental_frequency "
            "(c / (N L) for a profile repeating every N bays)"
        )
    return int(method(sleeper_spacing))
