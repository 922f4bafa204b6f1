// One full immersed-boundary time step on the coarse workload of performance.md, single thread:
// grid 96 x 48 x 128 (h = 1 mm, dt = 2e-5 s), lower faces traction, openings in the +x and +z
// faces (the capacitance pressure solve), the outside of a 1.3 cm vessel damped with
// 1000 x 0.25 rho/dt (the aortic case's damping wall), and 38,928 IB_5 markers: the N = 192
// synthetic valve (19,008, tests/fsirun_ib/synthetic_valve.h) and a scaffold-like band of
// 19,920 target points with springs (the real N = 192 valve file has 22,456 + 16,464); with
// Arg 1 the band is held by the damping instead (structures[].hold: damping, radius h).
//
//   OMP_NUM_THREADS=1 ./bench_fsirun_coarse_step
//
// Counters: ms_step; ns per cell-step of the fluid stages; ns per marker-step of the IB stages.
// Target (performance.md): <= 25 ms per step.
#include <benchmark/benchmark.h>
#include <omp.h>

#include <cmath>
#include <memory>

#include "common/units.h"
#include "fsirun/fluid/boundary_conditions.h"
#include "fsirun/fluid/navier_stokes.h"
#include "fsirun/ib/ib_method.h"
#include "tests/fsirun_ib/synthetic_valve.h"

namespace hv::fsi::ib {
namespace {

Opening circle(double c0, double c1, double r, double p) {
  Opening o;
  o.name.assign(1, 'o');  // (a one-character literal assignment trips GCC 12's -Wrestrict at -O3)
  o.pressure = p;
  for (int i = 0; i < 64; ++i) {
    const double t = 2 * M_PI * i / 64;
    o.polygon.push_back({c0 + r * std::cos(t), c1 + r * std::sin(t)});
  }
  return o;
}

// A band of target points on a cylinder (radius r about the vertical axis through c), linked
// to their neighbours by linear springs: the scaffold's share of the markers.
hv::Structure scaffold_band(const Vec3& c, double r, int around, int rows, double dz) {
  hv::Structure s;
  s.name = "scaffold_band";
  for (int k = 0; k < rows; ++k)
    for (int j = 0; j < around; ++j) {
      const double th = 2 * M_PI * j / around;
      s.vertices.push_back(c + Vec3(r * std::cos(th), r * std::sin(th), dz * k));
    }
  auto id = [&](int j, int k) { return k * around + (j % around); };
  for (int k = 0; k < rows; ++k)
    for (int j = 0; j < around; ++j) {
      s.targets.push_back({id(j, k), 232918.18, 0.0});
      hv::Spring a;
      a.i = id(j, k), a.j = id(j + 1, k), a.fn = 0, a.kappa = 1e4;
      a.rest = (s.vertices[a.j] - s.vertices[a.i]).norm();
      if (a.i > a.j) std::swap(a.i, a.j);
      s.springs.push_back(a);
      if (k + 1 < rows) {
        hv::Spring b;
        b.i = id(j, k), b.j = id(j, k + 1), b.fn = 0, b.kappa = 1e4, b.rest = dz;
        s.springs.push_back(b);
      }
    }
  return s;
}

struct CoarseCase {
  MacGrid g;
  std::unique_ptr<NavierStokes> ns;
  std::unique_ptr<IBMethod> ib;
};

// held: the scaffold band held by the damping (hold: damping, radius h) instead of markers.
CoarseCase& coarse_case(bool held) {
  static std::unique_ptr<CoarseCase> cases[2];
  std::unique_ptr<CoarseCase>& c = cases[held];
  if (c) return *c;
  c = std::make_unique<CoarseCase>();
  MacGrid& g = c->g;
  g.n = {96, 48, 128};
  g.h = 0.1;
  g.lo = {0, 0, 0};
  std::array<FaceCondition, 6> f{};
  f[0] = {FaceKind::kTraction, 0, 0, {}};
  f[1] = {FaceKind::kMixed, 0, 0, {circle(2.4, 8.0, 1.1, units::mmhg_to_cgs(10.0))}};  // +x: (y, z)
  f[2] = {FaceKind::kTraction, 0, 0, {}};
  f[3] = {FaceKind::kVelocity, 0, 0, {}};
  f[4] = {FaceKind::kTraction, 0, 0, {}};
  f[5] = {FaceKind::kMixed, 0, 0, {circle(4.8, 2.4, 1.1, 0.0)}};  // +z: (x, y)
  PressureSolverOptions po;
  po.planner_measure = true;
  const double dt = 2e-5;
  c->ns = std::make_unique<NavierStokes>(g, BoxBoundary(g, f), FluidProperties{}, po);
  // Damping wall: 1000 x 0.25 rho/dt outside a vertical cylinder of radius 1.3 cm about
  // (4.8, 2.4), away from the box faces.
  const double kappa = 1000.0 * 0.25 / dt;
  DampingField wall;
  for (int d = 0; d < 3; ++d) {
    const auto m = g.face_dims(d);
    std::vector<double> k(g.n_faces(d), 0.0);
    for (int kk = 1; kk + 1 < m[2]; ++kk)
      for (int j = 1; j + 1 < m[1]; ++j)
        for (int i = 1; i + 1 < m[0]; ++i) {
          const double x = (i + (d == 0 ? 0.0 : 0.5)) * g.h, y = (j + (d == 1 ? 0.0 : 0.5)) * g.h;
          if (std::hypot(x - 4.8, y - 2.4) > 1.3) k[(size_t(kk) * m[1] + j) * m[0] + i] = kappa;
        }
    wall[d] = std::move(k);
  }
  c->ib = std::make_unique<IBMethod>(g, ghost_rules_of(*c->ns));
  StructureOptions valve, band;
  valve.name = "synthetic_valve_192";
  valve.b_circ = 57.456509400487398;
  valve.b_rad = 22.397200094241359;
  band.name = "scaffold_band";
  // Springs at their rest lengths (no prestress): the structure stays put under the slow
  // start-up flow and every step does the same work as a loaded one.
  hv::Structure v = testing::synthetic_valve(192, Vec3(4.8, 2.4, 5.8));
  for (auto& sp : v.springs) sp.rest = (v.vertices[sp.j] - v.vertices[sp.i]).norm();
  c->ib->add_structure(v, valve);
  const hv::Structure scaffold = scaffold_band(Vec3(4.8, 2.4, 5.0), 1.28, 415, 48, 0.02);
  if (held)
    hold_near_points(g, scaffold.vertices, g.h, kappa, wall);
  else
    c->ib->add_structure(scaffold, band);
  for (int d = 0; d < 3; ++d) c->ns->set_damping(d, wall[d]);
  for (int s = 0; s < 5; ++s) c->ib->step(*c->ns, dt);  // past the first (forward Euler) step
  return *c;
}

// Arg 0: the scaffold band as 19,920 target markers (the reference); 1: held by the damping.
void BM_CoarseFullStep(benchmark::State& st) {
  omp_set_num_threads(1);
  CoarseCase& c = coarse_case(st.range(0) == 1);
  const double dt = 2e-5;
  const StageTimes f0 = c.ns->times();
  const IBStageTimes i0 = c.ib->times();
  for (auto _ : st) c.ib->step(*c.ns, dt);
  const StageTimes& f = c.ns->times();
  const IBStageTimes& ib = c.ib->times();
  const double steps = double(ib.steps - i0.steps);
  const double cells = double(c.g.n_cells()), markers = double(c.ib->n_markers());
  const double pc = 1e9 / (cells * steps), pm = 1e9 / (markers * steps);
  st.counters["markers"] = markers;
  st.counters["darcy_fraction"] =  // face DOFs in the Darcy region (fsirun/fluid/darcy_region.h)
      double(c.ns->darcy_region().darcy_dofs) / double(c.ns->darcy_region().total_dofs);
  st.counters["ns_cell_fluid"] = (f.total() - f0.total()) * pc;
  st.counters["ns_cell_pressure"] = (f.pressure - f0.pressure) * pc;
  // (the convection runs inside the momentum pass: ns_cell_momentum holds both)
  st.counters["ns_cell_momentum"] = (f.convection - f0.convection + f.viscous - f0.viscous) * pc;
  st.counters["ns_marker_stencils"] = (ib.stencils - i0.stencils) * pm;
  st.counters["ns_marker_forces"] = (ib.forces - i0.forces) * pm;
  st.counters["ns_marker_spreading"] = (ib.spreading - i0.spreading) * pm;
  st.counters["ns_marker_interpolation"] = (ib.interpolation - i0.interpolation) * pm;
  st.counters["ms_fluid"] = (f.total() - f0.total()) * 1e3 / steps;
  st.counters["ms_ib"] = ((ib.stencils - i0.stencils) + (ib.forces - i0.forces) +
                          (ib.spreading - i0.spreading) + (ib.interpolation - i0.interpolation) +
                          (ib.predict - i0.predict) + (ib.correct - i0.correct)) *
                         1e3 / steps;
}
BENCHMARK(BM_CoarseFullStep)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->MinTime(3.0);

}  // namespace
}  // namespace hv::fsi::ib

BENCHMARK_MAIN();
