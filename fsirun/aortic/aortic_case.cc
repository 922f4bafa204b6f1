#include "fsirun/aortic/aortic_case.h"

#include <yaml-cpp/yaml.h>

#include <cmath>

#include "common/errors.h"
#include "common/manifest.h"
#include "common/params.h"
#include "common/units.h"

namespace hv::fsi::aortic {

using units::cgs_to_mmhg;
using units::kPi;
using units::mmhg_to_cgs;

AorticCaseConfig AorticCaseConfig::from_params(hv::ParamMap& root) {
  AorticCaseConfig c;
  {
    auto m = root.map("circulation");
    c.circulation = CirculationParams::from_params(m);  // calls done()
  }
  {
    auto m = root.map("vessel");
    c.vessel = VesselParams::from_params(m);
    m.done();
  }
  if (auto m = root.optional_map("valve")) {
    c.valve = ValveParams::from_params(*m);
    m->done();
  }
  return c;
}

namespace {
// The LV waveform tabulated at the run's dt (the reference's lookup table).
LvWaveform tabulated(const LvWaveformParams& p, double dt) {
  LvWaveform w(p);
  w.tabulate(dt);
  return w;
}
}  // namespace

AorticCase::AorticCase(const AorticCaseConfig& cfg, const MacGrid& g, double dt, double rho)
    : cfg_(cfg),
      g_(g),
      dt_(dt),
      rho_(rho),
      lv_(tabulated(cfg.circulation.lv, dt)),
      vessel_(load_vessel(cfg.vessel, g)),
      windkessel_(cfg.circulation.windkessel, mmhg_to_cgs(lv_.table_at_index(0)),
                  mmhg_to_cgs(lv_.table_at_index(
                      size_t(std::floor(cfg.circulation.windkessel.ramp_start_lv_time_s / dt))))) {
  if (inlet_face() == outlet_face())
    throw InputError(cfg.vessel.manifest + ": inlet and outlet rings lie on the same box face");
  if (cfg.valve) {
    const hv::ValveManifest vm = cfg.valve->read_manifest();
    hv::AnnulusFrame vessel_frame;
    vessel_frame.centre = vessel_.manifest.annulus_frame.origin;
    vessel_frame.normal = vessel_.manifest.annulus_frame.normal;
    vessel_frame.reference = vessel_.manifest.annulus_reference;
    mount_ = mount_valve(vm.frame, cfg.valve->frame ? *cfg.valve->frame : vessel_frame,
                         cfg.valve->rotation_deg);
  }
  build_backflow_dofs();
  begin_step(0.0);
}

void AorticCase::build_backflow_dofs() {
  const double L = cfg_.boundary_layer_cm;
  const auto hi = g_.hi();
  for (const bool is_inlet : {true, false}) {
    const RingOpening& o = is_inlet ? vessel_.inlet : vessel_.outlet;
    const int d = o.axis;  // the normal component
    const auto m = g_.face_dims(d);
    const auto ta = tangential_axes(d);
    for (int layer = 0; layer <= 2; ++layer) {
      const int id = o.side ? m[d] - 1 - layer : layer;
      for (int b = 0; b < m[ta[1]]; ++b)
        for (int a = 0; a < m[ta[0]]; ++a) {
          std::array<int, 3> idx{};
          idx[d] = id;
          idx[ta[0]] = a;
          idx[ta[1]] = b;
          const Eigen::Vector3d x = g_.face_position(d, idx[0], idx[1], idx[2]);
          const double dist = o.side ? hi[d] - x[d] : x[d] - g_.lo[d];
          if (dist >= L || !o.contains(x[ta[0]], x[ta[1]])) continue;
          // Inside the opening's polygon is inside the vessel's cross-section: never outside-damped
          // (the lattice mask calls the DOFs on an upper box face outside, and 1000 kappa0 there
          // would turn the opening into a porous plug: measured 32 mmHg lost at 161 ml/s).
          backflow_.push_back({g_.face_index(d, idx[0], idx[1], idx[2]),
                               0.5 * (1.0 + std::cos(kPi * dist / L)), is_inlet});
        }
    }
  }
}

std::array<std::vector<size_t>, 3> AorticCase::backflow_dof_indices() const {
  std::array<std::vector<size_t>, 3> r;
  for (const BackflowDof& b : backflow_)
    r[b.inlet ? vessel_.inlet.axis : vessel_.outlet.axis].push_back(b.index);
  return r;
}

void AorticCase::update_backflow_damping(const FaceField& u, DampingField& k) const {
  const double kappa0 = reference_kappa(rho_, dt_);
  // Net flux sign along +e_axis: the outward flux times the outward normal's sign.
  const double s_in = (vessel_.inlet.side ? 1.0 : -1.0) * (-q_inlet_);
  const double s_out = (vessel_.outlet.side ? 1.0 : -1.0) * q_outlet_;
  for (const BackflowDof& b : backflow_) {
    const int d = b.inlet ? vessel_.inlet.axis : vessel_.outlet.axis;
    const double net = b.inlet ? s_in : s_out;
    if (k[d].empty()) k[d].assign(g_.n_faces(d), 0.0);
    const double un = u.c[d][b.index];
    const bool backflow = un * net < 0.0;  // F = -kappa0 w u only against the net flow
    k[d][b.index] = backflow ? kappa0 * b.weight : 0.0;
  }
}

std::array<FaceCondition, 6> AorticCase::face_conditions() const {
  std::array<FaceCondition, 6> f;
  for (int axis = 0; axis < 3; ++axis) {
    f[face_id(axis, 0)].kind = FaceKind::kTraction;  // lower faces: zero normal traction
    f[face_id(axis, 0)].pressure = 0.0;
    f[face_id(axis, 1)].kind = FaceKind::kVelocity;  // upper faces: no penetration
  }
  auto opening = [&](const RingOpening& r, const char* name, double p) {
    FaceCondition& c = f[face_id(r.axis, r.side)];
    c.kind = FaceKind::kMixed;
    c.openings = {Opening{name, r.polygon, p}};
  };
  opening(vessel_.inlet, "inlet", inlet_pressure());
  opening(vessel_.outlet, "outlet", outlet_pressure());
  return f;
}

DampingField AorticCase::damping() const {
  const double kappa0 = reference_kappa(rho_, dt_);
  const double L = cfg_.boundary_layer_cm;
  const auto hi = g_.hi();
  DampingField k;
  for (int d = 0; d < 3; ++d) {
    const auto m = g_.face_dims(d);
    k[d].assign(g_.n_faces(d), 0.0);
    for (int kk = 0; kk < m[2]; ++kk)
      for (int j = 0; j < m[1]; ++j)
        for (int i = 0; i < m[0]; ++i) {
          const Eigen::Vector3d x = g_.face_position(d, i, j, kk);
          const int idx[3] = {i, j, kk};
          double w = 0.0;
          bool in_opening = false;  // within the layer of an opening's face and inside its polygon
          // (1) wall layer: within 2 cells of each face, cosine weight in the distance
          for (int axis = 0; axis < 3; ++axis) {
            if (g_.periodic[axis]) continue;
            for (int side = 0; side < 2; ++side) {
              const int cells_from_face = side ? m[axis] - 1 - idx[axis] : idx[axis];
              if (cells_from_face > 2) continue;
              const double dist = side ? hi[axis] - x[axis] : x[axis] - g_.lo[axis];
              if (dist >= L) continue;
              // inside an opening on its face: not damped here (backflow part is dynamic)
              const int f = face_id(axis, side);
              const RingOpening* o = f == inlet_face()    ? &vessel_.inlet
                                     : f == outlet_face() ? &vessel_.outlet
                                                          : nullptr;
              if (o) {
                const auto ta = tangential_axes(axis);
                if (o->contains(x[ta[0]], x[ta[1]])) {
                  in_opening = true;
                  continue;
                }
              }
              w += 0.5 * (1.0 + std::cos(kPi * dist / L));
            }
          }
          // (3) outside the vessel, where (1) left nothing (the reference), at least the outside
          // factor where that is stronger than the reference's kappa0 (a damping wall)
          const double fo = cfg_.vessel.outside_kappa_factor;
          if (!in_opening && cfg_.vessel.damp_outside && !vessel_.mask.outside.empty() &&
              vessel_.mask.outside_at(x)) {
            if (w == 0.0)
              w = fo;
            else if (fo > 1.0)
              w = std::max(w, fo);
          }
          k[d][g_.face_index(d, i, j, kk)] = kappa0 * w;
        }
  }
  return k;
}

void AorticCase::begin_step(double t_n) { lv_pressure_cgs_ = mmhg_to_cgs(lv_.table_mmHg(t_n)); }

void AorticCase::after_step(double t_n, double q_inlet, double q_outlet, double q_valve) {
  q_inlet_ = q_inlet;
  q_outlet_ = q_outlet;
  q_valve_ = q_valve;
  windkessel_.update(t_n, dt_, q_outlet, lv_pressure_cgs_);  // ml/s = cm^3/s
  t_ = t_n + dt_;
}

std::vector<double> AorticCase::series_row() const {
  return {t_,
          lv_.table_mmHg(t_),  // the value the next step applies (the reference's bc_data)
          cgs_to_mmhg(windkessel_.P_Ao()),
          cgs_to_mmhg(windkessel_.P_Wk()),
          q_inlet_,
          q_outlet_,
          q_valve_};
}

void AorticCase::save(Checkpoint& c) const {
  c.put_doubles("aortic/windkessel", windkessel_.state());
  c.put_doubles("aortic/state", {t_, lv_pressure_cgs_, q_inlet_, q_outlet_, q_valve_});
}

void AorticCase::load(const Checkpoint& c) {
  windkessel_.restore(c.get_doubles("aortic/windkessel"));
  double s[5];
  c.get_doubles_into("aortic/state", s, 5);
  t_ = s[0];
  lv_pressure_cgs_ = s[1];
  q_inlet_ = s[2];
  q_outlet_ = s[3];
  q_valve_ = s[4];
}

namespace {
void vec(YAML::Emitter& e, const Eigen::Vector3d& v) {
  e << YAML::Flow << YAML::BeginSeq << v[0] << v[1] << v[2] << YAML::EndSeq;
}
void plane(YAML::Emitter& e, const char* key, const PlaneSpec& p) {
  e << YAML::Key << key << YAML::Value << YAML::BeginMap << YAML::Key << "origin" << YAML::Value;
  vec(e, p.origin);
  e << YAML::Key << "normal" << YAML::Value;
  vec(e, p.normal);
  e << YAML::EndMap;
}
}  // namespace

std::string AorticCase::run_info_yaml(long output_interval_steps, double cycles,
                                      const std::string& valve_name) const {
  YAML::Emitter e;
  e.SetDoublePrecision(15);
  e << YAML::BeginMap;
  if (cfg_.valve && mount_) {
    e << YAML::Key << "valve" << YAML::Value << YAML::BeginMap;
    e << YAML::Key << "dir" << YAML::Value << cfg_.valve->dir;
    e << YAML::Key << "manifest" << YAML::Value << cfg_.valve->manifest;
    e << YAML::Key << "name" << YAML::Value << valve_name;
    e << YAML::Key << "frame" << YAML::Value << YAML::BeginMap;
    e << YAML::Key << "centre" << YAML::Value;
    vec(e, mount_->placed.centre);
    e << YAML::Key << "normal" << YAML::Value;
    vec(e, mount_->placed.normal);
    e << YAML::Key << "reference" << YAML::Value;
    vec(e, mount_->placed.reference);
    e << YAML::EndMap << YAML::EndMap;
  }
  e << YAML::Key << "vessel" << YAML::Value << YAML::BeginMap;
  plane(e, "lvot_plane", vessel_.manifest.lvot_plane);
  plane(e, "stj_plane", vessel_.manifest.stj_plane);
  e << YAML::Key << "manifest" << YAML::Value << cfg_.vessel.manifest;
  e << YAML::EndMap;
  e << YAML::Key << "grid" << YAML::Value << YAML::BeginMap;
  e << YAML::Key << "n" << YAML::Value << YAML::Flow << YAML::BeginSeq << g_.n[0] << g_.n[1]
    << g_.n[2] << YAML::EndSeq;
  e << YAML::Key << "lo" << YAML::Value << YAML::Flow << YAML::BeginSeq << g_.lo[0] << g_.lo[1]
    << g_.lo[2] << YAML::EndSeq;
  e << YAML::Key << "h" << YAML::Value << g_.h;
  e << YAML::EndMap;
  e << YAML::Key << "dt_s" << YAML::Value << dt_;
  e << YAML::Key << "cycle_s" << YAML::Value << cfg_.circulation.cycle_s;
  e << YAML::Key << "cycles" << YAML::Value << cycles;
  e << YAML::Key << "output_interval_steps" << YAML::Value << output_interval_steps;
  e << YAML::EndMap;
  return std::string(e.c_str()) + "\n";
}

}  // namespace hv::fsi::aortic
