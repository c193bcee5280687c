"""Seed 001's study B: the two-cell box-beam blade of the Growth Black Hawk model designed for low
4/rev vertical shear and lag moment by Min Sum-beta and the K-S function (Chattopadhyay &
McCarthy, ch. IV); see README.md.

``mdo-rotor study run chattopadhyay_b [--quick] [--out DIR]`` or ``python -m
studies.chattopadhyay_study_b.run``."""

ALIASES = ("chattopadhyay_b",)
DEFAULT_OUT = "chattopadhyay_b_out"
