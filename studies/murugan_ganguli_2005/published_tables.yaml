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
