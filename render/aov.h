#pragma once

#include "render/interaction.h"
#include "render/math.h"
#include "scene/scene.h"

#include <cstdint>
#include <vector>

/// Arbitrary output variables (AOVs): per-pixel images a render writes beside the picture.
/// Each camera sample reports a SampleAovs record, the driver averages it over the pixel's
/// base samples into AovImages, the app writes them. Only `footprint` exists so far; ray-depth
/// and depth heatmaps or normals are added as a field in each of the three records.
namespace snell::render {

struct Image;
struct Material;

/// The AOVs a render computes. Asking for none costs nothing anywhere.
struct AovSet {
    /// The texture-space footprint width per pixel (issue 4's teaching picture of where
    /// magnification happens). Turns ray differentials on for every camera ray.
    bool footprint = false;

    bool Any() const { return footprint; }
};

/// What one camera sample's ray tree reports, filled by the integrator while it traces.
struct SampleAovs {
    /// Footprint width at the first pattern lookup of the tree (pigment space: checker cells,
    /// fractions of an image map), or else at the camera ray's first hit (world units); 0 for
    /// the background or where the guards dropped the differentials.
    double footprint = 0.0;
    bool footprintFromLookup = false;  ///< set by a pattern lookup (the camera hit gave way)
    bool footprintFromHit = false;     ///< set by the camera ray's first hit
};

/// The footprint width of a pattern lookup at si (si.dpdx/dpdy transferred) under `filter`:
/// the longer edge of the footprint parallelogram in pigment space, for the distance filter
/// the width it lays into the tangent plane. Under TextureFilter::None it is the width the
/// differentials filter would use: the lookup itself stays a point sample.
double PatternFootprint(const Material& material, scene::TextureFilter filter,
                        const SurfaceInteraction& si, double distanceWidth);

/// Records the first hit of a sample (the camera hit): its world-space footprint.
void RecordHitFootprint(const SurfaceInteraction& si, SampleAovs* aovs);

/// Records a pattern lookup; the first one of the sample wins over the camera hit.
void RecordLookupFootprint(const Material& material, scene::TextureFilter filter,
                           const SurfaceInteraction& si, double distanceWidth, SampleAovs* aovs);

/// The AOV images of a render: row-major, top row first, one float per pixel and AOV (empty
/// for AOVs not asked for).
struct AovImages {
    int width = 0;
    int height = 0;
    std::vector<float> footprint;
};

/// Per-pixel sums of the samples a pixel's AOVs are averaged over. A pixel is only ever
/// touched by the tile that owns it, so tiles rendered in parallel need no locks, and the
/// result is the same for any thread count.
class AovAccumulator {
  public:
    AovAccumulator(const AovSet& set, int width, int height);
    bool Active() const { return set.Any(); }
    void Add(int x, int y, const SampleAovs& sample);
    /// The averages; pixels without samples are 0.
    AovImages Resolve() const;

  private:
    AovSet set;
    int width, height;
    std::vector<double> footprintSum;
    std::vector<std::uint32_t> count;
};

/// The footprint image in false colour on a log scale (dark blue: the smallest footprints,
/// i.e. strongest magnification; yellow: the largest; black: no footprint), as linear RGB for
/// WriteImage. The scale spans the 1st to 99th percentile of the non-zero widths; *lo and *hi
/// get the widths at its two ends (0 when the image has no footprint at all).
Image FootprintFalseColour(const AovImages& aovs, double* lo, double* hi);

/// The footprint image as a grey linear image (every channel the width), for float formats.
Image FootprintImage(const AovImages& aovs);

}  // namespace snell::render
