"""Case-file tables the tests share."""

#: A short time-domain model (5 elements per bay up to 1 kHz, a 0.02 s lead-in, 10 bays of margin and 15 of
#: absorbing layer, two periods): the ``[timedomain]`` table of the CLI tests that simulate.
QUICK_TIMEDOMAIN = ("[timedomain]\nelements_per_bay = 5\nmax_frequency = 1000.0\nlead_in_time = 0.02\n"
                    "lead_in_max_frequency = 1000.0\nmargin_bays = 10\nabsorbing_bays = 15\nperiods = 2\n")
