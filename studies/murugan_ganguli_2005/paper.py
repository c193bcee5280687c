"""The paper's definitions and published values, from ``published_tables.yaml`` (typed there once):
the Table 1 baseline, the two coded design spaces, the printed surfaces (Eqs. 15-21), the optima
(Table 2, the text, Table 5), Tables 3, 4 and 7-10."""

from __future__ import annotations

from pathlib import Path

from mdo_rotor.api import CodedDesignSpace, QuadraticResponseSurface, choice, positive, read_published

PUBLISHED = read_published(Path(__file__).with_name("published_tables.yaml"))
DESIGN_VARIABLES = ("EI_flap_nd", "EI_lag_nd", "GJ_nd", "mass_nd")    # EI_y, EI_z, GJ / (m0 Omega^2 R^4), m/m0
NAMES = dict(zip(DESIGN_VARIABLES, ("EI_flap", "EI_lag", "GJ", "mass")))
BASELINE = tuple(PUBLISHED["design_spaces"]["baseline"])               # Table 1
SPACES = {name: CodedDesignSpace(DESIGN_VARIABLES, BASELINE, tuple(entry["half_range"]), entry["bound"], name,
                                 entry["description"], positive=True)
          for name, entry in PUBLISHED["design_spaces"].items() if name in ("vibration", "stability")}
ALLOWANCE = "the allowed fractional growth of J_v, J_d1 and J_d2 (0.05 for 5 %, Eq. 14)"     # c of Table 5
BOX_BEAM_TABLES = PUBLISHED["tables"]                                  # Tables 7-10
TABLE_5 = {row["c"]: row for row in PUBLISHED["optima"]["table_5"]}
# The paper's optima by label (the design as floats) with its percent changes
OPTIMA = {"vibration": PUBLISHED["optima"]["vibration"],
          "stability_unconstrained": PUBLISHED["optima"]["stability_unconstrained"],
          **{f"stability_c{round(100 * c):02d}": row for c, row in TABLE_5.items()}}


def design_space(space) -> CodedDesignSpace:
    """The coded space of a name (``"vibration"``, ``"stability"``) or itself."""
    return space if isinstance(space, CodedDesignSpace) else SPACES[choice(space, SPACES, "space", "design space")]


def printed_design(label: str) -> tuple:
    """A published optimum as floats (EI_y, EI_z, GJ, m)."""
    return tuple(float(value) for value in OPTIMA[label]["design"])


def printed_surfaces(space: str, gj_half_range: float | None = None) -> dict:
    """Eqs. 15-17 (``"vibration"``) or 18-21 (``"stability"``) as ``{response: surface}`` in the
    physical variables, coded about the baseline with the space's half-ranges (``gj_half_range``
    for GJ: default the exact 25 %, or the printed 0.0015)."""
    half_range = list(design_space(space).scale)
    if gj_half_range is not None:
        half_range[2] = positive(gj_half_range, "gj_half_range")
    return {name: QuadraticResponseSurface(entry["coefficients"], list(DESIGN_VARIABLES), BASELINE, half_range,
                                           name=name)
            for name, entry in PUBLISHED["surfaces"][space].items()}
