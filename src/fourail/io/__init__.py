"""Case files (TOML) and data files (CSV) to fourail objects, with errors that name the key.

`load_case` reads a whole case file into a `Case` (`fourail.io.case`, one
reader for every table); `fourail.io.roughness_table` turns the
``[roughness]`` and ``[contact_filter]`` tables into roughness objects;
`fourail.io.csv` reads and writes profile files and reads wheel receptance
tables.
"""

from ._toml import read_toml
from .case import DEFAULT_CASE, Case, TimeDomainOptions, case_from_mapping, load_case
from .csv import read_profile_csv, read_receptance_table, write_profile_csv
from .roughness_table import case_roughness, roughness_from_table

__all__ = [
    "Case",
    "TimeDomainOptions",
    "DEFAULT_CASE",
    "case_from_mapping",
    "load_case",
    "read_toml",
    "read_profile_csv",
    "write_profile_csv",
    "read_receptance_table",
    "roughness_from_table",
    "case_roughness",
]
