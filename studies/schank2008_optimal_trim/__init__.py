"""Optimal trim of the thesis' sample helicopter (Schank 2008, ch. 3); see README.md.

``mdo-rotor study run schank2008_trim [--quick] [--out DIR]`` or ``python -m
studies.schank2008_optimal_trim.run``."""

ALIASES = ("schank2008_trim",)
