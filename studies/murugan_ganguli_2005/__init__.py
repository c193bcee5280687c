"""Two-level composite rotor design of Murugan & Ganguli (J. Aircraft 42(4), 2005); see README.md.

``mdo-rotor study run murugan2005 [--quick] [--out DIR]`` or ``python -m
studies.murugan_ganguli_2005.run``."""

ALIASES = ("murugan2005",)
DEFAULT_OUT = "murugan2005_out"
