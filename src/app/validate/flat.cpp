// Validation case "flat": a solitary wave in the 15 m flat flume (scenes/flat_flume.lua, Ren et
// al. cases 1 and 2) against third-order theory (Grimshaw 1971) and the exact (Euler) wave.
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "app/validate/text.hpp"
#include "app/validate/validation.hpp"
#include "core/error.hpp"
#include "core/log.hpp"
#include "core/vec.hpp"
#include "wave/exact_solitary.hpp"
#include "wave/piston.hpp"
#include "wave/solitary.hpp"

namespace flume::app {
namespace fs = std::filesystem;
namespace {

constexpr double kDepth = 0.2, kHeight = 0.1;  // [m]
constexpr double kCalibrateAt = 2.5;           // [m] G1

// The flat flume's points per cell beyond the paper's 4 (2 x 2): 3 x 3 points keep a solitary
// wave's height (dx = 0.02 m, placed exact wave, 2-14 m: -0.34 % H per m with 4, +0.01 % with
// 9, whatever the FLIP share, the time step or the sound speed), at 2.25 times the points. The
// flat flume moves no water faster than the crest's celerity c = 1.72 m/s (no dry-bed front, the
// default's 2 sqrt(g h) = 3.4 m/s), so Cs = 10 c keeps its density errors near 1 % (Mach 0.1)
// at half the steps of the default.
constexpr int kFinePpc = 9;
constexpr double kFlatSoundSpeed = 17;  // [m/s]

// How the flat flume's wave is made: the piston with the paddle of the options, the exact
// paddle calibrated to make H at G1, or the exact wave placed in the water (no generation).
enum class FlatWave { piston, calibrated, placed };

struct FlatResult {
  double dx;
  FlatWave how = FlatWave::piston;
  int ppc = 4;
  std::string label;
  Run run;
  std::vector<double> gx, crest_eta, crest_t;
  double celerity_err = kNaN, arrival_err = kNaN, rmse_eta = kNaN, dev_eta = kNaN;
  double rmse_u = kNaN, rmse_w = kNaN, decay = kNaN, max_height_err = kNaN, max_speed_err = kNaN;
  // [m/s] the same against the exact (Euler) wave's flow: at H/d = 0.5 the third-order series'
  // u falls with height under the crest, the exact wave's rises
  double rmse_u_exact = kNaN, rmse_w_exact = kNaN;
};

// The design crest, linear in t: x0 + c t. The paddle's (driven for the calibrated height
// where calibrated; main.cpp admits only the theories' own names), or the placed wave's, which
// starts at flat_flume.lua's tail = ln(4000) / kappa (kappa the exact tail's decay rate, which
// the scene finds from the third-order celerity: the same to 1e-4) and moves at the exact
// celerity. Returns {x0 [m], c [m/s]}.
std::pair<double, double> design_crest(const FlatResult& fr, const std::string& theory) {
  if (fr.how == FlatWave::placed) {
    const wave::ExactSolitaryWave ex(kHeight, kDepth);
    return {std::log(4000.0) / ex.decay(), ex.celerity()};
  }
  double programmed = kHeight;
  if (fr.how == FlatWave::calibrated)
    programmed = fr.run.summary.at("calibration").at(0).at("programmed_m").get<double>();
  const wave::PistonTrajectory paddle(
      wave::piston_theory(theory).value_or(wave::PistonTheory::goring),
      wave::SolitaryWave(programmed, kDepth));
  const double x0 = paddle.crest_x(0);
  return {x0, paddle.crest_x(1) - x0};
}

// Crests at the gauges, eta/d against third order aligned at each crest, the worst height,
// celerity and arrival errors and the height change per metre.
void gauge_errors(FlatResult& fr, double x0, double c_design) {
  const double d = kDepth, H = kHeight;
  const wave::SolitaryWave sw(H, d);
  const double c3 = sw.celerity(wave::Order::third);
  const Table g = read_csv(fr.run.dir / "gauges.csv");
  const std::vector<double>& t = g["t"];
  std::vector<double> sim_all, th_all;
  for (std::size_t k = 1; k < g.names.size(); ++k) {
    const double x = fr.run.summary.at("gauges").at(k - 1).at("x").get<double>();
    const auto [tc, ec] = crest(t, g.cols[k]);
    fr.gx.push_back(x);
    fr.crest_t.push_back(tc);
    fr.crest_eta.push_back(ec);
    // eta/d against third order aligned at the crest: xi = c3 (t_crest - t)
    for (std::size_t i = 0; i < t.size(); ++i) {
      const double xi = c3 * (tc - t[i]);
      const double e = sw.eta(xi, wave::Order::third);
      if (e < 0.01 * H) continue;
      sim_all.push_back(g.cols[k][i] / d);
      th_all.push_back(e / d);
    }
  }
  fr.rmse_eta = rmse(sim_all, th_all);
  fr.dev_eta = percent_deviation(sim_all, th_all, 0.2 * H / d);
  double worst_h = 0, worst_c = 0, worst_a = 0;
  for (std::size_t i = 0; i < fr.gx.size(); ++i) {
    worst_h = std::max(worst_h, std::abs(fr.crest_eta[i] - H) / H);
    const double t_th = (fr.gx[i] - x0) / c_design;
    worst_a = std::max(worst_a, std::abs(fr.crest_t[i] - t_th));
    if (i > 0) {
      const double c = (fr.gx[i] - fr.gx[i - 1]) / (fr.crest_t[i] - fr.crest_t[i - 1]);
      worst_c = std::max(worst_c, std::abs(c - c3) / c3);
    }
  }
  fr.max_height_err = 100 * worst_h;
  fr.max_speed_err = 100 * worst_c;
  fr.arrival_err = worst_a;
  fr.decay = least_squares_slope(fr.gx, fr.crest_eta);  // height change per metre
}

// Velocities at t = 3 s against third order and the exact wave, the crest placed where the
// gauges saw it.
void probe_errors(FlatResult& fr) {
  if (!fs::exists(fr.run.dir / "probes.csv") || fr.gx.size() < 2) return;
  const double d = kDepth, H = kHeight;
  const wave::SolitaryWave sw(H, d);
  const Table p = read_csv(fr.run.dir / "probes.csv");
  const double c_sim = (fr.gx[1] - fr.gx[0]) / (fr.crest_t[1] - fr.crest_t[0]);
  const double xc = fr.gx[0] + c_sim * (3.0 - fr.crest_t[0]);
  const wave::ExactSolitaryWave ex(H, d);
  std::vector<double> su, tu, sw_, tw, eu, ew, tue, twe;
  for (std::size_t r = 0; r < p.rows(); ++r) {
    if (std::abs(p["t"][r] - 3.0) > 1e-6) continue;
    const std::string& probe = p.text[std::size_t(p.col("probe"))][r];
    double xp = kNaN;
    for (const json::Value& q : fr.run.summary.at("probe_positions"))
      if (q.at("name").get<std::string>() == probe) xp = q.at("x").get<double>();
    const double z = p["z"][r];
    const double xi = xp - xc;
    if (!std::isfinite(p["u"][r]) || z > d + sw.eta(xi, wave::Order::third) - 0.01) continue;
    const Vec2 v = sw.velocity(xi, z, wave::Order::third);
    su.push_back(p["u"][r]), tu.push_back(v.x());
    sw_.push_back(p["w"][r]), tw.push_back(v.y());
    if (z > d + ex.eta(xi) - 0.01) continue;
    try {
      const Vec2 ve = ex.velocity(xi, z);
      eu.push_back(p["u"][r]), tue.push_back(ve.x());
      ew.push_back(p["w"][r]), twe.push_back(ve.y());
    } catch (const NumericalError& e) {
      log_warn(std::string("flat: exact flow not found at a probe: ") + e.what());
    }
  }
  fr.rmse_u = rmse(su, tu);
  fr.rmse_w = rmse(sw_, tw);
  fr.rmse_u_exact = rmse(eu, tue);
  fr.rmse_w_exact = rmse(ew, twe);
}

FlatResult flat_run(Validation& v, double dx, const std::string& scheme, FlatWave how,
                    int ppc = 4) {
  FlatResult fr;
  fr.dx = dx;
  fr.how = how;
  fr.ppc = ppc;
  const std::string theory = how == FlatWave::piston ? v.opt.paddle : "exact";
  Settings sets = {{"dx", num(dx, 6)}, {"scheme", scheme}, {"theory", theory}};
  std::string tag;
  if (how == FlatWave::piston) {
    fr.label = v.opt.paddle + " piston";
    tag = "piston_" + theory;
  } else if (how == FlatWave::calibrated) {
    fr.label = "exact piston, calibrated at G1";
    tag = "calibrated_exact";
    sets.push_back({"calibrate", num(kCalibrateAt)});
  } else {
    fr.label = "exact wave placed in the water";
    tag = "placed_exact";
    sets.push_back({"incident", "wave"});
  }
  if (ppc != 4) {
    sets.push_back({"ppc", std::to_string(ppc)});
    fr.label += ", " + std::to_string(ppc) + " points per cell";
    // the incompressible scheme has no sound speed (and refuses the key)
    if (scheme != "projection") {
      sets.push_back({"sound_speed", num(kFlatSoundSpeed)});
      fr.label += ", Cs " + num(kFlatSoundSpeed) + " m/s";
    }
    tag += "_ppc" + std::to_string(ppc);
  }
  char name[96];
  std::snprintf(name, sizeof name, "flat_%s_%s_dx%g", scheme.c_str(), tag.c_str(), dx);
  fr.run = v.run_scene("flat_flume.lua", sets, name);
  if (!fr.run.ok) return fr;
  const auto [x0, c_design] = design_crest(fr, theory);
  gauge_errors(fr, x0, c_design);
  probe_errors(fr);
  return fr;
}

json::Value to_json(const FlatResult& r) {
  json::Value crests = json::Value::array();
  for (double e : r.crest_eta) crests.push_back(e);
  return json::Value{{"dx", r.dx},
                     {"points_per_cell", r.ppc},
                     {"wave", r.label},
                     {"crest_m", crests},
                     {"crest_height_error_pct", r.max_height_err},
                     {"celerity_error_pct", r.max_speed_err},
                     {"arrival_error_s", r.arrival_err},
                     {"rmse_eta_over_d", r.rmse_eta},
                     {"deviation_pct", r.dev_eta},
                     {"rmse_u", r.rmse_u},
                     {"rmse_w", r.rmse_w},
                     {"rmse_u_exact", r.rmse_u_exact},
                     {"rmse_w_exact", r.rmse_w_exact},
                     {"decay_per_m", r.decay},
                     {"wall_s", r.run.wall_s},
                     {"ok", r.run.ok}};
}

std::vector<std::string> table_row(const FlatResult& r) {
  std::string crests;
  for (double e : r.crest_eta) crests += (crests.empty() ? "" : ", ") + num(e, 4);
  return {r.label,
          num(r.dx),
          crests,
          pct(r.max_height_err),
          pct(r.max_speed_err),
          num(r.arrival_err, 3),
          num(r.rmse_eta, 3),
          pct(r.dev_eta),
          num(r.rmse_u, 3),
          num(r.rmse_w, 3),
          num(r.rmse_u_exact, 3),
          num(r.rmse_w_exact, 3),
          num(100 * r.decay / kHeight, 3),
          cost_text(r.run)};
}

// The gauges of the judged run against third order, aligned at each crest.
Figure gauge_figure(const FlatResult& best) {
  const double d = kDepth;
  const wave::SolitaryWave sw(kHeight, d);
  const double c3 = sw.celerity(wave::Order::third);
  const Table g = read_csv(best.run.dir / "gauges.csv");
  Figure f;
  f.title = "Gauges against third-order theory (" + best.label + ", dx = " + num(best.dx) + " m)";
  f.xlabel = "t [s]";
  f.ylabel = "eta / d";
  for (std::size_t k = 1; k < g.names.size(); ++k) {
    Series s{g.names[k] + " flume", g["t"], {}, "lines lw 2"};
    for (double e : g.cols[k]) s.y.push_back(e / d);
    f.series.push_back(s);
    Series th{g.names[k] + " third order", {}, {}, "lines dt 2 lw 1.5 lc rgb 'black'"};
    for (double t : g["t"]) {
      th.x.push_back(t);
      th.y.push_back(sw.eta(c3 * (best.crest_t[k - 1] - t), wave::Order::third) / d);
    }
    f.series.push_back(th);
  }
  f.extra = "set yrange [-0.1:0.6]";
  return f;
}

// The flat flume's runs under one scheme: its table, figure and criteria.
std::vector<Validation::Measure> flat_scheme(Validation& v, const std::string& scheme,
                                             std::vector<FlatResult>& res) {
  std::vector<double> dxs =
      v.opt.quick ? std::vector<double>{0.02} : std::vector<double>{0.02, 0.01};
  if (v.opt.fine) dxs.push_back(0.005);
  for (double dx : dxs) res.push_back(flat_run(v, dx, scheme, FlatWave::piston));
  const double dx_ref = dxs.size() > 1 ? 0.01 : dxs.front();
  res.push_back(flat_run(v, dx_ref, scheme, FlatWave::placed));
  res.push_back(flat_run(v, dx_ref, scheme, FlatWave::calibrated, kFinePpc));
  std::vector<std::vector<std::string>> rows;
  json::Value js = json::Value::array();
  for (const FlatResult& r : res) rows.push_back(table_row(r)), js.push_back(to_json(r));
  if (scheme != "paper") v.md += "### Scheme \"" + scheme + "\"\n\n";
  v.md +=
      md_table({"wave", "dx [m]", "crest at G1-G4 [m]", "worst crest height error",
                "worst crest speed error (vs third order)", "worst arrival error [s]", "RMSE eta/d",
                "deviation", "RMSE u [m/s]", "RMSE w [m/s]", "RMSE u vs exact [m/s]",
                "RMSE w vs exact [m/s]", "height change [%H per m]", "cost"},
               rows);
  v.md += "\n";
  v.results[scheme_key("flat", scheme)] = js;
  std::vector<Validation::Measure> ms;
  for (const FlatResult& r : res)
    ms.push_back({r.label + ", dx " + num(r.dx), r.max_height_err, &r.run});
  // figures and criteria from the calibrated run
  const FlatResult& best = res.back();
  const std::string tag = scheme_tag("flat", scheme);
  if (!best.run.ok) {
    v.criterion(false, tag + ": the calibrated run failed (" + best.run.error + ")");
    return ms;
  }
  v.md += v.figure(gauge_figure(best), scheme_key("flat_gauges", scheme) + ".png");
  const double worst = best.max_height_err;
  v.criterion(best.dx < 0.011, worst <= 3,
              tag + ": crest at every gauge within 3 % of H at dx = 0.01, " + best.label + " (" +
                  pct(worst) + ")");
  v.criterion(best.dx < 0.011, best.max_speed_err <= 1.5,
              tag + ": crest speed between gauges within 1.5 % of third-order celerity, " +
                  best.label + " (" + pct(best.max_speed_err) + ")");
  return ms;
}

}  // namespace

void case_flat(Validation& v) {
  v.md += text::flat_intro(v.opt.paddle);
  // the results live here until the comparison has read their runs
  std::vector<std::vector<FlatResult>> res(v.opt.schemes.size());
  v.compare_schemes(
      "flat", "worst crest height error [%]",
      [&](const std::string& scheme, std::size_t k) { return flat_scheme(v, scheme, res[k]); });
  // the ladder: the exact wave placed in a 7 m flume, its crest at G1 (2.5 m) and G2 (5 m)
  Ladder l;
  l.name = "flat";
  l.scene = "flat_flume.lua";
  l.precision = true;
  l.fixed = {{"incident", "wave"}, {"length", "7"}, {"until_t", "3"}};
  l.quantity = "crest height error at G1-G2 [% of H]";
  l.reference = "the placed wave's own height H (the error is the worst gauge's, signed)";
  l.reference_value = 0;
  l.relative = false;
  l.value = [](const Run& r) {
    const Table g = read_csv(r.dir / "gauges.csv");
    double worst = kNaN;
    for (std::size_t k = 1; k < g.names.size(); ++k) {
      const double e = 100 * (crest(g["t"], g.cols[k]).second - kHeight) / kHeight;
      if (!(std::abs(e) <= std::abs(worst))) worst = e;
    }
    return worst;
  };
  v.convergence(l);
}

}  // namespace flume::app
