# Chattopadhyay & McCarthy, "Optimum Design of High-Speed Prop-Rotors" (final report), chapter IV,
# "Integrated Helicopter Rotor Blade Optimization": the two-cell box-beam blade of the Growth Black
# Hawk wind-tunnel model (Eqs. 19-25), designed for low 4/rev vertical shear and 4/rev lag moment
# by Min Sum-beta and the K-S function. Typed once here; read by the study and its tests.

# Table 3, "Summary of Integrated Helicopter Rotor Blade Optimization Results": the reference,
# the bounds and the two optima. Loads lb and lb-ft (f_r, f_x, m_c, m_x at 3/rev; f_z, m_z at
# 4/rev), AI lb-ft^2, W lb, T lb; x_e is listed for five of the ten segments.
table_3:
  f_z: {reference: 0.201, min_sum_beta: 0.171, ks: 0.166}
  m_z: {reference: 1.43, min_sum_beta: 1.37, ks: 1.40}
  autorotational_inertia: {reference: 18.4, lower: 18.4, min_sum_beta: 18.5, ks: 18.4}
  weight: {reference: 3.18, upper: 3.18, min_sum_beta: 3.17, ks: 3.13}
  f_r: {reference: 0.515, upper: 0.515, min_sum_beta: 0.496, ks: 0.486}
  f_x: {reference: 0.331, upper: 0.331, min_sum_beta: 0.325, ks: 0.331}
  m_c: {reference: 0.119, upper: 0.119, min_sum_beta: 0.119, ks: 0.116}
  m_x: {reference: 1.12, upper: 1.12, min_sum_beta: 1.07, ks: 1.06}
  thrust: {reference: 282.0, lower: 282.0, min_sum_beta: 282.0, ks: 283.0}
  power_coefficient: {reference: 0.00105, upper: 0.00105, min_sum_beta: 0.00100, ks: 0.00100}
  x_e1: {reference: 0.0137, lower: 0.0, min_sum_beta: 0.0138, ks: 0.0182}
  x_e2: {reference: 0.0137, lower: 0.0, min_sum_beta: 0.0149, ks: 0.0136}
  x_e3: {reference: 0.0137, lower: 0.0, min_sum_beta: 0.0143, ks: 0.0143}
  x_e4: {reference: 0.0137, lower: 0.0, min_sum_beta: 0.0151, ks: 0.0144}
  x_e5: {reference: 0.0137, lower: 0.0, min_sum_beta: 0.0159, ks: 0.0159}
  beta_1: {reference: 0.100, lower: 0.005, upper: 0.105, min_sum_beta: 0.058}
  beta_2: {reference: 0.100, lower: 0.005, upper: 0.105, min_sum_beta: 0.056}
  solidity: {reference: 0.116, min_sum_beta: 0.115, ks: 0.114}
  CT_sigma: {reference: 0.0591, min_sum_beta: 0.0593, ks: 0.0592}

# Table 4, "Summary of Integrated Helicopter Rotor Blade Optimization Design Variables" (the
# nonstructural weights w_t, w_c are plotted only, Fig. 15). Walls in, chord ft, twist deg.
table_4:
  t_r1: {reference: 0.0312, min_sum_beta: 0.0303, ks: 0.0319}
  t_r2: {reference: 0.0312, min_sum_beta: 0.0311, ks: 0.0320}
  t_r3: {reference: 0.0312, min_sum_beta: 0.0316, ks: 0.0349}
  t_r4: {reference: 0.0312, min_sum_beta: 0.0325, ks: 0.0292}
  t_r5: {reference: 0.0312, min_sum_beta: 0.0331, ks: 0.0386}
  c_r: {reference: 0.450, min_sum_beta: 0.458, ks: 0.462}
  inverse_taper: {reference: 1.00, min_sum_beta: 0.956, ks: 0.943}
  alpha: {reference: 0.0100, min_sum_beta: 0.0101, ks: 0.0114}
  p: {reference: 0.0100, min_sum_beta: 0.00984, ks: 0.00882}
  theta_r: {reference: 30.0, min_sum_beta: 29.5, ks: 30.4}
  tau: {reference: -0.333, min_sum_beta: -0.359, ks: -0.314}
  delta: {reference: 1.00, min_sum_beta: 0.957, ks: 0.963}

# The text's changes from the reference, percent (ch. IV, Results); where the text and Table 3
# disagree (f_z K-S -17.6 against the table's -17.4 %, m_z Min Sum-beta -4.4 against -4.2 %), the
# table is the value to compare with and the text's is kept here as printed
text_change_percent:
  f_z: {min_sum_beta: -14.9, ks: -17.6}
  m_z: {min_sum_beta: -4.4, ks: -2.1}
  power_coefficient: {min_sum_beta: -4.3, ks: -4.3}

# The report: Min Sum-beta "smooth convergence achieved in 15 cycles" (Fig. 20)
min_sum_beta_cycles: 15
