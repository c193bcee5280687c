# Section of Chattopadhyay & McCarthy's high-speed proprotor (study C), an XV-15 wind-tunnel
# model whose blades use NACA 64-series sections. The report gives no airfoil data.
kind: airfoil
name: naca64_proprotor_analytic
description: NACA 64-series proprotor section, analytic polar (seed 001 study C)
sources:
  - "Chattopadhyay & McCarthy, Optimum Design of High-Speed Prop-Rotors (final report), Ch. V
    (XV-15 proprotor; airfoil not given)"
  - "I. H. Abbott and A. E. von Doenhoff, Theory of Wing Sections, Dover, 1959 (NACA 64-2xx
    sections: lift slope about 0.11/deg, low drag bucket cd about 0.005)"
assumptions:
  lift_slope: "6.0/rad for a NACA 64-series section"
  cd0: "0.0140, calibrated with the drag-divergence Mach number to the reference blade's hover
    figure of merit 0.662 at C_P/sigma = 0.0131 and cruise efficiency 0.647 (study C's Table 5;
    studies/chattopadhyay_study_c/calibration.py): twice a smooth 64-series section's 0.007,
    which with these polars gives FOM 0.69"
  cd2: "quadratic drag rise below stall"
  stall_angle: "15 deg, the static stall of a NACA 64-series section at a rotor's Reynolds
    numbers (Abbott & von Doenhoff: about 14-16 deg)"
  max_drag: "flat-plate normal drag of a 2-D section"
  drag_divergence_mach: "0.6461, calibrated with cd0 to the reference's cruise efficiency 0.647
    (study C's Table 5): a 9 %-thick 64-series section diverges near 0.78, with which the
    reference's 400-kt efficiency would be 0.88; the report's airfoil tables are not given, and
    only a drag rise this early loses the efficiency it reports. The sweep correction of the
    aerodynamics uses the normal Mach number, so sweeping the tip recovers it"
  thickness_ratio: "outboard (tip-region) thickness of the XV-15 blade"
type: analytic
thickness_ratio: 0.09
lift_slope: 6.0
zero_lift_angle: 0.0
cd0: 0.0140
cd2: 0.30
cm0: 0.0
stall_angle: {value: 15.0, units: deg}
max_drag: 2.0
compressibility: prandtl_glauert
drag_divergence_mach: 0.6461
