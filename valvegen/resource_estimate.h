// What valvegen needs at mesh size N, checked before any work so that a case too large for
// the machine is refused at once (with the estimate) instead of dying in an allocation or
// after minutes of solving: the peak resident memory and the size of the valve directory.
// Both grow like N^2 (the mesh has about N^2 / 2 nodes per leaflet); the coefficients are
// fitted to measurements at N = 96, 192 and 384 and rounded up.
#pragma once

namespace hv::valvegen {

double peak_memory_bytes(int N);
double valve_directory_bytes(int N);

// The machine's physical memory in bytes (0 if unknown).
double physical_memory_bytes();

}  // namespace hv::valvegen
