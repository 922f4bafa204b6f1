# Straight idealized aortic root + ascending aorta for the demo box (6.4 x 6.4 x 12.8 cm,
# 32 x 32 x 64 cells at h = 2 mm): inlet ring on the -z face, outlet ring on the +z face.
# The fluid solver's openings work on any face (fsi-spec.md §2.1 uses +x and +z; this box
# is the cheap variant). Same root as idealized_bent.yaml (see there for the root's anatomy).
#   aortagen params/vessels/idealized_straight.yaml -o out/vessels/idealized_straight
aorta:
  annulus_diameter_cm: 2.5
  stj_height_cm: 2.1
  ascending_diameter_cm: 3.0
  sinus_lobes: 2
  sinus_bulge_cm: 0.4
  ascending_length_cm: 0.5
  bend_angle_deg: 0             # straight
  distal_length_cm: 6.1999998   # outlet ring at z = 12.8 - 1e-7
  inlet_extender_cm: 3.0
  inlet_taper_cm: 1.5
  inlet_widening_cm: 0.5
  outlet_extender_cm: 1.0
  lvot_offset_cm: -0.5
  spacing_cm: 0.1               # h/2 at the demo grid
  placement:
    centre_cm: [3.2, 3.2, 3.0000001]   # inlet ring at z = 1e-7
    axis: [0, 0, 1]
    reference: [1, 0, 0]
