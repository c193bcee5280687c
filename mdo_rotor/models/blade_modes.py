"""The designed blade's natural frequencies in vacuum, without the aeroelastic response: the
planform and section models of a trimmed rotor feeding its beam modes, for frequency
constraints at a rotor speed and pitch of their own (seed 001 study C's hover f_1)."""

from __future__ import annotations

import openmdao.api as om

from ..components.dynamics.blade_modes_comp import BladeModesComp
from ..components.dynamics.periodic_response import aero_stations, planform
from ..components.planform.parameterization_comps import add_parameterizations
from ..components.structures.blade_mass_comp import BladeMassComp
from ..components.structures.blade_properties_comp import add_sections, element_midpoints
from ..specs import RotorSpec


class BladeModesGroup(om.Group):
    """Modes of the blade of ``rotor`` as :class:`~mdo_rotor.models.trimmed_rotor.TrimmedRotorGroup`
    builds it, on its own: the ``planform`` parameterizations at the ``num_radial`` aerodynamic
    stations (chord for the chord-scaled section models, twist for the beam's pretwist, the sweep
    parameterization's quarter-chord line for the section offsets), the section models
    (``structure``, the rest from the rotor file) referred to the pitch axis, the
    :class:`BladeModesComp` at the pitch ``collective`` over the built-in twist (with
    ``track_modes``, each output mode following one of the rotor file's blade), and the
    :class:`BladeMassComp`.

    Promoted inputs: ``rotor_speed`` (rad/s), the parameterizations' parameters
    (``<field>_<parameter>``) or the fields themselves (``chord``, ``twist``,
    ``quarter_chord_offset`` at the stations, the rotor file's by default), the section models'
    inputs. Promoted outputs: ``frequencies``, ``frequencies_per_rev``, ``mode_shapes``, the
    element properties, ``blade_mass`` and the other mass properties.
    """

    def initialize(self):
        self.options.declare("rotor", types=RotorSpec, recordable=False, desc="rotor with an elastic blade")
        self.options.declare("num_radial", types=int, default=10, lower=1, desc="aerodynamic stations of the planform")
        self.options.declare("num_elements", types=int, default=10, lower=1, desc="structural elements")
        self.options.declare("num_modes", types=int, default=10, lower=1, desc="modes (lowest)")
        self.options.declare("mode_counts", types=dict, default=None, allow_none=True,
                             desc="flap, lag, torsion mode counts instead of num_modes")
        self.options.declare("collective", types=float, default=0.0, desc="pitch over the built-in twist (rad)")
        self.options.declare("track_modes", types=bool, default=False,
                             desc="each mode output follows a mode of the rotor file's blade by shape correlation")
        self.options.declare("planform", types=dict, default={}, recordable=False,
                             desc="field (chord, twist, sweep) -> parameterization component")
        self.options.declare("structure", default=None, allow_none=True, recordable=False,
                             desc="section model component whose outputs are element properties")

    def setup(self):
        rotor, n_e = self.options["rotor"], self.options["num_elements"]
        if rotor.blade is None or rotor.blade.rigid:
            raise ValueError(f"rotor '{rotor.name}' has no elastic blade to take the modes of")
        x, _ = aero_stations(rotor, self.options["num_radial"])
        self.defaults = planform(rotor, x)
        self.parameterized = set()
        if self.options["planform"]:
            self.parameterized = add_parameterizations(
                self.add_subsystem("planform", om.Group(), promotes=["*"]), self.options["planform"], x,
                self.defaults, element_midpoints(rotor, n_e) / rotor.radius, radius=rotor.radius)
        add_sections(self.add_subsystem("sections", om.Group(), promotes=["*"]), rotor, self.options["structure"],
                     n_e, x, element_chord_given="chord" in self.parameterized,
                     offset=self.defaults["quarter_chord_offset"])
        self.add_subsystem("modes", BladeModesComp(rotor=rotor, num_elements=n_e, num_modes=self.options["num_modes"],
                                                   mode_counts=self.options["mode_counts"], twist_stations=x,
                                                   collective=self.options["collective"],
                                                   track_modes=self.options["track_modes"]), promotes=["*"])
        self.add_subsystem("mass", BladeMassComp(rotor=rotor, num_elements=n_e), promotes=["*"])

    @property
    def mode_types(self) -> tuple:
        """Flap, lag or torsion of each output mode: its dominant motion at the last run (the
        reference blade's types with ``track_modes``, those of ``mode_counts`` with counts)."""
        return tuple(self._get_subsystem("modes").mode_types)
