// The hard cases, short (hard_cases.hpp; the full ones carry the label slow): coarse grids and
// short runs with both schemes, every assertion of the full suite.
//
// With the paper's contact stiffness (k_n = 375 N/m^2) the spring alone does not keep the
// points out of the wall's core where a fast surge hits it at dx = 0.02 m: a point stops within
// v / omega (omega = sqrt(k_n / m), 433 rad/s), 7 mm at the dam-break front's 3 m/s, all of the
// contact's 7.6 mm reach. The contact's guard keeps them out; the last case shows the leaks
// without it.
#include "sim/hard_cases.hpp"

#include <string>

using namespace flume;
using namespace flume::test;

TEST_CASE("hard cases, short: an H/d = 0.7 wave on a vertical wall") {
  for (const char* scheme : {"paper", "apic"}) {
    CAPTURE(scheme);
    check_hard(run_hard(steep_wave(scheme, false)), true);
  }
}

TEST_CASE("hard cases, short: a dam break against a wall") {
  for (const char* scheme : {"paper", "apic"}) {
    CAPTURE(scheme);
    check_hard(run_hard(dam_break_wall(scheme, false)), false);
  }
}

TEST_CASE("hard cases, short: a plunging breaker on 1:10 ending in a seawall") {
  for (const char* scheme : {"paper", "apic"}) {
    CAPTURE(scheme);
    check_hard(run_hard(plunging_breaker(scheme, false)), true);
  }
}

TEST_CASE("hard cases, short: a wave sloshing in a closed flume loses energy, never gains it") {
  for (const char* scheme : {"paper", "apic"}) {
    CAPTURE(scheme);
    check_hard(run_hard(slosh(scheme, false)), true);
  }
}

TEST_CASE("hard cases, short: a contact 100 times stiffer (k_n x 100)") {
  for (const char* scheme : {"paper", "apic"}) {
    CAPTURE(scheme);
    check_hard(run_hard(dam_break_wall(scheme, false, 100)), false);
  }
}

TEST_CASE("hard cases, short: without the contact's guard the dam break leaks into the wall") {
  // the cause the guard removes (couple/coupling.hpp): the same run with the spring-dashpot of
  // Eqs. 28-29 alone puts points into the wall's core (measured before paper took the paper's
  // choices: 47 with paper, 31 with apic), and the guarded run is otherwise the same flow (volume,
  // no NaN, inside the flume)
  for (const char* scheme : {"paper", "apic"}) {
    CAPTURE(scheme);
    const HardResult off = run_hard(dam_break_wall(scheme, false, 1, false));
    const HardResult on = run_hard(dam_break_wall(scheme, false));
    MESSAGE("leaks without the guard ", off.leaks, ", with it ", on.leaks, " (", on.guarded,
            " points put back on the wall)");
    CHECK(off.guarded == 0);
    CHECK(off.leaks > 0);
    CHECK(on.leaks == 0);
    CHECK(on.guarded > 0);
  }
}
