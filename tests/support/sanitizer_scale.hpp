// Statistical tests (random parameter sets, seed calibration) run in full in Release; under
// ASan + UBSan, where they are 5-10 times slower and the point is memory and UB safety on the
// same code paths, they run a quarter of their cases (the CI time limit).
#pragma once

namespace sailcone::test {

#ifdef SAILCONE_SANITIZED_TESTS
inline constexpr int statistical_scale = 4;
#else
inline constexpr int statistical_scale = 1;
#endif

/// The number of random cases to run: n in Release, n / 4 under the sanitizers.
constexpr int statistical_cases(int n) {
  return n / statistical_scale;
}

}  // namespace sailcone::test

/// The long end-to-end tests (whole commands, shipped configs, long simulations) run once, in
/// Release: under the sanitizers each repeats, 5-10 times slower, code paths that shorter tests
/// run there too (the CI time limit; issue 26). `why` names where those paths are exercised.
#ifdef SAILCONE_SANITIZED_TESTS
#define SAILCONE_RELEASE_ONLY(why) GTEST_SKIP() << "Release only (end-to-end; under the sanitizers: " << why << ")"
#else
#define SAILCONE_RELEASE_ONLY(why) static_cast<void>(0)
#endif
