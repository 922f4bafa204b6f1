// aortagen command line: good run writes the folder; bad YAML / bad value / bad flag exit 2
// with one line naming the file and key, and write nothing.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "common/params.h"
#include "common/structure_io.h"

namespace {

namespace fs = std::filesystem;

struct RunResult {
  int rc;
  std::string err;
};

RunResult run(const std::string& args, const fs::path& dir) {
  const std::string errf = (dir / "stderr.txt").string();
  const std::string cmd = std::string(AORTAGEN_EXE) + " " + args + " 2> " + errf;
  const int st = std::system(cmd.c_str());
  std::ifstream in(errf);
  return {WIFEXITED(st) ? WEXITSTATUS(st) : -1,
          std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>())};
}

struct TempDir {
  fs::path p;
  TempDir() : p(fs::temp_directory_path() / ("hv_aortagen_cli" + std::to_string(::getpid()))) {
    fs::remove_all(p);
    fs::create_directories(p);
  }
  ~TempDir() { fs::remove_all(p); }
  std::string write(const std::string& name, const std::string& text) const {
    std::ofstream((p / name).string()) << text;
    return (p / name).string();
  }
};

TEST(AortagenCli, WritesTheVesselFolder) {
  TempDir d;
  const auto cfg = d.write("ok.yaml", "aorta:\n  spacing_cm: 0.2\n  sinus_lobes: 2\n");
  const auto out = d.p / "out";
  const RunResult r = run(cfg + " -o " + out.string(), d.p);
  ASSERT_EQ(r.rc, 0) << r.err;
  for (const char* f : {"aorta.stl", "aorta_capped.stl", "aorta_inlet.vertex",
                        "aorta_outlet.vertex", "vessel.yaml", "config.yaml"})
    EXPECT_TRUE(fs::exists(out / f)) << f;
  auto m = hv::ParamMap::load_file((out / "vessel.yaml").string());
  EXPECT_EQ(m.string("units"), "cm");
  EXPECT_EQ(m.string("inlet_face"), "-z");  // default placement: axis +z, bend toward +x
  EXPECT_EQ(m.string("outlet_face"), "+x");
  const auto ring = hv::read_vertex_file((out / "aorta_inlet.vertex").string());
  EXPECT_GT(ring.size(), 50u);
  for (const auto& v : ring) EXPECT_NEAR(v.z(), -3.0, 1e-12);
}

TEST(AortagenCli, BadInputsExit2AndWriteNothing) {
  TempDir d;
  const auto out = d.p / "out";
  struct Case {
    std::string yaml, expect;
  };
  const Case cases[] = {
      {"aorta:\n  spacing_cm: 0.2\n  sinus_lobes: 1\n", "sinus_lobes"},
      {"aorta:\n  spacing_cm: -1\n", "spacing_cm"},
      {"aorta:\n  stj_hieght_cm: 2\n", "stj_hieght_cm"},
      {"aorta:\n  spacing_cm: [1\n", "bad.yaml"},
      {"aorta:\n  bend_radius_cm: 1.0\n", "bend_radius_cm"},
      {"aorta:\n  placement: {axis: [0, 0, 1], reference: [0, 0, 2]}\n", "reference"},
  };
  for (const auto& c : cases) {
    const auto cfg = d.write("bad.yaml", c.yaml);
    const RunResult r = run(cfg + " -o " + out.string(), d.p);
    EXPECT_EQ(r.rc, 2) << c.yaml << r.err;
    EXPECT_NE(r.err.find("bad.yaml:"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find(c.expect), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(out)) << c.yaml;
  }
  EXPECT_EQ(run("-o " + out.string() + " --sinus-lobes 4", d.p).rc, 2);
  EXPECT_EQ(run("-o " + out.string() + " --bogus", d.p).rc, 2);
  EXPECT_EQ(run(d.p.string() + "/missing.yaml -o " + out.string(), d.p).rc, 2);
  EXPECT_FALSE(fs::exists(out));
}

}  // namespace
