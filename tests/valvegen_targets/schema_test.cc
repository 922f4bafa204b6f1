#include "valvegen/design_targets.h"
#include <gtest/gtest.h>
namespace hv::valvegen {
TEST(TargetsSchema, Placeholder) { EXPECT_EQ(parse_multiple_of_d("1.5d").value(), 1.5); }
}
