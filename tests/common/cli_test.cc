// Exit-code mapping, version string and file hashes.
#include "common/cli.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <new>

#include "common/atomic_file.h"
#include "common/errors.h"

namespace hv {
namespace {

TEST(Cli, ErrorsMapToExitCodes) {
  EXPECT_EQ(run_guarded("t", [] { return 0; }), kExitOk);
  EXPECT_EQ(run_guarded("t", []() -> int { throw InputError("f.yaml:1:1: a: bad"); }), 2);
  EXPECT_EQ(run_guarded("t", []() -> int { throw ConvergenceError("residual 1e2"); }), 3);
  EXPECT_EQ(run_guarded("t", []() -> int { throw GuardError("NaN"); }), 4);
  EXPECT_EQ(
      run_guarded(
          "t", []() -> int { throw OutputError("out/x: cannot write (No space left on device)"); }),
      kExitOutput);
  EXPECT_EQ(run_guarded("t", []() -> int { throw std::bad_alloc(); }), kExitOutOfMemory);
  EXPECT_EQ(run_guarded("t", []() -> int { throw std::runtime_error("x"); }), 1);
}

// A message that echoes a huge value stays one line of about 1,000 characters and keeps its
// start (file, line, key) and end; echo() cuts a value and says how long it was.
TEST(Cli, HugeMessagesStayOneShortLine) {
  testing::internal::CaptureStderr();
  run_guarded("fsirun", []() -> int {
    throw InputError("r.yaml:64:11: structures[1].name: " + std::string(10'000'000, 'x') +
                     "\nno such file");
  });
  const std::string err = testing::internal::GetCapturedStderr();
  EXPECT_LT(err.size(), 1100u);
  EXPECT_EQ(err.rfind("fsirun: error: r.yaml:64:11: structures[1].name: xxx", 0), 0u);
  EXPECT_NE(err.find("no such file\n"), std::string::npos);
  EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1);
  EXPECT_EQ(echo("abc"), "abc");
  EXPECT_EQ(echo(std::string(200, 'y'), 80), std::string(50, 'y') + "... (200 characters)");
}

TEST(Cli, OneLineMessageOnStderr) {
  testing::internal::CaptureStderr();
  run_guarded("valvegen",
              []() -> int { throw InputError("c.yaml:3:5: solver.tol: bad (expected x)"); });
  EXPECT_EQ(testing::internal::GetCapturedStderr(),
            "valvegen: error: c.yaml:3:5: solver.tol: bad (expected x)\n");
}

TEST(Cli, VersionNamesTheProgram) {
  EXPECT_EQ(std::string(version_string()).rfind("heartvalve ", 0), 0u);
}

TEST(Cli, Sha256OfKnownText) {
  std::string p = ::testing::TempDir() + "hv_sha_" + std::to_string(::getpid());
  write_file_atomic(p, "abc");
  EXPECT_EQ(sha256_file(p), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  EXPECT_THROW(sha256_file(p + ".missing"), InputError);
}

TEST(Errors, LocatedFormat) {
  EXPECT_EQ(located("a.vertex", 7, "bad number"), "a.vertex:7: bad number");
}

}  // namespace
}  // namespace hv
