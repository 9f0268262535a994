// Writes the checked-in schema v1 fixture (tests/core/session/data/session_v1.drillcal):
//   make_v1_fixture OUT.drillcal
// Run once when the fixture is created; the test then keeps reading the same bytes.
#include "tests/core/session/synthetic_session.h"

#include <cstdio>

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: make_v1_fixture OUT.drillcal\n");
    return 2;
  }
  auto s = drillcal::session::test::WriteV1Session(argv[1],
                                                   drillcal::session::test::MakeSyntheticBase());
  if (!s.ok()) {
    std::fprintf(stderr, "%s\n", s.error().message.c_str());
    return 1;
  }
  return 0;
}
