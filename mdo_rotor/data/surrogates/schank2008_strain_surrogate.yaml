# Published numbers of the neural-network strain surrogate of Schank (2008), chapter 5, section 5.4:
# the load ranges the networks were trained on, the sample sizes, the network sizes and goodness of
# fit, and the von Mises error band. Read by mdo_rotor/components/surrogates/strain_ann_reference.py
# (not a rotor/section/... definition: `mdo-rotor check` does not look in this folder).
name: schank2008_strain_surrogate
description: Load ranges, sample sizes and goodness of fit of the strain surrogate (Schank 2008, ch. 5)
sources:
  - "T. C. Schank, Optimal Aeroelastic Trim for Rotorcraft with Constrained, Non-Unique Trim
    Solutions, PhD thesis, Georgia Institute of Technology, 2008, chapter 5: Table 15 (load
    ranges, final ranges after two refinements), section 5.4.2 (sample sizes), Table 16 (hidden
    nodes and error standard deviations), section 5.4.3 (the von Mises error in the text)"
assumptions:
  load_units: "Table 15 gives no units; pounds and inch-pounds fit the thesis' blade (F1 = 4,000 -
    50,000 is the centrifugal force of a ~200-lb, ~21-ft blade at 12-25 rad/s)"

# Table 15: lower and upper bound of each section load.
load_ranges:
  axial_force: {lower: 4000.0, upper: 50000.0, units: lbf}
  chordwise_shear: {lower: -10000.0, upper: 10000.0, units: lbf}
  flapwise_shear: {lower: -3000.0, upper: 4000.0, units: lbf}
  torque: {lower: -8000.0, upper: 8000.0, units: inch*lbf}
  flap_moment: {lower: -50000.0, upper: 50000.0, units: inch*lbf}
  lag_moment: {lower: -100000.0, upper: 100000.0, units: inch*lbf}

# Section 5.4.2: a central composite design in the six loads, Latin-hypercube training cases and
# uniformly random validation cases.
sample_sizes:
  ccd_cases: 44
  lhs_cases: 1000
  validation_cases: 300

# Table 16, in its row order: hidden nodes of each network, standard deviation of the error on the
# training cases ("model fit") and on the validation cases ("model overall"), in microstrain.
table_16:
  von_mises: {hidden_nodes: 16, fit_std: 38.39, overall_std: 42.87}
  eps11: {hidden_nodes: 16, fit_std: 0.644, overall_std: 1.634}
  gamma12: {hidden_nodes: 17, fit_std: 31.533, overall_std: 35.601}
  gamma13: {hidden_nodes: 16, fit_std: 61.701, overall_std: 73.721}
  eps22: {hidden_nodes: 17, fit_std: 17.299, overall_std: 26.778}
  gamma23: {hidden_nodes: 17, fit_std: 25.262, overall_std: 28.424}
  eps33: {hidden_nodes: 17, fit_std: 22.168, overall_std: 29.448}

# Section 5.4.3, in microstrain: the text's von Mises fit std (Table 16 prints 38.39), and the band
# holding 95.4 % (two standard deviations) of the von Mises validation errors.
von_mises_text:
  fit_std: 38.92
  band: 86.0
