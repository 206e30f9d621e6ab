#include "render/tracer.h"

#include "render/camera.h"
#include "render/integrator.h"
#include "render/render_scene.h"

#include <algorithm>
#include <chrono>
#include <utility>

namespace snell::render {

void RayStats::Merge(const RayStats& o) {
    cameraRays += o.cameraRays;
    shadowRays += o.shadowRays;
    reflectedRays += o.reflectedRays;
    refractedRays += o.refractedRays;
    transmittedRays += o.transmittedRays;
    intersectionTests += o.intersectionTests;
    bvhNodeVisits += o.bvhNodeVisits;
    totalInternalReflections += o.totalInternalReflections;
    traceLevelCutoffs += o.traceLevelCutoffs;
    bailouts += o.bailouts;
    nanSamples += o.nanSamples;
    differentialRays += o.differentialRays;
    textureLookups += o.textureLookups;
    filteredLookups += o.filteredLookups;
    normalPerturbations += o.normalPerturbations;
    footprintSum += o.footprintSum;
    maxDepth = std::max(maxDepth, o.maxDepth);
}

std::vector<std::string> FeatureReport::Names() const {
    std::vector<std::string> names;
    auto add = [&](bool on, const char* name) {
        if (on) names.emplace_back(name);
    };
    add(shadowRays, "shadows");
    add(reflection, "reflection");
    add(refraction, "refraction");
    add(transparency, "transparency");
    add(interiorStack, "interior-stack");
    add(bvh, "bvh");
    add(csg, "csg");
    add(textures, "textures");
    add(normals, "normals");
    add(sky, "sky_sphere");
    add(fog, "fog");
    add(differentials && !differentialsForAov, "differentials");
    add(differentialsForAov, "differentials-for-aov");
    return names;
}

namespace {

class WhittedTracer final : public Tracer {
  public:
    WhittedTracer(std::unique_ptr<RenderScene> scene, double seconds, const AovSet& aovs)
        : scene(std::move(scene)),
          integrator(*this->scene),
          camera(this->scene->camera),
          buildSeconds(seconds),
          aovDifferentials(aovs.footprint) {
        // The footprint AOV needs differentials on every camera ray it is asked for, whatever
        // the filter; with `none` the lookups stay point samples and the AOV is all they are
        // for. Only samples that ask for AOVs carry them, so the picture is unchanged.
        FeatureReport& f = this->scene->features;
        if (aovDifferentials && !f.differentials) f.differentials = f.differentialsForAov = true;
    }

    glm::dvec3 TraceCamera(double u, double v, double du, double dv,
                           RayStats& stats) const override {
        return TraceCamera(u, v, du, dv, stats, nullptr);
    }

    glm::dvec3 TraceCamera(double u, double v, double du, double dv, RayStats& stats,
                           SampleAovs* aovs) const override {
        if (aovs) *aovs = SampleAovs{};
        RayDifferential ray;
        // Footprints shrink with the sample spacing down to a floor (pbrt's 1/8 pixel): tiny
        // footprints of dense supersampling only alias the texture again.
        du = std::max(du, scene->minSampleSpacing.x);
        dv = std::max(dv, scene->minSampleSpacing.y);
        bool differentials = scene->differentials || (aovs && aovDifferentials);
        if (!camera.GenerateRay(u, v, du, dv, differentials, &ray)) return glm::dvec3(0.0);
        if (scene->distanceWidths) ray.spread = du * scene->pixelAngle;
        ++stats.cameraRays;
        stats.aovs = aovs;
        glm::dvec3 l = integrator.Li(ray, 1.0, 0, false, scene->cameraInteriors, stats);
        stats.aovs = nullptr;
        if (!IsFinite(l)) {
            ++stats.nanSamples;
            return glm::dvec3(0.0);
        }
        return l;
    }
    const FeatureReport& Features() const override { return scene->features; }
    OutputGamma Gamma() const override { return scene->gamma; }
    const PrimitiveSources& Sources() const override { return scene->sources; }
    double BuildSeconds() const override { return buildSeconds; }
    std::size_t MemoryBytes() const override { return scene->MemoryBytes(); }

  private:
    std::unique_ptr<RenderScene> scene;
    WhittedIntegrator integrator;
    PerspectiveCamera camera;
    double buildSeconds;
    bool aovDifferentials;
};

}  // namespace

namespace {

/// Tracer::Build for a scene passed as const& (kept) or as an rvalue (consumed).
template <class SceneRef>
std::unique_ptr<Tracer> BuildWhitted(SceneRef&& scene, const TraceOptions& options,
                                     support::Diagnostics& diags) {
    auto start = std::chrono::steady_clock::now();
    std::unique_ptr<RenderScene> built =
        BuildRenderScene(std::forward<SceneRef>(scene), options, diags);
    if (!built) return nullptr;
    double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return std::make_unique<WhittedTracer>(std::move(built), seconds, options.aovs);
}

}  // namespace

std::unique_ptr<Tracer> Tracer::Build(const scene::Scene& scene, const TraceOptions& options,
                                      support::Diagnostics& diags) {
    return BuildWhitted(scene, options, diags);
}

std::unique_ptr<Tracer> Tracer::Build(scene::Scene&& scene, const TraceOptions& options,
                                      support::Diagnostics& diags) {
    return BuildWhitted(std::move(scene), options, diags);
}

}  // namespace snell::render
