// The fsirun executable on the inputs of params/fsi/tests/: bad inputs give exit code 2, a
// one-line message naming file:line:col and the key, and write nothing; a good run writes
// config.yaml, series.csv (flux columns balancing), fields.pvd and the .vti frames.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;

std::string env(const char* k) {
  const char* v = std::getenv(k);
  return v ? v : "";
}

struct CliResult {
  int code;
  std::string err;
};

CliResult run_fsirun(const std::string& args) {
  const std::string exe = env("HV_BINARY_ROOT") + "/fsirun/fsirun";
  const fs::path err = fs::temp_directory_path() / ("fsirun_cli_err_" + std::to_string(::getpid()));
  const std::string cmd = exe + " " + args + " >/dev/null 2>" + err.string();
  const int st = std::system(cmd.c_str());
  std::ifstream in(err);
  std::stringstream ss;
  ss << in.rdbuf();
  fs::remove(err);
  return {WIFEXITED(st) ? WEXITSTATUS(st) : -1, ss.str()};
}

std::string input(const std::string& name) {
  return env("HV_SOURCE_ROOT") + "/params/fsi/tests/" + name;
}

TEST(FluidCli, BadInputsExit2NameFileLineAndWriteNothing) {
  const std::vector<std::pair<std::string, std::string>> cases{
      {"bad_unknown_key.yaml", "bad_unknown_key.yaml:3:"},  // line 3: the misspelt key
      {"bad_dt.yaml", "bad_dt.yaml:3:"},
      {"bad_periodic.yaml", "bad_periodic.yaml:3:"},
      {"bad_opening.yaml", "bad_opening.yaml:5:"},
      {"bad_darcy.yaml", "bad_darcy.yaml:5:"},  // darcy_kappa_dt_min below 10
  };
  for (const auto& [file, where] : cases) {
    const fs::path out =
        fs::temp_directory_path() / ("fsirun_cli_out_" + std::to_string(::getpid()));
    fs::remove_all(out);
    const CliResult r = run_fsirun(input(file) + " -o " + out.string());
    EXPECT_EQ(r.code, 2) << file << ": " << r.err;
    EXPECT_NE(r.err.find(where), std::string::npos) << file << ": " << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_FALSE(fs::exists(out)) << file << " wrote output";
  }
  // A missing file and a bad flag.
  EXPECT_EQ(run_fsirun(input("no_such_file.yaml") + " -o /tmp/x_fsirun_never").code, 2);
  EXPECT_EQ(run_fsirun(input("channel.yaml") + " --threads zero -o /tmp/x_fsirun_never").code, 2);
  EXPECT_FALSE(fs::exists("/tmp/x_fsirun_never"));
}

TEST(FluidCli, OpeningRunWritesSeriesAndFields) {
  const fs::path out = fs::temp_directory_path() / ("fsirun_cli_ok_" + std::to_string(::getpid()));
  fs::remove_all(out);
  const CliResult r = run_fsirun(input("opening.yaml") + " -o " + out.string());
  ASSERT_EQ(r.code, 0) << r.err;
  for (const char* f :
       {"config.yaml", "series.csv", "fields.pvd", "run.log", "fields/fields_00000200.vti"})
    EXPECT_TRUE(fs::exists(out / f)) << f;
  std::ifstream in(out / "series.csv");
  std::string header, line, last;
  std::getline(in, header);
  int rows = 0;
  while (std::getline(in, line)) last = line, ++rows;
  EXPECT_EQ(rows, 5);  // steps 0, 50, 100, 150, 200
  // Columns: ..., flux_x_lo, flux_x_hi, flux_x_hi_inlet, flux_y_lo, ...: x_lo out = inlet in.
  std::vector<std::string> h, v;
  for (std::stringstream a(header); std::getline(a, line, ',');) h.push_back(line);
  for (std::stringstream a(last); std::getline(a, line, ',');) v.push_back(line);
  ASSERT_EQ(h.size(), v.size());
  double q_out = 0, q_in = 0;
  for (size_t i = 0; i < h.size(); ++i) {
    if (h[i] == "flux_x_lo_ml_per_s") q_out = std::stod(v[i]);
    if (h[i] == "flux_x_hi_inlet_ml_per_s") q_in = std::stod(v[i]);
  }
  EXPECT_GT(q_out, 0.0);
  EXPECT_NEAR(q_out, -q_in, 1e-9 * q_out);
  // --print-config writes nothing.
  const fs::path none =
      fs::temp_directory_path() / ("fsirun_cli_none_" + std::to_string(::getpid()));
  EXPECT_EQ(run_fsirun(input("opening.yaml") + " --print-config -o " + none.string()).code, 0);
  EXPECT_FALSE(fs::exists(none));
  fs::remove_all(out);
}

}  // namespace
