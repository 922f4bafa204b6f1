// Bad-input and non-convergence paths of the valvegen executable: one-line message naming the
// file (and line:col, key) or the flag, exit code 2 (bad input) or 3 (no convergence), and
// nothing written.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>

#include "tests/valvegen/run_exe.h"
#include "valvegen/resource_estimate.h"

namespace fs = std::filesystem;
using namespace hv::valvegen::testing;

namespace {

std::string good_case_text() {
  std::ifstream in(source_root() + "/params/valves/bicuspid_1.57d.yaml");
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::string replace(std::string s, const std::string& a, const std::string& b) {
  const auto p = s.find(a);
  EXPECT_NE(p, std::string::npos) << a;
  return s.replace(p, a.size(), b);
}

struct Bad {
  std::string what, from, to, expect;
};

TEST(ValvegenCli, BadYamlExitsTwoNamingFileLineAndKeyAndWritesNothing) {
  const std::string dir = scratch_dir("cli_bad");
  const std::vector<Bad> bads = {
      {"unknown key", "  c_rad_dec: 1.3\n", "  c_rad_dec: 1.3\n  c_rad_decc: 1.0\n",
       "tension.c_rad_decc"},
      {"negative coefficient", "c_circ_dec: 2.9", "c_circ_dec: -2.9", "tension.c_circ_dec"},
      {"not a number", "pressure_mmHg: 60 ", "pressure_mmHg: sixty ", "pressure_mmHg"},
      {"N not a multiple of 12", "N: 384 ", "N: 100 ", "N"},
      {"bad solver method", "method: ceres ", "method: bfgs ", "solver.method"},
      {"bad relaxed method", "relaxed_method: newton ", "relaxed_method: lm ",
       "solver.relaxed_method"},
      {"missing required key", "  c_rad_dec: 1.3\n", "", "c_rad_dec"},
      {"malformed YAML", "tension:\n", "tension: [\n", "malformed"},
      {"bad output name", "solver:\n", "output:\n  name: ../escape\nsolver:\n", "output.name"},
      {"zero rotation axis", "solver:\n",
       "placement:\n  rotation_axis: [0, 0, 0]\n  rotation_deg: 10\nsolver:\n",
       "placement.rotation_axis"},
      {"unknown solver key", "  tol_dyn: 1.0e-3\n", "  tol_dyn: 1.0e-3\n  tolerance: 1\n",
       "solver.tolerance"},
      // Physical ranges of the skeleton: a geometry that cannot be a valve is refused before any
      // solve.
      {"commissure 50 radii high", "commissure_height_over_r: 0.9", "commissure_height_over_r: 50",
       "geometry.commissure_height_over_r"},
      {"annulus radius 40 cm", "radius_cm: 1.25", "radius_cm: 40", "geometry.radius_cm"},
      {"commissure tips above one diameter", "commissure_height_over_r: 0.9",
       "commissure_height_over_r: 1.8", "geometry.commissure_tip_over_r"},
  };
  int i = 0;
  for (const Bad& b : bads) {
    const std::string file = dir + "/case" + std::to_string(i++) + ".yaml";
    write_text(file, replace(good_case_text(), b.from, b.to));
    const std::string out = dir + "/out" + std::to_string(i);
    const ExeResult r = run_valvegen(file + " -o " + out + " --N 96", dir + "/log.txt");
    EXPECT_EQ(r.rc, 2) << b.what << ": " << r.out;
    EXPECT_NE(r.out.find(file + ":"), std::string::npos) << b.what << ": " << r.out;
    EXPECT_NE(r.out.find(b.expect), std::string::npos) << b.what << ": " << r.out;
    EXPECT_FALSE(fs::exists(out)) << b.what;
    // file:line:col (the line number is a positive integer)
    const auto p = r.out.find(file + ":");
    if (p != std::string::npos) {
      EXPECT_TRUE(std::isdigit(r.out[p + file.size() + 1])) << r.out;
    }
  }
  // Nothing else appeared next to the outputs (no temporary directories left).
  for (const auto& e : fs::directory_iterator(dir))
    EXPECT_NE(e.path().extension(), ".tmp") << e.path();
  fs::remove_all(dir);
}

TEST(ValvegenCli, BadFlagsExitTwo) {
  const std::string dir = scratch_dir("cli_flags");
  const std::string good = source_root() + "/params/valves/bicuspid_1.57d.yaml";
  struct F {
    std::string args, expect;
  };
  const std::vector<F> flags = {
      {good + " -o " + dir + "/o1 --N 100", "--N"},
      {good + " -o " + dir + "/o2 --N 96 --export stl,gif", "--export"},
      {good + " --N 96", "-o"},
      {dir + "/missing.yaml -o " + dir + "/o3", "missing.yaml"},
      {good + " -o " + dir + "/o4 --bogus", "bogus"},
      // --N obeys the key's range and rule, like the N key.
      {good + " -o " + dir + "/o5 --N 0", "--N 0: out of range"},
      {good + " -o " + dir + "/o6 --N -12", "--N -12: out of range"},
      {good + " -o " + dir + "/o7 --N 13", "--N 13: not a multiple of 12"},
      {good + " -o " + dir + "/o8 --N 1000000008", "--N 1000000008: out of range"},
  };
  for (const F& f : flags) {
    const ExeResult r = run_valvegen(f.args, dir + "/log.txt");
    EXPECT_EQ(r.rc, 2) << f.args << ": " << r.out;
    EXPECT_NE(r.out.find(f.expect), std::string::npos) << r.out;
    EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 1) << "one line: " << r.out;
  }
  for (const char* o : {"o1", "o2", "o3", "o4", "o5", "o6", "o7", "o8"})
    EXPECT_FALSE(fs::exists(dir + "/" + o));
  // An existing output directory is refused and left untouched.
  fs::create_directories(dir + "/exists");
  write_text(dir + "/exists/keep.txt", "x");
  const ExeResult r = run_valvegen(good + " -o " + dir + "/exists --N 96", dir + "/log.txt");
  EXPECT_EQ(r.rc, 2) << r.out;
  EXPECT_TRUE(fs::exists(dir + "/exists/keep.txt"));
  fs::remove_all(dir);
}

// What the machine cannot give is found before the solve: a mesh larger than the memory (exit 2
// with the estimate), an output folder that cannot be created or written (exit 5 with the cause),
// a file system without room for the valve (exit 5, ENOSPC). None of them starts the solve.
TEST(ValvegenCli, MemoryAndOutputFolderAreCheckedBeforeTheSolve) {
  const std::string dir = scratch_dir("cli_resources");
  const std::string good = source_root() + "/params/valves/bicuspid_1.57d.yaml";
  const int n_big = 4092;
  if (hv::valvegen::physical_memory_bytes() < hv::valvegen::peak_memory_bytes(n_big)) {
    const ExeResult r = run_valvegen(good + " -o " + dir + "/big --N 4092", dir + "/log.txt");
    EXPECT_EQ(r.rc, 2) << r.out;
    EXPECT_NE(r.out.find("--N 4092: N = 4092 needs about"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("GB of memory, this machine has"), std::string::npos) << r.out;
    EXPECT_FALSE(fs::exists(dir + "/big"));
  } else {
    std::printf("this machine has memory for N = %d: refusal not tested\n", n_big);
  }
  // The parent of -o is a regular file: the folder cannot be created.
  write_text(dir + "/plain_file", "x");
  ExeResult r = run_valvegen(good + " -o " + dir + "/plain_file/valve --N 96", dir + "/log.txt");
  EXPECT_EQ(r.rc, 5) << r.out;
  EXPECT_NE(r.out.find("plain_file: not a folder"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("[1/5]"), std::string::npos) << "the solve started: " << r.out;
  // A full file system (a 64 KiB tmpfs where this process may mount one).
  const std::string small = dir + "/small";
  fs::create_directories(small);
  if (std::system(
          ("mount -t tmpfs -o size=64k hv_valvegen_full " + small + " 2> /dev/null").c_str()) ==
      0) {
    r = run_valvegen(good + " -o " + small + "/valve --N 96", dir + "/log.txt");
    std::system(("umount " + small).c_str());
    EXPECT_EQ(r.rc, 5) << r.out;
    EXPECT_NE(r.out.find("No space left on device"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("MB are free"), std::string::npos) << r.out;
    EXPECT_EQ(r.out.find("[1/5]"), std::string::npos) << "the solve started: " << r.out;
  } else {
    std::printf("cannot mount a tmpfs here: the full-disk case is not tested\n");
  }
  fs::remove_all(dir);
}

TEST(ValvegenCli, NonConvergenceExitsThreeWithResidualAndPressureAndWritesNothing) {
  const std::string dir = scratch_dir("cli_noconv");
  // Two Newton iterations per pressure and no increment reductions: the p = 0 solve cannot reach
  // 1e-3 dyn from the initial guess (it needs 7 iterations at N = 96).
  std::string text = replace(good_case_text(), "  tol_dyn: 1.0e-3\n",
                             "  tol_dyn: 1.0e-3\n  max_iterations: 2\n  max_continuations: 0\n");
  const std::string file = dir + "/noconv.yaml";
  write_text(file, text);
  const ExeResult r = run_valvegen(file + " -o " + dir + "/out --N 96", dir + "/log.txt");
  EXPECT_EQ(r.rc, 3) << r.out;
  EXPECT_NE(r.out.find("did not converge"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("last residual"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("pressure reached"), std::string::npos) << r.out;
  EXPECT_FALSE(fs::exists(dir + "/out"));
  size_t n = 0;
  for (const auto& e : fs::directory_iterator(dir)) (void)e, ++n;
  EXPECT_EQ(n, 2u);  // the case file and the log only
  fs::remove_all(dir);
}

TEST(ValvegenCli, PrintConfigEchoesResolvedValuesAndVersion) {
  const std::string dir = scratch_dir("cli_print");
  const ExeResult r = run_valvegen(
      source_root() + "/params/valves/bicuspid_1.8d.yaml --print-config --N 96", dir + "/log.txt");
  EXPECT_EQ(r.rc, 0) << r.out;
  EXPECT_NE(r.out.find("c_circ_dec: 2.98"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("heartvalve"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("max_halvings: 20"), std::string::npos) << r.out;  // defaults resolved
  EXPECT_NE(r.out.find("\nN: 96\n"), std::string::npos) << "N as --N set it: " << r.out;
  fs::remove_all(dir);
}

}  // namespace
