"""Output variables of a study: a registry of named outputs, each a set of Dataset variables.

An `Output` declares its variables for a `StudyShape` known before any work starts and computes them at a
point; padding (fewer wheels, a shorter period or a smaller ``K`` than the largest) is NaN.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any, Callable, Mapping, Sequence

import numpy as np

from ..errors import InputError

__all__ = ["Output", "Variable", "StudyShape", "Point", "register_output", "available_outputs",
           "check_outputs", "get_output", "needs_solution", "FREQUENCY_BANDS", "DECAY_BANDS"]

#: 1/3-octave frequency band numbers of ``force_bands`` (centre ``10^(n/10)`` Hz: 10 Hz .. 10 kHz).
FREQUENCY_BANDS = tuple(range(10, 41))
#: 1/3-octave band numbers of ``decay_rates`` (50 Hz .. 5 kHz, the bands of ISO 3095's limits).
DECAY_BANDS = tuple(range(17, 38))


@dataclass(frozen=True)
class StudyShape:
    """Sizes of the output dimensions over every point of a study (the largest of each).

    Parameters
    ----------
    wheels, blocks, harmonics : int
        Largest number of wheels ``M``, roughness period ``N`` [bays] and truncation ``K``.
    """

    wheels: int
    blocks: int
    harmonics: int


@dataclass(frozen=True)
class Variable:
    """One Dataset variable of an output.

    Parameters
    ----------
    name : str (variable name)
    dims : tuple of str
        Its own dimensions (after the study's swept dimensions).
    units : str
        Units (``"1"``: dimensionless; ``"dB re 1 N"`` etc. for levels).
    description : str (what it holds, with its sign convention)
    dtype : str (``"float64"`` or ``"complex128"``)
    """

    name: str
    dims: tuple
    units: str
    description: str
    dtype: str = "float64"


@dataclass(frozen=True)
class Point:
    """What an output sees of one solved point.

    Parameters
    ----------
    case : Case (the point's case)
    result : InteractionResult or None (its solution; None when no output of the study needs it)
    solver : InteractionSolver or None
        The solver (shared by the points of the same track, wheels and speed).
    """

    case: Any
    result: Any
    solver: Any


@dataclass(frozen=True)
class Output:
    """A named study output.

    Parameters
    ----------
    name : str (the name used in ``outputs = [...]``)
    variables : callable
        ``variables(shape: StudyShape) -> list of Variable``.
    compute : callable
        ``compute(point: Point, shape: StudyShape) -> {variable name: numpy array}`` of the variables' own shapes.
    coords : callable
        ``coords(shape) -> {dimension: (values, attrs)}`` of the output's own dimensions.
    moving : bool
        Whether it needs the moving wheels' solution (``Point.result``); a study of outputs of the track alone
        (False) solves no interaction.
    supercell : bool
        Whether it takes super-cell tracks (``[track.supercell]``, ``[[track.dampers]]``): outputs of the track
        alone and of the interaction result do (orders and blocks then count harmonics of ``c/S_L`` and
        super-cells, ``component_frequency`` is in Hz either way).
    """

    name: str
    variables: Callable[[StudyShape], list]
    compute: Callable[[Point, StudyShape], dict]
    coords: Callable[[StudyShape], dict]
    moving: bool = True
    supercell: bool = True


_REGISTRY: dict[str, Output] = {}


def register_output(output: Output) -> Output:
    """Add an output to the registry (replacing one of the same name) and return it.

    Parameters
    ----------
    output : Output

    Returns
    -------
    Output
    """
    _REGISTRY[output.name] = output
    return output


def available_outputs() -> list[str]:
    """Names of the registered outputs."""
    return sorted(_REGISTRY)


def get_output(name: str) -> Output:
    """The registered output `name` (`InputError` listing the known ones).

    Parameters
    ----------
    name : str

    Returns
    -------
    Output
    """
    if name not in _REGISTRY:
        raise InputError(f"outputs: unknown output {name!r}; known: {', '.join(available_outputs())}")
    return _REGISTRY[name]


def check_outputs(names: Any) -> tuple[str, ...]:
    """Check ``outputs = [...]``: a non-empty array of known names, none twice.

    Parameters
    ----------
    names : any (the value of ``outputs``)

    Returns
    -------
    tuple of str
    """
    if isinstance(names, str):
        names = [names]
    if not isinstance(names, (list, tuple)) or not names:
        raise InputError(f"outputs must be a non-empty array of names; known: {', '.join(available_outputs())}")
    for n in names:
        get_output(str(n))
    if len(set(names)) != len(names):
        raise InputError("outputs: a name is given twice")
    return tuple(str(n) for n in names)


def needs_solution(names: Sequence[str]) -> bool:
    """Whether any of the outputs `names` needs the moving wheels' solution.

    Parameters
    ----------
    names : sequence of str

    Returns
    -------
    bool
    """
    return any(get_output(n).moving for n in names)


def _wheel_coord(shape: StudyShape) -> dict[str, tuple]:
    return {"wheel": (np.arange(shape.wheels), {"long_name": "wheel index (0-based, case order)"})}


# -- force_components ----------------------------------------------------------
def _force_variables(shape: StudyShape) -> list[Variable]:
    return [
        Variable("force", ("wheel", "block", "order"), "N",
                 "complex wheel/rail force coefficient P[n, l, k] (compressive positive, time factor "
                 "exp(+i (k + n/N) Omega0 t)); P[0, l, 0] = static load", "complex128"),
        Variable("force_amplitude", ("wheel", "block", "order"), "N",
                 "single-sided amplitude 2|P| of each force component (|P| at n = k = 0)"),
        Variable("component_frequency", ("block", "order"), "Hz",
                 "frequency (k + n/N) c/L of each component"),
        Variable("period_bays", (), "1", "roughness period N [bays] of the point"),
    ]


def _force_compute(point: Point, shape: StudyShape) -> dict[str, np.ndarray]:
    r = point.result
    N, K, M = r.period_bays, r.harmonics, len(r.wheels)
    Kmax = shape.harmonics
    P = np.full((shape.wheels, shape.blocks, 2 * Kmax + 1), np.nan + 0j)
    P[:M, :N, Kmax - K:Kmax + K + 1] = np.transpose(r.coefficients, (1, 0, 2))
    amp = np.full(P.shape, np.nan)
    amp[:M, :N, Kmax - K:Kmax + K + 1] = np.transpose(r.amplitudes(), (1, 0, 2))
    freq = np.full((shape.blocks, 2 * Kmax + 1), np.nan)
    freq[:N, Kmax - K:Kmax + K + 1] = r.frequencies()
    return {"force": P, "force_amplitude": amp, "component_frequency": freq, "period_bays": np.float64(N)}


def _force_coords(shape: StudyShape) -> dict[str, tuple]:
    return {
        **_wheel_coord(shape),
        "block": (np.arange(shape.blocks), {"long_name": "block n of the N-bay period (fraction n/N)"}),
        "order": (np.arange(-shape.harmonics, shape.harmonics + 1), {"long_name": "harmonic order k"}),
    }


register_output(Output("force_components", _force_variables, _force_compute, _force_coords))


# -- force_bands ---------------------------------------------------------------
def _band_variables(shape: StudyShape) -> list[Variable]:
    return [Variable("force_band_level", ("wheel", "frequency_band"), "dB re 1 N",
                     "dynamic force in 1/3-octave bands, 10 log10(mean square / 1 N^2); NaN: no "
                     "component in the band or band not wholly below K c/L")]


def _band_compute(point: Point, shape: StudyShape) -> dict[str, np.ndarray]:
    from ..results.band_forces import force_bands

    r = point.result
    out = np.full((shape.wheels, len(FREQUENCY_BANDS)), np.nan)
    index = {b: i for i, b in enumerate(FREQUENCY_BANDS)}
    for l in range(len(r.wheels)):
        fb = force_bands(r, l)
        for centre, level in zip(fb.frequency_hz, fb.level_db):
            i = index.get(int(round(10.0 * np.log10(centre))))
            if i is not None:
                out[l, i] = level
    return {"force_band_level": out}


def _band_coords(shape: StudyShape) -> dict[str, tuple]:
    from ..bands import band_centre

    centres = np.asarray(band_centre(np.array(FREQUENCY_BANDS)), dtype=float)
    return {**_wheel_coord(shape),
            "frequency_band": (centres, {"units": "Hz", "long_name": "exact 1/3-octave band centre 10^(n/10)"})}


register_output(Output("force_bands", _band_variables, _band_compute, _band_coords))


# -- equivalent_roughness ------------------------------------------------------
def _eq_variables(shape: StudyShape) -> list[Variable]:
    return [
        Variable("equivalent_roughness", ("wheel", "equivalent_order"), "m",
                 "complex roughness Z_0k equivalent to the moving axle load (Eq. 33), positive upwards, "
                 "at wavelength L/k", "complex128"),
        Variable("equivalent_roughness_level", ("wheel", "equivalent_order"), "dB re 1 um",
                 "20 log10(sqrt(2)|Z_0k| / 1 um) of the equivalent roughness at wavelength L/k"),
    ]


def _eq_compute(point: Point, shape: StudyShape) -> dict[str, np.ndarray]:
    r = point.result
    M, K = len(r.wheels), r.harmonics
    Z = np.full((shape.wheels, shape.harmonics), np.nan + 0j)
    lev = np.full((shape.wheels, shape.harmonics), np.nan)
    for l in range(M):
        _, z = r.equivalent_roughness(l)
        Z[l, :K] = z
        lev[l, :K] = r.equivalent_roughness_levels(l)[1]
    return {"equivalent_roughness": Z, "equivalent_roughness_level": lev}


def _eq_coords(shape: StudyShape) -> dict[str, tuple]:
    return {**_wheel_coord(shape),
            "equivalent_order": (np.arange(1, shape.harmonics + 1),
                                 {"long_name": "order k of the equivalent roughness (wavelength L/k)"})}


register_output(Output("equivalent_roughness", _eq_variables, _eq_compute, _eq_coords))


# -- rolling_noise -------------------------------------------------------------
#: The components of ``rolling_noise``.
NOISE_COMPONENTS = ("rail", "sleeper", "wheel", "total")


def _noise_variables(shape: StudyShape) -> list[Variable]:
    return [
        Variable("sound_power_level", ("component", "cnossos_band"), "dB re 1e-12 W",
                 "rolling-noise sound power of the vehicle (both rails and wheels) per band (fourail noise); NaN: "
                 "the band is beyond K c/L or the roughness cut-off"),
        Variable("sound_power_dba", ("component",), "dB(A) re 1e-12 W", "A-weighted total over the bands computed"),
        Variable("passby_laeq", (), "dB(A) re 20 uPa", "L_pAeq,Tp at the [noise] receiver (ISO 3095 position)"),
        Variable("track_transfer", ("cnossos_band",), "dB", "CNOSSOS-EU L_H,TR per axle of the point's track"),
        Variable("vehicle_transfer", ("cnossos_band",), "dB", "CNOSSOS-EU L_H,VEH per axle of the point's wheels"),
    ]


def _noise_compute(point: Point, shape: StudyShape) -> dict[str, np.ndarray]:
    from ..noise.cnossos import CNOSSOS_BANDS
    from ..noise.sound import NoiseSetup, rolling_noise

    case = point.case
    cf = case.contact_filter
    nz = rolling_noise(case.layout_track, point.result, case.noise if case.noise is not None else NoiseSetup(),
                       contact_half_length=None if cf is None else cf.half_length,
                       contact_weighting="pressure" if cf is not None and cf.weighting == "pressure" else "uniform")
    index = {b: i for i, b in enumerate(CNOSSOS_BANDS)}
    cols = [index[int(b)] for b in nz.band_numbers if int(b) in index]
    keep = [i for i, b in enumerate(nz.band_numbers) if int(b) in index]
    levels = np.full((len(NOISE_COMPONENTS), len(CNOSSOS_BANDS)), np.nan)
    for c, name in enumerate(NOISE_COMPONENTS):
        levels[c, cols] = nz.levels_db(name)[keep]
    tf = nz.transfer_functions()
    track, vehicle = np.full(len(CNOSSOS_BANDS), np.nan), np.full(len(CNOSSOS_BANDS), np.nan)
    track[cols], vehicle[cols] = tf["track_db_per_axle"][keep], tf["vehicle_db_per_axle"][keep]
    return {"sound_power_level": np.where(np.isfinite(levels), levels, np.nan),
            "sound_power_dba": np.array([nz.total_dba(n) for n in NOISE_COMPONENTS]),
            "passby_laeq": np.float64(nz.passby_laeq_db), "track_transfer": track, "vehicle_transfer": vehicle}


def _noise_coords(shape: StudyShape) -> dict[str, tuple]:
    from ..bands import band_centre
    from ..noise.cnossos import CNOSSOS_BANDS

    return {"component": (np.array(NOISE_COMPONENTS), {"long_name": "radiating component"}),
            "cnossos_band": (np.asarray(band_centre(np.array(CNOSSOS_BANDS)), dtype=float),
                             {"units": "Hz", "long_name": "CNOSSOS-EU 1/3-octave band centre 10^(n/10)"})}


register_output(Output("rolling_noise", _noise_variables, _noise_compute, _noise_coords))


# -- decay_rates -----------------------------------------------------------------
def _decay_variables(shape: StudyShape) -> list[Variable]:
    return [
        Variable("decay_rate", ("decay_band",), "dB/m",
                 "EN 15461 track decay rate (accelerometer at mid-span of bay 0 of a super-cell); NaN above the "
                 "rail's shear cut-on"),
        Variable("floquet_decay", ("decay_band",), "dB/m", "decay of the propagating Floquet wave, band mean"),
    ]


def _decay_compute(point: Point, shape: StudyShape) -> dict[str, np.ndarray]:
    from ..track_response.decay import shear_cut_on_frequency, track_decay_rates

    case = point.case
    top = min(10.0 ** (DECAY_BANDS[-1] / 10.0), shear_cut_on_frequency(case.track))
    rates = track_decay_rates(case.layout_track, fmin=50.0, fmax=top)
    index = {b: i for i, b in enumerate(DECAY_BANDS)}
    dr, fl = np.full(len(DECAY_BANDS), np.nan), np.full(len(DECAY_BANDS), np.nan)
    for b, a, f in zip(rates.band_numbers, rates.decay_rate_db_per_m, rates.floquet_db_per_m):
        if int(b) in index:
            dr[index[int(b)]], fl[index[int(b)]] = a, f
    return {"decay_rate": dr, "floquet_decay": np.where(np.isfinite(fl), fl, np.nan)}


def _decay_coords(shape: StudyShape) -> dict[str, tuple]:
    from ..bands import band_centre

    return {"decay_band": (np.asarray(band_centre(np.array(DECAY_BANDS)), dtype=float),
                           {"units": "Hz", "long_name": "exact 1/3-octave band centre 10^(n/10)"})}


register_output(Output("decay_rates", _decay_variables, _decay_compute, _decay_coords, moving=False))


def study_shape(cases: Sequence[Any]) -> StudyShape:
    """The largest wheels, period and ``K`` over the points' cases.

    Parameters
    ----------
    cases : sequence of Case (every point's case)

    Returns
    -------
    StudyShape
    """
    M = max(len(c.wheels) for c in cases)
    N = max(c.roughness.period_bays(c.layout_track.period) for c in cases)
    K = max(c.harmonics for c in cases)
    return StudyShape(wheels=M, blocks=N, harmonics=K)


def empty_values(names: Sequence[str], shape: StudyShape) -> dict[str, np.ndarray]:
    """NaN arrays of every variable of the outputs `names` at one point (a failed point's values).

    Parameters
    ----------
    names : sequence of str
    shape : StudyShape

    Returns
    -------
    dict
    """
    sizes = {"wheel": shape.wheels, "block": shape.blocks, "order": 2 * shape.harmonics + 1,
             "frequency_band": len(FREQUENCY_BANDS), "equivalent_order": shape.harmonics}
    out = {}
    for name in names:
        for coord_dim, (vals, _) in get_output(name).coords(shape).items():
            sizes[coord_dim] = len(vals)
        for v in get_output(name).variables(shape):
            out[v.name] = np.full(tuple(sizes[d] for d in v.dims), np.nan, dtype=v.dtype)
    return out


def variables_of(names: Sequence[str], shape: StudyShape) -> Mapping[str, Variable]:
    """Every variable of the outputs `names`, by name.

    Parameters
    ----------
    names, shape : As `empty_values`.

    Returns
    -------
    dict of Variable
    """
    return {v.name: v for n in names for v in get_output(n).variables(shape)}
