// The aortic sections of params/fsi/{demo,coarse,paper}.yaml are valid for their readers
// (every key known, every value in range), and the numbers they promise hold.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>

#include "common/params.h"
#include "fsirun/aortic/circulation_params.h"
#include "fsirun/aortic/valve_mount.h"
#include "fsirun/aortic/vessel.h"

namespace hv::fsi::aortic {
namespace {

std::string source_root() {
  const char* r = std::getenv("HV_SOURCE_ROOT");
  return r ? r : HV_SOURCE_ROOT_FALLBACK;
}

struct Expect {
  const char* file;
  std::array<long, 3> n;
  double h, dt;
  long fields_interval;
};

TEST(ParamsFiles, AorticSectionsParse) {
  for (const Expect e : {Expect{"demo", {32, 32, 64}, 0.2, 5e-5, 100},
                         Expect{"coarse", {96, 48, 128}, 0.1, 2e-5, 500},
                         Expect{"paper", {192, 96, 256}, 0.05, 6e-6, 277}}) {
    SCOPED_TRACE(e.file);
    auto root = hv::ParamMap::load_file(source_root() + "/params/fsi/" + e.file + ".yaml");
    auto c = root.map("circulation");
    const auto circ = CirculationParams::from_params(c);
    EXPECT_EQ(circ.cycle_s, 0.8);
    auto v = root.map("vessel");
    const auto vp = VesselParams::from_params(v);
    v.done();
    EXPECT_EQ(vp.mask, "side_of_mesh");  // the damping wall needs the unshrunk lumen
    auto va = root.map("valve");
    ValveParams::from_params(va);
    va.done();
    // the grid/time numbers of the workload (performance.md)
    auto g = root.map("box");
    const auto n = g.numbers("cells", 3);
    for (int d = 0; d < 3; ++d) EXPECT_EQ(long(n[d]), e.n[d]);
    EXPECT_EQ(g.number("h_cm"), e.h);
    auto t = root.map("time");
    EXPECT_EQ(t.number("dt_s"), e.dt);
    const long every = t.integer("output_every_steps");
    EXPECT_EQ(every, e.fields_interval);
    if (std::string(e.file) == "paper") {
      EXPECT_EQ(
          every,
          long(1.0 / (e.dt * 600)));  // the reference's cadence (coarse, demo: sparser, for disk)
    }
    // the targets' layer spacing is h/2
    EXPECT_NEAR(vp.target_layer_spacing_cm, e.h / 2, 1e-15);
  }
}

}  // namespace
}  // namespace hv::fsi::aortic
