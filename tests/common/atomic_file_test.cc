// Atomic writes: the file appears complete or not at all, and no temporary is left behind.
#include "common/atomic_file.h"

#include <dirent.h>
#include <unistd.h>

#include <fstream>
#include <sstream>
#include <stdexcept>

#include <gtest/gtest.h>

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
  EXPECT_THROW(write_file_atomic("/nonexistent_dir_hv/x.txt", "x"), std::runtime_error);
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
