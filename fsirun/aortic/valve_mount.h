// Valve mounting: the rigid map that puts the valve's annulus frame (its manifest,
// common/manifest.h) onto the vessel's annulus frame (vessel.yaml), optionally turned about
// the axis by `rotation_deg` (where the commissures point):
//   T = F_vessel o R_z(rotation) o F_valve^{-1},
// F = RigidTransform::from_frame(centre, normal, reference) (local e_z -> normal, e_x ->
// reference). T is also given as translation + axis-angle for the IB `structures:` entry
// (`transform: {translation_cm, rotation_axis, rotation_deg}`, x -> R x + t).
//
//   valve:
//     dir: out/valves/bicuspid_1.57d_N192   # valvegen output (relative to this file)
//     manifest: valve.yaml                  # relative to dir (default)
//     rotation_deg: 0                       # turn about the annulus axis
//     frame:                                # optional: override the vessel's annulus frame
//       centre_cm: [x, y, z]
//       normal: [..]
//       reference: [..]
#pragma once

#include <optional>
#include <string>

#include "common/geometry.h"
#include "common/manifest.h"

namespace hv {
class ParamMap;
}

namespace hv::fsi::aortic {

struct ValveParams {
  std::string dir, manifest;          // resolved paths
  std::string dir_key, manifest_key;  // "file:line:col: valve.dir" etc., for messages
  double rotation_deg = 0.0;
  std::optional<hv::AnnulusFrame> frame;  // box coordinates; none = the vessel's
  static ValveParams from_params(hv::ParamMap& m);
  // The valve's manifest; a missing folder or file is an error at the key that named it.
  hv::ValveManifest read_manifest() const;
};

struct ValveMount {
  hv::RigidTransform T;            // valve coordinates -> box coordinates
  hv::AnnulusFrame placed;         // the valve's annulus frame in box coordinates
  Eigen::Vector3d translation_cm;  // = T.t
  Eigen::Vector3d rotation_axis;   // unit; e_z when the rotation is the identity
  double rotation_deg = 0.0;       // in [0, 180]
};

ValveMount mount_valve(const hv::AnnulusFrame& valve_frame, const hv::AnnulusFrame& vessel_frame,
                       double rotation_deg);

}  // namespace hv::fsi::aortic
