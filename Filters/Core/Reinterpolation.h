// SPDX-License-Identifier: BSD-3-Clause
#ifndef Reinterpolation_h
#define Reinterpolation_h

#include "Interpolants.h"
#include "PositionLayout.h"

#include <cstddef>
#include <cstdint>
#include <vector>

namespace jitter
{

// Re-estimates in place every twitch or jump sample of the listed joints, axis by axis,
// with the interpolant `kind` through all the joint's other samples that are not missing
// (its knots), as Interpolate() would from the gathered knots.
//
// The quadratic B-spline is solved whole per joint axis instead (Interpolate() on the
// gathered knots), in O(n). The other kinds stream:
// it makes one pass over the poses (two for Akima, whose threshold needs the largest
// weight of the whole axis), visiting the listed joints of each pose together, and
// evaluates each artifact as soon as the knots it depends on have gone by: PCHIP and Akima
// depend on the two or three knots either side (the interp1d kinds on the two around the
// sample), so their results are Interpolate()'s to
// the bit. The not-a-knot spline couples every knot: its system is eliminated as the knots
// come, and each artifact's back-substitution starts where the neglected rest of the
// recording weighs less than 2^-60 of the derivative there (each row divides it by more
// than 2), so it differs from the whole solve only by rounding; artifacts near the end of
// the recording get the whole back-substitution.
//
// A sample whose estimate is not finite (knots closer in time than double precision
// resolves) keeps its value, the straight line of the detection. Samples that no knot
// follows keep theirs too (detection never leaves such a sample).
// The per-sample `labels` and `missing` flags are pose-major (`joints` a pose); `positions`
// are the rows of the listed joints (PositionRows).
void Reinterpolate(Interpolant kind, const double* times, std::size_t poses, std::size_t joints,
  PositionRows positions, const std::uint8_t* labels, const std::uint8_t* missing,
  const std::vector<std::size_t>& listed);

} // namespace jitter

#endif
