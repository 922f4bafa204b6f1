// The host's memory bandwidth, measured in the same process as a timing, so that a stage's time
// can be stated as a multiple of its bandwidth floor (performance.md: machines of the same kind
// differ by 3x in bandwidth; a time from one host says nothing about another).
//
// STREAM triad a[i] = b[i] + s c[i] over three arrays much larger than the last-level cache,
// counted as STREAM does: 24 bytes per element (two reads, one write; the write-allocate read
// is not counted). The best of several passes within the time budget is taken.
//   floor_s(bytes) = bytes / triad_bytes_per_s: the time a pass that streams `bytes` through
//   memory cannot beat on this host.
#pragma once

#include <cstddef>

namespace hv {

struct TriadBandwidth {
  double bytes_per_s = 0.0;  // best pass
  double median_bytes_per_s = 0.0;
  int passes = 0;
  int threads = 1;
  size_t array_bytes = 0;  // per array
  double floor_s(double bytes) const { return bytes_per_s > 0 ? bytes / bytes_per_s : 0.0; }
};

// Runs triad passes on `threads` OpenMP threads (1 for a single-thread timing) over three
// arrays of array_bytes each until budget_s has passed (at least 3 passes).
TriadBandwidth measure_triad_bandwidth(int threads = 1, double budget_s = 0.3,
                                       size_t array_bytes = size_t(64) << 20);

}  // namespace hv
