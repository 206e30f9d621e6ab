#include "render/integrator.h"

#include "render/aov.h"
#include "render/differentials.h"
#include "render/inline_vector.h"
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

/// The Fresnel terms of a hit for the ray-tree recorder.
void RecordFresnel(scene::FresnelMode mode, double cosI, double eta, double r, RayNode* node) {
    FresnelTerms t = FresnelPolarized(cosI, eta);
    node->fresnel = true;
    node->fresnelMode = mode;
    node->relativeIor = eta;
    node->rs = t.rs;
    node->rp = t.rp;
    node->r = r;
}

/// A light that gets no shadow ray (behind the surface, or casting no shadows) as a node of
/// its own, so each light's share of the colour has a place in the tree.
void RecordUntracedLight(std::size_t light, const SurfaceInteraction& si, const dvec3& l,
                         double dist, const dvec3& colour, RayEnd end, RayTreeRecorder* rec) {
    rec->BeginShadow(light, Ray(si.p, l, dist), colour);
    rec->EndRay(end, end == RayEnd::Behind ? dvec3(0.0) : colour);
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
                            const InteriorStack& interiors, RayStats& stats, RayKind kind) const {
    RayTreeRecorder* rec = stats.recorder;
    if (rec) rec->BeginRay(kind, ray, level, weight, interiors);
    // POV-Ray's TraceRay: past max_trace_level or below adc_bailout the ray returns black.
    if (level >= scene.maxTraceLevel) {
        ++stats.traceLevelCutoffs;
        if (rec) rec->EndRay(RayEnd::MaxTraceLevel, dvec3(0.0));
        return dvec3(0.0);
    }
    if (weight < scene.adcBailout) {
        ++stats.bailouts;
        if (rec) rec->EndRay(RayEnd::Bailout, dvec3(0.0));
        return dvec3(0.0);
    }
    Hit hit;
    hit.t = ray.tMax;
    // no_image objects are not seen by camera rays, no_reflection ones not in reflections.
    Ray probe = ray;
    if (kind == RayKind::Camera) probe.hidden = Shape::kHiddenFromCamera;
    if (kind == RayKind::Reflected || kind == RayKind::TotalInternal)
        probe.hidden = Shape::kHiddenFromReflection;
    bool found = scene.aggregate.Intersect(probe, &hit, false, stats);
    int newLevel = continued ? level : level + 1;
    stats.maxDepth = std::max(stats.maxDepth, newLevel);
    if (!found) {
        dvec3 bg = Background(ray, stats);
        if (rec) {
            rec->Current().local = bg;
            rec->EndRay(RayEnd::Miss, bg);
        }
        return bg;
    }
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
    if (!rec) return Fogged(ray, hit.t, Shade(ray, si, weight, newLevel, interiors, stats));
    RayNode& node = rec->Current();
    node.t = hit.t;
    node.point = si.p;
    node.geometricNormal = si.n;
    node.shape = hit.shape;
    node.hasFootprint = ray.hasDifferentials;
    node.dpdx = si.dpdx;
    node.dpdy = si.dpdy;
    dvec3 c = Fogged(ray, hit.t, Shade(ray, si, weight, newLevel, interiors, stats));
    rec->EndRay(RayEnd::Hit, c);
    return c;
}

dvec3 WhittedIntegrator::Background(const Ray& ray, RayStats& stats) const {
    if (!scene.sky && scene.fogs.empty()) return scene.background;
    double len = glm::length(ray.d);
    dvec3 d = len > 0 ? ray.d / len : ray.d;
    dvec3 c = scene.background;
    if (scene.sky) {
        TextureStats ts;
        c = scene.sky->Colour(d, scene.background, scene.textures.get(), ts);
        stats.textureLookups += ts.lookups;
    }
    if (!scene.fogs.empty()) c = ApplyFogs(scene.fogs, c, ray.o, d, kFogMissDepth);
    return c;
}

dvec3 WhittedIntegrator::Fogged(const Ray& ray, double t, const dvec3& colour) const {
    if (scene.fogs.empty()) return colour;
    double len = glm::length(ray.d);
    if (!(len > 0)) return colour;
    return ApplyFogs(scene.fogs, colour, ray.o, ray.d / len, t * len);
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
    return ShadeMaterial(scene.materials[si.shape->material], ray, si, weight, level, interiors,
                         stats);
}

dvec3 WhittedIntegrator::ShadeMaterial(const Material& mat, const RayDifferential& ray,
                                       const SurfaceInteraction& si, double weight, int level,
                                       const InteriorStack& interiors, RayStats& stats) const {
    if (!mat.patterned) return ShadeLayers(mat, ray, si, weight, level, interiors, stats);
    if (mat.patterned->pattern->kind == scene::PatternKind::Average) {
        dvec3 sum(0.0);
        AverageEntries(mat.patterned->map, [&](std::size_t i, double w) {
            sum += w * ShadeMaterial(mat.entries[i], ray, si, weight * w, level, interiors, stats);
        });
        return sum;
    }
    // A texture_map shades both textures in full and blends the colours (POV-Ray).
    MapSpan span = mat.EntriesAt(si.p);
    const Material& a = mat.entries[span.lo];
    if (span.lo == span.hi) return ShadeMaterial(a, ray, si, weight, level, interiors, stats);
    const Material& b = mat.entries[span.hi];
    dvec3 ca = ShadeMaterial(a, ray, si, weight * (1.0 - span.t), level, interiors, stats);
    dvec3 cb = ShadeMaterial(b, ray, si, weight * span.t, level, interiors, stats);
    return (1.0 - span.t) * ca + span.t * cb;
}

/// What the light loop and the reflections need of one layer of a texture.
struct WhittedIntegrator::LayerShading {
    const Material* mat = nullptr;
    PigmentColour pig;
    dvec3 n{0.0};             ///< the layer's (perturbed) normal, facing the viewer
    dvec3 att{1.0};           ///< filter of the layers above times the layer's opacity
    dvec3 above{1.0};         ///< what the layers above let through
    dvec3 reflectivity{0.0};
    double reflWeight = 0.0;
};

dvec3 WhittedIntegrator::ShadeLayers(const Material& top, const RayDifferential& ray,
                                     const SurfaceInteraction& si, double weight, int level,
                                     const InteriorStack& interiors, RayStats& stats) const {
    // Distance filter: the footprint grows with the path length from the camera only.
    double width = ray.spread > 0 ? (ray.distance + si.t) * ray.spread : 0.0;
    RayTreeRecorder* rec = stats.recorder;
    const Material& shapeMat = scene.materials[si.shape->material];
    if (stats.aovs && top.HasPattern() && &top == &shapeMat)
        RecordLookupFootprint(top, scene.textureFilter, si, width, stats.aovs);
    // POV-Ray shades with the normal turned towards the viewer, then perturbed by each layer's
    // normal pattern (lighting, highlights, reflection and refraction all use it).
    dvec3 facing = glm::dot(si.n, ray.d) > 0 ? -si.n : si.n;

    // The layers from the top down while they let enough through (POV-Ray's layered texture:
    // a lower layer is filtered by the ones above it; reflections are not).
    InlineVector<LayerShading, 2> layers;
    dvec3 filCol(1.0);
    double trans = 1.0;
    dvec3 colour(0.0);
    for (std::size_t i = 0; i <= top.below.size() && (i == 0 || trans > scene.adcBailout); ++i) {
        const Material& mat = i == 0 ? top : top.below[i - 1];
        const scene::Finish& fin = mat.Finish();
        LayerShading L;
        L.mat = &mat;
        if (&mat == &shapeMat || !mat.HasPattern()) {
            L.pig = PigmentAt(mat, si, width, stats);
        } else {
            SurfaceInteraction lsi = si;
            lsi.pTexture = mat.PigmentPoint(si.p);
            L.pig = PigmentAt(mat, lsi, width, stats);
        }
        L.n = facing;
        if (mat.normal) {
            L.n = PerturbNormal(*mat.normal, mat.normalPlacement, si.p, facing);
            ++stats.normalPerturbations;
        }
        double cosI = std::clamp(-glm::dot(ray.d, L.n), 0.0, 1.0);
        if (rec && i == 0) {
            RayNode& node = rec->Current();
            node.shadingNormal = L.n;
            node.cosI = cosI;
            if (mat.HasPattern())
                node.lookupFootprint = PatternFootprint(mat, scene.textureFilter, si, width);
        }
        L.reflWeight = weight * trans;
        if (mat.reflective) L.reflectivity = Reflectivity(mat, cosI, L.pig, interiors, si, &L.reflWeight, rec);
        // The layer's own brightness is reduced by its transparency (3.7: opacity).
        const PigmentColour& pig = L.pig;
        double opacity = scene.languageVersion < 3.7
                             ? 1.0 - (pig.filter * MaxComponent(pig.rgb) + pig.transmit)
                             : 1.0 - pig.filter - pig.transmit;
        L.above = filCol;
        L.att = filCol * opacity;
        colour += pig.rgb * fin.ambient * scene.ambientLight * L.att + pig.rgb * fin.emission * L.att;
        // What the layer lets through (filter tints, transmit does not).
        filCol *= pig.Transmitted();
        if (fin.conserveEnergy && mat.reflective)
            filCol *= glm::min(dvec3(1.0), dvec3(1.0) - L.reflectivity);
        trans = std::min(1.0, std::abs(Greyscale(filCol)));
        layers.push_back(L);
    }
    if (rec) {
        rec->Current().local = colour;
        rec->Current().reflectivity = layers[0].reflectivity;
    }

    bool lit = false;
    for (const LayerShading& L : layers) {
        const scene::Finish& f = L.mat->Finish();
        lit = lit || f.diffuse != 0 || f.specular != 0 || f.phong != 0;
    }
    if (lit) Lights(layers.data(), layers.size(), si, ray, stats, colour);

    bool tir = false;
    if (trans > scene.adcBailout) {
        double w1 = MaxAbsComponent(filCol);
        dvec3 transmitted =
            Refract(ray, si, layers[0].n, weight * w1, level, interiors, &tir, stats);
        // Total internal reflection is not filtered by the surface colour (POV-Ray).
        colour += tir ? transmitted : transmitted * filCol;
        if (rec) {
            rec->LastEnded().factor = tir ? dvec3(1.0) : filCol;
            if (!tir) rec->Current().transmission = filCol;
        }
    }
    if (tir) return colour;
    for (const LayerShading& L : layers) {
        if (!NonZero(L.reflectivity)) continue;
        dvec3 rc = Reflect(ray, si, L.n, L.reflWeight, level, interiors, stats);
        if (rec) rec->LastEnded().factor = L.reflectivity;
        dvec3 linear = rc;
        double exponent = L.mat->reflectExponent;
        if (exponent != 1.0) {
            rc = dvec3(std::pow(std::max(rc.x, 0.0), exponent),
                       std::pow(std::max(rc.y, 0.0), exponent),
                       std::pow(std::max(rc.z, 0.0), exponent));
        }
        colour += L.reflectivity * rc;
        // reflection^(1/exponent) is not linear in the child: the difference stays here.
        if (rec && exponent != 1.0) rec->Current().local += L.reflectivity * (rc - linear);
    }
    return colour;
}

dvec3 WhittedIntegrator::Reflectivity(const Material& mat, double cosI, const PigmentColour& pig,
                                      const InteriorStack& interiors, const SurfaceInteraction& si,
                                      double* reflWeight, RayTreeRecorder* rec) const {
    // ComputeReflectivity, and the weight of the reflected ray.
    const scene::Finish& fin = mat.Finish();
    const scene::Reflection& refl = fin.reflection;
    dvec3 reflectivity(0.0);
    if (refl.fresnel) {
        double eta = RelativeIor(interiors, si.shape->interiorId, mat.ior);
        double f = FresnelReflectance(fin.fresnelMode, cosI, eta);
        reflectivity = f * refl.max + (1.0 - f) * refl.min;
        *reflWeight *= MaxComponent(reflectivity);
        if (rec) RecordFresnel(fin.fresnelMode, cosI, eta, f, &rec->Current());
    } else {
        *reflWeight *= std::max(MaxComponent(refl.max), MaxComponent(refl.min));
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
    return reflectivity;
}

void WhittedIntegrator::Lights(const LayerShading* layers, std::size_t count,
                               const SurfaceInteraction& si, const RayDifferential& ray,
                               RayStats& stats, dvec3& colour) const {
    RayTreeRecorder* rec = stats.recorder;
    for (std::size_t li = 0; li < scene.lights.size(); ++li) {
        const RenderLight& light = scene.lights[li];
        dvec3 l;
        double dist;
        if (light.parallel) {
            // Parallel light arrives along one direction; shadow rays end at the plane
            // through the light perpendicular to it, and points beyond that plane are lit
            // unshadowed (measured).
            l = -light.axis;
            dist = glm::dot(light.position - si.p, l);
        } else {
            dvec3 toLight = light.position - si.p;
            dist = glm::length(toLight);
            if (!(dist > 0) || !std::isfinite(dist)) continue;
            l = toLight / dist;
        }
        // The light after its cone and its shadow rays, found for the first layer it lights.
        bool traced = false, dark = false;
        dvec3 lc = light.colour;
        dvec3 before = colour;
        for (std::size_t k = 0; k < count && !dark; ++k) {
            const LayerShading& L = layers[k];
            const scene::Finish& fin = L.mat->Finish();
            if (fin.diffuse == 0 && fin.specular == 0 && fin.phong == 0) continue;
            double cosL = glm::dot(L.n, l);
            // double_illuminate: a light behind the surface lights it as if from the front.
            dvec3 nl = L.n;
            if (cosL < -kPovEpsilon && si.shape->doubleIlluminate) {
                nl = -L.n;
                cosL = -cosL;
            }
            if (cosL < kPovEpsilon) {  // light behind the surface
                if (rec && k == 0 && !traced)
                    RecordUntracedLight(li, si, l, dist, light.colour, RayEnd::Behind, rec);
                continue;
            }
            if (!traced) {
                traced = true;
                if (light.spot || light.fadePower > 0) {
                    double a = light.Attenuation(l, dist);
                    if (!(a > 0)) {  // outside the spotlight's cone: no light, no shadow ray
                        if (rec)
                            RecordUntracedLight(li, si, l, dist, dvec3(0.0), RayEnd::Behind, rec);
                        dark = true;
                        continue;
                    }
                    lc *= a;
                }
                if (scene.shadows && !light.shadowless && dist > 0)
                    lc = LightThrough(si, l, dist, lc, li, stats);
                else if (rec)
                    RecordUntracedLight(li, si, l, dist, lc, RayEnd::Unshadowed, rec);
                if (IsBlack(lc)) dark = true;
                if (dark) continue;
            }
            const PigmentColour& pig = L.pig;
            if (fin.diffuse > 0)
                colour += DiffuseIntensity(fin.diffuse, fin.brilliance, cosL) * L.att * pig.rgb * lc;
            // POV-Ray's shadowless lights are fill lights: no highlights.
            double highlight = 0;
            if (!light.shadowless && fin.phong > 0)
                highlight += PhongIntensity(fin.phong, fin.phongSize, ray.d, nl, l);
            if (!light.shadowless && fin.specular > 0)
                highlight += SpecularIntensity(fin.specular, L.mat->specularExponent, ray.d, nl, l);
            if (highlight > 0) {
                // Highlights are filtered by the layers above, not by the layer's opacity.
                if (fin.metallic > 0) {
                    double f = MetallicFresnel(cosL);
                    colour += highlight * lc * L.above *
                              (dvec3(1.0) + fin.metallic * (1.0 - f) * (pig.rgb - dvec3(1.0)));
                } else {
                    colour += highlight * lc * L.above;
                }
            }
        }
        // The light's share goes to its shadow-ray node (the one that ended last).
        if (rec && traced && !dark) rec->LastEnded().local = colour - before;
    }
}

dvec3 WhittedIntegrator::Reflect(const RayDifferential& ray, const SurfaceInteraction& si,
                                 const dvec3& n, double weight, int level,
                                 const InteriorStack& interiors, RayStats& stats,
                                 RayKind kind) const {
    dvec3 dir = ray.d - 2.0 * glm::dot(ray.d, n) * n;
    // A perturbed normal can send the ray into the surface: then POV-Ray reflects about the
    // geometric normal instead (if the ray also went behind the perturbed one), or mirrors the
    // ray back out.
    dvec3 raw = glm::dot(si.n, ray.d) > 0 ? -si.n : si.n;
    if (double below = glm::dot(dir, raw); below < 0) {
        if (glm::dot(dir, n) < 0)
            dir = ray.d - 2.0 * glm::dot(ray.d, raw) * raw;
        else
            dir -= 2.0 * below * raw;
    }
    dir = SafeNormalize(dir, n);
    RayDifferential r(scene.offset.Origin(si, dir), dir);
    SpawnedFrom(ray, si, &r);
    if (ray.hasDifferentials) ReflectDifferentials(ray, si, n, &r);
    ++stats.reflectedRays;
    return Li(r, weight, level, false, interiors, stats, kind);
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
    if (stats.recorder) stats.recorder->Current().refractionEta = eta;
    if (std::abs(eta - 1.0) < kPovEpsilon) {
        // Same medium on both sides: straight through, without using a trace level.
        RayDifferential r(scene.offset.Origin(si, ray.d), ray.d);
        SpawnedFrom(ray, si, &r);
        if (ray.hasDifferentials) ContinueDifferentials(ray, si, &r);
        ++stats.transmittedRays;
        return Li(r, weight, level, true, next, stats, RayKind::Transmitted);
    }
    double cosI = std::clamp(-glm::dot(ray.d, n), 0.0, 1.0);
    double k = 1.0 + eta * eta * (cosI * cosI - 1.0);
    if (k < 0) {
        // Total internal reflection: the refracted weight goes into a reflected ray.
        *tir = true;
        ++stats.totalInternalReflections;
        return Reflect(ray, si, n, weight, level, interiors, stats, RayKind::TotalInternal);
    }
    double t = eta * cosI - std::sqrt(k);
    dvec3 dir = SafeNormalize(eta * ray.d + t * n, ray.d);
    RayDifferential r(scene.offset.Origin(si, dir), dir);
    SpawnedFrom(ray, si, &r);
    if (ray.hasDifferentials) RefractDifferentials(ray, si, n, eta, &r);
    ++stats.refractedRays;
    return Li(r, weight, level, false, next, stats, RayKind::Refracted);
}

dvec3 WhittedIntegrator::Transmittance(const Material& mat, SurfaceInteraction& si,
                                       RayStats& stats) const {
    if (mat.patterned && mat.patterned->pattern->kind == scene::PatternKind::Average) {
        dvec3 sum(0.0);
        AverageEntries(mat.patterned->map, [&](std::size_t i, double w) {
            sum += w * Transmittance(mat.entries[i], si, stats);
        });
        return sum;
    }
    if (mat.patterned) {
        MapSpan span = mat.EntriesAt(si.p);
        dvec3 a = Transmittance(mat.entries[span.lo], si, stats);
        if (span.lo == span.hi) return a;
        return (1.0 - span.t) * a + span.t * Transmittance(mat.entries[span.hi], si, stats);
    }
    si.pTexture = mat.PigmentPoint(si.p);
    dvec3 t = PigmentAt(mat, si, 0.0, stats).Transmitted();
    for (const Material& layer : mat.below) {
        si.pTexture = layer.PigmentPoint(si.p);
        t *= PigmentAt(layer, si, 0.0, stats).Transmitted();
    }
    return t;
}

dvec3 WhittedIntegrator::LightThrough(const SurfaceInteraction& si, const dvec3& l, double dist,
                                      const dvec3& colour, std::size_t lightIndex,
                                      RayStats& stats) const {
    ++stats.shadowRays;
    dvec3 origin = scene.offset.Origin(si, l);
    dvec3 lightPos = si.p + dist * l;
    double len = glm::length(lightPos - origin);
    Ray shadow(origin, l, len * (1.0 - kShadowShort));
    RayTreeRecorder* rec = stats.recorder;
    if (rec) rec->BeginShadow(lightIndex, shadow, colour);
    // What reached the surface, and what stopped the ray (for the recorder).
    auto done = [&](const dvec3& arriving, const Primitive* blocker) {
        if (rec) {
            rec->Current().blocker = blocker;
            RayEnd end = IsBlack(arriving)    ? RayEnd::Blocked
                         : arriving == colour ? RayEnd::Lit
                                              : RayEnd::Filtered;
            rec->EndRay(end, arriving);
        }
        return arriving;
    };
    if (!scene.transparentShadows) {
        if (lightIndex >= static_cast<std::size_t>(RayStats::kShadowCacheLights)) {
            const Primitive* blocker = scene.aggregate.IntersectP(shadow, stats);
            return done(blocker ? dvec3(0.0) : colour, blocker);
        }
        const Primitive*& cached = stats.shadowOccluders[lightIndex];
        if (cached) {
            ++stats.intersectionTests;
            if (cached->IntersectP(shadow)) return done(dvec3(0.0), cached);
        }
        // Kept only while rays are blocked: in the light, a stale entry would cost every ray
        // one useless test.
        cached = scene.aggregate.IntersectP(shadow, stats);
        return done(cached ? dvec3(0.0) : colour, cached);
    }
    // Transparent occluders filter the light and the ray goes on (POV-Ray's
    // TracePointLightShadowRay): closest hits in order, no refraction.
    dvec3 filter = colour;
    for (int segment = 0; segment < 256; ++segment) {
        Hit hit;
        hit.t = shadow.tMax;
        if (!scene.aggregate.Intersect(shadow, &hit, true, stats)) return done(filter, nullptr);
        const Material& mat = scene.materials[hit.shape->material];
        if (mat.opaque) return done(dvec3(0.0), hit.shape);
        SurfaceInteraction occ = hit.shape->Interact(shadow, hit, false);
        if (!scene.offset.robust) occ.p = shadow(hit.t);
        filter *= Transmittance(mat, occ, stats);
        if (rec) rec->Current().occluders.push_back(ShadowOccluder{hit.t, hit.shape, filter});
        if (IsBlack(filter)) return done(dvec3(0.0), hit.shape);
        dvec3 o = scene.offset.Origin(occ, l);
        double remaining = glm::length(lightPos - o);
        // Stop when the occluder sits at the light itself.
        if (!(remaining > 0) || glm::dot(lightPos - o, l) <= 0) return done(filter, nullptr);
        shadow = Ray(o, l, remaining * (1.0 - kShadowShort));
    }
    return done(filter, nullptr);
}

}  // namespace snell::render
