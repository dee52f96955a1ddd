// Validation case "bodies": free bodies moved by the water, each part under each scheme of the
// report (paper: contact springs; projection: the body two-way coupled in the pressure solve).
//   draft   a box floating in still water (scenes/floating_box.lua), densities 300-800 kg/m^3:
//           its mean draft against Archimedes
//   heave   the same box released 10 mm below its draft, over a dx ladder: period, damping
//           ratio and equilibrium of the decay against linear potential theory's free decay
//           (app/validate/heave.hpp: Black, Mei & Bray 1971 coefficients, Cummins 1962)
//   debris  a solitary wave carries a floating block onto the seawall (scenes/debris_seawall.lua)
//           at the same ladder, with and without the block: its path, its closest approach to
//           the wall and the wall's peak force
#include <algorithm>
#include <cmath>

#include "app/validate/heave.hpp"
#include "app/validate/text.hpp"
#include "app/validate/validation.hpp"
#include "core/error.hpp"
#include "core/vec.hpp"

namespace flume::app {
namespace {

// floating_box.lua's box: a b x h core dilated by r, in still water d deep [m]
constexpr double kBoxB = 0.2, kBoxH = 0.1, kR = 2e-3, kBoxDepth = 0.3;
constexpr double kBoxW = kBoxB + 2 * kR, kBoxHeight = kBoxH + 2 * kR;
// the heave runs: released `kOffset` below the draft, in a flume kHeaveL long, to kHeaveEnd;
// the radiated long waves come back from its end walls after about 2.2 s
constexpr double kOffset = 0.01, kHeaveL = 4.0, kHeaveEnd = 2.0;  // [m], [m], [s]
constexpr double kHeaveDensity = 500;                             // [kg/m^3]
// the criteria: a draft within 2 % of Archimedes (issue's bound); the period within 5 % and the
// damping ratio within 20 % of linear theory at the finest cell (what a pontoon study needs)
constexpr double kDraftTol = 2, kPeriodTol = 5, kZetaTol = 20;  // [%]
// debris_seawall.lua: the wall's face, the block's core half-length and half-height [m]
constexpr double kWallX = 2.5, kBlockHalfB = 0.05, kBlockHalfH = 0.025;

double box_area() {
  return kBoxW * kBoxHeight - (4 - kPi) * kR * kR;
}
// Archimedes: rho_b A = rho A_submerged; below z >= r of its bottom the box is w z less its
// two rounded corners [m]
double box_draft(double rho_b) {
  return (rho_b / kRho * box_area() + 2 * (1 - kPi / 4) * kR * kR) / kBoxW;
}

std::vector<double> dx_ladder(const ValidateOptions& o) {
  if (o.quick) return {0.02, 0.01};
  return {0.02, 0.01, 0.005};
}

// the still level away from the box at each of the box's rows: the gauges' mean, less their
// reading at t = 0 (the compressed still column; a gauge measures mass) [m]
std::vector<double> still_level(const Run& r, const std::vector<double>& t) {
  const Table g = read_csv(r.dir / "gauges.csv");
  std::vector<double> eta;
  for (std::size_t i = 0; i < g.rows(); ++i) eta.push_back(0.5 * (g["left"][i] + g["right"][i]));
  std::vector<double> out;
  for (double ti : t) out.push_back(kBoxDepth + interp(g["t"], eta, ti) - eta.front());
  return out;
}

// "" under paper, "_projection" under projection: the results' and figures' names
std::string tag(const std::string& scheme) {
  return scheme == "paper" ? "" : "_" + scheme;
}
std::string who(const std::string& scheme) {
  return scheme == "paper" ? "bodies" : "bodies (" + scheme + ")";
}

// [m] the box's mean draft below the still level over the second half of a run to `until`
double mean_draft(const Run& r, double until) {
  const Table b = read_csv(r.dir / "bodies.csv").where("body", "box");
  const std::vector<double> level = still_level(r, b["t"]);
  double draft = 0;
  int n = 0;
  for (std::size_t i = 0; i < b.rows(); ++i)
    if (b["t"][i] >= 0.5 * until - 1e-9) draft += level[i] - (b["z"][i] - 0.5 * kBoxHeight), ++n;
  return n > 0 ? draft / n : kNaN;
}

void draft_part(Validation& v, const std::string& scheme) {
  const double dx = v.opt.quick ? 0.02 : 0.01, until = 1.5;
  std::vector<Settings> given;
  std::vector<double> rhos;
  for (int rho = 300; rho <= 800; rho += 100) {
    rhos.push_back(rho);
    given.push_back({{"density", std::to_string(rho)}});
  }
  const std::vector<Run> runs = v.run_variants("floating_box.lua",
                                               {{"L", "1.0"},
                                                {"dx", num(dx)},
                                                {"until_t", num(until)},
                                                {"every", "0.02"},
                                                {"scheme", scheme}},
                                               given, "bodies_draft_" + num(dx) + tag(scheme));
  v.md += text::draft_intro(dx, until, scheme);
  std::vector<std::vector<std::string>> rows;
  json::Value js = json::Value::array();
  double worst = 0, cost = 0;
  bool all = true;
  for (std::size_t k = 0; k < runs.size(); ++k) {
    const Run& r = runs[k];
    const double T = box_draft(rhos[k]);
    if (!r.ok) {
      rows.push_back({num(rhos[k]), "-", num(1000 * T, 4), "-", cost_text(r)});
      all = false;
      continue;
    }
    const double draft = mean_draft(r, until);
    const double err = 100 * (draft - T) / T;
    worst = std::max(worst, std::abs(err));
    cost += r.wall_s;
    rows.push_back({num(rhos[k]), num(1000 * draft, 4), num(1000 * T, 4), pct(err), cost_text(r)});
    js.push_back({{"density", rhos[k]},
                  {"draft", draft},
                  {"archimedes", T},
                  {"error_pct", err},
                  {"wall_s", r.wall_s}});
  }
  v.md += md_table({"density [kg/m^3]", "draft [mm]", "Archimedes [mm]", "error", "cost"}, rows);
  v.md += "\nWorst error " + pct(worst) + "; " + num(cost, 3) + " s of runs.\n\n";
  v.results["bodies_draft" + tag(scheme)] = {{"dx", dx}, {"runs", js}, {"worst_error_pct", worst}};
  v.criterion(all && worst <= kDraftTol, who(scheme) + ": the draft within " + num(kDraftTol) +
                                             " % of Archimedes, densities 300-800 (dx " + num(dx) +
                                             " m; worst " + pct(worst) + ")");
}

void heave_part(Validation& v, const std::string& scheme) {
  const std::vector<double> dxs = dx_ladder(v.opt);
  // the reference: the rectangle the water sees (the dilated box, its rounded corners left
  // out: 1e-4 of its area) in d = 0.3 m, its mass the box's
  const double T = box_draft(kHeaveDensity), mass = kHeaveDensity * box_area();
  HeavingRectangle rect{0.5 * kBoxW, T, kBoxDepth};
  rect.modes = 60;
  const NaturalHeave nat = natural_heave(rect, mass);
  const DecaySeries ref = cummins_decay(rect, mass, -kOffset, kHeaveEnd);
  const auto rd = heave_decay(ref.t, ref.z);
  if (!rd) throw Error("the linear heave decay has fewer than four extrema");
  const double T_inf = 2 * kPi * std::sqrt((mass + ref.added_mass_inf) / (kRho * kGravity * kBoxW));
  if (scheme == v.opt.schemes.front())
    v.md += text::heave_intro({T, mass, ref.added_mass_inf, T_inf, nat.omega, nat.period,
                               nat.added_mass, nat.damping, nat.zeta, rd->period, rd->period_damped,
                               rd->zeta});
  else
    v.md += text::scheme_part("Floating box: free heave decay", scheme);
  std::vector<Settings> given;
  for (double dx : dxs) given.push_back({{"dx", num(dx)}});
  const std::vector<Run> runs = v.run_variants("floating_box.lua",
                                               {{"offset", num(kOffset)},
                                                {"L", num(kHeaveL)},
                                                {"until_t", num(kHeaveEnd)},
                                                {"every", "0.005"},
                                                {"scheme", scheme}},
                                               given, "bodies_heave" + tag(scheme));
  // the equilibrium: Archimedes' draft below the still level, which ends 0.204 m x 10 mm / L
  // lower than it started (the box started deeper) [m]
  const double z_eq = kBoxDepth - kBoxW * kOffset / kHeaveL - T + 0.5 * kBoxHeight;
  Figure f{"Free heave decay of the floating box (density 500), scheme " + scheme,
           "t [s]",
           "z - z_eq (Archimedes) [mm]",
           {},
           "set key bottom right"};
  {
    std::vector<double> zr;
    for (double z : ref.z) zr.push_back(1000 * z);
    f.series.push_back({"linear theory (Cummins)", ref.t, zr, "lines lw 3 lc rgb 'black'"});
  }
  std::vector<std::vector<std::string>> rows;
  json::Value js = json::Value::array();
  std::vector<double> period_err;
  for (std::size_t k = 0; k < runs.size(); ++k) {
    const Run& r = runs[k];
    if (!r.ok) {
      rows.push_back({num(dxs[k]), "-", "-", "-", "-", "-", "-", cost_text(r)});
      period_err.push_back(kNaN);
      continue;
    }
    const Table b = read_csv(r.dir / "bodies.csv").where("body", "box");
    const auto h = heave_decay(b["t"], b["z"]);
    std::vector<double> zs;
    for (double z : b["z"]) zs.push_back(1000 * (z - z_eq));
    f.series.push_back({"flume, dx " + num(dxs[k]) + " m", b["t"], zs, "lines lw 1.5"});
    if (!h) {
      // overdamped at this cell: its first turn and how far past equilibrium it went
      std::size_t i1 = 0;
      for (std::size_t i = 0; i < b.rows() && b["t"][i] < 0.5 * kHeaveEnd; ++i)
        if (b["z"][i] > b["z"][i1]) i1 = i;
      rows.push_back({num(dxs[k]),
                      "no decay: fewer than four turns in " + num(kHeaveEnd) + " s; the first at " +
                          num(b["t"][i1], 3) + " s, " + num(1000 * (b["z"][i1] - z_eq), 2) +
                          " mm past equilibrium (theory " + num(rd->extrema[1].first, 3) + " s, " +
                          num(1000 * (rd->extrema[1].second - rd->z_eq), 2) + " mm)",
                      "-", "-", "-", "-", "-", cost_text(r)});
      js.push_back({{"dx", dxs[k]},
                    {"decay", false},
                    {"first_turn_t", b["t"][i1]},
                    {"first_turn_overshoot_mm", 1000 * (b["z"][i1] - z_eq)},
                    {"wall_s", r.wall_s},
                    {"cpu_s", r.cpu_s}});
      period_err.push_back(kNaN);
      continue;
    }
    const double eT = 100 * (h->period - rd->period) / rd->period;
    const double eZ = 100 * (h->zeta - rd->zeta) / rd->zeta;
    const double eq = 1000 * (h->z_eq - z_eq);
    period_err.push_back(eT);
    rows.push_back({num(dxs[k]), num(h->period, 4), num(h->period_damped, 4), num(h->zeta, 3),
                    pct(eT), pct(eZ), num(eq, 2), cost_text(r)});
    js.push_back({{"dx", dxs[k]},
                  {"decay", true},
                  {"period", h->period},
                  {"period_damped", h->period_damped},
                  {"zeta", h->zeta},
                  {"period_error_pct", eT},
                  {"zeta_error_pct", eZ},
                  {"equilibrium_error_mm", eq},
                  {"wall_s", r.wall_s},
                  {"cpu_s", r.cpu_s},
                  {"steps", r.summary.at("steps").get<double>()},
                  {"points", r.summary.at("points").get<double>()}});
  }
  rows.push_back({"linear theory", num(rd->period, 4), num(rd->period_damped, 4), num(rd->zeta, 3),
                  "", "", "", "Cummins' equation, A33 and B33 at 1200 frequencies"});
  v.md += md_table({"dx [m]", "period T [s]", "damped T_d [s]", "damping ratio", "T error",
                    "zeta error", "equilibrium - Archimedes [mm]", "cost"},
                   rows);
  // converging: over the rungs whose decay could be read (a coarse cell may damp the box
  // past four turns), the period's error shrinks at each halving of dx; the observed order
  // from three such rungs
  std::vector<double> decayed, periods;
  for (std::size_t k = 0; k < period_err.size(); ++k)
    if (std::isfinite(period_err[k])) decayed.push_back(period_err[k]);
  for (const json::Value& run : js)
    if (run.at("decay").get<bool>()) periods.push_back(run.at("period").get<double>());
  bool shrinks = decayed.size() >= 2;
  for (std::size_t k = 1; k < decayed.size(); ++k)
    shrinks = shrinks && std::abs(decayed[k]) < std::abs(decayed[k - 1]);
  double order = kNaN, limit = kNaN;
  if (periods.size() >= 3) {
    const std::size_t n = periods.size();
    const Richardson rr = richardson(periods[n - 3], periods[n - 2], periods[n - 1]);
    order = rr.order, limit = rr.limit;
  }
  v.md += "\n";
  v.md += text::heave_convergence(period_err, dxs, shrinks, order, limit, rd->period);
  v.md += v.figure(f, "bodies_heave" + tag(scheme) + ".png");
  v.results["bodies_heave" + tag(scheme)] = {
      {"reference",
       {{"method", "Black, Mei & Bray (1971) eigenfunctions, Cummins (1962) free decay"},
        {"period", rd->period},
        {"period_damped", rd->period_damped},
        {"zeta", rd->zeta},
        {"added_mass_inf", ref.added_mass_inf},
        {"single_frequency_period", nat.period},
        {"single_frequency_zeta", nat.zeta},
        {"added_mass_at_natural", nat.added_mass},
        {"damping_at_natural", nat.damping}}},
      {"runs", js},
      {"period_error_shrinks", shrinks},
      {"observed_order", order},
      {"richardson_period", limit}};
  const std::string conv_what =
      who(scheme) + ": the heave period's error against linear theory shrinks as dx halves";
  if (decayed.size() < 2)
    v.md += "- not judged (fewer than two cells with a readable decay): " + conv_what + "\n";
  else
    v.criterion(shrinks, conv_what);
  const bool fine = !v.opt.quick && js.size() == dxs.size() && js.back().at("decay").get<bool>();
  const std::string what = who(scheme) + ": heave period within " + num(kPeriodTol) +
                           " % and damping ratio within " + num(kZetaTol) +
                           " % of linear theory at dx 0.005 m";
  if (!fine) {
    v.md += "- not judged (quick runs; stated for dx = 0.005 m): " + what + "\n";
  } else {
    const json::Value& last = js[js.size() - 1];
    v.criterion(std::abs(last.at("period_error_pct").get<double>()) <= kPeriodTol &&
                    std::abs(last.at("zeta_error_pct").get<double>()) <= kZetaTol,
                what + " (" + pct(last.at("period_error_pct").get<double>()) + ", " +
                    pct(last.at("zeta_error_pct").get<double>()) + ")");
  }
  for (const json::Value& run : js)
    if (run.at("dx").get<double>() == 0.01 && run.at("decay").get<bool>())
      v.criterion(std::abs(run.at("equilibrium_error_mm").get<double>()) <= 0.02 * 1000 * T,
                  who(scheme) +
                      ": the heave decay's equilibrium within 2 % of the draft of Archimedes "
                      "(dx 0.01 m)");
}

// One debris run read: the block's path against the wall, the wall's force.
struct DebrisResult {
  double dx_move = kNaN, dz_move = kNaN, speed = kNaN, gap = kNaN, t_gap = kNaN, contact = 0;
  double wall_peak = kNaN;
  Series gap_series;
};

double wall_peak(const Run& r) {
  for (const json::Value& f : r.summary.at("forces"))
    if (f.at("body").get<std::string>() == "seawall") return f.at("Fx_peak").get<double>();
  return kNaN;
}

DebrisResult read_debris(const Run& r, double dx) {
  DebrisResult d;
  d.wall_peak = wall_peak(r);
  const Table b = read_csv(r.dir / "bodies.csv").where("body", "block");
  if (b.rows() == 0) return d;
  d.dx_move = d.dz_move = -kInf, d.speed = 0, d.gap = kInf;
  for (std::size_t i = 0; i < b.rows(); ++i) {
    d.dx_move = std::max(d.dx_move, b["x"][i] - b["x"][0]);
    d.dz_move = std::max(d.dz_move, b["z"][i] - b["z"][0]);
    d.speed = std::max(d.speed, std::hypot(b["u"][i], b["w"][i]));
    d.contact = std::max(d.contact, std::hypot(b["Cx"][i], b["Cz"][i]));
    // the block's reach towards the wall: its farthest rotated core corner plus r
    const double c = std::cos(b["angle"][i]), s = std::sin(b["angle"][i]);
    double reach = -kInf;
    for (double px : {-kBlockHalfB, kBlockHalfB})
      for (double pz : {-kBlockHalfH, kBlockHalfH}) reach = std::max(reach, px * c - pz * s);
    const double gap = kWallX - (b["x"][i] + reach + kR);
    d.gap_series.x.push_back(b["t"][i]);
    d.gap_series.y.push_back(1000 * gap);
    if (gap < d.gap) d.gap = gap, d.t_gap = b["t"][i];
  }
  d.gap_series.title = "dx " + num(dx) + " m";
  return d;
}

void debris_part(Validation& v, const std::string& scheme) {
  const std::vector<double> dxs = dx_ladder(v.opt);
  std::vector<Settings> given;
  for (double dx : dxs)
    for (const char* block : {"true", "false"})
      given.push_back({{"dx", num(dx)}, {"block", block}});
  const std::vector<Run> runs =
      v.run_variants("debris_seawall.lua", {{"frames", "false"}, {"scheme", scheme}}, given,
                     "bodies_debris" + tag(scheme));
  v.md += scheme == v.opt.schemes.front()
              ? text::debris_intro()
              : text::scheme_part("Debris: a floating block carried onto the seawall", scheme);
  Figure force{"Seawall force, H/d = 0.4, with and without the block, scheme " + scheme,
               "t [s]",
               "Fx [N/m]",
               {},
               "set key top left"};
  Figure gap{"The block's gap to the wall, scheme " + scheme,
             "t [s]",
             "gap [mm]",
             {},
             "set key bottom left"};
  std::vector<std::vector<std::string>> rows;
  json::Value js = json::Value::array();
  bool never_through = true;
  for (std::size_t k = 0; k < dxs.size(); ++k) {
    const Run& with = runs[2 * k];
    const Run& bare = runs[2 * k + 1];
    if (!with.ok || !bare.ok) {
      rows.push_back({num(dxs[k]), "-", "-", "-", "-", "-", "-", cost_text(with.ok ? bare : with)});
      never_through = false;
      continue;
    }
    const DebrisResult d = read_debris(with, dxs[k]);
    const double peak_bare = wall_peak(bare);
    for (const auto& [run, label] :
         {std::pair{&with, "with block"}, std::pair{&bare, "bare wall"}}) {
      const Table fw = read_csv(run->dir / "forces.csv").where("body", "seawall");
      force.series.push_back({"dx " + num(dxs[k]) + ", " + label, fw["t"], fw["Fx"],
                              std::string("lines lw 1.5") + (run == &bare ? " dt 2" : "")});
    }
    gap.series.push_back(d.gap_series);
    // touching is the body contact's spring overlap; passing is the block's core reaching the
    // wall's face (an overlap of the whole sphero-radius)
    never_through = never_through && d.gap > -kR && with.summary.at("leaks").get<double>() == 0;
    rows.push_back(
        {num(dxs[k]), num(1000 * d.dx_move, 3) + " / " + num(1000 * d.dz_move, 3), num(d.speed, 3),
         num(1000 * d.gap, 3) + " (" + num(d.gap / dxs[k], 2) + " dx) at " + num(d.t_gap, 3) + " s",
         num(d.contact, 3), num(d.wall_peak, 4) + " / " + num(peak_bare, 4),
         num(d.wall_peak / peak_bare, 3),
         cost_text(with) + "; bare " + num(bare.wall_s, 3) + " s"});
    js.push_back({{"dx", dxs[k]},
                  {"block_dx_max", d.dx_move},
                  {"block_dz_max", d.dz_move},
                  {"block_speed_max", d.speed},
                  {"closest_gap", d.gap},
                  {"t_closest_gap", d.t_gap},
                  {"block_contact_max", d.contact},
                  {"wall_peak_with_block", d.wall_peak},
                  {"wall_peak_bare", peak_bare},
                  {"leaks", with.summary.at("leaks").get<double>()},
                  {"wall_s", with.wall_s},
                  {"wall_s_bare", bare.wall_s}});
  }
  v.md += md_table(
      {"dx [m]", "block moved x / up [mm]", "fastest [m/s]", "closest approach to the wall",
       "block-wall contact [N/m]", "wall peak Fx with / without [N/m]", "ratio", "cost"},
      rows);
  v.md += "\n";
  v.md += text::debris_findings(js);
  v.md += v.figure(force, "bodies_debris_force" + tag(scheme) + ".png");
  v.md += v.figure(gap, "bodies_debris_gap" + tag(scheme) + ".png");
  v.results["bodies_debris" + tag(scheme)] = js;
  v.criterion(never_through,
              who(scheme) +
                  ": the block never passes the wall's face (its overlap with the "
                  "wall below the sphero-radius) and no water point leaks into a body, "
                  "every dx");
}

}  // namespace

void case_bodies(Validation& v) {
  v.md += text::bodies_intro();
  for (const std::string& scheme : v.opt.schemes) draft_part(v, scheme);
  for (const std::string& scheme : v.opt.schemes) heave_part(v, scheme);
  for (const std::string& scheme : v.opt.schemes) debris_part(v, scheme);
  // speed against error: the draft of the density-500 box, every scheme, dx and ppc
  Ladder l;
  l.name = "bodies";
  l.scene = "floating_box.lua";
  l.fixed = {{"L", "1.0"}, {"until_t", "1.5"}, {"every", "0.02"}, {"density", "500"}};
  l.quantity = "draft error of a box of density 500 [%]";
  l.reference = "Archimedes' draft (the error is the value itself)";
  l.reference_value = 0;
  l.relative = false;
  l.value = [](const Run& r) {
    const double T = box_draft(500);
    return 100 * (mean_draft(r, 1.5) - T) / T;
  };
  v.convergence(l);
}

}  // namespace flume::app
