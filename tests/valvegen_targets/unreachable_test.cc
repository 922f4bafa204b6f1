// Unreachable targets (issue 8): a free edge of 0.5 d or 3 d is outside what the decreasing-
// tension coefficients in [0.5, 6] can give. The solve returns the closest valve with
// reached = false and a message naming asked vs achieved; require_reached throws
// ConvergenceError; the valvegen executable exits with code 3 and the message.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "common/errors.h"
#include "valvegen/ipopt_target_solve.h"
#include "valvegen/valve_case.h"

namespace fs = std::filesystem;

namespace hv::valvegen {
namespace {

std::string source_root() {
  return std::getenv("HV_SOURCE_ROOT") ? std::getenv("HV_SOURCE_ROOT") : ".";
}

std::string read_text(const std::string& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// target_1.57d.yaml with the free-edge target replaced.
std::string case_text(const std::string& free_edge, const std::string& extra = "") {
  std::string s = read_text(source_root() + "/params/valves/target_1.57d.yaml");
  const std::string a = "free_edge_rest_length: 1.57d";
  const auto p = s.find(a);
  EXPECT_NE(p, std::string::npos);
  s.replace(p, a.size(), "free_edge_rest_length: " + free_edge);
  const std::string b = "  max_iterations: 30\n";
  const auto q = s.find(b);
  EXPECT_NE(q, std::string::npos);
  s.replace(q, b.size(), "  max_iterations: 10\n" + extra);
  return s;
}

std::string scratch(const std::string& name) {
  const fs::path p =
      fs::temp_directory_path() / ("valvegen_targets_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(p);
  fs::create_directories(p);
  return p.string();
}

class Unreachable : public ::testing::TestWithParam<const char*> {};

TEST_P(Unreachable, ClosestValveAndHonestMessage) {
  const std::string dir = scratch("lib");
  const std::string file = dir + "/case.yaml";
  std::ofstream(file) << case_text(GetParam());
  const ValveCase c = load_valve_case(file, 96);
  const TargetSolveResult r = design_to_targets(c, *c.targets);
  EXPECT_FALSE(r.reached);
  EXPECT_GT(r.best.merit_cm, c.targets->tolerance_cm);
  EXPECT_NE(r.message.find("out of reach"), std::string::npos) << r.message;
  EXPECT_NE(r.message.find("asked"), std::string::npos) << r.message;
  EXPECT_NE(r.message.find("achieved"), std::string::npos) << r.message;
  EXPECT_NE(r.message.find(GetParam() == std::string("0.5d") ? "0.5000d" : "3.0000d"),
            std::string::npos)
      << r.message;
  // The closest valve is a converged design whose free edge lies between the start and the target.
  EXPECT_LT(r.design.residual, c.solver.tol_dyn);
  const double asked = *c.targets->free_edge_rest_cm, got = r.best.out.summary.free_edge_rest_cm;
  EXPECT_GT(std::abs(got - asked), 0.1) << r.message;
  EXPECT_THROW(require_reached(r), ConvergenceError);
  fs::remove_all(dir);
}

INSTANTIATE_TEST_SUITE_P(FreeEdge, Unreachable, ::testing::Values("0.5d", "3d"),
                         [](const auto& info) {
                           return std::string(info.param) == "3d" ? "ThreeD" : "HalfD";
                         });

int run(const std::string& args, const std::string& log, std::string& out) {
  const int st =
      std::system((std::string(VALVEGEN_EXE) + " " + args + " > " + log + " 2>&1").c_str());
  out = read_text(log);
  return WIFEXITED(st) ? WEXITSTATUS(st) : -1;
}

TEST(TargetsCli, UnreachableExitsThreeWithAskedVsAchieved) {
  const std::string dir = scratch("cli3");
  std::ofstream(dir + "/case.yaml") << case_text("3d");
  std::string out;
  const int rc = run(dir + "/case.yaml -o " + dir + "/valve --N 96", dir + "/log.txt", out);
  EXPECT_EQ(rc, 3) << out;
  EXPECT_NE(out.find("out of reach"), std::string::npos) << out;
  EXPECT_NE(out.find("asked 7.5000 cm (3.0000d)"), std::string::npos) << out;
  // The closest valve is written, and its manifest says the targets were not reached.
  const std::string man = read_text(dir + "/valve/valve.yaml");
  EXPECT_NE(man.find("target_reached: 0"), std::string::npos) << man;
  EXPECT_NE(man.find("target_free_edge_rest_length_asked_cm: 7.5"), std::string::npos) << man;
  fs::remove_all(dir);
}

TEST(TargetsCli, BadTargetExitsTwoNamingFileLineKeyAndWritesNothing) {
  const std::string dir = scratch("cli2");
  std::ofstream(dir + "/case.yaml") << case_text("1.5x");
  std::string out;
  const int rc = run(dir + "/case.yaml -o " + dir + "/valve --N 96", dir + "/log.txt", out);
  EXPECT_EQ(rc, 2) << out;
  EXPECT_NE(out.find(dir + "/case.yaml:"), std::string::npos) << out;
  EXPECT_NE(out.find("targets.free_edge_rest_length"), std::string::npos) << out;
  EXPECT_FALSE(fs::exists(dir + "/valve"));
  fs::remove_all(dir);
}

// A reachable target through the whole pipeline: exit 0 and the manifest carries asked/achieved
// and the coefficients found.
TEST(TargetsCli, PipelineWritesTargetsIntoManifest) {
  const std::string dir = scratch("cli0");
  std::ofstream(dir + "/case.yaml") << case_text("1.5d");
  std::string out;
  const int rc = run(dir + "/case.yaml -o " + dir + "/valve --N 96", dir + "/log.txt", out);
  ASSERT_EQ(rc, 0) << out;
  const std::string man = read_text(dir + "/valve/valve.yaml");
  for (const char* k :
       {"target_free_edge_rest_length_asked_cm", "target_free_edge_rest_length_achieved_cm",
        "target_c_circ_dec", "target_c_rad_dec", "target_reached"})
    EXPECT_NE(man.find(k), std::string::npos) << k << "\n" << man;
  fs::remove_all(dir);
}

}  // namespace
}  // namespace hv::valvegen
