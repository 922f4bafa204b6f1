// The longest paper valve closes: the 1.8d valve at N = 96 in the demo setup
// (params/fsi/demo.yaml: 32 x 32 x 64 cells, h = 2 mm, the straight vessel of
// params/vessels/idealized_straight.yaml), run to t = 0.4 s. After the Windkessel switch-on
// (0.2 s) the aorta holds about 80 mmHg over the closed valve: the mean Q_valve over
// (0.3, 0.4] s must be within 5 ml/s of zero, no guard may trip, and at the mount the upper
// halves of the leaflets must lie clear of the damped outside of the vessel (run.log line of
// fsirun/ib/damped_contact.h). Before the fix the valve stood open against the wall: -50 to
// -91 ml/s at 60-74 mmHg over 0.3-0.5 s (and a CFL guard once the mask was symmetric).
#include <cmath>

#include "tests/fsirun_case/case_fixture.h"

using namespace hv_case_test;

TEST(FsirunCaseValveClosure, LongestValveClosesOnTheDemoGrid) {
  const std::string dir = temp_dir("closure");
  const std::string yaml = write_demo_case(dir, "bicuspid_1.8d", 0.4);
  std::string y = slurp(yaml);  // no fields or frames needed
  y = std::regex_replace(y, std::regex("output_every_steps: [0-9]+"), "output_every_steps: 100000");
  std::ofstream(yaml) << std::regex_replace(y, std::regex("lagrangian_every_steps: [0-9]+"),
                                            "lagrangian_every_steps: 100000");
  const std::string r = dir + "/run";
  ASSERT_EQ(run(fsirun_exe() + " " + yaml + " -o " + r + " --threads 2 > " + dir + "/run.out 2>&1"),
            0)
      << slurp(dir + "/run.out").substr(0, 4000);

  const std::string log = slurp(r + "/run.log");
  const std::regex contact(
      "valve leaflet (\\d) \\(rows k >= k_max/2\\): kernel weight on damped DOFs "
      "\\(kappa dt/rho >= 1\\): mean ([0-9.]+) %");
  int leaflets = 0;
  for (auto it = std::sregex_iterator(log.begin(), log.end(), contact);
       it != std::sregex_iterator(); ++it) {
    ++leaflets;
    EXPECT_LT(std::stod((*it)[2]), 1.0)
        << "leaflet " << (*it)[1] << " starts within the damped outside";
  }
  EXPECT_EQ(leaflets, 2) << log.substr(0, 3000);

  const auto rows = read_series(r + "/series.csv");
  ASSERT_FALSE(rows.empty());
  EXPECT_NEAR(rows.back()[0], 0.4, 1e-6);
  const DiastolicFlow d = diastolic_flow(rows, 0.3, 0.4);
  ASSERT_GT(d.rows, 1000);
  std::printf("1.8d, demo grid, 0.3-0.4 s: mean Q_valve %+.3f ml/s at P_Ao - P_LV %.1f mmHg\n",
              d.q_valve_ml_per_s, d.dp_mmHg);
  EXPECT_GT(d.dp_mmHg,
            70.0);  // the aorta is pressurized: a closed valve, not a pressure lost to a leak
  EXPECT_LT(std::abs(d.q_valve_ml_per_s), 5.0);
  fs::remove_all(dir);
}
