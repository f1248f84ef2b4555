"""The memory a computation frees kept in the process: no page faults when arrays of 2-24 MB come and go."""

from __future__ import annotations

import platform
import subprocess
import sys

import pytest

from fourail.errors import InputError
from fourail.resources import keep_freed_memory

# Arrays of 2, 24, 4, 8 and 16 MB made and freed five times after one round not counted: the minor page faults.
_CYCLES = """
import resource, sys
import numpy as np
if sys.argv[1] == "keep":
    from fourail.resources import keep_freed_memory
    assert keep_freed_memory()
def cycle():
    for n in (2**17, 3 * 2**19, 2**18, 2**19, 2**20):
        a = np.ones(n, complex)
        b = a * 2.0
        del a, b
cycle()
r0 = resource.getrusage(resource.RUSAGE_SELF).ru_minflt
for _ in range(5):
    cycle()
print(resource.getrusage(resource.RUSAGE_SELF).ru_minflt - r0)
"""


def _faults(mode: str) -> int:
    out = subprocess.run([sys.executable, "-c", _CYCLES, mode], capture_output=True, text=True, check=True)
    return int(out.stdout.strip())


@pytest.mark.skipif(platform.system() != "Linux" or platform.libc_ver()[0] != "glibc",
                    reason="the allocator's settings are glibc's (elsewhere keep_freed_memory changes nothing)")
def test_freed_arrays_are_reused_without_page_faults():
    """By default glibc maps such arrays afresh or trims them from the heap (thousands of faults: 12 735 on the
    development machine); with the memory kept, none (a few for the interpreter's own objects)."""
    plain, kept = _faults("plain"), _faults("keep")
    assert plain > 3000
    assert kept < 100


def test_keep_freed_memory_says_whether_the_allocator_took_it():
    assert keep_freed_memory() is (platform.system() == "Linux" and platform.libc_ver()[0] == "glibc")


@pytest.mark.parametrize("value", [1e6, 2**31, float("nan"), True])
def test_a_trim_threshold_out_of_range_is_refused_naming_it(value):
    with pytest.raises(InputError, match=r"trim_threshold must be in \[33554432, 2147483647\] bytes"):
        keep_freed_memory(value)


def test_the_commands_and_the_pool_workers_keep_freed_memory(monkeypatch, capsys):
    """`fourail` commands and the workers of `fourail.pool.local_pool` call it on start (the library does not:
    the allocator is the program's)."""
    import signal

    import fourail.resources as resources
    from fourail.cli import main
    from fourail.pool import _quiet_worker

    calls = []
    monkeypatch.setattr(resources, "keep_freed_memory", lambda *a: calls.append("called") or True)
    assert main(["run", "--json"]) == 0
    assert calls == ["called"]
    previous = signal.getsignal(signal.SIGINT)
    try:
        _quiet_worker()
    finally:
        signal.signal(signal.SIGINT, previous)
    assert calls == ["called", "called"]
