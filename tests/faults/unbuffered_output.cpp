// The fault cases drive real processes for tens of seconds. Into ctest's pipe stdout is fully
// buffered, so a case that crashes the test binary took every message it had printed with it:
// in one CI run a SignalIn case ended in a segfault after a 60 s wait and showed nothing after
// its RUN line. Unbuffered, each failure's text is out before whatever comes next.

#include <cstdio>

namespace {
// Before main (static initialisation), so before gtest prints anything.
[[maybe_unused]] const int kUnbuffered = std::setvbuf(stdout, nullptr, _IONBF, 0);
}  // namespace
