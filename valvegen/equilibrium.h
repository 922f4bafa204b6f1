// Nodal force balance of the leaflet mesh under pressure (valvegen-spec.md §2.2-2.3, §5).
//
// For each interior node X:
//   F(X) = p m (X_{j+} - X_{j-}) x (X_{k+} - X_{k-}) + sum_{links X-Y} f(|Y - X|) (Y - X)/|Y - X|
// with the one-sided pressure stencil (a missing neighbour is replaced by X itself; m = 1/4,
// 1/2, 1 for zero, one, two replaced directions). f is the law of the link (decreasing tension
// du T(L) for the design problem, the exponential law for the reference problem). The residual
// vector stacks F over the interior nodes in the mesh's unknown order (k outer, j inner).
//
// Jacobian: per link G = dF_X/dX = -f'(L) t t^T - (f(L)/L)(I - t t^T) with t = (Y-X)/L; block
// (X,X) += G, (X,Y) -= G, and by symmetry (Y,Y) += G, (Y,X) -= G; pressure blocks
// dF/dX_{j+} = -p m [B]x, dF/dX_{j-} = p m [B]x, dF/dX_{k+} = p m [A]x, dF/dX_{k-} = -p m [A]x.
#pragma once

#include <Eigen/Sparse>
#include <vector>

#include "valvegen/links.h"
#include "valvegen/valve_mesh.h"

namespace hv::valvegen {

using SparseMatrix = Eigen::SparseMatrix<double>;

// What the Newton / Ceres drivers need from a problem.
class NonlinearSystem {
 public:
  virtual ~NonlinearSystem() = default;
  virtual const ValveMesh& mesh() const = 0;
  virtual void set_pressure(double p) = 0;
  virtual double pressure() const = 0;
  // F over the interior nodes (size 3 * n_interior), X = positions of all nodes.
  virtual void residual(const std::vector<Vec3>& X, Eigen::VectorXd& F) const = 0;
  virtual void jacobian(const std::vector<Vec3>& X, SparseMatrix& J) const = 0;
};

// Pressure stencil of one interior node (§2.2 get_pressure_nbrs).
struct PressureStencil {
  int jp, jm, kp, km;  // node ids (possibly the node itself)
  double m;            // 1/4, 1/2 or 1
};
std::vector<PressureStencil> build_pressure_stencils(const ValveMesh& mesh);
// Same stencil for any node (bc nodes included), used for layer normals (§6.2).
PressureStencil pressure_stencil_of(const ValveMesh& mesh, int node);

template <class Law>
class Equilibrium final : public NonlinearSystem {
 public:
  // laws[i] belongs to links[i]. The mesh (bc set, unknown order) must outlive this object.
  Equilibrium(const ValveMesh& mesh, std::vector<Link> links, std::vector<Law> laws, double p);

  const ValveMesh& mesh() const override { return mesh_; }
  void set_pressure(double p) override { p_ = p; }
  double pressure() const override { return p_; }
  void residual(const std::vector<Vec3>& X, Eigen::VectorXd& F) const override;
  void jacobian(const std::vector<Vec3>& X, SparseMatrix& J) const override;

  const std::vector<Link>& links() const { return links_; }
  const std::vector<Law>& laws() const { return laws_; }
  const std::vector<PressureStencil>& stencils() const { return stencils_; }

 private:
  const ValveMesh& mesh_;
  std::vector<Link> links_;
  std::vector<Law> laws_;
  std::vector<PressureStencil> stencils_;
  double p_;
  // Jacobian pattern and the value slot of every emitted 3x3-block entry (built on first use).
  template <class Sink>
  void assemble_jacobian(const std::vector<Vec3>& X, Sink& sink) const;
  mutable SparseMatrix pattern_;
  mutable std::vector<int> pos_;
};

extern template class Equilibrium<DecreasingTension>;
extern template class Equilibrium<ExponentialLaw>;

}  // namespace hv::valvegen
