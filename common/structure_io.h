// IBAMR structure files (fsi-spec.md §7, valvegen-spec.md §6.6): .vertex, .spring, .target,
// .beam, .inst. Indices are 0-based and local to the structure. Lines may carry a '#'
// comment; blank text after '#' is ignored.
//
// Readers check: the count line, count == number of data lines, every number finite,
// every index in range of the vertex count (pass n_vertices < 0 to skip that check),
// kappa >= 0 and rest >= 0. Failures throw InputError "file:line: what".
// Writers use %.14f like the reference generator and write atomically.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

namespace hv {

using Vec3 = Eigen::Vector3d;

struct Spring {
  int i = 0, j = 0;           // vertex indices (written smaller first)
  double kappa = 0.0;         // fn 0: dyn/cm; fn 2/3: dyn
  double rest = 0.0;          // rest length, cm
  int fn = 0;                 // IBAMR force function index (0 linear, 2 circ, 3 radial)
  std::vector<double> extra;  // extra parameters after fn (params[2..])
  std::string comment;        // text after '#', without the '#'
  int line = 0;               // line of the .spring file it was read from (0: not read)
};

struct Target {
  int idx = 0;
  double kappa = 0.0;  // dyn/cm
  double eta = 0.0;    // damping, dyn s/cm (column written only if > 0)
};

struct Beam {
  int prev = 0, master = 0, next = 0;
  double bend = 0.0;
  bool has_curvature = false;
  Vec3 curvature = Vec3::Zero();
};

struct InstPoint {
  int vertex = 0;  // vertex index
  int meter = 0;   // meter index (local to the file)
  int node = 0;    // node index along the meter loop
};

struct Instruments {
  std::vector<std::string> meter_names;
  std::vector<InstPoint> points;
};

std::vector<Vec3> read_vertex_file(const std::string& path);
std::vector<Spring> read_spring_file(const std::string& path, long n_vertices = -1);
std::vector<Target> read_target_file(const std::string& path, long n_vertices = -1);
std::vector<Beam> read_beam_file(const std::string& path, long n_vertices = -1);
Instruments read_inst_file(const std::string& path, long n_vertices = -1);

void write_vertex_file(const std::string& path, const std::vector<Vec3>& x);
void write_spring_file(const std::string& path, const std::vector<Spring>& s);
void write_target_file(const std::string& path, const std::vector<Target>& t);
void write_beam_file(const std::string& path, const std::vector<Beam>& b);
void write_inst_file(const std::string& path, const Instruments& inst);

// All files of one structure "<dir>/<name>.*"; missing optional files give empty vectors.
struct Structure {
  std::string name;
  std::vector<Vec3> vertices;
  std::vector<Spring> springs;
  std::vector<Target> targets;
  std::vector<Beam> beams;
  Instruments instruments;
};
// Requires <name>.vertex; reads .spring/.target/.beam/.inst when present.
Structure read_structure(const std::string& dir, const std::string& name);
void write_structure(const std::string& dir, const Structure& s);

}  // namespace hv
