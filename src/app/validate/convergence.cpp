// Speed against error: each case's convergence ladder (Validation::convergence). The runs are
// studies (src/study), one folder a scheme, so a rerun of `flume validate` reuses every run that
// finished with the same scene and settings.
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "app/validate/metrics.hpp"
#include "app/validate/validation.hpp"

namespace flume::app {
namespace {

struct Rung {
  std::string scheme;     // the scheme, "<scheme>/f32" for a single-precision rung
  std::string precision;  // f64 or f32
  double dx;
  int ppc;
  const Run* run;
  double value = kNaN, error = kNaN;
};

std::vector<double> ladder_dx(const ValidateOptions& o) {
  if (o.quick) return {0.04, 0.02};
  if (o.fine) return {0.02, 0.01, 0.005};
  return {0.02, 0.01};
}

std::string rung_label(const Rung& r) {
  return r.scheme + ", dx " + num(r.dx) + ", " + std::to_string(r.ppc) + " ppc";
}

// "order p, limit q (e %)" from the three finest rungs of one scheme and ppc, or "-".
std::string order_text(const std::vector<const Rung*>& rs, const Ladder& l, double ref) {
  if (rs.size() < 3) return "-";
  const Richardson r =
      richardson(rs[rs.size() - 3]->value, rs[rs.size() - 2]->value, rs[rs.size() - 1]->value);
  if (!std::isfinite(r.order)) return "not monotone";
  std::string t = "order " + num(r.order, 2) + ", limit " + num(r.limit, 4);
  if (l.relative && std::isfinite(ref))
    t += " (" + pct(100 * (r.limit - ref) / std::abs(ref)) + ")";
  return t;
}

// The points per cell of a ladder that names none, beside its dx (ladder_dx).
const std::vector<int> kLadderPpc = {4, 9};

std::vector<double> dxs_of(const Ladder& l, const ValidateOptions& o) {
  return l.dxs.empty() ? ladder_dx(o) : l.dxs;
}
const std::vector<int>& ppcs_of(const Ladder& l) {
  return l.ppcs.empty() ? kLadderPpc : l.ppcs;
}
// the ladder's schemes that the options run, in the options' order
std::vector<std::string> schemes_of(const Ladder& l, const ValidateOptions& o) {
  if (l.schemes.empty()) return o.schemes;
  std::vector<std::string> out;
  for (const std::string& s : o.schemes)
    if (std::find(l.schemes.begin(), l.schemes.end(), s) != l.schemes.end()) out.push_back(s);
  return out;
}

// One line of a ladder: a scheme at one precision, its label ("paper", "paper/f32").
struct Line {
  std::string scheme, precision, label;
};
std::vector<Line> lines_of(const Ladder& l, const ValidateOptions& o) {
  const std::vector<std::string> f64 = {"f64"};
  const std::vector<std::string>& precisions = l.precision ? o.precisions : f64;
  std::vector<Line> out;
  for (const std::string& s : schemes_of(l, o))
    for (const std::string& p : precisions) out.push_back({s, p, p == "f64" ? s : s + "/" + p});
  return out;
}

// The ladder's runs (one study a scheme, its variants every dx and ppc) and each one's value,
// in order scheme, ppc, dx. The rungs point into `runs`.
std::vector<Rung> run_ladder(Validation& v, const Ladder& l, std::vector<std::vector<Run>>& runs) {
  const std::vector<double> dxs = dxs_of(l, v.opt);
  const std::vector<Line> lines = lines_of(l, v.opt);
  runs.reserve(lines.size());  // the rungs point at them
  std::vector<Rung> rungs;
  for (const Line& line : lines) {
    Settings fixed = l.fixed;
    for (const auto& kv : scheme_settings(line.scheme)) fixed.push_back(kv);
    if (line.precision != "f64") fixed.push_back({"precision", line.precision});
    std::vector<Settings> given;
    for (int ppc : ppcs_of(l))
      for (double dx : dxs) {
        given.push_back({{"dx", num(dx)}, {"ppc", std::to_string(ppc)}});
      }
    const std::string folder = l.folder.empty() ? "convergence_" + l.name : l.folder;
    // f64 keeps the folder it had before the ladders had a precision: its runs are reused
    const std::string suffix = line.precision == "f64" ? "" : "_" + line.precision;
    runs.push_back(v.run_variants(l.scene, fixed, given, folder + "_" + line.scheme + suffix));
    std::size_t i = 0;
    for (int ppc : ppcs_of(l))
      for (double dx : dxs) {
        Rung r{line.label, line.precision, dx, ppc, &runs.back()[i++]};
        if (r.run->ok) r.value = l.value(*r.run);
        rungs.push_back(r);
      }
  }
  return rungs;
}

// The rungs against the reference: each one's error, and the cost and |error| the Pareto front
// and the cheapest runs are taken over.
struct Scores {
  double ref;
  std::string ref_text;
  std::vector<double> cost, err;   // [s] wall time (NaN: the run failed), |error|
  std::vector<std::size_t> front;  // the rungs on the Pareto front
  bool on_front(std::size_t i) const {
    return std::find(front.begin(), front.end(), i) != front.end();
  }
};

// The reference is the ladder's, or the finest run of the last scheme; sets each rung's error.
Scores score(std::vector<Rung>& rungs, const Ladder& l) {
  Scores sc{l.reference_value, l.reference, {}, {}, {}};
  if (!std::isfinite(sc.ref) && !rungs.empty()) {
    sc.ref = rungs.back().value;
    sc.ref_text += " (" + rung_label(rungs.back()) + ": " + num(sc.ref, 5) + ")";
  }
  for (Rung& r : rungs) {
    r.error = l.relative ? 100 * (r.value - sc.ref) / std::abs(sc.ref) : r.value - sc.ref;
    sc.cost.push_back(r.run->ok ? r.run->wall_s : kNaN);
    sc.err.push_back(std::abs(r.error));
  }
  sc.front = pareto_front(sc.cost, sc.err);
  return sc;
}

// Every rung's value, error and cost: the report's table, and validate.json's "runs" in js.
std::string rung_table(const std::vector<Rung>& rungs, const Scores& sc, const Ladder& l,
                       json::Value& js) {
  std::vector<std::vector<std::string>> rows;
  js = json::Value::array();
  for (std::size_t i = 0; i < rungs.size(); ++i) {
    const Rung& r = rungs[i];
    const Run& run = *r.run;
    rows.push_back({r.scheme, num(r.dx), std::to_string(r.ppc),
                    run.ok ? num(r.value, 5) : "failed: " + run.error, pct(r.error),
                    num(sc.cost[i], 4), run.cpu_s >= 0 ? num(run.cpu_s, 4) : "-",
                    run.ok ? num(run.summary.at("steps").get<double>(), 6) : "-",
                    run.ok ? num(run.summary.at("points").get<double>(), 6) : "-",
                    sc.on_front(i) ? "yes" : ""});
    js.push_back({{"scheme", r.scheme},
                  {"precision", r.precision},
                  {"dx", r.dx},
                  {"ppc", r.ppc},
                  {"ok", run.ok},
                  {"value", r.value},
                  {"error_pct", r.error},
                  {"wall_s", sc.cost[i]},
                  {"cpu_s", run.cpu_s},
                  {"pareto", sc.on_front(i)}});
  }
  return md_table({"scheme", "dx [m]", "points per cell", l.quantity, "error", "wall [s]",
                   "CPU [s]", "steps", "points", "Pareto front"},
                  rows);
}

// "Cheapest run within 5 %: ...; 2 %: ...; 1 %: ...", and validate.json's "cheapest" in js.
std::string cheapest_text(const std::vector<Rung>& rungs, const Scores& sc, json::Value& js) {
  js = json::Value::object();
  std::string md = "\nCheapest run within";
  for (double tol : {5.0, 2.0, 1.0}) {
    const std::size_t i = cheapest_within(sc.cost, sc.err, tol);
    const std::string what = i == std::size_t(-1)
                                 ? "none of these runs"
                                 : rung_label(rungs[i]) + " (" + num(sc.cost[i], 3) + " s)";
    md += tol == 5.0 ? " " : "; ";
    md += num(tol) + " %: " + what;
    js[num(tol) + "%"] =
        i == std::size_t(-1) ? json::Value(nullptr) : json::Value(rung_label(rungs[i]));
  }
  return md + ".";
}

// The observed order of convergence per scheme (and precision) and ppc (those with three
// resolutions):
// "paper 4 ppc: order p, limit q; ...", or "" with none.
std::string orders_text(const std::vector<Rung>& rungs, const std::vector<std::string>& schemes,
                        const Ladder& l, double ref) {
  std::string orders;
  for (const std::string& scheme : schemes)
    for (int ppc : ppcs_of(l)) {
      std::vector<const Rung*> rs;
      for (const Rung& r : rungs)
        if (r.scheme == scheme && r.ppc == ppc) rs.push_back(&r);
      if (rs.size() < 3) continue;
      if (!orders.empty()) orders += "; ";
      orders += scheme;
      orders += " ";
      orders += std::to_string(ppc);
      orders += " ppc";
      orders += ": " + order_text(rs, l, ref);
    }
  return orders;
}

// |error| against wall time, a line per scheme (and precision) and ppc, and the Pareto front.
Figure speed_figure(const std::vector<Rung>& rungs, const Scores& sc,
                    const std::vector<std::string>& schemes, const Ladder& l) {
  Figure f{"Speed against error: " + l.quantity + ", " + l.name,
           "wall time [s]",
           "|error| [%]",
           {},
           "set logscale xy\nset key top right"};
  for (const std::string& scheme : schemes)
    for (int ppc : ppcs_of(l)) {
      std::string title = scheme;
      title += ", ";
      title += std::to_string(ppc);
      title += " ppc";
      Series s{title, {}, {}, "linespoints lw 2 pt 7"};
      for (std::size_t i = 0; i < rungs.size(); ++i)
        if (rungs[i].scheme == scheme && rungs[i].ppc == ppc && std::isfinite(sc.cost[i]) &&
            std::isfinite(sc.err[i]))
          s.x.push_back(sc.cost[i]), s.y.push_back(std::max(sc.err[i], 1e-3));
      if (!s.x.empty()) f.series.push_back(std::move(s));
    }
  Series pf{"Pareto front", {}, {}, "lines dt 2 lw 1.5 lc rgb 'black'"};
  for (std::size_t i : sc.front)
    pf.x.push_back(sc.cost[i]), pf.y.push_back(std::max(sc.err[i], 1e-3));
  if (pf.x.size() > 1) f.series.push_back(std::move(pf));
  return f;
}

}  // namespace

void Validation::convergence(const Ladder& l) {
  if (!opt.ladders) return;
  std::vector<std::vector<Run>> runs;
  std::vector<Rung> rungs = run_ladder(*this, l, runs);
  const Scores sc = score(rungs, l);

  md += "\nSpeed against error: " + l.quantity + " of " + l.scene;
  for (const auto& [k, val] : l.fixed) md += " " + k + "=" + val;
  md += ", error against " + sc.ref_text + ", each run's wall time (one process a run, " +
        (opt.threads > 0 ? std::to_string(opt.threads) + (opt.threads == 1 ? " thread" : " threads")
                         : std::string("all cores")) +
        "):\n\n";
  json::Value js, cheapest;
  md += rung_table(rungs, sc, l, js);
  md += cheapest_text(rungs, sc, cheapest);
  std::vector<std::string> schemes;  // the lines' labels
  for (const Line& line : lines_of(l, opt)) schemes.push_back(line.label);
  const std::string orders = orders_text(rungs, schemes, l, sc.ref);
  if (!orders.empty())
    md += " Observed order of convergence in dx and Richardson limit: " + orders + ".";
  if (!l.note.empty()) md += " " + l.note;
  md += "\n\n";
  const Figure f = speed_figure(rungs, sc, schemes, l);
  if (!f.series.empty()) md += figure(f, "convergence_" + l.name + ".png");
  results["convergence_" + l.name] = {{"quantity", l.quantity},
                                      {"reference", sc.ref_text},
                                      {"reference_value", sc.ref},
                                      {"runs", js},
                                      {"cheapest", cheapest}};
}

}  // namespace flume::app
