# Chattopadhyay & McCarthy, "Optimum Design of High-Speed Prop-Rotors" (final report), chapter III,
# "Multiobjective Optimization": the generic-stiffness blade of the Growth Black Hawk wind-tunnel
# model at mu = 0.3, optimized by the modified global criterion, Min Sum-beta and the K-S function.
# Typed once here; read by the study and its tests. Units as printed, with the report's typos
# fixed where noted (k_r is in ft, not lb-ft^2; the thrust is in lb, not lb-ft).

# Table 1, "Summary of Multiobjective Optimization Constraints": reference, bounds, the three optima.
# Frequencies per rev (f3-f5 labelled flap, f6 lead-lag), AI lb-ft^2, W lb, loads lb and lb-ft.
table_1:
  f3: {reference: 3.07, lower: 3.05, upper: 3.50, global_criterion: 3.13, min_sum_beta: 3.15, ks: 3.05}
  f4: {reference: 6.76, lower: 6.50, upper: 6.90, global_criterion: 6.87, min_sum_beta: 6.89, ks: 6.90}
  f5: {reference: 9.28, lower: 9.25, upper: 9.50, global_criterion: 9.38, min_sum_beta: 9.49, ks: 9.50}
  f6: {reference: 12.63, lower: 12.50, upper: 12.75, global_criterion: 12.75, min_sum_beta: 12.68, ks: 12.75}
  autorotational_inertia: {reference: 19.75, lower: 19.75, global_criterion: 20.30, min_sum_beta: 22.53, ks: 19.75}
  weight: {reference: 3.41, upper: 3.41, global_criterion: 3.39, min_sum_beta: 3.41, ks: 3.41}
  f_r: {reference: 2.71, upper: 2.81, global_criterion: 2.65, min_sum_beta: 2.285, ks: 2.35}
  m_x: {reference: 0.69, upper: 0.69, global_criterion: 0.69, min_sum_beta: 0.59, ks: 0.43}
  m_c: {reference: 0.24, upper: 0.24, global_criterion: 0.24, min_sum_beta: 0.21, ks: 0.22}
  m_z: {reference: 0.63, upper: 0.63, global_criterion: 0.58, min_sum_beta: 0.49, ks: 0.42}
  thrust: {reference: 297.10, lower: 297.10, global_criterion: 297.10, min_sum_beta: 297.10, ks: 297.10}
  beta_1: {reference: 0.10, lower: 0.0005, upper: 0.1050, min_sum_beta: 0.0074}
  beta_2: {reference: 0.10, lower: 0.0005, upper: 0.1050, min_sum_beta: 0.0377}

# The allowable centrifugal stress (Fig. 2 caption, "25 x 10^6 lb/in^2": lb/ft^2 is the reading
# that makes the reference feasible, digest sections 3.1 and 6)
allowable_stress_lb_per_ft2: 2.5e+7

# Table 2, "Summary of Multiobjective Design Variables" (the nonstructural weights are plotted only,
# Fig. 4). EI_xxr is the lag and EI_zzr the flap stiffness (the reading that gives the Table 1
# frequencies: the rotor file's assumptions), lb-ft^2; k_r ft; c_r ft.
table_2:
  EI_xxr: {reference: 10277.0, global_criterion: 10277.0, min_sum_beta: 10605.9, ks: 8563.0}
  EI_zzr: {reference: 354.0, global_criterion: 354.0, min_sum_beta: 326.5, ks: 290.7}
  GJ_r: {reference: 261.0, global_criterion: 261.0, min_sum_beta: 332.6, ks: 299.6}
  k_r: {reference: 0.27, global_criterion: 0.16, min_sum_beta: 0.17, ks: 0.11}
  inverse_taper: {reference: 1.00, global_criterion: 1.00, min_sum_beta: 1.04, ks: 1.33}
  c_r: {reference: 0.45, global_criterion: 0.45, min_sum_beta: 0.43, ks: 0.35}

# The objectives' changes from the reference, percent (Fig. 5 and the text; no absolute values
# are printed)
objective_change_percent:
  global_criterion: {f_z: -10.9, f_x: -4.10}
  min_sum_beta: {f_z: -7.2, f_x: -13.8}
  ks: {f_z: -16.8, f_x: -16.5}

# Settings the report gives: the K-S draw-down factor ("several values tested; 200 most
# effective"), the upper bound of the inverse taper (the K-S optimum sits "at the prescribed upper
# limit"), the tip twist, and the Min Sum-beta pseudo-variables (Table 1's beta rows)
settings:
  ks_rho: 200.0
  inverse_taper_upper: 1.33
  beta_initial: 0.10

# Statements of the text the report makes about its optima (ch. III, Results)
statements:
  active_constraints:
    global_criterion: [f6, thrust]
    min_sum_beta: [weight, thrust, stress, m_z]
    ks: [f3, f4, f5, f6, autorotational_inertia, weight, thrust]
  gj_increase_percent: {min_sum_beta: 27.4, ks: 14.8}
  root_chord_decrease_percent: {min_sum_beta: 4.4, ks: 21.8}
  weight_change_percent: {global_criterion: -0.6}
