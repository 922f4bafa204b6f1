// Kill at a random moment, resume, and get the uninterrupted run bit for bit. For each seed a
// run of the tiny aortic case (checkpoints every 100 steps) is stopped one to three times in a
// row by SIGKILL, SIGTERM or SIGINT after a random fraction of the uninterrupted run's wall
// time, wherever it is then (stepping, writing fields, writing a checkpoint); each time it is
// started again with --resume (or --overwrite while no checkpoint exists yet). The finished run
// must equal the uninterrupted one: final checkpoint and series.csv byte for byte.
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <random>
#include <thread>

#include "fsirun/aortic/checkpoint.h"
#include "tests/fsirun_case/case_fixture.h"

using namespace hv_case_test;

namespace {

using Clock = std::chrono::steady_clock;

// Runs `args` as fsirun (the shell execs it, so the pid is fsirun's); after `delay` sends
// `sig` unless the run has ended. Returns fsirun's exit status (128 + sig when killed).
int run_and_signal(const std::string& args, const std::string& dir, std::chrono::milliseconds delay,
                   int sig) {
  const std::string pidfile = dir + "/pid";
  fs::remove(pidfile);
  int rc = -2;
  std::thread th([&] {
    const int st = std::system(("sh -c 'echo $$ > " + pidfile + "; exec " + fsirun_exe() + " " +
                                args + "' >> " + dir + "/kills.log 2>&1")
                                   .c_str());
    rc = WIFEXITED(st) ? WEXITSTATUS(st) : WIFSIGNALED(st) ? 128 + WTERMSIG(st) : -1;
  });
  long pid = 0;
  for (int i = 0; i < 500 && pid == 0; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
    std::ifstream(pidfile) >> pid;
  }
  std::this_thread::sleep_for(delay);
  if (pid > 0) ::kill(pid_t(pid), sig);  // a finished run's pid is not reused this soon
  th.join();
  return rc;
}

}  // namespace

TEST(FsirunCaseRandomKill, EveryInterruptedRunResumesBitForBit) {
  const std::string dir = temp_dir("random_kill");
  const long steps = 1500;
  const std::string yaml = write_case(dir, steps, 100);
  const std::string ref = dir + "/ref";
  const auto t0 = Clock::now();
  ASSERT_EQ(
      run(fsirun_exe() + " " + yaml + " -o " + ref + " --threads 2 > " + dir + "/ref.log 2>&1"), 0)
      << slurp(dir + "/ref.log");
  const auto wall = std::chrono::duration_cast<std::chrono::milliseconds>(Clock::now() - t0);
  const std::string ref_ck = slurp(hv::fsi::aortic::checkpoint_path(ref + "/checkpoints", steps));
  ASSERT_GT(ref_ck.size(), 1000u);
  const int signals[] = {SIGKILL, SIGTERM, SIGINT};
  int interrupted = 0;
  for (unsigned seed : {11u, 23u, 37u, 41u, 53u, 67u}) {
    std::mt19937 rng(seed);
    const std::string k = dir + "/seed" + std::to_string(seed);
    const int kills = 1 + int(rng() % 3);
    for (int n = 0; n < kills; ++n) {
      const int sig = signals[rng() % 3];
      const auto delay = std::chrono::milliseconds(
          long(std::uniform_real_distribution<double>(0.05, 0.9)(rng) * double(wall.count())));
      const bool resume = bool(hv::fsi::aortic::latest_checkpoint(k + "/checkpoints", nullptr));
      const std::string args =
          yaml + " -o " + k + " --threads 2" + (resume ? " --resume" : " --overwrite");
      const int rc = run_and_signal(args, dir, delay, sig);
      std::printf("seed %u, stop %d: %s after %ld ms of %ld (%s) -> exit %d\n", seed, n + 1,
                  strsignal(sig), long(delay.count()), long(wall.count()),
                  resume ? "--resume" : "fresh", rc);
      if (rc == 0) break;  // it finished before the signal
      EXPECT_EQ(rc, 128 + sig) << "seed " << seed << ": " << slurp(dir + "/kills.log");
      ++interrupted;
    }
    const bool resume = bool(hv::fsi::aortic::latest_checkpoint(k + "/checkpoints", nullptr));
    if (!fs::exists(hv::fsi::aortic::checkpoint_path(k + "/checkpoints", steps))) {
      ASSERT_EQ(run(fsirun_exe() + " " + yaml + " -o " + k + " --threads 2" +
                    (resume ? " --resume" : " --overwrite") + " > " + dir + "/final.log 2>&1"),
                0)
          << "seed " << seed << ": " << slurp(dir + "/final.log");
    }
    EXPECT_TRUE(slurp(hv::fsi::aortic::checkpoint_path(k + "/checkpoints", steps)) == ref_ck)
        << "seed " << seed << ": final checkpoint differs";
    EXPECT_EQ(slurp(ref + "/series.csv"), slurp(k + "/series.csv")) << "seed " << seed;
    // Nothing half-written is left behind: no temporary checkpoint files.
    for (const auto& e : fs::directory_iterator(k + "/checkpoints"))
      EXPECT_EQ(e.path().string().find(".tmp"), std::string::npos) << e.path();
  }
  EXPECT_GE(interrupted, 6) << "too few runs were interrupted: the test proves little";
  fs::remove_all(dir);
}
