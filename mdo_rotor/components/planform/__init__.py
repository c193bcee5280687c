"""Blade planform parameterizations: chord, twist and sweep at stations from a few parameters."""
