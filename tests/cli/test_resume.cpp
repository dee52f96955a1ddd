// Checkpoints and `flume run --resume`: a run killed (SIGKILL) or stopped (SIGTERM) at
// pseudo-random steps and resumed gives byte-identical series and frames to a run that was never
// stopped; a damaged newest checkpoint falls back to the one before; a checkpoint of another
// scene, parameters or end time is refused naming the difference.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "cli/helpers.hpp"
#include "core/json.hpp"

using namespace flume::cli_test;
namespace json = flume::json;

namespace {

// A dam break against a wall (test_determinism.cpp's splash; the contact guard acts at the wall)
// with small frames: 500 points,
// about 1700 steps, 41 output times, every series the issue names and frames, under a second.
const char* kSplash = R"(-- dam break against a wall
local scheme = param("scheme", "apic")
local top = param("top", 0.4)
flume  { length = 0.6, height = 0.4, dx = 0.02 }
water  { box = { 0, 0, 0.2, 0.25 } }
wall   { x = 0.35, top = top, name = "wall" }
gauge  { x = 0.3, name = "G1" }
force  { body = "wall" }
runup  { body = "wall" }
overtopping { body = "wall" }
probe  { x = 0.3, z = { 0.02, 0.06 }, name = "V1" }
output { until_t = param("until", 0.4), every = 0.01, frames = true }
render { size = { 160, 96 } }
solver { scheme = scheme }
)";

const std::vector<std::string> kSeries = {"gauges.csv", "probes.csv", "forces.csv", "runup.csv",
                                          "overtopping.csv"};

RunWith passive() {
  RunWith with;
  with.env = {"OMP_WAIT_POLICY=PASSIVE"};
  return with;
}

std::vector<std::string> splash_args(const std::string& out, const std::string& scheme) {
  // the projection scheme takes about 20 times fewer steps
  const std::string every = scheme == "projection" ? "15" : "150";
  return {"run",       "splash.lua", "--set", "scheme=" + scheme,   "--out", out,
          "--threads", "1",          "-q",    "--checkpoint-steps", every};
}

// Every series and every frame of `dir` equals the reference run's, byte for byte.
void check_identical(const fs::path& ref, const fs::path& dir) {
  for (const std::string& name : kSeries) {
    CAPTURE(name);
    const std::string a = read_file(ref / name);
    REQUIRE(a.size() > 100);
    CHECK(a == read_file(dir / name));
  }
  const std::vector<std::string> frames = files_below(ref / "frames");
  REQUIRE(frames.size() == 41);
  CHECK(files_below(dir / "frames") == frames);
  for (const std::string& f : frames) {
    CAPTURE(f);
    CHECK(read_file(ref / "frames" / f) == read_file(dir / "frames" / f));
  }
}

json::Value summary(const fs::path& dir) {
  return read_json(dir / "summary.json");
}

// Runs the reference, returns its number of steps.
long long reference(const TempDir& tmp, const std::string& scheme) {
  std::vector<std::string> args = splash_args("ref_" + scheme, scheme);
  const Run r = run_flume(args, tmp.path(), passive());
  CAPTURE(describe(r));
  REQUIRE(r.exit_code == 0);
  // a finished run leaves no restart files
  CHECK_FALSE(fs::exists(tmp / ("ref_" + scheme) / "checkpoint"));
  return (long long)summary(tmp / ("ref_" + scheme)).at("steps").get<double>();
}

// Stops a run with `sig` ("kill" or "term") at `step`, checks how it ended, resumes it.
void stop_and_resume(const TempDir& tmp, const std::string& out, const std::string& scheme,
                     long long step, const std::string& sig) {
  std::vector<std::string> args = splash_args(out, scheme);
  args.push_back("--test-signal");
  args.push_back(std::to_string(step) + ":" + sig);
  const Run k = run_flume(args, tmp.path(), passive());
  CAPTURE(describe(k));
  if (sig == "kill") {
    CHECK(k.signal == SIGKILL);
  } else {
    // caught: a last checkpoint at the step it stopped, then exit 1 as any interrupted run
    CHECK(k.signal == 0);
    CHECK(k.exit_code == 1);
    CHECK(summary(tmp / out).at("status").get<std::string>() == "interrupted");
    char name[32];
    std::snprintf(name, sizeof name, "%012lld.ckpt", step);
    CHECK(fs::exists(tmp / out / "checkpoint" / name));
  }
  const Run r = run_flume({"run", "--resume", out, "-q"}, tmp.path(), passive());
  CAPTURE(describe(r));
  REQUIRE(r.exit_code == 0);
}

}  // namespace

TEST_CASE("the projection scheme resumes byte for byte (its pressure warm starts are saved)") {
  TempDir tmp;
  write_file(tmp / "splash.lua", kSplash);
  const long long steps = reference(tmp, "projection");
  REQUIRE(steps > 40);
  std::mt19937 rng(16);
  std::uniform_int_distribution<long long> at(16, steps - 1);
  for (int k = 0; k < 2; ++k) {
    const long long step = at(rng);
    const std::string sig = k % 2 == 0 ? "kill" : "term";
    CAPTURE(step);
    CAPTURE(sig);
    const std::string out = "projection_" + std::to_string(k);
    stop_and_resume(tmp, out, "projection", step, sig);
    check_identical(tmp / "ref_projection", tmp / out);
  }
}

TEST_CASE(
    "runs killed or stopped at random steps and resumed match an unbroken run byte for byte") {
  TempDir tmp;
  // the wall low enough for the splash to overtop it
  std::string low = kSplash;
  low.replace(low.find("param(\"top\", 0.4)"), 17, "param(\"top\", 0.15)");
  write_file(tmp / "splash.lua", low);
  std::mt19937 rng(15);  // fixed seed: the same kill points every time
  for (const std::string scheme : {"apic", "paper"}) {
    CAPTURE(scheme);
    const long long steps = reference(tmp, scheme);
    REQUIRE(steps > 500);
    const fs::path ref = tmp / ("ref_" + scheme);
    // after the first checkpoint (step 150): a run killed before it has none to resume from
    std::uniform_int_distribution<long long> at(151, steps - 1);
    const int kills = scheme == "apic" ? 4 : 2;
    for (int k = 0; k < 2 * kills; ++k) {
      const long long step = at(rng);
      const std::string sig = k % 2 == 0 ? "kill" : "term";
      CAPTURE(step);
      CAPTURE(sig);
      const std::string out = scheme + "_" + std::to_string(k);
      stop_and_resume(tmp, out, scheme, step, sig);
      check_identical(ref, tmp / out);
      // summary.json counts the whole run
      const json::Value s = summary(tmp / out), s0 = summary(ref);
      CHECK(s.at("status").get<std::string>() == "ok");
      CHECK(s.at("steps").get<double>() == s0.at("steps").get<double>());
      CHECK(s.at("frames").get<double>() == s0.at("frames").get<double>());
      CHECK(s.at("leaks").get<double>() == s0.at("leaks").get<double>());
      CHECK(s.at("max_speed").get<double>() == s0.at("max_speed").get<double>());
      CHECK(s.at("resumes").get<double>() == 1);
      CHECK(json::dump(s.at("forces")) == json::dump(s0.at("forces")));
      CHECK(json::dump(s.at("runup")) == json::dump(s0.at("runup")));
    }
  }
  // killed twice, resumed twice
  const long long steps = (long long)summary(tmp / "ref_apic").at("steps").get<double>();
  std::vector<std::string> args = splash_args("twice", "apic");
  args.insert(args.end(), {"--test-signal", std::to_string(steps / 3) + ":kill"});
  CHECK(run_flume(args, tmp.path(), passive()).signal == SIGKILL);
  const Run r1 = run_flume(
      {"run", "--resume", "twice", "-q", "--test-signal", std::to_string(2 * steps / 3) + ":kill"},
      tmp.path(), passive());
  CHECK(r1.signal == SIGKILL);
  const Run r2 = run_flume({"run", "--resume", "twice", "-q"}, tmp.path(), passive());
  CAPTURE(describe(r2));
  REQUIRE(r2.exit_code == 0);
  check_identical(tmp / "ref_apic", tmp / "twice");
  CHECK(summary(tmp / "twice").at("resumes").get<double>() == 2);
}

TEST_CASE("a run-up peak between output times, before the checkpoint, survives the resume") {
  // the probes sense the run-up after every step and keep the highest in their checkpoint
  // section; a checkpoint taken after the peak but before the output time that would report it
  // must carry it, or the resumed run reports a lower run-up
  TempDir tmp;
  write_file(tmp / "splash.lua", kSplash);
  reference(tmp, "paper");
  const double t_peak =
      summary(tmp / "ref_paper").at("runup").at(0).at("t_runup_max").get<double>();
  const double every = 0.01;  // the scene's output.every [s]
  const double phase = t_peak / every - std::floor(t_peak / every);
  CAPTURE(t_peak);
  REQUIRE(phase > 0.01);  // not at an output time: only the per-step sensing sees it
  REQUIRE(phase < 0.99);
  // the same run ended at the output time after the peak, so that the peak falls in its last
  // output interval; one checkpoint 5 steps before its end, killed 2 steps before it
  const std::string until = "until=" + std::to_string(every * std::ceil(t_peak / every));
  std::vector<std::string> ref = {"run",   "splash.lua", "--set", "scheme=paper", "--set", until,
                                  "--out", "ref_end",    "-q",    "--threads",    "1"};
  REQUIRE(run_flume(ref, tmp.path(), passive()).exit_code == 0);
  CHECK(json::dump(summary(tmp / "ref_end").at("runup")) ==
        json::dump(summary(tmp / "ref_paper").at("runup")));
  const long long steps = (long long)summary(tmp / "ref_end").at("steps").get<double>();
  std::vector<std::string> args = {"run",   "splash.lua", "--set", "scheme=paper",
                                   "--set", until,        "--out", "run"};
  args.insert(args.end(),
              {"-q", "--threads", "1", "--checkpoint-steps", std::to_string(steps - 5)});
  args.insert(args.end(), {"--test-signal", std::to_string(steps - 2) + ":kill"});
  REQUIRE(run_flume(args, tmp.path(), passive()).signal == SIGKILL);
  const Run r = run_flume({"run", "--resume", "run"}, tmp.path(), passive());
  CAPTURE(describe(r));
  REQUIRE(r.exit_code == 0);
  const std::size_t at = r.err.find("resumed at t = ");
  REQUIRE(at != std::string::npos);
  const double t_ck = std::stod(r.err.substr(at + 15));
  CAPTURE(t_ck);
  // after the peak, before the output time that follows it
  REQUIRE(t_ck > t_peak);
  REQUIRE(t_ck < every * std::ceil(t_peak / every));
  CHECK(json::dump(summary(tmp / "run").at("runup")) ==
        json::dump(summary(tmp / "ref_end").at("runup")));
  CHECK(read_file(tmp / "run" / "runup.csv") == read_file(tmp / "ref_end" / "runup.csv"));
}

TEST_CASE("a damaged newest checkpoint is refused and the one before it resumes the run") {
  TempDir tmp;
  write_file(tmp / "splash.lua", kSplash);
  reference(tmp, "apic");
  std::vector<std::string> args = splash_args("run", "apic");
  args.insert(args.end(), {"--test-signal", "920:kill"});
  REQUIRE(run_flume(args, tmp.path(), passive()).signal == SIGKILL);
  std::vector<std::string> files = files_below(tmp / "run" / "checkpoint");
  REQUIRE(files.size() == 2);  // the newest and the one before it
  CHECK(files[1] == "000000000900.ckpt");
  // one flipped byte in the middle of the newest
  const fs::path newest = tmp / "run" / "checkpoint" / files[1];
  std::string bytes = read_file(newest);
  bytes[bytes.size() / 2] ^= 0x10;
  write_file(newest, bytes);
  const Run r = run_flume({"run", "--resume", "run", "-q"}, tmp.path(), passive());
  CAPTURE(describe(r));
  REQUIRE(r.exit_code == 0);
  CHECK(contains(r.err, "damaged"));
  CHECK(contains(r.err, files[1]));
  check_identical(tmp / "ref_apic", tmp / "run");

  // both truncated: nothing to resume from, said as bad input
  REQUIRE(run_flume(args, tmp.path(), passive()).signal == SIGKILL);
  for (const std::string& f : files_below(tmp / "run" / "checkpoint")) {
    const fs::path p = tmp / "run" / "checkpoint" / f;
    const std::string b = read_file(p);
    write_file(p, b.substr(0, b.size() - 100));
  }
  const Run t = run_flume({"run", "--resume", "run", "-q"}, tmp.path(), passive());
  CAPTURE(describe(t));
  CHECK(t.exit_code == 2);
  CHECK(contains(t.err, "no whole checkpoint"));
  CHECK(contains(t.err, "truncated"));
}

TEST_CASE(
    "a checkpoint of another scene, parameters or end time is refused naming the difference") {
  TempDir tmp;
  write_file(tmp / "splash.lua", kSplash);
  std::vector<std::string> args = splash_args("run", "apic");
  args.insert(args.end(), {"--test-signal", "400:kill"});
  REQUIRE(run_flume(args, tmp.path(), passive()).signal == SIGKILL);
  const std::string before = read_file(tmp / "run" / "gauges.csv");
  check_bad_input({"run", "splash.lua", "--resume", "run", "--set", "scheme=paper"}, tmp.path(),
                  "scheme: apic (quadratic + apic, f64) in the checkpoint, paper");
  check_bad_input({"run", "--resume", "run", "--until", "0.3"}, tmp.path(), "end time");
  write_file(tmp / "other.lua", std::string(kSplash) + "-- edited\n");
  check_bad_input({"run", "other.lua", "--resume", "run"}, tmp.path(), "scene");
  check_bad_input({"run", "--resume", "run", "--out", "elsewhere"}, tmp.path(), "--resume");
  check_bad_input({"run", "--resume", "nowhere"}, tmp.path(), "no whole checkpoint");
  // a refused resume touches nothing
  CHECK(read_file(tmp / "run" / "gauges.csv") == before);
  // a fresh run into the folder forgets the old run's checkpoints: killed before its first,
  // it has none to resume from
  std::vector<std::string> fresh = splash_args("run", "apic");
  fresh.insert(fresh.end(), {"--test-signal", "10:kill"});
  REQUIRE(run_flume(fresh, tmp.path(), passive()).signal == SIGKILL);
  check_bad_input({"run", "--resume", "run"}, tmp.path(), "no whole checkpoint");
  // the run's own scene file may change after the start: the copy in the run folder resumes it
  REQUIRE(run_flume(args, tmp.path(), passive()).signal == SIGKILL);
  write_file(tmp / "splash.lua", "-- rewritten\n");
  const Run r = run_flume({"run", "--resume", "run", "-q"}, tmp.path(), passive());
  CAPTURE(describe(r));
  CHECK(r.exit_code == 0);
}

TEST_CASE("a breaking sensor's crest track and onset survive a kill and resume") {
  // scenes/beach.lua coarse (dx 0.02 m, the coarsest at which it breaks): the crest's celerity is a
  // fit over the rows of the last 0.2 s, so the resumed run must carry those rows to report the
  // same series and the same onset
  TempDir tmp;
  const std::string scene = (source_dir() / "scenes" / "beach.lua").string();
  auto args = [&](const std::string& out) {
    return std::vector<std::string>{
        "run",       scene, "--set", "scheme=projection",  "--set", "dx=0.02", "--out", out,
        "--threads", "1",   "-q",    "--checkpoint-steps", "20"};
  };
  const Run ref = run_flume(args("ref"), tmp.path(), passive());
  CAPTURE(describe(ref));
  REQUIRE(ref.exit_code == 0);
  const json::Value b = summary(tmp / "ref").at("breaking").at(0);
  REQUIRE(b.at("broke").get<bool>());
  const double t_b = b.at("t").get<double>();
  const long long steps = (long long)summary(tmp / "ref").at("steps").get<double>();
  // killed a little before the onset: within the celerity's window of it
  const long long step =
      (long long)(steps * (t_b - 0.1) / summary(tmp / "ref").at("t").get<double>());
  CAPTURE(step);
  std::vector<std::string> k = args("run");
  k.insert(k.end(), {"--test-signal", std::to_string(step) + ":kill"});
  REQUIRE(run_flume(k, tmp.path(), passive()).signal == SIGKILL);
  const Run r = run_flume({"run", "--resume", "run", "-q"}, tmp.path(), passive());
  CAPTURE(describe(r));
  REQUIRE(r.exit_code == 0);
  CHECK(read_file(tmp / "run" / "breaking.csv") == read_file(tmp / "ref" / "breaking.csv"));
  CHECK(json::dump(summary(tmp / "run").at("breaking")) ==
        json::dump(summary(tmp / "ref").at("breaking")));
}
