// Atomic writes: the file appears complete or not at all, and no temporary is left behind.
#include "common/atomic_file.h"

#include <dirent.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "common/errors.h"

namespace hv {
namespace {

std::string temp_dir(const std::string& tag) {
  std::string d = ::testing::TempDir() + "hv_atomic_" + tag + "_" + std::to_string(::getpid());
  make_directories(d);
  return d;
}

std::vector<std::string> list_dir(const std::string& d) {
  std::vector<std::string> names;
  if (DIR* dir = opendir(d.c_str())) {
    while (auto* e = readdir(dir)) {
      std::string n = e->d_name;
      if (n != "." && n != "..") names.push_back(n);
    }
    closedir(dir);
  }
  return names;
}

std::string slurp(const std::string& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(AtomicFile, WritesAndReplaces) {
  auto d = temp_dir("w");
  write_file_atomic(d + "/a.txt", "first\n");
  EXPECT_EQ(slurp(d + "/a.txt"), "first\n");
  write_file_atomic(d + "/a.txt", [](std::ostream& o) { o << "second\n"; });
  EXPECT_EQ(slurp(d + "/a.txt"), "second\n");
  EXPECT_EQ(list_dir(d), std::vector<std::string>{"a.txt"});
}

TEST(AtomicFile, FailureInsideFillLeavesOldFileAndNoTemporary) {
  auto d = temp_dir("f");
  write_file_atomic(d + "/a.txt", "old\n");
  EXPECT_THROW(write_file_atomic(d + "/a.txt",
                                 [](std::ostream& o) {
                                   o << "half";
                                   throw std::runtime_error("crash while writing");
                                 }),
               std::runtime_error);
  EXPECT_EQ(slurp(d + "/a.txt"), "old\n");
  EXPECT_EQ(list_dir(d), std::vector<std::string>{"a.txt"});
}

TEST(AtomicFile, UncommittedFileNeverAppears) {
  auto d = temp_dir("u");
  {
    AtomicFile f(d + "/b.bin");
    f.stream() << "data";
  }
  EXPECT_TRUE(list_dir(d).empty());
}

TEST(AtomicFile, MissingFolderIsAnError) {
  EXPECT_THROW(write_file_atomic("/nonexistent_dir_hv/x.txt", "x"), OutputError);
  try {
    make_directories("/proc/version/x");  // under a file
    ADD_FAILURE() << "no error";
  } catch (const OutputError& e) {
    EXPECT_NE(std::string(e.what()).find("Not a directory"), std::string::npos) << e.what();
  }
}

// A full disk: a 64 KiB tmpfs (where this process may mount one; skipped otherwise). Writing
// 1 MiB fails with the cause, leaves neither the file nor its temporary, and keeps what was
// there before.
TEST(AtomicFile, FullDiskNamesTheCauseAndLeavesNothingHalfWritten) {
  const std::string d = temp_dir("full");
  if (std::system(("mount -t tmpfs -o size=64k hv_full " + d + " 2> /dev/null").c_str()) != 0)
    GTEST_SKIP() << "cannot mount a tmpfs here (not root, or no mount namespace)";
  write_file_atomic(d + "/kept.txt", "before\n");
  try {
    write_file_atomic(d + "/big.bin", std::string(1 << 20, 'x'));
    ADD_FAILURE() << "1 MiB fit into 64 KiB";
  } catch (const OutputError& e) {
    EXPECT_NE(std::string(e.what()).find("No space left on device"), std::string::npos) << e.what();
  }
  EXPECT_EQ(list_dir(d), std::vector<std::string>{"kept.txt"});
  EXPECT_EQ(slurp(d + "/kept.txt"), "before\n");
  EXPECT_EQ(std::system(("umount " + d).c_str()), 0);
}

TEST(AtomicFile, MakeDirectoriesIsIdempotent) {
  auto d = temp_dir("m") + "/a/b/c";
  make_directories(d);
  make_directories(d);
  write_file_atomic(d + "/x", "1");
  EXPECT_EQ(slurp(d + "/x"), "1");
}

}  // namespace
}  // namespace hv
