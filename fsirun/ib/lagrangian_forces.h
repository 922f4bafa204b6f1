// Lagrangian (nodal) forces of the structures (fsi-spec.md §4.4, IBStandardForceGen), in dyn:
//
//   spring (master m, slave s): D = X_s - X_m, R = |D|, T = f_fn(R), F_m += T D/R, F_s -= T D/R
//     fn 0 linear:              T = kappa (R - L0)                        (kappa dyn/cm)
//     fn 2, 3 exponential fibre: T = kappa (exp(b (R/L0 - 1)) - 1), R > L0; else 0  (kappa dyn)
//                               b = b_circ (fn 2) or b_rad (fn 3), from the valve manifest
//     fn 4 compressive only:    T = kappa (R/L0 - 1) for R < L0; else 0   (kappa dyn)
//   target point:  F += kappa (X_target - X) - eta U      (X_target fixed, kappa dyn/cm)
//   beam (p, m, q, K, c): G = K (X_q + X_p - 2 X_m - c), F_m += 2G, F_p -= G, F_q -= G
//
// and the stored energy whose negative gradient these are:
//   fn 0: kappa/2 (R - L0)^2;  fn 2/3: kappa [L0/b (exp(b(R/L0 - 1)) - 1) - (R - L0)] for R > L0;
//   fn 4: kappa L0/2 (R/L0 - 1)^2 for R < L0;  target: kappa/2 |X_target - X|^2;  beam: K/2 |X_q +
//   X_p - 2X_m - c|^2.
//
// Storage: flat arrays (structure of arrays), springs grouped by law so the hot loop has no
// per-spring branch on the law or virtual call. Vertex indices are global marker indices.
// compute() is deterministic: spring and beam terms are evaluated in parallel into per-element
// buffers and accumulated serially in file order.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

namespace hv {
struct Spring;
struct Target;
struct Beam;
}  // namespace hv

namespace hv::fsi::ib {

using Vec3 = Eigen::Vector3d;

// Springs of one force function (and one exponential rate).
struct SpringGroup {
  int fn = 0;    // 0, 2, 3 or 4
  double b = 0;  // exponential rate (fn 2, 3)
  std::vector<uint32_t> master, slave;
  std::vector<double> kappa, rest;
  size_t size() const { return master.size(); }
};

struct TargetSet {
  std::vector<uint32_t> idx;
  std::vector<double> kappa, eta;
  std::vector<Vec3> anchor;  // X_target
  size_t size() const { return idx.size(); }
};

struct BeamSet {
  std::vector<uint32_t> prev, master, next;
  std::vector<double> bend;
  std::vector<Vec3> curvature;
  size_t size() const { return master.size(); }
};

class LagrangianForces {
 public:
  // Springs of one structure whose vertices start at global index `offset`. Functions other
  // than 0, 2, 3, 4 and fn 2/3/4 springs with zero rest length are rejected
  // (std::invalid_argument naming the spring as "label:line"; label is the .spring file the
  // springs came from, or a name); fn 2/3 need b > 0 for their law.
  void add_springs(const std::vector<hv::Spring>& springs, uint32_t offset, double b_circ,
                   double b_rad, const std::string& label);
  // Targets of one structure: anchors are the (already placed) vertex positions X[offset + idx].
  void add_targets(const std::vector<hv::Target>& targets, uint32_t offset,
                   const std::vector<Vec3>& X);
  void add_beams(const std::vector<hv::Beam>& beams, uint32_t offset);

  // F = total Lagrangian force at positions X with marker velocities U (target damping).
  // F is resized to X.size().
  void compute(const std::vector<Vec3>& X, const std::vector<Vec3>& U, std::vector<Vec3>& F);
  // Stored elastic energy at X (erg).
  double energy(const std::vector<Vec3>& X) const;

  const std::vector<SpringGroup>& spring_groups() const { return groups_; }
  const TargetSet& targets() const { return targets_; }
  const BeamSet& beams() const { return beams_; }
  size_t n_springs() const;

  // Tension of one spring law at length R (dyn), for tests and reports.
  static double tension(int fn, double kappa, double rest, double b, double R);
  static double spring_energy(int fn, double kappa, double rest, double b, double R);

 private:
  SpringGroup& group(int fn, double b);
  std::vector<SpringGroup> groups_;
  TargetSet targets_;
  BeamSet beams_;
  std::vector<Vec3> spring_buffer_;  // T D/R per spring, all groups back to back
  std::vector<Vec3> beam_buffer_;    // G per beam
};

}  // namespace hv::fsi::ib
