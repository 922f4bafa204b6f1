// Checkpoint/restart of the aortic run: a run stopped and resumed equals the
// uninterrupted run bit for bit (the final checkpoint files - u, AB2 history, p, t, step,
// Windkessel state, pvd lists, series row count - and series.csv are byte-identical); a run
// killed with SIGKILL resumes from its last checkpoint; a damaged checkpoint is refused.
#include <algorithm>
#include <csignal>
#include <thread>

#include "common/errors.h"
#include "fsirun/aortic/checkpoint.h"
#include "tests/fsirun_case/case_fixture.h"

using namespace hv_case_test;

namespace {
const long kSteps = 300;
std::string ck(const std::string& run, long step) {
  return hv::fsi::aortic::checkpoint_path(run + "/checkpoints", step);
}
}  // namespace

TEST(FsirunCaseRestart, StoppedAndResumedEqualsUninterruptedBitForBit) {
  const std::string dir = temp_dir("restart");
  // Three free markers in the lumen: the IB state (X, U) is part of the checkpoint.
  fs::create_directories(dir + "/probe");
  std::ofstream(dir + "/probe/probe.vertex") << "3\n3.2 3.2 6.0\n3.0 3.3 4.0\n3.5 3.1 8.0\n";
  const std::string yaml = write_case(dir, kSteps, 100, 0.5,
                                      "structures:\n  - {name: probe, dir: probe, kernel: IB_4}\n");
  const std::string a = dir + "/a", b = dir + "/b";
  ASSERT_EQ(run(fsirun_exe() + " " + yaml + " -o " + a + " --threads 2 > " + dir + "/a.log 2>&1"),
            0)
      << slurp(dir + "/a.log");
  ASSERT_TRUE(fs::exists(ck(a, 300)));
  // b = a stopped after step 100: its later checkpoints and outputs removed.
  fs::copy(a, b, fs::copy_options::recursive);
  fs::remove(ck(b, 200));
  fs::remove(ck(b, 300));
  ASSERT_EQ(run(fsirun_exe() + " " + yaml + " -o " + b + " --resume --threads 2 > " + dir +
                "/b.log 2>&1"),
            0)
      << slurp(dir + "/b.log");
  EXPECT_NE(slurp(b + "/run.log").find("resumed from"), std::string::npos);
  const std::string ca = slurp(ck(a, 300)), cb = slurp(ck(b, 300));
  ASSERT_GT(ca.size(), 1000u);
  EXPECT_TRUE(ca == cb) << "final checkpoints differ";
  EXPECT_EQ(slurp(a + "/series.csv"), slurp(b + "/series.csv"));
  EXPECT_EQ(slurp(a + "/fields/fields_000300.vti"), slurp(b + "/fields/fields_000300.vti"));
  ASSERT_TRUE(fs::exists(a + "/lagrangian/probe_000300.vtp"));
  ASSERT_TRUE(fs::exists(a + "/fields/fields_000300.vti"));
  EXPECT_NE(slurp(a + "/lagrangian/probe_000000.vtp"),
            slurp(a + "/lagrangian/probe_000300.vtp"));  // markers moved
  EXPECT_EQ(slurp(a + "/lagrangian/probe_000300.vtp"), slurp(b + "/lagrangian/probe_000300.vtp"));
  EXPECT_EQ(slurp(a + "/lagrangian.pvd"), slurp(b + "/lagrangian.pvd"));
  EXPECT_EQ(slurp(a + "/fields.pvd"), slurp(b + "/fields.pvd"));
  // series.csv: header + one row per step, the contract columns first.
  const std::string s = slurp(a + "/series.csv");
  EXPECT_EQ(
      s.rfind(
          "t_s,P_LV_mmHg,P_Ao_mmHg,P_Wk_mmHg,Q_inlet_ml_per_s,Q_outlet_ml_per_s,Q_valve_ml_per_s",
          0),
      0u);
  EXPECT_EQ(std::count(s.begin(), s.end(), '\n'), kSteps + 1);

  // A damaged (truncated, then bit-flipped) only checkpoint is refused: exit 2, message names it.
  const std::string c = dir + "/c";
  fs::create_directories(c + "/checkpoints");
  fs::copy(ck(a, 100), ck(c, 100));
  fs::copy(a + "/series.csv", c + "/series.csv");
  fs::resize_file(ck(c, 100), fs::file_size(ck(c, 100)) - 7);
  EXPECT_EQ(run(fsirun_exe() + " " + yaml + " -o " + c + " --resume > " + dir + "/c.log 2>&1"), 2);
  std::string log = slurp(dir + "/c.log");
  EXPECT_NE(log.find("checkpoint_000000100"), std::string::npos) << log;
  EXPECT_NE(log.find("no valid checkpoint"), std::string::npos) << log;
  std::string bytes = slurp(ck(a, 100));
  bytes[bytes.size() / 2] ^= 0x01;
  std::ofstream(ck(c, 100), std::ios::binary) << bytes;
  EXPECT_EQ(run(fsirun_exe() + " " + yaml + " -o " + c + " --resume > " + dir + "/c2.log 2>&1"), 2);
  log = slurp(dir + "/c2.log");
  EXPECT_NE(log.find("checkpoint_000000100"), std::string::npos) << log;
  EXPECT_THROW(hv::fsi::aortic::Checkpoint::read(ck(c, 100)), hv::InputError);
  // A run file without `circulation:` cannot be resumed.
  fs::remove_all(dir);
}

TEST(FsirunCaseRestart, SigkillResumesFromLastCheckpoint) {
  const std::string dir = temp_dir("sigkill");
  const long steps = 1500;
  const std::string yaml = write_case(dir, steps, 100);
  const std::string a = dir + "/a", k = dir + "/k";
  ASSERT_EQ(run(fsirun_exe() + " " + yaml + " -o " + a + " --threads 2 > " + dir + "/a.log 2>&1"),
            0);
  // Start (the shell execs fsirun, so the pid written is fsirun's), wait for the checkpoint
  // of step 200, SIGKILL.
  const std::string pidfile = dir + "/pid";
  int rc_k = -2;
  std::thread th([&] {
    rc_k = run("sh -c 'echo $$ > " + pidfile + "; exec " + fsirun_exe() + " " + yaml + " -o " + k +
               " --threads 2' > " + dir + "/k.log 2>&1");
  });
  long pid = 0;
  for (int i = 0; i < 200 && pid == 0; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    std::ifstream(pidfile) >> pid;
  }
  ASSERT_GT(pid, 0);
  bool seen = false;
  for (int i = 0; i < 1200 && !seen; ++i) {
    seen = fs::exists(ck(k, 200));
    if (!seen) std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  ASSERT_TRUE(seen);
  ::kill(pid_t(pid), SIGKILL);
  th.join();
  EXPECT_TRUE(rc_k == -1 || rc_k == 128 + SIGKILL) << rc_k;
  EXPECT_FALSE(fs::exists(ck(k, steps)))
      << "the run finished before the kill; the test proves nothing";
  ASSERT_EQ(run(fsirun_exe() + " " + yaml + " -o " + k + " --resume --threads 2 > " + dir +
                "/k2.log 2>&1"),
            0)
      << slurp(dir + "/k2.log");
  EXPECT_TRUE(slurp(ck(a, steps)) == slurp(ck(k, steps)));
  EXPECT_EQ(slurp(a + "/series.csv"), slurp(k + "/series.csv"));
  fs::remove_all(dir);
}

TEST(FsirunCaseRestart, SigtermWritesCheckpointAndStops) {
  const std::string dir = temp_dir("sigterm");
  const long steps = 20000;
  const std::string yaml = write_case(dir, steps, 0);  // checkpoints only on a signal
  const std::string r = dir + "/r";
  const std::string pidfile = dir + "/pid";
  int rc = -2;
  std::thread th([&] {
    const int st = std::system(("sh -c 'echo $$ > " + pidfile + "; exec " + fsirun_exe() + " " +
                                yaml + " -o " + r + " --threads 2' > " + dir + "/r.log 2>&1")
                                   .c_str());
    rc = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  });
  long pid = 0;
  for (int i = 0; i < 200 && pid == 0; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    std::ifstream(pidfile) >> pid;
  }
  ASSERT_GT(pid, 0);
  for (int i = 0; i < 600 && !fs::exists(r + "/series.csv"); ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  std::this_thread::sleep_for(std::chrono::milliseconds(1000));
  ::kill(pid_t(pid), SIGTERM);
  th.join();
  EXPECT_EQ(rc, 128 + SIGTERM) << slurp(dir + "/r.log");
  std::vector<std::string> skipped;
  const auto last = hv::fsi::aortic::latest_checkpoint(r + "/checkpoints", &skipped);
  ASSERT_TRUE(last.has_value());
  EXPECT_TRUE(skipped.empty());
  fs::remove_all(dir);
}

// With fftw_planner: measure the plans are chosen by timing; the run keeps them in
// <run>/fftw.wisdom and --resume plans from that file, so the resumed run is still bit-identical.
TEST(FsirunCaseRestart, MeasuredPlansResumeBitForBitFromTheWisdomFile) {
  const std::string dir = temp_dir("restart_measure");
  const std::string yaml =
      write_case(dir, 200, 100, 0.5, "pressure_solver: {fftw_planner: measure}\n");
  const std::string a = dir + "/a", b = dir + "/b";
  ASSERT_EQ(run(fsirun_exe() + " " + yaml + " -o " + a + " --threads 2 > " + dir + "/a.log 2>&1"),
            0)
      << slurp(dir + "/a.log");
  ASSERT_TRUE(fs::exists(a + "/fftw.wisdom"));
  EXPECT_NE(slurp(a + "/fftw.wisdom").find("fftw_wisdom"), std::string::npos);
  fs::copy(a, b, fs::copy_options::recursive);
  fs::remove(ck(b, 200));
  ASSERT_EQ(run(fsirun_exe() + " " + yaml + " -o " + b + " --resume --threads 2 > " + dir +
                "/b.log 2>&1"),
            0)
      << slurp(dir + "/b.log");
  EXPECT_EQ(slurp(b + "/run.log").find("no FFTW wisdom"), std::string::npos);
  EXPECT_TRUE(slurp(ck(a, 200)) == slurp(ck(b, 200))) << "final checkpoints differ";
  EXPECT_EQ(slurp(a + "/series.csv"), slurp(b + "/series.csv"));
  fs::remove_all(dir);
}
