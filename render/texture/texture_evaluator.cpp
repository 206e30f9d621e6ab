#include "render/texture/texture_evaluator.h"

#include "render/texture/image_mapping.h"
#include "render/texture/image_texture.h"

#include <glm/mat3x3.hpp>
#include <glm/matrix.hpp>
#include <glm/vec4.hpp>

#include <algorithm>
#include <cmath>
#include <sstream>
#include <unordered_map>

namespace snell::render {

namespace {

/// POV-Ray's colour for points off an image map.
scene::Colour Clear() {
    scene::Colour c;
    c.rgb = glm::dvec3(1.0);
    c.transmit = 1.0;
    return c;
}

scene::Colour Blend(const scene::Colour& a, const scene::Colour& b, double t) {
    // Point samples return the colours exactly (a + (b - a) * 1 need not round to b): texture
    // filter none must give POV-Ray-parity renders the very bits of the unfiltered core.
    if (t <= 0.0) return a;
    if (t >= 1.0) return b;
    scene::Colour c;
    c.rgb = a.rgb + (b.rgb - a.rgb) * t;
    c.filter = a.filter + (b.filter - a.filter) * t;
    c.transmit = a.transmit + (b.transmit - a.transmit) * t;
    return c;
}

scene::Colour Finite(scene::Colour c) {
    for (int i = 0; i < 3; ++i)
        if (!std::isfinite(c.rgb[i])) c.rgb[i] = 0.0;
    if (!std::isfinite(c.filter)) c.filter = 0.0;
    if (!std::isfinite(c.transmit)) c.transmit = 0.0;
    return c;
}

bool IsFinite(const glm::dvec3& v) {
    return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

ImageInterpolation InterpolationOf(int interpolate) {
    switch (interpolate) {
        case 2:
            return ImageInterpolation::Bilinear;
        case 3:
            return ImageInterpolation::Bicubic;
        case 4:
            return ImageInterpolation::Bilinear;  // normalized distance: nearest relative
        default:
            return ImageInterpolation::Nearest;
    }
}

bool IsFiltered(scene::TextureFilter f) { return f != scene::TextureFilter::None; }

/// The context seen from a pigment placed by `textureFromPigment` inside the current one.
TextureContext Placed(const TextureContext& ctx, const scene::Transform& textureFromPigment) {
    if (textureFromPigment.IsIdentity()) return ctx;
    TextureContext c = ctx;
    const glm::dmat4& inv = textureFromPigment.Inverse();
    glm::dmat3 linear(inv);
    c.p = glm::dvec3(inv * glm::dvec4(ctx.p, 1.0));
    c.dpdx = linear * ctx.dpdx;
    c.dpdy = linear * ctx.dpdy;
    // Normals map by the transpose of the forward map's linear part.
    c.n = glm::transpose(glm::dmat3(textureFromPigment.Matrix())) * ctx.n;
    return c;
}

/// Every image_map a pigment uses, pigment_map entries included.
void CollectImages(const scene::Pigment& p, std::vector<const scene::ImageMap*>& out) {
    if (p.kind == scene::PigmentKind::ImageMap && p.image) out.push_back(p.image.get());
    if (p.pigmentMap)
        for (const scene::PigmentMapEntry& e : p.pigmentMap->entries) CollectImages(e.pigment, out);
}

void CollectImages(const scene::Texture& t, std::vector<const scene::ImageMap*>& out) {
    CollectImages(t.pigment, out);
    for (const scene::TextureMapEntry& e : t.map)
        if (e.texture) CollectImages(*e.texture, out);
    for (const auto& layer : t.layers)
        if (layer) CollectImages(*layer, out);
}

}  // namespace

void TextureStats::Merge(const TextureStats& other) {
    lookups += other.lookups;
    filteredLookups += other.filteredLookups;
    footprintSum += other.footprintSum;
}

std::string TextureStats::ToString() const {
    std::ostringstream out;
    out << "TextureStats{lookups " << lookups << " filtered " << filteredLookups << " footprintSum "
        << footprintSum << "}";
    return out.str();
}

scene::TextureFilter EffectiveTextureFilter(scene::TextureFilter commandLine,
                                            scene::TextureFilter sceneSetting) {
    if (commandLine != scene::TextureFilter::Default) return commandLine;
    if (sceneSetting != scene::TextureFilter::Default) return sceneSetting;
    return scene::TextureFilter::Differentials;
}

bool NeedsDifferentials(const scene::Pigment& pigment, scene::TextureFilter filter) {
    // Procedural patterns are point-sampled for now: no footprint to carry for them.
    if (pigment.kind == scene::PigmentKind::Solid || pigment.kind == scene::PigmentKind::Pattern)
        return false;
    return filter == scene::TextureFilter::Differentials || filter == scene::TextureFilter::Default;
}

bool NeedsDistanceWidth(const scene::Pigment& pigment, scene::TextureFilter filter) {
    return pigment.kind != scene::PigmentKind::Solid &&
           pigment.kind != scene::PigmentKind::Pattern && filter == scene::TextureFilter::Distance;
}

struct TextureEvaluator::Impl {
    TextureEvaluatorOptions options;
    std::unique_ptr<ImageTextures> images;
    /// Image id per ImageMap node (scene nodes are shared and immutable during a render).
    std::unordered_map<const scene::ImageMap*, int> imageIds;
    std::size_t distinctFiles = 0;

    scene::Colour Checker(const scene::Pigment& pigment, const TextureContext& ctx,
                          TextureStats& stats) const;
    scene::Colour Image(const scene::Pigment& pigment, const TextureContext& ctx,
                        TextureStats& stats) const;
};

TextureEvaluator::TextureEvaluator() : impl(std::make_unique<Impl>()) {}
TextureEvaluator::~TextureEvaluator() = default;

std::size_t TextureEvaluator::ImageCount() const { return impl->distinctFiles; }

std::unique_ptr<TextureEvaluator> TextureEvaluator::Create(const scene::Scene& scene,
                                                           support::Diagnostics& diags,
                                                           const TextureEvaluatorOptions& options) {
    std::unique_ptr<TextureEvaluator> evaluator(new TextureEvaluator());
    Impl& impl = *evaluator->impl;
    impl.options = options;

    std::vector<const scene::ImageMap*> maps;
    auto visit = [&](const scene::Object& object, auto& self) -> void {
        if (object.texture) CollectImages(*object.texture, maps);
        if (const scene::Csg* csg = object.AsCsg())
            for (const scene::Object& child : csg->children) self(child, self);
    };
    for (const scene::Object& object : scene.objects) visit(object, visit);
    if (scene.skySphere)
        for (const scene::Pigment& p : scene.skySphere->pigments) CollectImages(p, maps);
    if (maps.empty()) return evaluator;

    ImageTextureOptions imageOptions;
    imageOptions.cacheDir = options.cacheDir;
    imageOptions.workingGamma = scene.globals.assumedGamma;
    impl.images = std::make_unique<ImageTextures>(imageOptions);
    std::unordered_map<std::string, int> idByPath;
    bool failed = false;
    for (const scene::ImageMap* map : maps) {
        if (impl.imageIds.count(map)) continue;
        if (map->resolvedPath.empty()) {
            diags.Error(map->range, "image_map file '" + map->path + "' was not found");
            failed = true;
            impl.imageIds[map] = -1;
            continue;
        }
        auto known = idByPath.find(map->resolvedPath);
        if (known != idByPath.end()) {
            impl.imageIds[map] = known->second;
            continue;
        }
        std::string error;
        int id = impl.images->Load(map->resolvedPath, &error);
        if (id < 0) {
            diags.Error(map->range, error);
            failed = true;
        }
        impl.imageIds[map] = id;
        idByPath[map->resolvedPath] = id;
    }
    impl.distinctFiles = 0;
    for (const auto& [path, id] : idByPath)
        if (id >= 0) ++impl.distinctFiles;
    if (failed) return nullptr;
    return evaluator;
}

scene::Colour TextureEvaluator::Evaluate(const scene::Pigment& pigment, const TextureContext& ctx,
                                         TextureStats& stats) const {
    switch (pigment.kind) {
        case scene::PigmentKind::Solid:
            return Finite(pigment.colour);
        case scene::PigmentKind::Checker:
            return Finite(impl->Checker(pigment, ctx, stats));
        case scene::PigmentKind::ImageMap:
            return Finite(impl->Image(pigment, ctx, stats));
        case scene::PigmentKind::Pattern:
            ++stats.lookups;
            if (pigment.pigmentMap && pigment.pattern) return Finite(MapPigment(pigment, ctx, stats));
            return Finite(PatternColour(pigment, ctx.p));
    }
    return Finite(pigment.colour);
}

scene::Colour TextureEvaluator::MapPigment(const scene::Pigment& pigment, const TextureContext& ctx,
                                           TextureStats& stats) const {
    const auto& entries = pigment.pigmentMap->entries;
    if (entries.empty()) return {};
    const scene::Pattern& pat = *pigment.pattern;
    if (pat.kind == scene::PatternKind::Average) {
        scene::Colour sum;
        AverageEntries(entries, [&](std::size_t i, double w) {
            const scene::Pigment& e = entries[i].pigment;
            scene::Colour c = Evaluate(e, Placed(ctx, e.textureFromPigment), stats);
            sum.rgb += w * c.rgb;
            sum.filter += w * c.filter;
            sum.transmit += w * c.transmit;
        });
        return sum;
    }
    MapSpan span = PatternSpan(pat.kind, entries, PatternValue(pat, ctx.p));
    // The entries see the point the pattern's warps moved (POV-Ray), in their own placement.
    TextureContext warped = ctx;
    warped.p = WarpedPoint(pat, ctx.p);
    auto at = [&](std::size_t i) {
        const scene::Pigment& e = entries[i].pigment;
        return Evaluate(e, Placed(warped, e.textureFromPigment), stats);
    };
    scene::Colour a = at(span.lo);
    if (span.lo == span.hi) return a;
    return Blend(a, at(span.hi), span.t);
}

scene::Colour TextureEvaluator::Impl::Checker(const scene::Pigment& pigment,
                                              const TextureContext& ctx,
                                              TextureStats& stats) const {
    ++stats.lookups;
    if (!IsFiltered(ctx.filter))
        return Blend(pigment.checker[0], pigment.checker[1], CheckerPoint(ctx.p));
    Footprint fp = FootprintOf(ctx);
    if (fp.IsPoint()) return Blend(pigment.checker[0], pigment.checker[1], CheckerPoint(ctx.p));
    glm::dvec3 h = CheckerHalfWidths(fp, options.checkerFilter);
    ++stats.filteredLookups;
    stats.footprintSum += 2.0 * std::max({h.x, h.y, h.z});
    return Blend(pigment.checker[0], pigment.checker[1],
                 CheckerFootprintMean(ctx.p, fp, h, options.checkerFilter));
}

scene::Colour TextureEvaluator::Impl::Image(const scene::Pigment& pigment,
                                            const TextureContext& ctx, TextureStats& stats) const {
    const scene::ImageMap* map = pigment.image.get();
    if (!map || !images) return Clear();
    auto found = imageIds.find(map);
    if (found == imageIds.end() || found->second < 0) return Clear();
    int id = found->second;
    ++stats.lookups;

    ImageProjection projection = ProjectionFromMapType(map->mapType);
    ImageLookup q;
    q.wraps = WrapsOf(projection, map->once);
    q.once = map->once;
    q.interpolation = InterpolationOf(map->interpolate);
    Footprint fp = FootprintOf(ctx);
    ImageSample sample;
    if (!IsFinite(ctx.p)) {
        // Nowhere in particular: the image's mean, the limit of a footprint covering it all.
        q.mode = ImageFilterMode::Anisotropic;
        q.wraps = {ImageWrap::Periodic, ImageWrap::Periodic};
        q.u = q.v = 0.5;
        q.dudx = q.dvdy = 1.0;
        sample = images->Lookup(id, q);
    } else {
        ImageCoords c = MapImagePoint(projection, map->once, ctx.p);
        if (!IsFiltered(ctx.filter) || fp.IsPoint()) {
            if (!c.onMap) return Clear();
            q.mode = ImageFilterMode::Point;
            q.u = c.u;
            q.v = c.v;
            sample = images->Lookup(id, q);
        } else {
            q.mode = ctx.filter == scene::TextureFilter::Distance ? ImageFilterMode::Isotropic
                                                                  : ImageFilterMode::Anisotropic;
            q.u = c.u;
            q.v = c.v;
            q.dudx = glm::dot(c.gradU, fp.dpdx);
            q.dvdx = glm::dot(c.gradV, fp.dpdx);
            q.dudy = glm::dot(c.gradU, fp.dpdy);
            q.dvdy = glm::dot(c.gradV, fp.dpdy);
            if (fp.cube > 0.0) {
                // No tangent plane known: an isotropic footprint of the cube's size along
                // each image axis.
                q.dudx = fp.cube * glm::length(c.gradU);
                q.dvdy = fp.cube * glm::length(c.gradV);
            }
            // Undefined coordinates (on an axis) are clear, as POV-Ray. Off a `once` image
            // the footprint may still reach it: Lookup decides.
            if (!c.defined) return Clear();
            sample = images->Lookup(id, q);
            if (sample.filtered) {
                ++stats.filteredLookups;
                stats.footprintSum += sample.footprintTexels;
            }
        }
    }
    scene::Colour colour;
    colour.rgb = sample.rgb;
    colour.transmit = 1.0 - sample.alpha + map->transmitAll;
    colour.filter = map->filterAll;
    return colour;
}

}  // namespace snell::render
