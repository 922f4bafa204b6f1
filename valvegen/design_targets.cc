#include "valvegen/design_targets.h"

#include <fmt/format.h>

#include <cctype>
#include <cstdlib>

namespace hv::valvegen {

const char* coefficient_name(TensionCoefficient c) {
  switch (c) {
    case TensionCoefficient::kCircDec:
      return "c_circ_dec";
    case TensionCoefficient::kRadDec:
      return "c_rad_dec";
    case TensionCoefficient::kCircDecAnnulus:
      return "c_circ_dec_annulus";
  }
  return "?";
}

int DesignTargets::n_equalities() const {
  return int(free_edge_rest_cm.has_value()) + int(radial_rest_height_cm.has_value()) +
         int(loaded_geometric_height_cm.has_value());
}

std::optional<double> parse_multiple_of_d(const std::string& text) {
  size_t b = 0, e = text.size();
  while (b < e && std::isspace(static_cast<unsigned char>(text[b]))) ++b;
  while (e > b && std::isspace(static_cast<unsigned char>(text[e - 1]))) --e;
  if (e - b < 2 || (text[e - 1] != 'd' && text[e - 1] != 'D')) return std::nullopt;
  size_t m = e - 1;
  while (m > b && std::isspace(static_cast<unsigned char>(text[m - 1]))) --m;
  const std::string num = text.substr(b, m - b);
  if (num.empty()) return std::nullopt;
  char* end = nullptr;
  const double v = std::strtod(num.c_str(), &end);
  if (end != num.c_str() + num.size() || !(v > 0.0) || !std::isfinite(v)) return std::nullopt;
  return v;
}

DesignTargets read_design_targets(ParamMap& t, double diameter_cm) {
  DesignTargets g;
  g.diameter_cm = diameter_cm;
  g.file = t.file();
  const Range length = Range::positive();

  // Free-edge rest length of one leaflet (§7): in cm, or as a multiple of d.
  if (t.has("free_edge_rest_length") && t.has("free_edge_rest_length_cm"))
    t.fail("free_edge_rest_length_cm",
           "both free_edge_rest_length and free_edge_rest_length_cm are given", "one of them");
  if (t.has("free_edge_rest_length")) {
    const std::string s = t.string("free_edge_rest_length");
    const auto m = parse_multiple_of_d(s);
    if (!m)
      t.fail("free_edge_rest_length", "'" + s + "' is not a multiple of d",
             "a positive number followed by d, e.g. 1.5d (or free_edge_rest_length_cm: 3.75)");
    g.free_edge_rest_cm = *m * diameter_cm;
    g.free_edge_as_written = s;
  } else if (t.has("free_edge_rest_length_cm")) {
    g.free_edge_rest_cm = t.number("free_edge_rest_length_cm", length);
    g.free_edge_as_written = fmt::format("{} cm", *g.free_edge_rest_cm);
  }

  // Radial height at the leaflet centre: rest length, or the loaded (geometric) arc length.
  if (t.has("radial_rest_height_cm") && t.has("loaded_geometric_height_cm"))
    t.fail(
        "loaded_geometric_height_cm",
        "both radial_rest_height_cm and loaded_geometric_height_cm are given (the loaded height is "
        "the rest height times the radial stretch, so they are one target)",
        "one of them");
  if (t.has("radial_rest_height_cm"))
    g.radial_rest_height_cm = t.number("radial_rest_height_cm", length);
  if (t.has("loaded_geometric_height_cm"))
    g.loaded_geometric_height_cm = t.number("loaded_geometric_height_cm", length);
  if (t.has("max_loaded_billow_cm"))
    g.max_loaded_billow_cm = t.number("max_loaded_billow_cm", Range::any());

  if (g.n_equalities() == 0)
    t.fail("", "no target given",
           "free_edge_rest_length (e.g. 1.5d) or free_edge_rest_length_cm, and/or "
           "radial_rest_height_cm "
           "or loaded_geometric_height_cm");

  if (auto f = t.optional_map("free")) {
    for (TensionCoefficient c : {TensionCoefficient::kCircDec, TensionCoefficient::kRadDec,
                                 TensionCoefficient::kCircDecAnnulus}) {
      const std::string key = coefficient_name(c);
      if (!f->has(key)) continue;
      const auto b = f->numbers(key, 2, Range::positive());
      if (!(b[0] < b[1]))
        f->fail(key, fmt::format("lower bound {} is not below upper bound {}", b[0], b[1]),
                "[lo, hi] with 0 < lo < hi");
      g.free.push_back({c, b[0], b[1]});
    }
    f->done();
    if (g.free.empty())
      t.fail("free", "names no coefficient",
             "c_circ_dec, c_rad_dec and/or c_circ_dec_annulus with [lo, hi]");
  } else {
    g.free = {{TensionCoefficient::kCircDec, 0.5, 6.0}, {TensionCoefficient::kRadDec, 0.5, 6.0}};
  }

  g.tolerance_cm = t.number("tolerance_cm", 0.005, Range::positive());
  g.max_iterations = int(t.integer("max_iterations", 30, Range::closed(1, 1000)));
  t.done();
  return g;
}

}  // namespace hv::valvegen
