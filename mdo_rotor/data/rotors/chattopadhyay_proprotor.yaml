# High-speed proprotor of Chattopadhyay & McCarthy's study C (Ch. V): a wind-tunnel model of the
# XV-15 proprotor, three blades, rigid hub, R = 12.5 ft; reference design of Table 6: cubic chord
# (Eq. 27, in c/R) and twist (Eq. 28, deg) about 0.75R, quadratic lifting line (Eq. 29) giving
# the sweep of Eq. (31), two-cell box with 0.400-in root walls. Hover at 570 rpm (sea level),
# cruise at 375 rpm (400 kt, 20,000 ft): the rotor speed below is the hover value.
kind: rotor
name: chattopadhyay_proprotor
description: XV-15-like high-speed proprotor, study C reference blade (Chattopadhyay & McCarthy, Tables 5-6)
sources:
  - "Chattopadhyay & McCarthy, Optimum Design of High-Speed Prop-Rotors (final report), Ch. V:
    3 blades, rigid hub, R = 12.5 ft, 570 rpm hover / 375 rpm cruise, Eqs. (26)-(31), Table 5
    (W = 194 lb, f_1 = 0.812/rev, c_e = 1.48 ft, solidity 0.113), Table 6 (reference design)"
assumptions:
  root_cutout: "not given; r/R = 0.0365, the root station at which the report's mean-chord
    definition (Eq. 8) reproduces c_e = 1.48, 2.07 and 2.52 ft for its three designs"
  hub.hinge_offset: "rigid hub: the elastic blade is clamped at the root station"
  airfoil: "not given; NACA 64-series analytic polar"
  control_limits: "not given; the 400 kt cruise needs about 62 deg at 0.75R (the inflow angle
    atan(V / 0.75 Omega R) = 61.5 deg at 375 rpm): the collective is taken to travel to 70 deg"
num_blades: 3
radius: {value: 12.5, units: ft}
root_cutout: {value: 0.0365, units: R}
rotor_speed: {value: 570.0, units: rpm}
chord: {units: R, polynomial: {about: 0.75, coefficients: [0.121, -0.152, -0.487, -0.461]}}     # Eq. 27, Table 6
twist: {units: deg, polynomial: {about: 0.75, coefficients: [0.204, -36.82, 7.43, -17.79]}}     # Eq. 28, Table 6
quarter_chord_offset: {units: R, polynomial: {about: 0.0, coefficients: [0.0, 0.0349, 0.0707]}} # Eq. 29, Table 6
airfoil: naca64_proprotor_analytic
control_limits: {collective_min: {value: -10, units: deg}, collective_max: {value: 70, units: deg}}
hub:
  type: hingeless
  hinge_offset: {value: 0.0365, units: R}
blade:
  scale_with_chord: true
  sections:
    - {r_over_R: 0.0365, section: chattopadhyay_proprotor_box}
