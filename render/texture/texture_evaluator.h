#pragma once

#include "render/texture/checker.h"
#include "render/texture/pattern.h"
#include "render/texture/texture_context.h"
#include "scene/scene.h"
#include "support/diagnostics.h"

#include <cstdint>
#include <memory>
#include <string>

/// The texture-filtering module's entry point for the ray-tracing core.
///
/// Build one TextureEvaluator per render (it loads every image_map of the scene up front, so a
/// missing file is an error at build time, not a black pixel later), then call Evaluate() from
/// any thread for each shaded point with a non-solid pigment:
///
///   // build time
///   auto textures = TextureEvaluator::Create(scene, diags);          // null: errors reported
///   TextureFilter filter = EffectiveTextureFilter(options.textureFilter,
///                                                 scene.globals.textureFilter);
///   bool differentials = any pigment p with NeedsDifferentials(p, filter);
///   // per hit, with worldFromPigment = worldFromObject * object.objectFromTexture *
///   //                                  texture.objectFromTexture * pigment.textureFromPigment
///   TextureContext ctx = TextureContext::FromWorld(worldFromPigment, hit.p, hit.dpdx,
///                                                  hit.dpdy, hit.n, filter, footprintWidth);
///   scene::Colour c = textures->Evaluate(pigment, ctx, textureStats);   // per-thread stats
///
/// dpdx/dpdy are the ray differentials transferred to the hit (change per pixel, already
/// scaled for the sampling rate); zero when the ray carries none. footprintWidth is only
/// read for TextureFilter::Distance (ray length times the camera's per-pixel spread angle).
/// TextureStats maps one to one onto RayStats::textureLookups/filteredLookups/footprintSum;
/// for a footprint AOV, take the change of footprintSum / filteredLookups over a sample.
namespace snell::render {

/// Per-thread lookup counters, merged like RayStats (whose textureLookups, filteredLookups
/// and footprintSum take these numbers unchanged).
struct TextureStats {
    std::uint64_t lookups = 0;          ///< pattern lookups (checker, image_map), any filter
    std::uint64_t filteredLookups = 0;  ///< lookups that had a non-empty footprint
    /// Sum of filter widths of filtered lookups, in the pattern's own units: checker cells for
    /// checker, texels for image maps (the larger axis of the filter box).
    double footprintSum = 0.0;

    void Merge(const TextureStats& other);
    std::string ToString() const;
};

/// Knobs that do not come from the scene.
struct TextureEvaluatorOptions {
    /// Where MIP-mapped copies of image files are cached (see image_texture.h; empty: the
    /// default location).
    std::string cacheDir;
    /// Kernel of the analytic checker filter.
    CheckerFilterShape checkerFilter = CheckerFilterShape::Box;
};

/// The filter that applies: the command line's choice, else the scene's global_settings,
/// else Differentials (`snell render`'s default).
scene::TextureFilter EffectiveTextureFilter(scene::TextureFilter commandLine,
                                            scene::TextureFilter sceneSetting);

/// True when lookups of this pigment use ray differentials under `filter`: a non-solid pigment
/// with the Differentials (or Default) filter. The core can leave all differential arithmetic
/// out for rays that only ever meet pigments for which this is false.
bool NeedsDifferentials(const scene::Pigment& pigment, scene::TextureFilter filter);

/// True when the distance filter needs the ray's footprint width for this pigment.
bool NeedsDistanceWidth(const scene::Pigment& pigment, scene::TextureFilter filter);

/// Evaluates pigments at shaded points, point-sampled or filtered over the footprint.
class TextureEvaluator {
  public:
    ~TextureEvaluator();

    /// Loads every image_map the scene's objects use (decoding and MIP-mapping them into the
    /// texture cache). A missing or unreadable file is reported to `diags` at the image_map's
    /// range, and Create returns null if any was.
    static std::unique_ptr<TextureEvaluator> Create(const scene::Scene& scene,
                                                    support::Diagnostics& diags,
                                                    const TextureEvaluatorOptions& options = {});

    /// The pigment's colour at ctx.p (pigment space), filtered according to ctx.filter.
    /// Solid pigments return their colour and count nothing. Never NaN or Inf, whatever the
    /// context holds: a non-finite point gives the pattern's mean colour.
    scene::Colour Evaluate(const scene::Pigment& pigment, const TextureContext& ctx,
                           TextureStats& stats) const;

    /// Number of distinct image files loaded.
    std::size_t ImageCount() const;

  private:
    TextureEvaluator();
    /// A pattern pigment with a pigment_map or a list of pigments: the entries around the
    /// pattern's value, each evaluated at the warped point in its own placement, blended.
    scene::Colour MapPigment(const scene::Pigment& pigment, const TextureContext& ctx,
                             TextureStats& stats) const;
    struct Impl;
    std::unique_ptr<Impl> impl;
};

}  // namespace snell::render
