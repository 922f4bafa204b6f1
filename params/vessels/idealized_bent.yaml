# Idealized aortic root + ascending aorta for the coarse and paper boxes
# (9.6 x 4.8 x 12.8 cm; 96 x 48 x 128 cells at h = 1 mm, 192 x 96 x 256 at h = 0.5 mm).
# Like the reference (fsi-spec.md §1, §2.1): the inlet ring lies on the +x face (flow enters
# along -x), the vessel bends 90 degrees and the outlet ring lies on the +z face; both rings
# 1e-7 cm inside their faces (the reference's EXTRA_BDRY).
#   aortagen params/vessels/idealized_bent.yaml -o out/vessels/idealized_bent
# Every key is optional (defaults in tools/aortagen/aorta_geometry.h); lengths in cm.
aorta:
  annulus_diameter_cm: 2.5      # virtual basal ring = the valve's annulus diameter
  # The root is drawn for the bicuspid valve (two leaflets, commissures 180 degrees apart,
  # along the valve's reference direction): two sinuses, one behind each leaflet, with the
  # proportions of a normal adult root. CT of 150 roots (Monaldi Arch Chest Dis 2019;89:1022):
  # sinus height (annulus to STJ) 1.69 +- 0.18 x the annular radius (2.1 cm for r = 1.25);
  # the STJ 1.1-1.3 x the annulus diameter (the root is a truncated cone; 3.0 cm = 1.2 x);
  # the sinus of Valsalva about 1.3-1.5 x the annulus (2 x (1.25 + 0.125 + 0.4) = 3.55 cm
  # across the sinus centres at mid-height = 1.42 x). With it the open leaflets of the
  # longest valve (1.8d: free edge 2.6 cm above the annulus) lie 0.25 cm or more from the wall
  # on the coarse grid (at most 1 % of their kernel weight on the damped outside); with the
  # earlier root (three 0.3 cm lobes, STJ 1.9 cm, 2.5 cm tube) they lay against it (10-20 %)
  # and the damping held them open.
  stj_height_cm: 2.1            # sinotubular junction above the annulus (z = 0)
  ascending_diameter_cm: 3.0    # STJ and ascending aorta; the root widens to it smoothly
  sinus_lobes: 2                # 0 (none), 2 or 3 sinus bulges; --sinus-lobes overrides
  sinus_bulge_cm: 0.4           # radial bulge at the middle of each sinus
  ascending_length_cm: 0.5      # straight from the STJ to the bend
  bend_angle_deg: 90            # 0 for a straight vessel (--straight)
  bend_radius_cm: 2.0           # centreline radius of the bend (> ascending radius)
  distal_length_cm: 6.0         # straight after the bend, before the outlet extender
  inlet_extender_cm: 3.0        # below the annulus (fsi-spec.md §3.3)
  inlet_taper_cm: 1.5           # last part toward the box face, widened with a cosine
  inlet_widening_cm: 0.5        # radius at the inlet face = 1.25 + 0.5 cm
  outlet_extender_cm: 1.0       # straight, at the outlet
  lvot_offset_cm: -0.5          # LVOT metric plane 5 mm below the annulus
  spacing_cm: 0.05              # mesh spacing (h/2 at the coarse grid)
  placement:                    # own frame: annulus centre at 0, axis +z, bend toward +x
    centre_cm: [6.5999999, 2.4, 3.7999999]  # inlet ring at x = 9.6 - 1e-7, outlet at z = 12.8 - 1e-7
    axis: [-1, 0, 0]            # flow direction at the annulus (ventricle -> aorta)
    reference: [0, 0, 1]        # own +x: the bend turns the vessel toward +z
