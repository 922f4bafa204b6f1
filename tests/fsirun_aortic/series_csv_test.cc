// series.csv: contract header, one line per row on disk at once, resume truncation.
#include "fsirun/aortic/series_csv.h"

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "common/errors.h"

namespace hv::fsi::aortic {
namespace {

namespace fs = std::filesystem;

std::string slurp(const std::string& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}
int count_lines(const std::string& s) { return int(std::count(s.begin(), s.end(), '\n')); }

struct TempDir {
  fs::path p;
  explicit TempDir(const std::string& n)
      : p(fs::temp_directory_path() / (n + std::to_string(::getpid()))) {
    fs::remove_all(p);
    fs::create_directories(p);
  }
  ~TempDir() { fs::remove_all(p); }
};

const char* kHeader =
    "t_s,P_LV_mmHg,P_Ao_mmHg,P_Wk_mmHg,Q_inlet_ml_per_s,Q_outlet_ml_per_s,Q_valve_ml_per_s";

std::vector<double> row(double t) { return {t, 1, 2, 3, 4, 5, 6, 7}; }

TEST(SeriesCsv, HeaderIsTheContract) {
  TempDir d("hv_series_h");
  const auto path = (d.p / "series.csv").string();
  SeriesCsv s(path, {"p_meter0_mmHg"}, 10);
  EXPECT_EQ(slurp(path), std::string(kHeader) + ",p_meter0_mmHg\n");
  EXPECT_TRUE(s.due(20));
  EXPECT_FALSE(s.due(21));
  s.append(row(0.5));
  EXPECT_EQ(count_lines(slurp(path)), 2);  // on disk without any flush call
  EXPECT_THROW(s.append({1.0}), std::invalid_argument);
  EXPECT_THROW(SeriesCsv(path, {"bad,name"}), std::invalid_argument);
}

// A child appends rows and is SIGKILLed; every row appended before the kill is in the file.
TEST(SeriesCsv, SigkillLosesNoAppendedRow) {
  TempDir d("hv_series_k");
  const auto path = (d.p / "series.csv").string();
  int fds[2];
  ASSERT_EQ(pipe(fds), 0);
  const pid_t pid = fork();
  if (pid == 0) {
    SeriesCsv s(path, {"x"});
    for (int i = 0; i < 500; ++i) s.append(row(i * 1e-3));
    char c = 'k';
    if (write(fds[1], &c, 1) != 1) _exit(3);
    for (;;) pause();
  }
  char c;
  ASSERT_EQ(read(fds[0], &c, 1), 1);
  kill(pid, SIGKILL);
  int st;
  waitpid(pid, &st, 0);
  EXPECT_EQ(count_lines(slurp(path)), 501);
}

TEST(SeriesCsv, ResumeTruncatesRowsAfterTheCheckpoint) {
  TempDir d("hv_series_r");
  const auto path = (d.p / "series.csv").string();
  const double dt = 6e-6;
  {
    SeriesCsv s(path, {"x"});
    double t = 0;
    for (int i = 0; i < 1000; ++i) {
      t += dt;  // end-of-step times accumulated like the driver's
      s.append(row(t));
    }
  }
  // a crash mid-row leaves a partial line
  { std::ofstream(path, std::ios::app) << "0.0061,1,2"; }
  double t_ckpt = 0;
  for (int i = 0; i < 600; ++i) t_ckpt += dt;
  {
    SeriesCsv s = SeriesCsv::resume(path, {"x"}, 1, t_ckpt);
    EXPECT_EQ(s.rows_written(), 600);
    EXPECT_EQ(count_lines(slurp(path)), 601);
    s.append(row(t_ckpt + dt));
    s.sync();
  }
  const std::string text = slurp(path);
  EXPECT_EQ(count_lines(text), 602);
  EXPECT_EQ(text.back(), '\n');
  // a different column set is refused with the file and line named
  try {
    SeriesCsv::resume(path, {"y"}, 1, t_ckpt);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(path + ":1:"), std::string::npos) << e.what();
  }
  // no file yet: starts afresh
  const auto fresh = (d.p / "new.csv").string();
  SeriesCsv::resume(fresh, {}, 1, 1.0);
  EXPECT_EQ(slurp(fresh), std::string(kHeader) + "\n");
}

}  // namespace
}  // namespace hv::fsi::aortic
