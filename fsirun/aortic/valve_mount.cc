#include "fsirun/aortic/valve_mount.h"

#include <Eigen/Geometry>
#include <filesystem>

#include "common/params.h"
#include "common/units.h"

namespace hv::fsi::aortic {

namespace {
std::string join(const std::string& dir, const std::string& f) {
  if (std::filesystem::path(f).is_absolute()) return f;
  return (std::filesystem::path(dir) / f).lexically_normal().string();
}
}  // namespace

hv::ValveManifest ValveParams::read_manifest() const {
  hv::require_dir(dir_key.empty() ? "valve.dir" : dir_key, dir);
  hv::require_file(manifest_key.empty() ? "valve.manifest" : manifest_key, manifest);
  return hv::read_manifest(manifest);
}

ValveParams ValveParams::from_params(hv::ParamMap& m) {
  ValveParams p;
  p.dir = join(m.file_dir(), m.string("dir"));
  p.dir_key = m.where("dir");
  p.manifest = join(p.dir, m.string("manifest", "valve.yaml"));
  p.manifest_key = m.where("manifest");
  p.rotation_deg = m.number("rotation_deg", 0.0, Range::closed(-360, 360));
  if (auto f = m.optional_map("frame")) {
    hv::AnnulusFrame a;
    const auto c = f->numbers("centre_cm", 3), n = f->numbers("normal", 3),
               r = f->numbers("reference", 3);
    a.centre = {c[0], c[1], c[2]};
    a.normal = {n[0], n[1], n[2]};
    a.reference = {r[0], r[1], r[2]};
    if (a.normal.norm() == 0) f->fail("normal", "must not be zero");
    if (a.normal.normalized().cross(a.reference).norm() < 1e-9)
      f->fail("reference", "must not be parallel to normal");
    a.normal.normalize();
    f->done();
    p.frame = a;
  }
  return p;
}

ValveMount mount_valve(const hv::AnnulusFrame& valve, const hv::AnnulusFrame& vessel,
                       double rotation_deg) {
  const auto Fv =
      RigidTransform::from_frame(valve.centre, valve.normal.normalized(), valve.reference);
  const auto Fw =
      RigidTransform::from_frame(vessel.centre, vessel.normal.normalized(), vessel.reference);
  RigidTransform turn;
  turn.R = rotation_z(rotation_deg * units::kPi / 180.0);
  ValveMount m;
  m.T = Fw * turn * Fv.inverse();
  m.placed.centre = m.T.apply(valve.centre);
  m.placed.normal = m.T.apply_direction(valve.normal.normalized());
  const Eigen::Vector3d ref =
      valve.reference - valve.reference.dot(valve.normal.normalized()) * valve.normal.normalized();
  m.placed.reference = m.T.apply_direction(ref.normalized());
  m.translation_cm = m.T.t;
  const Eigen::AngleAxisd aa(m.T.R);
  m.rotation_deg = aa.angle() * 180.0 / units::kPi;
  m.rotation_axis = m.rotation_deg < 1e-12 ? Eigen::Vector3d::UnitZ() : Eigen::Vector3d(aa.axis());
  return m;
}

}  // namespace hv::fsi::aortic
