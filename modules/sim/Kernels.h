#pragma once

// The simulator's innermost loops over a robot's velocity coordinates (30 for the NAO), written once.
// Each is built twice, and the loader picks the AVX2 copy where the processor has it (four values per
// instruction instead of two). Without FMA every value is still one multiply and one add, rounded as
// in the baseline copy, so a run gives the same bits on every x86-64 machine (a test compares the two).
// Sanitizer builds have the baseline copy only.

namespace splkit {

// y += a x, over n values.
void addScaled(int n, double a, const double* x, double* y);
// out = B w for an n x 6 column-major B (a link's six wrench Jacobians or responses, say).
void combineSix(int n, const double* b, const double* w, double* out);

// The baseline copies, for the test that compares them with whatever the loader picked.
void addScaledBaseline(int n, double a, const double* x, double* y);
void combineSixBaseline(int n, const double* b, const double* w, double* out);

}  // namespace splkit
