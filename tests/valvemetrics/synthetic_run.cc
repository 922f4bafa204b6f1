#include "tests/valvemetrics/synthetic_run.h"

#include <Eigen/Geometry>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "common/manifest.h"
#include "common/units.h"
#include "common/vtk_xml.h"

namespace hv::metrics::testing {
namespace fs = std::filesystem;
namespace {

// Outlet flow knots (t s, Q ml/s): ejection 1.30 - 1.5805 s, kinks on the 1 ms sample grid.
double flow(double t) {
  const double kn[][2] = {
      {0.0, 0.0},  {1.30, 0.0}, {1.35, 400.0}, {1.50, 400.0}, {1.62, 400.0 - 0.12 * 400.0 / 0.0805},
      {1.70, 0.0}, {9.0, 0.0}};
  for (int i = 0; i < 6; ++i)
    if (t <= kn[i + 1][0]) {
      double s = (t - kn[i][0]) / (kn[i + 1][0] - kn[i][0]);
      return kn[i][1] + s * (kn[i + 1][1] - kn[i][1]);
    }
  return 0.0;
}

std::string frame_name(const char* stem, int i, const char* ext) {
  char b[64];
  std::snprintf(b, sizeof b, "%s_%06d.%s", stem, i, ext);
  return b;
}

}  // namespace

double SyntheticRun::gradient_mmHg(double t) {
  return (kSlope0 + kSlope1 * t) * (kSlvot - kSstj) / units::kDynPerCm2PerMmHg;
}

double SyntheticRun::rim_ngon_area() {
  return 0.5 * kJ * kRimRadius * kRimRadius * std::sin(2 * M_PI / kJ);
}

double SyntheticRun::stroke_volume_ml() {
  // From the first sample after 1.25 s (1.251) to the last positive one (1.580).
  const double q158 = 400.0 * (1.5805 - 1.58) / 0.0805;
  return 10.0 + 60.0 + 0.04 * (400.0 + q158);
}

void SyntheticRun::write(const std::string& root_dir, double t_end) {
  root = root_dir;
  fs::remove_all(root);
  run_dir = root + "/run";
  valve_dir = root + "/valve";
  fs::create_directories(run_dir + "/fields");
  fs::create_directories(run_dir + "/lagrangian");
  fs::create_directories(valve_dir);

  // Valve manifest.
  ValveManifest m;
  m.name = "valve";
  m.scaffold_name = "valve_scaffold";
  m.N = kJ;
  m.n_leaflets = 2;
  m.j_max = kJ;
  m.k_max = kK;
  m.layers = kLayers;
  for (int l = 0; l < kLayers; ++l) m.layer_offset.push_back(long(l) * kJ * kK);
  m.ring_offset = long(kLayers) * kJ * kK;
  m.ring_count = kJ;
  m.n_vertices = m.ring_offset + m.ring_count;
  m.annulus_diameter_cm = 2 * kR;
  write_manifest(valve_dir + "/valve.yaml", m);

  // Box frame: local -> box is x = centre + R x_local, R = [e1 e2 n].
  Eigen::Vector3d n = axis, e1 = (reference - reference.dot(n) * n).normalized(), e2 = n.cross(e1);
  Eigen::Matrix3d R;
  R.col(0) = e1, R.col(1) = e2, R.col(2) = n;
  auto to_box = [&](const Eigen::Vector3d& x) -> Eigen::Vector3d { return centre + R * x; };
  auto fmt3 = [](const Eigen::Vector3d& v) {
    char b[160];
    std::snprintf(b, sizeof b, "[%.17g, %.17g, %.17g]", v.x(), v.y(), v.z());
    return std::string(b);
  };

  // Grid: 28 x 28 x 44 cells of 0.1 cm about the centre; lumen: cylinder of radius 0.9.
  vtk::ImageData im;
  im.cells = {28, 28, 44};
  im.spacing = {0.1, 0.1, 0.1};
  im.origin = {centre.x() - 1.4, centre.y() - 1.4, centre.z() - 2.2};
  const long nc = long(im.cells[0]) * im.cells[1] * im.cells[2];
  std::vector<double> lumen(nc), s_axis(nc);
  for (int k = 0; k < im.cells[2]; ++k)
    for (int j = 0; j < im.cells[1]; ++j)
      for (int i = 0; i < im.cells[0]; ++i) {
        long c = (long(k) * im.cells[1] + j) * im.cells[0] + i;
        Eigen::Vector3d x(im.origin[0] + (i + 0.5) * 0.1, im.origin[1] + (j + 0.5) * 0.1,
                          im.origin[2] + (k + 0.5) * 0.1);
        double s = (x - centre).dot(n);
        s_axis[c] = s;
        lumen[c] = (x - centre - s * n).norm() < 0.9 ? 1.0 : 0.0;
      }

  {
    std::ofstream ri(run_dir + "/run_info.yaml");
    ri << "valve:\n  dir: " << fs::absolute(valve_dir).string()
       << "\n  manifest: " << fs::absolute(valve_dir + "/valve.yaml").string()
       << "\n  name: valve\n  frame:\n"
       << "    centre: " << fmt3(centre) << "\n    normal: " << fmt3(n)
       << "\n    reference: " << fmt3(reference) << "\n"
       << "vessel:\n  lvot_plane: {origin: " << fmt3(centre + kSlvot * n) << ", normal: " << fmt3(n)
       << "}\n"
       << "  stj_plane: {origin: " << fmt3(centre + kSstj * n) << ", normal: " << fmt3(n) << "}\n"
       << "grid: {n: [28, 28, 44], lo: [" << im.origin[0] << ", " << im.origin[1] << ", "
       << im.origin[2]
       << "], h: 0.1}\ndt_s: 1.0e-3\ncycle_s: 0.8\ncycles: 2\noutput_interval_steps: 10\n";
  }
  {
    std::ofstream sc(run_dir + "/series.csv");
    sc << "t_s,P_LV_mmHg,P_Ao_mmHg,P_Wk_mmHg,Q_inlet_ml_per_s,Q_outlet_ml_per_s,Q_valve_ml_per_s\n";
    sc.precision(17);
    for (long i = 1; double(i) * 1e-3 <= t_end + 1e-12; ++i) {
      double t = double(i) * 1e-3, q = flow(t);
      double plv = 60 + 60 * std::sin(2 * M_PI * t / 0.8),
             pao = 80 + 10 * std::cos(2 * M_PI * t / 0.8);
      sc << t << "," << plv << "," << pao << "," << pao - 2 << "," << q << "," << q << "," << q
         << "\n";
    }
  }

  vtk::Collection fields, lag;
  const int frames = int(std::lround(t_end / frame_dt));
  // Frames before first_frame_s are not written at all (no metric reads them; fewer fsyncs).
  for (int f = int(std::lround(first_frame_s / frame_dt)); f <= frames; ++f) {
    const double t = f * frame_dt;
    // Eulerian frame.
    vtk::ImageData fr = im;
    vtk::DataArray p{"p", 1, std::vector<double>(nc), true}, lu{"lumen", 1, lumen, true};
    vtk::DataArray u{"u", 3, std::vector<double>(3 * nc, 0.0), true};
    for (long c = 0; c < nc; ++c) p.values[c] = kP0 + (kSlope0 + kSlope1 * t) * s_axis[c];
    if (t >= 1.4)  // systole: a 100 cm/s plug flow along the axis in the lumen (for the report)
      for (long c = 0; c < nc; ++c)
        for (int e = 0; e < 3; ++e) u.values[3 * c + e] = 100.0 * lumen[c] * n[e];
    fr.cell_data = {p, u, lu};
    std::string fname = "fields/" + frame_name("fields", f, "vti");
    vtk::write_vti(run_dir + "/" + fname, fr);
    fields.add(t, fname);
    // Lagrangian frame: leaflet layers (local), then the meter ring.
    vtk::PolyData pd;
    pd.points.resize(size_t(m.n_vertices));
    for (int l = 0; l < kLayers; ++l)
      for (int k = 0; k < kK; ++k)
        for (int j = 0; j < kJ; ++j) {
          double th = 2 * M_PI * (j + 1) / kJ;
          Eigen::Vector3d x;
          if (t < 1.4) {  // diastole: straight radial fibres, layers offset downward
            double r = kR - k * kDr;
            x = Eigen::Vector3d(r * std::cos(th), r * std::sin(th), k * kDz - 0.022 * l);
          } else {  // systole: open cone, layers offset radially outward
            double s = double(k) / (kK - 1), r = (1 - s) * kR + s * kRimRadius + 0.02 * l;
            x = Eigen::Vector3d(r * std::cos(th), r * std::sin(th), 1.2 * s);
          }
          pd.points[size_t(m.vertex(l, j, k))] = to_box(x);
        }
    for (int j = 0; j < kJ; ++j) {
      double th = 2 * M_PI * (j + 1) / kJ;
      pd.points[size_t(m.ring_offset + j)] =
          to_box(Eigen::Vector3d(kR * std::cos(th), kR * std::sin(th), 0));
    }
    std::string lname = "lagrangian/" + frame_name("valve", f, "vtp");
    vtk::write_vtp(run_dir + "/" + lname, pd);
    lag.add(t, lname);
  }
  fields.write(run_dir + "/fields.pvd");
  lag.write(run_dir + "/lagrangian.pvd");
}

}  // namespace hv::metrics::testing
