#include "fsirun/fluid/type4_transform.h"

#include <fftw3.h>
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <new>
#include <stdexcept>

#include "fsirun/fluid/cpu_features.h"
#include "fsirun/fluid/deterministic_sum.h"

namespace hv::fsi {

namespace {

constexpr double kPi = 3.14159265358979323846;

// z[m * zs + i] (complex, i < width) from the two real lines 2m and n-1-2m (line stride ls,
// i contiguous), for m < M.
inline void pre_twiddle(const double* x, long ls, int n, bool sine, int width, const double* pc,
                        const double* ps, double* z, long zs) {
  const int M = n / 2;
  for (int m = 0; m < M; ++m) {
    const double* lo = x + long(2 * m) * ls;
    const double* hi = x + long(n - 1 - 2 * m) * ls;
    const double* a = sine ? hi : lo;
    const double* b = sine ? lo : hi;
    const double c = pc[m], s = ps[m];
    double* out = z + 2 * long(m) * zs;
    for (int i = 0; i < width; ++i) {
      // (a - i b)(c + i s)
      out[2 * i] = a[i] * c + b[i] * s;
      out[2 * i + 1] = a[i] * s - b[i] * c;
    }
  }
}

// The real lines 2p and n-1-2p from W_p = post_p Z_p.
inline void post_twiddle(const double* z, long zs, int n, bool sine, int width, const double* pc,
                         const double* ps, double* x, long ls) {
  const int M = n / 2;
  const double sign = sine ? -1.0 : 1.0;
  for (int p = 0; p < M; ++p) {
    double* lo = x + long(2 * p) * ls;
    double* hi = x + long(n - 1 - 2 * p) * ls;
    const double c = pc[p], s = ps[p];
    const double* in = z + 2 * long(p) * zs;
    for (int i = 0; i < width; ++i) {
      const double zr = in[2 * i], zi = in[2 * i + 1];
      lo[i] = c * zr - s * zi;
      hi[i] = sign * (s * zr + c * zi);
    }
  }
}

// The same for one contiguous line of n values (the x rows): z[m] complex, m < M. kVec (the
// AVX2 path only): four m at a time as vectors (GCC vector extension; the compiler keeps the
// even / reversed-odd access scalar), the evens and the reversed odds picked by shuffles.
// The lane arithmetic is the scalar code's, so both paths give the same numbers. (Without
// AVX2 the 4-wide shuffles lower to scalar moves through memory and ran 2.5x slower.)
typedef double V4 __attribute__((vector_size(32)));
typedef long long I4 __attribute__((vector_size(32)));

template <bool kSine, bool kVec>
[[gnu::always_inline]] inline void pre_twiddle_row(const double* x, int n, const double* pc,
                                                   const double* ps, double* z) {
  const int M = n / 2;
  int m = 0;
  for (; kVec && m + 4 <= M; m += 4) {
    V4 f0, f1, g0, g1, c, s;
    std::memcpy(&f0, x + 2 * m, sizeof f0);  // x[2m .. 2m+7]
    std::memcpy(&f1, x + 2 * m + 4, sizeof f1);
    std::memcpy(&g0, x + (n - 8 - 2 * m), sizeof g0);  // x[n-8-2m .. n-1-2m]
    std::memcpy(&g1, x + (n - 4 - 2 * m), sizeof g1);
    std::memcpy(&c, pc + m, sizeof c);
    std::memcpy(&s, ps + m, sizeof s);
    const V4 even = __builtin_shuffle(f0, f1, I4{0, 2, 4, 6});  // x[2m + 2l]
    const V4 odd = __builtin_shuffle(g0, g1, I4{7, 5, 3, 1});   // x[n-1-2m-2l]
    const V4 a = kSine ? odd : even, b = kSine ? even : odd;
    const V4 re = a * c + b * s, im = a * s - b * c;
    const V4 o0 = __builtin_shuffle(re, im, I4{0, 4, 1, 5});
    const V4 o1 = __builtin_shuffle(re, im, I4{2, 6, 3, 7});
    std::memcpy(z + 2 * m, &o0, sizeof o0);
    std::memcpy(z + 2 * m + 4, &o1, sizeof o1);
  }
  for (; m < M; ++m) {
    const double a = kSine ? x[n - 1 - 2 * m] : x[2 * m];
    const double b = kSine ? x[2 * m] : x[n - 1 - 2 * m];
    z[2 * m] = a * pc[m] + b * ps[m];
    z[2 * m + 1] = a * ps[m] - b * pc[m];
  }
}

// x[2p] = Re W_p, x[n-1-2p] = +-Im W_p: with q = M-1-p, x[2q+1] is from W_{M-1-q}. Four q at
// a time: lo from W_q.., hi from the mirrored block W_{M-4-q}.. reversed, interleaved.
template <bool kSine, bool kVec>
[[gnu::always_inline]] inline void post_twiddle_row(const double* z, int n, const double* pc,
                                                    const double* ps, double* x) {
  const int M = n / 2;
  if (kVec && M % 4 == 0) {
    for (int q = 0; q < M; q += 4) {
      const int r = M - 4 - q;  // the mirrored block
      V4 z0, z1, y0, y1, cq, sq, cr, sr;
      std::memcpy(&z0, z + 2 * q, sizeof z0);
      std::memcpy(&z1, z + 2 * q + 4, sizeof z1);
      std::memcpy(&y0, z + 2 * r, sizeof y0);
      std::memcpy(&y1, z + 2 * r + 4, sizeof y1);
      std::memcpy(&cq, pc + q, sizeof cq);
      std::memcpy(&sq, ps + q, sizeof sq);
      std::memcpy(&cr, pc + r, sizeof cr);
      std::memcpy(&sr, ps + r, sizeof sr);
      const V4 zr = __builtin_shuffle(z0, z1, I4{0, 2, 4, 6}),
               zi = __builtin_shuffle(z0, z1, I4{1, 3, 5, 7});
      const V4 yr = __builtin_shuffle(y0, y1, I4{0, 2, 4, 6}),
               yi = __builtin_shuffle(y0, y1, I4{1, 3, 5, 7});
      const V4 lo = cq * zr - sq * zi;  // x[2q + 2l]
      V4 im = sr * yr + cr * yi;        // Im W_{r + l}: x[n-1-2(r+l)] = x[2(q+3-l)+1]
      if (kSine) im = -im;
      const V4 hi = __builtin_shuffle(im, I4{3, 2, 1, 0});  // x[2(q+l)+1]
      const V4 o0 = __builtin_shuffle(lo, hi, I4{0, 4, 1, 5});
      const V4 o1 = __builtin_shuffle(lo, hi, I4{2, 6, 3, 7});
      std::memcpy(x + 2 * q, &o0, sizeof o0);
      std::memcpy(x + 2 * q + 4, &o1, sizeof o1);
    }
    return;
  }
  for (int p = 0; p < M; ++p) {
    const double zr = z[2 * p], zi = z[2 * p + 1];
    x[2 * p] = pc[p] * zr - ps[p] * zi;
    const double im = ps[p] * zr + pc[p] * zi;
    x[n - 1 - 2 * p] = kSine ? -im : im;
  }
}

}  // namespace

bool Type4Transform3D::supported(std::array<int, 3> n) {
  for (int a = 0; a < 3; ++a)
    if (n[a] < 2 || n[a] % 2 != 0) return false;
  return true;
}

Type4Transform3D::Type4Transform3D(std::array<int, 3> n, std::array<bool, 3> sine,
                                   bool planner_measure)
    : n_(n), sine_(sine) {
  if (!supported(n))
    throw std::invalid_argument("type-IV transform: every axis needs an even length >= 2");
  for (int a = 0; a < 3; ++a) {
    const int M = n[a] / 2;
    Twiddles& t = tw_[a];
    t.pre_c.resize(M), t.pre_s.resize(M), t.post_c.resize(M), t.post_s.resize(M);
    for (int m = 0; m < M; ++m) {
      const double th = kPi * m / n[a];
      t.pre_c[m] = std::cos(th), t.pre_s[m] = std::sin(th);
      const double ph = kPi * (m + 0.25) / n[a];
      t.post_c[m] = 2.0 * std::cos(ph), t.post_s[m] = 2.0 * std::sin(ph);  // FFTW's factor 2
    }
  }
  const int nx = n[0], ny = n[1], nz = n[2];
  const size_t len =
      std::max(size_t(nx) * ny, size_t(nz) * nx);  // doubles: M_y nx or M_z nx complex
  threads_ = std::max(1, omp_get_max_threads());
  buf_.assign(threads_, nullptr);
  for (auto& b : buf_) {
    b = fftw_alloc_real(len);
    if (!b) throw std::bad_alloc();
  }
  const unsigned flags = planner_measure ? FFTW_MEASURE : FFTW_ESTIMATE;
  auto* c = reinterpret_cast<fftw_complex*>(buf_[0]);
  const int mx = nx / 2, my = ny / 2, mz = nz / 2;
  plan_x_ =
      fftw_plan_many_dft(1, &mx, ny, c, nullptr, 1, mx, c, nullptr, 1, mx, FFTW_BACKWARD, flags);
  plan_y_ =
      fftw_plan_many_dft(1, &my, nx, c, nullptr, nx, 1, c, nullptr, nx, 1, FFTW_BACKWARD, flags);
  plan_z_ =
      fftw_plan_many_dft(1, &mz, nx, c, nullptr, nx, 1, c, nullptr, nx, 1, FFTW_BACKWARD, flags);
  if (!plan_x_ || !plan_y_ || !plan_z_)
    throw std::runtime_error("FFTW could not plan the type-IV line transforms");
}

Type4Transform3D::~Type4Transform3D() {
  for (void* p : {plan_x_, plan_y_, plan_z_})
    if (p) fftw_destroy_plan(static_cast<fftw_plan>(p));
  for (double* b : buf_) fftw_free(b);
}

namespace {
bool g_vector_path = cpu_has_avx2();
}  // namespace

bool Type4Transform3D::vector_path() { return g_vector_path; }
void Type4Transform3D::set_vector_path_for_tests(bool on) { g_vector_path = on && cpu_has_avx2(); }

// The x rows, then the y lines, of one z plane (nx * ny doubles, x fastest), read from in
// and written to out (which may be in).
template <bool kVec>
[[gnu::always_inline]] inline void Type4Transform3D::plane_pass_t(const double* in, double* out,
                                                                  double* buf) const {
  const int nx = n_[0], ny = n_[1], mx = nx / 2;
  auto* c = reinterpret_cast<fftw_complex*>(buf);
  const Twiddles& tx = tw_[0];
  // x: row j -> buf[j * mx + m].
  for (int j = 0; j < ny; ++j) {
    const double* row = in + size_t(j) * nx;
    double* z = buf + 2 * size_t(j) * mx;
    if (sine_[0])
      pre_twiddle_row<true, kVec>(row, nx, tx.pre_c.data(), tx.pre_s.data(), z);
    else
      pre_twiddle_row<false, kVec>(row, nx, tx.pre_c.data(), tx.pre_s.data(), z);
  }
  fftw_execute_dft(static_cast<fftw_plan>(plan_x_), c, c);
  for (int j = 0; j < ny; ++j) {
    const double* z = buf + 2 * size_t(j) * mx;
    double* row = out + size_t(j) * nx;
    if (sine_[0])
      post_twiddle_row<true, kVec>(z, nx, tx.post_c.data(), tx.post_s.data(), row);
    else
      post_twiddle_row<false, kVec>(z, nx, tx.post_c.data(), tx.post_s.data(), row);
  }
  // y: lines of nx contiguous values, stride nx.
  const Twiddles& ty = tw_[1];
  pre_twiddle(out, nx, ny, sine_[1], nx, ty.pre_c.data(), ty.pre_s.data(), buf, nx);
  fftw_execute_dft(static_cast<fftw_plan>(plan_y_), c, c);
  post_twiddle(buf, nx, ny, sine_[1], nx, ty.post_c.data(), ty.post_s.data(), out, nx);
}

// The z lines of the x-z slice at y index j.
template <bool kVec>
[[gnu::always_inline]] inline void Type4Transform3D::row_pass_t(double* a, int j,
                                                                double* buf) const {
  const int nx = n_[0], ny = n_[1], nz = n_[2];
  auto* c = reinterpret_cast<fftw_complex*>(buf);
  const Twiddles& tz = tw_[2];
  const long plane = long(nx) * ny;
  double* x = a + size_t(j) * nx;
  pre_twiddle(x, plane, nz, sine_[2], nx, tz.pre_c.data(), tz.pre_s.data(), buf, nx);
  fftw_execute_dft(static_cast<fftw_plan>(plan_z_), c, c);
  post_twiddle(buf, nx, nz, sine_[2], nx, tz.post_c.data(), tz.post_s.data(), x, plane);
}

// The AVX2 path (picked at run time where the CPU has it): the x-row twiddles as 4-wide
// vectors, the line twiddles vectorised 4 wide by the compiler. No FMA in either path
// (AVX2 alone has none; -ffp-contract=off for this file), so both give the same numbers.
__attribute__((target("avx2"))) void Type4Transform3D::plane_pass_avx2(const double* in,
                                                                       double* out,
                                                                       double* buf) const {
  plane_pass_t<true>(in, out, buf);
}
__attribute__((target("avx2"))) void Type4Transform3D::row_pass_avx2(double* a, int j,
                                                                     double* buf) const {
  row_pass_t<true>(a, j, buf);
}

void Type4Transform3D::plane_pass(const double* in, double* out, double* buf) const {
  if (g_vector_path)
    plane_pass_avx2(in, out, buf);
  else
    plane_pass_t<false>(in, out, buf);
}

void Type4Transform3D::row_pass(double* a, int j, double* buf) const {
  if (g_vector_path)
    row_pass_avx2(a, j, buf);
  else
    row_pass_t<false>(a, j, buf);
}

bool Type4Transform3D::parallel() const {
  return use_threads(size_t(n_[0]) * n_[1] * n_[2]) && threads_ > 1;
}

double* Type4Transform3D::buffer() const { return buf_[omp_get_thread_num()]; }

void Type4Transform3D::execute(const double* in, double* out) const {
  const int nx = n_[0], ny = n_[1], nz = n_[2];
  const bool par = parallel();
  const size_t plane = size_t(nx) * ny;
#pragma omp parallel for schedule(static) num_threads(threads_) if (par)
  for (int k = 0; k < nz; ++k)
    plane_pass(in + size_t(k) * plane, out + size_t(k) * plane, buffer());
#pragma omp parallel for schedule(static) num_threads(threads_) if (par)
  for (int j = 0; j < ny; ++j) row_pass(out, j, buffer());
}

}  // namespace hv::fsi
