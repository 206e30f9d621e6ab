#pragma once

#include "render/math.h"
#include "render/ray.h"
#include "scene/scene.h"

#include <cstdint>
#include <vector>

/// The ray tree of one pixel, as the real render traces it (`snell trace-pixel`, `render
/// --pixel`): the render driver hands a RayTreeRecorder to the integrator (RayStats::recorder)
/// for the samples whose colour enters the chosen pixel, and the integrator reports every ray
/// it spawns, what it met and what each node added to the colour. A null recorder costs one
/// branch per event; recording changes no computation, so the picture stays bit-identical.
namespace snell::render {

class Primitive;
class Shape;
class InteriorStack;

enum class RayKind : std::uint8_t {
    Camera,
    Reflected,
    Refracted,
    Transmitted,    ///< straight through an interface with the same ior on both sides
    TotalInternal,  ///< the reflected ray that replaces a refraction past the critical angle
    Shadow,         ///< towards a light (also a light that casts no shadow: no ray traced)
};
const char* RayKindName(RayKind kind);

/// How a ray ended.
enum class RayEnd : std::uint8_t {
    Open,           ///< still being traced
    Hit,            ///< met a surface and was shaded there
    Miss,           ///< left the scene: the background
    MaxTraceLevel,  ///< not traced: past max_trace_level (black)
    Bailout,        ///< not traced: its weight is below adc_bailout (black)
    Lit,            ///< shadow ray: reached the light unblocked
    Filtered,       ///< shadow ray: reached the light through transparent occluders
    Blocked,        ///< shadow ray: an opaque occluder (or black filters) stopped it
    Unshadowed,     ///< no shadow ray: a shadowless light, or a scene without shadow casters
    Behind,         ///< no shadow ray: the light is behind the surface
};
const char* RayEndName(RayEnd end);

/// A transparent occluder a shadow ray passed through (TextureFilter-free: shadow rays carry
/// no differentials) and the light left after it.
struct ShadowOccluder {
    double t = 0.0;
    const Shape* shape = nullptr;
    dvec3 filter{0.0};
};

/// One node of the tree: a ray and what happened at its end.
struct RayNode {
    int parent = -1;  ///< index of the parent node; -1 for a camera ray
    int sample = 0;   ///< which of the pixel's samples (RayTreeRecorder::Samples) it belongs to
    RayKind kind = RayKind::Camera;
    RayEnd end = RayEnd::Open;
    int level = 0;        ///< rays traced above this one (the camera ray is 0)
    double weight = 1.0;  ///< POV-Ray's adc_bailout weight of the ray
    dvec3 origin{0.0}, direction{0.0};
    double tMax = 0.0;
    /// The interiors the ray travels in (ids and iors, innermost last).
    std::vector<std::pair<std::uint32_t, double>> interiors;

    // The hit (RayEnd::Hit).
    double t = 0.0;
    dvec3 point{0.0};
    dvec3 geometricNormal{0.0};  ///< outward normal of the solid
    dvec3 shadingNormal{0.0};    ///< turned towards the ray, as POV-Ray shades
    const Shape* shape = nullptr;
    bool hasFootprint = false;  ///< the ray carried differentials to the hit
    dvec3 dpdx{0.0}, dpdy{0.0};  ///< the pixel footprint at the hit (world units)
    double lookupFootprint = 0.0;  ///< width of the pattern lookup's footprint (pigment space)

    // Reflection and refraction at the hit.
    double cosI = 0.0;
    bool fresnel = false;
    scene::FresnelMode fresnelMode = scene::FresnelMode::Exact;
    double relativeIor = 1.0;  ///< n_transmitted / n_incident for the Fresnel term
    double rs = 0.0, rp = 0.0, r = 0.0;  ///< Fresnel terms (r: the mode's reflectance)
    dvec3 reflectivity{0.0};             ///< weight of the reflected child
    dvec3 transmission{0.0};             ///< weight of the refracted/transmitted child
    double refractionEta = 1.0;          ///< n_incident / n_transmitted of the refraction

    // Shadow rays (RayKind::Shadow).
    int light = -1;
    dvec3 lightColour{0.0};  ///< the light's colour
    dvec3 arriving{0.0};     ///< what reached the surface
    const Primitive* blocker = nullptr;
    std::vector<ShadowOccluder> occluders;

    // Colour.
    /// What this node adds by itself: at a hit ambient + emission, for a miss the background,
    /// for a shadow ray the diffuse and highlight light it brought.
    dvec3 local{0.0};
    /// This node's radiance enters its parent's multiplied by `factor` (reflectivity, filter).
    dvec3 factor{1.0};
    dvec3 radiance{0.0};  ///< what the ray returned
    /// Filled by RayTreeRecorder::Resolve: the sample weight times the factors on the path
    /// from the camera, times `local`. The contributions of all nodes sum to the pixel.
    dvec3 contribution{0.0};
};

/// One camera sample of the pixel.
struct RaySample {
    double x = 0.0, y = 0.0;  ///< position in POV-Ray pixel coordinates (pixel centres integer)
    double weight = 0.0;      ///< its weight in the pixel's colour
    dvec3 colour{0.0};        ///< what the sample returned
    bool nonFinite = false;   ///< the radiance was NaN/Inf and the driver used black
    int root = -1;            ///< its camera node (-1: the camera made no ray)
};

class RayTreeRecorder {
  public:
    // ---- the driver
    void BeginSample(double x, double y);
    /// The sample's colour as the driver keeps it (a non-finite radiance became black).
    void EndSample(const dvec3& colour);
    /// Index of the sample being (or last) recorded.
    int CurrentSample() const { return static_cast<int>(samples.size()) - 1; }
    void SetSampleWeight(int sample, double weight) { samples[sample].weight = weight; }
    /// Computes every node's contribution from the sample weights.
    void Resolve();

    // ---- the integrator
    /// A ray starts: the node is the child of the current node (a camera ray at the top).
    void BeginRay(RayKind kind, const Ray& ray, int level, double weight,
                  const InteriorStack& interiors);
    /// A shadow ray (or a light without one) from the current hit.
    void BeginShadow(std::size_t light, const Ray& ray, const dvec3& lightColour);
    /// The current node: the ray being traced, or the hit being shaded.
    RayNode& Current() { return nodes[stack.back()]; }
    /// Ends the current node with its radiance (shadow rays: what reached the surface).
    void EndRay(RayEnd end, const dvec3& radiance);
    /// The node that ended last (a child of the current one, right after it returned).
    RayNode& LastEnded() { return nodes[lastEnded]; }

    const std::vector<RayNode>& Nodes() const { return nodes; }
    const std::vector<RaySample>& Samples() const { return samples; }
    /// Sum of the contributions of all nodes (after Resolve): the pixel's colour.
    dvec3 Sum() const;

  private:
    std::vector<RayNode> nodes;
    std::vector<RaySample> samples;
    std::vector<int> stack;
    int lastEnded = -1;
};

}  // namespace snell::render
