// Validation case "slope": a seawall behind slopes 1/10, 1/12, 1/15 (scenes/slope_seawall.lua,
// Ren et al. Sec. 5, Figs. 21-23): the Froude number in a control volume where still water
// meets the slope, its peaks in the first swash cycle, and the seawall's force.
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "app/validate/text.hpp"
#include "app/validate/validation.hpp"
#include "core/vec.hpp"

namespace flume::app {
namespace {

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

constexpr double kDepth = 0.2, kEps = 0.3;  // still depth [m], incident H/d [-]

// One slope's run read: its Froude cycle and peaks, its force history. `why` says why it could
// not be read ("" when it was).
struct SlopeResult {
  std::string why;
  double t_ref = kNaN;
  bool closed = false;
  std::vector<double> cy, ct;   // Fr of the cycle's wet samples and their times [s]
  std::vector<std::size_t> pk;  // the Froude peaks in cy
  double cycle_end = kNaN;      // [tau]
  double fmax = 0;
  Series froude, force;
  double tau_at(std::size_t k, double scale) const {
    return k < pk.size() ? (ct[pk[k]] - t_ref) * scale : kNaN;
  }
  double fr_at(std::size_t k) const { return k < pk.size() ? cy[pk[k]] : kNaN; }
};

SlopeResult read_slope(const Run& r, const std::string& label, double dx) {
  const double d = kDepth;
  // the control volume holds water when its depth is at least half a cell [m]: a thinner film
  // is a few points whose mean speed is no resolved flow
  const double wet_depth = 0.5 * dx;
  const double scale = std::sqrt(kGravity / d);  // tau per second [1/s]
  SlopeResult s;
  const Table cv = read_csv(r.dir / "control_volumes.csv");
  const Table g = read_csv(r.dir / "gauges.csv");
  const std::size_t n = cv.rows();
  auto wet = [&](std::size_t i) { return cv["depth"][i] >= wet_depth; };
  std::size_t i0 = 0;
  while (i0 < n && !wet(i0)) ++i0;
  if (i0 == n) {
    s.why = "never wet";
    return s;
  }
  // t_ref: the incident crest at G2, before anything can come back from the shore
  std::vector<double> tg, eg;
  for (std::size_t i = 0; i < g.rows() && g["t"][i] < cv["t"][i0]; ++i)
    tg.push_back(g["t"][i]), eg.push_back(g["G2"][i]);
  s.t_ref = tg.size() >= 3 ? peak(tg, eg).first : kNaN;
  // a largest elevation on the window's last sample is no crest passing
  if (!std::isfinite(s.t_ref) || s.t_ref >= tg.back()) {
    s.why = "no crest at G2 before the control volume got wet";
    return s;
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
  s.closed = i1 < n;
  // Fr of the cycle's wet samples, framed by the dry volume before and after
  s.cy = {0.0};
  s.ct = {cv["t"][i0] - dt_out};
  for (std::size_t i = i0; i < i1; ++i)
    if (wet(i))
      s.cy.push_back(cv["mean_speed"][i] / std::sqrt(kGravity * d)), s.ct.push_back(cv["t"][i]);
  if (s.closed) s.cy.push_back(0.0), s.ct.push_back(cv["t"][i1]);
  s.pk = peaks(s.cy, 0.1);
  // plotted: the dry volume before the cycle, then the cycle as counted
  s.froude = Series{"s = " + label, {}, {}, "lines lw 2"};
  for (std::size_t i = 0; i < i0; ++i)
    s.froude.x.push_back((cv["t"][i] - s.t_ref) * scale), s.froude.y.push_back(0);
  for (std::size_t k = 1; k < s.cy.size(); ++k)
    s.froude.x.push_back((s.ct[k] - s.t_ref) * scale), s.froude.y.push_back(s.cy[k]);
  const Table f = read_csv(r.dir / "forces.csv");
  s.force = Series{"s = " + label, {}, {}, "lines lw 2"};
  for (std::size_t i = 0; i < f.rows(); ++i) {
    s.force.x.push_back((f["t"][i] - s.t_ref) * scale);
    s.force.y.push_back(f["Fx"][i] / (kRho * kGravity * d * d));
    s.fmax = std::max(s.fmax, s.force.y.back());
  }
  s.cycle_end = s.closed ? (cv["t"][i1] - s.t_ref) * scale : kNaN;
  return s;
}

// The slope section of one scheme; its measures (the first peak's distance from Ren et al.'s
// [%]) for the side-by-side table.
std::vector<Validation::Measure> slope_scheme(Validation& v, const std::string& scheme,
                                              std::vector<Run>& runs) {
  const double d = kDepth;
  const double dx = v.opt.quick ? 0.02 : 0.01;
  const double tol = kSlopeFirstPeakTol * kSlopeFirstPeakPaper;
  const double scale = std::sqrt(kGravity / d);  // tau per second [1/s]
  if (scheme != "paper") v.md += "### Scheme \"" + scheme + "\"\n\n";
  std::vector<Validation::Measure> ms;
  runs.reserve(3);  // the measures point at them
  const std::string title_tail = scheme == "paper" ? "" : ", scheme " + scheme;
  Figure fr{"Froude number in the control volume" + title_tail,
            "tau = (t - t_ref) sqrt(g/d), t_ref: incident crest at x = " + num(kSlopeRef) + " m",
            "Fr = V / sqrt(g d)",
            {},
            "set key top right\nset arrow from " + num(kSlopeFirstPeakPaper) + ", graph 0 to " +
                num(kSlopeFirstPeakPaper) +
                ", graph 1 nohead dt 2 lc rgb 'black'\nset label 'Ren et al. first peak' at " +
                num(kSlopeFirstPeakPaper) + ", graph 0.95 offset 0.5, 0"};
  Figure fo{"Seawall force" + title_tail,
            "tau = (t - t_ref) sqrt(g/d), t_ref: incident crest at x = " + num(kSlopeRef) + " m",
            "F / (rho g d^2)",
            {},
            "set key top right"};
  std::vector<std::vector<std::string>> rows;
  json::Value js = json::Value::array();
  bool two_peaks = true, first_ok = true;
  std::string counts, taus;
  for (const auto& [label, s] : std::vector<std::pair<std::string, double>>{
           {"1/10", 0.1}, {"1/12", 1.0 / 12}, {"1/15", 1.0 / 15}}) {
    char name[64];
    std::snprintf(name, sizeof name, "%s_%g_dx%g", scheme_key("slope", scheme).c_str(), s, dx);
    const double B = kSlopeShore - d / s;
    Settings sets = {
        {"s", num(s, 8)}, {"dx", num(dx)}, {"shore", num(kSlopeShore)}, {"x_ref", num(kSlopeRef)}};
    for (const auto& kv : scheme_settings(scheme)) sets.push_back(kv);
    const Run& r = runs.emplace_back(v.run_scene("slope_seawall.lua", sets, name));
    const std::string sep = counts.empty() ? "" : ", ";
    SlopeResult sr;
    if (r.ok)
      sr = read_slope(r, label, dx);
    else
      sr.why = "-";
    ms.push_back({"s = " + label,
                  100 * std::abs(sr.tau_at(0, scale) - kSlopeFirstPeakPaper) / kSlopeFirstPeakPaper,
                  &r});
    if (!sr.why.empty()) {
      rows.push_back({label, num(B, 3), "-", sr.why, "-", "-", "-", "-", "-", cost_text(r)});
      two_peaks = first_ok = false;
      counts += sep + "-", taus += sep + "-";
      continue;
    }
    fr.series.push_back(sr.froude);
    fo.series.push_back(sr.force);
    const double first_tau = sr.tau_at(0, scale);
    two_peaks = two_peaks && sr.closed && sr.pk.size() == 2;
    first_ok = first_ok && std::abs(first_tau - kSlopeFirstPeakPaper) <= tol;
    const std::string count =
        std::to_string(sr.pk.size()) + (sr.closed ? "" : " (the run ended within the cycle)");
    counts += sep + count, taus += sep + num(first_tau, 4);
    rows.push_back({label, num(B, 3), num(sr.t_ref, 4), count,
                    num(first_tau, 4) + " (" + num(sr.fr_at(0), 3) + ")",
                    num(sr.tau_at(1, scale), 4) + " (" + num(sr.fr_at(1), 3) + ")",
                    num(sr.cycle_end, 4),
                    num(sr.pk.empty() ? kNaN : sr.ct[sr.pk.front()] * scale, 4), num(sr.fmax, 4),
                    cost_text(r)});
    js.push_back(json::Value{{"slope", s},
                             {"flat_m", B},
                             {"froude_peaks", int(sr.pk.size())},
                             {"cycle_closed", sr.closed},
                             {"t_ref_s", sr.t_ref},
                             {"first_peak_tau", first_tau},
                             {"first_peak_froude", sr.fr_at(0)},
                             {"second_peak_tau", sr.tau_at(1, scale)},
                             {"second_peak_froude", sr.fr_at(1)},
                             {"cycle_end_tau", sr.cycle_end},
                             {"F_peak_over_rho_g_d2", sr.fmax},
                             {"wall_s", r.wall_s}});
  }
  v.md += md_table(
      {"slope", "flat B [m]", "t_ref [s]", "Froude peaks (first cycle)", "first peak at tau (Fr)",
       "second peak at tau (Fr)", "cycle ends at tau",
       "first peak at t sqrt(g/d), t from the paddle's start", "peak F/(rho g d^2)", "cost"},
      rows);
  v.md += "\n";
  v.md += v.figure(fr, scheme_key("slope_froude", scheme) + ".png");
  v.md += v.figure(fo, scheme_key("slope_forces", scheme) + ".png");
  v.results[scheme_key("slope", scheme)] = js;
  const std::string tag = scheme_tag("slope", scheme);
  const bool fine = dx < 0.011;
  v.criterion(fine, two_peaks,
              tag +
                  ": exactly two Froude peaks (10 % prominence) in the control volume's first "
                  "swash cycle for every slope, as Ren et al. Figs. 21-23 (1/10, 1/12, 1/15: " +
                  counts + ")");
  v.criterion(fine, first_ok,
              tag + ": first Froude peak at tau = (t - t_ref) sqrt(g/d) within " + num(tol, 3) +
                  " (" + num(100 * kSlopeFirstPeakTol) +
                  " %) of Ren et al. Figs. 21-23's t sqrt(g/h) = " + num(kSlopeFirstPeakPaper) +
                  " for every slope (1/10, 1/12, 1/15: " + taus + ")");
  return ms;
}

}  // namespace

void case_slope(Validation& v) {
  const double dx = v.opt.quick ? 0.02 : 0.01;
  v.md += text::slope_intro(
      {kDepth, kEps, dx, 0.5 * dx, kSlopeShore, kSlopeRef, kSlopeFirstPeakPaper, kSlopeDrySpell});
  std::vector<std::vector<Run>> runs(v.opt.schemes.size());
  v.compare_schemes(
      "slope", "first Froude peak's distance from Ren et al.'s tau = 13.5 [%]",
      [&](const std::string& scheme, std::size_t k) { return slope_scheme(v, scheme, runs[k]); });
  Ladder l;
  l.name = "slope";
  l.scene = "slope_seawall.lua";
  l.fixed = {{"s", num(1.0 / 15, 8)}, {"shore", num(kSlopeShore)}, {"x_ref", num(kSlopeRef)}};
  l.quantity = "first Froude peak tau, slope 1/15";
  l.reference = "Ren et al. Figs. 21-23, tau = " + num(kSlopeFirstPeakPaper);
  l.reference_value = kSlopeFirstPeakPaper;
  l.value = [](const Run& r) {
    const SlopeResult sr = read_slope(r, "1/15", r.summary.at("dx").get<double>());
    return sr.why.empty() ? sr.tau_at(0, std::sqrt(kGravity / kDepth)) : kNaN;
  };
  v.convergence(l);
}

}  // namespace flume::app
