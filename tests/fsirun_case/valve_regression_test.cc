// Whole-cycle regression of the short and the basic valve (the fix that closes the long valves must
// not make these worse): 1.1d and 1.57d at N = 96, one cycle of the demo setup
// (params/fsi/demo.yaml), metrics by valvemetrics with params/metrics/demo.yaml. Each must run
// without a guard, stay closed in diastole (mean Q_valve over (0.3, 0.5] s within 2 ml/s of
// zero at more than 70 mmHg), and give the orifice area, mean gradient and stroke volume
// recorded at c846e59 (one thread; values in the table below) to 1 %: a change of the
// numerics or of the demo inputs shows here. Label `slow` (two cycles of about 3 minutes on
// one core).
#include <cmath>

#include "tests/fsirun_case/case_fixture.h"

using namespace hv_case_test;

namespace {

double metric(const std::string& yaml, const std::string& key) {
  const std::regex re("\\n  " + key + ": ([-0-9.eE+]+)");
  std::smatch m;
  if (!std::regex_search(yaml, m, re)) {
    ADD_FAILURE() << "no " << key << " in metrics.yaml";
    return NAN;
  }
  return std::stod(m[1]);
}

struct Expected {
  const char* valve;
  double orifice_area_cm2, mean_gradient_mmHg, stroke_volume_ml;
};

}  // namespace

TEST(FsirunCaseValveRegression, ShortAndBasicValvesOneDemoCycle) {
  const Expected cases[] = {{"bicuspid_1.1d", 1.513898959, 43.00471524, 16.27779053},
                            {"bicuspid_1.57d", 3.623666775, 22.29396439, 54.3203103}};
  for (const Expected& e : cases) {
    const std::string dir = temp_dir(std::string("regression_") + e.valve);
    const std::string yaml = write_demo_case(dir, e.valve, 0.8);
    const std::string r = dir + "/run";
    ASSERT_EQ(
        run(fsirun_exe() + " " + yaml + " -o " + r + " --threads 2 > " + dir + "/run.out 2>&1"), 0)
        << slurp(dir + "/run.out").substr(0, 4000);
    const DiastolicFlow d = diastolic_flow(read_series(r + "/series.csv"), 0.3, 0.5);
    EXPECT_GT(d.dp_mmHg, 70.0) << e.valve;
    EXPECT_LT(std::abs(d.q_valve_ml_per_s), 2.0) << e.valve;
    const std::string m = r + "/metrics.yaml";
    ASSERT_EQ(run(env("HV_BINARY_ROOT") + "/tools/valvemetrics/valvemetrics " + r + " --config " +
                  source_root() + "/params/metrics/demo.yaml -o " + m + " > " + dir +
                  "/metrics.out 2>&1"),
              0)
        << slurp(dir + "/metrics.out");
    const std::string y = slurp(m);
    const double area = metric(y, "orifice_area_cm2"), grad = metric(y, "mean_gradient_mmHg"),
                 sv = metric(y, "stroke_volume_ml");
    std::printf(
        "%s: diastolic Q_valve %+.3f ml/s at %.1f mmHg; orifice %.4f cm^2, mean gradient %.3f "
        "mmHg, SV %.3f ml\n",
        e.valve, d.q_valve_ml_per_s, d.dp_mmHg, area, grad, sv);
    EXPECT_NEAR(area, e.orifice_area_cm2, 0.01 * e.orifice_area_cm2) << e.valve;
    EXPECT_NEAR(grad, e.mean_gradient_mmHg, 0.01 * e.mean_gradient_mmHg) << e.valve;
    EXPECT_NEAR(sv, e.stroke_volume_ml, 0.01 * e.stroke_volume_ml) << e.valve;
    fs::remove_all(dir);
  }
}
