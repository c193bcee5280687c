# Two-cell box beam of Chattopadhyay & McCarthy's high-speed proprotor (study C, Ch. V): the
# study-B layout with different outer dimensions for the thicker proprotor airfoil, only
# leading-edge tuning masses, and skin and honeycomb weights included in the weight and centre
# of gravity (Eq. 26). Reference design: root wall thicknesses t1 = t4 = 0.400 in (Table 6).
# The box width and the leading-edge weight are calibrated to the reference blade's W = 194 lb
# and f_1 = 0.812/rev (studies/chattopadhyay_study_c/calibration.py).
kind: section
name: chattopadhyay_proprotor_box
description: Seed 001 study C two-cell box beam at the blade root, reference design (0.400-in walls)
sources:
  - "Chattopadhyay & McCarthy, Optimum Design of High-Speed Prop-Rotors (final report), Ch. V:
    Eq. (26) nonstructural weight, Table 6 reference root wall thicknesses 0.400 in, Table 5
    W = 194 lb and f_1 = 0.812/rev (the calibration targets)"
assumptions:
  chord: "reference chord = root chord of the reference planform, Eq. (27) with the Table 6
    coefficients at r/R = 0.0365 (1.863 ft); wall thicknesses scale with chord (Eq. 19)"
  webs: "the report's outer dimensions are not given: three webs symmetric about 25 % chord at
    +-9.925 % chord, the box width that with the leading-edge weight below gives the reference's
    W = 194 lb and f_1 = 0.812/rev (the lag mode at 570 rpm); outer heights those of a 15 %-thick
    NACA 64-series section there (a quadratic through 0.115, 0.145 and 0.138 of chord at 10, 25
    and 45 % chord; the XV-15 blade runs from about 35 % thick at the root to 8 % at the tip)"
  material: "not named in the report; titanium (the specific stiffness of aluminium, titanium and
    steel is nearly the same, so the choice moves the weight, not the frequencies)"
  thickness: "t1 (the 'vertical member') drives all three webs and t4 (the 'horizontal member')
    both flanges, keeping the section symmetric as the report states"
  nonstructural_masses: "not tabulated (Fig. 27 only). The leading-edge weight w_t, uniform,
    5.354 lb/ft: calibrated with the box width to W = 194 lb and f_1 = 0.812/rev. The skin and
    honeycomb w_sk + w_hc, 1.5 lb/ft at 40 % chord, an estimate (an aluminium skin about 0.02 in
    thick round a 1.5-ft chord, Nomex honeycomb outside the box), per unit length as Eq. 26
    writes it: it does not grow with the chord"
type: two_cell_box
chord: {value: 1.863, units: ft}
material: titanium_6al4v
webs:
  - {x_over_c: 0.15075, height_over_c: 0.1285}
  - {x_over_c: 0.25, height_over_c: 0.145}
  - {x_over_c: 0.34925, height_over_c: 0.1482}
thickness:
  front_web: {value: 0.400, units: inch}     # t1
  middle_web: {value: 0.400, units: inch}    # t1
  rear_web: {value: 0.400, units: inch}      # t1
  top: {value: 0.400, units: inch}           # t4
  bottom: {value: 0.400, units: inch}        # t4
nonstructural_masses:
  - {mass_per_length: {value: 5.354, units: lbm/ft}, x_over_c: 0.0}    # w_t, leading edge
  - {mass_per_length: {value: 1.5, units: lbm/ft}, x_over_c: 0.40}     # skin + honeycomb
