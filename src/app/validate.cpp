// `flume validate`: the validation cases of DESIGN.md, run from the shipped scenes, compared
// with theory and experiment, written up as report.md with figures.
//
//   flat       15 m flume, d = 0.2 m, H = 0.1 m (Ren et al. case 1 and 2): crest height, celerity,
//              arrival, eta/d against third-order theory (Grimshaw 1971), probe velocities,
//              height decay, and a convergence table over dx
//   runup      run-up on a vertical wall, H/d = 0.1 .. 0.6, against Su & Mirie (1980) and
//              Chan & Street (1970) experiments and SUMMAC points
//   impact     the wall force of the same runs, F/(rho g d^2) against tau = (t - t0) sqrt(g/d),
//              single against double peaks; and the Hess et al. layout (full runs)
//   slope      a seawall behind slopes 1/10, 1/12, 1/15: Froude number in a control volume and
//              force histories (Ren et al. Sec. 5, Figs. 21-23)
//   dam_break  the Martin & Moyce (1952) surge front, both schemes
//
// Every result sits next to its cost (points, steps, wall time, point-steps per second). Error
// metrics are Ren et al.'s Eqs. (31)-(32), in the paper's normalisations (eta/d, R/d,
// F/(rho g d^2), u/sqrt(g d)).
#include <omp.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>

#include "app/commands.hpp"
#include "app/report.hpp"
#include "app/run.hpp"
#include "core/atomic_file.hpp"
#include "core/error.hpp"
#include "core/json.hpp"
#include "core/log.hpp"
#include "core/vec.hpp"
#include "wave/piston.hpp"
#include "wave/solitary.hpp"

namespace flume::app {
namespace fs = std::filesystem;
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kRho = 1000;  // [kg/m^3] the scenes' water

// One run of a scene and what it cost.
struct Run {
  fs::path dir;
  json::Value summary;
  bool ok = false;
  std::string error;
  double wall_s = 0;
};

struct Context {
  const ValidateOptions& opt;
  fs::path out, scenes, refs;
  std::string md;        // the report
  json::Object results;  // validate.json
  std::vector<std::string> failed_criteria;
  int runs_failed = 0;
  double total_s = 0;
};

std::string cost_text(const Run& r) {
  if (!r.ok) return "failed: " + r.error;
  const json::Value& s = r.summary;
  return num(s["points"].as_number(), 6) + " points, " + num(s["steps"].as_number(), 6) +
         " steps, " + num(r.wall_s, 3) + " s, " + num(s["particle_steps_per_s"].as_number(), 3) +
         " point-steps/s";
}

Run run_scene(Context& cx, const std::string& scene,
              const std::vector<std::pair<std::string, std::string>>& sets,
              const std::string& name) {
  Run r;
  r.dir = cx.out / "runs" / name;
  RunOptions o;
  o.scene = cx.scenes / scene;
  o.overrides = sets;
  o.out = r.dir;
  o.threads = cx.opt.threads;
  o.frames = false;
  o.quiet = true;
  std::string what = scene;
  for (const auto& [k, v] : sets) what += " " + k + "=" + v;
  std::fprintf(stderr, "validate: %s ...", what.c_str());
  std::fflush(stderr);
  const auto t0 = std::chrono::steady_clock::now();
  try {
    RunResult res = run(o);
    r.summary = json::parse(json::dump(res.summary));
    // the final summary.json has the run's figures (points, steps, wall time ...)
    r.summary = json::parse([&] {
      std::ifstream in(r.dir / "summary.json");
      std::stringstream ss;
      ss << in.rdbuf();
      return ss.str();
    }());
    r.ok = r.summary["status"].as_string() == "ok";
    if (!r.ok) r.error = r.summary["status"].as_string();
  } catch (const std::exception& e) {
    r.error = e.what();
    ++cx.runs_failed;
  }
  r.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  cx.total_s += r.wall_s;
  std::fprintf(stderr, " %s (%.1f s)\n", r.ok ? "ok" : r.error.c_str(), r.wall_s);
  return r;
}

std::string figure(Context& cx, const Figure& f, const std::string& file) {
  const std::string why = plot(f, cx.out / file);
  if (why.empty()) return "![" + f.title + "](" + file + ")\n\n";
  return "(figure " + file + " not drawn: " + why + ")\n\n";
}

// A criterion stated for the paper's resolution: judged only when the runs were made there.
void criterion(Context& cx, bool evaluated, bool ok, const std::string& what) {
  if (!evaluated) {
    cx.md += "- not judged (coarse runs; stated for dx = 0.01 m): " + what + "\n";
    return;
  }
  cx.md += std::string("- ") + (ok ? "PASS" : "FAIL") + ": " + what + "\n";
  if (!ok) cx.failed_criteria.push_back(what);
}
void criterion(Context& cx, bool ok, const std::string& what) {
  criterion(cx, true, ok, what);
}

std::string pct(double v) {
  return std::isfinite(v) ? num(v, 3) + " %" : "-";
}

// --- flat flume ------------------------------------------------------------------------------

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

constexpr double kCalibrateAt = 2.5;  // [m] G1

// The flat flume's points per cell beyond the paper's 4 (2 x 2): 3 x 3 points keep a solitary
// wave's height (dx = 0.02 m, placed exact wave, 2-14 m: -0.34 % H per m with 4, +0.01 % with
// 9, whatever the FLIP share, the time step or the sound speed), at 2.25 times the points. The
// flat flume moves no water faster than the crest's celerity c = 1.72 m/s (no dry-bed front, the
// default's 2 sqrt(g h) = 3.4 m/s), so Cs = 10 c keeps its density errors near 1 % (Mach 0.1)
// at half the steps of the default.
constexpr int kFinePpc = 9;
constexpr double kFlatSoundSpeed = 17;  // [m/s]

FlatResult flat_run(Context& cx, double dx, const std::string& scheme, FlatWave how, int ppc = 4) {
  const double d = 0.2, H = 0.1;
  FlatResult fr;
  fr.dx = dx;
  fr.how = how;
  fr.ppc = ppc;
  const std::string theory = how == FlatWave::piston ? cx.opt.paddle : "exact";
  std::vector<std::pair<std::string, std::string>> sets = {
      {"dx", num(dx, 6)}, {"scheme", scheme}, {"theory", theory}};
  std::string tag;
  if (how == FlatWave::piston) {
    fr.label = cx.opt.paddle + " piston";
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
    sets.push_back({"sound_speed", num(kFlatSoundSpeed)});
    fr.label +=
        ", " + std::to_string(ppc) + " points per cell, Cs " + num(kFlatSoundSpeed) + " m/s";
    tag += "_ppc" + std::to_string(ppc);
  }
  char name[96];
  std::snprintf(name, sizeof name, "flat_%s_%s_dx%g", scheme.c_str(), tag.c_str(), dx);
  fr.run = run_scene(cx, "flat_flume.lua", sets, name);
  if (!fr.run.ok) return fr;
  const wave::SolitaryWave sw(H, d);
  const double c3 = sw.celerity(wave::Order::third);
  // the design crest, linear in t: the paddle's (driven for the calibrated height where
  // calibrated; main.cpp admits only the theories' own names), or the placed wave's, which
  // starts at flat_flume.lua's tail = ln(4000) / kappa (kappa the exact tail's decay rate,
  // which the scene finds from the third-order celerity: the same to 1e-4) and moves at the
  // exact celerity
  double x0 = 0, c_design = 0;
  if (how == FlatWave::placed) {
    const wave::ExactSolitaryWave ex(H, d);
    x0 = std::log(4000.0) / ex.decay();
    c_design = ex.celerity();
  } else {
    double programmed = H;
    if (how == FlatWave::calibrated)
      programmed = fr.run.summary["calibration"].as_array()[0]["programmed_m"].as_number();
    const wave::PistonTrajectory paddle(
        wave::piston_theory(theory).value_or(wave::PistonTheory::goring),
        wave::SolitaryWave(programmed, d));
    x0 = paddle.crest_x(0);
    c_design = paddle.crest_x(1) - x0;
  }
  const Table g = read_csv(fr.run.dir / "gauges.csv");
  const std::vector<double>& t = g["t"];
  std::vector<double> sim_all, th_all;
  for (std::size_t k = 1; k < g.names.size(); ++k) {
    const double x = fr.run.summary["gauges"].as_array()[k - 1]["x"].as_number();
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
  // height decay per metre: least-squares slope of crest height against x
  {
    const double n = double(fr.gx.size());
    double sx = 0, sy = 0, sxx = 0, sxy = 0;
    for (std::size_t i = 0; i < fr.gx.size(); ++i)
      sx += fr.gx[i], sy += fr.crest_eta[i], sxx += fr.gx[i] * fr.gx[i],
          sxy += fr.gx[i] * fr.crest_eta[i];
    fr.decay = (n * sxy - sx * sy) / (n * sxx - sx * sx);
  }
  // velocities at t = 3 s against third order, the crest placed where the gauges saw it
  if (fs::exists(fr.run.dir / "probes.csv") && fr.gx.size() >= 2) {
    const Table p = read_csv(fr.run.dir / "probes.csv");
    const double c_sim = (fr.gx[1] - fr.gx[0]) / (fr.crest_t[1] - fr.crest_t[0]);
    const double xc = fr.gx[0] + c_sim * (3.0 - fr.crest_t[0]);
    const wave::ExactSolitaryWave ex(H, d);
    std::vector<double> su, tu, sw_, tw, eu, ew, tue, twe;
    for (std::size_t r = 0; r < p.rows(); ++r) {
      if (std::abs(p["t"][r] - 3.0) > 1e-6) continue;
      const std::string& probe = p.text[std::size_t(p.col("probe"))][r];
      double xp = kNaN;
      for (const json::Value& q : fr.run.summary["probe_positions"].as_array())
        if (q["name"].as_string() == probe) xp = q["x"].as_number();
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
  return fr;
}

void case_flat(Context& cx) {
  const double d = 0.2, H = 0.1;
  cx.md += "## Flat flume: generation and propagation (15 m, d = 0.2 m, H = 0.1 m)\n\n";
  cx.md +=
      "A piston makes the wave (theory \"" + cx.opt.paddle +
      "\"; Goring's first-order paddle makes a KdV pulse, a few percent short of the volume of "
      "a solitary wave of its height, which sinks as it reshapes; \"third\" and \"exact\" "
      "drive it with the third-order and the fully nonlinear wave); gauges G1-G4 at x = 2.5, 5, "
      "7.5, 10 m; probe arrays "
      "V1-V5 0.25 m apart around the crest at t = 3 s. Reference: third-order theory "
      "(Grimshaw 1971; celerity Fenton 1972), aligned at each gauge's crest; crest height and "
      "time from a parabola through the top tenth of each gauge's series. RMSE of eta/d over "
      "the wave (eta > 1 % of H); percent deviation (Eq. 32) where eta > 20 % of H. Velocities "
      "at t = 3 s against third order, and against the exact (Euler) wave's flow: at H/d = 0.5 "
      "the third-order u falls with height under the crest, the exact one rises, as the "
      "flume's does. Paper (Ren et al., dx = 0.01 m): RMSE 0.0053-0.0117, deviation "
      "0.52-1.33 %; velocity RMSE 1.4e-3 to 4.3e-3.\n\n";
  cx.md +=
      "Three ways to make the wave. The **piston** as the paper drives it (theory \"" +
      cx.opt.paddle +
      "\"), with the paper's 4 points per cell (2 x 2). A piston moving with the wave's "
      "depth-mean velocity displaces the wave's volume, but its uniform velocity cannot match "
      "the wave's, faster at the surface than at the bed: the pulse settles into a lower wave "
      "and a trailing tail. The **exact wave placed in the water** at t = 0 (flat_flume.lua "
      "incident = wave) shows the flume's propagation alone: with 4 points per cell it loses "
      "0.3-0.7 % of H per metre at dx = 0.02 and 0.01 m, whatever the FLIP share, the "
      "time step or the sound speed; with 9 (3 x 3) it keeps its height (+0.01 % per m, dx = "
      "0.02 m, 2-14 m). The **exact piston calibrated at G1** (calibrate = 2.5) with 9 points per "
      "cell is driven for the height that makes H at 2.5 m, found by short runs of the paddle "
      "alone before the run, as a laboratory flume is calibrated; the criteria judge it (at G1 "
      "it holds by construction, to the calibration's 0.25 % and the gauge's jitter; G2-G4 "
      "test it). It runs with Cs = 17 m/s, ten times the crest's celerity, the fastest water in "
      "this flume (the default, ten times a dry-bed front 2 sqrt(g h), doubles the steps).\n\n";
  std::vector<double> dxs =
      cx.opt.quick ? std::vector<double>{0.02} : std::vector<double>{0.02, 0.01};
  if (cx.opt.fine) dxs.push_back(0.005);
  std::vector<FlatResult> res;
  for (double dx : dxs) res.push_back(flat_run(cx, dx, "paper", FlatWave::piston));
  const double dx_ref = dxs.size() > 1 ? 0.01 : dxs.front();
  res.push_back(flat_run(cx, dx_ref, "paper", FlatWave::placed));
  res.push_back(flat_run(cx, dx_ref, "paper", FlatWave::calibrated, kFinePpc));
  std::vector<std::vector<std::string>> rows;
  json::Array js;
  for (const FlatResult& r : res) {
    std::string crests;
    for (double e : r.crest_eta) crests += (crests.empty() ? "" : ", ") + num(e, 4);
    rows.push_back({r.label, num(r.dx), crests, pct(r.max_height_err), pct(r.max_speed_err),
                    num(r.arrival_err, 3), num(r.rmse_eta, 3), pct(r.dev_eta), num(r.rmse_u, 3),
                    num(r.rmse_w, 3), num(r.rmse_u_exact, 3), num(r.rmse_w_exact, 3),
                    num(100 * r.decay / H, 3), cost_text(r.run)});
    js.push_back(json::Object{{"dx", r.dx},
                              {"points_per_cell", r.ppc},
                              {"wave", r.label},
                              {"crest_m",
                               [&] {
                                 json::Array a;
                                 for (double e : r.crest_eta) a.push_back(e);
                                 return json::Value(a);
                               }()},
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
                              {"ok", r.run.ok}});
  }
  cx.md +=
      md_table({"wave", "dx [m]", "crest at G1-G4 [m]", "worst crest height error",
                "worst crest speed error (vs third order)", "worst arrival error [s]", "RMSE eta/d",
                "deviation", "RMSE u [m/s]", "RMSE w [m/s]", "RMSE u vs exact [m/s]",
                "RMSE w vs exact [m/s]", "height change [%H per m]", "cost"},
               rows);
  cx.md += "\n";
  cx.results.emplace_back("flat", json::Value(js));
  // figures and criteria from the calibrated run
  const FlatResult* best = &res.back();
  if (!best->run.ok) {
    criterion(cx, false, "flat: the calibrated run failed (" + best->run.error + ")");
    return;
  }
  const wave::SolitaryWave sw(H, d);
  const double c3 = sw.celerity(wave::Order::third);
  const Table g = read_csv(best->run.dir / "gauges.csv");
  Figure f;
  f.title = "Gauges against third-order theory (" + best->label + ", dx = " + num(best->dx) + " m)";
  f.xlabel = "t [s]";
  f.ylabel = "eta / d";
  for (std::size_t k = 1; k < g.names.size(); ++k) {
    Series s{g.names[k] + " flume", g["t"], {}, "lines lw 2"};
    for (double e : g.cols[k]) s.y.push_back(e / d);
    f.series.push_back(s);
    Series th{g.names[k] + " third order", {}, {}, "lines dt 2 lw 1.5 lc rgb 'black'"};
    for (double t : g["t"]) {
      th.x.push_back(t);
      th.y.push_back(sw.eta(c3 * (best->crest_t[k - 1] - t), wave::Order::third) / d);
    }
    f.series.push_back(th);
  }
  f.extra = "set yrange [-0.1:0.6]";
  cx.md += figure(cx, f, "flat_gauges.png");
  const double worst = best->max_height_err;
  criterion(cx, best->dx < 0.011, worst <= 3,
            "flat: crest at every gauge within 3 % of H at dx = 0.01, " + best->label + " (" +
                pct(worst) + ")");
  criterion(cx, best->dx < 0.011, best->max_speed_err <= 1.5,
            "flat: crest speed between gauges within 1.5 % of third-order celerity, " +
                best->label + " (" + pct(best->max_speed_err) + ")");
}

// --- run-up and impact -----------------------------------------------------------------------

struct WallRun {
  double eps;
  Run run;
  double R = kNaN;  // R/d
};

double su_mirie(double e) {
  return 2 * e + 0.5 * e * e + 0.75 * e * e * e;
}  // Su & Mirie (1980)

// The closest any run-up curve within 3 % of Su & Mirie over H/d = 0.1-0.5 (the first run-up
// criterion) comes to experiments (eps_i, r_i), if it departs from the theory as a quadratic:
// R = SM(eps) (1 + delta(eps)), delta a quadratic through its values at H/d = 0.1, 0.3 and 0.5,
// each searched over -3..3 % in 0.2 % steps, kept where |delta| <= 3 % all over 0.1-0.5 (above
// 0.5, three of the experiments, delta runs on as the same quadratic).
// Returns the least RMS percent deviation and delta at 0.1, 0.3, 0.5 [-].
std::array<double, 4> su_mirie_band_bound(const std::vector<double>& eps,
                                          const std::vector<double>& r) {
  std::array<double, 4> best{kInf, kNaN, kNaN, kNaN};
  auto delta = [](double a, double b, double c, double e) {  // Lagrange through 0.1, 0.3, 0.5
    return a * (e - 0.3) * (e - 0.5) / 0.08 - b * (e - 0.1) * (e - 0.5) / 0.04 +
           c * (e - 0.1) * (e - 0.3) / 0.08;
  };
  for (int ia = -15; ia <= 15; ++ia)
    for (int ib = -15; ib <= 15; ++ib)
      for (int ic = -15; ic <= 15; ++ic) {
        const double a = 0.002 * ia, b = 0.002 * ib, c = 0.002 * ic;
        bool inside = true;
        for (int k = 0; k <= 40 && inside; ++k)
          inside = std::abs(delta(a, b, c, 0.1 + 0.01 * k)) <= 0.03 + 1e-12;
        if (!inside) continue;
        double ms = 0;
        for (std::size_t i = 0; i < eps.size(); ++i) {
          const double dev = 100 * (su_mirie(eps[i]) * (1 + delta(a, b, c, eps[i])) - r[i]) / r[i];
          ms += dev * dev;
        }
        const double rms = std::sqrt(ms / double(eps.size()));
        if (rms < best[0]) best = {rms, a, b, c};
      }
  return best;
}

// Monotone cubic interpolation (Fritsch & Carlson 1980) of y(x), x increasing, at xq inside
// [x0, xn]: the flume's run-up curve read at the experiments' H/d.
double monotone_cubic(const std::vector<double>& x, const std::vector<double>& y, double xq) {
  const std::size_t n = x.size();
  if (n < 2 || !(xq >= x.front() && xq <= x.back())) return kNaN;
  std::vector<double> sec(n - 1), m(n);
  for (std::size_t i = 0; i + 1 < n; ++i) sec[i] = (y[i + 1] - y[i]) / (x[i + 1] - x[i]);
  m[0] = sec[0];
  m[n - 1] = sec[n - 2];
  for (std::size_t i = 1; i + 1 < n; ++i)
    m[i] = sec[i - 1] * sec[i] <= 0 ? 0.0 : 0.5 * (sec[i - 1] + sec[i]);
  for (std::size_t i = 0; i + 1 < n; ++i) {
    if (sec[i] == 0) {
      m[i] = m[i + 1] = 0;
      continue;
    }
    const double a = m[i] / sec[i], b = m[i + 1] / sec[i], r = a * a + b * b;
    if (r > 9) m[i] *= 3 / std::sqrt(r), m[i + 1] *= 3 / std::sqrt(r);
  }
  std::size_t i = 0;
  while (i + 2 < n && xq > x[i + 1]) ++i;
  const double h = x[i + 1] - x[i], t = (xq - x[i]) / h, t2 = t * t, t3 = t2 * t;
  return (2 * t3 - 3 * t2 + 1) * y[i] + (t3 - 2 * t2 + t) * h * m[i] +
         (-2 * t3 + 3 * t2) * y[i + 1] + (t3 - t2) * h * m[i + 1];
}

std::vector<WallRun> wall_runs;  // the piston's, shared by runup and impact
std::vector<WallRun> wave_runs;  // the exact wave placed in the water, for runup

// One run of runup_wall.lua: the piston with the paddle of the options (the paper's 4 points
// per cell), or (wave = true) the exact wave placed in the water in front of the wall, with
// kFinePpc points per cell, which keep its height as it runs in (see flat_run).
WallRun wall_run(Context& cx, double eps, double dx, bool wave = false) {
  WallRun w;
  w.eps = eps;
  char name[80];
  const std::string theory = wave ? "exact" : cx.opt.paddle;
  const int ppc = wave ? kFinePpc : 4;
  std::snprintf(name, sizeof name, "runup_%s_%s_eps%g_dx%g_ppc%d", wave ? "wave" : "piston",
                theory.c_str(), eps, dx, ppc);
  w.run = run_scene(cx, "runup_wall.lua",
                    {{"eps", num(eps)},
                     {"dx", num(dx)},
                     {"ppc", std::to_string(ppc)},
                     {"incident", wave ? "wave" : "piston"},
                     {"theory", theory}},
                    name);
  if (w.run.ok) w.R = w.run.summary["runup"].as_array()[0]["runup_max_over_d"].as_number();
  return w;
}

constexpr double kSweep[] = {0.1, 0.2, 0.3, 0.4, 0.5, 0.6};  // H/d of the run-up sweeps

// The sweep of one incident wave at the resolution of the options, made once.
void ensure_sweep(Context& cx, std::vector<WallRun>& runs, bool wave) {
  if (!runs.empty()) return;
  const double dx = cx.opt.quick ? 0.02 : 0.01;
  for (double eps : kSweep) runs.push_back(wall_run(cx, eps, dx, wave));
}

// With --fine: the incident-wave sweep again at dx = 0.005 m against Su & Mirie (9 points per
// cell: 10-25 minutes a run on 2 cores, estimated from 4-10 with 4); a convergence check, not a
// criterion of its own.
void runup_fine(Context& cx) {
  const double dx = 0.005;
  cx.md += "\nThe incident-wave sweep at dx = " + num(dx) + " m (--fine):\n\n";
  std::vector<std::vector<std::string>> rows;
  json::Array js;
  double worst = 0;
  for (double eps : kSweep) {
    const WallRun w = wall_run(cx, eps, dx, true);
    const double th = su_mirie(eps), dev = 100 * (w.R - th) / th;
    // a failed run fails the sweep: its deviation is infinite
    if (eps <= 0.5 + 1e-9) worst = std::max(worst, std::isfinite(dev) ? std::abs(dev) : kInf);
    rows.push_back({num(eps), num(w.R), num(th), pct(dev), cost_text(w.run)});
    js.push_back(json::Object{{"eps", eps}, {"R_over_d", w.R}, {"dev_su_mirie_pct", dev}});
  }
  cx.md += md_table({"H/d", "R/d flume", "Su & Mirie", "deviation", "cost"}, rows);
  cx.md += "\nworst deviation for H/d = 0.1-0.5 at dx = " + num(dx) + " m: " + pct(worst) + "\n\n";
  cx.results.emplace_back("runup_fine", json::Value(js));
}

void case_runup(Context& cx) {
  ensure_sweep(cx, wave_runs, true);
  ensure_sweep(cx, wall_runs, false);
  const double dx = cx.opt.quick ? 0.02 : 0.01;
  cx.md += "## Run-up on a vertical wall (d = 0.2 m, dx = " + num(dx) + " m)\n\n";
  cx.md +=
      "Maximum run-up R (the highest water within one point spacing of the wall, every step) "
      "against Su & Mirie (1980) R/d = 2 eps + eps^2/2 + 3/4 eps^3, the Chan & Street (1970) "
      "experiments and their SUMMAC points. Paper (Ren et al.): 0.87-3.65 % deviation.\n\n"
      "Two incident waves. **wave**: the exact (Euler) solitary wave of height H placed in the "
      "water in front of the wall (runup_wall.lua incident = wave; the flume is as long as the "
      "wave, 2.5 m or more): the wave the theory and the experiments' measured H refer to, so "
      "the criteria judge it. **piston**: the paper's 2.5 m flume with the paddle (theory \"" +
      cx.opt.paddle +
      "\", the paper's 4 points per cell). A piston moving with the wave's depth-mean velocity "
      "makes a crest lower than H (flume validate flat), so its run-up is low by about twice "
      "that. The wave runs in with 9 points per cell: with 4 a wave loses 0.3-0.7 % of its "
      "height per metre (flume validate flat), and at H/d = 0.1 R/d is 4 % low.\n\n";
  const Table ex = read_csv(cx.refs / "chan_street_1970_wall_runup_experiments.csv");
  const Table sp = read_csv(cx.refs / "chan_street_1970_wall_runup_summac_points.csv");
  const Table sc = read_csv(cx.refs / "chan_street_1970_wall_runup_summac_curve.csv");
  std::vector<std::vector<std::string>> rows;
  json::Array js;
  double worst_sm = 0;
  std::vector<double> sim, sm, eps_ok, r_ok;
  for (std::size_t i = 0; i < wave_runs.size(); ++i) {
    const WallRun &w = wave_runs[i], &p = wall_runs[i];
    const double th = su_mirie(w.eps);
    const double summac = interp(sp["H_over_d"], sp["R_over_d"], w.eps);
    const double dsm = 100 * (w.R - th) / th, dp = 100 * (p.R - th) / th;
    // a failed run fails the sweep: its deviation is infinite
    if (w.eps <= 0.5 + 1e-9)
      worst_sm = std::max(worst_sm, std::isfinite(dsm) ? std::abs(dsm) : kInf);
    sim.push_back(w.R), sm.push_back(th);
    if (std::isfinite(w.R)) eps_ok.push_back(w.eps), r_ok.push_back(w.R);
    rows.push_back({num(w.eps), num(w.R), pct(dsm), cost_text(w.run), num(p.R), pct(dp),
                    cost_text(p.run), num(th), num(summac, 3)});
    js.push_back(json::Object{{"eps", w.eps},
                              {"points_per_cell", kFinePpc},
                              {"R_over_d", w.R},
                              {"su_mirie", th},
                              {"dev_su_mirie_pct", dsm},
                              {"wall_s", w.run.wall_s},
                              {"piston_points_per_cell", 4},
                              {"piston_R_over_d", p.R},
                              {"piston_dev_su_mirie_pct", dp},
                              {"piston_wall_s", p.run.wall_s}});
  }
  cx.md +=
      md_table({"H/d", "R/d wave (" + std::to_string(kFinePpc) + " points per cell)", "deviation",
                "cost", "R/d piston", "deviation", "cost", "Su & Mirie", "SUMMAC"},
               rows);
  cx.md += "\nRMSE of R/d against Su & Mirie (wave): " + num(rmse(sim, sm), 3) + "\n\n";

  // Chan & Street's experiments, point by point: the flume's curve (monotone cubic through the
  // sweep) and Su & Mirie read at each experiment's H/d. Repeated experiments at one H/d differ
  // by up to 12 % (0.66 and 0.74 at 0.31; 1.36 and 1.51 at 0.55), so the measure is the RMS
  // of the percent deviations, with their mean (the bias) and the worst beside it.
  std::vector<std::vector<std::string>> erows;
  std::vector<double> dev_fl, dev_th, dev_p, eps_p, r_p, ex_eps, ex_r;
  for (const WallRun& w : wall_runs)
    if (std::isfinite(w.R)) eps_p.push_back(w.eps), r_p.push_back(w.R);
  json::Array ejs;
  for (std::size_t i = 0; i < ex.rows(); ++i) {
    const double e = ex["H_over_d"][i], r = ex["R_over_d"][i];
    if (e > 0.6 + 1e-9) continue;
    ex_eps.push_back(e), ex_r.push_back(r);
    const double fl = monotone_cubic(eps_ok, r_ok, e), th = su_mirie(e);
    const double dfl = 100 * (fl - r) / r, dth = 100 * (th - r) / r;
    if (std::isfinite(dfl)) dev_fl.push_back(dfl);
    dev_th.push_back(dth);
    const double dp = 100 * (monotone_cubic(eps_p, r_p, e) - r) / r;
    if (std::isfinite(dp)) dev_p.push_back(dp);
    erows.push_back({num(e), num(r), num(fl, 4), pct(dfl), num(th, 4), pct(dth)});
    ejs.push_back(json::Object{{"eps", e}, {"R_over_d_exp", r}, {"R_over_d_flume", fl}});
  }
  // mean, RMS and worst of the percent deviations; NaN (printed "-") for none
  auto stats = [](const std::vector<double>& v) {
    if (v.empty()) return std::array<double, 3>{kNaN, kNaN, kNaN};
    double mean = 0, ms = 0, worst = 0;
    for (double x : v) mean += x, ms += x * x, worst = std::max(worst, std::abs(x));
    const double n = double(v.size());
    return std::array<double, 3>{mean / n, std::sqrt(ms / n), worst};
  };
  const auto sf = stats(dev_fl), st = stats(dev_th), sp_ = stats(dev_p);
  const auto band = su_mirie_band_bound(ex_eps, ex_r);
  cx.md += "Against the Chan & Street (1970) experiments up to H/d = 0.6:\n\n";
  cx.md +=
      md_table({"H/d", "R/d exp.", "R/d flume", "deviation", "Su & Mirie", "deviation"}, erows);
  cx.md += "\nflume: RMS deviation " + pct(sf[1]) + ", mean " + pct(sf[0]) + ", worst " +
           pct(sf[2]) + " over " + std::to_string(dev_fl.size()) +
           " experiments (exact wave); Su & Mirie's theory: RMS " + pct(st[1]) + ", mean " +
           pct(st[0]) + ", worst " + pct(st[2]) + "; the piston sweep: RMS " + pct(sp_[1]) +
           ", mean " + pct(sp_[0]) + "\n\n";
  cx.md +=
      "Su & Mirie times (1 + delta(H/d)), delta any quadratic within +-3 % over H/d = "
      "0.1-0.5 (the Su & Mirie criterion's band), comes no closer to these experiments than "
      "RMS " +
      pct(band[0]) + " (delta " + pct(100 * band[1]) + ", " + pct(100 * band[2]) + ", " +
      pct(100 * band[3]) +
      " at H/d = 0.1, 0.3, 0.5): a run-up curve that meets the Su & Mirie criterion and "
      "departs from the theory as a quadratic cannot meet the 5 % one. Only a curve that follows "
      "the experiments' scatter point by point gets nearer.\n\n";
  cx.results.emplace_back("runup_chan_street",
                          json::Value(json::Object{{"points", json::Value(ejs)},
                                                   {"rms_dev_pct", sf[1]},
                                                   {"mean_dev_pct", sf[0]},
                                                   {"worst_dev_pct", sf[2]},
                                                   {"su_mirie_rms_dev_pct", st[1]},
                                                   {"su_mirie_band_best_rms_dev_pct", band[0]},
                                                   {"piston_rms_dev_pct", sp_[1]}}));
  cx.results.emplace_back("runup", json::Value(js));
  Figure f;
  f.title = "Run-up on a vertical wall";
  f.xlabel = "H/d";
  f.ylabel = "R/d";
  Series th{"Su & Mirie (1980)", {}, {}, "lines lw 2 lc rgb 'black'"};
  for (double e = 0.05; e <= 0.651; e += 0.01) th.x.push_back(e), th.y.push_back(su_mirie(e));
  f.series.push_back(th);
  f.series.push_back({"SUMMAC (Chan & Street 1970)", sc["H_over_d"], sc["R_over_d"],
                      "lines dt 2 lw 1.5 lc rgb '#888888'"});
  f.series.push_back({"experiments (Chan & Street 1970)", ex["H_over_d"], ex["R_over_d"],
                      "points pt 6 ps 1.3 lc rgb '#555555'"});
  Series fl{"flume, exact wave (dx = " + num(dx) + " m)",
            {},
            {},
            "linespoints pt 7 ps 1.6 lw 2 lc rgb '#d62728'"};
  for (const WallRun& w : wave_runs) fl.x.push_back(w.eps), fl.y.push_back(w.R);
  f.series.push_back(fl);
  Series fp{"flume, " + cx.opt.paddle + " piston",
            {},
            {},
            "linespoints pt 5 ps 1.2 lw 1.5 dt 3 lc rgb '#1f77b4'"};
  for (const WallRun& w : wall_runs) fp.x.push_back(w.eps), fp.y.push_back(w.R);
  f.series.push_back(fp);
  cx.md += figure(cx, f, "runup.png");
  criterion(cx, dx < 0.011, worst_sm <= 3,
            "runup: R/d within 3 % of Su & Mirie for H/d = 0.1-0.5 at dx = 0.01, exact incident "
            "wave (worst " +
                pct(worst_sm) + ")");
  if (cx.opt.fine) runup_fine(cx);
  criterion(cx, dx < 0.011, dev_fl.size() >= 10 && sf[1] <= 5,
            "runup: R/d within 5 % (RMS) of Chan & Street's experiments up to H/d = 0.6 at dx = "
            "0.01, exact incident wave (RMS " +
                pct(sf[1]) + ", worst single point " + pct(sf[2]) + ")");
}

// local maxima of y with a prominence of at least `frac` of the largest value
std::vector<std::size_t> peaks(const std::vector<double>& y, double frac) {
  double ymax = 0;
  for (double v : y) ymax = std::max(ymax, v);
  std::vector<std::size_t> out;
  for (std::size_t i = 1; i + 1 < y.size(); ++i) {
    if (!(y[i] > y[i - 1] && y[i] >= y[i + 1])) continue;
    // prominence: the drop to the lower of the two deepest minima on either side before a higher
    // peak
    double left = y[i], right = y[i];
    for (std::size_t j = i; j-- > 0 && y[j] <= y[i];) left = std::min(left, y[j]);
    for (std::size_t j = i + 1; j < y.size() && y[j] <= y[i]; ++j) right = std::min(right, y[j]);
    if (y[i] - std::max(left, right) >= frac * ymax) out.push_back(i);
  }
  return out;
}

void case_impact(Context& cx) {
  ensure_sweep(cx, wall_runs, false);
  const double d = 0.2;
  cx.md += "## Impact force on the wall (same runs)\n\n";
  cx.md +=
      "The sum of the coupling forces on the wall, F/(rho g d^2), against tau = (t - t0) "
      "sqrt(g/d), t0 the time of maximum run-up. Known (Cooker, Weidman & Bale 1997; Ren et "
      "al. Sec. 4.4): a single peak near maximum run-up for small H/d, a double peak (impact, "
      "then the retreating column) for H/d >= 0.5. Peaks counted with a prominence of 3 % of the "
      "largest force, for tau in [-2, 4]. Weak compressibility rings the water column at the wall "
      "at its quarter-wave period T_a = 4 d (1 + R/d) / Cs (about 0.05 s here), a sound wave an "
      "incompressible sea does not have; the histories are shown and their peaks counted after "
      "a centred moving average over T_a (as WCSPH force signals are filtered), the raw peak "
      "beside them. Quasi-static bound for small eps: (1 + R/d)^2 / 2.\n\n";
  Figure f;
  f.title = "Wall force histories (moving average over the acoustic period T_a)";
  f.xlabel = "tau = (t - t0) sqrt(g/d)";
  f.ylabel = "F / (rho g d^2)";
  f.extra = "set xrange [-4:6]";
  std::vector<std::vector<std::string>> rows;
  json::Array js;
  bool single_ok = true, double_ok = true;
  for (const WallRun& w : wall_runs) {
    if (!w.run.ok) continue;
    const Table fo = read_csv(w.run.dir / "forces.csv");
    const double t0 = w.run.summary["runup"].as_array()[0]["t_runup_max"].as_number();
    Series s{"H/d = " + num(w.eps), {}, {}, "lines lw 2"};
    // the acoustic period of the column at the wall, in output samples
    const double cs = w.run.summary["sound_speed"].as_number();
    const double Ta = 4 * d * (1 + w.R) / cs;
    const double dt_out = fo.rows() > 1 ? fo["t"][1] - fo["t"][0] : Ta;
    const long half = std::max(0L, std::lround(0.5 * Ta / dt_out));
    const std::vector<double>& Fx = fo["Fx"];
    std::vector<double> win;
    double fmax_raw = 0;
    for (std::size_t i = 0; i < fo.rows(); ++i) {
      const double tau = (fo["t"][i] - t0) * std::sqrt(kGravity / d);
      double sum = 0;
      int n = 0;
      for (long j = long(i) - half; j <= long(i) + half; ++j)
        if (j >= 0 && j < long(fo.rows())) sum += Fx[std::size_t(j)], ++n;
      const double F = sum / n / (kRho * kGravity * d * d);
      s.x.push_back(tau), s.y.push_back(F);
      if (tau >= -2 && tau <= 4) {
        win.push_back(F);
        fmax_raw = std::max(fmax_raw, Fx[i] / (kRho * kGravity * d * d));
      }
    }
    f.series.push_back(s);
    const std::vector<std::size_t> pk = peaks(win, 0.03);
    double fmax = 0;
    for (double v : win) fmax = std::max(fmax, v);
    const double qs = 0.5 * (1 + w.R) * (1 + w.R);
    rows.push_back(
        {num(w.eps), num(fmax, 4), num(fmax_raw, 4), std::to_string(pk.size()), num(qs, 3)});
    js.push_back(json::Object{{"eps", w.eps},
                              {"F_peak_over_rho_g_d2", fmax},
                              {"F_peak_raw_over_rho_g_d2", fmax_raw},
                              {"acoustic_period_s", Ta},
                              {"peaks", int(pk.size())}});
    if (w.eps <= 0.3 + 1e-9 && pk.size() != 1) single_ok = false;
    if (w.eps >= 0.5 - 1e-9 && pk.size() < 2) double_ok = false;
  }
  cx.md += md_table(
      {"H/d", "peak F/(rho g d^2) (filtered)", "raw peak", "peaks", "quasi-static (1 + R/d)^2/2"},
      rows);
  cx.md += "\n";
  cx.md += figure(cx, f, "impact_forces.png");
  cx.results.emplace_back("impact", json::Value(js));
  criterion(cx, single_ok, "impact: a single force peak for H/d <= 0.3");
  criterion(cx, double_ok, "impact: a double force peak for H/d >= 0.5");
  if (!cx.opt.quick) {
    Run h = run_scene(cx, "impact_wall.lua", {{"layout", "hess"}, {"theory", cx.opt.paddle}},
                      "impact_hess_" + cx.opt.paddle);
    if (h.ok) {
      const Table fo = read_csv(h.dir / "forces.csv");
      const double dh = 0.3;
      const double t0 = h.summary["runup"].as_array()[0]["t_runup_max"].as_number();
      Figure g;
      g.title = "Hess et al. layout: d = 0.30 m, H = 0.15 m, wall 4.35 m from the paddle";
      g.xlabel = "tau = (t - t0) sqrt(g/d)";
      g.ylabel = "F / (rho g d^2)";
      Series s{"flume", {}, {}, "lines lw 2"};
      double fmax = 0;
      for (std::size_t i = 0; i < fo.rows(); ++i) {
        s.x.push_back((fo["t"][i] - t0) * std::sqrt(kGravity / dh));
        s.y.push_back(fo["Fx"][i] / (kRho * kGravity * dh * dh));
        fmax = std::max(fmax, s.y.back());
      }
      g.series.push_back(s);
      g.extra = "set xrange [-4:8]";
      cx.md += "Hess et al. layout: peak F/(rho g d^2) = " + num(fmax, 4) +
               ", maximum run-up R/d = " +
               num(h.summary["runup"].as_array()[0]["runup_max_over_d"].as_number(), 4) + "; " +
               cost_text(h) + "\n\n";
      cx.md += figure(cx, g, "impact_hess.png");
    }
  }
}

// --- slopes ----------------------------------------------------------------------------------

// Ren et al. Figs. 21-23: the first Froude peak in the control volume at t sqrt(g/h) = 13.5, as
// read off the figures, and the share of it we accept (the figures' reading error, our 0.01 s
// output interval and the reference crossing's own error together) [-].
constexpr double kSlopeFirstPeakPaper = 13.5;
constexpr double kSlopeFirstPeakTol = 0.10;
// The layouts: still water meets every slope 5 m from the paddle, 2 m of flat in front of the
// gentlest (1/15), whose toe is the time origin's gauge [m].
constexpr double kSlopeShore = 5.0;
constexpr double kSlopeRef = 2.0;
// A dry spell this long ends the control volume's first swash cycle [s]: shorter ones are the
// draining film flickering between a few points and none.
constexpr double kSlopeDrySpell = 0.1;

void case_slope(Context& cx) {
  const double d = 0.2, eps = 0.3;  // still depth [m], incident H/d [-]
  const double dx = cx.opt.quick ? 0.02 : 0.01;
  const double tol = kSlopeFirstPeakTol * kSlopeFirstPeakPaper;
  // the control volume holds water when its depth is at least half a cell [m]: a thinner film
  // is a few points whose mean speed is no resolved flow
  const double wet_depth = 0.5 * dx;
  const double scale = std::sqrt(kGravity / d);  // tau per second [1/s]
  cx.md += "## Slopes in front of a seawall (dx = " + num(dx) + " m)\n\n";
  cx.md +=
      "H/d = " + num(eps) +
      ", slopes 1/10, 1/12, 1/15 up to a crest 0.25 m above the bed where the seawall "
      "stands. The slopes share the shore: still water meets each " +
      num(kSlopeShore) + " m from the paddle, so the flat in front is B = " + num(kSlopeShore) +
      " m - d/s long (" + num(kSlopeShore - d / 0.1, 3) + ", " + num(kSlopeShore - d * 12, 3) +
      " and " + num(kSlopeShore - d * 15, 3) +
      " m) and the three flumes are the same up to x = " + num(kSlopeRef) +
      " m, the gentlest slope's toe. Froude number Fr = V / sqrt(g d) in a control volume two "
      "cells wide where still water meets the slope (d the still depth over the flat bed). "
      "Paper (Ren et al. Figs. 21-23): two Froude peaks, the first near t sqrt(g/h) = " +
      num(kSlopeFirstPeakPaper) +
      ".\n\n"
      "Time origin: t_ref, when the incident crest passes gauge G2 at x = " +
      num(kSlopeRef) +
      " m (its largest elevation before the control volume gets wet), tau = (t - t_ref) "
      "sqrt(g/d): the last point the layouts share, so the slopes are compared on one clock "
      "that holds neither the paddle's start-up (Goring 1978, Ren et al. Eq. 7: the crest starts "
      "lambda = 3.8/k behind the paddle) nor the flat run up to x = " +
      num(kSlopeRef) + " m, which the paper's flume need not share. The origin lies " +
      num(kSlopeShore - kSlopeRef) +
      " m seaward of the shore; the wave covers it at about the flat-bed celerity sqrt(g (d + "
      "H)) on every slope, so the first peak comes near " +
      num((kSlopeShore - kSlopeRef) / (d * std::sqrt(1 + eps)), 3) +
      " whatever the slope, and an origin 0.3 m nearer or farther would shift it by the "
      "criterion's whole band. That the paper's three figures share one first-peak time says "
      "its layouts share the shore too (from a common toe the arrival scales with d/s); its "
      "origin's distance from the shore is not known, and this one is the gentlest slope's "
      "toe. "
      "The control volume holds water when its depth is at least dx/2 = " +
      num(wet_depth) +
      " m; its first swash cycle runs from the first such sample to the first dry spell of " +
      num(kSlopeDrySpell) +
      " s, and its peaks (10 % prominence) are counted over the wet samples of that cycle: the "
      "run-up tongue's arrival, then the backwash, fastest as the film drains. The plot shows "
      "that cycle; later the volume only flickers wet under films of a few points.\n\n";
  Figure fr{"Froude number in the control volume",
            "tau = (t - t_ref) sqrt(g/d), t_ref: incident crest at x = " + num(kSlopeRef) + " m",
            "Fr = V / sqrt(g d)",
            {},
            "set key top right\nset arrow from " + num(kSlopeFirstPeakPaper) + ", graph 0 to " +
                num(kSlopeFirstPeakPaper) +
                ", graph 1 nohead dt 2 lc rgb 'black'\nset label 'Ren et al. first peak' at " +
                num(kSlopeFirstPeakPaper) + ", graph 0.95 offset 0.5, 0"};
  Figure fo{"Seawall force",
            "tau = (t - t_ref) sqrt(g/d), t_ref: incident crest at x = " + num(kSlopeRef) + " m",
            "F / (rho g d^2)",
            {},
            "set key top right"};
  std::vector<std::vector<std::string>> rows;
  json::Array js;
  bool two_peaks = true, first_ok = true;
  std::string counts, taus;
  for (const auto& [label, s] : std::vector<std::pair<std::string, double>>{
           {"1/10", 0.1}, {"1/12", 1.0 / 12}, {"1/15", 1.0 / 15}}) {
    char name[64];
    std::snprintf(name, sizeof name, "slope_%g_dx%g", s, dx);
    const double B = kSlopeShore - d / s;
    Run r = run_scene(
        cx, "slope_seawall.lua",
        {{"s", num(s, 8)}, {"dx", num(dx)}, {"shore", num(kSlopeShore)}, {"x_ref", num(kSlopeRef)}},
        name);
    const std::string sep = counts.empty() ? "" : ", ";
    auto fail_row = [&](const std::string& why) {
      rows.push_back({label, num(B, 3), "-", why, "-", "-", "-", "-", "-", cost_text(r)});
      two_peaks = first_ok = false;
      counts += sep + "-", taus += sep + "-";
    };
    if (!r.ok) {
      fail_row("-");
      continue;
    }
    const Table cv = read_csv(r.dir / "control_volumes.csv");
    const Table g = read_csv(r.dir / "gauges.csv");
    const std::size_t n = cv.rows();
    auto wet = [&](std::size_t i) { return cv["depth"][i] >= wet_depth; };
    std::size_t i0 = 0;
    while (i0 < n && !wet(i0)) ++i0;
    if (i0 == n) {
      fail_row("never wet");
      continue;
    }
    // t_ref: the incident crest at G2, before anything can come back from the shore
    std::vector<double> tg, eg;
    for (std::size_t i = 0; i < g.rows() && g["t"][i] < cv["t"][i0]; ++i)
      tg.push_back(g["t"][i]), eg.push_back(g["G2"][i]);
    const double t_ref = tg.size() >= 3 ? peak(tg, eg).first : kNaN;
    // a largest elevation on the window's last sample is no crest passing
    if (!std::isfinite(t_ref) || t_ref >= tg.back()) {
      fail_row("no crest at G2 before the control volume got wet");
      continue;
    }
    // the first swash cycle ends where a dry spell of kSlopeDrySpell begins; n: still wet at
    // the end of the run
    const double dt_out = n >= 2 ? cv["t"][1] - cv["t"][0] : 0.01;
    const auto spell = std::size_t(std::max(1.0, std::round(kSlopeDrySpell / dt_out)));
    std::size_t i1 = n;
    for (std::size_t i = i0; i + spell <= n && i1 == n; ++i) {
      bool dry = true;
      for (std::size_t j = i; j < i + spell && dry; ++j) dry = !wet(j);
      if (dry) i1 = i;
    }
    const bool closed = i1 < n;
    // Fr of the cycle's wet samples, framed by the dry volume before and after
    std::vector<double> cy{0.0}, ct{cv["t"][i0] - dt_out};
    for (std::size_t i = i0; i < i1; ++i)
      if (wet(i))
        cy.push_back(cv["mean_speed"][i] / std::sqrt(kGravity * d)), ct.push_back(cv["t"][i]);
    if (closed) cy.push_back(0.0), ct.push_back(cv["t"][i1]);
    const std::vector<std::size_t> pk = peaks(cy, 0.1);
    // plotted: the dry volume before the cycle, then the cycle as counted
    Series sf{"s = " + label, {}, {}, "lines lw 2"};
    for (std::size_t i = 0; i < i0; ++i)
      sf.x.push_back((cv["t"][i] - t_ref) * scale), sf.y.push_back(0);
    for (std::size_t k = 1; k < cy.size(); ++k)
      sf.x.push_back((ct[k] - t_ref) * scale), sf.y.push_back(cy[k]);
    fr.series.push_back(sf);
    auto tau_at = [&](std::size_t k) { return k < pk.size() ? (ct[pk[k]] - t_ref) * scale : kNaN; };
    auto fr_at = [&](std::size_t k) { return k < pk.size() ? cy[pk[k]] : kNaN; };
    const double first_tau = tau_at(0);
    two_peaks = two_peaks && closed && pk.size() == 2;
    first_ok = first_ok && std::abs(first_tau - kSlopeFirstPeakPaper) <= tol;
    const std::string count =
        std::to_string(pk.size()) + (closed ? "" : " (the run ended within the cycle)");
    counts += sep + count, taus += sep + num(first_tau, 4);
    const Table f = read_csv(r.dir / "forces.csv");
    Series sfo{"s = " + label, {}, {}, "lines lw 2"};
    double fmax = 0;
    for (std::size_t i = 0; i < f.rows(); ++i) {
      sfo.x.push_back((f["t"][i] - t_ref) * scale);
      sfo.y.push_back(f["Fx"][i] / (kRho * kGravity * d * d));
      fmax = std::max(fmax, sfo.y.back());
    }
    fo.series.push_back(sfo);
    const double cycle_end = closed ? (cv["t"][i1] - t_ref) * scale : kNaN;
    rows.push_back(
        {label, num(B, 3), num(t_ref, 4), count, num(first_tau, 4) + " (" + num(fr_at(0), 3) + ")",
         num(tau_at(1), 4) + " (" + num(fr_at(1), 3) + ")", num(cycle_end, 4),
         num(pk.empty() ? kNaN : ct[pk.front()] * scale, 4), num(fmax, 4), cost_text(r)});
    js.push_back(json::Object{{"slope", s},
                              {"flat_m", B},
                              {"froude_peaks", int(pk.size())},
                              {"cycle_closed", closed},
                              {"t_ref_s", t_ref},
                              {"first_peak_tau", first_tau},
                              {"first_peak_froude", fr_at(0)},
                              {"second_peak_tau", tau_at(1)},
                              {"second_peak_froude", fr_at(1)},
                              {"cycle_end_tau", cycle_end},
                              {"F_peak_over_rho_g_d2", fmax},
                              {"wall_s", r.wall_s}});
  }
  cx.md += md_table(
      {"slope", "flat B [m]", "t_ref [s]", "Froude peaks (first cycle)", "first peak at tau (Fr)",
       "second peak at tau (Fr)", "cycle ends at tau",
       "first peak at t sqrt(g/d), t from the paddle's start", "peak F/(rho g d^2)", "cost"},
      rows);
  cx.md += "\n";
  cx.md += figure(cx, fr, "slope_froude.png");
  cx.md += figure(cx, fo, "slope_forces.png");
  cx.results.emplace_back("slope", json::Value(js));
  const bool fine = dx < 0.011;
  criterion(cx, fine, two_peaks,
            "slope: exactly two Froude peaks (10 % prominence) in the control volume's first "
            "swash cycle for every slope, as Ren et al. Figs. 21-23 (1/10, 1/12, 1/15: " +
                counts + ")");
  criterion(cx, fine, first_ok,
            "slope: first Froude peak at tau = (t - t_ref) sqrt(g/d) within " + num(tol, 3) + " (" +
                num(100 * kSlopeFirstPeakTol) + " %) of Ren et al. Figs. 21-23's t sqrt(g/h) = " +
                num(kSlopeFirstPeakPaper) + " for every slope (1/10, 1/12, 1/15: " + taus + ")");
}

// --- dam break -------------------------------------------------------------------------------

void case_dam_break(Context& cx) {
  const double a = 0.1;
  const double dx = cx.opt.quick ? 0.005 : 0.0025;
  cx.md +=
      "## Dam break (Martin & Moyce 1952, column a x 2a, a = 0.1 m, dx = " + num(dx) + " m)\n\n";
  cx.md +=
      "Surge front Z = x/a against T = t sqrt(2 g/a), compared with their Table 2 (n^2 = 2). "
      "The front is the farthest water within one cell of the bed. The experiment's front lags an "
      "inviscid one early on (the gate's opening, bed friction).\n\n";
  const Table mm = read_csv(cx.refs / "martin_moyce_1952_surge_front_table2.csv");
  const Table mm3 = read_csv(cx.refs / "martin_moyce_1952_surge_front_pysph_fig3.csv");
  Figure f{"Dam-break surge front",
           "T = t sqrt(2g/a)",
           "Z = x_front / a",
           {},
           "set xrange [0:4]\nset yrange [0:6]"};
  f.series.push_back(
      {"Martin & Moyce Table 2", mm["T"], mm["Z"], "points pt 7 ps 1.4 lc rgb 'black'"});
  const Table wide = mm3.where("a_in", "2.25");
  f.series.push_back({"Martin & Moyce Fig. 3 (a = 2.25 in)", wide["T"], wide["Z"],
                      "points pt 6 ps 1.2 lc rgb '#666666'"});
  std::vector<std::vector<std::string>> rows;
  json::Array js;
  for (const std::string scheme : {"paper", "apic"}) {
    Run r = run_scene(cx, "dam_break.lua", {{"scheme", scheme}, {"dx", num(dx)}, {"a", num(a)}},
                      "dam_break_" + scheme);
    if (!r.ok) {
      rows.push_back({scheme, "-", "-", cost_text(r)});
      continue;
    }
    const Table fr = read_csv(r.dir / "fronts.csv");
    std::vector<double> T, Z;
    for (std::size_t i = 0; i < fr.rows(); ++i) {
      T.push_back(fr["t"][i] * std::sqrt(2 * kGravity / a));
      Z.push_back(fr["x"][i] / a);
    }
    std::vector<double> s, e;
    for (std::size_t i = 0; i < mm.rows(); ++i) {
      s.push_back(interp(T, Z, mm["T"][i]));
      e.push_back(mm["Z"][i]);
    }
    const double err = rmse(s, e), dev = percent_deviation(s, e, 0.5);
    rows.push_back({scheme, num(err, 3), pct(dev), cost_text(r)});
    js.push_back(json::Object{
        {"scheme", scheme}, {"rmse_Z", err}, {"deviation_pct", dev}, {"wall_s", r.wall_s}});
    f.series.push_back({"flume, " + scheme, T, Z, "lines lw 2"});
  }
  cx.md += md_table({"scheme", "RMSE Z", "deviation", "cost"}, rows);
  cx.md += "\n";
  cx.md += figure(cx, f, "dam_break.png");
  cx.results.emplace_back("dam_break", json::Value(js));
}

struct CaseInfo {
  const char* name;
  const char* what;
  void (*fn)(Context&);
};

const CaseInfo kCases[] = {
    {"flat", "solitary wave in a 15 m flume against third-order theory", case_flat},
    {"runup", "run-up on a vertical wall, H/d = 0.1-0.6", case_runup},
    {"impact", "wall force histories, single and double peaks", case_impact},
    {"slope", "seawall behind 1/10, 1/12, 1/15 slopes: Froude and force", case_slope},
    {"dam_break", "Martin & Moyce surge front, both schemes", case_dam_break},
};

}  // namespace

int validate(const ValidateOptions& opt) {
  if (opt.list) {
    for (const CaseInfo& c : kCases) std::printf("%-10s %s\n", c.name, c.what);
    return 0;
  }
  std::vector<const CaseInfo*> todo;
  for (const std::string& name : opt.cases) {
    const CaseInfo* found = nullptr;
    for (const CaseInfo& c : kCases)
      if (name == c.name) found = &c;
    if (!found) {
      std::string names;
      for (const CaseInfo& c : kCases) names += std::string(names.empty() ? "" : ", ") + c.name;
      throw InputError("validate: expected one of " + names + ", got \"" + name + "\"");
    }
    todo.push_back(found);
  }
  if (todo.empty())
    for (const CaseInfo& c : kCases) todo.push_back(&c);
  if (opt.threads > 0) omp_set_num_threads(opt.threads);

  Context cx{opt,        opt.out.empty() ? fs::path("out/validate") : opt.out,
             opt.scenes, opt.refs,
             "",         {},
             {},         0,
             0};
  if (cx.scenes.empty()) cx.scenes = FLUME_SCENE_DIR;
  if (cx.refs.empty()) cx.refs = FLUME_REFERENCE_DIR;
  if (!fs::is_directory(cx.scenes)) throw InputError("--scenes: no folder " + cx.scenes.string());
  if (!fs::is_directory(cx.refs)) throw InputError("--refs: no folder " + cx.refs.string());
  fs::create_directories(cx.out / "runs");
  wall_runs.clear();
  wave_runs.clear();

  const std::time_t now = std::time(nullptr);
  char date[64];
  std::strftime(date, sizeof date, "%Y-%m-%d %H:%M UTC", std::gmtime(&now));
  cx.md = "# flume validation report\n\nflume " + std::string(FLUME_VERSION) + ", " + date + ", " +
          std::to_string(omp_get_max_threads()) + " threads, " +
          (opt.quick ? "quick (coarse) runs" : "full runs") + ", paddle " + opt.paddle +
          ". Regenerate with `flume validate" + (opt.quick ? " --quick" : "") +
          (opt.paddle != "goring" ? " --paddle " + opt.paddle : std::string()) + "`.\n\n";
  cx.md += "## Criteria\n\n(listed at the end of each case)\n\n";
  for (const CaseInfo* c : todo) {
    try {
      c->fn(cx);
    } catch (const std::exception& e) {
      cx.md += "\n**" + std::string(c->name) + " could not be evaluated: " + e.what() + "**\n\n";
      cx.failed_criteria.push_back(std::string(c->name) + ": " + e.what());
    }
    write_file_atomic(cx.out / "report.md", cx.md);  // a partial report survives an interruption
  }
  cx.md += "\n## Totals\n\nWall time of all runs: " + num(cx.total_s, 4) +
           " s. Runs failed: " + std::to_string(cx.runs_failed) +
           ". Criteria failed: " + std::to_string(cx.failed_criteria.size()) + ".\n";
  for (const std::string& f : cx.failed_criteria) cx.md += "- " + f + "\n";
  write_file_atomic(cx.out / "report.md", cx.md);
  json::Value js(cx.results);
  js.set("failed_criteria",
         json::Value(json::Array(cx.failed_criteria.begin(), cx.failed_criteria.end())));
  js.set("total_s", cx.total_s);
  write_file_atomic(cx.out / "validate.json", json::dump(js));
  std::printf("report: %s (%zu criteria failed, %d runs failed, %.0f s)\n",
              (cx.out / "report.md").c_str(), cx.failed_criteria.size(), cx.runs_failed,
              cx.total_s);
  return cx.failed_criteria.empty() && cx.runs_failed == 0 ? 0 : 1;
}

}  // namespace flume::app
