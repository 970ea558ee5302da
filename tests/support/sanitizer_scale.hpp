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
