// Valve mesh of valvegen-spec.md §1: index space, boundary sets, skeleton, initial guess.
//
// Index space (0-based here; the spec is 1-based): column j in [0, j_max), row k in [0, k_max),
// node id = k * j_max + j (the manifest's layer block layout). Column j has the angle
// theta_j = 2 pi (j + 1) / N. Leaflet l (0-based) owns columns [l N_each, (l+1) N_each - 1);
// its closing commissure column is (l+1) N_each - 1. k = 0 is the annulus, k_max - 1 the free edge.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <vector>

namespace hv::valvegen {

using Vec3 = Eigen::Vector3d;

// Skeleton (§1.3): constant radius, cubic annulus scallop, commissure tip height.
struct Skeleton {
  double r = 1.25;    // cm, annulus (= sinus = aorta) radius
  double h1 = 1.125;  // cm, annulus height at the commissures above the nadirs (0.9 r)
  double hc = 0.625;  // cm, commissure tip height above h1 (0.5 r)
  double h_total() const { return h1 + hc; }
};

class ValveMesh {
 public:
  // N must be a positive multiple of 12 (§1.1 corrected) and divisible by n_leaflets.
  ValveMesh(int N, int n_leaflets, const Skeleton& skel);

  int N() const { return N_; }
  int n_leaflets() const { return n_leaflets_; }
  int n_each() const { return n_each_; }
  int j_max() const { return j_max_; }
  int k_max() const { return k_max_; }
  double du() const { return 1.0 / N_; }
  const Skeleton& skeleton() const { return skel_; }

  int node(int j, int k) const { return k * j_max_ + j; }
  int col(int n) const { return n % j_max_; }
  int row(int n) const { return n / j_max_; }
  int n_nodes() const { return j_max_ * k_max_; }
  int j_next(int j) const { return j + 1 == j_max_ ? 0 : j + 1; }
  int j_prev(int j) const { return j == 0 ? j_max_ - 1 : j - 1; }
  double theta(int j) const;
  bool is_commissure_column(int j) const { return (j + 1) % n_each_ == 0; }
  // Leaflet (0-based) of a non-commissure column.
  int leaflet_of(int j) const { return (j + 1) / n_each_; }

  // Boundary set. Default (§1.2): annulus row and commissure columns.
  const std::vector<char>& is_bc() const { return is_bc_; }
  void set_bc(int n, bool bc) { is_bc_[n] = bc; }
  void set_free_edge_bc(bool bc);
  // Interior nodes in unknown order (k outer, j inner) and the inverse map (-1 for bc).
  const std::vector<int>& interior() const { return interior_; }
  const std::vector<int>& unknown_of() const { return unknown_of_; }
  void rebuild_interior();

  // Positions, one per node.
  std::vector<Vec3> X;

  // §1.4: annulus, commissure columns, "V" free edge, straight radial interpolation.
  void build_initial_guess();
  // z of the annulus scallop at column j: h1 * 8 |s - 1/2|^3, s = mod(j+1, N_each)/N_each.
  double annulus_z(int j) const;

 private:
  int N_, n_leaflets_, n_each_, j_max_, k_max_;
  Skeleton skel_;
  std::vector<char> is_bc_;
  std::vector<int> interior_, unknown_of_;
};

}  // namespace hv::valvegen
