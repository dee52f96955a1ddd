// `flume validate` and `flume bench` (their argument parsing is in main.cpp).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace flume::app {

struct ValidateOptions {
  std::vector<std::string> cases;  // empty: all
  bool quick = false;              // coarse versions
  bool fine = false;               // add the finest resolution where a case has a ladder
  std::string paddle = "goring";   // piston theory of the wave cases: goring, kdv or third
  // the schemes each case runs, side by side (paper first where given: its results keep the
  // plain keys of validate.json, another scheme's carry its name)
  std::vector<std::string> schemes = {"paper", "projection"};
  // the floating-point precisions of each ladder whose scene takes `precision` (a rung each;
  // f64 keeps the plain scheme's name, f32 runs are "<scheme>/f32")
  std::vector<std::string> precisions = {"f64"};
  std::filesystem::path scenes;  // scene folder (default: the source tree's scenes/)
  std::filesystem::path refs;    // reference data (default: tests/data/reference)
  std::filesystem::path out;     // run folder: runs/ below it (default out/validate)
  std::filesystem::path report;  // validation.md, validate.json and figures (default: out)
  bool ladders = true;           // each case's convergence ladder (speed against error)
  int threads = 0;
  bool list = false;
};

// Runs the validation cases (src/app/validate/) and writes validation.md with plots and
// validate.json; returns the exit code: 0 when every run finished and every judged criterion
// held, 1 otherwise (the report says which).
int validate(const ValidateOptions& options);

struct BenchOptions {
  long points = 160000;  // dam-break column size
  int steps = 200;       // timed steps per case
  int threads = 2;
  std::filesystem::path out;
  std::vector<std::string> schemes;  // "paper/f64", "apic/f32", ... (default: all four)
  std::string child_case;            // internal: run one case in this process
};

int bench(const BenchOptions& options);

}  // namespace flume::app

namespace flume::app {

struct StudyOptions {
  std::filesystem::path file;  // the study file
  std::filesystem::path out;   // study folder (default out/<study name>)
  int jobs = 1;                // variants at once
  int threads = 0;             // OpenMP threads in all (default: all cores), split over jobs
  std::string shard;           // "I/N": every N-th variant from the I-th; empty: all
  bool list = false;           // print the `flume run` command lines, run nothing
  bool gather = false;         // read the variants' folders, run nothing
  bool frames = false, video = false;
  std::vector<std::string> plots;  // "y=KEY,x=PARAM" (replaces the study's plot{})
  bool quiet = false;
};

// Runs a study (src/study); returns the exit code: 0 when every variant succeeded.
int study(const StudyOptions& options);

}  // namespace flume::app
