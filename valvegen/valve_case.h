// A valve case: every input of the generator, read from one YAML file through hv::ParamMap
// (unknown keys are errors; messages name file:line:col and the key). Units in the key names
// where they are not cgs-obvious (pressure_mmHg, *_cm).
#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>

#include "valvegen/ceres_settings.h"
#include "valvegen/design_law.h"
#include "valvegen/design_targets.h"
#include "valvegen/reference_config.h"
#include "valvegen/valve_mesh.h"

namespace hv::valvegen {

struct SolverConfig {
  std::string method = "ceres";            // loaded design solve: ceres | newton
  std::string relaxed_method = "newton";   // zero-pressure relaxation: newton | ceres
  std::string linear_solver = "sparselu";  // Newton sparse LU: sparselu | umfpack
  double tol_dyn = 1e-3;                   // on ||F||_2 (§2.4)
  int max_iterations = 200;                // Newton its per pressure value
  int max_halvings = 20;
  int extra_iterations = 2;
  int max_continuations = 100;  // loaded solve: increment reductions
  int max_continuations_relaxed = 6;
  int threads = 1;  // Ceres' Jacobian evaluation and linear algebra (the --threads flag)
  // Ceres' tuning (not case keys; valvegen_loaded_timing varies it). Its tol, iteration limits
  // and threads are replaced by the ones above (design_stage.h ceres_settings).
  CeresSettings ceres;
};

struct FreeEdgeConfig {
  std::optional<double> a_min_cm;  // clamp of the sin^2 offset (§4.2); absent = no clamp
  int respacing_iterations = 2000;
  double respacing_tol = 1e-10;
};

struct OutputConfig {
  std::string name;  // structure base name; default aortic_no_partition_<N>
  int layers = 3;
  double thickness_cm = 0.044;
  double scaffold_thickness_cm = 0.15;
};

struct Placement {  // x -> R x + t applied to all output vertices
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
  Eigen::Vector3d t = Eigen::Vector3d::Zero();
  bool identity = true;
};

struct ValveCase {
  std::string file;       // parameter file path
  std::string case_name;  // "name" key, default the file stem
  int N = 384;
  int n_leaflets = 2;
  Skeleton skeleton;
  DesignCoefficients design;
  ReferenceLaw reference;
  FreeEdgeConfig free_edge;
  SolverConfig solver;
  OutputConfig output;
  Placement placement;
  std::optional<DesignTargets> targets;  // design to targets (issue 8, design_targets.h)
  std::string resolved_yaml;             // every value as used (defaults included)
};

// Range of N (the key and the --N flag; also a multiple of 12).
inline constexpr int kMinN = 12, kMaxN = 4096;

// Reads and validates the case; N_override (the --N flag, checked like the key) replaces N.
// Throws hv::InputError.
ValveCase load_valve_case(const std::string& path,
                          std::optional<long long> N_override = std::nullopt);

}  // namespace hv::valvegen
