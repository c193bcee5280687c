"""Seed 001's study A: multiobjective design of a Growth Black Hawk model blade for low vibratory
root loads by the global criterion, Min Sum-beta and the K-S function (Chattopadhyay & McCarthy,
ch. III); see README.md.

``mdo-rotor study run chattopadhyay_a [--quick] [--out DIR]`` or ``python -m
studies.chattopadhyay_study_a.run``."""

ALIASES = ("chattopadhyay_a",)
DEFAULT_OUT = "chattopadhyay_a_out"
