// One dialect for the four executables: `--help` prints the usage with the exit-code table
// (hv::kExitCodesHelp) as its footer and the output flag as -o/--output, `--version` prints
// hv::version_string(); both exit 0 and write nothing to stderr. `--threads` takes a count >= 1
// where a tool has threads (valvegen, fsirun).
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdio>
#include <cstdlib>
#include <string>

#include "common/cli.h"
#include "common/errors.h"

namespace {

struct Tool {
  const char* name;
  const char* exe;
  bool threads;
};

const Tool kTools[] = {
    {"valvegen", VALVEGEN_EXE, true},
    {"aortagen", AORTAGEN_EXE, false},
    {"fsirun", FSIRUN_EXE, true},
    {"valvemetrics", VALVEMETRICS_EXE, false},
};

struct Result {
  int rc = -1;
  std::string out, err;
};

std::string slurp(const std::string& path) {
  std::string s;
  if (FILE* f = std::fopen(path.c_str(), "rb")) {
    char buf[4096];
    size_t n;
    while ((n = std::fread(buf, 1, sizeof buf, f)) > 0) s.append(buf, n);
    std::fclose(f);
  }
  return s;
}

Result run(const Tool& t, const std::string& args) {
  const std::string base = ::testing::TempDir() + "dialect_" + t.name;
  const std::string out = base + ".out", err = base + ".err";
  const std::string cmd = std::string(t.exe) + " " + args + " > " + out + " 2> " + err;
  const int st = std::system(cmd.c_str());
  Result r;
  r.rc = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  r.out = slurp(out);
  r.err = slurp(err);
  return r;
}

// CLI11 may wrap the footer; compare with all whitespace runs as one space.
std::string squeeze(const std::string& s) {
  std::string o;
  for (char c : s) {
    const bool space = c == ' ' || c == '\n' || c == '\t';
    if (space && (o.empty() || o.back() == ' ')) continue;
    o += space ? ' ' : c;
  }
  return o;
}

TEST(Dialect, HelpEndsWithTheExitCodesAndNamesTheOutputFlag) {
  for (const Tool& t : kTools) {
    const Result r = run(t, "--help");
    EXPECT_EQ(r.rc, 0) << t.name;
    EXPECT_EQ(r.err, "") << t.name;
    EXPECT_NE(squeeze(r.out).find(squeeze(hv::kExitCodesHelp)), std::string::npos)
        << t.name << " --help:\n"
        << r.out;
    EXPECT_NE(r.out.find("-o,--output"), std::string::npos) << t.name << " --help:\n" << r.out;
    EXPECT_EQ(r.out.find("--threads") != std::string::npos, t.threads) << t.name;
  }
}

TEST(Dialect, VersionPrintsTheVersionString) {
  for (const Tool& t : kTools) {
    const Result r = run(t, "--version");
    EXPECT_EQ(r.rc, 0) << t.name;
    EXPECT_EQ(r.out, std::string(hv::version_string()) + "\n") << t.name;
    EXPECT_EQ(r.err, "") << t.name;
  }
}

TEST(Dialect, ThreadsBelowOneIsBadInput) {
  for (const Tool& t : kTools) {
    if (!t.threads) continue;
    const Result r = run(t, "any.yaml -o out --threads 0");
    EXPECT_EQ(r.rc, hv::kExitBadInput) << t.name << ": " << r.err;
    EXPECT_NE(r.err.find("--threads"), std::string::npos) << t.name << ": " << r.err;
  }
}

}  // namespace
