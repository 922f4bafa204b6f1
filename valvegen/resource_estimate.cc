#include "valvegen/resource_estimate.h"

#include <unistd.h>

namespace hv::valvegen {

// Peak resident size of `valvegen params/valves/bicuspid_1.57d.yaml --N n` (GNU time): 28.5,
// 69.5 and 257 MB at N = 96, 192 and 384, i.e. about 20 MB + 1,750 bytes x N^2 (the sparse
// factorization of the loaded Jacobian dominates): 2,000 bytes x N^2 is above every point.
double peak_memory_bytes(int N) { return 20e6 + 2000.0 * double(N) * double(N); }

// The valve directory written (du -sb): 2.3, 10.2 and 54.2 MB at N = 96, 192 and 384.
double valve_directory_bytes(int N) { return 400.0 * double(N) * double(N); }

double physical_memory_bytes() {
  const long pages = sysconf(_SC_PHYS_PAGES), page = sysconf(_SC_PAGE_SIZE);
  return pages > 0 && page > 0 ? double(pages) * double(page) : 0.0;
}

}  // namespace hv::valvegen
