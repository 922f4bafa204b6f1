// Taylor-Green on 32/64/128 with centred convection: the full 1.8-2.2 window for u
// and p in L2 and max on the finer pair. (With the default upwind-biased scheme the velocity
// error of this special flow mixes a third-order convection error with the second-order rest
// and is non-monotone: measured u L2 1.3e-4, 3.2e-6, 3.5e-6 on 32/64/128, not temporal - the
// same to 1 % with dt/4; centred convection gives 1.18e-4, 2.96e-5, 7.39e-6, order 2.00.)
#define HV_TG_FINE 1
#include "taylor_green_test.cc"

namespace hv::fsi {
namespace {
TEST(FluidTaylorGreenFine, CentredConvectionSecondOrder) {
  report_and_check({32, 64, 128}, ConvectionScheme::kCentred2, /*u_upper_bound=*/true);
}
}  // namespace
}  // namespace hv::fsi
