// When operations act (scenarios/run/trigger.hpp): every step, on a period's grid of simulated
// time (a late step acts once and the grid stays), or never during the run; a checkpoint carries
// a periodic trigger's next time.
#include <doctest/doctest.h>

#include "scenarios/run/trigger.hpp"

using sph::scenarios::Trigger;

TEST_CASE("a periodic trigger is due on its grid, once when a step jumps past a time, and the grid stays") {
  Trigger t = Trigger::periodic(1.0);
  CHECK(t.due(0.0));
  CHECK_FALSE(t.due(0.5));
  CHECK(t.due(1.0 - 1e-16));  // on the grid up to round-off
  CHECK(t.due(2.7));          // late: due...
  CHECK_FALSE(t.due(2.8));    // ...once, and the next time is 3, on the grid, not 3.7
  CHECK(t.due(3.0));
}

TEST_CASE("a periodic trigger may start later than 0, every_step is always due, at_end never") {
  Trigger later = Trigger::periodic(0.5, 0.5);
  CHECK_FALSE(later.due(0.0));
  CHECK(later.due(0.5));
  Trigger each = Trigger::every_step(), end = Trigger::at_end();
  for (double t : {0.0, 1.0, 1e9}) {
    CHECK(each.due(t));
    CHECK_FALSE(end.due(t));
  }
}

TEST_CASE("a periodic trigger restored from a checkpoint continues where it was") {
  Trigger t = Trigger::periodic(1.0);
  t.due(0.0), t.due(1.0);  // next: 2
  sph::engine::io::BinaryWriter w;
  t.save(w);
  Trigger restored = Trigger::periodic(1.0);
  sph::engine::io::BinaryReader r(w.bytes());
  restored.load(r);
  CHECK_FALSE(restored.due(1.5));
  CHECK(restored.due(2.0));
}
