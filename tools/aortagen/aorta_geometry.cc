#include "tools/aortagen/aorta_geometry.h"

#include <algorithm>
#include <cmath>

#include "common/errors.h"
#include "common/geometry.h"
#include "common/params.h"
#include "common/units.h"

namespace hv::aortagen {

using Eigen::Vector3d;
using units::kPi;

AortaParams AortaParams::from_params(hv::ParamMap& m) {
  AortaParams p;
  const auto pos = Range::positive(), nn = Range::non_negative();
  p.annulus_diameter_cm = m.number("annulus_diameter_cm", p.annulus_diameter_cm, pos);
  p.stj_height_cm = m.number("stj_height_cm", p.stj_height_cm, pos);
  p.ascending_diameter_cm = m.number("ascending_diameter_cm", p.annulus_diameter_cm, pos);
  p.sinus_lobes = int(m.integer("sinus_lobes", p.sinus_lobes, Range::closed(0, 3)));
  if (p.sinus_lobes == 1) m.fail("sinus_lobes", "must be 0, 2 or 3");
  p.sinus_bulge_cm = m.number("sinus_bulge_cm", p.sinus_bulge_cm, nn);
  p.ascending_length_cm = m.number("ascending_length_cm", p.ascending_length_cm, nn);
  p.bend_angle_deg = m.number("bend_angle_deg", p.bend_angle_deg, Range::closed(0, 180));
  p.bend_radius_cm = m.number("bend_radius_cm", p.bend_radius_cm, pos);
  p.distal_length_cm = m.number("distal_length_cm", p.distal_length_cm, nn);
  p.inlet_extender_cm = m.number("inlet_extender_cm", p.inlet_extender_cm, nn);
  p.inlet_taper_cm = m.number("inlet_taper_cm", p.inlet_taper_cm, nn);
  p.inlet_widening_cm = m.number("inlet_widening_cm", p.inlet_widening_cm, nn);
  p.outlet_extender_cm = m.number("outlet_extender_cm", p.outlet_extender_cm, nn);
  p.lvot_offset_cm = m.number("lvot_offset_cm", p.lvot_offset_cm);
  p.spacing_cm = m.number("spacing_cm", p.spacing_cm, Range{1e-3, 1.0, false, false});
  if (auto pl = m.optional_map("placement")) {
    auto vec3 = [&](const std::string& key, const Vector3d& def) {
      const auto v = pl->numbers(key, std::vector<double>{def[0], def[1], def[2]});
      if (v.size() != 3) pl->fail(key, "needs 3 numbers", "[x, y, z]");
      return Vector3d(v[0], v[1], v[2]);
    };
    p.centre = vec3("centre_cm", p.centre);
    p.axis = vec3("axis", p.axis);
    p.reference = vec3("reference", p.reference);
    if (p.axis.norm() == 0) pl->fail("axis", "must not be zero");
    if (p.axis.normalized().cross(p.reference).norm() < 1e-6)
      pl->fail("reference", "must not be parallel to the axis");
    pl->done();
  }
  if (p.inlet_taper_cm > p.inlet_extender_cm)
    m.fail("inlet_taper_cm", "must not exceed inlet_extender_cm");
  if (p.lvot_offset_cm < -p.inlet_extender_cm || p.lvot_offset_cm > p.stj_height_cm)
    m.fail("lvot_offset_cm", "must lie between the inlet face (-inlet_extender_cm) and the STJ");
  if (p.bend_angle_deg > 0 && p.bend_radius_cm <= 0.5 * p.ascending_diameter_cm)
    m.fail("bend_radius_cm", "must exceed the ascending radius (the bend would fold)");
  return p;
}

void AortaParams::validate(const std::string& label) const {
  auto bad = [&](const std::string& what) { throw InputError(label + ": aorta: " + what); };
  if (sinus_lobes != 0 && sinus_lobes != 2 && sinus_lobes != 3)
    bad("sinus_lobes must be 0, 2 or 3");
  if (inlet_taper_cm > inlet_extender_cm) bad("inlet_taper_cm exceeds inlet_extender_cm");
  if (bend_angle_deg > 0 && bend_radius_cm <= 0.5 * ascending_diameter_cm)
    bad("bend_radius_cm too small");
  if (!(spacing_cm > 0)) bad("spacing_cm must be > 0");
  if (axis.norm() == 0 || axis.normalized().cross(reference).norm() < 1e-6)
    bad("placement axis and reference must be independent");
}

namespace {
double bend_angle(const AortaParams& p) { return p.bend_angle_deg * kPi / 180.0; }
double s_bend_start(const AortaParams& p) { return p.stj_height_cm + p.ascending_length_cm; }
double s_bend_end(const AortaParams& p) {
  return s_bend_start(p) + p.bend_radius_cm * bend_angle(p);
}
double s_outlet(const AortaParams& p) {
  return s_bend_end(p) + p.distal_length_cm + p.outlet_extender_cm;
}
}  // namespace

void centreline(const AortaParams& p, double s, Vector3d& c, Vector3d& T, Vector3d& N) {
  const double s0 = s_bend_start(p), s1 = s_bend_end(p), R = p.bend_radius_cm;
  if (s <= s0 || p.bend_angle_deg == 0) {
    c = {0, 0, s};
    T = {0, 0, 1};
    N = {1, 0, 0};
    return;
  }
  const double phi = (std::min(s, s1) - s0) / R;  // arc about +y, toward +x
  c = {R * (1 - std::cos(phi)), 0, s0 + R * std::sin(phi)};
  T = {std::sin(phi), 0, std::cos(phi)};
  N = {std::cos(phi), 0, -std::sin(phi)};
  if (s > s1) c += (s - s1) * T;  // distal straight part
}

double radius(const AortaParams& p, double s, double theta) {
  const double s_in = -p.inlet_extender_cm;
  // The root widens from the annulus to the STJ as a truncated cone with a smooth start and
  // end: r = r_a + (r_stj - r_a) x^2 (3 - 2 x), x = s / stj_height (no step at the STJ).
  const double r_a = 0.5 * p.annulus_diameter_cm, r_stj = 0.5 * p.ascending_diameter_cm;
  double r = s <= 0 ? r_a : r_stj;
  if (s > 0 && s < p.stj_height_cm) {
    const double x = s / p.stj_height_cm;
    r = r_a + (r_stj - r_a) * x * x * (3 - 2 * x);
  }
  if (p.inlet_taper_cm > 0 && s < s_in + p.inlet_taper_cm) {
    const double sigma = std::clamp((s_in + p.inlet_taper_cm - s) / p.inlet_taper_cm, 0.0, 1.0);
    r += p.inlet_widening_cm * 0.5 * (1 - std::cos(kPi * sigma));  // cosine taper (§3.3)
  }
  if (p.sinus_lobes > 0 && s > 0 && s < p.stj_height_cm) {
    const double b = std::sin(kPi * s / p.stj_height_cm);
    r += p.sinus_bulge_cm * b * b * 0.5 * (1 - std::cos(p.sinus_lobes * theta));
  }
  return r;
}

Aorta build_aorta(const AortaParams& p) {
  p.validate("aortagen");
  const double s_in = -p.inlet_extender_cm, s_out = s_outlet(p);
  // Rows of vertices: uniform inside each piece between the breakpoints, so the annulus,
  // STJ, taper start and bend ends are rows.
  std::vector<double> br = {
      s_in,          s_in + p.inlet_taper_cm,      0.0,  p.stj_height_cm, s_bend_start(p),
      s_bend_end(p), s_out - p.outlet_extender_cm, s_out};
  std::sort(br.begin(), br.end());
  br.erase(std::unique(br.begin(), br.end(), [](double a, double b) { return b - a < 1e-9; }),
           br.end());
  Aorta a;
  for (size_t i = 0; i + 1 < br.size(); ++i) {
    const int n = std::max(1, int(std::ceil((br[i + 1] - br[i]) / p.spacing_cm - 1e-9)));
    for (int k = 0; k < n; ++k) a.s_of_row.push_back(br[i] + (br[i + 1] - br[i]) * k / n);
  }
  a.s_of_row.push_back(s_out);
  a.length_cm = s_out - s_in;

  const double r_max = 0.5 * std::max(p.annulus_diameter_cm, p.ascending_diameter_cm) +
                       std::max(p.inlet_widening_cm, p.sinus_bulge_cm);
  a.n_theta = 6 * std::max(2, int(std::ceil(2 * kPi * r_max / p.spacing_cm / 6)));
  const int nt = a.n_theta, rows = int(a.s_of_row.size());

  const RigidTransform place =
      RigidTransform::from_frame(p.centre, p.axis.normalized(), p.reference);
  auto& V = a.wall.vertices;
  V.reserve(size_t(rows) * nt);
  for (int i = 0; i < rows; ++i) {
    Vector3d c, T, N;
    centreline(p, a.s_of_row[i], c, T, N);
    const Vector3d B = T.cross(N);  // = e_y
    for (int j = 0; j < nt; ++j) {
      const double th = 2 * kPi * j / nt;
      const double r = radius(p, a.s_of_row[i], th);
      V.push_back(place.apply(c + r * (std::cos(th) * N + std::sin(th) * B)));
    }
  }
  auto vid = [nt](int i, int j) { return i * nt + (j % nt); };
  for (int i = 0; i + 1 < rows; ++i)
    for (int j = 0; j < nt; ++j) {  // outward: e_theta x T points away from the axis
      a.wall.triangles.push_back({vid(i, j), vid(i, j + 1), vid(i + 1, j)});
      a.wall.triangles.push_back({vid(i, j + 1), vid(i + 1, j + 1), vid(i + 1, j)});
    }
  for (int j = 0; j < nt; ++j) {
    a.inlet_ring.push_back(V[vid(0, j)]);
    a.outlet_ring.push_back(V[vid(rows - 1, j)]);
  }
  // Capped copy: a fan at each end, normals out of the lumen (-T at the inlet, +T at the outlet).
  a.capped = a.wall;
  const int ci = int(a.capped.vertices.size());
  a.capped.vertices.push_back(centroid(a.inlet_ring));
  a.capped.vertices.push_back(centroid(a.outlet_ring));
  for (int j = 0; j < nt; ++j) {
    a.capped.triangles.push_back({ci, vid(0, j + 1), vid(0, j)});
    a.capped.triangles.push_back({ci + 1, vid(rows - 1, j), vid(rows - 1, j + 1)});
  }
  auto plane_at = [&](double s) {
    Vector3d c, T, N;
    centreline(p, s, c, T, N);
    return Plane{place.apply(c), place.apply_direction(T)};
  };
  a.lvot = plane_at(p.lvot_offset_cm);
  a.stj = plane_at(p.stj_height_cm);
  a.annulus = plane_at(0.0);
  a.inlet = plane_at(s_in);
  a.outlet = plane_at(s_out);
  return a;
}

}  // namespace hv::aortagen
