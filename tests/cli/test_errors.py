"""Error messages of the command line stay one line, whatever input they echo."""

from __future__ import annotations

import pytest

from fourail.cli import main
from fourail.cli.common import one_line


@pytest.mark.parametrize("argv", [["bands", "--bogus", "\x1e0"], ["run", "--speed", "4\u20280"]])
def test_an_error_echoing_a_line_break_character_is_one_line(argv, capsys):
    # found by the command-line fuzzing: an argument holding a character str.splitlines breaks at (record
    # separator, line separator) put the message on two lines
    try:
        code = main(argv)
    except SystemExit as stop:
        code = stop.code
    assert code == 2
    err = capsys.readouterr().err
    errors = [ln for ln in err.splitlines() if "error:" in ln]
    assert len(errors) == 1 and err.strip().splitlines()[-1] == errors[0]


def test_one_line_escapes_only_what_breaks_or_does_not_print():
    assert one_line("speed = 40 m/s") == "speed = 40 m/s"
    assert one_line("a\nb\x1ec\u2028d\x07") == "a\\nb\\x1ec\\u2028d\\x07"


@pytest.mark.parametrize("points", ["1661992959", "329471", "100001", "1", "-3"])
def test_a_frequency_grid_too_large_or_too_small_is_refused_at_once(points, capsys):
    """Found by the slow command-line fuzzing: ``fourail receptance --points 1661992959`` tried to make a grid
    of 1.7e9 frequencies (13 GB) before the memory check and hung, and ``--points 329471`` took 18-25 s; now a
    one-line error naming the option and its range (up to 100 000, which answer in seconds; within it the
    command's memory check says what it cannot hold)."""
    code = main(["receptance", "--points", points])
    assert code == 2
    err = capsys.readouterr().err
    assert "--points must be an integer in 2..100000" in err
