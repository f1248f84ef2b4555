"""Resource estimates of every large computation, and the limit above which fourail refuses to start one.

Measured: a solve holds a dense block of ``((2K+1) M)^2`` entries per excited block (``N`` of them, ``M``
wheels), about 30-41 bytes per entry at peak beyond the 95 MB of the loaded modules, and takes about 0.15-0.3 us
per entry (N = 8-40, K = 100-300, M = 1-4, one BLAS thread: 0.2-3.2 GB, 0.4-17 s). Force histories, pass-by records, decay grids, the growth model and whole
studies have their estimates here too (`estimate_history`, `estimate_passby`, `estimate_decay`,
`estimate_growth`, `estimate_study`), each checked by `check_memory` before its arrays are made. The limit
`memory_limit` is ``FOURAIL_MEMORY_LIMIT`` (``"8GB"``, ``"none"``) or half the memory available to the
process. `keep_freed_memory` keeps the memory a computation frees in the process for its next arrays (the
command line and the pool's workers call it).
"""

from __future__ import annotations

import functools
import math
import os
import re
from dataclasses import dataclass

from .errors import InputError

__all__ = ["ResourceEstimate", "estimate_solve", "memory_limit", "physical_memory", "available_memory",
           "check_resources", "check_memory", "estimate_synthesis", "estimate_history", "estimate_period_samples",
           "estimate_table", "estimate_passby", "estimate_decay", "estimate_growth", "estimate_study",
           "format_bytes", "format_duration", "keep_freed_memory", "BYTES_PER_BLOCK_ENTRY", "SECONDS_PER_BLOCK_ENTRY",
           "DEFAULT_FRACTION", "BYTES_PER_SYNTHESIS_SAMPLE", "HISTORY_CHUNK_ENTRIES", "SECONDS_PER_MOVING_FREQUENCY"]

#: Peak bytes per entry of the ``N`` blocks of ``((2K+1) M)^2`` entries (measured 30-41, see the module notes).
BYTES_PER_BLOCK_ENTRY = 48.0
#: Memory of a solve besides its blocks [bytes] (the loaded modules, measured 95 MB).
BYTES_SOLVE_BASE = 120e6
#: Seconds per block entry (measured 0.15-0.3 us, order of magnitude only).
SECONDS_PER_BLOCK_ENTRY = 3e-7
#: Seconds per frequency of moving-load receptances (the paper track at 40 m/s, one BLAS thread: measured 16-34
#: ms; order of magnitude only, for the status line of ``fourail receptance --speed``).
SECONDS_PER_MOVING_FREQUENCY = 0.025
#: Default limit: this fraction of the memory available to the process (`available_memory`).
DEFAULT_FRACTION = 0.5
#: Peak bytes per sample and realisation of a random roughness synthesis (measured, see the module notes).
BYTES_PER_SYNTHESIS_SAMPLE = 64.0

#: Phases ``exp(i omega t)`` of a force history made at once (times x components): 16 MB of complex numbers.
HISTORY_CHUNK_ENTRIES = 2**20
#: Peak bytes per entry of a history chunk (times, phases, their exponential) and per time (times, result).
BYTES_PER_HISTORY_ENTRY = 48.0
BYTES_PER_HISTORY_TIME = 32.0
#: Peak bytes per sample of a force history over one period by an inverse FFT (spectrum, transform, real part).
BYTES_PER_PERIOD_SAMPLE = 48.0
#: Peak bytes per cell of a table written as CSV (a Python float in a column list, its text, the row strings).
BYTES_PER_TABLE_CELL = 160.0
#: Pass-by records: peak bytes per record sample and (point, wheel) pair (offsets, keys, the field gathered),
#: per distinct offset and (point, wheel) pair (the fields at every offset), per sample and point (the
#: filtered records of each quantity and their transforms), and of the field evaluation (chunks of offsets).
#: Measured with tracemalloc: 43-436 MB for 2-41 points, 1-4 wheels, K = 20; the estimate is 10-40 % above.
BYTES_PER_PASSBY_PAIR_SAMPLE = 48.0
BYTES_PER_PASSBY_OFFSET_PAIR = 16.0
BYTES_PER_PASSBY_POINT_SAMPLE = 256.0
BYTES_PASSBY_FIELDS = 50e6
#: Prepared fields and the solve per block and squared response order (measured: N = 20, 137 orders, 2-4 wheels,
#: 335-364 MB at peak).
BYTES_PER_PASSBY_BLOCK_ORDER2 = 800.0
#: Decay rates: peak bytes per frequency of a band (the bay solver of the transfer receptance) and per
#: frequency and position (the mobilities).
BYTES_PER_DECAY_FREQUENCY = 3000.0
BYTES_PER_DECAY_ENTRY = 64.0
#: Study: bytes held per point besides its outputs (its case, status, error and warning texts, bookkeeping),
#: and the copies of its output values held at once (the finished points, their stacked arrays, the Dataset).
#: Measured with tracemalloc: 12 kB per point with 3.3 kB of outputs, 18 kB with 4.7 kB.
BYTES_PER_STUDY_POINT = 6e3
STUDY_OUTPUT_COPIES = 3.0

_UNITS = {"": 1, "b": 1, "kb": 1e3, "mb": 1e6, "gb": 1e9, "tb": 1e12, "kib": 2**10, "mib": 2**20, "gib": 2**30,
          "tib": 2**40, "k": 1e3, "m": 1e6, "g": 1e9, "t": 1e12}


@dataclass(frozen=True)
class ResourceEstimate:
    """Estimated peak memory and time of a solve.

    Attributes
    ----------
    memory_bytes : float (peak memory [bytes])
    seconds : float
        Wall time [s] (order of magnitude).
    period_bays, harmonics, wheels : int (``N``, ``K`` and ``M``)
    """

    memory_bytes: float
    seconds: float
    period_bays: int
    harmonics: int
    wheels: int

    def __repr__(self) -> str:
        return (f"ResourceEstimate(N={self.period_bays}, K={self.harmonics}, M={self.wheels}: "
                f"{format_bytes(self.memory_bytes)}, ~{self.seconds:.3g} s)")


def format_bytes(n: float) -> str:
    """``16.5 GB``-style text of a byte count.

    Parameters
    ----------
    n : float

    Returns
    -------
    str
    """
    for unit, size in (("TB", 1e12), ("GB", 1e9), ("MB", 1e6), ("kB", 1e3)):
        if n >= size:
            return f"{n / size:.3g} {unit}"
    return f"{n:.0f} B"


def format_duration(seconds: float) -> str:
    """``3.2 s``, ``5 min``, ``2.3 h`` or ``4.1 days``: a duration in its largest sensible unit.

    Parameters
    ----------
    seconds : float

    Returns
    -------
    str
    """
    for unit, size, least in (("days", 86400.0, 2 * 86400.0), ("h", 3600.0, 3600.0), ("min", 60.0, 60.0)):
        if seconds >= least:
            return f"{seconds / size:.2g} {unit}"
    if seconds >= 0.1:
        return f"{seconds:.2g} s"
    return f"{1e3 * seconds:.2g} ms"


def estimate_solve(period_bays: int, harmonics: int, wheels: int = 1) -> ResourceEstimate:
    """Peak memory and time of solving ``N`` blocks of truncation ``K`` for ``M`` wheels: ``N ((2K+1) M)^2`` entries.

    Parameters
    ----------
    period_bays : int (blocks ``N`` with excitation, at most the roughness period [sleeper bays])
    harmonics : int (truncation ``K``)
    wheels : int (number of wheels ``M``)

    Returns
    -------
    ResourceEstimate
    """
    N, K, M = int(period_bays), int(harmonics), int(wheels)
    entries = float(N) * float((2 * K + 1) * M) ** 2
    return ResourceEstimate(BYTES_PER_BLOCK_ENTRY * entries + BYTES_SOLVE_BASE, SECONDS_PER_BLOCK_ENTRY * entries,
                            N, K, M)


def physical_memory() -> float | None:
    """Physical memory of the machine [bytes], or None if unknown.

    Returns
    -------
    float or None
    """
    try:
        return float(os.sysconf("SC_PAGE_SIZE")) * float(os.sysconf("SC_PHYS_PAGES"))
    except (ValueError, OSError, AttributeError):
        return None


@functools.cache
def _cgroup_memory() -> float | None:
    """``memory.max`` of the process's control group (v2) or ``memory.limit_in_bytes`` (v1) [bytes], read once per
    process (two file reads per solve had been 0.15-0.25 ms of a 7 ms one-wheel solve)."""
    for path in ("/sys/fs/cgroup/memory.max", "/sys/fs/cgroup/memory/memory.limit_in_bytes"):
        try:
            with open(path, encoding="ascii") as fh:
                text = fh.read().strip()
        except OSError:
            continue
        if text.isdigit() and 0 < int(text) < 2**60:
            return float(text)
    return None


def _address_space_limit() -> float | None:
    """The soft address-space limit (``ulimit -v``) [bytes], or None when unlimited or unknown."""
    try:
        import resource
    except ImportError:  # not on every platform
        return None
    try:
        soft, _ = resource.getrlimit(resource.RLIMIT_AS)
    except (ValueError, OSError):
        return None
    return None if soft in (resource.RLIM_INFINITY, -1) or soft <= 0 else float(soft)


#: glibc's ``mallopt`` parameters and the values `keep_freed_memory` sets (the largest mmap threshold glibc takes).
_M_TRIM_THRESHOLD, _M_MMAP_THRESHOLD = -1, -3
_MMAP_THRESHOLD = 32 * 2**20


def keep_freed_memory(trim_threshold: float = 1e9) -> bool:
    """Keep the memory freed by this process for its next arrays, up to `trim_threshold` bytes (glibc only).

    The solver's temporaries (1-30 MB: receptance blocks, matrices, the frequencies of a quadrature) are
    allocated and freed many times a solve. By default glibc maps the larger ones afresh and gives freed memory
    back to the kernel, so their pages are faulted in again at the next use (a fault costs 2-20 us on a
    virtual machine): the locomotive's solve (K = 50) had 2 700-6 000 faults, 12-25 % of its CPU time. With
    allocations up to 32 MB from the heap and up to `trim_threshold` of its free top kept, the same solves had
    none; paired in turn, 2-20 % faster. Memory stays at its peak until the process ends (what a computation
    frees is reused by the next one). `fourail` commands and the workers of `fourail.pool.local_pool` call
    this on start; a program that solves many cases in one process may call it too. Elsewhere than glibc (macOS,
    Windows, musl) nothing changes.

    Parameters
    ----------
    trim_threshold : float
        Free memory [bytes] at the top of the heap above which it is given back to the kernel, 32 MiB to
        ``2**31 - 1`` (the allocator's int).

    Returns
    -------
    bool
        Whether the allocator took both settings.
    """
    if isinstance(trim_threshold, bool) or not _MMAP_THRESHOLD <= trim_threshold <= 2**31 - 1:
        raise InputError(f"trim_threshold must be in [{_MMAP_THRESHOLD}, {2**31 - 1}] bytes, got {trim_threshold!r}")
    try:
        import ctypes

        libc = ctypes.CDLL(None)
        mallopt = libc.mallopt
        libc.gnu_get_libc_version  # noqa: B018  (glibc's own symbol: the parameters below are glibc's)
    except (OSError, AttributeError):
        return False
    mallopt.argtypes, mallopt.restype = [ctypes.c_int, ctypes.c_int], ctypes.c_int
    return bool(mallopt(_M_MMAP_THRESHOLD, _MMAP_THRESHOLD)) and bool(mallopt(_M_TRIM_THRESHOLD, int(trim_threshold)))


def available_memory() -> float | None:
    """Memory available to this process [bytes]: the least of physical memory, cgroup and ``ulimit -v`` limits.

    Returns
    -------
    float or None
    """
    known = [m for m in (physical_memory(), _cgroup_memory(), _address_space_limit()) if m is not None]
    return min(known) if known else None


def memory_limit() -> float:
    """The memory limit [bytes] of a solve (``inf``: no limit; `InputError` for a bad ``FOURAIL_MEMORY_LIMIT``).

    Returns
    -------
    float
    """
    text = os.environ.get("FOURAIL_MEMORY_LIMIT", "").strip().lower()
    if text in ("0", "none", "off", "inf"):
        return math.inf
    if text:
        m = re.fullmatch(r"([0-9]*\.?[0-9]+(?:e[+-]?[0-9]+)?)\s*([a-z]*)", text)
        if not m or m.group(2) not in _UNITS or float(m.group(1)) <= 0:
            raise InputError(f"FOURAIL_MEMORY_LIMIT must be a size like 8GB, 500MB or 4e9 (or none), got {text!r}")
        return float(m.group(1)) * _UNITS[m.group(2)]
    avail = available_memory()
    return math.inf if avail is None else DEFAULT_FRACTION * avail


def check_resources(estimate: ResourceEstimate, limit: float | None = None) -> ResourceEstimate:
    """Refuse a solve whose memory estimate exceeds the limit, with a one-line message saying what to change.

    Parameters
    ----------
    estimate : ResourceEstimate (from `estimate_solve`)
    limit : float, optional (memory limit [bytes]; default `memory_limit`)

    Returns
    -------
    ResourceEstimate
    """
    limit = memory_limit() if limit is None else float(limit)
    if estimate.memory_bytes > limit:
        N, K, M = estimate.period_bays, estimate.harmonics, estimate.wheels
        raise InputError(
            f"this solve ({N} excited blocks, K = {K}, {M} wheel{'s' if M > 1 else ''}) would need about "
            f"{format_bytes(estimate.memory_bytes)} of memory (limit {format_bytes(limit)}); memory grows as "
            f"N ((2K+1) M)^2: lower solver.harmonics, roughness.period_bays or the wheels, or raise FOURAIL_MEMORY_LIMIT"
        )
    return estimate


def estimate_synthesis(n_samples: int, realisations: int = 1) -> float:
    """Peak memory [bytes] ``BYTES_PER_SYNTHESIS_SAMPLE n (R + 1)`` of synthesising `realisations` profiles.

    Parameters
    ----------
    n_samples : int (samples per period)
    realisations : int (number of profiles)

    Returns
    -------
    float
    """
    return BYTES_PER_SYNTHESIS_SAMPLE * float(n_samples) * (float(realisations) + 1.0)


def check_memory(what: str, memory_bytes: float, change: str, limit: float | None = None) -> float:
    """Refuse a computation whose memory estimate exceeds the limit, with one line saying what to change.

    Parameters
    ----------
    what : str
        The computation, e.g. ``"the roughness synthesis (N = 10^8 bays)"``.
    memory_bytes : float (its estimated peak memory [bytes])
    change : str
        What the user can lower, naming the key, e.g. ``"lower roughness.period_bays"``.
    limit : float, optional (memory limit [bytes]; default `memory_limit`)

    Returns
    -------
    float
    """
    limit = memory_limit() if limit is None else float(limit)
    if not memory_bytes <= limit:
        raise InputError(
            f"{what} would need about {format_bytes(memory_bytes)} of memory (limit {format_bytes(limit)}): "
            f"{change}, or raise FOURAIL_MEMORY_LIMIT"
        )
    return memory_bytes


def estimate_history(times: int, components: int) -> float:
    """Peak memory [bytes] of a force history at `times` instants of `components` Fourier components.

    The phases are made in chunks of at most `HISTORY_CHUNK_ENTRIES` (times x components).

    Parameters
    ----------
    times : int (instants asked for)
    components : int (non-zero Fourier coefficients)

    Returns
    -------
    float
    """
    entries = min(float(times) * float(max(components, 1)), float(HISTORY_CHUNK_ENTRIES))
    return BYTES_PER_HISTORY_TIME * float(times) + BYTES_PER_HISTORY_ENTRY * entries


def estimate_period_samples(samples: int) -> float:
    """Peak memory [bytes] of a force history sampled over one period by an inverse FFT of `samples` points.

    Parameters
    ----------
    samples : int

    Returns
    -------
    float
    """
    return BYTES_PER_PERIOD_SAMPLE * float(samples)


def estimate_table(rows: int, columns: int) -> float:
    """Peak memory [bytes] of writing a table of `rows` x `columns` numbers as CSV.

    Parameters
    ----------
    rows, columns : int

    Returns
    -------
    float
    """
    return BYTES_PER_TABLE_CELL * float(rows) * float(columns)


def estimate_passby(samples: int, points: int, wheels: int, offsets: int, blocks: int = 1,
                    orders: int = 117) -> float:
    """Peak memory [bytes] of pass-by records: `samples` instants at `points` points as `wheels` wheels pass.

    Parameters
    ----------
    samples : int (record samples, the filters' extension included)
    points : int (rail points and sleepers)
    wheels : int
    offsets : int
        Distinct point-to-wheel offsets over the record (at most ``samples x points x wheels``).
    blocks, orders : int
        Blocks ``N`` (the roughness period in bays) and response orders ``2 (K + extra) + 1``: every block's
        poles, residue vectors and real-axis part are held at once (about ``orders^2`` each).

    Returns
    -------
    float
    """
    pairs = float(points) * float(wheels)
    return (BYTES_PASSBY_FIELDS + BYTES_PER_PASSBY_PAIR_SAMPLE * pairs * float(samples)
            + BYTES_PER_PASSBY_OFFSET_PAIR * pairs * float(offsets)
            + BYTES_PER_PASSBY_POINT_SAMPLE * float(points) * float(samples)
            + BYTES_PER_PASSBY_BLOCK_ORDER2 * float(blocks) * float(orders) ** 2)


def estimate_decay(frequencies_per_band: int, positions: int) -> float:
    """Peak memory [bytes] of the decay rates of one band (bands are computed one after the other).

    Parameters
    ----------
    frequencies_per_band : int
    positions : int (force positions)

    Returns
    -------
    float
    """
    n = float(frequencies_per_band)
    return BYTES_PER_DECAY_FREQUENCY * n + BYTES_PER_DECAY_ENTRY * n * float(positions)


def estimate_growth(period_bays: int, harmonics: int, wheels: list[int] | tuple[int, ...], samples: int) -> float:
    """Peak memory [bytes] of a growth model: its factorised blocks, its growth rates and an update.

    Every traffic entry of ``M`` wheels keeps ``N`` factorised blocks of ``(M (2K+1))^2`` entries (their
    making takes about three times as much again, one entry at a time); the growth rates and the solution
    operators add about ``160 N (2K+1)^2 M`` bytes, an update the forces and depths at the `samples` points
    of the period. Measured with tracemalloc: 40-509 MB for N = 20-100, K = 30-100, one and four wheels; the
    estimate is up to 2.4 times above.

    Parameters
    ----------
    period_bays, harmonics : int (``N`` and ``K``)
    wheels : sequence of int (wheels of each traffic entry)
    samples : int (points of the period at which the wear law is evaluated)

    Returns
    -------
    float
    """
    unit = float(period_bays) * float(2 * int(harmonics) + 1) ** 2
    M = [float(m) for m in wheels] or [1.0]
    blocks = 32.0 * unit * sum(m * m for m in M)
    making = blocks + 56.0 * unit * max(M) ** 2
    rates = blocks + 160.0 * unit * sum(M) + 64.0 * float(samples) * max(M)
    return max(making, rates) + 25e6


def estimate_study(points: int, output_bytes: float) -> float:
    """Peak memory [bytes] of a study of `points` points, each with `output_bytes` of output values.

    A study holds every point's case and results until its dataset is written.

    Parameters
    ----------
    points : int
    output_bytes : float (bytes of one point's output variables)

    Returns
    -------
    float
    """
    return float(points) * (BYTES_PER_STUDY_POINT + STUDY_OUTPUT_COPIES * float(output_bytes))
