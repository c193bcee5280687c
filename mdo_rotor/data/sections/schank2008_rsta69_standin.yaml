# Stand-in for the composite section of Schank's strain surrogate (2008, Ch. 5, section 5.4):
# the thesis' RSTA 69.75 section (IM7/BMI, 50 plies of +-30, +-20 and +-60 deg, Table 14) is a
# 59,752-element VABS mesh whose geometry is not published. This single-cell box keeps the ply
# count and angles; its size and ply split are invented so that the Table 15 loads give maximum
# von Mises strains of about 700 to 7,900 microstrain, bracketing the thesis' 3,900-microstrain
# constraint.
kind: section
name: schank2008_rsta69_standin
description: Stand-in box for the thesis' strain-surrogate section, 50 plies of +-30/+-20/+-60 deg (Schank 2008, Table 14)
sources:
  - "T. C. Schank, PhD thesis, Georgia Institute of Technology, 2008, section 5.4 and Table 14
    (ply angles and 50-ply count)"
assumptions:
  width: "not published (VABS mesh); 6 in, a box inside a NACA 0012 of 1.75-ft chord"
  height: "not published; 2 in, inside the 2.5-in depth of that airfoil"
  material: "IM7/BMI is not in the library; the built-in graphite/epoxy ply (AS4/3501-6 class)"
  layup: "Table 14 gives the angles, not their split or order; (+-30)8 (+-20)9 (+-60)8 from
    outside in, the same in every wall"
type: box_beam
width: {value: 6.0, units: inch}
height: {value: 2.0, units: inch}
material: graphite_epoxy
ply_thickness: {value: 0.005, units: inch}
symmetric: false
layup: [30, -30, 30, -30, 30, -30, 30, -30, 30, -30, 30, -30, 30, -30, 30, -30,
        20, -20, 20, -20, 20, -20, 20, -20, 20, -20, 20, -20, 20, -20, 20, -20, 20, -20,
        60, -60, 60, -60, 60, -60, 60, -60, 60, -60, 60, -60, 60, -60, 60, -60]
