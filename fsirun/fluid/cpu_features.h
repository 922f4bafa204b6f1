// The CPU's vector extensions, for the hand-vectorised paths that pick AVX2 at run time
// (type4_transform.cc, symmetric_packed.cc, guard_scan.cc).
#pragma once

namespace hv::fsi {

// True where the CPU has AVX2. __builtin_cpu_init() first: a caller may run in a dynamic
// initializer, whose order against libgcc's own CPU detection is not guaranteed.
inline bool cpu_has_avx2() {
  static const bool has = (__builtin_cpu_init(), __builtin_cpu_supports("avx2"));
  return has;
}

}  // namespace hv::fsi
