// Breaking (breaking{}, probe/breaking.hpp) on scenes/beach.lua: a solitary wave of H/d = 0.3 on
// Synolakis' 1:19.85 beach (slope parameter S0 = 0.14, plunging) breaks between the toe and the
// still shoreline, its crest's water catching the crest; the same wave on a 1:2.75 slope
// (S0 = 1.0) runs up and reflects, and no breaking is reported; a slope the scene does not have
// is a located error.
#include <doctest/doctest.h>

#include <cmath>
#include <string>
#include <vector>

#include "cli/helpers.hpp"
#include "core/json.hpp"

using namespace flume::cli_test;
namespace json = flume::json;

namespace {

// scenes/beach.lua: still depth 0.2 m, the toe where the wave starts its climb
constexpr double kDepth = 0.2;  // [m]

json::Value breaking_of(const fs::path& run) {
  const json::Value s = read_json(run / "summary.json");
  REQUIRE(s.contains("breaking"));
  REQUIRE(s["breaking"].size() == 1);
  return s["breaking"][0];
}

}  // namespace

TEST_CASE("breaking: a plunging solitary wave breaks before the shore, a reflected one does not") {
  TempDir tmp;
  const std::string scene = (source_dir() / "scenes" / "beach.lua").string();
  // projection at dx = 0.02 m: a few seconds a run
  const std::vector<std::string> common = {
      "--set", "scheme=projection", "--set", "eps=0.3", "--threads", "1", "-q"};
  auto run = [&](const std::string& out, const std::vector<std::string>& extra) {
    std::vector<std::string> args = {"run", scene, "--out", out};
    args.insert(args.end(), common.begin(), common.end());
    args.insert(args.end(), extra.begin(), extra.end());
    const Run r = run_flume(args, tmp.path());
    CAPTURE(describe(r));
    REQUIRE(r.exit_code == 0);
  };

  SUBCASE("1:19.85, S0 = 0.14: plunging") {
    run("gentle", {});
    const json::Value b = breaking_of(tmp / "gentle");
    const double cot = 19.85, s0 = 1.521 / cot / std::sqrt(0.3);
    CHECK(b["S0"].get<double>() == doctest::Approx(s0));
    CHECK(b["type_S0"] == "plunging");
    REQUIRE(b["broke"] == true);
    const double t = b["t"], x = b["x"], h = b["depth"], H = b["height"];
    const double u = b["u_crest"], c = b["celerity"];
    MESSAGE("breaks at t = " << t << " s, x = " << x << " m, h_b = " << h << " m, H_b = " << H
                             << " m (H_b/h_b " << H / h << "), u_crest " << u << " m/s, c " << c
                             << " m/s");
    // on the slope, seaward of the still shoreline, in shallow water
    CHECK(h > 0);
    CHECK(h < 0.5 * kDepth);
    // the criterion that made it: the crest's water at the crest's speed
    CHECK(u >= c);
    CHECK(c > 0.5 * std::sqrt(9.81 * (h + H)));
    // the shoaled crest is at least as high as it was (0.06 m) to within the surface's jitter
    CHECK(H > 0.9 * 0.3 * kDepth);

    // the series: one row per output, the crest moving shoreward at about the wave's speed
    const Csv csv = read_csv(tmp / "gentle" / "breaking.csv");
    REQUIRE(csv.header ==
            std::vector<std::string>{"t", "slope", "x", "eta", "depth", "celerity", "u_crest"});
    const std::vector<double> ts = csv.column("t"), xs = csv.column("x"),
                              us = csv.column("u_crest"), cs = csv.column("celerity");
    REQUIRE(ts.size() > 100);
    // on the flat, the exact wave's crest speed sqrt(g (d + H)) = 1.59 m/s and its crest water
    // about a quarter of it, far from breaking; from 0.3 s, when the fit's 0.2 s window is full
    // and the placed wave has settled
    int flat = 0;
    for (std::size_t i = 0; i < ts.size() && ts[i] < 0.8; ++i)
      if (ts[i] >= 0.3) {
        ++flat;
        CHECK(cs[i] == doctest::Approx(1.59).epsilon(0.15));
        CHECK(us[i] < 0.4 * cs[i]);
      }
    CHECK(flat > 20);
    // before the onset the crest's water never caught it
    for (std::size_t i = 0; i < ts.size() && ts[i] < t - 1e-9; ++i)
      if (cs[i] > 0.5 * std::sqrt(9.81 * kDepth)) CHECK(us[i] < cs[i]);
  }

  SUBCASE("1:2.75, S0 = 1.0: no breaking") {
    run("steep", {"--set", "cot=2.75"});
    const json::Value b = breaking_of(tmp / "steep");
    CHECK(b["type_S0"] == "none");
    CHECK(b["broke"] == false);
    CHECK_FALSE(b.contains("t"));
  }
}

TEST_CASE("breaking{}: a slope the scene does not have, or an empty range, is a located error") {
  TempDir tmp;
  const std::string base =
      "flume { length = 3, height = 0.5, dx = 0.05 }\n"
      "water { depth = 0.2 }\n"
      "slope { x0 = 1, gradient = 0.1, name = \"beach\" }\n";
  write_file(tmp / "noslope.lua",
             base + "breaking { slope = \"reef\" }\noutput { until_t = 0.1 }\n");
  Run r = run_flume({"run", "noslope.lua", "--out", "o", "-q"}, tmp.path());
  CHECK(r.exit_code == 2);
  CHECK(contains(r.err, "noslope.lua:4"));
  CHECK(contains(r.err, "breaking.slope"));
  CHECK(contains(r.err, "beach"));
  write_file(tmp / "range.lua",
             base + "breaking { slope = \"beach\", from = 2, to = 1 }\noutput { until_t = 0.1 }\n");
  r = run_flume({"run", "range.lua", "--out", "o", "-q"}, tmp.path());
  CHECK(r.exit_code == 2);
  CHECK(contains(r.err, "range.lua:4"));
  CHECK(contains(r.err, "breaking.to"));
  write_file(tmp / "twice.lua",
             base +
                 "breaking { slope = \"beach\" }\nbreaking { slope = \"beach\" }\n"
                 "output { until_t = 0.1 }\n");
  r = run_flume({"run", "twice.lua", "--out", "o", "-q"}, tmp.path());
  CHECK(r.exit_code == 2);
  CHECK(contains(r.err, "twice.lua:5"));
  CHECK(contains(r.err, "one breaking{} per slope"));
}

TEST_CASE("a study's rows hold each variant's breaking point") {
  // at dx 0.02 m: at 0.04 m (5 cells in the depth, the breaking depth a cell) the H/d = 0.3
  // wave's crest water no longer catches up with the crest once the water's surface on the
  // beach reads level to the shoreline
  TempDir tmp;
  write_file(tmp / "heights.lua", "study {\n  scene = \"" +
                                      (source_dir() / "scenes" / "beach.lua").string() +
                                      "\",\n  vary = { eps = {0.3, 0.5} },\n"
                                      "  set = { scheme = \"projection\", dx = 0.02 },\n}\n");
  const Run r =
      run_flume({"study", "heights.lua", "--out", "s", "-j", "1", "--threads", "1"}, tmp.path());
  CAPTURE(describe(r));
  REQUIRE(r.exit_code == 0);
  // study.json: the rows of study.csv (whose scheme column quotes a comma)
  const json::Value rows = read_json(tmp / "s" / "study.json").at("variants");
  REQUIRE(rows.size() == 2);
  std::vector<double> x, s0;
  for (const json::Value& row : rows) {
    CHECK(row.at("breaking.beach.broke") == true);
    CHECK(row.at("breaking.beach.type_S0") == "plunging");
    x.push_back(row.at("breaking.beach.x").get<double>());
    s0.push_back(row.at("breaking.beach.S0").get<double>());
  }
  REQUIRE(x.size() == 2);
  // the higher wave breaks farther from the shore (in deeper water), and S0 falls with H/d
  CHECK(x[1] < x[0]);
  CHECK(s0[0] == doctest::Approx(1.521 / 19.85 / std::sqrt(0.3)));
  CHECK(s0[1] < s0[0]);
}
