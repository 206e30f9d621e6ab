#include "render/integrator.h"

#include "render/aov.h"
#include "render/differentials.h"
#include "render/shading.h"

namespace snell::render {

namespace {

// POV-Ray's EPSILON: below it a light colour or a cosine counts as zero.
constexpr double kPovEpsilon = 1e-10;
// Shadow rays end this fraction short of the light (relative: scale-aware).
constexpr double kShadowShort = 1e-9;

bool IsBlack(const dvec3& c) {
    return std::abs(c.x) <= kPovEpsilon && std::abs(c.y) <= kPovEpsilon &&
           std::abs(c.z) <= kPovEpsilon;
}

bool NonZero(const dvec3& c) { return c.x != 0 || c.y != 0 || c.z != 0; }

/// The distance filter's path length and spread carry over to a ray spawned at si.
void SpawnedFrom(const RayDifferential& parent, const SurfaceInteraction& si,
                 RayDifferential* child) {
    child->spread = parent.spread;
    if (parent.spread > 0) child->distance = parent.distance + si.t;
}

dvec3 SafeNormalize(const dvec3& v, const dvec3& fallback) {
    double len = glm::length(v);
    return len > 0 && std::isfinite(len) ? v / len : fallback;
}

}  // namespace

PigmentColour WhittedIntegrator::PigmentAt(const Material& mat, const SurfaceInteraction& si,
                                           double distanceWidth, RayStats& stats) const {
    TextureStats ts;
    if (!mat.HasPattern()) return mat.Evaluate(nullptr, scene.textureFilter, si, 0.0, ts);
    PigmentColour c =
        mat.Evaluate(scene.textures.get(), scene.textureFilter, si, distanceWidth, ts);
    stats.textureLookups += ts.lookups;
    stats.filteredLookups += ts.filteredLookups;
    stats.footprintSum += ts.footprintSum;
    return c;
}

dvec3 WhittedIntegrator::Li(const RayDifferential& ray, double weight, int level, bool continued,
                            const InteriorStack& interiors, RayStats& stats) const {
    // POV-Ray's TraceRay: past max_trace_level or below adc_bailout the ray returns black.
    if (level >= scene.maxTraceLevel) {
        ++stats.traceLevelCutoffs;
        return dvec3(0.0);
    }
    if (weight < scene.adcBailout) {
        ++stats.bailouts;
        return dvec3(0.0);
    }
    Hit hit;
    hit.t = ray.tMax;
    bool found = scene.aggregate.Intersect(ray, &hit, false, stats);
    int newLevel = continued ? level : level + 1;
    stats.maxDepth = std::max(stats.maxDepth, newLevel);
    if (!found) return scene.background;
    SurfaceInteraction si = hit.shape->Interact(ray, hit, ray.hasDifferentials);
    // The teaching mode reproduces a naive tracer: its hit point is o + t d, not the point
    // re-projected onto the surface, and that rounding is what makes acne.
    if (!scene.offset.robust) si.p = ray(hit.t);
    si.pTexture = scene.materials[hit.shape->material].PigmentPoint(si.p);
    if (ray.hasDifferentials) {
        ++stats.differentialRays;
        TransferDifferentials(ray, &si);
    }
    if (stats.aovs) RecordHitFootprint(si, stats.aovs);
    return Shade(ray, si, weight, newLevel, interiors, stats);
}

double WhittedIntegrator::RelativeIor(const InteriorStack& interiors, std::uint32_t id,
                                      double ior) const {
    // ComputeRelativeIOR of POV-Ray 3.7, including its choice of back() when leaving into
    // another object (that is the object itself for properly nested media).
    if (interiors.Empty()) return ior;
    if (interiors.Contains(id)) {
        if (interiors.Size() == 1) return ior != 0 ? 1.0 / ior : 1.0;
        return ior != 0 ? interiors.Back().ior / ior : 1.0;
    }
    double back = interiors.Back().ior;
    return back != 0 ? ior / back : 1.0;
}

dvec3 WhittedIntegrator::Shade(const RayDifferential& ray, const SurfaceInteraction& si,
                               double weight, int level, const InteriorStack& interiors,
                               RayStats& stats) const {
    const Material& mat = scene.materials[si.shape->material];
    const scene::Finish& fin = mat.Finish();
    // Distance filter: the footprint grows with the path length from the camera only.
    double width = ray.spread > 0 ? (ray.distance + si.t) * ray.spread : 0.0;
    PigmentColour pig = PigmentAt(mat, si, width, stats);
    if (stats.aovs && mat.HasPattern())
        RecordLookupFootprint(mat, scene.textureFilter, si, width, stats.aovs);
    // POV-Ray shades with the normal turned towards the viewer.
    dvec3 n = glm::dot(si.n, ray.d) > 0 ? -si.n : si.n;
    double cosI = std::clamp(-glm::dot(ray.d, n), 0.0, 1.0);

    // Reflectivity (ComputeReflectivity) and the weight of the reflected ray.
    const scene::Reflection& refl = fin.reflection;
    dvec3 reflectivity(0.0);
    double reflWeight = weight;
    if (mat.reflective) {
        if (refl.fresnel) {
            double eta = RelativeIor(interiors, si.shape->interiorId, mat.ior);
            double f = FresnelReflectance(fin.fresnelMode, cosI, eta);
            reflectivity = f * refl.max + (1.0 - f) * refl.min;
            reflWeight *= MaxComponent(reflectivity);
        } else {
            reflWeight *= std::max(MaxComponent(refl.max), MaxComponent(refl.min));
            double frac = refl.falloff != 1.0 ? std::pow(1.0 - cosI, refl.falloff) : 1.0 - cosI;
            if (std::abs(frac) < kPovEpsilon)
                reflectivity = refl.min;
            else if (std::abs(frac - 1.0) < kPovEpsilon)
                reflectivity = refl.max;
            else
                reflectivity = frac * refl.max + (1.0 - frac) * refl.min;
        }
        if (refl.metallic != 0) {
            double f = MetallicFresnel(cosI);
            reflectivity *= dvec3(1.0) + refl.metallic * (1.0 - f) * (pig.rgb - dvec3(1.0));
        }
    }

    // The layer's own brightness is reduced by its transparency (3.7: opacity).
    double att = scene.languageVersion < 3.7
                     ? 1.0 - (pig.filter * MaxComponent(pig.rgb) + pig.transmit)
                     : 1.0 - pig.filter - pig.transmit;
    dvec3 colour = pig.rgb * fin.ambient * scene.ambientLight * att + pig.rgb * fin.emission * att;

    if (fin.diffuse != 0 || fin.specular != 0 || fin.phong != 0) {
        for (std::size_t li = 0; li < scene.lights.size(); ++li) {
            const RenderLight& light = scene.lights[li];
            dvec3 toLight = light.position - si.p;
            double dist = glm::length(toLight);
            if (!(dist > 0) || !std::isfinite(dist)) continue;
            dvec3 l = toLight / dist;
            double cosL = glm::dot(n, l);
            if (cosL < kPovEpsilon) continue;  // light behind the surface
            dvec3 lc = light.colour;
            if (scene.shadows && !light.shadowless) lc = LightThrough(si, l, dist, lc, li, stats);
            if (IsBlack(lc)) continue;
            if (fin.diffuse > 0)
                colour += DiffuseIntensity(fin.diffuse, fin.brilliance, cosL) * att * pig.rgb * lc;
            // POV-Ray's shadowless lights are fill lights: no highlights.
            if (light.shadowless) continue;
            double highlight = 0;
            if (fin.phong > 0) highlight += PhongIntensity(fin.phong, fin.phongSize, ray.d, n, l);
            if (fin.specular > 0)
                highlight += SpecularIntensity(fin.specular, mat.specularExponent, ray.d, n, l);
            if (highlight > 0) {
                if (fin.metallic > 0) {
                    double f = MetallicFresnel(cosL);
                    colour += highlight * lc *
                              (dvec3(1.0) + fin.metallic * (1.0 - f) * (pig.rgb - dvec3(1.0)));
                } else {
                    colour += highlight * lc;
                }
            }
        }
    }

    // What the surface lets through (filter tints, transmit does not).
    dvec3 filCol = pig.Transmitted();
    if (fin.conserveEnergy && mat.reflective)
        filCol *= glm::min(dvec3(1.0), dvec3(1.0) - reflectivity);
    double trans = std::min(1.0, std::abs(Greyscale(filCol)));

    bool tir = false;
    if (trans > scene.adcBailout) {
        double w1 = MaxAbsComponent(filCol);
        dvec3 transmitted = Refract(ray, si, n, weight * w1, level, interiors, &tir, stats);
        // Total internal reflection is not filtered by the surface colour (POV-Ray).
        colour += tir ? transmitted : transmitted * filCol;
    }
    if (!tir && NonZero(reflectivity)) {
        dvec3 rc = Reflect(ray, si, n, reflWeight, level, interiors, stats);
        if (mat.reflectExponent != 1.0) {
            rc = dvec3(std::pow(std::max(rc.x, 0.0), mat.reflectExponent),
                       std::pow(std::max(rc.y, 0.0), mat.reflectExponent),
                       std::pow(std::max(rc.z, 0.0), mat.reflectExponent));
        }
        colour += reflectivity * rc;
    }
    return colour;
}

dvec3 WhittedIntegrator::Reflect(const RayDifferential& ray, const SurfaceInteraction& si,
                                 const dvec3& n, double weight, int level,
                                 const InteriorStack& interiors, RayStats& stats) const {
    dvec3 dir = SafeNormalize(ray.d - 2.0 * glm::dot(ray.d, n) * n, n);
    RayDifferential r(scene.offset.Origin(si, dir), dir);
    SpawnedFrom(ray, si, &r);
    if (ray.hasDifferentials) ReflectDifferentials(ray, si, n, &r);
    ++stats.reflectedRays;
    return Li(r, weight, level, false, interiors, stats);
}

dvec3 WhittedIntegrator::Refract(const RayDifferential& ray, const SurfaceInteraction& si,
                                 const dvec3& n, double weight, int level,
                                 const InteriorStack& interiors, bool* tir, RayStats& stats) const {
    *tir = false;
    double eta = 1.0;  // n_incident / n_transmitted (POV-Ray's ior in ComputeRefraction)
    InteriorStack next = interiors;
    if (scene.interiorStack) {
        std::uint32_t id = si.shape->interiorId;
        double ior = scene.interiorIor[id];
        InteriorEntry entry{id, ior};
        if (next.Empty()) {
            next.Push(entry);  // entering from the atmosphere (ior 1)
            eta = ior != 0 ? 1.0 / ior : 1.0;
        } else if (next.Back().id == id) {
            next.Remove(id);  // leaving the innermost object
            double outside = next.Empty() ? 1.0 : next.Back().ior;
            eta = outside != 0 ? ior / outside : 1.0;
        } else if (next.Remove(id)) {
            eta = 1.0;  // leaving an overlap: POV-Ray treats it as no interface
        } else {
            eta = ior != 0 ? next.Back().ior / ior : 1.0;  // entering a nested object
            next.Push(entry);
        }
    }
    if (std::abs(eta - 1.0) < kPovEpsilon) {
        // Same medium on both sides: straight through, without using a trace level.
        RayDifferential r(scene.offset.Origin(si, ray.d), ray.d);
        SpawnedFrom(ray, si, &r);
        if (ray.hasDifferentials) ContinueDifferentials(ray, si, &r);
        ++stats.transmittedRays;
        return Li(r, weight, level, true, next, stats);
    }
    double cosI = std::clamp(-glm::dot(ray.d, n), 0.0, 1.0);
    double k = 1.0 + eta * eta * (cosI * cosI - 1.0);
    if (k < 0) {
        // Total internal reflection: the refracted weight goes into a reflected ray.
        *tir = true;
        ++stats.totalInternalReflections;
        return Reflect(ray, si, n, weight, level, interiors, stats);
    }
    double t = eta * cosI - std::sqrt(k);
    dvec3 dir = SafeNormalize(eta * ray.d + t * n, ray.d);
    RayDifferential r(scene.offset.Origin(si, dir), dir);
    SpawnedFrom(ray, si, &r);
    if (ray.hasDifferentials) RefractDifferentials(ray, si, n, eta, &r);
    ++stats.refractedRays;
    return Li(r, weight, level, false, next, stats);
}

dvec3 WhittedIntegrator::LightThrough(const SurfaceInteraction& si, const dvec3& l, double dist,
                                      const dvec3& colour, std::size_t lightIndex,
                                      RayStats& stats) const {
    ++stats.shadowRays;
    dvec3 origin = scene.offset.Origin(si, l);
    dvec3 lightPos = si.p + dist * l;
    double len = glm::length(lightPos - origin);
    Ray shadow(origin, l, len * (1.0 - kShadowShort));
    if (!scene.transparentShadows) {
        if (lightIndex >= static_cast<std::size_t>(RayStats::kShadowCacheLights))
            return scene.aggregate.IntersectP(shadow, stats) ? dvec3(0.0) : colour;
        const Primitive*& cached = stats.shadowOccluders[lightIndex];
        if (cached) {
            ++stats.intersectionTests;
            if (cached->IntersectP(shadow)) return dvec3(0.0);
        }
        // Kept only while rays are blocked: in the light, a stale entry would cost every ray
        // one useless test.
        cached = scene.aggregate.IntersectP(shadow, stats);
        return cached ? dvec3(0.0) : colour;
    }
    // Transparent occluders filter the light and the ray goes on (POV-Ray's
    // TracePointLightShadowRay): closest hits in order, no refraction.
    dvec3 filter = colour;
    for (int segment = 0; segment < 256; ++segment) {
        Hit hit;
        hit.t = shadow.tMax;
        if (!scene.aggregate.Intersect(shadow, &hit, true, stats)) return filter;
        const Material& mat = scene.materials[hit.shape->material];
        if (mat.opaque) return dvec3(0.0);
        SurfaceInteraction occ = hit.shape->Interact(shadow, hit, false);
        if (!scene.offset.robust) occ.p = shadow(hit.t);
        occ.pTexture = mat.PigmentPoint(occ.p);
        filter *= PigmentAt(mat, occ, 0.0, stats).Transmitted();
        if (IsBlack(filter)) return dvec3(0.0);
        dvec3 o = scene.offset.Origin(occ, l);
        double remaining = glm::length(lightPos - o);
        // Stop when the occluder sits at the light itself.
        if (!(remaining > 0) || glm::dot(lightPos - o, l) <= 0) return filter;
        shadow = Ray(o, l, remaining * (1.0 - kShadowShort));
    }
    return filter;
}

}  // namespace snell::render
