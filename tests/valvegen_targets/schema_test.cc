// The targets: block (issue 8): both spellings of the free-edge length, defaults, and every
// bad-input path (one-line message naming file:line:col and the key; InputError = exit 2).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>

#include "common/errors.h"
#include "common/params.h"
#include "valvegen/design_targets.h"
#include "valvegen/valve_case.h"

namespace hv::valvegen {
namespace {

DesignTargets read(const std::string& body) {
  ParamMap root = ParamMap::load_string("targets:\n" + body, "case.yaml");
  ParamMap t = root.map("targets");
  DesignTargets g = read_design_targets(t, 2.5);
  root.done();
  return g;
}

// The InputError message of a bad block; it must name case.yaml:<line>:<col> and `key`.
std::string error_of(const std::string& body, const std::string& key) {
  try {
    read(body);
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_TRUE(std::regex_search(m, std::regex("^case\\.yaml:[0-9]+:[0-9]+: "))) << m;
    EXPECT_NE(m.find(key), std::string::npos) << m;
    EXPECT_EQ(m.find('\n'), std::string::npos) << m;
    return m;
  }
  ADD_FAILURE() << "no InputError for:\n" << body;
  return "";
}

TEST(TargetsSchema, MultipleOfDiameter) {
  EXPECT_DOUBLE_EQ(parse_multiple_of_d("1.5d").value(), 1.5);
  EXPECT_DOUBLE_EQ(parse_multiple_of_d(" 1.57 d ").value(), 1.57);
  EXPECT_DOUBLE_EQ(parse_multiple_of_d("2D").value(), 2.0);
  for (const char* bad : {"1.5", "d", "1.5x", "-1d", "0d", "1.5dd", "1,5d", "", "nand", "infd"})
    EXPECT_FALSE(parse_multiple_of_d(bad).has_value()) << bad;
}

TEST(TargetsSchema, BothSpellingsAndDefaults) {
  const DesignTargets a = read("  free_edge_rest_length: 1.5d\n  radial_rest_height_cm: 1.7\n");
  EXPECT_DOUBLE_EQ(*a.free_edge_rest_cm, 3.75);  // 1.5 x d, d = 2.5 cm
  EXPECT_DOUBLE_EQ(*a.radial_rest_height_cm, 1.7);
  EXPECT_FALSE(a.loaded_geometric_height_cm);
  EXPECT_FALSE(a.max_loaded_billow_cm);
  EXPECT_DOUBLE_EQ(a.tolerance_cm, 0.005);
  EXPECT_EQ(a.max_iterations, 30);
  ASSERT_EQ(a.free.size(), 2u);  // c_circ_dec, c_rad_dec in [0.5, 6]
  EXPECT_EQ(a.free[0].which, TensionCoefficient::kCircDec);
  EXPECT_EQ(a.free[1].which, TensionCoefficient::kRadDec);
  EXPECT_DOUBLE_EQ(a.free[0].lo, 0.5);
  EXPECT_DOUBLE_EQ(a.free[1].hi, 6.0);

  const DesignTargets b = read(
      "  free_edge_rest_length_cm: 3.75\n  loaded_geometric_height_cm: 2.6\n  "
      "max_loaded_billow_cm: 0.3\n"
      "  free:\n    c_circ_dec_annulus: [1.0, 3.0]\n    c_circ_dec: [1, 5]\n  tolerance_cm: 0.001\n"
      "  max_iterations: 12\n");
  EXPECT_DOUBLE_EQ(*b.free_edge_rest_cm, 3.75);
  EXPECT_DOUBLE_EQ(*b.loaded_geometric_height_cm, 2.6);
  EXPECT_DOUBLE_EQ(*b.max_loaded_billow_cm, 0.3);
  EXPECT_EQ(b.n_equalities(), 2);
  ASSERT_EQ(b.free.size(), 2u);  // fixed order: c_circ_dec, c_rad_dec, c_circ_dec_annulus
  EXPECT_EQ(b.free[0].which, TensionCoefficient::kCircDec);
  EXPECT_EQ(b.free[1].which, TensionCoefficient::kCircDecAnnulus);
  EXPECT_DOUBLE_EQ(b.free[1].lo, 1.0);
  EXPECT_DOUBLE_EQ(b.tolerance_cm, 0.001);
  EXPECT_EQ(b.max_iterations, 12);
}

TEST(TargetsSchema, BadInputNamesFileLineAndKey) {
  error_of("  free_edge_rest_length: 1.5x\n", "free_edge_rest_length");
  error_of("  free_edge_rest_length: 3.75\n",
           "free_edge_rest_length");  // a bare number is ambiguous
  error_of("  free_edge_rest_length: 1.5d\n  free_edge_rest_length_cm: 3.75\n",
           "free_edge_rest_length_cm");
  error_of("  free_edge_rest_length_cm: -1\n", "free_edge_rest_length_cm");
  error_of("  radial_rest_height_cm: 1.7\n  loaded_geometric_height_cm: 2.6\n",
           "loaded_geometric_height_cm");
  error_of("  radial_rest_height_cm: tall\n", "radial_rest_height_cm");
  error_of("  max_loaded_billow_cm: 0.3\n", "targets");  // a bound alone is no target
  error_of("  tolerance_cm: 0.01\n", "targets");
  error_of("  free_edge_rest_length: 1.5d\n  free:\n    c_circ: [1, 2]\n", "c_circ");
  error_of("  free_edge_rest_length: 1.5d\n  free:\n    c_rad_dec: [3, 2]\n", "c_rad_dec");
  error_of("  free_edge_rest_length: 1.5d\n  free:\n    c_rad_dec: [0, 2]\n", "c_rad_dec");
  error_of("  free_edge_rest_length: 1.5d\n  free:\n    c_rad_dec: [1, 2, 3]\n", "c_rad_dec");
  error_of("  free_edge_rest_length: 1.5d\n  free: {}\n", "free");
  error_of("  free_edge_rest_length: 1.5d\n  tolerance_cm: 0\n", "tolerance_cm");
  error_of("  free_edge_rest_length: 1.5d\n  max_iterations: 0\n", "max_iterations");
  error_of("  free_edge_rest_length: 1.5d\n  free_edge_rest_lenght_cm: 3\n",
           "free_edge_rest_lenght_cm");
}

// Every shipped target file reads through the case reader; 1.57d is 1.57 x 2.5 cm.
TEST(TargetsSchema, TargetFilesLoad) {
  const std::string root = std::getenv("HV_SOURCE_ROOT") ? std::getenv("HV_SOURCE_ROOT") : ".";
  const std::vector<std::pair<std::string, double>> files = {
      {"1.1d", 1.6}, {"1.2d", 1.69}, {"1.3d", 1.7}, {"1.4d", 1.67},
      {"1.5d", 1.7}, {"1.57d", 1.7}, {"1.7d", 1.7}, {"1.8d", 1.7}};
  for (const auto& [m, h] : files) {
    const ValveCase c = load_valve_case(root + "/params/valves/target_" + m + ".yaml", 96);
    ASSERT_TRUE(c.targets.has_value()) << m;
    EXPECT_NEAR(*c.targets->free_edge_rest_cm, std::stod(m) * 2.5, 1e-12) << m;
    EXPECT_DOUBLE_EQ(*c.targets->radial_rest_height_cm, h) << m;
    EXPECT_EQ(c.N, 96);
    EXPECT_NE(c.resolved_yaml.find("free_edge_rest_length: " + m), std::string::npos)
        << c.resolved_yaml;
  }
  // The paper cases have no targets block.
  EXPECT_FALSE(
      load_valve_case(root + "/params/valves/bicuspid_1.57d.yaml", 96).targets.has_value());
}

}  // namespace
}  // namespace hv::valvegen
