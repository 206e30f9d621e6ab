#pragma once

#include "render/texture/texture_context.h"

#include <glm/vec3.hpp>

/// POV-Ray's 3-D `checker` pattern, point-sampled and filtered analytically over a footprint.
///
/// POV-Ray 3.7 picks the second colour where floor(x+e) + floor(y+e) + floor(z+e) is odd, with
/// e = EPSILON = 1e-10, so a plane at y = 0 is not on a cell boundary. (Older POV-Ray sources
/// add SMALL_TOLERANCE = 0.001 instead; Debian's povray 3.7.0 binary puts the boundary at
/// k - 1e-10, measured by rendering around it, and that binary is snell's reference.) Writing the
/// square wave q(x) = +1 on even cells and -1 on odd ones, the pattern is (1 - q(x)q(y)q(z))/2,
/// a product of 1-D waves, so its mean over an axis-aligned box (or a separable tent) is
/// (1 - Qx Qy Qz)/2 with each Q a closed-form 1-D integral: the antiderivative of q is a
/// triangle wave, the second one a periodic piecewise parabola. No supersampling.
namespace snell::render {

/// POV-Ray 3.7's EPSILON, added to each coordinate before flooring.
inline constexpr double kCheckerOffset = 1e-10;
/// Filter half-widths beyond this many cells give a mean of exactly 0 for that axis (the true
/// value is below 1/(2 * width), under 5e-7).
inline constexpr double kCheckerWideLimit = 1048576.0;

/// Shape of the separable filter kernel.
enum class CheckerFilterShape { Box, Tent };

/// 1 where POV-Ray's checker shows its second colour, 0 where the first. Non-finite p: 0.5.
double CheckerPoint(const glm::dvec3& p);

/// Mean of q over [c - h, c + h] (q = +1 on cells [2k, 2k+1), -1 on [2k+1, 2k+2)). Exact for
/// any h >= 0, computed from the two partial cells at the ends and the parity of the whole
/// cells between (no antiderivative difference, so no cancellation for tiny h).
double SquareWaveBoxMean(double c, double h);

/// Mean of q weighted by the tent (1 - |x - c|/h)/h over [c - h, c + h]. Narrow tents (h < 1)
/// sum the at most three cells they touch with the tent's exact CDF; wide ones use the second
/// difference of q's periodic second antiderivative, whose rounding error is ~1e-16/h^2.
double SquareWaveTentMean(double c, double h);

/// Fraction of the second colour over the separable filter with the given per-axis
/// half-widths centred at p (POV-Ray's offset applied). Half-widths must be >= 0 and finite;
/// the result is in [0, 1]. Non-finite p gives 0.5.
double CheckerFiltered(const glm::dvec3& p, const glm::dvec3& halfWidth, CheckerFilterShape shape);

/// Per-axis half-widths of the filter standing in for a footprint: chosen so each axis has the
/// same variance as the pixel parallelogram p + a*dpdx + b*dpdy (|a|,|b| <= 1/2) plus the
/// distance cube. For an axis-aligned footprint the box is exactly its bounding box; for a
/// rotated one it is tighter than the bounding box (less over-blur).
glm::dvec3 CheckerHalfWidths(const Footprint& footprint, CheckerFilterShape shape);

/// At most this many probes split a thin footprint along its long side.
inline constexpr int kMaxCheckerProbes = 16;

/// Sub-footprints CheckerFootprintMean splits `footprint` into: 1 for a roundish or tiny one,
/// up to kMaxCheckerProbes for a thin one (its long side over its short side).
int CheckerProbeCount(const Footprint& footprint);

/// Fraction of the second colour over the footprint parallelogram centred at p. A single
/// variance-matched box (CheckerFiltered) is exact for axis-aligned footprints, but a thin
/// footprint lying across the cells at an angle is not separable: along a checker's diagonal
/// every cell has the same colour, which a box around the diagonal averages to grey. Grazing
/// views of a checker plane give exactly such footprints (the moire spokes a converged render
/// keeps towards the horizon). So the parallelogram is cut into CheckerProbeCount strips along
/// its long side and each strip, nearly square, gets its own closed-form box; their mean is
/// the result (GPU anisotropic filtering's idea, with analytic probes instead of texels).
/// The tent shape always uses one probe. `halfWidth` is CheckerHalfWidths(footprint, shape),
/// which callers have for their statistics anyway.
double CheckerFootprintMean(const glm::dvec3& p, const Footprint& footprint,
                            const glm::dvec3& halfWidth, CheckerFilterShape shape);

}  // namespace snell::render
