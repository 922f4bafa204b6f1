// Small builders shared by the fluid tests.
#pragma once

#include <array>
#include <cmath>
#include <memory>
#include <random>

#include "fsirun/fluid/boundary_conditions.h"
#include "fsirun/fluid/mac_grid.h"
#include "fsirun/fluid/navier_stokes.h"

namespace hv::fsi::test {

inline MacGrid make_grid(std::array<int, 3> n, double h, std::array<double, 3> lo,
                         const std::array<FaceCondition, 6>& faces) {
  MacGrid g;
  g.n = n;
  g.h = h;
  g.lo = lo;
  for (int a = 0; a < 3; ++a) g.periodic[a] = faces[2 * a].kind == FaceKind::kPeriodic;
  return g;
}

inline FaceCondition periodic() { return {FaceKind::kPeriodic, 0, 0, {}}; }
inline FaceCondition wall(double g = 0.0) { return {FaceKind::kVelocity, g, 0, {}}; }
inline FaceCondition traction(double p) { return {FaceKind::kTraction, 0, p, {}}; }
// A regular polygon (k vertices) of radius r about (c0, c1) in the face's tangential coordinates.
inline Opening circle_opening(double c0, double c1, double r, double p, int k = 48) {
  Opening o;
  o.name = "circle";
  o.pressure = p;
  for (int i = 0; i < k; ++i) {
    const double t = 2 * M_PI * i / k;
    o.polygon.push_back({c0 + r * std::cos(t), c1 + r * std::sin(t)});
  }
  return o;
}
inline FaceCondition mixed(std::vector<Opening> o) {
  return {FaceKind::kMixed, 0, 0, std::move(o)};
}

// Fills u with deterministic pseudo-random values in [-1, 1].
inline void randomize(FaceField& u, unsigned seed) {
  std::mt19937_64 gen(seed);
  std::uniform_real_distribution<double> dist(-1.0, 1.0);
  for (auto& c : u.c)
    for (auto& v : c) v = dist(gen);
}

}  // namespace hv::fsi::test
