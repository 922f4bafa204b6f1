// Three-dimensional type-IV cosine / sine transform (FFTW's REDFT11 / RODFT11 on every axis),
// the pressure solve's transform when every axis is Neumann-Dirichlet or Dirichlet-Neumann
// (the aortic box: traction on the lower faces, walls or openings on the upper ones).
//
// FFTW's own r2r plans for these kinds run 3-4x slower than a real FFT of the same size. This
// builds each 1-D transform of even length n = 2M from
// one complex FFT of length M with pre- and post-twiddles:
//   DCT-IV  C_k = sum_j x_j cos(pi (j + 1/2)(k + 1/2) / n):
//     z_m = (x_{2m} - i x_{n-1-2m}) e^{i pi m / n},  Z_p = sum_m z_m e^{2 pi i m p / M},
//     W_p = e^{i pi (p + 1/4) / n} Z_p,  C_{2p} = Re W_p,  C_{n-1-2p} = Im W_p;
//   DST-IV  S_k = (-1)^k DCT-IV(x reversed)_k: the same with x_{2m} and x_{n-1-2m} swapped
//     and S_{n-1-2p} = -Im W_p;
// and FFTW's REDFT11 / RODFT11 are 2 C and 2 S (so the result equals FFTW's to round-off
// and the solver's normalisation is unchanged). Each transform is self-inverse up to 2n.
//
// Memory passes: one over z planes (the x rows, then the y lines, of a plane held in cache;
// read from the input, written to the output) and one over y rows (the z lines of an x-z
// slice, in place in the output), each line set going through a per-thread
// complex buffer and one batched FFTW plan. Threads take whole planes or rows, so the result
// does not depend on the thread count.
#pragma once

#include <array>
#include <cstddef>
#include <vector>

namespace hv::fsi {

class Type4Transform3D {
 public:
  // sine[a]: RODFT11 along axis a (else REDFT11); n[a] even and >= 2 (supported() says).
  // planner_measure: FFTW_MEASURE for the batched complex plans (else FFTW_ESTIMATE). FFTW's
  // planner is not thread-safe: construct and destroy where nothing else plans (TransformPoisson
  // holds its planner lock).
  Type4Transform3D(std::array<int, 3> n, std::array<bool, 3> sine, bool planner_measure);
  ~Type4Transform3D();
  Type4Transform3D(const Type4Transform3D&) = delete;
  Type4Transform3D& operator=(const Type4Transform3D&) = delete;

  static bool supported(std::array<int, 3> n);
  // The AVX2 path (x-row twiddles as 4-wide vectors) is taken where the CPU has AVX2; both
  // paths give the same numbers. Tests switch it off to compare (not thread-safe).
  static bool vector_path();
  static void set_vector_path_for_tests(bool on);
  // out = (T_z (x) T_y (x) T_x) in, x fastest; in and out may be the same array (in place).
  void execute(const double* in, double* out) const;
  void execute(double* a) const { execute(a, a); }
  // execute() with work fused into its first pass (no sweep of its own): before_plane(k, in)
  // runs on the z plane k of in (which it may change) right before its x and y lines, on the
  // thread that transforms the plane.
  template <class BeforePlane>
  void execute_after(double* in, double* out, BeforePlane before_plane) const;

 private:
  struct Twiddles {
    std::vector<double> pre_c, pre_s, post_c, post_s;  // e^{i pi m / n}, 2 e^{i pi (p + 1/4) / n}
  };
  std::array<int, 3> n_;
  std::array<bool, 3> sine_;
  std::array<Twiddles, 3> tw_;
  int threads_ = 1;
  std::vector<double*> buf_;  // per thread, interleaved complex
  void* plan_x_ = nullptr;    // ny rows of M_x, contiguous
  void* plan_y_ = nullptr;    // nx lines of M_y, stride nx
  void* plan_z_ = nullptr;    // nx lines of M_z, stride nx
  void plane_pass(const double* in, double* out, double* buf) const;  // dispatches:
  void plane_pass_avx2(const double* in, double* out, double* buf) const;
  template <bool kVec>
  void plane_pass_t(const double* in, double* out, double* buf) const;
  bool parallel() const;                               // threads worth starting for this size
  double* buffer() const;                              // the calling thread's buffer
  void row_pass(double* a, int j, double* buf) const;  // dispatches:
  void row_pass_avx2(double* a, int j, double* buf) const;
  template <bool kVec>
  void row_pass_t(double* a, int j, double* buf) const;
};

template <class BeforePlane>
void Type4Transform3D::execute_after(double* in, double* out, BeforePlane before_plane) const {
  const int nx = n_[0], ny = n_[1], nz = n_[2];
  const bool par = parallel();
  const std::size_t plane = std::size_t(nx) * ny;
#pragma omp parallel for schedule(static) num_threads(threads_) if (par)
  for (int k = 0; k < nz; ++k) {
    before_plane(k, in);
    plane_pass(in + std::size_t(k) * plane, out + std::size_t(k) * plane, buffer());
  }
#pragma omp parallel for schedule(static) num_threads(threads_) if (par)
  for (int j = 0; j < ny; ++j) row_pass(out, j, buffer());
}

}  // namespace hv::fsi
