// fsirun RUN.yaml --export-ibamr DIR (fsirun/run/ibamr_export.h), run as a process on an aortic
// case with the bent vessel (aortagen, inlet on +x, outlet on +z as main_aorta.cpp wants them) in a
// 48 x 24 x 64 box at h = 2 mm, a small synthetic valve and scaffold written here, and values
// away from the reference's defaults. IBAMR is not installed here, so the deck is read back
// with a small reader of SAMRAI's input syntax (key = value lines, Name { ... } blocks, //
// comments, bare names as references to earlier keys) and checked key by key: every key the
// driver and the IBAMR classes it builds read, each value equal to the run file's; the files
// the deck names exist, the structures placed as fsirun places them, the rest copied unchanged.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "common/manifest.h"
#include "common/structure_io.h"
#include "tests/fsirun_case/case_fixture.h"

namespace {

using namespace hv_case_test;

// SAMRAI input, the subset the deck uses: entries one per line.
struct Deck {
  std::map<std::string, std::string> v;  // "Block.sub.key" -> value text, references resolved
  bool has(const std::string& k) const { return v.count(k) > 0; }
  std::string str(const std::string& k) const {
    auto it = v.find(k);
    return it == v.end() ? std::string("<missing " + k + ">") : it->second;
  }
  double num(const std::string& k) const {
    const std::string t = str(k);
    EXPECT_TRUE(has(k)) << k << " missing";
    return has(k) ? std::stod(t) : std::nan("");
  }
};

std::string trim(std::string s) {
  const auto a = s.find_first_not_of(" \t"), b = s.find_last_not_of(" \t");
  return a == std::string::npos ? "" : s.substr(a, b - a + 1);
}

Deck read_deck(const std::string& path) {
  Deck d;
  std::ifstream f(path);
  std::string line;
  std::vector<std::string> scope;
  while (std::getline(f, line)) {
    bool in_str = false;
    for (size_t i = 0; i + 1 < line.size(); ++i) {
      if (line[i] == '"') in_str = !in_str;
      if (!in_str && line[i] == '/' && line[i + 1] == '/') {
        line.resize(i);
        break;
      }
    }
    line = trim(line);
    if (line.empty()) continue;
    if (line == "}") {
      scope.pop_back();
      continue;
    }
    std::string prefix;
    for (const auto& s : scope) prefix += s + ".";
    if (line.back() == '{') {
      scope.push_back(trim(line.substr(0, line.size() - 1)));
      continue;
    }
    const auto eq = line.find('=');
    if (eq == std::string::npos) {
      ADD_FAILURE() << path << ": not an entry: " << line;
      continue;
    }
    const std::string key = trim(line.substr(0, eq));
    // A value is a comma-separated list (commas inside "", () and [] do not separate); an item
    // that is a bare name refers to a key defined before.
    std::vector<std::string> items(1);
    int depth = 0;
    bool quote = false;
    for (char ch : line.substr(eq + 1)) {
      if (ch == '"') quote = !quote;
      if (!quote && (ch == '(' || ch == '[')) ++depth;
      if (!quote && (ch == ')' || ch == ']')) --depth;
      if (ch == ',' && !quote && depth == 0) {
        items.emplace_back();
        continue;
      }
      items.back() += ch;
    }
    std::string val;
    for (auto& it : items) {
      it = trim(it);
      if (!it.empty() && (std::isalpha(static_cast<unsigned char>(it[0])) || it[0] == '_') &&
          it != "TRUE" && it != "FALSE") {
        EXPECT_TRUE(d.has(it)) << path << ": " << key << " refers to " << it
                               << ", defined nowhere before";
        it = d.str(it);
      }
      val += (val.empty() ? "" : ", ") + it;
    }
    d.v[prefix + key] = val;
  }
  EXPECT_TRUE(scope.empty()) << path << ": unbalanced { }";
  return d;
}

std::string q(const std::string& s) { return "\"" + s + "\""; }

// The vessels, made once per test binary and removed at its end.
std::string temp_dir_root() {
  static const std::string root = temp_dir("ibamr_vessels");
  return root;
}
class RemoveVessels : public ::testing::Environment {
 public:
  void TearDown() override { fs::remove_all(temp_dir_root()); }
};
const auto* const kRemoveVessels = ::testing::AddGlobalTestEnvironment(new RemoveVessels);

// The valve: ring 0 (the annulus, 16 points, radius 1 cm, targets, the .inst meter) and ring 1
// (radius 0.7 cm, 0.4 cm up the axis) joined by radial fn-3 springs, fn-2 springs around
// ring 1, fn-0 around ring 0; the scaffold: 8 target points at radius 1.1 cm.
void write_valve(const std::string& dir, double b_circ) {
  hv::Structure v;
  v.name = "synthetic_valve";
  const double pi = std::acos(-1.0);
  for (int ring = 0; ring < 2; ++ring)
    for (int j = 0; j < 16; ++j) {
      const double a = 2 * pi * j / 16, r = ring ? 0.7 : 1.0;
      v.vertices.push_back({r * std::cos(a), r * std::sin(a), 0.4 * ring});
    }
  for (int j = 0; j < 16; ++j) {
    const int n = (j + 1) % 16;
    v.springs.push_back(
        {std::min(j, n), std::max(j, n), 250.0, (v.vertices[j] - v.vertices[n]).norm(), 0, {}, ""});
    v.springs.push_back({std::min(16 + j, 16 + n),
                         std::max(16 + j, 16 + n),
                         900.0,
                         0.9 * (v.vertices[16 + j] - v.vertices[16 + n]).norm(),
                         2,
                         {},
                         ""});
    v.springs.push_back(
        {j, 16 + j, 400.0, 0.8 * (v.vertices[j] - v.vertices[16 + j]).norm(), 3, {}, ""});
    v.targets.push_back({j, 58229.54577, 0.0});
    v.instruments.points.push_back({j, 0, j});
  }
  v.instruments.meter_names = {"meter_0"};
  hv::write_structure(dir, v);
  hv::Structure s;
  s.name = "synthetic_valve_scaffold";
  for (int j = 0; j < 8; ++j) {
    const double a = 2 * pi * j / 8;
    s.vertices.push_back({1.1 * std::cos(a), 1.1 * std::sin(a), 0.2});
    s.targets.push_back({j, 58229.54577, 0.0});
    if (j)
      s.springs.push_back({j - 1, j, 120.0, (s.vertices[j] - s.vertices[j - 1]).norm(), 0, {}, ""});
  }
  hv::write_structure(dir, s);
  hv::ValveManifest m;
  m.name = v.name;
  m.scaffold_name = s.name;
  m.N = 16;
  m.j_max = 16;
  m.k_max = 2;
  m.layers = 1;
  m.layer_offset = {0};
  m.ring_offset = 0;
  m.ring_count = 16;
  m.n_vertices = 32;
  m.frame.centre = Eigen::Vector3d::Zero();
  m.frame.normal = Eigen::Vector3d::UnitZ();
  m.frame.reference = Eigen::Vector3d::UnitX();
  m.annulus_diameter_cm = 2.0;
  m.b_circ = b_circ;
  m.b_rad = 22.397200094241359;
  hv::write_manifest(dir + "/valve.yaml", m);
}

// The vessel once per test binary; the run file with values away from the defaults. The bent
// vessel's rings lie on x_hi and z_hi (main_aorta.cpp's faces), the straight one's on z_lo and
// z_hi (the 16 x 16 x 32 box of the case tests, no valve).
std::string write_run(const std::string& dir, const std::string& extra_windkessel = "",
                      double b_circ = 57.456509400487398, const std::string& vessel = "bent") {
  const bool bent = vessel == "bent";
  const std::string vdir = temp_dir_root() + "/" + vessel;
  if (!fs::exists(vdir + "/vessel.yaml")) {
    const std::string params = bent ? "idealized_bent.yaml" : "idealized_straight.yaml";
    const std::string cmd = env("HV_BINARY_ROOT") + "/tools/aortagen/aortagen " + source_root() +
                            "/params/vessels/" + params + " --spacing-cm 0.2 -o " + vdir + " > " +
                            vdir + ".log 2>&1";
    EXPECT_EQ(run(cmd), 0) << cmd;
  }
  fs::create_directories(dir);
  const std::string inlet =
      "{kind: mixed, openings: [{name: inlet, pressure_mmHg: 0, ring_file: " + vdir +
      "/aorta_inlet.vertex}]}";
  const std::string outlet =
      "{kind: mixed, openings: [{name: outlet, pressure_mmHg: 0, ring_file: " + vdir +
      "/aorta_outlet.vertex}]}";
  std::ostringstream y;
  y << (bent ? "box: {lo_cm: [0, 0, 0], cells: [48, 24, 64], h_cm: 0.2}\n"
             : "box: {lo_cm: [0, 0, 0], cells: [16, 16, 32], h_cm: 0.4}\n")
    << "faces:\n"
       "  x_lo: {kind: traction, pressure_mmHg: 0}\n"
    << "  x_hi: " << (bent ? inlet : "{kind: velocity, normal_velocity_cm_per_s: 0}") << "\n"
    << "  y_lo: {kind: traction, pressure_mmHg: 0}\n"
       "  y_hi: {kind: velocity, normal_velocity_cm_per_s: 0}\n"
    << "  z_lo: " << (bent ? "{kind: traction, pressure_mmHg: 0}" : inlet) << "\n"
    << "  z_hi: " << outlet << "\n"
    << "fluid: {rho_g_per_cm3: 1.06, mu_poise: 0.035, convection: upwind_biased3}\n"
       "time: {dt_s: 2.5e-5, steps: 1234, output_every_steps: 37}\n"
       "lagrangian_every_steps: 37\n"
       "checkpoint: {interval_steps: 400, keep: 2}\n"
       "guards: {cfl_max: 0.45}\n";
  if (bent) {
    write_valve(dir + "/valve", b_circ);
    y << "structures:\n"
         "  - {name: synthetic_valve, dir: valve, manifest: valve/valve.yaml, kernel: IB_5}\n"
         "  - {name: synthetic_valve_scaffold, dir: valve, kernel: IB_5, enable_springs: false}\n"
         "valve: {dir: valve, rotation_deg: 30}\n";
  }
  y << "circulation:\n"
       "  cycle_s: 0.8\n"
       "  lv_pressure: {source: reference}\n"
       "  windkessel: {R_p_cgs: 91.25, C_cgs: 0.0015, R_d_cgs: 1250.5, P_wk0_mmHg: 88"
    << extra_windkessel << "}\n"
    << "vessel: {manifest: " << vdir
    << "/vessel.yaml, wall: damping, targets: {layers: 2, layer_spacing_cm: 0.1}}\n";
  const std::string path = dir + "/run.yaml";
  std::ofstream(path) << y.str();
  return path;
}

std::string export_cmd(const std::string& run_yaml, const std::string& out,
                       const std::string& flags = "") {
  return fsirun_exe() + " " + run_yaml + " --export-ibamr " + out + " " + flags + " > " + out +
         ".log 2>&1";
}

TEST(IbamrExport, DeckHoldsEveryKeyTheDriverReadsWithTheRunFilesValues) {
  const std::string dir = temp_dir("ibamr_deck");
  const std::string run_yaml = write_run(dir);
  const std::string out = dir + "/ibamr";
  ASSERT_EQ(run(export_cmd(run_yaml, out)), 0) << slurp(out + ".log");
  const Deck d = read_deck(out + "/input_aortic");

  // main_aorta.cpp's top-level keys (USE_CIRC_MODEL_AORTA) and CirculationModel_aorta's.
  EXPECT_EQ(d.num("DT"), 2.5e-5);
  EXPECT_EQ(d.num("CYCLE_DURATION"), 0.8);
  EXPECT_EQ(d.num("R_proximal"), 91.25);
  EXPECT_EQ(d.num("C"), 0.0015);
  EXPECT_EQ(d.num("R_distal"), 1250.5);
  EXPECT_EQ(d.num("P_aorta_0_MMHG"), 88.0);
  EXPECT_EQ(d.str("FOURIER_COEFFS_FILENAME_VENTRICLE"), q("fourier_coeffs_ventricle.txt"));
  EXPECT_EQ(d.str("BOUNDARY_FILENAME_VENTRICLE"), q("lvot_bdry.vertex"));
  EXPECT_EQ(d.str("BOUNDARY_FILENAME_AORTA"), q("aorta_bdry.vertex"));
  EXPECT_EQ(d.str("VESSEL_FILENAME"), q("vessel_wall.vertex"));
  EXPECT_EQ(d.str("MAX_RESTART_TO_WRITE"), "20");

  // INSStaggeredHierarchyIntegrator and IBHierarchyIntegrator.
  const double end = 1234 * 2.5e-5;
  for (const std::string b : {"INSStaggeredHierarchyIntegrator", "IBHierarchyIntegrator"}) {
    EXPECT_EQ(d.num(b + ".start_time"), 0.0) << b;
    EXPECT_EQ(d.num(b + ".end_time"), end) << b;
    EXPECT_EQ(d.num(b + ".dt_max"), 2.5e-5) << b;
    EXPECT_EQ(d.num(b + ".grow_dt"), 2.0) << b;
    EXPECT_EQ(d.str(b + ".tag_buffer"), "2") << b;
    EXPECT_EQ(d.str(b + ".enable_logging"), "TRUE") << b;
  }
  const std::string ins = "INSStaggeredHierarchyIntegrator.";
  EXPECT_EQ(d.num(ins + "mu"), 0.035);
  EXPECT_EQ(d.num(ins + "rho"), 1.06);
  EXPECT_EQ(d.num(ins + "cfl"), 0.45);
  EXPECT_EQ(d.str(ins + "convective_time_stepping_type"), q("ADAMS_BASHFORTH"));
  EXPECT_EQ(d.str(ins + "convective_op_type"), q("PPM"));
  EXPECT_EQ(d.str(ins + "convective_difference_form"), q("ADVECTIVE"));
  EXPECT_EQ(d.str(ins + "normalize_pressure"), "FALSE");
  for (const char* k : {"using_vorticity_tagging", "vorticity_abs_thresh", "output_U", "output_P",
                        "output_F", "output_Omega", "output_Div_U"})
    EXPECT_TRUE(d.has(ins + k)) << k;
  EXPECT_EQ(d.str("IBHierarchyIntegrator.num_cycles"), "1");
  EXPECT_EQ(d.str("IBHierarchyIntegrator.error_on_dt_change"), "TRUE");
  EXPECT_EQ(d.num("IBHierarchyIntegrator.regrid_cfl_interval"), 0.5);
  EXPECT_EQ(d.str("IBMethod.delta_fcn"), q("IB_5"));

  // Main (solver type and AppInitializer's dump settings).
  EXPECT_EQ(d.str("Main.solver_type"), q("STAGGERED"));
  EXPECT_EQ(d.str("Main.viz_dump_interval"), "37");
  EXPECT_EQ(d.str("Main.restart_dump_interval"), "400");
  for (const char* k : {"log_file_name", "log_all_nodes", "viz_writer", "viz_dump_dirname",
                        "visit_number_procs_per_file", "restart_dump_dirname", "data_dump_interval",
                        "data_dump_dirname", "timer_dump_interval"})
    EXPECT_TRUE(d.has(std::string("Main.") + k)) << k;

  // The grid: the run file's box.
  EXPECT_EQ(d.str("CartesianGeometry.domain_boxes"), "[ (0,0,0) , (47,23,63) ]");
  EXPECT_EQ(d.str("NX"), "48");
  EXPECT_EQ(d.str("NY"), "24");
  EXPECT_EQ(d.str("NZ"), "64");
  EXPECT_EQ(d.num("DX"), 0.2);
  std::istringstream lo(d.str("CartesianGeometry.x_lo")), up(d.str("CartesianGeometry.x_up"));
  std::string a, b, c;
  std::getline(lo, a, ',');
  std::getline(lo, b, ',');
  std::getline(lo, c);
  EXPECT_EQ(std::stod(a), 0.0);
  EXPECT_EQ(std::stod(b), 0.0);
  EXPECT_EQ(std::stod(c), 0.0);
  std::getline(up, a, ',');
  std::getline(up, b, ',');
  std::getline(up, c);
  EXPECT_EQ(std::stod(a), 48 * 0.2);
  EXPECT_EQ(std::stod(b), 24 * 0.2);
  EXPECT_EQ(std::stod(c), 64 * 0.2);
  EXPECT_EQ(d.str("CartesianGeometry.periodic_dimension"), "0, 0, 0");
  EXPECT_EQ(d.str("GriddingAlgorithm.max_levels"), "1");
  for (const char* k :
       {"GriddingAlgorithm.largest_patch_size.level_0",
        "GriddingAlgorithm.smallest_patch_size.level_0", "StandardTagAndInitialize.tagging_method",
        "LoadBalancer.bin_pack_method", "VelocityInitialConditions.function_0",
        "VelocityInitialConditions.function_1", "VelocityInitialConditions.function_2",
        "PressureInitialConditions.function"})
    EXPECT_TRUE(d.has(k)) << k;

  // IBStandardInitializer: the structures, each a sub-database on level 0; the switches.
  EXPECT_EQ(d.str("IBStandardInitializer.max_levels"), "1");
  EXPECT_EQ(d.str("IBStandardInitializer.structure_names"),
            q("synthetic_valve") + ", " + q("synthetic_valve_scaffold") + ", " + q("vessel_wall"));
  for (const char* s : {"synthetic_valve", "synthetic_valve_scaffold", "vessel_wall"}) {
    EXPECT_EQ(d.str(std::string("IBStandardInitializer.") + s + ".level_number"), "0") << s;
    EXPECT_TRUE(fs::exists(out + "/" + s + ".vertex")) << s;
  }
  EXPECT_EQ(d.str("IBStandardInitializer.synthetic_valve_scaffold.enable_springs"), "FALSE");
  EXPECT_FALSE(d.has("IBStandardInitializer.synthetic_valve.enable_springs"));

  // The header lists what differs from the fsirun run (here: the damping wall).
  const std::string text = slurp(out + "/input_aortic");
  EXPECT_NE(text.find("vessel wall: fsirun's damping wall"), std::string::npos);
  fs::remove_all(dir);
}

TEST(IbamrExport, FilesHoldThePlacedStructuresTheRingsAndTheWaveform) {
  const std::string dir = temp_dir("ibamr_files");
  const std::string run_yaml = write_run(dir);
  const std::string out = dir + "/ibamr";
  ASSERT_EQ(run(export_cmd(run_yaml, out)), 0) << slurp(out + ".log");

  // Springs, targets and the meter copied byte for byte; the vertices placed by the mount.
  for (const char* f : {"synthetic_valve.spring", "synthetic_valve.target", "synthetic_valve.inst",
                        "synthetic_valve_scaffold.spring", "synthetic_valve_scaffold.target"})
    EXPECT_EQ(slurp(out + "/" + f), slurp(dir + "/valve/" + f)) << f;
  const auto placed = hv::read_vertex_file(out + "/synthetic_valve.vertex");
  const auto local = hv::read_vertex_file(dir + "/valve/synthetic_valve.vertex");
  ASSERT_EQ(placed.size(), local.size());
  // The annulus ring (the meter's points) centred on the vessel's annulus centre, in the plane
  // normal to its axis; lengths kept.
  const std::string vdir = temp_dir_root() + "/bent";
  const YAML::Node frame = YAML::LoadFile(vdir + "/vessel.yaml")["annulus_frame"];
  const auto vc = frame["centre_cm"].as<std::vector<double>>();
  ASSERT_EQ(frame["normal"].as<std::vector<double>>(), (std::vector<double>{-1, 0, 0}));
  ASSERT_EQ(frame["reference"].as<std::vector<double>>(), (std::vector<double>{0, 0, 1}));
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  for (int j = 0; j < 16; ++j) centre += placed[j] / 16.0;
  for (int e = 0; e < 3; ++e) EXPECT_NEAR(centre[e], vc[e], 1e-9) << "annulus centre, axis " << e;
  for (int j = 0; j < 16; ++j)
    EXPECT_NEAR(placed[j][0], vc[0], 1e-9) << "ring point " << j << " off the annulus plane";
  for (size_t i = 1; i < placed.size(); ++i)
    EXPECT_NEAR((placed[i] - placed[0]).norm(), (local[i] - local[0]).norm(), 1e-12);
  EXPECT_NEAR(placed[16][0] - placed[0][0], -0.4, 1e-12)
      << "ring 1 lies 0.4 cm down the vessel axis (-x)";
  // rotation_deg 30 about the axis: ring point 0 is turned from the vessel's reference (+z).
  const Eigen::Vector3d r0 = (placed[0] - centre).normalized();
  EXPECT_NEAR(r0.dot(Eigen::Vector3d::UnitZ()), std::cos(std::acos(-1.0) / 6), 1e-12);

  // Rings: the vessel's, point for point.
  const auto lvot = hv::read_vertex_file(out + "/lvot_bdry.vertex");
  const auto inlet = hv::read_vertex_file(vdir + "/aorta_inlet.vertex");
  ASSERT_EQ(lvot.size(), inlet.size());
  for (size_t i = 0; i < lvot.size(); ++i) EXPECT_LT((lvot[i] - inlet[i]).norm(), 1e-13);
  EXPECT_EQ(hv::read_vertex_file(out + "/aorta_bdry.vertex").size(),
            hv::read_vertex_file(vdir + "/aorta_outlet.vertex").size());

  // The wall: one target per vertex, every point inside the box by h/2.
  const auto wall = hv::read_vertex_file(out + "/vessel_wall.vertex");
  const auto wall_t = hv::read_target_file(out + "/vessel_wall.target", long(wall.size()));
  EXPECT_GT(wall.size(), 1000u);
  EXPECT_EQ(wall_t.size(), wall.size());
  for (const auto& x : wall)
    for (int e = 0; e < 3; ++e)
      EXPECT_TRUE(x[e] >= 0.1 && x[e] <= (e == 0 ? 9.5 : e == 1 ? 4.7 : 12.7)) << x.transpose();

  // The LV waveform in the reference's format with fsi-spec.md §2.2's check values.
  std::ifstream f(out + "/fourier_coeffs_ventricle.txt");
  int n = 0;
  double L = 0, a0 = 0, a1 = 0, b1 = 0;
  f >> n >> L >> a0 >> a1 >> b1;
  EXPECT_EQ(n, 600);
  EXPECT_EQ(L, 0.8);
  EXPECT_NEAR(a0, 38.28748, 6e-6);  // fsi-spec.md's values, rounded to 5 decimals
  EXPECT_NEAR(a1, 26.03560, 6e-6);
  EXPECT_NEAR(b1, -51.82855, 6e-6);
  fs::remove_all(dir);
}

TEST(IbamrExport, RefusesWhatTheDriverCannotExpressWithOneLineAndNothingWritten) {
  const std::string dir = temp_dir("ibamr_refuse");
  struct Case {
    std::string name, extra;
    double b_circ;
    std::string vessel, expect;
  };
  const std::vector<Case> cases = {
      {"rcr", ", rcr_on_time_s: 0.3", 57.456509400487398, "bent",
       "circulation.windkessel.rcr_on_time_s: main_aorta.cpp fixes it at 0.2 s"},
      {"bcirc", "", 50.0, "bent",
       "structures[0].manifest: b_circ 50.0 differs from main_aorta.cpp's spring function 2"},
      {"faces", "", 57.456509400487398, "straight",
       "face; main_aorta.cpp puts the inlet (LVOT) on x_hi"},
  };
  for (const auto& c : cases) {
    const std::string sub = dir + "/" + c.name;
    const std::string run_yaml = write_run(sub, c.extra, c.b_circ, c.vessel);
    const std::string out = sub + "/ibamr";
    EXPECT_EQ(run(export_cmd(run_yaml, out)), 2) << c.name << ": " << slurp(out + ".log");
    const std::string log = slurp(out + ".log");
    EXPECT_EQ(std::count(log.begin(), log.end(), '\n'), 1) << c.name << ": " << log;
    EXPECT_NE(log.find(c.expect), std::string::npos) << c.name << ": " << log;
    EXPECT_FALSE(fs::exists(out)) << c.name << ": the folder was created";
  }

  // A folder with files needs --overwrite.
  const std::string run_yaml = write_run(dir + "/again");
  const std::string out = dir + "/again/ibamr";
  ASSERT_EQ(run(export_cmd(run_yaml, out)), 0) << slurp(out + ".log");
  const std::string first = slurp(out + "/input_aortic");
  EXPECT_EQ(run(export_cmd(run_yaml, out)), 2);
  EXPECT_NE(slurp(out + ".log").find("the folder is not empty"), std::string::npos)
      << slurp(out + ".log");
  EXPECT_EQ(run(export_cmd(run_yaml, out, "--overwrite")), 0) << slurp(out + ".log");
  EXPECT_EQ(slurp(out + "/input_aortic"), first);
  fs::remove_all(dir);
}

}  // namespace
