// Validation cases "runup" and "impact": a solitary wave on a vertical wall
// (scenes/runup_wall.lua, Ren et al. Sec. 4.3-4.4): the run-up against Su & Mirie (1980) and
// Chan & Street's (1970) experiments, the wall force's peaks, and the Hess et al. layout.
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "app/validate/text.hpp"
#include "app/validate/validation.hpp"
#include "core/vec.hpp"

namespace flume::app {
namespace {

constexpr double kDepth = 0.2;                               // [m]
constexpr int kFinePpc = 9;                                  // the placed wave's, see flat.cpp
constexpr double kSweep[] = {0.1, 0.2, 0.3, 0.4, 0.5, 0.6};  // H/d of the run-up sweeps

// One run of runup_wall.lua: the piston with the paddle of the options (the paper's 4 points
// per cell), or (wave = true) the exact wave placed in the water in front of the wall, with
// kFinePpc points per cell, which keep its height as it runs in (see flat.cpp).
WallRun wall_run(Validation& v, const std::string& scheme, double eps, double dx,
                 bool wave = false) {
  WallRun w;
  w.eps = eps;
  char name[80];
  const std::string theory = wave ? "exact" : v.opt.paddle;
  const int ppc = wave ? kFinePpc : 4;
  std::snprintf(name, sizeof name, "%s_%s_%s_eps%g_dx%g_ppc%d", scheme_key("runup", scheme).c_str(),
                wave ? "wave" : "piston", theory.c_str(), eps, dx, ppc);
  Settings sets = {{"eps", num(eps)},
                   {"dx", num(dx)},
                   {"ppc", std::to_string(ppc)},
                   {"incident", wave ? "wave" : "piston"},
                   {"theory", theory}};
  for (const auto& kv : scheme_settings(scheme)) sets.push_back(kv);
  w.run = v.run_scene("runup_wall.lua", sets, name);
  w.R = runup_over_d(w.run);
  return w;
}

double sweep_dx(const Validation& v) {
  return v.opt.quick ? 0.02 : 0.01;
}

// The sweep of one incident wave under one scheme at the resolution of the options, made once
// through the study runner (the same settings as wall_run's, eps varied).
const std::vector<WallRun>& sweep(Validation& v, const std::string& scheme, bool wave) {
  std::vector<WallRun>& runs = (wave ? v.wave_sweep : v.piston_sweep)[scheme];
  if (!runs.empty()) return runs;
  const double dx = sweep_dx(v);
  const std::string theory = wave ? "exact" : v.opt.paddle;
  const int ppc = wave ? kFinePpc : 4;
  Settings fixed = {{"dx", num(dx)},
                    {"ppc", std::to_string(ppc)},
                    {"incident", wave ? "wave" : "piston"},
                    {"theory", theory}};
  for (const auto& kv : scheme_settings(scheme)) fixed.push_back(kv);
  std::vector<Settings> given;
  for (double eps : kSweep) given.push_back({{"eps", num(eps)}});
  char folder[80];
  std::snprintf(folder, sizeof folder, "%s_%s_%s_dx%g_ppc%d", scheme_key("runup", scheme).c_str(),
                wave ? "wave" : "piston", theory.c_str(), dx, ppc);
  const std::vector<Run> rs = v.run_variants("runup_wall.lua", fixed, given, folder);
  for (std::size_t i = 0; i < rs.size(); ++i) {
    WallRun w{kSweep[i], rs[i]};
    w.R = runup_over_d(w.run);
    runs.push_back(std::move(w));
  }
  return runs;
}

// With --fine: the incident-wave sweep again at dx = 0.005 m against Su & Mirie (9 points per
// cell: 10-25 minutes a run on 2 cores, estimated from 4-10 with 4); a convergence check, not a
// criterion of its own.
void runup_fine(Validation& v, const std::string& scheme) {
  const double dx = 0.005;
  v.md += "\nThe incident-wave sweep at dx = " + num(dx) + " m (--fine):\n\n";
  std::vector<std::vector<std::string>> rows;
  json::Value js = json::Value::array();
  double worst = 0, worst_ex = 0;
  for (double eps : kSweep) {
    const WallRun w = wall_run(v, scheme, eps, dx, true);
    const double th = su_mirie(eps), dev = 100 * (w.R - th) / th;
    const Reflection& ex = v.reflection(eps);
    const double dex = 100 * (w.R - ex.R) / ex.R;
    // a failed run fails the sweep: its deviation is infinite
    if (eps <= 0.5 + 1e-9) {
      worst = std::max(worst, std::isfinite(dev) ? std::abs(dev) : kInf);
      if (ex.ok) worst_ex = std::max(worst_ex, std::isfinite(dex) ? std::abs(dex) : kInf);
    }
    rows.push_back({num(eps), num(w.R), ex.ok ? num(ex.R, 5) : "-", pct(dex), num(th), pct(dev),
                    cost_text(w.run)});
    js.push_back(json::Value{
        {"eps", eps}, {"R_over_d", w.R}, {"dev_exact_pct", dex}, {"dev_su_mirie_pct", dev}});
  }
  v.md += md_table(
      {"H/d", "R/d flume", "exact reflection", "deviation", "Su & Mirie", "deviation", "cost"},
      rows);
  v.md += "\nworst deviation for H/d = 0.1-0.5 at dx = " + num(dx) + " m: " + pct(worst_ex) +
          " from the exact reflection, " + pct(worst) + " from Su & Mirie\n\n";
  v.results[scheme_key("runup_fine", scheme)] = js;
}

// The sweeps against the fully nonlinear reflection, Su & Mirie and SUMMAC; returns the worst
// deviations of the placed wave for H/d <= 0.5 from Su & Mirie and from the reflection [%], and
// the sweeps' results.
struct RunupWorst {
  double su_mirie = 0, exact = 0;
};
std::pair<RunupWorst, json::Value> runup_table(Validation& v, const std::string& scheme) {
  const Table sp = read_csv(v.refs / "chan_street_1970_wall_runup_summac_points.csv");
  std::vector<std::vector<std::string>> rows;
  json::Value js = json::Value::array();
  RunupWorst worst;
  std::vector<double> sim, sm;
  const std::vector<WallRun>&waves = v.wave_sweep[scheme], &pistons = v.piston_sweep[scheme];
  // a failed run fails the sweep: its deviation is infinite
  auto worse = [](double& w, double dev) {
    w = std::max(w, std::isfinite(dev) ? std::abs(dev) : kInf);
  };
  for (std::size_t i = 0; i < waves.size(); ++i) {
    const WallRun &w = waves[i], &p = pistons[i];
    const double th = su_mirie(w.eps);
    const Reflection& ex = v.reflection(w.eps);
    const double summac = interp(sp["H_over_d"], sp["R_over_d"], w.eps);
    const double dsm = 100 * (w.R - th) / th, dp = 100 * (p.R - th) / th;
    const double dex = 100 * (w.R - ex.R) / ex.R, dpex = 100 * (p.R - ex.R) / ex.R;
    if (w.eps <= 0.5 + 1e-9) {
      worse(worst.su_mirie, dsm);
      // where the reflection could not be computed, the criterion cannot be judged there
      if (ex.ok) worse(worst.exact, dex);
    }
    sim.push_back(w.R), sm.push_back(th);
    rows.push_back({num(w.eps), num(w.R), pct(dex), pct(dsm), cost_text(w.run), num(p.R), pct(dpex),
                    pct(dp), cost_text(p.run), ex.ok ? num(ex.R, 5) : "-", num(th),
                    num(summac, 3)});
    js.push_back(json::Value{{"eps", w.eps},
                             {"points_per_cell", kFinePpc},
                             {"R_over_d", w.R},
                             {"exact_reflection", ex.R},
                             {"dev_exact_pct", dex},
                             {"su_mirie", th},
                             {"dev_su_mirie_pct", dsm},
                             {"wall_s", w.run.wall_s},
                             {"piston_points_per_cell", 4},
                             {"piston_R_over_d", p.R},
                             {"piston_dev_exact_pct", dpex},
                             {"piston_dev_su_mirie_pct", dp},
                             {"piston_wall_s", p.run.wall_s}});
  }
  v.md += md_table({"H/d", "R/d wave (" + std::to_string(kFinePpc) + " points per cell)",
                    "vs exact", "vs Su & Mirie", "cost", "R/d piston", "vs exact", "vs Su & Mirie",
                    "cost", "exact reflection", "Su & Mirie", "SUMMAC"},
                   rows);
  v.md += "\nRMSE of R/d against Su & Mirie (wave): " + num(rmse(sim, sm), 3) + "\n\n";
  return {worst, js};
}

// The reference itself: the fully nonlinear reflection over the sweep's H/d, on its points and
// on half as many, beside Su & Mirie's third order and SUMMAC, with its force peaks.
void reflection_table(Validation& v) {
  const Table sp = read_csv(v.refs / "chan_street_1970_wall_runup_summac_points.csv");
  std::vector<std::vector<std::string>> rows;
  json::Value js = json::Value::array();
  for (double eps : kSweep) {
    const Reflection& r = v.reflection(eps);
    const double th = su_mirie(eps);
    if (!r.ok) {
      rows.push_back({num(eps), "failed: " + r.error, "-", "-", num(th), "-",
                      num(interp(sp["H_over_d"], sp["R_over_d"], eps), 3), num(r.wall_s, 3)});
      js.push_back(json::Value{{"eps", eps}, {"ok", false}, {"error", r.error}});
      continue;
    }
    rows.push_back({num(eps), num(r.R, 6), std::to_string(r.points),
                    std::isfinite(r.R_half) ? num(r.R - r.R_half, 2) : "failed: " + r.half_error,
                    num(th), pct(100 * (th - r.R) / r.R),
                    num(interp(sp["H_over_d"], sp["R_over_d"], eps), 3), num(r.wall_s, 3)});
    js.push_back(json::Value{{"eps", eps},
                             {"ok", true},
                             {"R_over_d", r.R},
                             {"points", r.points},
                             {"R_over_d_half_points", r.R_half},
                             {"su_mirie", th},
                             {"wall_s", r.wall_s}});
  }
  v.md += text::reflection_intro();
  v.md += md_table({"H/d", "R/d exact", "points", "minus R/d on half the points", "Su & Mirie",
                    "Su & Mirie's error", "SUMMAC", "cost [s]"},
                   rows);
  v.md += "\n";
  v.results["runup_exact_reflection"] = js;
}

// The (eps, R/d) of a sweep's finished runs.
void finished(const std::vector<WallRun>& runs, std::vector<double>& eps, std::vector<double>& r) {
  for (const WallRun& w : runs)
    if (std::isfinite(w.R)) eps.push_back(w.eps), r.push_back(w.R);
}

// Chan & Street's experiments, point by point: the flume's curve (monotone cubic through the
// sweep) and Su & Mirie read at each experiment's H/d. Repeated experiments at one H/d differ
// by up to 12 % (0.66 and 0.74 at 0.31; 1.36 and 1.51 at 0.55), so the measure is the RMS of
// the percent deviations, with their mean (the bias) and the worst beside it. Returns the
// flume's statistics and how many experiments they cover.
std::pair<DeviationStats, std::size_t> runup_experiments(Validation& v, const std::string& scheme,
                                                         const Table& ex) {
  std::vector<std::vector<std::string>> erows;
  std::vector<double> dev_fl, dev_th, dev_p, eps_ok, r_ok, eps_p, r_p, ex_eps, ex_r;
  finished(v.wave_sweep[scheme], eps_ok, r_ok);
  finished(v.piston_sweep[scheme], eps_p, r_p);
  json::Value ejs = json::Value::array();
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
    ejs.push_back(json::Value{{"eps", e}, {"R_over_d_exp", r}, {"R_over_d_flume", fl}});
  }
  const DeviationStats sf = deviation_stats(dev_fl), st = deviation_stats(dev_th),
                       sp = deviation_stats(dev_p);
  const BandBound band = su_mirie_band_bound(ex_eps, ex_r);
  v.md += "Against the Chan & Street (1970) experiments up to H/d = 0.6:\n\n";
  v.md += md_table({"H/d", "R/d exp.", "R/d flume", "deviation", "Su & Mirie", "deviation"}, erows);
  v.md += "\nflume: RMS deviation " + pct(sf.rms) + ", mean " + pct(sf.mean) + ", worst " +
          pct(sf.worst) + " over " + std::to_string(dev_fl.size()) +
          " experiments (exact wave); Su & Mirie's theory: RMS " + pct(st.rms) + ", mean " +
          pct(st.mean) + ", worst " + pct(st.worst) + "; the piston sweep: RMS " + pct(sp.rms) +
          ", mean " + pct(sp.mean) + "\n\n";
  v.md += text::runup_band(band);
  v.results[scheme_key("runup_chan_street", scheme)] =
      json::Value{{"points", ejs},
                  {"rms_dev_pct", sf.rms},
                  {"mean_dev_pct", sf.mean},
                  {"worst_dev_pct", sf.worst},
                  {"su_mirie_rms_dev_pct", st.rms},
                  {"su_mirie_band_best_rms_dev_pct", band.rms_pct},
                  {"piston_rms_dev_pct", sp.rms}};
  return {sf, dev_fl.size()};
}

Figure runup_figure(Validation& v, const std::string& scheme, const Table& ex) {
  const Table sc = read_csv(v.refs / "chan_street_1970_wall_runup_summac_curve.csv");
  Figure f;
  f.title = "Run-up on a vertical wall" + (scheme == "paper" ? "" : ", scheme " + scheme);
  f.xlabel = "H/d";
  f.ylabel = "R/d";
  Series th{"Su & Mirie (1980)", {}, {}, "lines lw 2 lc rgb 'black'"};
  for (double e = 0.05; e <= 0.651; e += 0.01) th.x.push_back(e), th.y.push_back(su_mirie(e));
  f.series.push_back(th);
  f.series.push_back({"SUMMAC (Chan & Street 1970)", sc["H_over_d"], sc["R_over_d"],
                      "lines dt 2 lw 1.5 lc rgb '#888888'"});
  f.series.push_back({"experiments (Chan & Street 1970)", ex["H_over_d"], ex["R_over_d"],
                      "points pt 6 ps 1.3 lc rgb '#555555'"});
  Series exact{"fully nonlinear reflection (flume, conformal)",
               {},
               {},
               "points pt 2 ps 2 lw 2 lc rgb 'black'"};
  for (double e : kSweep)
    if (const Reflection& r = v.reflection(e); r.ok) exact.x.push_back(e), exact.y.push_back(r.R);
  f.series.push_back(exact);
  Series fl{"flume, exact wave (dx = " + num(sweep_dx(v)) + " m)",
            {},
            {},
            "linespoints pt 7 ps 1.6 lw 2 lc rgb '#d62728'"};
  for (const WallRun& w : v.wave_sweep[scheme]) fl.x.push_back(w.eps), fl.y.push_back(w.R);
  f.series.push_back(fl);
  Series fp{"flume, " + v.opt.paddle + " piston",
            {},
            {},
            "linespoints pt 5 ps 1.2 lw 1.5 dt 3 lc rgb '#1f77b4'"};
  for (const WallRun& w : v.piston_sweep[scheme]) fp.x.push_back(w.eps), fp.y.push_back(w.R);
  f.series.push_back(fp);
  return f;
}

// One wall force history: F/(rho g d^2) filtered over the acoustic period against tau, its
// peaks in tau = -2..4.
struct ForceHistory {
  Series series;
  double fmax = 0, fmax_raw = 0, Ta = 0;
  std::size_t peaks = 0;       // of 3 % prominence
  std::size_t peaks_fine = 0;  // of 1 %
};

// The peaks of the reflection's force in the same window and by the same count as a run's.
struct ExactForce {
  double peak = kNaN;
  std::size_t peaks = 0, peaks_fine = 0;
};
ExactForce exact_force(const Reflection& r) {
  ExactForce x;
  if (!r.ok) return x;
  std::vector<double> win;
  for (std::size_t i = 0; i < r.tau.size(); ++i)
    if (r.tau[i] >= -2 && r.tau[i] <= 4) win.push_back(r.force[i]);
  x.peak = win.empty() ? kNaN : *std::max_element(win.begin(), win.end());
  x.peaks = peaks(win, 0.03).size();
  x.peaks_fine = peaks(win, 0.01).size();
  return x;
}

ForceHistory force_history(const WallRun& w) {
  const double d = kDepth;
  const Table fo = read_csv(w.run.dir / "forces.csv");
  const double t0 = w.run.summary.at("runup").at(0).at("t_runup_max").get<double>();
  ForceHistory h;
  h.series = Series{"H/d = " + num(w.eps), {}, {}, "lines lw 2"};
  // the acoustic period of the column at the wall, in output samples
  // (none for an incompressible scheme: its force is not filtered)
  const json::Value& cs_v = w.run.summary.at("sound_speed");
  const double cs = cs_v.is_number() ? cs_v.get<double>() : 0;
  const bool acoustic = std::isfinite(cs) && cs > 0;
  h.Ta = acoustic ? 4 * d * (1 + w.R) / cs : kNaN;
  const double dt_out = fo.rows() > 1 ? fo["t"][1] - fo["t"][0] : h.Ta;
  const long half = acoustic ? std::max(0L, std::lround(0.5 * h.Ta / dt_out)) : 0;
  const std::vector<double>& Fx = fo["Fx"];
  const std::vector<double> mean = moving_average(Fx, half);
  std::vector<double> win;
  for (std::size_t i = 0; i < fo.rows(); ++i) {
    const double tau = (fo["t"][i] - t0) * std::sqrt(kGravity / d);
    const double F = mean[i] / (kRho * kGravity * d * d);
    h.series.x.push_back(tau), h.series.y.push_back(F);
    if (tau >= -2 && tau <= 4) {
      win.push_back(F);
      h.fmax_raw = std::max(h.fmax_raw, Fx[i] / (kRho * kGravity * d * d));
    }
  }
  h.peaks = peaks(win, 0.03).size();
  h.peaks_fine = peaks(win, 0.01).size();
  for (double f : win) h.fmax = std::max(h.fmax, f);
  return h;
}

// How far a run's raw wall force strays from the reflection's over tau in [-3, 3] (each aligned
// on its own time of maximum run-up): the RMS of F - F_exact in % of the exact peak; NaN when
// either is missing.
double history_rms(const Run& r, const Reflection& ex) {
  if (!r.ok || !ex.ok) return kNaN;
  const Table fo = read_csv(r.dir / "forces.csv");
  const double t0 = r.summary.at("runup").at(0).at("t_runup_max").get<double>();
  const double scale = kRho * kGravity * kDepth * kDepth;
  const double peak = exact_force(ex).peak;
  double sum = 0;
  int n = 0;
  for (std::size_t i = 0; i < fo.rows(); ++i) {
    const double tau = (fo["t"][i] - t0) * std::sqrt(kGravity / kDepth);
    if (tau < -3 || tau > 3) continue;
    const double d = fo["Fx"][i] / scale - interp(ex.tau, ex.force, tau);
    sum += d * d, ++n;
  }
  return n > 0 ? 100 * std::sqrt(sum / n) / peak : kNaN;
}

// The Hess et al. layout (impact_wall.lua layout = hess): d = 0.30 m, H = 0.15 m.
void impact_hess(Validation& v, const std::string& scheme) {
  Settings sets = {{"layout", "hess"}, {"theory", v.opt.paddle}};
  for (const auto& kv : scheme_settings(scheme)) sets.push_back(kv);
  Run h = v.run_scene("impact_wall.lua", sets, scheme_key("impact_hess_" + v.opt.paddle, scheme));
  if (!h.ok) return;
  const Table fo = read_csv(h.dir / "forces.csv");
  const double dh = 0.3;
  const double t0 = h.summary.at("runup").at(0).at("t_runup_max").get<double>();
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
  v.md += "Hess et al. layout: peak F/(rho g d^2) = " + num(fmax, 4) +
          ", maximum run-up R/d = " + num(runup_over_d(h), 4) + "; " + cost_text(h) + "\n\n";
  v.md += v.figure(g, scheme_key("impact_hess", scheme) + ".png");
}

// The run-up section of one scheme; its measures for the side-by-side table.
std::vector<Validation::Measure> runup_scheme(Validation& v, const std::string& scheme,
                                              const Table& ex) {
  const double dx = sweep_dx(v);
  if (scheme != "paper") v.md += "### Scheme \"" + scheme + "\"\n\n";
  const auto [worst, sweep_js] = runup_table(v, scheme);
  const auto [sf, n_exp] = runup_experiments(v, scheme, ex);
  v.results[scheme_key("runup", scheme)] = sweep_js;
  v.md += v.figure(runup_figure(v, scheme, ex), scheme_key("runup", scheme) + ".png");
  const std::string tag = scheme_tag("runup", scheme);
  v.criterion(dx < 0.011, worst.su_mirie <= 3,
              tag +
                  ": R/d within 3 % of Su & Mirie for H/d = 0.1-0.5 at dx = 0.01, exact "
                  "incident wave (worst " +
                  pct(worst.su_mirie) + ")");
  v.criterion(dx < 0.011, worst.exact <= 2,
              tag +
                  ": R/d within 2 % of the fully nonlinear reflection for H/d = 0.1-0.5 at "
                  "dx = 0.01, exact incident wave (worst " +
                  pct(worst.exact) + ")");
  if (v.opt.fine) runup_fine(v, scheme);
  v.criterion(dx < 0.011, n_exp >= 10 && sf.rms <= 5,
              tag +
                  ": R/d within 5 % (RMS) of Chan & Street's experiments up to H/d = 0.6 at "
                  "dx = 0.01, exact incident wave (RMS " +
                  pct(sf.rms) + ", worst single point " + pct(sf.worst) + ")");
  std::vector<Validation::Measure> ms;
  for (bool wave : {true, false})
    for (const WallRun& w : (wave ? v.wave_sweep : v.piston_sweep)[scheme])
      // "-" where the reflection could not be computed (H/d 0.6)
      ms.push_back({std::string(wave ? "wave" : "piston") + ", H/d = " + num(w.eps),
                    100 * (w.R - v.reflection(w.eps).R) / v.reflection(w.eps).R, &w.run});
  return ms;
}

// The impact section of one scheme (its run-up sweep's piston runs); its measures.
std::vector<Validation::Measure> impact_scheme(Validation& v, const std::string& scheme) {
  const std::vector<WallRun>& runs = sweep(v, scheme, false);
  if (scheme != "paper") v.md += "### Scheme \"" + scheme + "\"\n\n";
  Figure f;
  f.title = scheme == "paper" ? "Wall force histories (moving average over the acoustic period T_a)"
                              : "Wall force histories, scheme " + scheme + " (raw)";
  f.xlabel = "tau = (t - t0) sqrt(g/d)";
  f.ylabel = "F / (rho g d^2)";
  f.extra = "set xrange [-4:6]";
  std::vector<std::vector<std::string>> rows;
  json::Value js = json::Value::array();
  std::vector<Validation::Measure> ms;
  bool peaks_ok = true, exact_drawn = false;
  std::string mismatch;
  for (const WallRun& w : runs) {
    const Reflection& ex = v.reflection(w.eps);
    const ExactForce xf = exact_force(ex);
    if (ex.ok) {
      // one legend entry for all the reflection's curves
      Series s{exact_drawn ? "" : "fully nonlinear reflection",
               {},
               {},
               "lines dt 2 lw 1 lc rgb 'black'"};
      exact_drawn = true;
      for (std::size_t i = 0; i < ex.tau.size(); ++i)
        if (ex.tau[i] >= -4 && ex.tau[i] <= 6) s.x.push_back(ex.tau[i]), s.y.push_back(ex.force[i]);
      f.series.push_back(std::move(s));
    }
    if (!w.run.ok) {
      ms.push_back({"H/d = " + num(w.eps), kNaN, &w.run});
      continue;
    }
    ForceHistory h = force_history(w);
    f.series.push_back(std::move(h.series));
    const double qs = 0.5 * (1 + w.R) * (1 + w.R);
    rows.push_back(
        {num(w.eps), num(h.fmax, 4), num(h.fmax_raw, 4), std::to_string(h.peaks),
         std::to_string(h.peaks_fine), ex.ok ? num(xf.peak, 4) : "-",
         ex.ok ? std::to_string(xf.peaks) + " (" + std::to_string(xf.peaks_fine) + ")" : "-",
         num(qs, 3)});
    js.push_back(json::Value{{"eps", w.eps},
                             {"F_peak_over_rho_g_d2", h.fmax},
                             {"F_peak_raw_over_rho_g_d2", h.fmax_raw},
                             {"acoustic_period_s", h.Ta},
                             {"peaks", int(h.peaks)},
                             {"peaks_1pct", int(h.peaks_fine)},
                             {"exact_F_peak_over_rho_g_d2", xf.peak},
                             {"exact_peaks", int(xf.peaks)},
                             {"exact_peaks_1pct", int(xf.peaks_fine)}});
    ms.push_back({"H/d = " + num(w.eps), h.fmax_raw, &w.run});
    if (ex.ok && h.peaks_fine != xf.peaks_fine) {
      peaks_ok = false;
      mismatch += (mismatch.empty() ? "" : ", ") +
                  ("H/d " + num(w.eps) + ": " + std::to_string(h.peaks_fine) + " against " +
                   std::to_string(xf.peaks_fine));
    }
  }
  v.md +=
      md_table({"H/d", "peak F/(rho g d^2) (filtered)", "raw peak", "peaks (3 %)", "peaks (1 %)",
                "exact peak", "exact peaks (3 %, 1 %)", "quasi-static (1 + R/d)^2/2"},
               rows);
  v.md += "\n";
  v.md += v.figure(f, scheme_key("impact_forces", scheme) + ".png");
  v.results[scheme_key("impact", scheme)] = js;
  const std::string tag = scheme_tag("impact", scheme);
  v.criterion(peaks_ok, tag +
                            ": as many force peaks (1 % prominence) as the fully nonlinear "
                            "reflection at every H/d" +
                            (mismatch.empty() ? "" : " (" + mismatch + ")"));
  if (!v.opt.quick) impact_hess(v, scheme);
  return ms;
}

// The convergence ladder of the run-up and impact cases: the exact H/d = 0.3 wave placed in
// front of the wall (the same runs for both).
Ladder wall_ladder(const std::string& name, const std::string& quantity,
                   const std::string& reference, double ref,
                   std::function<double(const Run&)> value) {
  Ladder l;
  l.name = name;
  l.scene = "runup_wall.lua";
  l.folder = "convergence_runup";  // made once, read by both ladders
  l.precision = true;
  l.fixed = {{"eps", "0.3"}, {"incident", "wave"}, {"theory", "exact"}};
  l.quantity = quantity;
  l.reference = reference;
  l.reference_value = ref;
  l.value = std::move(value);
  return l;
}

}  // namespace

void case_runup(Validation& v) {
  for (const std::string& scheme : v.opt.schemes) sweep(v, scheme, true), sweep(v, scheme, false);
  v.md += text::runup_intro(v.opt.paddle, sweep_dx(v));
  reflection_table(v);
  const Table ex = read_csv(v.refs / "chan_street_1970_wall_runup_experiments.csv");
  v.compare_schemes(
      "runup", "R/d deviation from the fully nonlinear reflection [%]",
      [&](const std::string& scheme, std::size_t) { return runup_scheme(v, scheme, ex); });
  std::string ref_name;
  const double ref = runup_reference(v, 0.3, &ref_name);
  v.convergence(wall_ladder("runup", "R/d", ref_name, ref, runup_over_d));
  placement_runs(v, sweep_dx(v));
  fidelity_runs(v, sweep_dx(v), kDepth);
}

void case_impact(Validation& v) {
  for (const std::string& scheme : v.opt.schemes) sweep(v, scheme, false);
  v.md += text::impact_intro();
  v.compare_schemes(
      "impact", "raw peak F/(rho g d^2) (the run-up's piston runs)",
      [&](const std::string& scheme, std::size_t) { return impact_scheme(v, scheme); });
  // the reference is the fully nonlinear reflection's peak force (the finest run where it
  // could not be computed)
  const ExactForce xf = exact_force(v.reflection(0.3));
  const std::string ref =
      std::isfinite(xf.peak)
          ? "the fully nonlinear reflection's peak F/(rho g d^2) = " + num(xf.peak, 5)
          : "the finest run";
  v.convergence(wall_ladder("impact", "raw peak F/(rho g d^2)", ref, xf.peak, [](const Run& r) {
    return r.summary.at("forces").at(0).at("Fx_peak").get<double>() /
           (kRho * kGravity * kDepth * kDepth);
  }));
  // the whole history, not its peak alone
  const Reflection& ex = v.reflection(0.3);
  if (ex.ok) {
    Ladder h = wall_ladder(
        "impact_history",
        "RMS of F - F_exact over tau in [-3, 3], aligned at maximum run-up [% of the exact peak]",
        "the fully nonlinear reflection's force history", 0.0,
        [&ex](const Run& r) { return history_rms(r, ex); });
    h.relative = false;
    v.convergence(h);
  }
}

}  // namespace flume::app
