// Units: cgs everywhere inside (cm, g, s, dyn, dyn/cm^2, ml = cm^3).
// mmHg and ml/s appear only at the edges (YAML keys, CSV columns, reports) and are
// converted with these constants.
#pragma once

namespace hv::units {

inline constexpr double kDynPerCm2PerMmHg = 1333.22368;  // 1 mmHg in dyn/cm^2
inline constexpr double kPi = 3.14159265358979323846;

inline constexpr double mmhg_to_cgs(double p_mmHg) { return p_mmHg * kDynPerCm2PerMmHg; }
inline constexpr double cgs_to_mmhg(double p_cgs) { return p_cgs / kDynPerCm2PerMmHg; }
inline constexpr double mm_to_cm(double x_mm) { return 0.1 * x_mm; }

}  // namespace hv::units
