// Run guards of the aortic run: CFL above guards.cfl_max and a marker leaving the
// box stop the run with a clear message and exit 4, leaving the last checkpoint valid and
// series.csv complete up to the last good step.
#include <algorithm>

#include "fsirun/aortic/checkpoint.h"
#include "tests/fsirun_case/case_fixture.h"

using namespace hv_case_test;

TEST(FsirunCaseGuards, CflAboveBoundExits4WithOutputsIntact) {
  const std::string dir = temp_dir("cfl");
  // CFL 2e-3 (max |u| 8 cm/s at h = 4 mm, dt = 1e-4) is passed at step 465 of the start-up
  // flow (measured); checkpoints every 2 steps.
  const std::string yaml = write_case(dir, 600, 2, 2e-3);
  const std::string r = dir + "/r";
  EXPECT_EQ(run(fsirun_exe() + " " + yaml + " -o " + r + " --threads 2 > " + dir + "/r.log 2>&1"),
            4);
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
  const std::string yaml =
      write_case(dir, 3000, 500, 0.5, "structures:\n  - {name: probe, dir: probe, kernel: IB_4}\n");
  const std::string r = dir + "/r";
  EXPECT_EQ(run(fsirun_exe() + " " + yaml + " -o " + r + " --threads 2 > " + dir + "/r.log 2>&1"),
            4);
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
  EXPECT_EQ(run(fsirun_exe() + " " + yaml + " -o " + r + " --threads 2 > " + dir + "/r.log 2>&1"),
            4);
  const std::string log = slurp(dir + "/r.log");
  EXPECT_NE(log.find("run guard: non-finite"), std::string::npos) << log;
  // every series row written is finite (the guard runs before the row is appended)
  const std::string s = slurp(r + "/series.csv");
  EXPECT_EQ(s.find("nan"), std::string::npos);
  EXPECT_EQ(s.find("inf"), std::string::npos);
  fs::remove_all(dir);
}

// The leak through the vessel wall at the start (P_LV = P_Ao, no valve: every ml/s at the
// inlet is a leak to the zero-traction faces; h = 4 mm, dt = 1e-4 s). The outside mask damped
// at the default 1000 x 0.25 rho/dt with the pressure-consistent damping (fsirun/fluid/viscous.h)
// holds the vessel better than the reference's 0.25 rho/dt and better than layered target
// points at this resolution.
TEST(FsirunCaseGuards, DampingWallHoldsTheVessel) {
  const std::string dir = temp_dir("wall");
  auto q_inlet_at = [&](const std::string& name, const std::string& vessel_extra) {
    std::string yaml = write_case(dir, 50, 0, 0.5);
    std::string text = slurp(yaml);
    const std::string from = "mask: flood_fill}";
    text.replace(text.find(from), from.size(), "mask: flood_fill" + vessel_extra + "}");
    std::ofstream(yaml) << text;
    const std::string r = dir + "/" + name;
    EXPECT_EQ(run(fsirun_exe() + " " + yaml + " -o " + r + " --threads 2 > " + dir + "/" + name +
                  ".log 2>&1"),
              0)
        << slurp(dir + "/" + name + ".log");
    std::ifstream f(r + "/series.csv");
    std::string line, last;
    while (std::getline(f, line)) last = line;
    std::stringstream ss(last);
    std::string v;
    for (int c = 0; c < 5; ++c) std::getline(ss, v, ',');  // Q_inlet_ml_per_s is column 5
    return std::stod(v);
  };
  const double q_strong = q_inlet_at("strong", "");
  const double q_weak = q_inlet_at("weak", ", outside_kappa_factor: 1");
  const double q_targets =
      q_inlet_at("targets", ", wall: targets, targets: {layers: 2, layer_spacing_cm: 0.2}");
  std::printf(
      "wall leak at the inlet, t = 5 ms: damping x1000 %.3f ml/s, damping x1 %.3f ml/s, targets "
      "%.3f ml/s\n",
      q_strong, q_weak, q_targets);
  EXPECT_LT(std::abs(q_strong), 0.1 * std::abs(q_weak));
  EXPECT_LT(std::abs(q_strong), std::abs(q_targets));
  fs::remove_all(dir);
}

// The closed-valve test: no leaflets, a damped disc (0.8 cm = 2 cells at h = 4 mm)
// across the annulus. After the Windkessel start-up (0.25 s) P_Ao - P_LV is tens of mmHg;
// the flow through the vessel is the leak of the disc and the damped vessel wall together.
TEST(FsirunCaseGuards, ClosedValveWallHoldsTheDiastolicPressure) {
  const std::string dir = temp_dir("closed");
  auto last_row = [&](const std::string& name, const std::string& extra) {
    const std::string yaml = write_case(dir + "/" + name, 2500, 0, 0.5, extra);
    const std::string r = dir + "/" + name + "/r";
    EXPECT_EQ(run(fsirun_exe() + " " + yaml + " -o " + r + " --threads 2 > " + dir + "/" + name +
                  ".log 2>&1"),
              0)
        << slurp(dir + "/" + name + ".log");
    std::ifstream f(r + "/series.csv");
    std::string line, last;
    while (std::getline(f, line)) last = line;
    std::vector<double> v;
    std::stringstream ss(last);
    for (std::string c; std::getline(ss, c, ',');) v.push_back(std::stod(c));
    return v;  // t, P_LV, P_Ao, P_Wk, Q_inlet, Q_outlet, Q_valve, ...
  };
  const auto closed = last_row("closed", "closed_valve_wall: {thickness_cm: 0.8}\n");
  const auto open = last_row("open", "");
  ASSERT_GE(closed.size(), 7u);
  ASSERT_GE(open.size(), 7u);
  std::printf(
      "closed valve at t = %.3f s: P_Ao - P_LV = %.1f mmHg, Q_inlet %.3f, Q_valve %.3f, Q_outlet "
      "%.3f ml/s; "
      "open vessel: P_Ao - P_LV %.1f mmHg, Q_inlet %.1f ml/s\n",
      closed[0], closed[2] - closed[1], closed[4], closed[6], closed[5], open[2] - open[1],
      open[4]);
  EXPECT_GT(closed[2] - closed[1], 30.0);  // a diastolic pressure difference
  EXPECT_LT(std::abs(closed[6]), 1.0);     // ml/s through the annulus
  EXPECT_LT(std::abs(closed[4]), 1.0);     // and into the vessel
  EXPECT_GT(std::abs(open[4]), 100.0 * std::abs(closed[4]));
  fs::remove_all(dir);
}
