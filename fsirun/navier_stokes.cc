// Placeholder translation unit; the solver lands here (issue 5).
#include "fsirun/fluid_interface.h"
