"""Seed 001's study C: the XV-15-like high-speed proprotor designed for hover figure of merit and
400-knot propulsive efficiency with aeroelastic stability, by Min Sum-beta and the K-S function
(Chattopadhyay & McCarthy, ch. V); see README.md.

``mdo-rotor study run chattopadhyay_c [--quick] [--out DIR]`` or ``python -m
studies.chattopadhyay_study_c.run``."""

ALIASES = ("chattopadhyay_c",)
DEFAULT_OUT = "chattopadhyay_c_out"
