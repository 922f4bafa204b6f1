// Taylor-Green on 32/64/128 (slow): the asymptotic pair 64 -> 128 must show order 1.8-2.2
// for u and p in L2 and max.
#define HV_TG_FINE 1
#include "taylor_green_test.cc"

namespace hv::fsi {
namespace {
TEST(FluidTaylorGreenFine, AsymptoticSecondOrder) { report_and_check({32, 64, 128}, ConvectionScheme::kUpwindBiased3, /*u_upper_bound=*/false); }
}  // namespace
}  // namespace hv::fsi
