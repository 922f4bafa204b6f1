// Valve mounting: the annulus frame lands on the vessel's, the axis-angle form reproduces
// the rotation, a turn about the axis moves the reference direction.
#include "fsirun/aortic/valve_mount.h"

#include <gtest/gtest.h>

#include "common/errors.h"
#include "common/params.h"
#include "common/units.h"

namespace hv::fsi::aortic {
namespace {

using Eigen::Vector3d;

TEST(ValveMount, FrameOntoVessel) {
  hv::AnnulusFrame valve;  // valvegen's local frame: origin, e_z, e_x
  hv::AnnulusFrame vessel;
  vessel.centre = {3.0, 0.5, 2.0};
  vessel.normal = {-1, 0, 0};  // flow enters from +x, goes -x
  vessel.reference = {0, 0, 1};
  const auto m = mount_valve(valve, vessel, 0.0);
  EXPECT_LT((m.placed.centre - vessel.centre).norm(), 1e-14);
  EXPECT_LT((m.placed.normal - vessel.normal).norm(), 1e-14);
  EXPECT_LT((m.placed.reference - vessel.reference).norm(), 1e-14);
  // a point on the valve's ring at theta = 90 deg goes to centre + r (normal x reference)
  const Vector3d p = m.T.apply(Vector3d(0, 1.25, 0));
  EXPECT_LT((p - (vessel.centre + 1.25 * vessel.normal.cross(vessel.reference))).norm(), 1e-14);
  // axis-angle form == R
  const Eigen::Matrix3d R =
      hv::rotation_axis_angle(m.rotation_axis, m.rotation_deg * units::kPi / 180);
  EXPECT_LT((R - m.T.R).norm(), 1e-12);
  EXPECT_LT((m.translation_cm - vessel.centre).norm(), 1e-14);
}

TEST(ValveMount, TurnAboutTheAxisAndShiftedValveFrame) {
  hv::AnnulusFrame valve;
  valve.centre = {0.1, -0.2, 0.3};
  valve.normal = {0, 0, 2};  // not unit on purpose
  valve.reference = {1, 1, 0};
  hv::AnnulusFrame vessel;  // identity placement apart from the turn
  vessel.centre = valve.centre;
  vessel.normal = {0, 0, 1};
  vessel.reference = Vector3d(1, 1, 0).normalized();
  const auto m = mount_valve(valve, vessel, 90.0);
  EXPECT_LT((m.placed.centre - valve.centre).norm(), 1e-14);
  EXPECT_LT((m.placed.reference - Vector3d(-1, 1, 0).normalized()).norm(), 1e-14);
  EXPECT_NEAR(m.rotation_deg, 90.0, 1e-12);
  EXPECT_LT((m.rotation_axis - Vector3d::UnitZ()).norm(), 1e-12);
  EXPECT_NEAR(mount_valve(valve, vessel, 0.0).rotation_deg, 0.0, 1e-12);
}

TEST(ValveMount, ParamsResolvePathsAndRejectBadFrames) {
  auto root = hv::ParamMap::load_string(
      "valve:\n  dir: ../out/valves/x\n  rotation_deg: 30\n  frame: {centre_cm: [1, 2, 3], normal: "
      "[0, 0, 3], "
      "reference: [1, 0, 0]}\n",
      "/a/b/run.yaml");
  auto v = root.map("valve");
  const auto p = ValveParams::from_params(v);
  v.done();
  EXPECT_EQ(p.dir, "/a/out/valves/x");
  EXPECT_EQ(p.manifest, "/a/out/valves/x/valve.yaml");
  ASSERT_TRUE(p.frame.has_value());
  EXPECT_NEAR(p.frame->normal.z(), 1.0, 1e-15);
  auto bad = hv::ParamMap::load_string(
      "valve:\n  dir: x\n  frame: {centre_cm: [1, 2, 3], normal: [0, 0, 1], reference: [0, 0, "
      "5]}\n",
      "run.yaml");
  auto b = bad.map("valve");
  try {
    ValveParams::from_params(b);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("run.yaml:3"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("reference"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace hv::fsi::aortic
