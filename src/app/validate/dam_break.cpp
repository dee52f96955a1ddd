// Validation case "dam_break": the surge front of a collapsing column (scenes/dam_break.lua)
// against Martin & Moyce (1952), for each scheme.
#include <algorithm>
#include <cmath>

#include "app/validate/text.hpp"
#include "app/validate/validation.hpp"
#include "core/vec.hpp"

namespace flume::app {

namespace {

// The first impact: the index of the highest sample before t* = 4, t.size() when none is.
std::size_t first_peak(const std::vector<double>& t, const std::vector<double>& p) {
  std::size_t best = t.size();
  for (std::size_t i = 0; i < t.size(); ++i)
    if (t[i] < 4 && (best == t.size() || p[i] > p[best])) best = i;
  return best;
}

double at_or_nan(const std::vector<double>& v, std::size_t i) {
  return i < v.size() ? v[i] : kNaN;
}

// p[at] over the median of the six samples about it: a peak that is one sample alone (a cell of
// the projection turning from air to water in one step) reads far above its neighbours, an
// impact that the series resolves does not. NaN without neighbours.
double over_neighbours(const std::vector<double>& p, std::size_t at) {
  std::vector<double> around;
  for (std::size_t j = at >= 3 ? at - 3 : 0; j <= at + 3 && j < p.size(); ++j)
    if (j != at) around.push_back(p[j]);
  if (around.empty()) return kNaN;
  std::nth_element(around.begin(), around.begin() + long(around.size() / 2), around.end());
  return p[at] / around[around.size() / 2];
}

// The dam break against a wall with Buchner's (2002) pressure sensors (scenes/dam_break_wall.lua,
// H = 0.6 m): p / (rho g H) at P1 and P2 against t sqrt(g/H), each scheme's first impact at P1
// (its peak before t sqrt(g/H) = 4) and the RMSE against the measurement over 2 <= t* <= 7.
void dam_break_pressure(Validation& v) {
  const double H = 0.6;                          // [m]
  const double dx = v.opt.quick ? 0.02 : 0.01;   // [m]
  const double scale = std::sqrt(kGravity / H);  // t* per second [1/s]
  const Table b1 = read_csv(v.refs / "buchner_2002_dambreak_wall_pressure_P1.csv");
  const Table b2 = read_csv(v.refs / "buchner_2002_dambreak_wall_pressure_P2.csv");
  const std::vector<double>&tb_all = b1["t_star"], &pb_all = b1["p_over_rhogH"];
  const std::size_t ib = first_peak(tb_all, pb_all);
  const double tb = at_or_nan(tb_all, ib), pb = at_or_nan(pb_all, ib);
  v.md += text::dam_break_pressure_intro(H, dx, tb, pb);
  Figure f[2];
  for (int k = 0; k < 2; ++k) {
    const Table& b = k == 0 ? b1 : b2;
    f[k] = {std::string("Wall pressure at P") + (k == 0 ? "1 (0.16 m)" : "2 (0.584 m)"),
            "t sqrt(g/H)",
            "p / (rho g H)",
            {},
            "set xrange [1.5:8]\nset key top left"};
    f[k].series.push_back(
        {"Buchner (2002)", b["t_star"], b["p_over_rhogH"], "points pt 7 ps 1.2 lc rgb 'black'"});
  }
  std::vector<std::vector<std::string>> rows;
  json::Value js = json::Value::array();
  std::vector<Run> runs;
  runs.reserve(v.opt.schemes.size());
  for (const std::string& scheme : v.opt.schemes) {
    Settings sets = {{"dx", num(dx)}};
    for (const auto& kv : scheme_settings(scheme)) sets.push_back(kv);
    const Run& r = runs.emplace_back(
        v.run_scene("dam_break_wall.lua", sets, scheme_key("dam_break_wall", scheme)));
    if (!r.ok) {
      rows.push_back({scheme, "-", "-", "-", "-", "-", cost_text(r)});
      continue;
    }
    const Table p = read_csv(r.dir / "pressures.csv");
    double rmse_k[2];
    for (int k = 0; k < 2; ++k) {
      const Table s = p.where("sensor", k == 0 ? "P1" : "P2");
      std::vector<double> ts, ps;
      for (std::size_t i = 0; i < s.rows(); ++i) {
        ts.push_back(s["t"][i] * scale);
        ps.push_back(s["p"][i] / (kRho * kGravity * H));
      }
      f[k].series.push_back({"flume, " + scheme, ts, ps, "lines lw 1.5"});
      const Table& b = k == 0 ? b1 : b2;
      std::vector<double> sim, ex;
      for (std::size_t i = 0; i < b.rows(); ++i)
        if (b["t_star"][i] >= 2 && b["t_star"][i] <= 7)
          sim.push_back(interp(ts, ps, b["t_star"][i])), ex.push_back(b["p_over_rhogH"][i]);
      rmse_k[k] = rmse(sim, ex);
      if (k == 0) {
        const std::size_t at = first_peak(ts, ps);
        const double tf = at_or_nan(ts, at), pf = at_or_nan(ps, at);
        const double lift = at < ps.size() ? over_neighbours(ps, at) : kNaN;
        rows.push_back({scheme, num(pf, 3) + " at " + num(tf, 3), pct(100 * (pf - pb) / pb),
                        num(tf - tb, 3), num(lift, 3) + (lift > 1.5 ? " (one sample)" : ""), "",
                        cost_text(r)});
        js.push_back({{"scheme", scheme},
                      {"P1_first_peak", pf},
                      {"P1_first_peak_t_star", tf},
                      {"P1_first_peak_error_pct", 100 * (pf - pb) / pb},
                      {"P1_first_peak_over_neighbours", lift},
                      {"wall_s", r.wall_s}});
      }
    }
    rows.back()[5] = num(rmse_k[0], 3) + " / " + num(rmse_k[1], 3);
    js.back()["rmse_P1"] = rmse_k[0];
    js.back()["rmse_P2"] = rmse_k[1];
  }
  v.md += md_table(
      {"scheme", "P1 first peak p/(rho g H) at t*", "peak error", "time error",
       "peak over the median of the 6 samples about it", "RMSE P1 / P2 (2 <= t* <= 7)", "cost"},
      rows);
  v.md += "\n";
  v.md += v.figure(f[0], "dam_break_wall_P1.png");
  v.md += v.figure(f[1], "dam_break_wall_P2.png");
  v.results["dam_break_wall"] = js;
}

}  // namespace

void case_dam_break(Validation& v) {
  const double a = 0.1;  // column width [m]
  const double dx = v.opt.quick ? 0.005 : 0.0025;
  v.md += text::dam_break_intro(a, dx);
  const Table mm = read_csv(v.refs / "martin_moyce_1952_surge_front_table2.csv");
  const Table mm3 = read_csv(v.refs / "martin_moyce_1952_surge_front_pysph_fig3.csv");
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
  json::Value js = json::Value::array();
  // both weakly compressible schemes, and every other one of the options
  std::vector<std::string> schemes{"paper", "apic"};
  for (const std::string& s : v.opt.schemes)
    if (std::find(schemes.begin(), schemes.end(), s) == schemes.end()) schemes.push_back(s);
  std::vector<Run> runs;
  runs.reserve(schemes.size());  // the measures point at them
  Validation::ByScheme by_scheme;
  for (const std::string& scheme : schemes) {
    const Run& r = runs.emplace_back(
        v.run_scene("dam_break.lua", {{"scheme", scheme}, {"dx", num(dx)}, {"a", num(a)}},
                    "dam_break_" + scheme));
    const bool compared =
        std::find(v.opt.schemes.begin(), v.opt.schemes.end(), scheme) != v.opt.schemes.end();
    if (compared) by_scheme.push_back({scheme, {{"column a = " + num(a) + " m", kNaN, &r}}});
    if (!r.ok) {
      rows.push_back({scheme, "-", "-", cost_text(r)});
      continue;
    }
    // the front in Martin & Moyce's variables, read at their Table 2's times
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
    if (compared) by_scheme.back().second.front().error = err;
    rows.push_back({scheme, num(err, 3), pct(dev), cost_text(r)});
    js.push_back(json::Value{
        {"scheme", scheme}, {"rmse_Z", err}, {"deviation_pct", dev}, {"wall_s", r.wall_s}});
    f.series.push_back({"flume, " + scheme, T, Z, "lines lw 2"});
  }
  v.md += md_table({"scheme", "RMSE Z", "deviation", "cost"}, rows);
  v.md += "\n";
  v.md += v.figure(f, "dam_break.png");
  v.results["dam_break"] = js;
  v.compare("dam_break", "RMSE Z", by_scheme);
  Ladder l;
  l.name = "dam_break";
  l.scene = "dam_break.lua";
  l.precision = true;
  l.fixed = {{"a", num(a)}};
  l.quantity = "mean |Z - Z_MM| / Z_MM [%]";
  l.reference = "Martin & Moyce (1952) Table 2 (the error is the deviation itself)";
  l.reference_value = 0;
  l.relative = false;
  l.value = [a, mm](const Run& r) {
    const Table fr = read_csv(r.dir / "fronts.csv");
    std::vector<double> T, Z, s;
    for (std::size_t i = 0; i < fr.rows(); ++i) {
      T.push_back(fr["t"][i] * std::sqrt(2 * kGravity / a));
      Z.push_back(fr["x"][i] / a);
    }
    for (double Tq : mm["T"]) s.push_back(interp(T, Z, Tq));
    return percent_deviation(s, mm["Z"], 0.5);
  };
  v.convergence(l);
  dam_break_pressure(v);
}

}  // namespace flume::app
