// Vessel: openings from rings on box faces, the flood-fill mask of a straight pipe against
// its radius, wall targets, and loading a vessel.yaml (mm surface) with bad-input paths.
#include "fsirun/aortic/vessel.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "common/errors.h"
#include "common/params.h"
#include "common/structure_io.h"
#include "common/units.h"
#include "fsirun/aortic/side_of_mesh_mask.h"

namespace hv::fsi::aortic {
namespace {

namespace fs = std::filesystem;
using units::kPi;

// A pipe of radius R along z from z0 to z1 about (cx, cy), n_t points per ring, outward.
TriangleMesh pipe(double R, double cx, double cy, double z0, double z1, int n_t, int n_z) {
  TriangleMesh m;
  for (int i = 0; i <= n_z; ++i)
    for (int j = 0; j < n_t; ++j) {
      const double th = 2 * kPi * j / n_t;
      m.vertices.emplace_back(cx + R * std::cos(th), cy + R * std::sin(th),
                              z0 + (z1 - z0) * i / n_z);
    }
  auto v = [n_t](int i, int j) { return i * n_t + (j % n_t); };
  for (int i = 0; i < n_z; ++i)
    for (int j = 0; j < n_t; ++j) {
      m.triangles.push_back({v(i, j), v(i, j + 1), v(i + 1, j)});
      m.triangles.push_back({v(i, j + 1), v(i + 1, j + 1), v(i + 1, j)});
    }
  return m;
}

std::vector<Vector3d> ring(const TriangleMesh& m, int n_t, int row) {
  return {m.vertices.begin() + row * n_t, m.vertices.begin() + (row + 1) * n_t};
}

MacGrid box(std::array<int, 3> n, std::array<double, 3> lo, double h) {
  MacGrid g;
  g.n = n;
  g.lo = lo;
  g.h = h;
  return g;
}

TEST(Vessel, RingOpeningOnBoxFaces) {
  const MacGrid g = box({32, 32, 64}, {-1.6, -1.6, 0.0}, 0.1);
  const auto m = pipe(1.0, 0.2, -0.1, 0.0, 6.4, 64, 64);
  const auto top = ring_opening(ring(m, 64, 64), g, "top.vertex");
  EXPECT_EQ(top.axis, 2);
  EXPECT_EQ(top.side, 1);
  EXPECT_NEAR(top.offset_cm, 0.0, 1e-12);
  EXPECT_TRUE(top.contains(0.2, -0.1));  // (x, y) on a z face
  EXPECT_FALSE(top.contains(1.3, -0.1));
  EXPECT_NEAR(top.area_cm2, 0.5 * 64 * std::sin(2 * kPi / 64), 1e-12);  // inscribed 64-gon
  const auto bottom = ring_opening(ring(m, 64, 0), g, "bottom.vertex");
  EXPECT_EQ(bottom.side, 0);
  // a ring on an x face gives (y, z) polygons
  std::vector<Vector3d> rx;
  for (int j = 0; j < 16; ++j)
    rx.emplace_back(1.6 - 0.05, 0.5 * std::cos(2 * kPi * j / 16),
                    3 + 0.5 * std::sin(2 * kPi * j / 16));
  const auto side = ring_opening(rx, g, "x.vertex");
  EXPECT_EQ(side.axis, 0);
  EXPECT_EQ(side.side, 1);
  EXPECT_TRUE(side.contains(0.0, 3.0));
  // a ring half-way up the box is refused, naming its file
  try {
    ring_opening(ring(m, 64, 32), g, "middle.vertex");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("middle.vertex"), std::string::npos);
  }
  auto tilted = ring(m, 64, 64);
  tilted[3].z() += 0.05;
  EXPECT_THROW(ring_opening(tilted, g, "tilted.vertex"), InputError);
}

// The flood fill of a straight pipe: every cell with its centre more than 2h inside the
// wall is lumen, every cell more than 2h outside is damped (the 2x2x2 shell is <= 2h thick).
TEST(Vessel, FloodFillMaskOfAPipe) {
  const double h = 0.1, R = 1.0;
  const MacGrid g = box({32, 32, 64}, {-1.6, -1.6, 0.0}, h);
  const auto m = pipe(R, 0.05, 0.0, 0.0, 6.4, 48, 32);  // coarse mesh: 13 mm edges in z
  const auto t0 = std::chrono::steady_clock::now();
  const auto mask = flood_fill_mask(m, Vector3d(0.05, 0.0, 6.4), g);
  const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const auto lumen = lumen_cells(mask, g);
  long inside = 0, wrong = 0;
  for (int k = 0; k < g.n[2]; ++k)
    for (int j = 0; j < g.n[1]; ++j)
      for (int i = 0; i < g.n[0]; ++i) {
        const auto c = g.cell_centre(i, j, k);
        const double r = std::hypot(c.x() - 0.05, c.y());
        const bool in = lumen[g.cell_index(i, j, k)];
        inside += in;
        if ((r < R - 2 * h && !in) || (r > R + 2 * h && in)) ++wrong;
      }
  EXPECT_EQ(wrong, 0);
  const double v_lumen = inside * h * h * h, v_pipe = kPi * R * R * 6.4;
  std::printf("pipe R=1 h=0.1: lumen %.3f cm^3 vs pi R^2 L %.3f cm^3 (ratio %.3f); mask %.3f s\n",
              v_lumen, v_pipe, v_lumen / v_pipe, secs);
  EXPECT_GT(v_lumen, kPi * (R - 2 * h) * (R - 2 * h) * 6.4);
  EXPECT_LT(v_lumen, v_pipe);
  // face DOFs: outside_at on positions; off-lattice positions count as outside
  EXPECT_FALSE(mask.outside_at(Vector3d(0.05, 0, 3.2)));
  EXPECT_TRUE(mask.outside_at(Vector3d(1.5, 1.5, 3.2)));
  EXPECT_TRUE(mask.outside_at(Vector3d(0, 0, -1)));
  // a seed on the wall shell is refused
  EXPECT_THROW(flood_fill_mask(m, Vector3d(1.05, 0.0, 3.2), g), InputError);
}

// CGAL side-of-mesh on the capped pipe: a node is inside iff it is inside the prism (no
// marked shell); an open surface is refused.
TEST(Vessel, SideOfMeshMaskOfACappedPipe) {
  const double h = 0.1, R = 1.0;
  const int nt = 48;
  const MacGrid g = box({32, 32, 64}, {-1.6, -1.6, 0.0}, h);
  TriangleMesh m = pipe(R, 0.05, 0.0, -0.2, 6.6, nt, 32);
  const int rows = 33, c0 = int(m.vertices.size());
  m.vertices.emplace_back(0.05, 0.0, -0.2);
  m.vertices.emplace_back(0.05, 0.0, 6.6);
  for (int j = 0; j < nt; ++j) {
    m.triangles.push_back({c0, (j + 1) % nt, j});
    m.triangles.push_back({c0 + 1, (rows - 1) * nt + j, (rows - 1) * nt + (j + 1) % nt});
  }
  const auto t0 = std::chrono::steady_clock::now();
  const auto mask = side_of_mesh_mask(m, g, "capped.stl");
  const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const double r_in = R * std::cos(kPi / nt);  // inscribed radius of the 48-gon
  long wrong = 0, inside = 0;
  for (int k = 0; k < mask.n[2]; ++k)
    for (int j = 0; j < mask.n[1]; ++j)
      for (int i = 0; i < mask.n[0]; ++i) {
        const double x = -1.6 + i * mask.dx, y = -1.6 + j * mask.dx;
        const double r = std::hypot(x - 0.05, y);
        const bool out = mask.outside[mask.index(i, j, k)];
        inside += !out;
        if ((r < r_in - 1e-9 && out) || (r > R + 1e-9 && !out)) ++wrong;
      }
  EXPECT_EQ(wrong, 0);
  std::printf("side_of_mesh on the %dx%dx%d lattice: %.3f s, %ld inside nodes\n", mask.n[0],
              mask.n[1], mask.n[2], secs, inside);
  // Every face DOF and cell centre gets the side of the surface it lies on itself: a lookup
  // that took a neighbouring node (the flood fill's floor) would shift the lumen by up to h
  // and damp DOFs inside the pipe on its lower sides.
  long dof_wrong = 0, dof_inside_pipe = 0;
  auto check = [&](const Eigen::Vector3d& x) {
    if (x.z() < 0.3 || x.z() > 6.1) return;  // away from the caps
    const double r = std::hypot(x.x() - 0.05, x.y());
    const bool out = mask.outside_at(x);
    dof_inside_pipe += r < r_in - 1e-9;
    if ((r < r_in - 1e-9 && out) || (r > R + 1e-9 && !out)) ++dof_wrong;
  };
  for (int d = 0; d < 3; ++d) {
    const auto m3 = g.face_dims(d);
    for (int k = 0; k < m3[2]; ++k)
      for (int j = 0; j < m3[1]; ++j)
        for (int i = 0; i < m3[0]; ++i) check(g.face_position(d, i, j, k));
  }
  for (int k = 0; k < g.n[2]; ++k)
    for (int j = 0; j < g.n[1]; ++j)
      for (int i = 0; i < g.n[0]; ++i) check(g.cell_centre(i, j, k));
  EXPECT_GT(dof_inside_pipe, 0);
  EXPECT_EQ(dof_wrong, 0);
  EXPECT_THROW(side_of_mesh_mask(pipe(R, 0.05, 0.0, 0.0, 6.4, nt, 32), g, "open.stl"), InputError);
}

TEST(Vessel, WallTargetsLayeredOutward) {
  const auto m = pipe(1.0, 0.0, 0.0, 0.0, 2.0, 64, 20);
  VesselParams p;
  p.target_layers = 3;
  p.target_layer_spacing_cm = 0.025;
  const auto s = wall_targets(m, p, "aorta");
  ASSERT_EQ(s.vertices.size(), 3 * m.vertices.size());
  ASSERT_EQ(s.targets.size(), s.vertices.size());
  EXPECT_DOUBLE_EQ(s.targets[5].kappa, 116459.09);
  // interior rows (away from the open ends): layer l at radius 1 + 0.025 l
  for (int layer = 0; layer < 3; ++layer) {
    const auto& x = s.vertices[layer * m.vertices.size() + 10 * 64 + 7];
    EXPECT_NEAR(std::hypot(x.x(), x.y()), 1.0 + 0.025 * layer, 1e-12);
  }
}

struct TempDir {
  fs::path p;
  TempDir() : p(fs::temp_directory_path() / ("hv_vessel" + std::to_string(::getpid()))) {
    fs::remove_all(p);
    fs::create_directories(p);
  }
  ~TempDir() { fs::remove_all(p); }
};

TEST(Vessel, LoadFromManifestInMillimetres) {
  TempDir d;
  const MacGrid g = box({32, 32, 64}, {-1.6, -1.6, 0.0}, 0.1);
  auto mm = pipe(10.0, 0.5, 0.0, 0.0, 64.0, 96, 128);  // mm
  write_stl((d.p / "pipe.stl").string(), mm);
  auto cm = pipe(1.0, 0.05, 0.0, 0.0, 6.4, 96, 128);
  write_vertex_file((d.p / "in.vertex").string(), ring(cm, 96, 0));
  write_vertex_file((d.p / "out.vertex").string(), ring(cm, 96, 128));
  const std::string manifest = (d.p / "vessel.yaml").string();
  std::ofstream(manifest)
      << "format_version: 1\nunits: mm\nsurface: pipe.stl\ninlet_ring: in.vertex\n"
         "outlet_ring: out.vertex\ninlet_face: -z\noutlet_face: +z\n"
         "lvot_plane: {origin_cm: [0.05, 0, 0.5], normal: [0, 0, 1]}\n"
         "stj_plane: {origin_cm: [0.05, 0, 2.5], normal: [0, 0, 2]}\n";
  const std::string run = (d.p / "run.yaml").string();
  std::ofstream(run)
      << "vessel:\n  manifest: vessel.yaml\n  wall: targets\n  targets: {layers: 2}\n";
  auto root = hv::ParamMap::load_file(run);
  auto vm = root.map("vessel");
  const auto p = VesselParams::from_params(vm);
  vm.done();
  root.done();
  EXPECT_EQ(p.manifest, manifest);
  EXPECT_EQ(p.target_layers, 2);
  const Vessel v = load_vessel(p, g);
  double rmax = 0;
  for (const auto& x : v.wall.vertices) rmax = std::max(rmax, std::hypot(x.x() - 0.05, x.y()));
  EXPECT_NEAR(rmax, 1.0, 1e-6);  // mm -> cm (float32 STL)
  EXPECT_EQ(v.inlet.side, 0);
  EXPECT_EQ(v.outlet.side, 1);
  EXPECT_NEAR(v.manifest.stj_plane.normal.z(), 1.0, 1e-12);
  EXPECT_GT(v.mask.count_outside(), 0);
  EXPECT_FALSE(v.mask.outside_at(Vector3d(0.05, 0, 3.0)));
  std::printf("mask on 32x32x64: %.3f s\n", v.mask_seconds);

  // bad inputs name the file: an unknown key, a missing ring, a bad choice
  std::ofstream(run) << "vessel:\n  manifest: vessel.yaml\n  mask: cgal_maybe\n";
  auto r2 = hv::ParamMap::load_file(run);
  auto vm2 = r2.map("vessel");
  try {
    VesselParams::from_params(vm2);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("run.yaml:3"), std::string::npos) << e.what();
  }
  std::ofstream(manifest, std::ios::app) << "colour: red\n";
  EXPECT_THROW(read_vessel_manifest(manifest), InputError);
  fs::remove(d.p / "in.vertex");
  std::ofstream(manifest)
      << "format_version: 1\nunits: mm\nsurface: pipe.stl\ninlet_ring: in.vertex\n"
         "outlet_ring: out.vertex\n"
         "lvot_plane: {origin_cm: [0, 0, 0.5], normal: [0, 0, 1]}\n"
         "stj_plane: {origin_cm: [0, 0, 2.5], normal: [0, 0, 1]}\n";
  EXPECT_THROW(load_vessel(p, g), InputError);
}

}  // namespace
}  // namespace hv::fsi::aortic
