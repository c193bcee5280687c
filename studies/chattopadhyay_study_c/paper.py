"""The report's published values for study C, from ``published_tables.yaml`` (typed there once)."""

from __future__ import annotations

from pathlib import Path

from mdo_rotor.api import read_published

PUBLISHED = read_published(Path(__file__).with_name("published_tables.yaml"))
TABLE_5 = PUBLISHED["table_5"]                   # objectives and constraints: reference, bounds, optima
TABLE_6 = PUBLISHED["table_6"]                   # design variables: reference, optima
TEXT = PUBLISHED["text"]                         # the text's percentage changes
METHODS = ("min_sum_beta", "ks")
