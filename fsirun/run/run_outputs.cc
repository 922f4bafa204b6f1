#include "fsirun/run/run_outputs.h"

#include <fmt/format.h>

#include <algorithm>
#include <cstdio>
#include <sstream>

#include "common/atomic_file.h"
#include "common/vtk_xml.h"
#include "fsirun/fluid/cell_velocity.h"
#include "fsirun/run/run_config.h"

namespace hv::fsi {

std::string box_series_header(const NavierStokes& ns) {
  std::string h = "step,t_s,max_u_cm_per_s,kinetic_energy_erg,max_div_per_s,pressure_iterations";
  for (int f = 0; f < 6; ++f) {
    if (ns.grid().periodic[f / 2]) continue;
    h += std::string(",flux_") + face_name(f) + "_ml_per_s";
    const auto& fc = ns.boundary().face(f);
    if (fc.kind == FaceKind::kMixed)
      for (const auto& o : fc.openings)
        h += std::string(",flux_") + face_name(f) + "_" + o.name + "_ml_per_s";
  }
  return h + "\n";
}

std::string box_series_row(const NavierStokes& ns) {
  std::ostringstream r;
  r.precision(10);
  r << ns.state().step << "," << ns.time() << "," << ns.max_velocity() << "," << ns.kinetic_energy()
    << "," << ns.max_divergence() << "," << ns.last_pressure_report().iterations;
  for (int f = 0; f < 6; ++f) {
    if (ns.grid().periodic[f / 2]) continue;
    r << "," << ns.face_flux(f);
    const auto& fc = ns.boundary().face(f);
    if (fc.kind == FaceKind::kMixed)
      for (size_t o = 0; o < fc.openings.size(); ++o) r << "," << ns.face_flux(f, int(o));
  }
  r << "\n";
  return r.str();
}

void write_box_fields(const std::string& path, const NavierStokes& ns, vtk::Encoding enc) {
  const MacGrid& g = ns.grid();
  vtk::ImageData im;
  im.origin = g.lo;
  im.spacing = {g.h, g.h, g.h};
  im.cells = g.n;
  im.cell_data.push_back({"p_dyn_per_cm2", 1, ns.pressure(), true});
  im.cell_data.push_back({"u_cm_per_s", 3, cell_centred_velocity(ns), true});
  vtk::write_vti(path, im, enc);
}

void write_case_fields(const std::string& path, const NavierStokes& ns,
                       const std::vector<uint8_t>& lumen, vtk::Encoding enc) {
  const MacGrid& g = ns.grid();
  vtk::ImageData im;
  im.origin = {g.lo[0], g.lo[1], g.lo[2]};
  im.spacing = {g.h, g.h, g.h};
  im.cells = g.n;
  im.cell_data.push_back({"p", 1, ns.pressure(), true});              // dyn/cm^2
  im.cell_data.push_back({"u", 3, cell_centred_velocity(ns), true});  // cm/s
  im.cell_data.push_back({"lumen", 1, std::vector<double>(lumen.begin(), lumen.end()), true});
  vtk::write_vti(path, im, enc);
}

std::string step_name(long step, int digits) {
  char b[32];
  std::snprintf(b, sizeof b, "%0*ld", digits, step);
  return b;
}

void Frames::write(const std::string& pvd) const {
  std::ostringstream os;
  os.precision(17);
  os << "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\" "
        "byte_order=\"LittleEndian\">\n"
     << "  <Collection>\n";
  int part = 0;
  for (size_t i = 0; i < list.size(); ++i) {
    part = (i > 0 && list[i].first == list[i - 1].first) ? part + 1 : 0;
    os << "    <DataSet timestep=\"" << list[i].first << "\" group=\"\" part=\"" << part
       << "\" file=\"" << list[i].second << "\"/>\n";
  }
  os << "  </Collection>\n</VTKFile>\n";
  write_file_atomic(pvd, os.str());
}

std::string Frames::serialize() const {
  std::ostringstream os;
  os.precision(17);
  for (const auto& [t, f] : list) os << t << " " << f << "\n";
  return os.str();
}

void Frames::deserialize(const std::string& s) {
  list.clear();
  std::istringstream is(s);
  double t;
  std::string f;
  while (is >> t >> f) list.emplace_back(t, f);
}

std::string box_times(const StageTimes& t, double steps_s, double output_s, size_t cells) {
  const long steps = t.steps;
  const double per = 1e9 / (double(cells) * double(std::max(1L, steps)));
  char buf[160];
  std::snprintf(buf, sizeof buf,
                "pressure solver: %ld iterations in %ld steps (%.2f per step), %.3f ms per "
                "solve\n",
                t.pressure_iterations, steps, double(t.pressure_iterations) / std::max(1L, steps),
                1e3 * t.pressure / std::max(1L, steps));
  std::string s = buf;
  s += "timing (ns per cell-step, " + std::to_string(steps) + " steps, " + std::to_string(cells) +
       " cells)\n";
  auto line = [&](const std::string& name, double sec) {
    std::snprintf(buf, sizeof buf, "  %-22s %10.2f ns  %8.3f ms/step\n", name.c_str(), sec * per,
                  1e3 * sec / std::max(1L, steps));
    s += buf;
  };
  // Stages taken inside the momentum pass (navier_stokes.cc) report no time of their own.
  const bool conv_own = t.convection * per >= 0.05, div_fused = t.divergence == 0.0;
  line("ghost fill", t.ghosts);
  if (conv_own) line("convection", t.convection);
  line(std::string(conv_own ? "viscous+update" : "convection+viscous") +
           (div_fused ? "+divergence" : ""),
       t.viscous);
  if (!div_fused) line("divergence", t.divergence);
  line("pressure solve", t.pressure);
  line("projection", t.projection);
  line("output", output_s);
  line("other (IB, guards)", steps_s - t.total() - output_s);
  line("total", steps_s);
  std::snprintf(buf, sizeof buf, "  pressure iterations: %ld total, %.2f per step\n",
                t.pressure_iterations, double(t.pressure_iterations) / std::max(1L, steps));
  return s + buf;
}

std::string case_times(const StageTimes& t, double steps_s, double output_s, size_t cells,
                       long steps) {
  const double n = double(std::max(1L, steps));
  std::string s = fmt::format(
      "{} steps in {:.2f} s: {:.2f} ms/step, {:.1f} ns per cell-step (output {:.2f} s; "
      "{:.2f} ms/step without the output written during the steps)\n",
      steps, steps_s, 1e3 * steps_s / n, 1e9 * steps_s / (double(cells) * n), output_s,
      1e3 * (steps_s - output_s) / n);
  // Fluid stages in ns per cell-step (NavierStokes::times(), summed over this process's
  // steps); a stage taken inside the momentum pass is in the momentum figure.
  const double per = 1e9 / (double(cells) * double(std::max(1L, t.steps)));
  const bool fused = t.convection * per < 0.05, div_fused = t.divergence == 0.0;
  return s + fmt::format(
                 "fluid stages (ns per cell-step, {} steps): ghosts {:.1f}, {} {:.1f}, {}{}"
                 "pressure {:.1f}, projection {:.1f}, fluid total {:.1f}; whole step {:.1f}",
                 t.steps, t.ghosts * per,
                 std::string(fused ? "convection+viscous+damping" : "viscous+damping") +
                     (div_fused ? "+divergence" : ""),
                 t.viscous * per,
                 fused ? std::string() : fmt::format("convection {:.1f}, ", t.convection * per),
                 div_fused ? std::string() : fmt::format("divergence {:.1f}, ", t.divergence * per),
                 t.pressure * per, t.projection * per, t.total() * per,
                 1e9 * steps_s / (double(cells) * n));
}

}  // namespace hv::fsi
