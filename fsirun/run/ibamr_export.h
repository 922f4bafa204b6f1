// `fsirun RUN.yaml --export-ibamr DIR [--overwrite]`: the aortic case of a run file as an input
// deck for the reference's explicit IB driver, so that a case that outgrows one machine runs on
// IBAMR (MPI, adaptive refinement) with the same grid, fluid, time step, boundary model, LV
// waveform, Windkessel and structures.
//
// Target: main_aorta.cpp of alexkaiser/heart_valves at 8e666fd (fsi-spec.md §0; built with
// USE_CIRC_MODEL_AORTA and ENABLE_INSTRUMENTS, as its source defines them), on IBAMR 0.13.0
// (June 2023; fsi-spec.md's review checked mainline of that month, 20a0c1a91). Run as
//   mpirun -np <ranks> main_aorta input_aortic -velocity_ksp_type cg -velocity_pc_type none
//       -velocity_ksp_max_it 1 -velocity_ksp_norm_type none        (one command line)
// from DIR (the driver and IBStandardInitializer read every file from the working folder).
//
// DIR gets:
//   input_aortic                  the deck: the top-level keys the driver reads (MU, RHO, DT,
//                                 CYCLE_DURATION, R_proximal, C, R_distal, P_aorta_0_MMHG, the
//                                 file names, MAX_RESTART_TO_WRITE) and the databases IBAMR reads
//                                 (CartesianGeometry, INSStaggeredHierarchyIntegrator,
//                                 IBHierarchyIntegrator, IBMethod, IBStandardInitializer, Main,
//                                 GriddingAlgorithm, ...), values written out as literals
//   fourier_coeffs_ventricle.txt  P_LV(t) in the reference's format (lv_waveform.h)
//   lvot_bdry.vertex, aorta_bdry.vertex   the vessel's inlet and outlet rings
//   <structure>.vertex            every structure of `structures:`, placed as fsirun places it
//                                 (its transform or the valve mount); its .spring, .target,
//                                 .beam and .inst copied unchanged from its folder
//   vessel_wall.vertex/.target    the vessel wall as the reference's target points (the
//                                 `vessel.targets` layers), also the driver's VESSEL_FILENAME
//                                 for the damping outside the vessel
// The driver fixes what the run file may not change: inlet on the +x face and outlet on +z,
// the other lower faces zero traction, spring functions 2 and 3 with b = 57.456509400487398 and
// 22.397200094241359, the Windkessel start-up (P_Ao = P_LV until 0.1 t_on, the ramp from
// P_LV(t_on / 2), the RCR from t_on = 0.2 s), one kernel for all structures, no closed-valve
// wall. A run file outside that is refused. What fsirun does differently (its convection and
// viscous scheme, the projection, the damping wall, a side-of-mesh mask, Darcy region, held
// structures) is listed in the deck's header and printed: the deck carries the reference's
// choice there.
//
// The whole run file is validated first (RunFile::parse, fsirun/run/run_file.h, and the IB parser);
// a bad file, or one the driver cannot express, gives one line naming file:line:col and key, exit
// 2, and nothing is written. A DIR that is not empty needs --overwrite.
#pragma once

#include <string>
#include <vector>

namespace hv::fsi {

// The constants main_aorta.cpp and CirculationModel_aorta.cpp compile in.
struct IbamrDriverConstants {
  static constexpr double kBCirc = 57.456509400487398;  // spring function 2
  static constexpr double kBRad = 22.397200094241359;   // spring function 3
  static constexpr double kRcrOnTime_s = 0.2;           // main_aorta.cpp rcr_on_time
  static constexpr double kEqualFraction = 0.1;         // P_Ao = P_LV while t < 0.1 t_on
  static constexpr double kRampStartFraction = 0.5;     // the ramp starts from P_LV(t_on / 2)
};

struct IbamrExportResult {
  std::vector<std::string> files;        // written, relative to DIR
  std::vector<std::string> differences;  // what the deck carries instead of the run's choice
};

// Validates config_path and writes DIR; throws hv::InputError (nothing written) when the run
// file is bad or the driver cannot express it.
IbamrExportResult export_ibamr(const std::string& config_path, const std::string& dir,
                               bool overwrite);

// main.cc's --export-ibamr: export_ibamr, then the files and the differences on stdout; the
// process exit code.
int run_export_ibamr(const std::string& config_path, const std::string& dir, bool overwrite);

}  // namespace hv::fsi
