// A synthetic run directory with known answers, written through the project's own writers
// (common/manifest.h, common/vtk_xml.h), exactly as the RUN DIRECTORY CONTRACT lays it out:
//   valve/valve.yaml       manifest: 2 leaflets, j_max = 24, k_max = 7, 3 layers
//   run/run_info.yaml      placed annulus frame (tilted axis), LVOT / STJ planes across the axis
//   run/series.csv         piecewise-linear outlet flow (exact trapezoid integrals)
//   run/fields.pvd + fields/fields_NNNNNN.vti    p linear along the axis with a slope growing
//                          linearly in time, lumen = cylinder about the axis
//   run/lagrangian.pvd + lagrangian/valve_NNNNNN.vtp   the leaflets: straight radial fibres
//                          (diastole, t < 1.4 s) or an open cone with a circular rim (systole)
// Frames every 0.01 s from first_frame_s to t_end.
#pragma once

#include <Eigen/Core>
#include <string>

namespace hv::metrics::testing {

struct SyntheticRun {
  // geometry / answers
  static constexpr int kJ = 24, kK = 7, kLayers = 3;
  static constexpr double kR = 1.25, kDr = 0.12, kDz = 0.2;  // diastolic fibres
  static constexpr double kRimRadius = 0.5;                  // systolic rim, innermost layer
  static constexpr double kP0 = 1.0e5, kSlope0 = -800.0,
                          kSlope1 = -300.0;            // p = P0 + (S0 + S1 t) s
  static constexpr double kSlvot = -0.6, kSstj = 1.4;  // plane positions along the axis (cm)
  Eigen::Vector3d centre{0.3, -0.2, 0.1};
  Eigen::Vector3d axis = Eigen::Vector3d(0.25, -0.1, 1.0).normalized();
  Eigen::Vector3d reference = Eigen::Vector3d(1.0, 0.2, 0.0);
  double frame_dt = 0.01;
  double first_frame_s = 0.75;

  std::string root, run_dir, valve_dir;
  // Writes everything under `root` (recreated), frames up to t_end.
  void write(const std::string& root_dir, double t_end = 1.6);

  // Known answers.
  static double gradient_mmHg(double t);  // dp(t) = (S0 + S1 t)(s_lvot - s_stj) / 1333.22368
  static double rim_ngon_area();
  static double stroke_volume_ml();  // integral of the flow over the reference window
};

}  // namespace hv::metrics::testing
