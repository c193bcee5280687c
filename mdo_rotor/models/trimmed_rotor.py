"""Trimmed rotor in forward flight: the coupled periodic aeroelastic response, hub loads and
wind-tunnel trim every study shares."""

from __future__ import annotations

import numpy as np
import openmdao.api as om

from ..atmosphere import SEA_LEVEL_DENSITY, SEA_LEVEL_SPEED_OF_SOUND
from ..components.aerodynamics.camber_actuation_comp import CamberActuationComp
from ..components.aerodynamics.inflow_comps import INFLOW_MODELS, FlightStateComp, InflowStatesComp
from ..components.dynamics.blade_modes_comp import BladeModesComp
from ..components.dynamics.blade_response_comp import PLANFORM_UNITS, BladeResponseComp
from ..components.dynamics.floquet_stability_comp import FloquetStabilityComp
from ..components.dynamics.modal_coefficients_comp import ModalCoefficientsComp
from ..components.dynamics.periodic_response import aero_stations, planform
from ..components.dynamics.rigid_blade_modes_comp import RigidBladeModesComp, rigid_mode_types
from ..components.planform.parameterization_comps import add_parameterizations
from ..components.structures.blade_mass_comp import BladeMassComp
from ..components.structures.blade_properties_comp import add_sections, element_midpoints
from ..components.trim import classical
from ..components.trim.beam_loads_comp import BeamLoadsComp
from ..components.trim.envelope import EnvelopeMarginsComp
from ..components.trim.rotor_loads_comp import RotorLoadsComp
from ..components.trim.wind_tunnel_trim_comp import CONTROLS, WindTunnelTrimComp
from ..specs import RotorSpec
from ..specs.rotor import airfoil_lift_slope
from ..utils.stationwise import linear_interpolation_matrix
from .recovery import add_recovery

WIND_TUNNEL_TRIM = {"collective": "CT_sigma", "cyclic_cos": "flap_sin", "cyclic_sin": "flap_cos"}


def profile_drag_coefficient(rotor) -> float:
    """The drag coefficient at zero lift of the airfoil at 0.75R (incompressible)."""
    from ..components.aerodynamics.airfoil import evaluator_for

    values, _ = evaluator_for(rotor.airfoil_at(0.75)).evaluate(np.array([0.0]), np.array([0.0]))
    return float(values["cd"][0])


class TrimmedRotorGroup(om.Group):
    """A rotor in a wind tunnel (or any steady flight with the shaft given): periodic aeroelastic
    response, loads and trim solved together by Newton ("coupled trim").

    Subsystems: ``structure`` (modes in vacuum, :class:`BladeModesComp` for an elastic blade or
    :class:`RigidBladeModesComp` for a hinged rigid one, and :class:`ModalCoefficientsComp`),
    ``coupled`` (``flight``, ``inflow``, ``response``, ``performance`` loads and ``trim``, under
    Newton with a direct linear solve; the structure joins it when the rotor speed is trimmed)
    and ``vibratory`` (hub and root load harmonics of the converged state). A rigid blade on a
    hingeless hub has no modes and no response.

    ``trim`` maps controls (``collective``, ``cyclic_cos``, ``cyclic_sin``, ``shaft_angle``,
    ``rotor_speed``) to targets (``thrust``, ``CT_sigma``, ``flap_cos``, ``flap_sin``,
    ``roll_moment``, ``pitch_moment``, ``propulsive_force``, ``lift``, ``torque``), each target
    set by the input ``<target>_target`` (default zero). The default is the wind-tunnel trim of
    collective to CT/sigma and cyclics to zero first-harmonic flapping. Controls left out are
    inputs; ``trim={}`` runs the response at fixed controls. Non-convergence raises
    ``AnalysisError`` with the residual norms, so a driver records a failed case.

    Promoted inputs: the planform at the ``num_radial`` aerodynamic stations (``chord`` m,
    ``twist`` and ``sweep`` rad, defaulting to the rotor file's; the twist is piecewise linear
    between the stations and extrapolated linearly to the structural root and the tip, and feeds
    the airloads, the inertial loads and the beam's pretwist alike; with ``planform`` (field ->
    component of ``components.planform.parameterization_comps``) a field is the output of its
    parameterization instead, whose parameters are promoted as ``<field>_<parameter>``), the
    inputs of the section models (``structure``: a component whose outputs are element
    properties, e.g. a ``TwoCellBladeComp``; the properties it leaves out, or all of them, come
    from a ``BladePropertiesComp`` with the rotor file's values at the elements as the inputs
    ``EI_flap_values``, ..., ``tension_center_offset_values``; give each group fresh component
    instances, which it configures and owns), ``flight_speed``, ``density``, ``speed_of_sound``, the untrimmed controls, the targets, and
    with ``camber`` the fields ``camber``, ``camber_rate`` (or, with ``camber_actuation``, a
    :class:`CamberActuationComp` on the analysis grid, its ``amplitude`` and ``phase``). Promoted outputs: the trimmed
    controls, ``thrust``, ``H_force``, ``Y_force``, ``roll_moment``, ``pitch_moment``, ``torque``,
    ``power``, ``CT``, ``CT_sigma``, ``CP``, ``CP_sigma``, ``CQ_sigma``, ``propulsive_force``,
    ``lift``, ``flapping`` (beta_0, beta_1c, beta_1s), ``hub_loads_nrev``, ``hub_loads_cos``,
    ``hub_loads_sin``, ``root_loads_nrev`` (and ``_cos``, ``_sin``), ``hub_loads``,
    ``root_loads`` (time histories), ``frequencies_per_rev``, ``modal_coordinates``; with
    ``beam_loads``, ``beam_loads`` (azimuths x nodes x 6, :class:`BeamLoadsComp`), and from them
    with ``strain_recovery`` ``max_strain`` and with ``corner_stress`` ``corner_stress``
    (``models.recovery``); with
    ``stability``, ``real_part_per_rev``, ``frequency_per_rev``, ``damping_ratio``,
    ``least_damping_ratio``, ``lag_damping_ratio`` (:class:`FloquetStabilityComp`) and their
    K-S minima ``damping_ratio_ks`` and (mode types known at set-up) ``lag_damping_ratio_ks``;
    always the mass properties ``blade_mass``, ``rotor_polar_inertia``,
    ``centrifugal_force``, ``root_centrifugal_force`` and, with a section model that gives the
    structural area, ``centrifugal_stress`` and ``root_centrifugal_stress``
    (:class:`BladeMassComp`). The planform, the section models, the mass properties and mode
    tracking are described in docs/theory/blade_design.md. The modal basis is that of the blade
    pitched to ``structural_collective`` over its built-in twist (default none): the modes do not
    follow the trimmed collective, so a rotor far from its built-in pitch (a proprotor in cruise,
    about 60 deg) gives the pitch it flies at.
    """

    def initialize(self):
        self.options.declare("rotor", types=RotorSpec, recordable=False, desc="rotor with blade, chord and airfoils")
        self.options.declare("num_azimuth", types=int, default=None, allow_none=True,
                             desc="collocation azimuths, a multiple of the blade count (default 6 N_b, at least 12)")
        self.options.declare("num_radial", types=int, default=10, lower=1, desc="aerodynamic annuli")
        self.options.declare("num_elements", types=int, default=10, lower=1, desc="structural elements")
        self.options.declare("num_modes", types=int, default=10, lower=1, desc="elastic modes (lowest)")
        self.options.declare("mode_counts", types=dict, default=None, allow_none=True,
                             desc="flap, lag, torsion mode counts instead of num_modes")
        self.options.declare("inflow", default="uniform", values=INFLOW_MODELS + ("prescribed",),
                             desc="inflow model; prescribed: inflow_0, inflow_sin, inflow_cos are inputs")
        self.options.declare("induced_factor", types=float, default=1.0, desc="induced power factor")
        self.options.declare("trim", types=dict, default=WIND_TUNNEL_TRIM, desc="control -> target")
        self.options.declare("camber", types=bool, default=False, desc="camber-morphing inputs")
        self.options.declare("camber_actuation", default=None, allow_none=True, recordable=False,
                             desc="CamberActuationComp feeding camber and camber_rate (with camber)")
        self.options.declare("unsteady", types=bool, default=False,
                             desc="attached-flow unsteady aerodynamics (lag states of the circulatory lift)")
        self.options.declare("tip_loss_factor", types=float, default=0.97, lower=0.8, upper=1.0,
                             desc="effective tip B (no lift outboard of B R); 1 for no tip loss")
        self.options.declare("solidity", types=float, default=None, allow_none=True,
                             desc="solidity of the coefficients (default: the rotor's thrust-weighted)")
        self.options.declare("vibratory", types=bool, default=True, desc="hub and root load harmonics")
        self.options.declare("beam_loads", types=bool, default=False,
                             desc="the six beam loads at every structural node (for strain recovery)")
        self.options.declare("strain_recovery", types=dict, default=None, allow_none=True, recordable=False,
                             desc="{'r_over_R': station, 'model': SectionStrainComp or StrainANNComp}: the "
                                  "section strains from the beam loads at the node nearest the station")
        self.options.declare("corner_stress", types=bool, default=False,
                             desc="axial stress at the two-cell spar's corners of every element, every azimuth")
        self.options.declare("stability", types=bool, default=False,
                             desc="Floquet stability of the trimmed response (FloquetStabilityComp)")
        self.options.declare("stability_ks_rho", types=float, default=1.0e4, lower=1.0,
                             desc="K-S aggregation parameter of the damping minima (lag damping ratios are "
                                  "1e-4 to 1e-2: the K-S value lies at most ln(modes)/rho below the least)")
        self.options.declare("warm_start", types=bool, default=False,
                             desc="start each solve from the last solution instead of the classical guess")
        self.options.declare("newton_maxiter", types=int, default=30, desc="Newton iterations")
        self.options.declare("planform", types=dict, default={}, recordable=False,
                             desc="field (chord, twist, sweep) -> parameterization component feeding it")
        self.options.declare("structural_collective", types=float, default=0.0,
                             desc="pitch over the built-in twist (rad) at which the modal basis is computed: "
                                  "the principal axes turn with the pitch, which matters for a proprotor "
                                  "in cruise (about 60 deg); the default is the built-in twist alone")
        self.options.declare("track_modes", types=bool, default=False,
                             desc="each mode output follows a mode of the rotor file's blade by shape correlation")
        self.options.declare("structure", default=None, allow_none=True, recordable=False,
                             desc="section model component whose outputs are element properties "
                                  "(components.structures); the rest from the rotor file")

    def setup(self):
        rotor = self.options["rotor"]
        if rotor.blade is None:
            raise ValueError(f"rotor '{rotor.name}' has no blade properties; the response needs mass (and stiffness)")
        trim = dict(self.options["trim"])
        self.trimmed = trim
        n_e = self.options["num_elements"]
        self.rigid = rotor.blade.rigid
        if self.rigid:
            types = rigid_mode_types(rotor.hub.type)
            self.num_modes = len(types)
        else:
            counts = self.options["mode_counts"]
            self.num_modes = sum(counts.values()) if counts else self.options["num_modes"]
        self.solidity = self.options["solidity"] or rotor.solidity()

        self.num_azimuth = self.options["num_azimuth"] or max(6 * rotor.num_blades, 12)
        shared = dict(rotor=rotor, num_azimuth=self.num_azimuth, num_radial=self.options["num_radial"])
        x, _ = aero_stations(rotor, self.options["num_radial"])
        self.parameterized = set()
        elements = element_midpoints(rotor, n_e) / rotor.radius
        if self.options["planform"]:
            self.parameterized = add_parameterizations(self.add_subsystem("planform", om.Group(), promotes=["*"]),
                                                       self.options["planform"], x, planform(rotor, x), elements,
                                                       radius=rotor.radius)
        self.structure_outputs = add_sections(self.add_subsystem("sections", om.Group(), promotes=["*"]), rotor,
                                              self.options["structure"], n_e, x,
                                              element_chord_given="chord" in self.parameterized,
                                              offset=planform(rotor, x)["quarter_chord_offset"])
        structure = None
        speed_trimmed = "rotor_speed" in trim
        if self.num_modes:
            structure = om.Group()
            # Newton cannot carry discrete outputs: inside the coupled group the mode types stay
            # an attribute of the modes component (``mode_types``).
            discrete = not speed_trimmed
            if self.rigid:
                structure.add_subsystem("modes", RigidBladeModesComp(rotor=rotor, num_elements=n_e,
                                                                     discrete_types=discrete), promotes=["*"])
            else:
                structure.add_subsystem("modes", BladeModesComp(rotor=rotor, num_elements=n_e, num_modes=self.num_modes,
                                                                mode_counts=self.options["mode_counts"],
                                                                discrete_types=discrete, twist_stations=x,
                                                                collective=self.options["structural_collective"],
                                                                track_modes=self.options["track_modes"]),
                                        promotes=["*"])
            structure.add_subsystem("modal", ModalCoefficientsComp(rotor=rotor, num_elements=n_e, num_modes=self.num_modes,
                                                                   r_over_R=x), promotes=["*"])
        if structure is not None and not speed_trimmed:
            self.add_subsystem("structure", structure, promotes=["*"])

        actuation = self._camber_actuation(x)
        if actuation is not None and not speed_trimmed:
            self.add_subsystem("actuation", actuation, promotes=["*"])
        coupled = self.add_subsystem("coupled", _CoupledTrim(owner=self), promotes=["*"])
        if structure is not None and speed_trimmed:
            coupled.add_subsystem("structure", structure, promotes=["*"])
        if actuation is not None and speed_trimmed:      # the actuation rate follows the trimmed speed
            coupled.add_subsystem("actuation", actuation, promotes=["*"])
        coupled.add_subsystem("flight", FlightStateComp(radius=rotor.radius), promotes=["*"])
        if self.options["inflow"] != "prescribed":
            coupled.add_subsystem("inflow", InflowStatesComp(model=self.options["inflow"],
                                                             induced_factor=self.options["induced_factor"]),
                                  promotes_inputs=[("CT", "aero_CT"), ("C_roll", "aero_C_roll"),
                                                   ("C_pitch", "aero_C_pitch"), "advance_ratio", "normal_flow_ratio"],
                                  promotes_outputs=["*"])
        if self.num_modes:
            coupled.add_subsystem("response", BladeResponseComp(**shared, num_modes=self.num_modes,
                                                                camber=self.options["camber"],
                                                                unsteady=self.options["unsteady"],
                                                                tip_loss_factor=self.options["tip_loss_factor"]),
                                  promotes=["*"])
        loads = dict(shared, num_elements=n_e, num_modes=self.num_modes, camber=self.options["camber"],
                     unsteady=self.options["unsteady"] and bool(self.num_modes),
                     solidity=self.solidity, tip_loss_factor=self.options["tip_loss_factor"])
        coupled.add_subsystem("performance", RotorLoadsComp(**loads, outputs="performance"), promotes=["*"])
        self._add_trim(coupled, trim)
        if self.options["vibratory"]:
            self.add_subsystem("vibratory", RotorLoadsComp(**loads, outputs="vibratory"), promotes=["*"])
        if self.options["beam_loads"]:
            self.add_subsystem("beam", BeamLoadsComp(**loads), promotes=["*"])
        add_recovery(self, n_e)
        if self.options["stability"] and self.num_modes:
            self._add_stability(speed_trimmed)
        self._add_after_trim()
        self.add_subsystem("mass", BladeMassComp(rotor=rotor, num_elements=n_e,
                                                 stress="structural_area" in self.structure_outputs), promotes=["*"])
        # Margins of the controls (and a vehicle's attitudes) to the limits of the files: >= 0
        # inside the envelope; the analyses report a trim with a negative margin as unconverged.
        vehicle = self.options["vehicle"] if "vehicle" in self.options else None
        self.add_subsystem("envelope", EnvelopeMarginsComp(rotor=rotor, vehicle=vehicle), promotes=["*"])

        # One pass through the subsystems before the first iteration makes the explicit outputs
        # (loads, coefficients) consistent with the guess; after that Newton updates everything.
        newton = om.NewtonSolver(solve_subsystems=True, max_sub_solves=0, maxiter=self.options["newton_maxiter"],
                                 atol=1e-9, rtol=1e-9, iprint=-1, err_on_non_converge=True)
        # Backtracking on the residual norm: trims near stall or at high advance ratio (the
        # compound's mu > 1) make full Newton steps cycle.
        newton.linesearch = om.ArmijoGoldsteinLS(iprint=-1, maxiter=6, rho=0.5, c=0.1, bound_enforcement="scalar")
        coupled.nonlinear_solver = newton
        coupled.options["assembled_jac_type"] = "dense"   # a few hundred unknowns: dense LU is fastest
        coupled.linear_solver = om.DirectSolver(assemble_jac=True)
        # Outside the coupled group the model is feed-forward (structure -> coupled -> vibratory):
        # one pass of the default LinearRunOnce carries total derivatives through it.

    def _camber_actuation(self, stations):
        """The ``camber_actuation`` component on this analysis' grid (its ``num_azimuth`` and
        ``r_over_R`` are the collocation azimuths and the aerodynamic stations), or None."""
        actuation = self.options["camber_actuation"]
        if actuation is None:
            return None
        if not self.options["camber"]:
            raise ValueError("camber_actuation feeds the camber inputs: set camber=True")
        if not isinstance(actuation, CamberActuationComp):
            raise ValueError(f"camber_actuation must be a CamberActuationComp, not {type(actuation).__name__}")
        actuation.options["num_azimuth"] = self.num_azimuth
        actuation.options["r_over_R"] = np.asarray(stations, dtype=float)
        return actuation

    def _add_stability(self, speed_trimmed):
        """Floquet analysis of the converged response and smooth (K-S) minima of its damping
        ratios: over all modes (``damping_ratio_ks``) and, where the mode types are known at set-up,
        over the lag modes (``lag_damping_ratio_ks``)."""
        rotor, counts = self.options["rotor"], self.options["mode_counts"]
        if self.rigid:
            types = rigid_mode_types(rotor.hub.type)
        elif counts:
            types = tuple(kind for kind in ("flap", "lag", "torsion") for _ in range(counts.get(kind, 0)))
        else:
            # the modes' own classification: a discrete input, or (inside Newton) read after the solve
            types = (lambda: self.mode_types) if speed_trimmed else None
        self.add_subsystem("stability", FloquetStabilityComp(
            rotor=rotor, num_azimuth=self.num_azimuth, num_radial=self.options["num_radial"],
            num_modes=self.num_modes, camber=self.options["camber"], unsteady=self.options["unsteady"],
            tip_loss_factor=self.options["tip_loss_factor"], mode_types=types), promotes=["*"])
        rho = self.options["stability_ks_rho"]
        self.add_subsystem("damping_ks", om.KSComp(width=self.num_modes, minimum=True, rho=rho),
                           promotes_outputs=[("KS", "damping_ratio_ks")])
        self.connect("damping_ratio", "damping_ks.g", src_indices=np.arange(self.num_modes),
                     flat_src_indices=True)
        lag = [k for k, kind in enumerate(types if isinstance(types, tuple) else ()) if kind == "lag"]
        if lag:
            self.add_subsystem("lag_damping_ks", om.KSComp(width=len(lag), minimum=True, rho=rho),
                               promotes_outputs=[("KS", "lag_damping_ratio_ks")])
            self.connect("damping_ratio", "lag_damping_ks.g", src_indices=np.array(lag), flat_src_indices=True)

    def _add_trim(self, coupled, trim):
        """The trim residuals inside the Newton-solved group (wind tunnel here)."""
        if trim:
            coupled.add_subsystem("trim", WindTunnelTrimComp(trim=trim, rotor=self.options["rotor"],
                                                             solidity=self.solidity), promotes=["*"])

    def _add_after_trim(self):
        """Post-processing of the converged trim (none here)."""

    def mode_index(self, kind: str, order: int = 1) -> int:
        """Index in ``frequencies_per_rev`` (and the modal outputs) of the ``order``-th mode of
        ``kind`` (flap, lag, torsion), e.g. ``mode_index("flap", 2)`` for a window constraint on the
        second flap frequency. Known at set-up with ``mode_counts`` or ``track_modes`` (or for a
        rigid blade), otherwise after a run."""
        found = [k for k, t in enumerate(self.mode_types) if t == kind]
        if order < 1 or len(found) < order:
            raise ValueError(f"the modal basis has {len(found)} {kind} modes, not {order}")
        return found[order - 1]

    @property
    def mode_types(self) -> tuple:
        """Flap, lag or torsion of each mode: of the reference blade with ``track_modes``, the
        types in ``mode_counts``, a rigid blade's, or else each mode's dominant motion (after a
        run)."""
        if not self.num_modes:
            return ()
        counts = self.options["mode_counts"]
        path = "coupled.structure.modes" if "rotor_speed" in self.trimmed else "structure.modes"
        comp = self._get_subsystem(path)
        if counts and not self.rigid and getattr(comp, "reference", None) is None:
            return tuple(kind for kind in ("flap", "lag", "torsion") for _ in range(counts.get(kind, 0)))
        return tuple(comp.mode_types)

    def configure(self):
        rotor, trim = self.options["rotor"], self.trimmed
        if "rotor_speed" not in trim:
            self.set_input_defaults("rotor_speed", rotor.rotor_speed, units="rad/s")
        # The planform at the aerodynamic stations: one input feeds the airloads, the inertial
        # loads and the beam (the twist), defaulting to the rotor file's.
        stations, _ = aero_stations(rotor, self.options["num_radial"])
        for name, value in planform(rotor, stations).items():
            if name not in self.parameterized:
                self.set_input_defaults(name, value, units=PLANFORM_UNITS[name][0])
        if self.options["inflow"] == "prescribed":
            for name in ("inflow_0", "inflow_sin", "inflow_cos"):
                self.set_input_defaults(name, 0.0)
        self.set_input_defaults("density", SEA_LEVEL_DENSITY, units="kg/m**3")
        self.set_input_defaults("speed_of_sound", SEA_LEVEL_SPEED_OF_SOUND, units="m/s")
        for control, (units, *_rest) in CONTROLS.items():
            if control not in trim and control != "rotor_speed":
                self.set_input_defaults(control, 0.0, units=units)

    def initial_guess(self, inputs, outputs):
        """Start Newton from the classical rigid-blade trim (``components.trim.classical``) with the
        blade undeflected, unless ``warm_start`` and the last solution is finite."""
        if self.options["warm_start"] and getattr(self, "_solved_once", False) and all(
                np.all(np.isfinite(outputs[name])) for name in outputs):
            return
        self._solved_once = True
        rotor, trim = self.options["rotor"], self.trimmed
        # Inputs by component path: promoted names here refer to several inputs.
        value = lambda name: outputs[name][0] if name in trim else inputs[f"flight.{name}"][0]
        omega, alpha, speed = value("rotor_speed"), value("shaft_angle"), inputs["flight.flight_speed"][0]
        density = inputs["performance.density"][0]
        tip = omega * rotor.radius
        mu, mu_z = speed * np.cos(alpha) / tip, -speed * np.sin(alpha) / tip
        ct_sigma = 0.07
        if trim.get("collective") == "CT_sigma":
            ct_sigma = inputs["trim.CT_sigma_target"][0]
        elif trim.get("collective") == "thrust":
            ct_sigma = inputs["trim.thrust_target"][0] / (density * rotor.disk_area * tip**2 * self.solidity)
        twist_root, twist_tip = twist_at_root_and_tip(rotor, self.options["num_radial"], inputs)
        lock = classical.lock_number(rotor, density)
        slope = airfoil_lift_slope(rotor.airfoil_at(0.75))
        twist = twist_tip - twist_root
        fixed_collective = "collective" not in trim
        if fixed_collective:
            collective = inputs["flight.collective"][0] if "flight.collective" in inputs else \
                inputs["performance.collective"][0]
        if trim.get("shaft_angle") == "torque" and fixed_collective and mu > 0.05:
            # autorotation at a fixed collective: the shaft angle from the energy balance
            auto = classical.autorotation_guess(collective + twist_root, mu, twist, slope, self.solidity,
                                                profile_drag_coefficient(rotor))
            outputs["shaft_angle"] = auto["shaft_angle"]
            alpha = auto["shaft_angle"]
            mu, mu_z = speed * np.cos(alpha) / tip, -speed * np.sin(alpha) / tip
            guess = classical.trim_guess(ct_sigma, mu, mu_z, twist, lock, slope, self.solidity)
        elif fixed_collective:
            # the thrust (and inflow) of the classical rotor at this collective, which may be zero
            guess = classical.collective_guess(collective + twist_root, mu, mu_z, twist, lock, slope, self.solidity)
        else:
            guess = classical.trim_guess(ct_sigma, mu, mu_z, twist, lock, slope, self.solidity)
            guess["collective"] -= twist_root
        for control in ("collective", "cyclic_cos", "cyclic_sin"):
            if control in trim:
                outputs[control] = guess[control]
        reset_response_states(self, outputs, None if self.options["inflow"] == "prescribed" else guess["inflow_0"])


def twist_at_root_and_tip(rotor, num_radial: int, inputs) -> tuple:
    """The built-in twist input (rad), extrapolated linearly to r = 0 and r = R: the linear twist
    of the classical trim guess (inputs of the coupled group, by component path)."""
    stations, _ = aero_stations(rotor, num_radial)
    root, tip = linear_interpolation_matrix(stations, np.array([0.0, 1.0])) @ inputs["performance.twist"]
    return float(root), float(tip)


def reset_response_states(group, outputs, inflow_0) -> None:
    """The guess of the response states of a trimmed group (``num_modes``, option ``unsteady``):
    uniform inflow ``inflow_0`` (None: prescribed inflow, left alone), the blade undeflected, the
    aerodynamic lag states at rest."""
    if inflow_0 is not None:
        outputs["inflow_0"] = inflow_0
        outputs["inflow_sin"] = 0.0
        outputs["inflow_cos"] = 0.0
    if group.num_modes:
        outputs["modal_coordinates"] = 0.0
        if group.options["unsteady"]:
            outputs["lag_state_1"] = 0.0
            outputs["lag_state_2"] = 0.0


class _CoupledTrim(om.Group):
    """The Newton-solved part of :class:`TrimmedRotorGroup`; its guess is the owner's."""

    def initialize(self):
        self.options.declare("owner", recordable=False, desc="the TrimmedRotorGroup")

    def guess_nonlinear(self, inputs, outputs, residuals):
        self.options["owner"].initial_guess(inputs, outputs)
