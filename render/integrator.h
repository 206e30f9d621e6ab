#pragma once

#include "render/ray_tree.h"
#include "render/render_scene.h"
#include "render/tracer.h"

namespace snell::render {

/// POV-Ray 3.7's recursive (Whitted) ray tree over a RenderScene: TraceRay, the lighted
/// texture (ambient, diffuse, phong, specular with shadow rays), reflection and refraction
/// with the interior stack, max_trace_level and adc_bailout, with POV-Ray's formulas and
/// snell's robust ray spawning. Stateless: every call is a pure function of its arguments.
class WhittedIntegrator {
  public:
    explicit WhittedIntegrator(const RenderScene& scene) : scene(scene) {}

    /// Radiance along `ray` (unit direction) at trace level `level` (rays already traced
    /// above this one) with ray weight `weight` (POV-Ray's adc_bailout weight). A continued
    /// ray (transmission through ior 1) does not use a trace level. `kind` is what a ray-tree
    /// recorder (stats.recorder) calls the ray.
    dvec3 Li(const RayDifferential& ray, double weight, int level, bool continued,
             const InteriorStack& interiors, RayStats& stats,
             RayKind kind = RayKind::Camera) const;

    /// The light arriving at `si` from a point light along unit `l` (distance `dist`), after
    /// shadow rays: 0 when blocked, filtered by transparent occluders. `lightIndex` picks the
    /// light's entry of the shadow cache in `stats` (RayStats::shadowOccluders).
    dvec3 LightThrough(const SurfaceInteraction& si, const dvec3& l, double dist,
                       const dvec3& colour, std::size_t lightIndex, RayStats& stats) const;

  private:
    /// What a shadow ray keeps of the light passing the surface at si (all layers; a
    /// texture_map blends its entries'). Fills si.pTexture on the way.
    dvec3 Transmittance(const Material& mat, SurfaceInteraction& si, RayStats& stats) const;
    /// The material's pigment at si, counting pattern lookups in `stats`.
    PigmentColour PigmentAt(const Material& mat, const SurfaceInteraction& si, double distanceWidth,
                            RayStats& stats) const;
    dvec3 Shade(const RayDifferential& ray, const SurfaceInteraction& si, double weight, int level,
                const InteriorStack& interiors, RayStats& stats) const;
    /// A patterned texture blends its entries' shaded colours; others go to ShadeLayers.
    dvec3 ShadeMaterial(const Material& mat, const RayDifferential& ray,
                        const SurfaceInteraction& si, double weight, int level,
                        const InteriorStack& interiors, RayStats& stats) const;
    /// POV-Ray's lighted texture: the layers from `top` down (ambient, lights, what they let
    /// through), then refraction through all of them and each layer's reflection.
    dvec3 ShadeLayers(const Material& top, const RayDifferential& ray,
                      const SurfaceInteraction& si, double weight, int level,
                      const InteriorStack& interiors, RayStats& stats) const;
    struct LayerShading;
    /// Adds the light sources' diffuse and highlight terms of the layers to `colour`; each
    /// light's shadow rays are traced once, for the first layer it lights.
    void Lights(const LayerShading* layers, std::size_t count, const SurfaceInteraction& si,
                const RayDifferential& ray, RayStats& stats, dvec3& colour) const;
    /// The layer's reflectivity at incidence cosine cosI (POV-Ray's ComputeReflectivity);
    /// scales *reflWeight, the reflected ray's weight, by it.
    dvec3 Reflectivity(const Material& mat, double cosI, const PigmentColour& pig,
                       const InteriorStack& interiors, const SurfaceInteraction& si,
                       double* reflWeight, RayTreeRecorder* rec) const;
    dvec3 Reflect(const RayDifferential& ray, const SurfaceInteraction& si, const dvec3& n,
                  double weight, int level, const InteriorStack& interiors, RayStats& stats,
                  RayKind kind = RayKind::Reflected) const;
    /// Returns the transmitted colour; *tir is set when total internal reflection replaced it.
    dvec3 Refract(const RayDifferential& ray, const SurfaceInteraction& si, const dvec3& n,
                  double weight, int level, const InteriorStack& interiors, bool* tir,
                  RayStats& stats) const;
    /// What a ray that hits nothing sees: the sky_sphere over the background, then fog.
    dvec3 Background(const Ray& ray, RayStats& stats) const;
    /// The colour of a hit at parameter t seen through the scene's fogs.
    dvec3 Fogged(const Ray& ray, double t, const dvec3& colour) const;
    /// POV-Ray's ComputeRelativeIOR for Fresnel reflection.
    double RelativeIor(const InteriorStack& interiors, std::uint32_t id, double ior) const;

    const RenderScene& scene;
};

}  // namespace snell::render
