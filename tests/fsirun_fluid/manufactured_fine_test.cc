// The manufactured-solution test on 32/64/128 (slow label).
#define HV_MMS_FINE 1
#include "manufactured_test.cc"
