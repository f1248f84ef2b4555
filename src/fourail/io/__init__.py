"""Case files (TOML) and data files (CSV) to fourail objects, with errors that name the key."""

from .case import DEFAULT_CASE, Case, case_from_mapping, load_case, read_toml

__all__ = ["Case", "DEFAULT_CASE", "case_from_mapping", "load_case", "read_toml"]
