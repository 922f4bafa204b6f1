// A closed elastic sphere in a box-only run (no `circulation:`): fsirun writes the structure's
// markers as lagrangian/<name>_<step>.vtp frames, and the volume they enclose is measured from
// those frames. The sphere is a geodesic icosphere of radius R = 0.25 cm (10 f^2 + 2 vertices)
// with zero-rest-length springs along its edges, so its tension is balanced by a pressure jump
// and the incompressible fluid should keep the enclosed volume. IB methods lose some volume
// (the interpolated velocity is not exactly divergence-free, and fluid passes between markers
// that are far apart compared with h), so what is checked is the resolution trend:
//  - with the markers refined with the grid (marker spacing about 1.1 h on 32^3 and on 64^3),
//    the loss over the same time shrinks as h is refined;
//  - the same markers on the finer grid (spacing 2.2 h) lose more: a loss that grows with
//    resolution comes from markers too sparse for the grid, not from the fluid solver.
#include <Eigen/Geometry>
#include <array>
#include <cmath>
#include <map>
#include <tuple>

#include "common/structure_io.h"
#include "tests/fsirun_case/case_fixture.h"
#include "tools/valvemetrics/vtk_reader.h"

using namespace hv_case_test;

namespace {

struct Icosphere {
  std::vector<hv::Vec3> vertices;
  std::vector<std::array<int, 3>> faces;  // outward (counter-clockwise seen from outside)
};

// The icosahedron's faces each split into f^2 triangles, the vertices projected onto the sphere.
Icosphere icosphere(int f, double radius, const hv::Vec3& centre) {
  const double t = (1.0 + std::sqrt(5.0)) / 2.0;
  const std::vector<hv::Vec3> ico = {{-1, t, 0}, {1, t, 0}, {-1, -t, 0}, {1, -t, 0},
                                     {0, -1, t}, {0, 1, t}, {0, -1, -t}, {0, 1, -t},
                                     {t, 0, -1}, {t, 0, 1}, {-t, 0, -1}, {-t, 0, 1}};
  const int tri[20][3] = {{0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11},
                          {1, 5, 9},  {5, 11, 4}, {11, 10, 2}, {10, 7, 6}, {7, 1, 8},
                          {3, 9, 4},  {3, 4, 2},  {3, 2, 6},   {3, 6, 8},  {3, 8, 9},
                          {4, 9, 5},  {2, 4, 11}, {6, 2, 10},  {8, 6, 7},  {9, 8, 1}};
  Icosphere s;
  std::map<std::tuple<long, long, long>, int> index;  // shared edge points once
  auto vertex = [&](const hv::Vec3& p) {
    const hv::Vec3 u = p.normalized();
    const auto key = std::make_tuple(std::lround(u.x() * 1e9), std::lround(u.y() * 1e9),
                                     std::lround(u.z() * 1e9));
    auto it = index.find(key);
    if (it != index.end()) return it->second;
    s.vertices.push_back(centre + radius * u);
    return index[key] = int(s.vertices.size()) - 1;
  };
  for (const auto& T : tri) {
    const hv::Vec3 a = ico[T[0]], b = ico[T[1]], c = ico[T[2]];
    auto at = [&](int i, int j) {
      return vertex(a + (b - a) * i / double(f) + (c - a) * j / double(f));
    };
    for (int i = 0; i < f; ++i)
      for (int j = 0; i + j < f; ++j) {
        s.faces.push_back({at(i, j), at(i + 1, j), at(i, j + 1)});
        if (i + j + 1 < f) s.faces.push_back({at(i + 1, j), at(i + 1, j + 1), at(i, j + 1)});
      }
  }
  return s;
}

// V = (1/6) sum over faces of x0 . (x1 x x2) (divergence theorem; exact for the polyhedron).
double enclosed_volume(const std::vector<double>& xyz,
                       const std::vector<std::array<int, 3>>& faces) {
  double v = 0;
  auto p = [&](int i) { return hv::Vec3(xyz[3 * i], xyz[3 * i + 1], xyz[3 * i + 2]); };
  for (const auto& f : faces) v += p(f[0]).dot(p(f[1]).cross(p(f[2])));
  return std::abs(v) / 6.0;  // either orientation
}

const double kSpringKappa = 1.0;  // dyn/cm

struct VolumeHistory {
  double initial = 0, final = 0;
  double loss() const { return (initial - final) / initial; }
};

// Runs the sphere (frequency f) on an N^3 periodic unit box for t_end seconds with dt = 1e-3 s
// and measures the enclosed volume of the first and last .vtp frames.
VolumeHistory run_sphere(const std::string& dir, int N, int f, double t_end) {
  fs::create_directories(dir + "/sphere");
  const Icosphere ico = icosphere(f, 0.25, hv::Vec3(0.5, 0.5, 0.5));
  hv::Structure s;
  s.name = "sphere";
  s.vertices = ico.vertices;
  std::map<std::pair<int, int>, bool> edges;
  for (const auto& t : ico.faces)
    for (int e = 0; e < 3; ++e) {
      const int i = std::min(t[e], t[(e + 1) % 3]), j = std::max(t[e], t[(e + 1) % 3]);
      if (edges.emplace(std::make_pair(i, j), true).second) {
        hv::Spring sp;
        sp.i = i;
        sp.j = j;
        sp.kappa = kSpringKappa;  // zero rest length: the tension ~ kappa at every f
        s.springs.push_back(sp);
      }
    }
  hv::write_structure(dir + "/sphere", s);
  const long steps = std::lround(t_end / 1e-3);
  std::ofstream(dir + "/run.yaml")
      << "box: {lo_cm: [0, 0, 0], cells: [" << N << ", " << N << ", " << N << "], h_cm: " << 1.0 / N
      << "}\n"
         "faces:\n"
         "  x_lo: {kind: periodic}\n  x_hi: {kind: periodic}\n"
         "  y_lo: {kind: periodic}\n  y_hi: {kind: periodic}\n"
         "  z_lo: {kind: periodic}\n  z_hi: {kind: periodic}\n"
         "fluid: {rho_g_per_cm3: 1.0, mu_poise: 0.01}\n"
         "time: {dt_s: 1.0e-3, steps: "
      << steps << ", output_every_steps: " << steps
      << "}\n"
         "structures:\n  - {name: sphere, dir: sphere, kernel: IB_4}\n";
  const std::string out = dir + "/out";
  EXPECT_EQ(run(fsirun_exe() + " " + dir + "/run.yaml -o " + out + " > " + dir + "/log 2>&1"), 0)
      << slurp(dir + "/log");
  const auto frames = hv::metrics::read_pvd(out + "/lagrangian.pvd");
  EXPECT_EQ(frames.size(), 2u);
  VolumeHistory h;
  if (frames.size() < 2) return h;
  const hv::metrics::VtkXmlFile first(frames.front().file), last(frames.back().file);
  EXPECT_EQ(first.number_of_points(), long(ico.vertices.size()));
  h.initial = enclosed_volume(first.points(), ico.faces);
  h.final = enclosed_volume(last.points(), ico.faces);
  return h;
}

}  // namespace

TEST(FsirunCaseSphereVolume, BoxRunWritesMarkersAndVolumeLossShrinksWithResolution) {
  const std::string dir = temp_dir("sphere_volume");
  const double t_end = 0.6;
  // f = 8: 642 vertices, spacing about 0.035 cm (1.1 h on 32^3); f = 16: 2,562 (1.1 h on 64^3).
  const VolumeHistory c = run_sphere(dir + "/n32_f8", 32, 8, t_end);
  const VolumeHistory fine = run_sphere(dir + "/n64_f16", 64, 16, t_end);
  const VolumeHistory sparse = run_sphere(dir + "/n64_f8", 64, 8, t_end);
  const double v_exact = 4.0 / 3.0 * M_PI * std::pow(0.25, 3);
  EXPECT_NEAR(c.initial, v_exact, 0.02 * v_exact);  // the polyhedron inside the sphere
  std::printf(
      "volume lost in %.2f s: 32^3 spacing 1.1 h %.4f %%, 64^3 spacing 1.1 h %.4f %%, "
      "64^3 spacing 2.2 h %.4f %%\n",
      t_end, 100 * c.loss(), 100 * fine.loss(), 100 * sparse.loss());
  EXPECT_GT(c.loss(), 0.0);
  EXPECT_LT(c.loss(), 0.05);
  EXPECT_LT(fine.loss(), 0.75 * c.loss())
      << "refined with the grid, the loss must shrink (about as h)";
  EXPECT_GT(sparse.loss(), fine.loss()) << "markers sparse for the grid leak more";
  fs::remove_all(dir);
}
