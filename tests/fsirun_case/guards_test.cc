// Run guards of the aortic run (issue 6): CFL above guards.cfl_max and a marker leaving the
// box stop the run with a clear message and exit 4, leaving the last checkpoint valid and
// series.csv complete up to the last good step.
#include <algorithm>

#include "fsirun/aortic/checkpoint.h"
#include "tests/fsirun_case/case_fixture.h"

using namespace hv_case_test;

TEST(FsirunCaseGuards, CflAboveBoundExits4WithOutputsIntact) {
  const std::string dir = temp_dir("cfl");
  // Any CFL above 4e-3 trips within the first 0.01 s (the start-up flow, mostly the leak
  // through the damped wall); checkpoints every 2 steps.
  const std::string yaml = write_case(dir, 600, 2, 4e-3);
  const std::string r = dir + "/r";
  EXPECT_EQ(run(fsirun_exe() + " " + yaml + " -o " + r + " --threads 2 > " + dir + "/r.log 2>&1"), 4);
  const std::string log = slurp(dir + "/r.log");
  EXPECT_NE(log.find("run guard: CFL"), std::string::npos) << log;
  std::vector<std::string> skipped;
  const auto last = hv::fsi::aortic::latest_checkpoint(r + "/checkpoints", &skipped);
  ASSERT_TRUE(last.has_value());
  EXPECT_TRUE(skipped.empty());
  const auto c = hv::fsi::aortic::Checkpoint::read(*last);
  const long ck_step = long(c.get_int("fluid/step"));
  // series.csv holds every step before the tripping one (header + rows).
  const std::string s = slurp(r + "/series.csv");
  const long rows = long(std::count(s.begin(), s.end(), '\n')) - 1;
  EXPECT_GE(rows, ck_step);
  EXPECT_LT(rows, 600);
  EXPECT_NE(log.find("at step " + std::to_string(rows + 1)), std::string::npos) << log;
  EXPECT_TRUE(fs::exists(r + "/config.yaml"));
  EXPECT_TRUE(fs::exists(r + "/fields.pvd"));
  fs::remove_all(dir);
}

TEST(FsirunCaseGuards, MarkerLeavingTheBoxExits4) {
  const std::string dir = temp_dir("marker");
  // Two free markers just inside the inlet and outlet openings: the flow through the
  // vessel carries one of them out of the box.
  fs::create_directories(dir + "/probe");
  std::ofstream(dir + "/probe/probe.vertex") << "2\n3.2 3.2 0.02\n3.2 3.2 12.78\n";
  const std::string yaml = write_case(dir, 3000, 500, 0.5,
                                      "structures:\n  - {name: probe, dir: probe, kernel: IB_4}\n");
  const std::string r = dir + "/r";
  EXPECT_EQ(run(fsirun_exe() + " " + yaml + " -o " + r + " --threads 2 > " + dir + "/r.log 2>&1"), 4);
  const std::string log = slurp(dir + "/r.log");
  EXPECT_NE(log.find("probe"), std::string::npos) << log;
  EXPECT_TRUE(fs::exists(r + "/series.csv"));
  fs::remove_all(dir);
}

TEST(FsirunCaseGuards, NonFiniteStateExits4) {
  const std::string dir = temp_dir("nan");
  // dt = 0.02 s (viscous number 0.005, allowed) with the CFL guard off: the explicit
  // convection blows up to inf/NaN within 400 steps.
  std::string yaml = write_case(dir, 400, 50, 1e300);
  std::string text = slurp(yaml);
  const std::string from = "dt_s: 1.0e-4", to = "dt_s: 2.0e-2";
  text.replace(text.find(from), from.size(), to);
  std::ofstream(yaml) << text;
  const std::string r = dir + "/r";
  EXPECT_EQ(run(fsirun_exe() + " " + yaml + " -o " + r + " --threads 2 > " + dir + "/r.log 2>&1"), 4);
  const std::string log = slurp(dir + "/r.log");
  EXPECT_NE(log.find("run guard: non-finite"), std::string::npos) << log;
  // every series row written is finite (the guard runs before the row is appended)
  const std::string s = slurp(r + "/series.csv");
  EXPECT_EQ(s.find("nan"), std::string::npos);
  EXPECT_EQ(s.find("inf"), std::string::npos);
  fs::remove_all(dir);
}

// The wall models (issue 6, "a damped vessel holds"): in the first 0.005 s the start-up
// pressure (P_LV ~ 15-21 mmHg inside, 0 on the lower box faces) drives flow out through the
// vessel wall. With the damping-only wall that leak is ~126 ml/s at the inlet (h = 4 mm,
// dt = 1e-4 s, measured); layered target points (the reference's wall) hold it to a few ml/s.
TEST(FsirunCaseGuards, WallTargetsHoldTheVesselBetterThanDamping) {
  const std::string dir = temp_dir("wall");
  auto q_inlet_at = [&](const std::string& name, const std::string& vessel_extra) {
    std::string yaml = write_case(dir, 50, 0, 0.5);
    std::string text = slurp(yaml);
    const std::string from = "mask: flood_fill}";
    text.replace(text.find(from), from.size(), "mask: flood_fill" + vessel_extra + "}");
    std::ofstream(yaml) << text;
    const std::string r = dir + "/" + name;
    EXPECT_EQ(run(fsirun_exe() + " " + yaml + " -o " + r + " --threads 2 > " + dir + "/" + name + ".log 2>&1"), 0)
        << slurp(dir + "/" + name + ".log");
    std::ifstream f(r + "/series.csv");
    std::string line, last;
    while (std::getline(f, line)) last = line;
    std::stringstream ss(last);
    std::string v;
    for (int c = 0; c < 5; ++c) std::getline(ss, v, ',');  // Q_inlet_ml_per_s is column 5
    return std::stod(v);
  };
  const double q_damped = q_inlet_at("damped", "");
  const double q_targets = q_inlet_at("targets", ", wall: targets, targets: {layers: 2, layer_spacing_cm: 0.2}");
  EXPECT_GT(std::abs(q_damped), 50.0) << "the damping-only wall leaks (known, fsi-spec §2.5)";
  EXPECT_LT(std::abs(q_targets), 0.2 * std::abs(q_damped)) << q_targets << " vs " << q_damped;
  fs::remove_all(dir);
}
