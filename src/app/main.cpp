// The `flume` command line (CLI11, this translation unit only): run, info, study, validate,
// bench.
//
// Exit codes: 0 success, 2 bad input (scene, parameters, files), 3 numerical failure, 1 anything
// else. Messages go to stderr; results (info, tables) to stdout.
#include <CLI/CLI.hpp>

#include <malloc.h>

#include <csignal>
#include <cstdio>
#include <exception>
#include <string>
#include <vector>

#include "app/commands.hpp"
#include "app/run.hpp"
#include "core/build_id.hpp"
#include "core/error.hpp"
#include "core/log.hpp"

namespace {

// "--set name=value" -> (name, value); a malformed pair is bad input.
std::pair<std::string, std::string> split_set(const std::string& s) {
  const auto eq = s.find('=');
  if (eq == std::string::npos || eq == 0)
    throw flume::InputError("--set: expected name=value, got \"" + s + "\"");
  return {s.substr(0, eq), s.substr(eq + 1)};
}

void add_scene_options(CLI::App* cmd, flume::app::RunOptions& o, std::vector<std::string>& sets,
                       bool required = true) {
  CLI::Option* scene = cmd->add_option("scene", o.scene, "scene file (Lua)");
  if (required) scene->required();
  cmd->add_option("--set", sets, "override a scene parameter: --set name=value (repeatable)");
}

// --test-signal STEP:kill|term|int (internal): the restart tests' kill at a chosen step.
void set_test_signal(const std::string& s, flume::app::RunOptions& o) {
  const auto colon = s.find(':');
  const std::string sig = colon == std::string::npos ? "" : s.substr(colon + 1);
  o.signal = sig == "kill" ? SIGKILL : sig == "term" ? SIGTERM : sig == "int" ? SIGINT : 0;
  try {
    o.signal_at_step = std::stoll(s.substr(0, colon));
  } catch (const std::exception&) {
    o.signal = 0;
  }
  if (o.signal == 0 || o.signal_at_step <= 0)
    throw flume::InputError("--test-signal: expected STEP:kill|term|int, got \"" + s + "\"");
}

// `flume run`: the options, then what they mean for RunOptions once parsed.
struct RunCommand {
  flume::app::RunOptions opt;
  std::vector<std::string> sets;
  bool frames = false, no_frames = false;
  double until = 0;
  double checkpoint_every = 600;
  long long checkpoint_steps = 0;
  std::string test_signal;  // internal, for the restart tests: STEP:kill|term|int
  CLI::App* cmd = nullptr;

  explicit RunCommand(CLI::App& app) {
    cmd = app.add_subcommand("run", "run a scene: CSV series, summary.json, frames");
    add_scene_options(cmd, opt, sets, false);  // --resume DIR needs none
    cmd->add_option("--out", opt.out, "run folder (default out/<scene name>)");
    cmd->add_option("--threads", opt.threads, "OpenMP threads (default: all cores)")
        ->check(CLI::Range(1, 1024));
    cmd->add_flag("--profile", opt.profile, "print the time spent in each phase of the step");
    cmd->add_flag("--frames", frames, "write PNG frames (overrides output.frames)");
    cmd->add_flag("--no-frames", no_frames, "write no frames (overrides output.frames)");
    cmd->add_flag("--video", opt.video, "encode frames.mp4 from the frames (needs ffmpeg)");
    cmd->add_option("--until", until, "end time [s] (overrides output.until_t)");
    cmd->add_flag("-q,--quiet", opt.quiet, "no progress line");
    cmd->add_option("--checkpoint-every", checkpoint_every,
                    "write a restart file into <out>/checkpoint/ every this many seconds of wall "
                    "time, and on SIGTERM/SIGINT (0: never)")
        ->capture_default_str()
        ->check(CLI::NonNegativeNumber);
    cmd->add_option("--checkpoint-steps", checkpoint_steps,
                    "also write one every this many steps (0: never)")
        ->check(CLI::NonNegativeNumber);
    cmd->add_option("--resume", opt.resume,
                    "continue the run in this folder from its newest whole checkpoint");
    cmd->add_option("--test-signal", test_signal, "")->group("");
  }

  int execute() {
    for (const auto& s : sets) opt.overrides.push_back(split_set(s));
    if (frames && no_frames) throw flume::InputError("--frames and --no-frames: choose one");
    if (frames) opt.frames = true;
    if (no_frames) opt.frames = false;
    if (cmd->count("--until")) opt.until = until;
    if (opt.quiet) flume::set_log_level(flume::LogLevel::warn);
    if (!test_signal.empty()) set_test_signal(test_signal, opt);
    if (cmd->count("--checkpoint-every")) opt.checkpoint_every = checkpoint_every;
    if (cmd->count("--checkpoint-steps")) opt.checkpoint_steps = checkpoint_steps;
    return flume::app::run(opt).exit_code;
  }
};

struct InfoCommand {
  flume::app::RunOptions opt;
  std::vector<std::string> sets;
  CLI::App* cmd = nullptr;

  explicit InfoCommand(CLI::App& app) {
    cmd = app.add_subcommand("info", "show the resolved scene, its cost and memory");
    add_scene_options(cmd, opt, sets);
  }

  int execute() {
    for (const auto& s : sets) opt.overrides.push_back(split_set(s));
    flume::app::info(opt);
    return 0;
  }
};

struct StudyCommand {
  flume::app::StudyOptions opt;
  CLI::App* cmd = nullptr;

  explicit StudyCommand(CLI::App& app) {
    cmd = app.add_subcommand(
        "study", "run a study file's variants of a scene, each in its own process: study.csv");
    cmd->add_option("study", opt.file, "study file (Lua)")->required();
    cmd->add_option("--out", opt.out, "study folder (default out/<study name>)");
    cmd->add_option("-j,--jobs", opt.jobs, "variants run at once (default 1)")
        ->check(CLI::Range(1, 1024));
    cmd->add_option("--threads", opt.threads,
                    "OpenMP threads in all, split over the -j variants (default: all cores)")
        ->check(CLI::Range(1, 1024));
    cmd->add_option("--shard", opt.shard,
                    "I/N: run every N-th variant from the I-th (results in "
                    "study-shard-I-of-N.csv; --gather joins them)");
    cmd->add_flag("--list", opt.list,
                  "print one `flume run` command line per variant, run nothing");
    cmd->add_flag("--gather", opt.gather,
                  "write study.csv from the variants' folders (filled by shards), run nothing");
    cmd->add_flag("--frames", opt.frames, "every variant writes its PNG frames");
    cmd->add_flag("--video", opt.video, "every variant writes frames and frames.mp4");
    cmd->add_option("--plot", opt.plots,
                    "y=KEY,x=PARAM: plot a result against a parameter (repeatable; replaces the "
                    "study's plot)");
    cmd->add_flag("-q,--quiet", opt.quiet, "no progress line");
  }

  int execute() {
    if (opt.list && opt.gather) throw flume::InputError("--list and --gather: choose one");
    return flume::app::study(opt);
  }
};

struct ValidateCommand {
  flume::app::ValidateOptions opt;
  CLI::App* cmd = nullptr;

  explicit ValidateCommand(CLI::App& app) {
    cmd = app.add_subcommand("validate",
                             "run the validation cases, write validation.md with figures");
    cmd->add_option("cases", opt.cases, "cases to run (default: all; see --list)");
    cmd->add_flag("--quick", opt.quick, "coarse versions (a few minutes)");
    cmd->add_option("--paddle", opt.paddle,
                    "piston theory for the wave cases: goring (the paper's, default), kdv, third "
                    "or exact")
        ->check(CLI::IsMember({"goring", "kdv", "third", "exact"}));
    cmd->add_option("--schemes", opt.schemes,
                    "schemes to run each case with, side by side (default paper,projection)")
        ->delimiter(',')
        ->check(CLI::IsMember({"paper", "apic", "projection"}));
    cmd->add_option("--precisions", opt.precisions,
                    "the precisions of the convergence ladders whose scene takes one (run-up, "
                    "impact, dam break, flat flume), side by side (default f64; f64,f32 adds "
                    "single-precision rungs)")
        ->delimiter(',')
        ->check(CLI::IsMember({"f64", "f32"}));
    cmd->add_flag("--fine", opt.fine,
                  "add the finest resolution (flat flume and run-up sweep at dx = 0.005: about "
                  "three hours; the beach's sweep at dx = 0.005 and its ladder to 0.0025: about "
                  "an hour under projection)");
    cmd->add_option("--out", opt.out,
                    "run folder: every run in runs/ below it, reused by a rerun; the report "
                    "too unless --report (default out/validate)");
    cmd->add_option("--report", opt.report,
                    "where validation.md, validate.json and the figures go (default: --out)");
    cmd->add_flag_function(
        "--no-ladders", [this](std::int64_t) { opt.ladders = false; },
        "leave out each case's convergence ladder (speed against error)");
    cmd->add_option("--threads", opt.threads, "OpenMP threads")->check(CLI::Range(1, 1024));
    cmd->add_option("--scenes", opt.scenes, "scene folder (default: the source tree's scenes/)");
    cmd->add_option("--refs", opt.refs, "reference data folder (default: tests/data/reference)");
    cmd->add_flag("--list", opt.list, "list the cases and exit");
  }

  int execute() { return flume::app::validate(opt); }
};

struct BenchCommand {
  flume::app::BenchOptions opt;
  CLI::App* cmd = nullptr;

  explicit BenchCommand(CLI::App& app) {
    cmd = app.add_subcommand("bench", "time the solver: point-steps/s and memory");
    cmd->add_option("--points", opt.points, "points in the dam-break column (default 160000)");
    cmd->add_option("--steps", opt.steps, "steps per case (default 200)");
    cmd->add_option("--threads", opt.threads, "OpenMP threads (default 2)")
        ->check(CLI::Range(1, 1024));
    cmd->add_option("--out", opt.out, "write bench.json and bench.csv here");
    cmd->add_option("--schemes", opt.schemes,
                    "scheme/precision cases, e.g. paper/f64 apic/f32; +tall (paper/f64+tall) runs "
                    "the column in a flume twice as tall");
    cmd->add_option("--case", opt.child_case, "")->group("");  // internal: one case, in-process
  }

  int execute() { return flume::app::bench(opt); }
};

}  // namespace

int main(int argc, char** argv) {
  // llvmpipe frees and re-faults its per-frame buffers unless glibc keeps them (measured: 100k-
  // point frames 2.5-3x faster with these settings)
  mallopt(M_TRIM_THRESHOLD, 512 << 20);
  mallopt(M_TOP_PAD, 64 << 20);

  CLI::App app{"flume: a numerical wave flume (MPM water coupled to spheropolygon DEM bodies)"};
  app.set_version_flag("--version",
                       std::string("flume ") + FLUME_VERSION + " (build " + flume::kBuildId + ")");
  app.require_subcommand(1);
  RunCommand run(app);
  InfoCommand info(app);
  StudyCommand study(app);
  ValidateCommand validate(app);
  BenchCommand bench(app);

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : 2;
  }

  try {
    if (*run.cmd) return run.execute();
    if (*info.cmd) return info.execute();
    if (*study.cmd) return study.execute();
    if (*validate.cmd) return validate.execute();
    if (*bench.cmd) return bench.execute();
  } catch (const flume::Error& e) {
    std::fprintf(stderr, "flume: %s\n", e.what());
    return int(e.code());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "flume: %s\n", e.what());
    return 1;
  }
  return 0;
}
