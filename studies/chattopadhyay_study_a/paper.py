"""The report's published values for study A, from ``published_tables.yaml`` (typed there once)."""

from __future__ import annotations

from pathlib import Path

from mdo_rotor.api import read_published

PUBLISHED = read_published(Path(__file__).with_name("published_tables.yaml"))
TABLE_1 = PUBLISHED["table_1"]                   # constraints: reference, bounds, optima
TABLE_2 = PUBLISHED["table_2"]                   # design variables: reference, optima
METHODS = ("global_criterion", "min_sum_beta", "ks")
