# Chattopadhyay & McCarthy, "Optimum Design of High-Speed Prop-Rotors" (final report), chapter V,
# "Integrated High-Speed Proprotor Optimization": the XV-15-like wind-tunnel proprotor (3 blades,
# rigid hub, R = 12.5 ft) designed for hover figure of merit and 400-kt propulsive efficiency by
# Min Sum-beta and the K-S function. Typed once here; read by the study and its tests.

# Table 5, "Summary of Integrated High-Speed Proprotor Optimization Results": the reference, the
# bounds and the two optima. W lb, f_1 per rev (the lowest frequency in hover), alpha_k the real
# parts of the cruise stability roots (units not stated), c_e ft; C_T/sigma is the hover trim's.
table_5:
  figure_of_merit: {reference: 0.662, min_sum_beta: 0.853, ks: 0.936}
  propulsive_efficiency: {reference: 0.647, min_sum_beta: 0.787, ks: 0.805}
  weight: {reference: 194.0, upper: 194.0, min_sum_beta: 167.0, ks: 173.0}
  first_frequency: {reference: 0.812, lower: 1.00, min_sum_beta: 1.01, ks: 1.34}
  alpha_1: {reference: 0.096, upper: -0.001, min_sum_beta: -0.040, ks: -1.529}
  alpha_2: {reference: 0.096, upper: -0.001, min_sum_beta: -0.040, ks: -1.529}
  alpha_3: {reference: -0.697, upper: -0.001, min_sum_beta: -0.732, ks: -0.169}
  alpha_4: {reference: -0.697, upper: -0.001, min_sum_beta: -0.732, ks: -0.169}
  alpha_5: {reference: -2.431, upper: -0.001, min_sum_beta: -2.443, ks: -2.502}
  alpha_6: {reference: -0.170, upper: -0.001, min_sum_beta: -0.265, ks: -0.073}
  beta_1: {reference: 0.150, lower: 0.001, upper: 0.200, min_sum_beta: 0.006}
  beta_2: {reference: 0.150, lower: 0.001, upper: 0.200, min_sum_beta: 0.010}
  mean_chord: {reference: 1.48, min_sum_beta: 2.07, ks: 2.52}
  solidity: {reference: 0.113, min_sum_beta: 0.158, ks: 0.193}
  CT_sigma: {reference: 0.110, min_sum_beta: 0.117, ks: 0.116}

# Table 6, "Summary of Integrated High-Speed Proprotor Optimization Design Variables" (the
# leading-edge weights w_t are plotted only, Fig. 27). Walls in; chord c/R (Eq. 27); twist deg
# (Eq. 28); sweep eps_1, eps_2 of the lifting line x/R = eps_1 y + eps_2 y^2 (Eq. 29).
table_6:
  t_r1: {reference: 0.400, min_sum_beta: 0.246, ks: 0.091}
  t_r4: {reference: 0.400, min_sum_beta: 0.219, ks: 0.283}
  c_0: {reference: 0.121, min_sum_beta: 0.165, ks: 0.185}
  c_1: {reference: -0.152, min_sum_beta: -0.158, ks: -0.096}
  c_2: {reference: -0.487, min_sum_beta: -0.416, ks: -0.213}
  c_3: {reference: -0.461, min_sum_beta: -0.372, ks: -0.451}
  theta_0: {reference: 0.204, min_sum_beta: 0.177, ks: 0.120}
  theta_1: {reference: -36.82, min_sum_beta: -25.40, ks: -16.15}
  theta_2: {reference: 7.43, min_sum_beta: 11.72, ks: 36.30}
  theta_3: {reference: -17.79, min_sum_beta: -18.85, ks: -20.57}
  epsilon_1: {reference: 0.0349, min_sum_beta: 0.0704, ks: 0.2680}
  epsilon_2: {reference: 0.0707, min_sum_beta: 0.2680, ks: 0.2533}

# The text's percentages (Ch. V): efficiency +21.7 % (Min Sum-beta) and +24.6 % (K-S), figure of
# merit +28.8 % and +41.3 %, mean chord +40 % and +71 %.
text:
  efficiency_gain_percent: {min_sum_beta: 21.7, ks: 24.6}
  figure_of_merit_gain_percent: {min_sum_beta: 28.8, ks: 41.3}
  mean_chord_gain_percent: {min_sum_beta: 40.0, ks: 71.0}
