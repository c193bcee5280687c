"""The report's published values for study B, from ``published_tables.yaml`` (typed there once)."""

from __future__ import annotations

from pathlib import Path

from mdo_rotor.api import read_published

PUBLISHED = read_published(Path(__file__).with_name("published_tables.yaml"))
TABLE_3 = PUBLISHED["table_3"]                   # objectives and constraints: reference, bounds, optima
TABLE_4 = PUBLISHED["table_4"]                   # design variables: reference, optima
METHODS = ("min_sum_beta", "ks")
