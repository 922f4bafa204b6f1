// Orifice area at mid-systole (fsi-spec.md §5.3, `shape_analysis_aortic.m`):
//   1. leaflet points of all layers in the local annulus frame (annulus_local_frame.h);
//   2. project to z = 0 and invert through the unit circle: w = x / |x|^2 (x in cm);
//   3. alpha shape of the inverted points (CGAL::Alpha_shape_2, regularized) at the
//      critical alpha: the smallest alpha of the spectrum at which the interior triangles
//      form ONE connected region and every point lies on or inside it (Matlab's
//      boundary(x, y, 1) = criticalAlpha('one-region'));
//   4. the outer boundary loop(s) of that region (counter-clockwise, positive signed area in
//      the inverted plane) give point indices;
//   5. area = shoelace area of the ORIGINAL projected points at those indices [cm^2].
// Inversion turns the orifice (the hole in the middle of the leaflets) into the outside of
// the point cloud, so the outer boundary of the inverted cloud traces the orifice rim.
// Points within 1e-9 cm of the axis have no finite image and are skipped (counted); points
// that coincide (to 1e-10 of the cloud's extent) after inversion are merged (counted).
#pragma once

#include <Eigen/Core>
#include <vector>

namespace hv::metrics {

struct OrificeArea {
  double area_cm2 = 0;
  double alpha = 0;                   // critical alpha (squared radius, inverted plane, cm^-2)
  std::vector<long> boundary_points;  // indices into the input, loop order
  size_t loops = 0;                   // outer loops found (1 unless the rim pinches)
  size_t skipped_on_axis = 0;
  size_t merged_duplicates = 0;  // points within 1e-10 of the extent of another one
};

// xy: projected points (local frame, cm). Throws std::runtime_error with fewer than 3 usable
// points or when no alpha gives one region.
OrificeArea orifice_area(const std::vector<Eigen::Vector2d>& xy);

// Shoelace area (absolute value) of a closed polygon.
double polygon_area_2d(const std::vector<Eigen::Vector2d>& poly);

}  // namespace hv::metrics
