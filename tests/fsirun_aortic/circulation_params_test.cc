// circulation: section reader: defaults are the reference's; every bad value is an
// InputError naming file:line and key.
#include "fsirun/aortic/circulation_params.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "common/errors.h"
#include "common/params.h"

namespace hv::fsi::aortic {
namespace {

CirculationParams parse(const std::string& text) {
  auto root = hv::ParamMap::load_string(text, "run.yaml");
  auto m = root.map("circulation");
  return CirculationParams::from_params(m);
}

void expect_error(const std::string& text, const std::string& where, const std::string& key) {
  try {
    parse(text);
    ADD_FAILURE() << "accepted:\n" << text;
  } catch (const InputError& e) {
    const std::string w = e.what();
    EXPECT_NE(w.find(where), std::string::npos) << w;
    EXPECT_NE(w.find(key), std::string::npos) << w;
  }
}

TEST(CirculationParams, DefaultsAreTheReference) {
  const auto c = parse("circulation: {}\n");
  EXPECT_EQ(c.cycle_s, 0.8);
  EXPECT_TRUE(c.lv.knots.empty());  // reference knots
  EXPECT_EQ(c.lv.n_coefficients, 600);
  EXPECT_EQ(c.windkessel.R_p, 83.6698220729);
  EXPECT_EQ(c.windkessel.C, 0.00167055364456);
  EXPECT_EQ(c.windkessel.R_d, 1287.64596307);
  EXPECT_EQ(c.windkessel.P_wk0_mmHg, 94.0);
  EXPECT_EQ(c.windkessel.rcr_on_time_s, 0.2);
  const LvWaveform w(c.lv);
  EXPECT_NEAR(w.a0(), 38.287475, 1e-6);
}

TEST(CirculationParams, KnotsAndWindkesselKeys) {
  const auto c = parse(
      "circulation:\n  cycle_s: 1.0\n  series_interval_steps: 5\n  lv_pressure:\n    source: "
      "knots\n"
      "    knots_t_s: [0, 0.5]\n    knots_P_mmHg: [10, 20]\n    smoothing_radius_s: 0\n"
      "  windkessel:\n    R_p_cgs: 100\n    P_wk0_mmHg: 80\n");
  EXPECT_EQ(c.cycle_s, 1.0);
  EXPECT_EQ(c.lv.cycle_s, 1.0);
  EXPECT_EQ(c.series_interval_steps, 5);
  ASSERT_EQ(c.lv.knots.size(), 2u);
  EXPECT_EQ(c.windkessel.R_p, 100.0);
  const LvWaveform w(c.lv);
  EXPECT_NEAR(w.a0(), 15.0, 1e-9);  // mean of the periodic triangle 10 -> 20 -> 10
}

TEST(CirculationParams, BadInputsNameFileLineAndKey) {
  expect_error("circulation:\n  cycl_s: 0.8\n", "run.yaml:2", "cycl_s");
  expect_error("circulation:\n  cycle_s: -1\n", "run.yaml:2", "cycle_s");
  expect_error("circulation:\n  lv_pressure:\n    source: wiggers\n", "run.yaml:3", "source");
  expect_error(
      "circulation:\n  lv_pressure:\n    source: knots\n    knots_t_s: [0, 0.4]\n"
      "    knots_P_mmHg: [1]\n",
      "run.yaml:5", "knots_P_mmHg");
  expect_error(
      "circulation:\n  lv_pressure:\n    source: knots\n    knots_t_s: [0.4, 0.1]\n"
      "    knots_P_mmHg: [1, 2]\n",
      "run.yaml:4", "knots_t_s");
  expect_error("circulation:\n  windkessel:\n    C_cgs: 0\n", "run.yaml:3", "C_cgs");
  expect_error("circulation:\n  windkessel:\n    equal_pressure_until_s: 0.3\n", "run.yaml:3",
               "equal_pressure_until_s");
  expect_error("circulation:\n  windkessel:\n    R_d: 1\n", "run.yaml:3", "R_d");
  // a table whose own line is bad: the message names the YAML key and the CSV line
  const auto csv = (std::filesystem::temp_directory_path() / "hv_circ_bad.csv").string();
  std::ofstream(csv) << "t_s,P_mmHg\n0,1\n0.2,abc\n";
  expect_error("circulation:\n  lv_pressure:\n    source: table\n    table_csv: " + csv + "\n",
               "hv_circ_bad.csv:3", "table_csv");
  std::filesystem::remove(csv);
}

}  // namespace
}  // namespace hv::fsi::aortic
