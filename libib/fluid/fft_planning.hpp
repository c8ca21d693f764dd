#pragma once

namespace ib {

// How hard FFTW searches for fast plans: estimate (instant, for tests), measure (0.2-8 s
// once, the default for runs; cached in the wisdom file), patient (longer still).
enum class FftPlanning { estimate, measure, patient };

}  // namespace ib
