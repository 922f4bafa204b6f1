// Direct solve of the 7-point Poisson problem  A x = b,  A = -L_h (SPD or SPSD), on the cell
// centres of a uniform box whose faces are each uniformly Neumann, Dirichlet or periodic
// (homogeneous; the caller moves inhomogeneous Dirichlet values into b).
//
// Per axis the 1-D operator is diagonalised by an FFTW real-to-real transform (cell-centred
// unknowns, the boundary halfway between the last cell centre and its ghost):
//   periodic          R2HC / HC2R       theta_k = 2 pi f(k) / n (f = halfcomplex frequency)
//   Neumann-Neumann   REDFT10 / REDFT01 theta_k = pi k / n
//   Dirichlet-Dir.    RODFT10 / RODFT01 theta_k = pi (k + 1) / n
//   Neumann-Dirichlet REDFT11 (self)    theta_k = pi (k + 1/2) / n
//   Dirichlet-Neum.   RODFT11 (self)    theta_k = pi (k + 1/2) / n
// and A has the exact eigenvalues  lambda = sum_axes (2 - 2 cos theta) / h^2.
// A zero eigenvalue (no Dirichlet face) gets the zero mode set to 0 (mean-free solution), or,
// with regularize_zero_mode, 1/lambda_min of the other modes, which keeps the inverse SPD for
// use as a preconditioner.
#pragma once

#include <array>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "fsirun/fluid/type4_transform.h"

namespace hv::fsi {

enum class AxisBc {
  kPeriodic,
  kNeumannNeumann,
  kDirichletDirichlet,
  kNeumannDirichlet,
  kDirichletNeumann
};

// FFTW wisdom (the plans FFTW_MEASURE chose), so a resumed run plans exactly as the run it
// continues (bit-identical restart with fftw_planner: measure). import: false when the
// file is missing or unreadable. Both hold the planner lock.
bool import_fftw_wisdom(const std::string& path);
std::string export_fftw_wisdom();
// FFTW's planner is not thread-safe: every plan made or destroyed in fsirun holds this lock.
std::mutex& fftw_planner_mutex();
// fftw_init_threads() the first time (call with the planner lock held).
void fftw_init_threads_once();

class TransformPoisson {
 public:
  // planner_measure: FFTW_MEASURE (faster plans, chosen by timing, so not bit-reproducible
  // from run to run) instead of FFTW_ESTIMATE (deterministic).
  // type4: where every axis is Neumann-Dirichlet or Dirichlet-Neumann with an even length,
  // transform with Type4Transform3D (type4_transform.h, 3-4x faster than FFTW's r2r plans).
  TransformPoisson(std::array<int, 3> n, double h, std::array<AxisBc, 3> bc,
                   bool regularize_zero_mode = false, bool planner_measure = false,
                   bool type4 = true);
  ~TransformPoisson();
  TransformPoisson(const TransformPoisson&) = delete;
  TransformPoisson& operator=(const TransformPoisson&) = delete;

  // x = A^{-1} b (x fastest layout); b and x may alias. Equals forward_scaled(b) then
  // backward(x), bit for bit.
  void solve(const double* b, double* x);
  // The two halves of solve(), for callers that edit the spectrum in between (the capacitance
  // correction, pressure_solver.h): spectrum() = scale() Lambda^{-1} F b after forward_scaled,
  // x = B spectrum() after backward. F and B are the unnormalised FFTW transforms (B F =
  // I / scale()), tensor products of the 1-D transforms of transform_matrix().
  void forward_scaled(const double* b);
  // F b alone (the spectrum before the division by the eigenvalues, which the caller then
  // does: spectrum()[m] *= scaled_inverse()[m] for every mode m gives forward_scaled's
  // bits). Not for a singular operator (its zero mode needs forward_scaled).
  void forward_unscaled(const double* b);
  void backward(double* x);
  double* spectrum() { return buf_; }
  const double* spectrum() const { return buf_; }
  double scale() const { return scale_; }
  // scale() / lambda per mode (spectrum layout): the division of every solve, tabulated once.
  const double* scaled_inverse() const { return sinv_.data(); }
  // uses_type4() only: backward() with work fused into the transform's first pass
  // (Type4Transform3D::execute_after): before_plane(k, spectrum()) may change the spectrum's
  // z plane k right before it is transformed back. Bit-identical to doing that work apart.
  template <class BeforePlane>
  void backward_fused(double* x, BeforePlane before_plane);
  // The dense 1-D transform of axis a as an n x n row-major matrix M[k * n + j]: forward
  // (F: spectrum index k, cell j) or backward (B: cell index k, spectrum j).
  std::vector<double> transform_matrix(int a, bool forward) const;
  bool singular() const { return singular_; }
  // The 1-D eigenvalues (2 - 2 cos theta_k) / h^2 of axis a, and the matching orthonormal
  // eigenvectors psi_k(i) (row k: psi[k * n + i]), so that A^{-1} = sum_k psi_k psi_k^T / lambda_k
  // with psi_k = psi_kx (x) psi_ky (x) psi_kz (singular: the zero mode excluded).
  const std::vector<double>& eigenvalues(int a) const { return lambda_[a]; }
  std::vector<double> eigenvectors(int a) const;
  std::array<AxisBc, 3> bc() const { return bc_; }
  bool uses_type4() const { return type4_ != nullptr; }

 private:
  void transform_forward(const double* b);  // spectrum = F b
  std::array<int, 3> n_;
  std::array<AxisBc, 3> bc_;
  std::array<std::vector<double>, 3> lambda_;  // 1-D eigenvalues (2 - 2 cos theta) / h^2
  double scale_ = 1.0;                         // 1 / (product of the transform normalisations)
  std::vector<double> sinv_;                   // scale_ / lambda per mode (inf at a zero mode)
  double zero_mode_inverse_ = 0.0;
  bool singular_ = false;
  double* buf_ = nullptr;
  void* forward_ = nullptr;
  void* backward_ = nullptr;
  std::unique_ptr<Type4Transform3D> type4_;  // replaces both plans where it applies
};

template <class BeforePlane>
void TransformPoisson::backward_fused(double* x, BeforePlane before_plane) {
  type4_->execute_after(buf_, x, before_plane);
}

}  // namespace hv::fsi
