// Checkpoint container: round trip bit-identical; truncated, corrupted, foreign and old files
// refused with a message naming the file; latest_checkpoint skips damaged files.
#include "fsirun/aortic/checkpoint.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <random>

#include "common/errors.h"

namespace hv::fsi::aortic {
namespace {

namespace fs = std::filesystem;

struct TempDir {
  fs::path p;
  explicit TempDir(const std::string& n)
      : p(fs::temp_directory_path() / (n + std::to_string(::getpid()))) {
    fs::remove_all(p);
    fs::create_directories(p);
  }
  ~TempDir() { fs::remove_all(p); }
  std::string file(const std::string& n) const { return (p / n).string(); }
};

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}
void spit(const std::string& path, const std::string& s) {
  std::ofstream(path, std::ios::binary | std::ios::trunc)
      .write(s.data(), std::streamsize(s.size()));
}

Checkpoint sample() {
  Checkpoint c;
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1e3, 1e3);
  std::vector<double> v(10007);
  for (auto& x : v) x = u(rng);
  v[0] = -0.0;
  v[1] = std::numeric_limits<double>::denorm_min();
  v[2] = std::numeric_limits<double>::infinity();
  v[3] = std::nan("");
  c.put_doubles("u0", v);
  c.put_doubles("empty", {});
  c.put_int("step", 123456789012345LL);
  c.put_double("t_s", 0.123456789);
  c.put_string("config", "grid: {n: [96, 48, 128]}\n");
  c.put_bytes("raw", std::string("\0\1\2\xff", 4));
  return c;
}

TEST(Checkpoint, RoundTripBitIdentical) {
  TempDir d("hv_ckpt_rt");
  const Checkpoint c = sample();
  const auto path = d.file("a.hvc");
  c.write(path);
  const Checkpoint r = Checkpoint::read(path);
  const auto a = c.get_doubles("u0"), b = r.get_doubles("u0");
  ASSERT_EQ(a.size(), b.size());
  EXPECT_EQ(std::memcmp(a.data(), b.data(), a.size() * sizeof(double)), 0);
  EXPECT_TRUE(r.get_doubles("empty").empty());
  EXPECT_EQ(r.get_int("step"), 123456789012345LL);
  EXPECT_EQ(r.get_double("t_s"), 0.123456789);
  EXPECT_EQ(r.get_string("config"), "grid: {n: [96, 48, 128]}\n");
  EXPECT_EQ(r.get_bytes("raw"), std::string("\0\1\2\xff", 4));
  EXPECT_EQ(r.names(), c.names());
  // writing what was read gives the same bytes
  r.write(d.file("b.hvc"));
  EXPECT_EQ(slurp(path), slurp(d.file("b.hvc")));
  std::vector<double> into(a.size());
  r.get_doubles_into("u0", into.data(), into.size());
  EXPECT_EQ(std::memcmp(into.data(), a.data(), a.size() * sizeof(double)), 0);
  EXPECT_THROW(r.get_doubles_into("u0", into.data(), into.size() - 1), InputError);
  EXPECT_THROW(r.get_int("t_s"), InputError);  // wrong type
  EXPECT_THROW(r.get_int("missing"), InputError);
}

// Every failure is an InputError whose message starts with the file's path.
void expect_refused(const std::string& path, const std::string& why) {
  try {
    Checkpoint::read(path);
    ADD_FAILURE() << "read accepted a bad file: " << why;
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_EQ(m.rfind(path, 0), 0u) << m;
    EXPECT_NE(m.find(why), std::string::npos) << m;
  }
}

TEST(Checkpoint, TruncatedRefused) {
  TempDir d("hv_ckpt_tr");
  const auto path = d.file("c.hvc");
  sample().write(path);
  const std::string full = slurp(path);
  for (size_t keep :
       {size_t(0), size_t(5), size_t(8), size_t(20), full.size() / 2, full.size() - 1}) {
    spit(path, full.substr(0, keep));
    expect_refused(path, keep < 8 ? "magic" : keep < 48 ? "truncated" : "checksum");
  }
}

TEST(Checkpoint, FlippedByteRefused) {
  TempDir d("hv_ckpt_fl");
  const auto path = d.file("c.hvc");
  sample().write(path);
  const std::string full = slurp(path);
  for (size_t at : {size_t(20), size_t(100), full.size() / 2, full.size() - 40, full.size() - 1}) {
    std::string bad = full;
    bad[at] = char(bad[at] ^ 0x10);
    spit(path, bad);
    expect_refused(path, "checksum");
  }
}

TEST(Checkpoint, WrongMagicAndOldVersionRefused) {
  TempDir d("hv_ckpt_ver");
  const auto path = d.file("c.hvc");
  spit(path, "this is not a checkpoint, just some text that is long enough........");
  expect_refused(path, "magic");
  sample().write(path);
  std::string full = slurp(path);
  uint32_t old = kCheckpointFormatVersion - 1;
  std::memcpy(&full[8], &old, sizeof old);
  spit(path, full);
  expect_refused(path, "version 0");
  expect_refused(d.file("nonexistent.hvc"), "cannot open");
}

TEST(Checkpoint, LatestSkipsDamagedAndTemporary) {
  TempDir d("hv_ckpt_latest");
  const std::string dir = d.p.string();
  EXPECT_FALSE(latest_checkpoint(dir).has_value());
  EXPECT_FALSE(latest_checkpoint(dir + "/nope").has_value());
  for (int64_t s : {4000, 8000, 12000}) {
    Checkpoint c;
    c.put_int("step", s);
    c.write(checkpoint_path(dir, s));
  }
  EXPECT_EQ(checkpoint_path(dir, 8000), d.file("checkpoint_000008000.hvc"));
  EXPECT_EQ(*latest_checkpoint(dir), checkpoint_path(dir, 12000));
  // a newer, truncated one (a crash mid-write of a non-atomic copy) and a temp file
  const std::string good = slurp(checkpoint_path(dir, 12000));
  spit(checkpoint_path(dir, 16000), good.substr(0, good.size() - 3));
  spit(checkpoint_path(dir, 20000) + ".tmp.123", good);
  std::vector<std::string> skipped;
  EXPECT_EQ(*latest_checkpoint(dir, &skipped), checkpoint_path(dir, 12000));
  ASSERT_EQ(skipped.size(), 1u);
  EXPECT_NE(skipped[0].find("checkpoint_000016000.hvc"), std::string::npos);
  EXPECT_EQ(Checkpoint::read(*latest_checkpoint(dir)).get_int("step"), 12000);
}

// Housekeeping: a killed writer's temporaries go at the start of a run; `keep` counts the
// checkpoints of earlier legs too; an entry named like a checkpoint that is a folder stops the
// run at once (OutputError) and is reported by latest_checkpoint.
TEST(Checkpoint, FolderHousekeeping) {
  TempDir d("hv_ckpt_house");
  const std::string dir = d.p.string();
  EXPECT_EQ(prepare_checkpoint_folder(dir + "/nope"), 0);
  for (int64_t s : {1000, 2000, 3000, 4000, 5000}) {  // two legs: 1000-3000, then 4000-5000
    Checkpoint c;
    c.put_int("step", s);
    c.write(checkpoint_path(dir, s));
  }
  spit(checkpoint_path(dir, 6000) + ".tmp.4242", "half");
  spit(checkpoint_path(dir, 7000) + ".tmp.17", "half");
  spit(d.file("notes.txt"), "mine");
  EXPECT_EQ(prepare_checkpoint_folder(dir), 2);
  EXPECT_FALSE(fs::exists(checkpoint_path(dir, 6000) + ".tmp.4242"));
  EXPECT_TRUE(fs::exists(d.file("notes.txt")));
  keep_newest_checkpoints(dir, 3);
  for (int64_t s : {1000, 2000}) EXPECT_FALSE(fs::exists(checkpoint_path(dir, s))) << s;
  for (int64_t s : {3000, 4000, 5000}) EXPECT_TRUE(fs::exists(checkpoint_path(dir, s))) << s;
  EXPECT_TRUE(fs::exists(d.file("notes.txt")));

  fs::create_directories(checkpoint_path(dir, 9000));
  std::vector<std::string> skipped;
  EXPECT_EQ(*latest_checkpoint(dir, &skipped), checkpoint_path(dir, 5000));
  ASSERT_EQ(skipped.size(), 1u);
  EXPECT_NE(skipped[0].find("checkpoint_000009000.hvc: not a file"), std::string::npos)
      << skipped[0];
  try {
    prepare_checkpoint_folder(dir);
    ADD_FAILURE() << "a folder named like a checkpoint was accepted";
  } catch (const OutputError& e) {
    EXPECT_NE(std::string(e.what()).find("checkpoint_000009000.hvc is not a file"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace hv::fsi::aortic
