"""Seed 001's study B: the two-cell box-beam blade of the Growth Black Hawk model designed for low
4/rev vertical shear and lag moment by Min Sum-beta and the K-S function (Chattopadhyay &
McCarthy, ch. IV). In progress: the analysis (``analysis.py``) and the two formulations
(``formulations.py``) run; the report, the figures and the command do not exist yet, so the package
is not registered as a study."""
