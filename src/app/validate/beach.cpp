// Run-up of solitary waves on a plane beach (scenes/beach.lua): the 1:19.85 beach of Synolakis'
// (1987) laboratory runs, the exact wave placed half a wavelength seaward of the toe, over the
// breaking range H/d = 0.1-0.5, against his 48 breaking runs (tests/data/reference: the NTHMP
// benchmark table, 77 runs in all). R is the shoreline's highest elevation above still water
// (the run-up sensor on a sloping face, couple/coupling.cpp), with the bed friction of a smooth
// laboratory surface (Manning n = 0.01, couple/friction.hpp). The breaking runs are fitted here,
// R/d = a (H/d)^b by least squares in log-log, and each run is set against the fit at its H/d;
// the fit's own rms scatter about the data is the report's yardstick for "within the data".
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "app/validate/metrics.hpp"
#include "app/validate/validation.hpp"

namespace flume::app {
namespace {

constexpr double kCot = 19.85;        // [-] the beach's run over rise
constexpr double kBreaking = 0.045;   // [-] H/d above which a solitary wave breaks on it (the
                                      //     data file's threshold; Synolakis 1987)
constexpr double kTolerance = 10;     // [%] rms deviation from the data allowed
constexpr double kJudgedDx = 0.0051;  // [m] the sweep is judged at dx = 0.005 m and finer
constexpr double kDepth = 0.2;        // [m] beach.lua's still depth
constexpr double kMinCells = 4;       // a wave is judged when at least this many cells high
const std::vector<double> kEps = {0.1, 0.2, 0.3, 0.4, 0.5};

struct Fit {
  double a = kNaN, b = kNaN;    // R/d = a (H/d)^b
  double scatter = kNaN;        // [%] rms of the data's R over the fit's, less 1
  double lo = kNaN, hi = kNaN;  // the breaking runs' H/d range
  int n = 0;
  double at(double eps) const { return a * std::pow(eps, b); }
};

Fit fit_breaking(const Table& t) {
  const std::vector<double>&H = t["H_over_d"], &R = t["R_over_d"];
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  Fit f;
  f.lo = kInf, f.hi = -kInf;
  for (std::size_t i = 0; i < H.size(); ++i) {
    if (!(H[i] > kBreaking)) continue;
    const double x = std::log(H[i]), y = std::log(R[i]);
    sx += x, sy += y, sxx += x * x, sxy += x * y, ++f.n;
    f.lo = std::min(f.lo, H[i]), f.hi = std::max(f.hi, H[i]);
  }
  if (f.n < 3) return f;
  f.b = (f.n * sxy - sx * sy) / (f.n * sxx - sx * sx);
  f.a = std::exp((sy - f.b * sx) / f.n);
  double ss = 0;
  for (std::size_t i = 0; i < H.size(); ++i)
    if (H[i] > kBreaking) ss += std::pow(R[i] / f.at(H[i]) - 1, 2);
  f.scatter = 100 * std::sqrt(ss / f.n);
  return f;
}

double beach_runup(const Run& r) {
  if (!r.ok) return kNaN;
  const json::Value* all = json::find(r.summary, "runup");
  if (!all || !all->is_array() || all->empty()) return kNaN;
  const json::Value* v = json::find((*all)[0], "runup_max_over_d");
  return v && v->is_number() ? v->get<double>() : kNaN;
}

// "x / h_b / type" of the run's breaking point, or "-"
std::string breaking_text(const Run& r) {
  if (!r.ok) return "-";
  const json::Value* all = json::find(r.summary, "breaking");
  if (!all || !all->is_array() || all->empty()) return "-";
  const json::Value& b = (*all)[0];
  if (!b.at("broke").get<bool>()) return "none";
  return num(b.at("x").get<double>(), 3) + " / " + num(b.at("depth").get<double>(), 2) + " / " +
         b.at("type_S0").get<std::string>();
}

// The laboratory runs within 0.03 of H/d: "min-max (n runs)", or "-".
std::string lab_near(const Table& t, double eps) {
  const std::vector<double>&H = t["H_over_d"], &R = t["R_over_d"];
  double lo = kInf, hi = -kInf;
  int n = 0;
  for (std::size_t i = 0; i < H.size(); ++i)
    if (std::abs(H[i] - eps) <= 0.03) lo = std::min(lo, R[i]), hi = std::max(hi, R[i]), ++n;
  if (n == 0) return "-";
  return num(lo, 3) + "-" + num(hi, 3) + " (" + std::to_string(n) + ")";
}

// The run-up law of a non-breaking solitary wave on a plane beach (Synolakis 1987):
// R/d = 2.831 sqrt(cot beta) (H/d)^(5/4); a wave breaks on the way up for H/d above
// 0.8183 (cot beta)^(-10/9) (his non-breaking criterion).
double runup_law(double eps, double cot) {
  return 2.831 * std::sqrt(cot) * std::pow(eps, 1.25);
}
double breaking_limit(double cot) {
  return 0.8183 * std::pow(cot, -10.0 / 9);
}

// The laboratory's own departure from the law: the non-breaking runs' mean R / law and rms of
// R / law - 1 [%].
std::pair<double, double> lab_against_law(const Table& t) {
  const std::vector<double>&H = t["H_over_d"], &R = t["R_over_d"];
  double sum = 0, ss = 0;
  int n = 0;
  for (std::size_t i = 0; i < H.size(); ++i) {
    if (H[i] > kBreaking) continue;
    const double q = R[i] / runup_law(H[i], kCot);
    sum += q, ss += (q - 1) * (q - 1), ++n;
  }
  return {n > 0 ? sum / n : kNaN, n > 0 ? 100 * std::sqrt(ss / n) : kNaN};
}

// The non-breaking part: a steep beach (1:2.75) keeps waves up to H/d = 0.27 unbroken, which
// the 1:19.85 beach does only below H/d = 0.045, a wave a cell or less high at these cells.
void nonbreaking(Validation& v, double dx, const Table& lab, json::Value& js) {
  constexpr double cot = 2.75;
  const std::vector<double> eps = {0.05, 0.1, 0.15, 0.2};
  const auto [mean, rms] = lab_against_law(lab);
  v.md +=
      "Non-breaking waves, against the run-up law of long-wave theory, R/d = 2.831 "
      "sqrt(cot beta) (H/d)^(5/4) (Synolakis 1987), on a 1:" +
      num(cot) + " beach (beach.lua --set cot=" + num(cot) +
      "), where his non-breaking criterion keeps a wave unbroken up to H/d = " +
      num(breaking_limit(cot), 2) + " (on the 1:19.85 beach up to " + num(breaking_limit(kCot), 2) +
      "; his runs there broke above 0.045: waves a cell or less high here). The law against his "
      "own non-breaking runs on "
      "the 1:19.85 beach: R / law = " +
      num(mean, 3) + " on average, rms " + num(rms, 3) +
      " % from it; that rms is the bound each run is held to, where the wave is at least " +
      num(kMinCells) +
      " cells high (a wave two cells high runs up too far: H/d 0.05 read +40 and +23 % at "
      "dx 0.01 and 0.005 m, falling as the cells halve).\n\n";
  for (const std::string& scheme : v.opt.schemes) {
    if (scheme != "projection") continue;  // paper: see the ladder's note
    Settings fixed = {{"dx", num(dx, 6)}, {"cot", num(cot, 6)}};
    for (const auto& s : scheme_settings(scheme)) fixed.push_back(s);
    std::vector<Settings> given;
    for (double e : eps) given.push_back({{"eps", num(e, 6)}});
    const std::vector<Run> runs =
        v.run_variants("beach.lua", fixed, given, "beach_nonbreaking_" + scheme);
    std::vector<std::vector<std::string>> rows;
    json::Value list = json::Value::array();
    bool ok = true;
    double worst = 0;
    int judged = 0;
    for (std::size_t i = 0; i < eps.size(); ++i) {
      const double R = beach_runup(runs[i]), law = runup_law(eps[i], cot);
      const double err = 100 * (R / law - 1), cells = eps[i] * kDepth / dx;
      if (cells >= kMinCells - 1e-9) {
        ok = ok && std::isfinite(R) && std::abs(err) <= rms;
        if (std::isfinite(err)) worst = std::max(worst, std::abs(err));
        ++judged;
      }
      rows.push_back({num(eps[i]), num(cells, 2), std::isfinite(R) ? num(R, 4) : "-", num(law, 4),
                      pct(err), breaking_text(runs[i]), cost_text(runs[i])});
      list.push_back({{"eps", eps[i]}, {"R_over_d", R}, {"law", law}, {"error_pct", err}});
    }
    v.md += "Scheme \"" + scheme + "\", dx = " + num(dx) + " m:\n\n" +
            md_table({"H/d", "H [cells]", "R/d", "law", "error", "breaking", "cost"}, rows) + "\n";
    v.criterion(judged > 0, ok,
                scheme_tag("beach", scheme) +
                    ": non-breaking run-up within the laboratory's own rms departure from the law "
                    "(" +
                    num(rms, 3) + " %), each wave at least " + num(kMinCells) +
                    " cells high (worst " + num(worst, 3) + " %)",
                0.005);
    js["nonbreaking_" + scheme] = list;
  }
}

}  // namespace

void case_beach(Validation& v) {
  const double dx = v.opt.quick ? 0.02 : v.opt.fine ? 0.005 : 0.01;
  const Table lab = read_csv(v.refs / "synolakis_1987_beach_runup.csv");
  const Fit fit = fit_breaking(lab);
  v.md += "## Run-up on a plane beach (Synolakis 1987, 1:" + num(kCot) +
          ", d = 0.2 m, dx = " + num(dx) + " m)\n\n" +
          "scenes/beach.lua: the exact solitary wave placed half a wavelength seaward of the toe "
          "of a 1:" +
          num(kCot) +
          " plane beach, bed friction of a smooth laboratory surface (Manning n = 0.01 "
          "s/m^(1/3), the scene's default). R is the highest elevation of the shoreline above "
          "still water: the bed at the water's edge, as the laboratory's run-up gauge read it, "
          "not the film's top. Data: Synolakis (1987), J. Fluid Mech. 185, his 77 runs in the "
          "NTHMP benchmark table (BP04, tests/data/reference/synolakis_1987_beach_runup.csv), "
          "depths 6-34 cm. His " +
          std::to_string(fit.n) + " breaking runs (H/d = " + num(fit.lo, 3) + "-" + num(fit.hi, 3) +
          ") fit R/d = " + num(fit.a, 3) + " (H/d)^" + num(fit.b, 3) +
          " (least squares in log-log, computed here) with an rms scatter of " +
          num(fit.scatter, 2) +
          " % about the fit: the lab's own spread, the floor a model is judged against. Each "
          "run's error is against the fit at its H/d; the runs of the table within 0.03 of its "
          "H/d are listed beside it. The breaking point is the breaking sensor's (the crest's "
          "fastest water as fast as the crest) with the type its slope parameter S0 predicts.\n\n";
  Figure fig{"Run-up on the 1:19.85 beach (Synolakis 1987)", "H/d", "R/d", {}, "set key top left"};
  {
    Series pts{"laboratory (Synolakis 1987)", {}, {}, "points pt 6 ps 1.2 lc rgb 'gray40'"};
    const std::vector<double>&H = lab["H_over_d"], &R = lab["R_over_d"];
    for (std::size_t i = 0; i < H.size(); ++i) pts.x.push_back(H[i]), pts.y.push_back(R[i]);
    fig.series.push_back(pts);
    Series f{"fit to the breaking runs", {}, {}, "lines dt 2 lw 1.5 lc rgb 'black'"};
    for (double e = kBreaking; e <= 0.65; e += 0.01) f.x.push_back(e), f.y.push_back(fit.at(e));
    fig.series.push_back(f);
  }
  json::Value js = json::Value::object();
  std::vector<std::vector<Run>> runs(v.opt.schemes.size());
  v.compare_schemes(
      "beach", "R/d against the laboratory fit [%]", [&](const std::string& scheme, std::size_t k) {
        Settings fixed = {{"dx", num(dx, 6)}};
        for (const auto& s : scheme_settings(scheme)) fixed.push_back(s);
        std::vector<Settings> given;
        for (double e : kEps) given.push_back({{"eps", num(e, 6)}});
        runs[k] = v.run_variants("beach.lua", fixed, given, "beach_" + scheme);
        std::vector<Validation::Measure> ms;
        std::vector<std::vector<std::string>> rows;
        json::Value list = json::Value::array();
        Series s{scheme, {}, {}, "linespoints lw 2 pt 7"};
        double ss = 0;
        int n = 0;
        bool all_ok = true;
        for (std::size_t i = 0; i < kEps.size(); ++i) {
          const Run& r = runs[k][i];
          const double R = beach_runup(r), ref = fit.at(kEps[i]);
          const double err = 100 * (R / ref - 1);
          const std::string label = "H/d = " + num(kEps[i]);
          ms.push_back({label, err, &r});
          if (!std::isfinite(R)) {
            all_ok = false;
            rows.push_back(
                {num(kEps[i]), "-", num(ref, 3), "-", lab_near(lab, kEps[i]), "-", cost_text(r)});
            continue;
          }
          ss += err * err, ++n;
          s.x.push_back(kEps[i]), s.y.push_back(R);
          rows.push_back({num(kEps[i]), num(R, 4), num(ref, 3), pct(err), lab_near(lab, kEps[i]),
                          breaking_text(r), cost_text(r)});
          list.push_back({{"eps", kEps[i]}, {"R_over_d", R}, {"fit", ref}, {"error_pct", err}});
        }
        const double rms = n > 0 ? std::sqrt(ss / n) : kNaN;
        fig.series.push_back(s);
        js[scheme] = {{"runs", list}, {"rms_pct", rms}};
        if (scheme != "paper") v.md += "### Scheme \"" + scheme + "\"\n\n";
        v.md += md_table({"H/d", "R/d", "fit", "error", "laboratory R/d near it (runs)",
                          "breaking: x [m] / h_b [m] / type", "cost"},
                         rows) +
                "\nRms deviation from the laboratory fit over H/d = 0.1-0.5: " + pct(rms) +
                " (the data's own scatter: " + num(fit.scatter, 2) + " %).\n\n";
        v.criterion(dx < kJudgedDx, all_ok && rms <= kTolerance,
                    scheme_tag("beach", scheme) + ": run-up within " + num(kTolerance) +
                        " % rms of the laboratory data over the breaking range",
                    0.005);
        return ms;
      });
  nonbreaking(v, dx, lab, js);
  v.results["beach"] = js;
  v.results["beach"]["fit"] = {
      {"a", fit.a}, {"b", fit.b}, {"scatter_pct", fit.scatter}, {"runs", fit.n}};
  v.md += v.figure(fig, "beach.png") + "\n";
  // convergence in dx at H/d = 0.3, against the laboratory fit; `paper` is left out: a run of it
  // costs about 50 times the projection's at dx 0.02 and 8 times more a halving
  Ladder l;
  l.name = "beach";
  l.scene = "beach.lua";
  l.fixed = {{"eps", "0.3"}};
  l.quantity = "R/d at H/d = 0.3";
  l.reference = "the laboratory fit at H/d = 0.3, " + num(fit.at(0.3), 4);
  l.reference_value = fit.at(0.3);
  l.dxs = {0.02, 0.01, 0.005};
  if (v.opt.fine) l.dxs.push_back(0.0025);  // about 25 min on 2 cores
  l.ppcs = {4};
  l.schemes = {"projection"};
  l.note =
      "`paper` is left out of this ladder: its beach runs cost about 50 times the "
      "projection's at dx 0.02 m (the sweep above) and 8 times more each halving.";
  l.value = beach_runup;
  v.convergence(l);
  // converged: each halving changes R/d less than the one before
  if (const json::Value* c = json::find(v.results, "convergence_beach")) {
    std::vector<double> R;
    double at_judged = kNaN;  // R/d at dx 0.005
    for (const json::Value& r : c->at("runs"))
      if (r.at("ok").get<bool>()) {
        R.push_back(r.at("value").get<double>());
        if (std::abs(r.at("dx").get<double>() - 0.005) < 1e-9) at_judged = R.back();
      }
    const double err = 100 * (at_judged / fit.at(0.3) - 1);
    v.criterion(std::isfinite(err) && std::abs(err) <= kTolerance,
                "beach (projection): R/d at H/d = 0.3 and dx = 0.005 m within " + num(kTolerance) +
                    " % of the laboratory fit (" + pct(err) + ")");
    bool shrinking = R.size() >= 3;
    for (std::size_t i = 2; i < R.size(); ++i)
      shrinking = shrinking && std::abs(R[i] - R[i - 1]) < std::abs(R[i - 1] - R[i - 2]);
    std::string changes;
    for (std::size_t i = 1; i < R.size(); ++i)
      changes += (i > 1 ? ", " : "") + pct(100 * (R[i] / R[i - 1] - 1));
    v.criterion(shrinking,
                "beach (projection): R/d at H/d = 0.3 converges in dx, each halving "
                "changing it less than the one before (" +
                    changes + ")");
  }
}

}  // namespace flume::app
