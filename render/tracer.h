#pragma once

#include "render/aov.h"
#include "scene/scene.h"
#include "support/diagnostics.h"

#include <glm/vec3.hpp>

#include <cstdint>
#include <memory>
#include <string>
#include <unordered_map>
#include <vector>

/// The contract between the ray-tracing core (shapes, CSG, BVH, Whitted integrator) and the
/// render driver (film, anti-aliasing, threads, output, statistics printing).
namespace snell::render {

class Primitive;
class RayTreeRecorder;

/// Ray counters, kept per tile and merged in tile order at the end (no atomics, and the same
/// totals for any thread count).
struct RayStats {
    std::uint64_t cameraRays = 0;
    std::uint64_t shadowRays = 0;
    std::uint64_t reflectedRays = 0;
    std::uint64_t refractedRays = 0;
    std::uint64_t transmittedRays = 0;    ///< straight through an ior-1 interface (no refraction)
    std::uint64_t intersectionTests = 0;  ///< ray-primitive tests (not BVH node visits)
    std::uint64_t bvhNodeVisits = 0;
    std::uint64_t totalInternalReflections = 0;
    std::uint64_t traceLevelCutoffs = 0;  ///< rays that hit max_trace_level (returned black)
    std::uint64_t bailouts = 0;           ///< rays dropped by adc_bailout
    std::uint64_t nanSamples = 0;         ///< non-finite radiance replaced by black (must be 0)
    std::uint64_t differentialRays = 0;   ///< rays that carried differentials to a hit
    std::uint64_t textureLookups = 0;
    std::uint64_t filteredLookups = 0;
    std::uint64_t normalPerturbations = 0;  ///< shaded points whose normal a pattern perturbed
    double footprintSum = 0.0;  ///< sum of filter widths of filtered lookups (mean = / count)
    int maxDepth = 0;           ///< deepest ray-tree level reached
    /// Where the integrator records the current camera sample's AOVs (set by TraceCamera for
    /// the duration of one sample; null when none are asked for). Not a counter: not merged.
    SampleAovs* aovs = nullptr;
    /// Where the integrator records the current sample's ray tree (trace-pixel; set by the
    /// driver for the samples of the recorded pixel, else null). Not a counter: not merged.
    RayTreeRecorder* recorder = nullptr;
    /// Per-tile trace scratch, not a counter (not merged): the opaque occluder each light's last
    /// blocked shadow ray met, tested first by the next shadow ray to that light (POV-Ray's
    /// shadow cache; neighbouring samples are usually blocked by the same object). It changes
    /// only the work, never the answer; a tile's samples run in a fixed order, so the counts
    /// do not depend on the thread count either.
    static constexpr int kShadowCacheLights = 8;
    const Primitive* shadowOccluders[kShadowCacheLights] = {};

    void Merge(const RayStats& other);
};

/// Options of the core that do not come from the scene file.
struct TraceOptions {
    /// Overrides the scene's global_settings texture_filter when not Default.
    scene::TextureFilter textureFilter = scene::TextureFilter::Default;
    /// Image size, for the camera's pixel footprint (ray differentials).
    int width = 640;
    int height = 480;
    /// Samples per pixel the driver will take (differentials are scaled by 1/sqrt(spp)).
    int samplesPerPixel = 1;
    /// AOVs the render will ask TraceCamera for (the footprint turns differentials on).
    AovSet aovs;
    /// Keep where each primitive came from (Tracer::Sources), for trace-pixel's node names.
    bool keepSources = false;
};

/// The source of each render primitive (leaf shapes and CSG nodes), when asked for.
using PrimitiveSources = std::unordered_map<const Primitive*, support::SourceRange>;

/// Which subsystems the built scene needs and uses: "leave out what a scene does not need".
/// Tests assert on these; `--stats` prints them.
struct FeatureReport {
    bool shadowRays = false;     ///< some light casts shadows and some object casts them
    bool reflection = false;     ///< some finish reflects
    bool refraction = false;     ///< some object is transparent with ior != 1
    bool transparency = false;   ///< some pigment has filter/transmit
    bool interiorStack = false;  ///< the interior stack is built (only with refraction)
    bool bvh = false;            ///< a BVH was built (not for one or two objects)
    bool csg = false;
    bool textures = false;             ///< non-solid pigments (checker, image_map)
    bool differentials = false;        ///< rays carry differentials (only for filtered textures)
    bool differentialsForAov = false;  ///< ... only because the footprint AOV needs them
    bool filteredTextures = false;  ///< some pattern lookup is filtered (distance or differentials)
    bool normals = false;           ///< some texture perturbs the normal (normal { })
    bool sky = false;               ///< a sky_sphere colours the rays that hit nothing
    bool fog = false;               ///< some fog { }
    std::size_t boundedPrimitives = 0;
    std::size_t unboundedPrimitives = 0;
    std::size_t bvhNodes = 0;
    /// Names of the features in use, for printing ("shadows", "reflection", ...).
    std::vector<std::string> Names() const;
};

/// POV-Ray 3.7's gamma rule for a scene (measured against the reference binary): how a traced
/// colour becomes the linear light that the image files then encode (sRGB).
///   assumed_gamma G          linear = value^G (G = 1, the #version 3.7 default: unchanged)
///   none, #version < 3.7     the value is written as it is (no gamma handling): linear =
///                            sRGB-decode(value), so the file holds value * 255
/// POV-Ray treats a scene without any #version like the older versions; snell keeps such
/// scenes linear for now (its own tests and .scene files rely on it).
struct OutputGamma {
    double power = 1.0;
    bool legacy = false;

    bool IsIdentity() const { return !legacy && power == 1.0; }
    glm::vec3 Apply(const glm::vec3& c) const;
};

/// The scene as the core traces it: built once, then shared read-only by all threads.
class Tracer {
  public:
    virtual ~Tracer() = default;

    /// Builds render-side objects, bounds and the BVH. Problems (e.g. a degenerate shape) are
    /// reported to `diags`; returns null if the scene cannot be rendered.
    static std::unique_ptr<Tracer> Build(const scene::Scene& scene, const TraceOptions& options,
                                         support::Diagnostics& diags);
    /// The same, taking the scene apart while building (it is left empty): a big scene and its
    /// render objects are never held in full at once.
    static std::unique_ptr<Tracer> Build(scene::Scene&& scene, const TraceOptions& options,
                                         support::Diagnostics& diags);

    /// Linear RGB radiance through image point (u, v) in [0,1]^2 (u right, v down), using the
    /// camera's ray for that point. `du`, `dv` are the sample spacing in u and v (one pixel
    /// divided by the sampling rate), used for ray differentials. Never returns NaN or Inf.
    virtual glm::dvec3 TraceCamera(double u, double v, double du, double dv,
                                   RayStats& stats) const = 0;
    /// The same, also filling the sample's AOVs (those of TraceOptions::aovs) into `*aovs`
    /// when it is not null. The default reports none (tracers without AOV support).
    virtual glm::dvec3 TraceCamera(double u, double v, double du, double dv, RayStats& stats,
                                   SampleAovs* aovs) const {
        if (aovs) *aovs = SampleAovs{};
        return TraceCamera(u, v, du, dv, stats);
    }

    virtual const FeatureReport& Features() const = 0;
    /// The scene's gamma rule, applied by RenderImage to the finished pixels.
    virtual OutputGamma Gamma() const { return {}; }
    /// Where the primitives came from (empty unless TraceOptions::keepSources was set).
    virtual const PrimitiveSources& Sources() const {
        static const PrimitiveSources none;
        return none;
    }
    /// Seconds spent in Build().
    virtual double BuildSeconds() const = 0;
    /// Bytes held by the built scene (shapes, materials, BVH), for --stats and benchmarks.
    virtual std::size_t MemoryBytes() const = 0;
};

}  // namespace snell::render
