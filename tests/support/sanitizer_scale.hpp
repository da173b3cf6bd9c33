// Random-sample sizes for tests that are cheap in Release but slow under a sanitizer.
//
// A sanitizer build (cmake/sanitizers.cmake defines POLYDEM_SANITIZED) still runs every such test
// and checks every memory access and every undefined operation of our code on real inputs; it only
// draws fewer of them, because the exact references (CGAL's lazy rationals, built -O1 with
// assertions) cost ~100x their Release time there. The Release suite keeps the full sample.
#pragma once

namespace polydem::test {

// `full` in Release; `full / divisor` (at least 1) under a sanitizer.
constexpr int sanitizer_scaled(int full, int divisor) {
#ifdef POLYDEM_SANITIZED
  return full / divisor > 0 ? full / divisor : 1;
#else
  (void)divisor;
  return full;
#endif
}

}  // namespace polydem::test
