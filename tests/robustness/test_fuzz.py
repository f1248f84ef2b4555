"""Property-based fuzzing (hypothesis) of case files, CSV inputs, command-line arguments, study files and
the options of ``growth``, ``passby`` and ``decay``.

Contract (`fuzz.run_hostile`): success with finite numbers, or exit 2 with a
one-line ``fourail: error: ...``; never a traceback, never a hang (each
example within `fuzz.TIME_LIMIT`), never partial output. The default run
checks a few examples of each kind; ``-m slow`` runs 2 600 of each of the
first four kinds and 2 000 of each of the others (the counts are printed at
the end of the run and written to docs/robustness.md).
"""

from __future__ import annotations

import warnings

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from . import fuzz

QUICK = settings(max_examples=8, deadline=None, database=None, derandomize=True,
                 suppress_health_check=list(HealthCheck))
SLOW = settings(max_examples=2600, deadline=None, database=None, suppress_health_check=list(HealthCheck))
#: The kinds added later: a handful in the default run, 2 000 under ``-m slow``.
FEW = settings(max_examples=5, deadline=None, database=None, derandomize=True,
               suppress_health_check=list(HealthCheck))
MANY = settings(max_examples=2000, deadline=None, database=None, suppress_health_check=list(HealthCheck))


def _case(example: tuple[bytes, bool]) -> None:
    data, out = example  # --out (PNG figures: slow) in one example of eight
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        fuzz.run_hostile("case file", ["run", "case.toml", "--harmonics", "3", "--json"]
                         + (["--out", "OUT/run"] if out else []), {"case.toml": data})


def _profile(data: bytes) -> None:
    fuzz.run_hostile("profile CSV", ["roughness", "--analyse", "p.csv", "--json"], {"p.csv": data})


def _spectrum(data: bytes) -> None:
    fuzz.run_hostile("spectrum CSV", ["roughness", "--file", "s.csv", "--json"], {"s.csv": data})


def _cli(argv: list[str]) -> None:
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        fuzz.run_hostile("CLI arguments", argv)


def _study(example: tuple[tuple[bytes, bytes | None], list[str], bool]) -> None:
    (text, case), argv, out = example  # out: the output folder exists beforehand
    files = {"study.toml": text, **({"case.toml": case} if case is not None else {})}
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        fuzz.run_hostile("study file", argv, files, out_folder=out, accept=fuzz.check_study_output)


def _options(kind: str):
    def check(example: tuple[tuple[list[str], dict[str, bytes]], bool]) -> None:
        (argv, files), out = example  # out: the output folder exists beforehand
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            limit = fuzz.GROWTH_TIME_LIMIT if kind == "growth options" else fuzz.TIME_LIMIT
            fuzz.run_hostile(kind, argv, files, out_folder=out, accept=fuzz.check_written, timeout=limit)
    return check


_OUT = st.integers(0, 3).map(bool)
_STUDIES = st.tuples(fuzz.study_texts(), fuzz.study_arguments(), _OUT)
_OPTIONS = {"growth options": st.tuples(fuzz.growth_arguments(), _OUT),
            "passby options": st.tuples(fuzz.passby_arguments(), _OUT),
            "decay options": st.tuples(fuzz.decay_arguments(), _OUT),
            "noise options": st.tuples(fuzz.noise_arguments(), _OUT)}


@QUICK
@given(st.tuples(fuzz.case_texts(), st.integers(0, 7).map(lambda i: i == 0)))
def test_hostile_case_files(data):
    _case(data)


@QUICK
@given(fuzz.csv_texts("x_m,z_m"))
def test_hostile_profile_csv(data):
    _profile(data)


@QUICK
@given(fuzz.csv_texts("wavelength_m,level_db"))
def test_hostile_spectrum_csv(data):
    _spectrum(data)


@QUICK
@given(fuzz.cli_arguments())
def test_hostile_cli_arguments(argv):
    _cli(argv)


@FEW
@given(_STUDIES)
def test_hostile_study_files(example):
    _study(example)


@pytest.mark.parametrize("kind", list(_OPTIONS))
def test_hostile_command_options(kind):
    given(_OPTIONS[kind])(FEW(_options(kind)))()


@pytest.mark.slow
@SLOW
@given(st.tuples(fuzz.case_texts(), st.integers(0, 7).map(lambda i: i == 0)))
def test_hostile_case_files_many(data):
    _case(data)


@pytest.mark.slow
@SLOW
@given(fuzz.csv_texts("x_m,z_m"))
def test_hostile_profile_csv_many(data):
    _profile(data)


@pytest.mark.slow
@SLOW
@given(fuzz.csv_texts("wavelength_m,level_db"))
def test_hostile_spectrum_csv_many(data):
    _spectrum(data)


@pytest.mark.slow
@SLOW
@given(fuzz.cli_arguments())
def test_hostile_cli_arguments_many(argv):
    _cli(argv)


def _many(kind: str, strategy, check) -> None:
    """`MANY` examples of `kind`, and at least that many counted by `fuzz.run_hostile`."""
    before = fuzz.COUNT.get(kind, 0)
    given(strategy)(MANY(check))()
    assert fuzz.COUNT.get(kind, 0) - before >= MANY.max_examples


@pytest.mark.slow
def test_hostile_study_files_many():
    _many("study file", _STUDIES, _study)


@pytest.mark.slow
@pytest.mark.parametrize("kind", list(_OPTIONS))
def test_hostile_command_options_many(kind):
    _many(kind, _OPTIONS[kind], _options(kind))


def test_found_by_fuzzing_a_speed_of_1e_minus_300_is_refused_not_a_memory_error():
    """``receptance --speed 1e-300`` asked for 5e302 zones (ValueError: Maximum allowed size exceeded)."""
    code, _, err = fuzz.run_hostile("CLI arguments", ["receptance", "--speed", "1e-300", "--frequencies", "100"])
    assert code == 2 and "at least 0.01 m/s" in err


def test_found_by_fuzzing_a_spectrum_over_a_huge_period_is_refused_before_synthesis(monkeypatch):
    """``type = "spectrum"`` with ``period_bays = 100000`` (or many realisations) synthesised tens of GB of
    samples before any memory check (MemoryError in the band-line lists under ``ulimit -v``; the kernel's
    OOM killer at 24 GB without it): now refused in one line naming the key and the estimate."""
    monkeypatch.setenv("FOURAIL_MEMORY_LIMIT", "2GB")
    for key in ("period_bays = 100000", "period_bays = 8\nrealisations = 1000000000"):
        case = f'[roughness]\ntype = "spectrum"\npreset = "iso3095"\n{key}\n'.encode()
        code, _, err = fuzz.run_hostile("case file", ["run", "case.toml", "--harmonics", "3", "--json"],
                                        {"case.toml": case})
        assert code == 2 and "roughness synthesis" in err and "limit 2 GB" in err
        assert "roughness.period_bays or roughness.realisations" in err


def test_the_synthesis_memory_estimate_bounds_the_measured_peak():
    """`fourail.resources.estimate_synthesis` is an upper bound of the traced peak, within a factor 3
    (one and four realisations; samples: the power of two giving four per shortest band edge)."""
    import math
    import tracemalloc

    import numpy as np

    from fourail.bands import band_edges
    from fourail.resources import estimate_synthesis
    from fourail.roughness.spectrum import load_spectrum_preset
    from fourail.roughness.synthesis import spectrum_realisations

    spectrum = load_spectrum_preset("iso3095")
    shortest = float(np.min(band_edges(np.asarray(spectrum.wavelength_m))[0]))
    for N, R in ((64, 1), (16, 4)):
        n = 2 ** math.ceil(math.log2(4 * N * 0.6 / shortest))
        tracemalloc.start()
        profiles = spectrum_realisations(spectrum, N, 0.6, seed=1, realisations=R)
        peak = tracemalloc.get_traced_memory()[1]
        tracemalloc.stop()
        assert len(profiles) == R
        assert estimate_synthesis(n, R) / 3 < peak < estimate_synthesis(n, R), (N, R, peak, n)


def test_found_by_fuzzing_receptance_over_a_huge_frequency_grid_is_refused_not_a_memory_error(monkeypatch):
    """``receptance --points 10000000`` (stationary: ~3 kB per frequency, 30 GB) and ``--speed 40 --points
    100000`` (moving: ~0.5 MB per fractional frequency) ended in a MemoryError under ``ulimit -v``; now one line
    (the grid's own limit, or the memory check within it)."""
    code, _, err = fuzz.run_hostile("CLI arguments", ["receptance", "--points", "10000000"])
    assert code == 2 and "--points must be an integer in 2..100000, got 10000000" in err
    monkeypatch.setenv("FOURAIL_MEMORY_LIMIT", "100MB")
    for argv in (["receptance", "--points", "100000", "--fmin", "10", "--fmax", "100"],
                 ["receptance", "--speed", "40", "--points", "100000", "--fmin", "10", "--fmax", "100"]):
        code, _, err = fuzz.run_hostile("CLI arguments", argv)
        assert code == 2 and "frequencies" in err and "limit 100 MB" in err and "--points" in err


def test_found_by_fuzzing_a_frequency_grid_past_its_limit_is_refused():
    """``receptance --points 329471`` took 18-25 s (the stationary receptance's transfer matrices and 330 000
    lines of text), past the fuzzing's 20 s: the grid is now at most 100 000 points."""
    code, _, err = fuzz.run_hostile("CLI arguments", ["receptance", "--points", "329471"])
    assert code == 2 and "--points must be an integer in 2..100000" in err


@pytest.mark.slow
def test_the_largest_frequency_grid_answers_within_the_time_limit():
    """The largest accepted grid (100 000 points) answers within the fuzzing's time limit (some 6 s)."""
    code, out, _ = fuzz.run_hostile("CLI arguments", ["receptance", "--points", "100000"])
    assert code == 0 and len(out.splitlines()) > 100_000


def test_found_by_fuzzing_a_time_domain_key_out_of_range_is_refused_where_the_case_is_read():
    """``[timedomain] periods = inf`` (or ``harmonics``, ``max_frequency``) was read unchecked: ``fourail run``
    ignores the table, but its ``--json`` echo of the case failed on the infinity (a traceback); now one line
    naming the key and its range, for every command."""
    for key, value, says in (("periods", "inf", "timedomain.periods must be an integer >= 1, got inf"),
                             ("harmonics", "0", "timedomain.harmonics must be an integer >= 1, got 0"),
                             ("max_frequency", "inf", "timedomain.max_frequency must be a finite number > 0")):
        case = f"[timedomain]\n{key} = {value}\n".encode()
        code, _, err = fuzz.run_hostile("case file", ["run", "case.toml", "--harmonics", "3", "--json"],
                                        {"case.toml": case})
        assert code == 2 and says in err, err
