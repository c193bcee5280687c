"""Curated public names of mdo_rotor (as ``openmdao.api`` is for OpenMDAO)."""

from .atmosphere import AtmosphereState, isa
from .components.dynamics.blade_modes_comp import BladeModesComp
from .components.dynamics.floquet_stability_comp import FloquetStabilityComp
from .components.planform.parameterization_comps import (
    LiftingLineSweepComp,
    PiecewiseLinearComp,
    PolynomialDistributionComp,
    PowerTwistComp,
    TaperedChordComp,
)
from .components.planform.solidity_comp import SolidityComp, annulus_midpoints
from .components.structures.blade_mass_comp import BladeMassComp
from .components.structures.blade_properties_comp import BladePropertiesComp
from .components.structures.box_beam_comp import BoxBeamComp
from .components.structures.generic_stiffness_comp import GenericStiffnessBladeComp
from .components.structures.swept_sections import SweptSectionComp
from .components.structures.two_cell_blade_comp import TwoCellBladeComp
from .components.structures.uniform_blade_comp import UniformBladeComp
from .components.surrogates.recorded_cases import fit_recorded_cases
from .components.surrogates.response_surface import QuadraticResponseSurface, fit_response_surface
from .components.surrogates.response_surface_comp import ResponseSurfaceComp
from .components.surrogates.smt_adapter import SMTSurrogate
from .components.surrogates.strain_ann import StrainANN, train_strain_ann, validate_strain_ann
from .components.surrogates.strain_ann_comp import StrainANNComp
from .components.surrogates.surrogate_comp import SurrogateComp
from .components.trim.axis_loads_comp import BladeLoadsAtAxisComp
from .components.trim.load_index_comp import HubLoadIndexComp
from .models.blade_modes import BladeModesGroup
from .models.rotor_performance import RotorPerformanceGroup
from .models.trimmed_rotor import TrimmedRotorGroup
from .models.trimmed_vehicle import TrimmedVehicleGroup
from .optimization.doe import CaseStatusDOEDriver, CentralCompositeGenerator, central_composite_design
from .optimization.ego import EGODriver, expected_improvement
from .optimization.grg import GRGDriver
from .optimization.laminate_ga import (LaminateGADriver, design_summary, evaluate_laminate_design,
                                       group_counts, laminate_design_problem, ply_counts, run_laminate_design,
                                       wall_layup)
from .optimization.optimal_trim import CT_SIGMA_MARGIN_REF, native_trim, optimal_trim_problem, result_summary
from .optimization.multiobjective import (
    Constraint,
    Objective,
    epsilon_constraint,
    global_criterion,
    ks_envelope,
    min_sum_beta,
    run_epsilon_sweep,
    switch_rho_when_feasible,
    run_global_criterion,
    run_ks_cycles,
)
from .optimization.sao import SAODriver
from .specs import (
    AnalyticAirfoil,
    BladeProperties,
    BoxBeamSection,
    DefinitionError,
    FlightCondition,
    IsotropicMaterial,
    OrthotropicMaterial,
    RotorSpec,
    SpanwiseDistribution,
    TabulatedAirfoil,
    TwoCellBoxSection,
    VehicleSpec,
    load,
    load_with_info,
)
from .utils.checks import choice, choices, count, fraction, named_values, positive, with_overrides
from .study.baseline import BaselineAnalysis
from .study.coded_doe import coded_surfaces, fit_coded_surfaces, optimize_on_fit, run_coded_doe
from .study.cases import failure_message, read_recorded_cases, run_analysis, run_recorded_doe, surface_summary
from .study.comparison import (Comparison, comparison_table, markdown_table, methods_beside_published, nondecreasing,
                               number, paired_cells, printed_agreement, trend_agreement)
from .study.report import Figure, Section, Table, render_markdown, run_preamble
from .study.figures import (convergence_plot, design_histories, draw_figures, figure_file, grouped_bars,
                            objective_histories, surface_slice, write_n2)
from .study.design_space import CodedDesignSpace, percent_change
from .study.output import StudyOutput, Timings, finish_with_figures, json_ready, study_arguments, study_output
from .study.printed_optimum import changes_from_intercepts, reoptimize_printed_surfaces
from .study.published import read_published
from .study.multiobjective_runs import (FORMULATIONS, MultiobjectiveSetup, implied_targets, run_formulation,
                                       run_front)
from .study.responses import add_selected_outputs, constraint_margins, recorded_cycles
from .study.rotor_results import (BLADE_LOAD_TABLES, blade_load_selections, hub_load_amplitudes, mode_table,
                                  modes_of_kind)
from .study.registry import Study, available_studies, find_study
from .study.surrogate_search import (SurrogateSearch, optimize_on_surrogates, optimum_summary, start_points,
                                     surface_values)

__all__ = [
    "BaselineAnalysis", "BladeLoadsAtAxisComp",
    "surface_slice", "write_n2", "convergence_plot", "design_histories", "figure_file", "grouped_bars",
    "objective_histories",
    "choice", "choices", "count", "fraction", "named_values", "positive", "with_overrides",
    "coded_surfaces", "fit_coded_surfaces", "optimize_on_fit", "run_coded_doe", "reoptimize_printed_surfaces",
    "changes_from_intercepts",
    "Figure", "Section", "Table", "render_markdown", "run_preamble", "draw_figures", "finish_with_figures",
    "nondecreasing", "paired_cells", "trend_agreement",
    "methods_beside_published",
    "hub_load_amplitudes", "mode_table", "modes_of_kind", "epsilon_constraint", "run_epsilon_sweep",
    "switch_rho_when_feasible",
    "BLADE_LOAD_TABLES", "blade_load_selections",
    "add_selected_outputs", "constraint_margins", "recorded_cycles",
    "FORMULATIONS", "MultiobjectiveSetup", "implied_targets", "run_formulation", "run_front",
    "design_summary", "evaluate_laminate_design", "group_counts", "ply_counts",
    "optimum_summary", "surface_values",
    "CT_SIGMA_MARGIN_REF", "native_trim", "optimal_trim_problem", "result_summary",
    "AnalyticAirfoil", "AtmosphereState", "available_studies", "BladeMassComp", "BladeModesComp", "BladeProperties",
    "BladePropertiesComp", "BoxBeamComp", "BoxBeamSection", "CaseStatusDOEDriver", "central_composite_design",
    "CentralCompositeGenerator", "CodedDesignSpace", "Comparison", "comparison_table", "Constraint",
    "DefinitionError", "EGODriver", "expected_improvement", "failure_message", "find_study", "fit_recorded_cases",
    "fit_response_surface", "FlightCondition", "FloquetStabilityComp", "GenericStiffnessBladeComp",
    "global_criterion", "GRGDriver", "HubLoadIndexComp", "isa", "IsotropicMaterial", "json_ready", "ks_envelope",
    "laminate_design_problem", "LaminateGADriver", "LiftingLineSweepComp", "load", "load_with_info", "markdown_table",
    "min_sum_beta", "number", "Objective", "optimize_on_surrogates", "OrthotropicMaterial", "percent_change",
    "PiecewiseLinearComp", "PolynomialDistributionComp", "PowerTwistComp", "printed_agreement",
    "QuadraticResponseSurface", "read_published", "read_recorded_cases", "ResponseSurfaceComp",
    "RotorPerformanceGroup", "RotorSpec", "SolidityComp", "annulus_midpoints", "SweptSectionComp",
    "BladeModesGroup", "run_analysis", "run_global_criterion", "run_ks_cycles",
    "run_laminate_design", "run_recorded_doe", "SAODriver", "SMTSurrogate", "SpanwiseDistribution", "start_points",
    "StrainANN", "StrainANNComp", "Study", "study_arguments", "study_output", "StudyOutput", "surface_summary",
    "SurrogateComp",
    "SurrogateSearch", "TabulatedAirfoil", "TaperedChordComp", "Timings", "train_strain_ann", "TrimmedRotorGroup",
    "TrimmedVehicleGroup", "TwoCellBladeComp", "TwoCellBoxSection", "UniformBladeComp", "validate_strain_ann",
    "VehicleSpec", "wall_layup",
]
