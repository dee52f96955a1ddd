// `flume info` and the resolved scene as JSON (describe(), for info and summary.json).
#include <cmath>
#include <cstdio>

#include "app/calibrate.hpp"
#include "app/run.hpp"
#include "core/build_id.hpp"
#include "core/error.hpp"
#include "core/format.hpp"
#include "core/log.hpp"
#include "scene/load.hpp"
#include "wave/solitary.hpp"

namespace flume::app {

json::Value param_value(const ParamValue& v) {
  if (const bool* b = std::get_if<bool>(&v)) return *b;
  if (const double* d = std::get_if<double>(&v)) return *d;
  return std::get<std::string>(v);
}

json::Value describe(const Model& m) {
  const SceneDesc& d = m.desc;
  const FlumeDef& fl = *d.flume;
  json::Value params = json::Value::object();
  for (const ParamDef& p : d.params) params[p.name] = param_value(p.value);
  json::Value bodies = json::Value::array();
  for (const BodyModel& b : m.bodies) {
    const char* kind = b.kind == BodyKind::piston  ? "piston"
                       : b.kind == BodyKind::wall  ? "wall"
                       : b.kind == BodyKind::slope ? "slope"
                                                   : "body";
    const char* motion = b.motion == Motion::fixed       ? "fixed"
                         : b.motion == Motion::kinematic ? "kinematic"
                                                         : "free";
    json::Value o = {{"name", b.name},           {"kind", kind},
                     {"motion", motion},         {"sphero_radius", b.contact.sphero_radius},
                     {"kn_per_m", b.contact.kn}, {"manning", b.contact.manning}};
    if (b.trajectory) {
      o["theory"] = std::string(wave::to_string(b.trajectory->theory()));
      o["stroke"] = b.trajectory->stroke();
      o["duration"] = b.trajectory->duration();
    }
    bodies.push_back(o);
  }
  json::Value physics = {{"viscous", m.viscous},
                         {"contact", m.contact},
                         {"free_bodies", m.free_bodies},
                         {"smoothing", m.engine.smooth_j},
                         {"precision", m.precision_f32 ? "f32" : "f64"}};
  json::Value probes = json::Value::array();
  for (const ProbeDef& p : d.probes) probes.push_back({{"name", p.name}, {"x", p.x}});
  return {
      {"scene", d.name},
      {"file", d.file},
      {"version", FLUME_VERSION},
      {"build", kBuildId},
      {"parameters", params},
      {"scheme", m.scheme_name},
      {"dx", m.dx},
      {"ppc", m.ppc},
      {"domain", json::Value::array({fl.length, fl.height})},
      {"sound_speed", m.sound_speed},
      {"dt", m.dt_initial},
      {"t_end", m.t_end},
      {"output_every", m.output_every},
      {"points_estimate", m.points_estimate},
      {"steps_estimate", m.steps_estimate},
      {"memory_estimate_mb", m.bytes_estimate / 1e6},
      {"bodies", bodies},
      {"probe_positions", probes},
      {"physics", physics},
  };
}

void info(const RunOptions& opt) {
  SceneDesc desc = scene::load_scene(opt.scene, opt.overrides);
  if (opt.until) desc.output.until_t = *opt.until;
  const Model m = compile(desc);
  const FlumeDef& fl = *desc.flume;
  auto line = [](const std::string& k, const std::string& v) {
    std::printf("  %-18s %s\n", k.c_str(), v.c_str());
  };
  std::printf("scene %s (%s)\n", desc.name.c_str(), desc.file.c_str());
  for (const ParamDef& p : desc.params) {
    std::string v;
    if (const double* d = std::get_if<double>(&p.value))
      v = format("%g", *d);
    else if (const bool* b = std::get_if<bool>(&p.value))
      v = *b ? "true" : "false";
    else
      v = "\"" + std::get<std::string>(p.value) + "\"";
    line("param " + p.name, v + (p.overridden ? "  (--set)" : ""));
  }
  line("domain", format("%g", fl.length) + " m x " + format("%g", fl.height) + " m, boundary " +
                     (fl.boundary == FlumeDef::Boundary::slip ? "slip" : "no_slip"));
  line("resolution", "dx " + format("%g", m.dx) + " m, " + std::to_string(m.ppc) +
                         " points per cell (spacing " + format("%g", m.spacing) + " m)");
  line("grid", std::to_string(m.engine.blocks[0] * 8) + " x " +
                   std::to_string(m.engine.blocks[1] * 8) +
                   " nodes, block-activated (8 x 8 blocks)");
  line("points", "~" + std::to_string(m.points_estimate));
  line("water",
       "rho0 " + format("%g", m.rho0) + " kg/m^3, mu " + format("%g", m.viscosity) + " Pa s, top " +
           format("%g", m.water_top) + " m" +
           (m.has_still_level ? ", still level " + format("%g", m.still_level) + " m" : ""));
  std::string scheme = m.scheme_name;
  if (!m.projection) {
    if (m.engine.transfer == mpm::TransferKind::flip)
      scheme += ", FLIP " + format("%g", m.engine.flip);
    if (m.contact)
      scheme += m.engine.contact_spread == mpm::ContactSpread::shape
                    ? ", contact forces on the shape functions"
                    : ", contact forces on the surface nodes";
  }
  line("scheme", scheme + (m.engine.smooth_j ? ", pressure from grid-projected J" : ""));
  if (m.projection) {
    line("water", "incompressible (pressure projection): no sound speed");
    line("time step",
         "cfl dx / max(|v|, |v_body|) (cfl " + format("%g", m.projection_cfl) +
             "), at most cfl sqrt(dx / g) = " +
             format("%.3g", m.projection_cfl * std::sqrt(m.dx / kGravity)) + " s; first step " +
             format("%.3g", m.dt_initial) + " s" +
             (m.free_bodies ? "; while a free body is within two cells of another "
                              "body, at most courant " +
                                  format("%g", m.courant) + " times the body contact's period"
                            : ""));
  } else {
    line("sound speed",
         format("%.3g", m.sound_speed) + " m/s" +
             (desc.solver.sound_speed
                  ? " (scene)"
                  : " (10 x expected flow speed " + format("%.3g", m.expected_speed) + " m/s)"));
    line("time step",
         format("%.3g", m.dt_initial) + " s (Eq. 30: acoustic " + format("%.3g", m.dt_acoustic) +
             " s on the " + (m.step_on_cell ? "cell" : "point spacing") +
             (m.step_sound_local ? " and the local sound speed" : "") + ", contact " +
             (std::isfinite(m.dt_contact) ? format("%.3g", m.dt_contact) + " s"
                                          : std::string("none")) +
             "; courant " + format("%g", m.courant) + ", cfl " + format("%g", m.cfl) + ")");
  }
  line("run", format("%g", m.t_end) + " s, output every " + format("%g", m.output_every) + " s, ~" +
                  std::to_string(m.steps_estimate) + " steps, ~" +
                  format("%.3g", double(m.points_estimate) * double(m.steps_estimate)) +
                  " point-steps");
  // cost at the rates `flume bench` measures on this class of machine (2 cores)
  // (the projection's per point-step rate from the run-up scene at dx 0.01 m: its pressure
  // solve costs more per step than the weakly compressible update, on far fewer steps)
  const double rate = m.projection ? 3e6 : m.precision_f32 ? 2.5e7 : 1.5e7;
  line("cost", "~" + format_duration(double(m.points_estimate) * double(m.steps_estimate) / rate) +
                   " at " + format("%.2g", rate) + " point-steps/s");
  line("memory", "~" + format("%.3g", m.bytes_estimate / 1e6) + " MB (" +
                     format("%.0f", m.bytes_per_point) + " B per point)");
  for (const BodyModel& b : m.bodies) {
    std::string what = b.kind == BodyKind::piston  ? "piston"
                       : b.kind == BodyKind::wall  ? "wall"
                       : b.kind == BodyKind::slope ? "slope"
                                                   : "body";
    what += b.motion == Motion::fixed       ? ", fixed"
            : b.motion == Motion::kinematic ? ", kinematic"
                                            : ", free";
    if (b.trajectory)
      what += ", " + std::string(wave::to_string(b.trajectory->theory())) + " stroke " +
              format("%.4g", b.trajectory->stroke()) + " m over " +
              format("%.3g", b.trajectory->duration()) + " s";
    what += ", sphero-radius " + format("%g", b.contact.sphero_radius) + " m, k_n " +
            format("%.4g", b.contact.kn) + " N/m per m";
    if (b.contact.manning > 0)
      what += ", bed friction Manning n " + format("%g", b.contact.manning) + " s/m^(1/3)";
    line("body " + b.name, what);
  }
  for (const GaugeDef& g : desc.gauges) line("gauge " + g.name, "x = " + format("%g", g.x) + " m");
  for (const ProbeDef& p : desc.probes)
    line("probe " + p.name,
         "x = " + format("%g", p.x) + " m, " + std::to_string(p.z.size()) + " points");
  for (const ForceDef& f : desc.forces) line("force", "on " + f.body);
  for (const RunupDef& r : desc.runups) line("runup", "on " + r.body);
  for (const PressureDef& p : desc.pressures) {
    std::string zs;
    for (double z : p.z) zs += (zs.empty() ? "" : ", ") + format("%g", z);
    line("pressure " + p.name, "on " + p.body + " (" + p.face + " face), z = " + zs +
                                   " m, diameter " + format("%g", p.diameter ? *p.diameter : m.dx) +
                                   " m");
  }
  for (const OvertoppingDef& o : desc.overtoppings) line("overtopping", "over " + o.body);
  for (const BreakingDef& b : desc.breakings) {
    std::string where = "on " + b.slope;
    if (b.from || b.to)
      where += format(", crest from x = %g to %g m", b.from.value_or(0.0),
                      b.to.value_or(desc.flume->length));
    line("breaking", where + " (u_crest >= crest celerity)");
  }
  for (const ControlVolumeDef& c : desc.control_volumes) line("control volume " + c.name, "");
  std::string phys = m.viscous ? "viscous stress" : "inviscid";
  phys += m.contact ? ", MPM-SDEM contact" : ", no bodies (no contact code)";
  if (m.free_bodies) phys += ", free bodies";
  if (m.engine.smooth_j) phys += ", pressure smoothing";
  line("physics", phys);
  const bool frames = opt.frames.value_or(desc.output.frames);
  line("outputs",
       std::string("CSV") + (frames ? ", frames" : "") + (desc.output.vtk ? ", VTK" : ""));
}

}  // namespace flume::app
