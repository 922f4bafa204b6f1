// The immersed-boundary method: structures (Lagrangian markers with springs, targets, beams)
// coupled to a fluid solver through FluidInterface by the midpoint rule of fsi-spec.md §4.2:
//
//   1. predict_markers   X^{n+1/2} = X^n + dt/2 U^n,          U^n = J(X^n) u^n
//   2. compute_forces    F^{n+1/2} = F(X^{n+1/2}, U^n)        (springs, targets, beams, external)
//   3. spread_forces     f^{n+1/2} = S(X^{n+1/2}) F^{n+1/2}
//   4. advance_fluid     u^n -> u^{n+1} with body force f^{n+1/2}
//   5. interpolate       U^{n+1/2} = J(X^{n+1/2}) (u^n + u^{n+1})/2
//   6. correct_markers   X^{n+1} = X^n + dt U^{n+1/2}
//   7. (for the next predictor) U^{n+1} = J(X^{n+1}) u^{n+1}
//
// `structures:` YAML section (a list; every key validated, unknown keys rejected):
//   structures:
//     - name: shell                 # files <dir>/<name>.vertex, .spring, .target, .beam
//       dir: shell_files            # relative to base_dir (default ".")
//       kernel: IB_4                # IB_4 | IB_5 (default IB_5)
//       manifest: valve/valve.yaml  # optional, relative to base_dir: b_circ/b_rad from it
//       b_circ: 57.4565             # or directly (fn 2, 3 exponential rates)
//       b_rad: 22.3972
//       transform:                  # optional rigid placement x -> R x + t
//         translation_cm: [0, 0, 0]
//         rotation_axis: [0, 0, 1]
//         rotation_deg: 0
//       enable_springs: true        # default true
//       enable_targets: true        # default true
//       enable_beams: true          # default true
//       hold: markers               # markers (default) | damping: a rigid structure (every
//                                   # vertex a target) held by the fluid's damping instead of
//       hold_radius_h: 1.0          # markers, on the face DOFs within this x h of a vertex
//       hold_kappa_factor: 1000     # at this x 0.25 rho/dt (HeldStructure below)
//
// The hot path (step) allocates nothing after the first step.
#pragma once

#include <array>
#include <memory>
#include <string>
#include <vector>

#include "common/geometry.h"
#include "fsirun/fluid/damping.h"
#include "fsirun/fluid/fluid_interface.h"
#include "fsirun/ib/kernels.h"
#include "fsirun/ib/lagrangian_forces.h"
#include "fsirun/ib/spread_interpolate.h"

namespace hv {
class ParamMap;
class ParamList;
struct Structure;
}  // namespace hv

namespace hv::fsi::ib {

struct StructureOptions {
  std::string name;
  std::string dir = ".";
  Kernel kernel = Kernel::kIB5;
  double b_circ = 0.0, b_rad = 0.0;  // exponential rates of spring functions 2 and 3
  hv::RigidTransform transform;      // applied to the vertices as read
  bool enable_springs = true, enable_targets = true, enable_beams = true;
};

// One structure's place in the marker arrays: markers [begin, end).
struct StructureRange {
  std::string name;
  size_t begin = 0, end = 0;
  Kernel kernel = Kernel::kIB5;
  size_t n_springs = 0, n_targets = 0, n_beams = 0;
  // The springs as vertex-index pairs within the structure (for the output's lines).
  std::vector<std::array<long, 2>> spring_lines;
  size_t size() const { return end - begin; }
};

// A rigid structure held by the fluid's damping instead of markers (`hold: damping` in the
// structures list; performance.md: "no marker work where nothing moves"). Every vertex of such
// a structure is a target point; the caller raises the damping to kappa_factor x 0.25 rho/dt
// on every face DOF within radius_cm of a placed vertex (hold_near_points, fsirun/fluid/damping.h).
struct HeldStructure {
  std::string name;
  std::vector<Vec3> vertices;  // placed (the structure's transform applied)
  double radius_cm = 0.0;
  double kappa_factor = 1000.0;
};

// Wall-clock seconds per IB stage, summed over steps.
struct IBStageTimes {
  double predict = 0, stencils = 0, forces = 0, spreading = 0, fluid = 0, interpolation = 0,
         correct = 0;
  long steps = 0;
};

class IBMethod {
 public:
  IBMethod(const MacGrid& grid, const GhostRules& rules);

  // Builds the method from the mapping holding the `structures:` list (reads only that key;
  // the caller calls done() on the enclosing map). Files are read and checked before anything
  // else happens; errors are hv::InputError naming file, line and key.
  // `placement`, when given, is the transform of every structure without its own
  // `transform:` (the aortic case's valve mount, fsirun/aortic/valve_mount.h).
  static std::unique_ptr<IBMethod> from_params(hv::ParamMap& structures_section,
                                               FluidInterface& fluid, const std::string& base_dir,
                                               const hv::RigidTransform* placement = nullptr);
  // The same from the list itself (nullptr: no structures): the run file's parser
  // (fsirun/run/run_file.h) hands it over; from_params is for tests and the shell benchmark.
  static std::unique_ptr<IBMethod> from_list(hv::ParamList* structures, FluidInterface& fluid,
                                             const std::string& base_dir,
                                             const hv::RigidTransform* placement = nullptr);

  // Adds a structure (vertices placed by opt.transform; target anchors are the placed
  // vertices). Throws std::invalid_argument for an unsupported spring law or missing b.
  void add_structure(const hv::Structure& s, const StructureOptions& opt);
  // Reads <opt.dir>/<opt.name>.* through hv::read_structure, then add_structure.
  void add_structure_files(const StructureOptions& opt);

  // A constant per-marker force (dyn) added to the Lagrangian force every step; empty = none.
  void set_external_force(std::vector<Vec3> F);

  // U^n = J(X^n) u^n from the fluid's current velocity (done by the first step() if not called).
  void initialize(const FluidInterface& fluid);
  // One full IB time step including fluid.advance(). Throws hv::GuardError when a marker
  // leaves a bounded side of the box or becomes non-finite.
  void step(FluidInterface& fluid, double dt);

  // State and diagnostics.
  size_t n_markers() const { return X_.size(); }
  const MacGrid& grid() const { return grid_; }
  const GhostRules& ghost_rules() const { return rules_; }
  const std::vector<Vec3>& positions() const { return X_; }  // X^n
  // Writable for setting an initial state; call initialize() afterwards (U^n is derived from X^n).
  std::vector<Vec3>& positions() { return X_; }
  const std::vector<Vec3>& velocities() const { return U_; }  // U^n = J(X^n) u^n
  const std::vector<Vec3>& forces() const { return F_; }      // F^{n-1/2} of the last step
  const std::vector<Vec3>& half_step_velocities() const { return U_half_; }  // U^{n-1/2}
  const FaceField& body_force() const { return f_; }                         // f^{n-1/2}, dyn/cm^3
  const std::vector<StructureRange>& structures() const { return structures_; }
  const std::vector<HeldStructure>& held_structures() const { return held_; }
  const StructureRange& structure(const std::string& name) const;
  const LagrangianForces& lagrangian_forces() const { return forces_; }
  const std::vector<Kernel>& marker_kernels() const { return kernel_; }
  // Stored elastic energy of the structures at X^n (erg).
  double energy() const { return forces_.energy(X_); }
  const IBStageTimes& times() const { return times_; }
  // Per-stage table in ns per marker-step (and total ms per step).
  std::string timing_table() const;

 private:
  void predict_markers(double dt);
  void compute_forces();
  void spread_forces();
  void interpolate_half_step(const FluidInterface& fluid);
  void correct_markers(double dt);
  void prepare_stencils(const std::vector<Vec3>& X);

  MacGrid grid_;
  GhostRules rules_;
  SpreadInterpolate transfer_;
  LagrangianForces forces_;
  std::vector<StructureRange> structures_;
  std::vector<HeldStructure> held_;
  std::vector<Kernel> kernel_;  // per marker
  std::vector<Vec3> X_, U_, X_half_, U_half_, F_, F_ext_;
  FaceField f_;
  bool initialized_ = false;
  IBStageTimes times_;
};

// Raises k to kappa_factor x 0.25 rho/dt on the DOFs of every held structure of `ib`
// (hold_near_points); returns one line per structure for the run log.
std::vector<std::string> apply_held_damping(const IBMethod& ib, double rho, double dt,
                                            DampingField& k);

}  // namespace hv::fsi::ib
