// The valve manifest valve.yaml (architecture.md, "Valve directory").
//
// Written with YAML::Emitter through write_file_atomic; every double is written as the
// shortest decimal that reads back to the same bits (at most 17 significant digits), so a
// write -> read round trip is exact. Read through hv::ParamMap, so a bad manifest gives
// "file:line:col: key: what (expected ...)" and unknown keys are rejected. The free-form
// summary/provenance maps are enumerated from the raw YAML and each entry is then read through
// ParamMap, which keeps the located messages for them too.
#include "common/manifest.h"

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include <Eigen/Geometry>
#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "common/atomic_file.h"
#include "common/errors.h"
#include "common/params.h"

namespace hv {

namespace {

// Shortest round-trip decimal (fmt's default formatting of a double).
std::string exact(double v) { return fmt::format("{}", v); }

void emit_vec3(YAML::Emitter& e, const Eigen::Vector3d& v) {
  e << YAML::Flow << YAML::BeginSeq << exact(v.x()) << exact(v.y()) << exact(v.z()) << YAML::EndSeq;
}

// Consistency of the index map, shared by the reader (as a located InputError) and the writer
// (as invalid_argument): an empty key when `m` is consistent, else the key and what is wrong.
struct Problem {
  std::string key, what;
};

Problem check(const ValveManifest& m) {
  if (m.layer_offset.size() != size_t(m.layers))
    return {"layer_offset", "has " + std::to_string(m.layer_offset.size()) +
                                " entries but layers = " + std::to_string(m.layers)};
  if (m.j_max % m.n_leaflets != 0)
    return {"j_max", "j_max = " + std::to_string(m.j_max) +
                         " is not a multiple of n_leaflets = " + std::to_string(m.n_leaflets)};
  const long block = long(m.j_max) * m.k_max;  // vertices per layer
  for (int l = 0; l < m.layers; ++l) {
    if (m.layer_offset[l] < 0 || m.layer_offset[l] + block > m.n_vertices)
      return {"layer_offset", "layer " + std::to_string(l) + " block [" +
                                  std::to_string(m.layer_offset[l]) + ", " +
                                  std::to_string(m.layer_offset[l] + block) +
                                  ") does not fit in n_vertices = " + std::to_string(m.n_vertices)};
  }
  if (m.ring_offset + m.ring_count > m.n_vertices)
    return {"ring_count", "meter ring [" + std::to_string(m.ring_offset) + ", " +
                              std::to_string(m.ring_offset + m.ring_count) +
                              ") does not fit in n_vertices = " + std::to_string(m.n_vertices)};
  return {};
}

// Unit vector along v; empty `what` on success.
std::string unit(Eigen::Vector3d& v) {
  const double n = v.norm();
  if (!(n > 0.0) || !std::isfinite(n)) return "has zero length";
  v /= n;
  return "";
}

}  // namespace

ValveManifest read_manifest(const std::string& path) {
  std::string text;
  {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw InputError(path + ": cannot open file (expected the valve manifest valve.yaml)");
    std::stringstream ss;
    ss << in.rdbuf();
    text = ss.str();
  }
  ParamMap root = ParamMap::load_string(text, path);
  const YAML::Node raw = YAML::Load(text);  // parses: load_string succeeded on the same text

  ValveManifest m;
  m.format_version = int(root.integer("format_version", Range::closed(1, 1)));
  m.name = root.string("name");
  if (m.name.empty() || m.name.find('/') != std::string::npos)
    root.fail("name", "'" + m.name + "' is not a structure base name", "a file name without '/'");
  m.scaffold_name = root.string("scaffold_name", m.name + "_scaffold");
  m.units = root.choice("units", "cm", {"cm"});
  m.N = int(root.integer("N", Range::at_least(1)));
  m.n_leaflets = int(root.integer("n_leaflets", Range::at_least(1)));
  m.j_max = int(root.integer("j_max", Range::at_least(1)));
  m.k_max = int(root.integer("k_max", Range::at_least(1)));
  m.layers = int(root.integer("layers", Range::at_least(1)));
  const std::vector<double> offsets =
      root.numbers("layer_offset", size_t(m.layers), Range::non_negative());
  for (double o : offsets) {
    if (std::floor(o) != o)
      root.fail("layer_offset", "entry " + exact(o) + " is not an integer", "vertex indices");
    m.layer_offset.push_back(long(o));
  }
  m.ring_offset = root.integer("ring_offset", Range::non_negative());
  m.ring_count = root.integer("ring_count", Range::non_negative());
  m.n_vertices = root.integer("n_vertices", Range::at_least(1));
  m.thickness_cm = root.number("thickness_cm", Range::positive());

  ParamMap frame = root.map("annulus_frame");
  const auto c = frame.numbers("centre", 3);
  const auto n = frame.numbers("normal", 3);
  const auto r = frame.numbers("reference", 3);
  m.frame.centre = Eigen::Vector3d(c[0], c[1], c[2]);
  m.frame.normal = Eigen::Vector3d(n[0], n[1], n[2]);
  m.frame.reference = Eigen::Vector3d(r[0], r[1], r[2]);
  if (auto what = unit(m.frame.normal); !what.empty())
    frame.fail("normal", what, "a non-zero vector");
  if (auto what = unit(m.frame.reference); !what.empty())
    frame.fail("reference", what, "a non-zero vector");
  if (m.frame.normal.cross(m.frame.reference).norm() < 1e-9)
    frame.fail("reference", "is parallel to the normal", "a direction across the annulus axis");
  frame.done();

  m.annulus_diameter_cm = root.number("annulus_diameter_cm", Range::positive());
  ParamMap law = root.map("law");
  m.b_circ = law.number("b_circ", Range::non_negative());
  m.b_rad = law.number("b_rad", Range::non_negative());
  law.done();

  // Free-form maps: the keys come from the raw YAML, the values through ParamMap.
  auto free_form = [&](const char* key, auto read_value) {
    auto sub = root.optional_map(key);
    if (!sub) return;
    for (const auto& kv : raw[key]) {
      if (!kv.first.IsScalar())
        sub->fail("", "has a key that is not a name", "name: value entries");
      read_value(*sub, kv.first.Scalar());
    }
    sub->done();
  };
  free_form("summary", [&](ParamMap& p, const std::string& k) { m.summary[k] = p.number(k); });
  free_form("provenance",
            [&](ParamMap& p, const std::string& k) { m.provenance[k] = p.string(k); });
  root.done();

  if (const Problem p = check(m); !p.key.empty()) root.fail(p.key, p.what);
  return m;
}

void write_manifest(const std::string& path, const ValveManifest& m) {
  // Validate before creating the file: never write a manifest read_manifest would reject.
  auto bad = [&](const std::string& key, const std::string& what) {
    throw std::invalid_argument(path + ": " + key + ": " + what);
  };
  if (m.format_version != 1) bad("format_version", "only version 1 is known");
  if (m.name.empty() || m.name.find('/') != std::string::npos) bad("name", "not a base name");
  if (m.units != "cm") bad("units", "must be cm");
  if (m.N < 1 || m.n_leaflets < 1 || m.j_max < 1 || m.k_max < 1 || m.layers < 1)
    bad("N/n_leaflets/j_max/k_max/layers", "must be >= 1");
  if (m.ring_offset < 0 || m.ring_count < 0 || m.n_vertices < 1)
    bad("ring_offset/ring_count/n_vertices", "out of range");
  if (!(m.thickness_cm > 0) || !(m.annulus_diameter_cm > 0))
    bad("thickness/diameter", "must be > 0");
  if (!(m.b_circ >= 0) || !(m.b_rad >= 0) || !std::isfinite(m.b_circ) || !std::isfinite(m.b_rad))
    bad("law", "b_circ and b_rad must be finite and >= 0");
  if (!m.frame.centre.allFinite() || !m.frame.normal.allFinite() || !m.frame.reference.allFinite())
    bad("annulus_frame", "not finite");
  if (m.frame.normal.norm() == 0 || m.frame.reference.norm() == 0 ||
      m.frame.normal.normalized().cross(m.frame.reference.normalized()).norm() < 1e-9)
    bad("annulus_frame", "normal and reference must be non-zero and not parallel");
  for (const auto& [k, v] : m.summary)
    if (!std::isfinite(v) || k.empty()) bad("summary." + k, "not a finite number");
  if (const Problem p = check(m); !p.key.empty()) bad(p.key, p.what);

  YAML::Emitter e;
  e << YAML::Comment(
      "valve manifest (architecture.md): leaflet vertex of layer l, column j, row k is "
      "layer_offset[l] + k*j_max + j");
  e << YAML::BeginMap;
  e << YAML::Key << "format_version" << YAML::Value << m.format_version;
  e << YAML::Key << "name" << YAML::Value << m.name;
  e << YAML::Key << "scaffold_name" << YAML::Value
    << (m.scaffold_name.empty() ? m.name + "_scaffold" : m.scaffold_name);
  e << YAML::Key << "units" << YAML::Value << m.units;
  e << YAML::Key << "N" << YAML::Value << m.N;
  e << YAML::Key << "n_leaflets" << YAML::Value << m.n_leaflets;
  e << YAML::Key << "j_max" << YAML::Value << m.j_max;
  e << YAML::Key << "k_max" << YAML::Value << m.k_max;
  e << YAML::Key << "layers" << YAML::Value << m.layers;
  e << YAML::Key << "layer_offset" << YAML::Value << YAML::Flow << YAML::BeginSeq;
  for (long o : m.layer_offset) e << o;
  e << YAML::EndSeq;
  e << YAML::Key << "ring_offset" << YAML::Value << m.ring_offset;
  e << YAML::Key << "ring_count" << YAML::Value << m.ring_count;
  e << YAML::Key << "n_vertices" << YAML::Value << m.n_vertices;
  e << YAML::Key << "thickness_cm" << YAML::Value << exact(m.thickness_cm);
  e << YAML::Key << "annulus_frame" << YAML::Value << YAML::BeginMap;
  e << YAML::Key << "centre" << YAML::Value;
  emit_vec3(e, m.frame.centre);
  e << YAML::Key << "normal" << YAML::Value;
  emit_vec3(e, m.frame.normal);
  e << YAML::Key << "reference" << YAML::Value;
  emit_vec3(e, m.frame.reference);
  e << YAML::EndMap;
  e << YAML::Key << "annulus_diameter_cm" << YAML::Value << exact(m.annulus_diameter_cm);
  e << YAML::Key << "law" << YAML::Value << YAML::BeginMap;
  e << YAML::Key << "b_circ" << YAML::Value << exact(m.b_circ);
  e << YAML::Key << "b_rad" << YAML::Value << exact(m.b_rad);
  e << YAML::EndMap;
  e << YAML::Key << "summary" << YAML::Value << YAML::BeginMap;
  for (const auto& [k, v] : m.summary) e << YAML::Key << k << YAML::Value << exact(v);
  e << YAML::EndMap;
  e << YAML::Key << "provenance" << YAML::Value << YAML::BeginMap;
  for (const auto& [k, v] : m.provenance)
    e << YAML::Key << k << YAML::Value << YAML::DoubleQuoted << v;
  e << YAML::EndMap;
  e << YAML::EndMap;
  if (!e.good()) throw std::runtime_error(path + ": YAML emitter: " + e.GetLastError());
  write_file_atomic(path, std::string(e.c_str()) + "\n");
}

}  // namespace hv
