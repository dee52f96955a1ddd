// `flume validate` as users call it: --list names every case, bad cases and options are bad
// input (exit code 2) that write nothing. The validation runs themselves are long and live in
// `flume validate` and the slow label.
#include <doctest/doctest.h>

#include <string>
#include <vector>

#include "cli/helpers.hpp"

using namespace flume::cli_test;

TEST_CASE("flume validate --list names every case") {
  TempDir tmp;
  const Run r = run_flume({"validate", "--list"}, tmp.path());
  CAPTURE(describe(r));
  CHECK(r.exit_code == 0);
  for (const char* c : {"flat", "runup", "impact", "slope", "dam_break"}) {
    CAPTURE(c);
    CHECK(contains(r.out, c));
  }
  CHECK(files_below(tmp.path()).empty());
}

TEST_CASE("flume validate with a bad case or option is bad input and writes nothing") {
  TempDir tmp;
  struct Case {
    std::vector<std::string> args;
    std::string names;  // what the message must name
  };
  const std::vector<Case> bad = {
      {{"nope"}, "nope"},
      {{"flat", "--paddle", "gorin"}, "--paddle"},
      {{"flat", "--threads", "0"}, "--threads"},
      {{"flat", "--scenes", "no_such_folder"}, "--scenes"},
  };
  for (const Case& c : bad) {
    std::vector<std::string> args{"validate"};
    args.insert(args.end(), c.args.begin(), c.args.end());
    args.insert(args.end(), {"--out", "report"});
    check_bad_input(args, tmp.path(), c.names);
  }
  CHECK(files_below(tmp.path()).empty());
}
