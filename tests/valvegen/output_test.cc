// A complete valve directory at N = 96 (1.8d and the clamped 1.1d case): counts of
// valvegen-spec.md §8 (Octave N = 96: 5718 / 6150 leaflet-file vertices), every file read back
// through common/ with the same numbers, the .vtp loads in Debian's VTK, an exported STL
// re-imported through assimp has the same triangle count, geometry checks in the manifest.
#include <assimp/scene.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <assimp/Importer.hpp>
#include <cmath>
#include <filesystem>

#include "common/manifest.h"
#include "common/structure_io.h"
#include "tests/valvegen/run_exe.h"

namespace fs = std::filesystem;
using namespace hv::valvegen::testing;

namespace {

struct Expect {
  std::string file;
  long vertices;  // Octave N = 96 reference (spec §8)
  double free_edge_cm, uniform_strain;
  long split_links;  // Octave N = 96: 242 (1.8d) / 318 (1.1d) radial links per layer, x 3 layers
};

class ValveDirectory : public ::testing::TestWithParam<Expect> {};

TEST_P(ValveDirectory, CompleteAndReadsBack) {
  const Expect& e = GetParam();
  const std::string dir = scratch_dir("out");
  const std::string out = dir + "/valve";
  const ExeResult r = run_valvegen(
      source_root() + "/params/valves/" + e.file + " -o " + out + " --N 96 --export stl,ply,obj",
      dir + "/log.txt");
  ASSERT_EQ(r.rc, 0) << r.out;
  const hv::ValveManifest m = hv::read_manifest(out + "/valve.yaml");
  const int N = 96, jm = 96, km = 17;
  EXPECT_EQ(m.N, N);
  EXPECT_EQ(m.j_max, jm);
  EXPECT_EQ(m.k_max, km);
  EXPECT_EQ(m.layers, 3);
  EXPECT_EQ(m.n_vertices, e.vertices);
  EXPECT_EQ(m.ring_count, jm);
  EXPECT_EQ(m.name, "aortic_no_partition_96");
  EXPECT_EQ(m.scaffold_name, "aortic_no_partition_96_scaffold");
  EXPECT_EQ(m.provenance.at("parameter_sha256").size(), 64u);
  EXPECT_NEAR(m.b_circ, 57.456509400487398, 1e-12);

  const hv::Structure s = hv::read_structure(out, m.name);
  ASSERT_EQ(long(s.vertices.size()), e.vertices);
  // Split vertices: total = 3 j_max k_max + ring + split (§8).
  const long split = e.vertices - 3L * jm * km - jm;
  EXPECT_EQ(long(m.summary.at("split_links")), e.split_links);
  EXPECT_LE(e.split_links, split);  // a link cut into n pieces adds n - 1 >= 1 vertices
  // Ring: flat at z = 0, radius r; meter points are the ring vertices in order.
  ASSERT_EQ(s.instruments.points.size(), size_t(jm));
  for (int j = 0; j < jm; ++j) {
    EXPECT_EQ(s.instruments.points[j].vertex, m.ring_offset + j);
    EXPECT_EQ(s.instruments.points[j].node, j);
    const auto& x = s.vertices[m.ring_offset + j];
    EXPECT_NEAR(x.z(), 0.0, 1e-14);
    EXPECT_NEAR(std::hypot(x.x(), x.y()), 1.25, 1e-12);
  }
  // Spring functions: leaflet exponential 2/3, linear 0 (ring and cross-layer).
  long n_fn[4] = {0, 0, 0, 0}, n_cross = 0;
  for (const auto& sp : s.springs) {
    ASSERT_TRUE(sp.fn == 0 || sp.fn == 2 || sp.fn == 3);
    ++n_fn[sp.fn];
    if (sp.fn == 0 && std::abs(sp.rest - 0.022) < 1e-14) ++n_cross;
  }
  EXPECT_EQ(n_cross, 2L * jm * km);  // §6.2: 3264 at N = 96
  EXPECT_EQ(n_fn[0], 2L * jm * km + jm);
  // Layer offsets: copy 1 starts right after layer-0 block + its split vertices + ring.
  EXPECT_EQ(m.layer_offset[0], 0);
  EXPECT_GT(m.ring_offset, long(jm) * km);
  EXPECT_EQ(m.layer_offset[1], m.ring_offset + jm);
  // Layers are offset by 0.022 cm along the normal: |X_1 - X_0| = 0.022 at every grid point.
  for (int k = 0; k < km; ++k)
    for (int j = 0; j < jm; ++j)
      EXPECT_NEAR((s.vertices[m.vertex(1, j, k)] - s.vertices[m.vertex(0, j, k)]).norm(), 0.022,
                  1e-12);
  // The relaxed free edge: uniform strain (Octave N = 96), arc length from the written files.
  EXPECT_NEAR(m.summary.at("free_edge_relaxed_uniform_strain"), e.uniform_strain, 1e-5);
  EXPECT_NEAR(m.summary.at("check_free_edge_arc_length_leaflet0_cm"), e.free_edge_cm, 1e-4);
  EXPECT_NEAR(m.summary.at("check_free_edge_arc_length_leaflet1_cm"), e.free_edge_cm, 1e-4);
  EXPECT_LT(m.summary.at("loaded_residual_dyn"), 1e-3);
  EXPECT_LT(m.summary.at("relaxed_residual_dyn"), 1e-3);
  // Every bc point of layer 0 (annulus + commissure columns) and the ring are targets.
  const hv::Structure sc = hv::read_structure(out, m.scaffold_name);
  EXPECT_EQ(sc.targets.size(), sc.vertices.size());
  EXPECT_GT(sc.vertices.size(), 0u);

  // .vtp through Debian's VTK: number of points and cells.
  const std::string vtp = out + "/" + m.name + ".vtp";
  const std::string py =
      std::string(std::getenv("HV_PYTHON") ? std::getenv("HV_PYTHON") : "/usr/bin/python3") +
      " -c \"import vtk; r = vtk.vtkXMLPolyDataReader(); r.SetFileName('" + vtp +
      "'); r.Update(); o = r.GetOutput(); "
      "print(o.GetNumberOfPoints(), o.GetNumberOfCells(), "
      "o.GetPointData().GetArray('tension_circ_dyn').GetNumberOfTuples())\" > " +
      dir + "/vtk.txt 2>&1";
  ASSERT_EQ(std::system(py.c_str()), 0);
  std::ifstream vin(dir + "/vtk.txt");
  long pts = 0, cells = 0, tuples = 0;
  vin >> pts >> cells >> tuples;
  EXPECT_EQ(pts, 3L * jm * km);
  EXPECT_EQ(cells, 3L * jm * (km - 1));
  EXPECT_EQ(tuples, pts);

  // STL (binary) re-imported through assimp: same triangle count (2 per grid cell).
  Assimp::Importer imp;
  const aiScene* sc_stl = imp.ReadFile(out + "/" + m.name + ".stl", 0);
  ASSERT_NE(sc_stl, nullptr) << imp.GetErrorString();
  long tris = 0;
  for (unsigned i = 0; i < sc_stl->mNumMeshes; ++i) tris += sc_stl->mMeshes[i]->mNumFaces;
  EXPECT_EQ(tris, 2L * 3 * jm * (km - 1));
  EXPECT_TRUE(fs::exists(out + "/" + m.name + ".ply"));
  EXPECT_TRUE(fs::exists(out + "/" + m.name + ".obj"));
  fs::remove_all(dir);
}

INSTANTIATE_TEST_SUITE_P(
    N96, ValveDirectory,
    ::testing::Values(Expect{"bicuspid_1.8d.yaml", 5718, 4.5468, 0.00952, 3 * 242},
                      Expect{"bicuspid_1.1d.yaml", 6150, 2.8608, 0.03465, 3 * 318}),
    [](const auto& info) { return info.index == 0 ? std::string("c1_8d") : std::string("c1_1d"); });

}  // namespace

namespace {
// A YAML rigid transform moves every vertex by x -> R x + t and is recorded as the manifest's
// annulus frame; the geometry checks (computed in the local frame) do not change.
TEST(ValvegenPlacement, RigidTransformAppliedAndRecorded) {
  const std::string dir = scratch_dir("place");
  std::ifstream in(source_root() + "/params/valves/bicuspid_1.8d.yaml");
  std::stringstream ss;
  ss << in.rdbuf();
  std::string text = ss.str();
  text.replace(text.find("solver:\n"), 8,
               "placement:\n  translation_cm: [1.0, -2.0, 3.0]\n  rotation_axis: [0, 0, 1]\n  "
               "rotation_deg: 90\nsolver:\n");
  write_text(dir + "/placed.yaml", text);
  const std::string a = dir + "/local", b = dir + "/placed";
  ASSERT_EQ(run_valvegen(source_root() + "/params/valves/bicuspid_1.8d.yaml -o " + a + " --N 96",
                         dir + "/l1")
                .rc,
            0);
  ASSERT_EQ(run_valvegen(dir + "/placed.yaml -o " + b + " --N 96", dir + "/l2").rc, 0);
  const hv::ValveManifest ma = hv::read_manifest(a + "/valve.yaml"),
                          mb = hv::read_manifest(b + "/valve.yaml");
  EXPECT_NEAR((mb.frame.centre - Eigen::Vector3d(1, -2, 3)).norm(), 0.0, 1e-14);
  EXPECT_NEAR((mb.frame.normal - Eigen::Vector3d(0, 0, 1)).norm(), 0.0, 1e-14);
  EXPECT_NEAR((mb.frame.reference - Eigen::Vector3d(0, 1, 0)).norm(), 0.0, 1e-14);  // Rz(90) e_x
  const auto va = hv::read_vertex_file(a + "/" + ma.name + ".vertex");
  const auto vb = hv::read_vertex_file(b + "/" + mb.name + ".vertex");
  ASSERT_EQ(va.size(), vb.size());
  double worst = 0;
  for (size_t i = 0; i < va.size(); ++i) {
    const Eigen::Vector3d x(-va[i].y() + 1.0, va[i].x() - 2.0, va[i].z() + 3.0);
    worst = std::max(worst, (x - vb[i]).norm());
  }
  EXPECT_LT(worst, 1e-12);  // %.14f in the files
  for (const char* k :
       {"check_free_edge_arc_length_leaflet0_cm", "check_geometric_height_centre_fibre_leaflet0_cm",
        "check_lowest_leaflet_point_above_annulus_plane_cm"})
    EXPECT_NEAR(ma.summary.at(k), mb.summary.at(k), 1e-11) << k;
  fs::remove_all(dir);
}
}  // namespace
