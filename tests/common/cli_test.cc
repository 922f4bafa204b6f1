// Exit-code mapping, version string and file hashes.
#include "common/cli.h"

#include <unistd.h>

#include <gtest/gtest.h>

#include "common/atomic_file.h"
#include "common/errors.h"

namespace hv {
namespace {

TEST(Cli, ErrorsMapToExitCodes) {
  EXPECT_EQ(run_guarded("t", [] { return 0; }), kExitOk);
  EXPECT_EQ(run_guarded("t", []() -> int { throw InputError("f.yaml:1:1: a: bad"); }), 2);
  EXPECT_EQ(run_guarded("t", []() -> int { throw ConvergenceError("residual 1e2"); }), 3);
  EXPECT_EQ(run_guarded("t", []() -> int { throw GuardError("NaN"); }), 4);
  EXPECT_EQ(run_guarded("t", []() -> int { throw std::runtime_error("x"); }), 1);
}

TEST(Cli, OneLineMessageOnStderr) {
  testing::internal::CaptureStderr();
  run_guarded("valvegen", []() -> int { throw InputError("c.yaml:3:5: solver.tol: bad (expected x)"); });
  EXPECT_EQ(testing::internal::GetCapturedStderr(), "valvegen: error: c.yaml:3:5: solver.tol: bad (expected x)\n");
}

TEST(Cli, VersionNamesTheProgram) { EXPECT_EQ(std::string(version_string()).rfind("heartvalve ", 0), 0u); }

TEST(Cli, Sha256OfKnownText) {
  std::string p = ::testing::TempDir() + "hv_sha_" + std::to_string(::getpid());
  write_file_atomic(p, "abc");
  EXPECT_EQ(sha256_file(p), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  EXPECT_THROW(sha256_file(p + ".missing"), InputError);
}

TEST(Errors, LocatedFormat) { EXPECT_EQ(located("a.vertex", 7, "bad number"), "a.vertex:7: bad number"); }

}  // namespace
}  // namespace hv
