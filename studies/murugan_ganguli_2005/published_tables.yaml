# Murugan & Ganguli (2005), J. Aircraft 42(4), Tables 7-10: the genetic-algorithm box-beam designs
# for the four upper-level targets (stiffness over m0 Omega^2 R^4, mass over m0; Table 1 baseline,
# Table 2 vibration optimum, the text's unconstrained stability optimum, Table 5's c = 5 % row), in
# three materials (Table 6). Breadth and height in inches, theta_1..theta_7 in degrees as printed (a
# 45 is a +-45 pair), box and nonstructural masses in kg/m. Read by lower_level.py and by the tests.
tables:
  7:
    title: "BO105 baseline box-beam design"
    upper_level: "baseline (Table 1)"
    target: {EI_flap: 0.0108, EI_lag: 0.0268, GJ: 0.00615, mass: 1.0}
    materials:
      graphite_epoxy: {width_in: 4.71, height_in: 2.6, theta: [0, 0, 90, 45, 0, 45, 45], box_mass: 1.7103, nonstructural_mass: 4.7497}
      boron_epoxy: {width_in: 4.21, height_in: 2.35, theta: [0, 0, 45, 45, 45, 90, 0], box_mass: 2.1139, nonstructural_mass: 4.3461}
      s_glass_epoxy: {width_in: 6.91, height_in: 3.85, theta: [0, 90, 45, 0, 45, 90, 90], box_mass: 3.6969, nonstructural_mass: 2.7631}
  8:
    title: "BO105 optimal box-beam design for vibration reduction"
    upper_level: "vibration optimum (Table 2)"
    target: {EI_flap: 0.0062, EI_lag: 0.0134, GJ: 0.0033, mass: 1.0999}
    materials:
      graphite_epoxy: {width_in: 4.27, height_in: 2.69, theta: [0, 90, 90, 0, 45, 90, 90], box_mass: 1.6232, nonstructural_mass: 5.4822}
      boron_epoxy: {width_in: 3.31, height_in: 2.0, theta: [0, 0, 90, 0, 45, 45, 45], box_mass: 1.6955, nonstructural_mass: 5.4098}
      s_glass_epoxy: {width_in: 5.44, height_in: 3.32, theta: [0, 45, 90, 90, 0, 45, 90], box_mass: 2.9959, nonstructural_mass: 4.1095}
  9:
    title: "Optimal box-beam design for unconstrained stability"
    upper_level: "unconstrained stability optimum (text)"
    target: {EI_flap: 0.0081, EI_lag: 0.0335, GJ: 0.0046, mass: 0.75}
    materials:
      graphite_epoxy: {width_in: 4.95, height_in: 2.09, theta: [0, 45, 0, 45, 0, 45, 0], box_mass: 1.6433, nonstructural_mass: 3.2017}
      boron_epoxy: {width_in: 4.84, height_in: 2.03, theta: [0, 90, 0, 0, 45, 45, 90], box_mass: 2.2152, nonstructural_mass: 2.6298}
      s_glass_epoxy: {width_in: 6.98, height_in: 3.16, theta: [0, 0, 0, 45, 45, 90, 90], box_mass: 3.4815, nonstructural_mass: 1.3635}
  10:
    title: "Optimal box-beam design for constrained stability"
    upper_level: "constrained stability optimum, c = 5 % (Table 5)"
    target: {EI_flap: 0.0081, EI_lag: 0.0335, GJ: 0.0051, mass: 1.1847}
    materials:
      graphite_epoxy: {width_in: 4.96, height_in: 2.15, theta: [0, 45, 0, 0, 45, 0, 45], box_mass: 1.6607, nonstructural_mass: 5.9925}
      boron_epoxy: {width_in: 4.66, height_in: 2.0, theta: [0, 45, 45, 0, 45, 0, 90], box_mass: 2.1467, nonstructural_mass: 5.5064}
      s_glass_epoxy: {width_in: 6.9, height_in: 3.01, theta: [0, 45, 0, 45, 0, 0, 45], box_mass: 3.4016, nonstructural_mass: 4.2516}

# Table 1 and the coding of the text after Eq. 17 (digest 002, section 1.5): x1..x4 = EI_y, EI_z, GJ over
# m0 Omega^2 R^4 and m over m0; physical = baseline + half_range x. GJ's exact 25 % is 0.0015375 (printed
# rounded as 0.0015). The vibration space's bound is the CCD axial distance (inferred from Table 2).
design_spaces:
  baseline: [0.0108, 0.0268, 0.00615, 1.0]
  printed_gj_half_range: 0.0015
  vibration: {half_range: [0.0027, 0.0067, 0.0015375, 0.05], bound: 2.0,
              description: "+-1 = +-25 % stiffness, +-5 % mass; bounds x in [-2, 2]^4 (Eqs. 10-11)"}
  stability: {half_range: [0.0027, 0.0067, 0.0015375, 0.25], bound: 1.0,
              description: "+-1 = +-25 % of every variable; bounds x in [-1, 1]^4 (Eqs. 12-14)"}

# Eqs. 15-21: the printed response surfaces in the coded variables, coefficients in the order
# b0, b1..b4, b12, b13, b14, b23, b24, b34, b11, b22, b33, b44 (Eq. 16 prints the x1 x4 term as "0.3481(x4x1)").
surfaces:
  vibration:
    J_v: {equation: 15, coefficients: [0.2094, -0.2498, 0.1526, -0.0912, -0.3304, -0.2595, 0.1511, 0.3460, -0.2440, -0.2447, 0.1750, 0.0858, 0.0766, 0.0880, 0.0904]}
    J_d1: {equation: 16, coefficients: [3.2547, -0.3910, 0.8935, -0.2026, -0.2714, -0.3762, 0.1918, 0.3481, -0.0985, -0.5074, 0.3270, 0.0821, 0.2508, 0.0525, 0.0721]}
    J_d2: {equation: 17, coefficients: [0.8693, -0.0167, 0.1581, -0.0769, -0.1277, -0.1759, 0.1597, 0.2023, -0.1428, -0.2319, 0.0743, 0.0287, 0.0302, 0.0218, 0.0244]}
  stability:
    J_s: {equation: 18, coefficients: [0.61, -0.0983, 0.125, -0.0442, -0.1858, -0.0013, 0.0163, 0.045, -0.035, -0.0337, 0.0338, 0.0092, 0.0079, 0.0117, -0.0171]}
    J_v: {equation: 19, coefficients: [0.0713, -0.0183, -0.0173, -0.0201, -0.0367, 0.0342, 0.0359, 0.0037, 0.0207, 0.0073, -0.0104, 0.0027, 0.008, 0.0122, 0.0267]}
    J_d1: {equation: 20, coefficients: [1.4804, -0.1749, 1.0696, 0.0207, -1.5929, -0.0791, -0.0039, 0.0907, 0.0420, -0.9361, -0.0238, 0.0458, 0.2243, 0.0624, 0.7696]}
    J_d2: {equation: 21, coefficients: [0.6657, -0.0568, -0.0159, 0.0004, 0.0031, 0.0184, 0.0233, 0.0096, -0.0018, 0.0515, 0.0114, -0.0002, 0.0048, -0.0065, -0.0422]}

# The optima [EI_y, EI_z, GJ, m] as printed (strings keep the printed digits) and the paper's
# analysis-verified percent changes from the baseline: Table 2 and the text (J_v about -15 %); the
# unconstrained stability optimum of the text ("an increase of 125 %", "59 % increase in the vibration
# level", "275 % increase in the blade root dynamic stresses", not split into J_d1 and J_d2); Table 5
# (c of Eq. 14 as a fraction).
optima:
  vibration: {design: ["0.0062", "0.0134", "0.0033", "1.0999"], change_percent: {J_v: -15.0}}
  stability_unconstrained: {design: ["0.0081", "0.0335", "0.0046", "0.75"],
                            change_percent: {lag_damping_percent: 125.0, J_v: 59.0, J_d1: 275.0}}
  table_5:
    - {c: 0.05, design: ["0.0081", "0.0335", "0.0051", "1.1847"], change_percent: {lag_damping_percent: 6.56, J_v: -15.70, J_d1: 12.32, J_d2: -7.62}}
    - {c: 0.10, design: ["0.0081", "0.0335", "0.0050", "1.1728"], change_percent: {lag_damping_percent: 9.84, J_v: -15.41, J_d1: 13.79, J_d2: -7.33}}
    - {c: 0.15, design: ["0.0081", "0.0335", "0.0049", "1.1616"], change_percent: {lag_damping_percent: 11.48, J_v: -14.35, J_d1: 15.27, J_d2: -7.17}}
    - {c: 0.20, design: ["0.0081", "0.0335", "0.0048", "1.1508"], change_percent: {lag_damping_percent: 16.39, J_v: -13.28, J_d1: 17.21, J_d2: -7.04}}
    - {c: 0.25, design: ["0.0081", "0.0335", "0.0047", "1.1405"], change_percent: {lag_damping_percent: 19.67, J_v: -12.21, J_d1: 18.91, J_d2: -6.92}}

# Table 3: rotating frequencies in vacuum (per rev) of the first lag, first two flap and first torsion
# modes, with the paper's mode numbers (ascending order of the basis).
frequencies:
  baseline: [{type: lag, per_rev: 0.744, mode: 1}, {type: flap, per_rev: 1.146, mode: 2},
             {type: flap, per_rev: 3.512, mode: 3}, {type: torsion, per_rev: 4.551, mode: 5}]
  vibration_optimum: [{type: lag, per_rev: 0.579, mode: 1}, {type: flap, per_rev: 1.105, mode: 2},
                      {type: flap, per_rev: 3.097, mode: 3}, {type: torsion, per_rev: 3.223, mode: 4}]

# Table 4: J_v change from the baseline (%) with each variable +3 % and -3 % about the vibration
# optimum, and the mean of the eight; Figs. 2-3: the changes of the 4/rev hub loads at the optimum (%);
# the baseline first-lag damping (%, the intercept of Eq. 18).
robustness: {rows: {EI_flap_nd: [-15.89, -10.5], EI_lag_nd: [-14.50, -15.3], GJ_nd: [-15.7, -14.8],
                    mass_nd: [-18.09, -13.8]}, mean: -14.8}
hub_load_changes_percent: {Fz: -23.0, Mx: -23.0, My: -26.0, Mz: -50.0}
baseline_lag_damping_percent: 0.61

# The lower-level problem ("Composite Box-Beam Design: Lower-Level Problem", Eq. 25): 26-ply walls
# [0, (+-theta_2), ..., (+-theta_7)]_s of 0.005 in plies (the paper prints "0.005 in. (0.0127 mm)";
# 0.127 mm is meant) and the outer breadth and height bounds per material (in).
box_beam_problem:
  plies_per_wall: 26
  ply_thickness_in: 0.005
  dimension_bounds_in:
    graphite_epoxy: [[4.0, 5.0], [2.0, 3.0]]
    boron_epoxy: [[3.0, 5.0], [2.0, 3.0]]
    s_glass_epoxy: [[5.0, 7.0], [3.0, 4.0]]
