// One writer per run folder (fsirun/run/run_folder.h): a second fsirun on a folder that a running
// one holds is refused (exit 2, the holder named) and writes nothing there; a folder with an
// earlier run needs --resume or --overwrite; --overwrite replaces only fsirun's own outputs;
// --resume on a folder without a run is refused.
#include <chrono>
#include <thread>

#include "tests/fsirun_case/case_fixture.h"

using namespace hv_case_test;

TEST(FsirunCaseRunFolder, OneWriterAndNoSilentOverwrite) {
  const std::string dir = temp_dir("folder");
  const std::string yaml = write_case(dir, 400000, 1000);  // minutes: stopped below
  const std::string r = dir + "/r";
  const std::string pidfile = dir + "/first.pid";
  const std::string first = "sh -c 'echo $$ > " + pidfile + "; exec " + fsirun_exe() + " " + yaml +
                            " -o " + r + " --threads 1 > " + dir + "/first.log 2>&1' &";
  ASSERT_EQ(run(first), 0);
  // wait until the first run has claimed the folder and started stepping
  for (int i = 0;
       i < 600 && slurp(r + "/run.log").find("checkpoint_000001000") == std::string::npos; ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  ASSERT_NE(slurp(r + "/run.log").find("checkpoint_000001000"), std::string::npos)
      << slurp(dir + "/first.log");
  const std::string log_before = slurp(r + "/run.log").substr(0, 200);
  for (const char* flag : {"", " --overwrite", " --resume"}) {
    const int rc =
        run(fsirun_exe() + " " + yaml + " -o " + r + flag + " > " + dir + "/second.log 2>&1");
    EXPECT_EQ(rc, 2) << flag;
    const std::string msg = slurp(dir + "/second.log");
    EXPECT_NE(msg.find("another fsirun is writing this folder (pid "), std::string::npos) << msg;
    EXPECT_EQ(std::count(msg.begin(), msg.end(), '\n'), 1) << msg;  // one line
  }
  EXPECT_EQ(slurp(r + "/run.log").substr(0, 200), log_before);  // the second wrote nothing there
  const std::string pid = slurp(pidfile).substr(0, slurp(pidfile).find('\n'));
  run("kill -TERM " + pid);
  for (int i = 0; i < 300 && run("kill -0 " + pid + " 2> /dev/null") == 0; ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(100));

  // The folder now holds an earlier run: a plain rerun is refused, --overwrite replaces it.
  EXPECT_EQ(run(fsirun_exe() + " " + yaml + " -o " + r + " > " + dir + "/plain.log 2>&1"), 2);
  EXPECT_NE(
      slurp(dir + "/plain.log")
          .find("holds an earlier run: continue it with --resume or replace it with --overwrite"),
      std::string::npos)
      << slurp(dir + "/plain.log");
  std::ofstream(r + "/notes.txt") << "the user's own file\n";
  const std::string short_yaml = write_case(dir + "/s", 20, 0);
  EXPECT_EQ(
      run(fsirun_exe() + " " + short_yaml + " -o " + r + " --overwrite > " + dir + "/ow.log 2>&1"),
      0)
      << slurp(dir + "/ow.log");
  EXPECT_TRUE(fs::exists(r + "/notes.txt"));
  EXPECT_FALSE(fs::exists(r + "/checkpoints/checkpoint_000001000.hvc"));  // the earlier run's
  const std::string s = slurp(r + "/series.csv");
  EXPECT_EQ(std::count(s.begin(), s.end(), '\n'), 21);  // header + the new run's 20 steps

  // --resume where no run was is refused, and creates nothing but the folder's lock.
  const std::string empty = dir + "/empty";
  EXPECT_EQ(
      run(fsirun_exe() + " " + yaml + " -o " + empty + " --resume > " + dir + "/res.log 2>&1"), 2);
  EXPECT_NE(slurp(dir + "/res.log").find("holds no earlier run"), std::string::npos)
      << slurp(dir + "/res.log");
  EXPECT_FALSE(fs::exists(empty + "/run.log"));
  fs::remove_all(dir);
}
