#include "app/ray_tree_output.h"

#include "app/image_text.h"
#include "render/shape.h"

#include <fmt/format.h>
#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>
#include <glm/matrix.hpp>
#include <nlohmann/json.hpp>

#include <cctype>
#include <cmath>
#include <filesystem>
#include <vector>

namespace snell::app {

using render::RayEnd;
using render::RayKind;
using render::RayNode;
using render::RayTreeRecorder;
using Json = nlohmann::json;

namespace {

std::string V(const glm::dvec3& v) { return fmt::format("<{:.6g}, {:.6g}, {:.6g}>", v.x, v.y, v.z); }

Json J(const glm::dvec3& v) { return Json::array({v.x, v.y, v.z}); }

/// Children of each node, in the order they were traced.
std::vector<std::vector<int>> ChildLists(const RayTreeRecorder& rec) {
    std::vector<std::vector<int>> kids(rec.Nodes().size());
    for (std::size_t i = 0; i < rec.Nodes().size(); ++i)
        if (rec.Nodes()[i].parent >= 0) kids[rec.Nodes()[i].parent].push_back(static_cast<int>(i));
    return kids;
}

bool IsShadow(const RayNode& n) { return n.kind == RayKind::Shadow; }

/// The footprint's longer edge (world units).
double FootprintWidth(const RayNode& n) {
    return std::max(glm::length(n.dpdx), glm::length(n.dpdy));
}

std::string InteriorText(const RayNode& n) {
    if (n.interiors.empty()) return "none (in the air, ior 1)";
    std::string s;
    for (const auto& [id, ior] : n.interiors)
        s += fmt::format("{}#{} (ior {:.6g})", s.empty() ? "" : " > ", id, ior);
    return s;
}

/// The first line of a node: kind, level, how it ended.
std::string Headline(const RayNode& n, const RayTreeContext& ctx) {
    if (IsShadow(n)) {
        std::string s = fmt::format("shadow ray to light {}: {}", n.light + 1, RayEndName(n.end));
        if (n.end == RayEnd::Blocked && n.blocker)
            s += " by " + DescribePrimitive(n.blocker, ctx);
        if (n.end == RayEnd::Unshadowed) s += " (no shadow ray traced)";
        if (n.end == RayEnd::Behind) s += " (the light is behind the surface; no ray traced)";
        return s;
    }
    std::string s = fmt::format("{} ray, level {}, weight {:.4g}: ", RayKindName(n.kind), n.level,
                                n.weight);
    switch (n.end) {
        case RayEnd::Hit:
            return s + fmt::format("hits {} at t = {:.6g}", DescribePrimitive(n.shape, ctx), n.t);
        case RayEnd::Miss:
            return s + "misses everything: the background";
        case RayEnd::MaxTraceLevel:
            return s + "not traced, past max_trace_level (black)";
        case RayEnd::Bailout:
            return s + "not traced, weight below adc_bailout (black)";
        default:
            return s + RayEndName(n.end);
    }
}

void TextNode(const RayTreeRecorder& rec, const std::vector<std::vector<int>>& kids, int i,
              const std::string& indent, const RayTreeContext& ctx, std::string* out) {
    const RayNode& n = rec.Nodes()[i];
    *out += indent + Headline(n, ctx) + "\n";
    std::string d = indent + "    ";
    auto line = [&](const std::string& text) { *out += d + text + "\n"; };
    if (IsShadow(n)) {
        line("from " + V(n.origin) + " towards " + V(n.direction) +
             fmt::format(", length {:.6g}", n.tMax));
        for (const render::ShadowOccluder& o : n.occluders)
            line(fmt::format("through {} at t = {:.6g}: light left {}",
                             DescribePrimitive(o.shape, ctx), o.t, V(o.filter)));
        line("light " + V(n.lightColour) + ", arriving " + V(n.arriving));
        line("adds " + V(n.local) + ", contributes " + V(n.contribution));
        return;
    }
    line("origin " + V(n.origin) + " direction " + V(n.direction));
    line("inside: " + InteriorText(n));
    if (n.end == RayEnd::Hit) {
        line("point " + V(n.point) + ", normal " + V(n.geometricNormal) + " (shading " +
             V(n.shadingNormal) + fmt::format("), cos {:.6g}", n.cosI));
        if (n.hasFootprint)
            line("footprint dpdx " + V(n.dpdx) + " dpdy " + V(n.dpdy) +
                 fmt::format(" (width {:.4g} world units)", FootprintWidth(n)));
        if (n.lookupFootprint > 0)
            line(fmt::format("texture lookup footprint {:.4g} (pigment units)", n.lookupFootprint));
        if (n.fresnel)
            line(fmt::format("fresnel {}: relative ior {:.6g}, Rs {:.6g}, Rp {:.6g}, R {:.6g}",
                             scene::FresnelModeName(n.fresnelMode), n.relativeIor, n.rs, n.rp,
                             n.r));
        if (n.reflectivity != glm::dvec3(0.0)) line("reflected ray weight " + V(n.reflectivity));
        if (n.transmission != glm::dvec3(0.0))
            line("transmitted ray weight " + V(n.transmission) +
                 fmt::format(", refraction eta (n_in / n_out) {:.6g}", n.refractionEta));
    }
    line("adds " + V(n.local) + ", returns " + V(n.radiance) + ", contributes " +
         V(n.contribution));
    for (int k : kids[i]) TextNode(rec, kids, k, indent + "  ", ctx, out);
}

Json JsonNode(const RayTreeRecorder& rec, const std::vector<std::vector<int>>& kids, int i,
              const RayTreeContext& ctx) {
    const RayNode& n = rec.Nodes()[i];
    Json j;
    j["kind"] = RayKindName(n.kind);
    j["end"] = RayEndName(n.end);
    j["level"] = n.level;
    j["origin"] = J(n.origin);
    j["direction"] = J(n.direction);
    j["local"] = J(n.local);
    j["factor"] = J(n.factor);
    j["contribution"] = J(n.contribution);
    if (IsShadow(n)) {
        j["light"] = n.light;
        j["length"] = n.tMax;
        j["lightColour"] = J(n.lightColour);
        j["arriving"] = J(n.arriving);
        if (n.blocker) j["blockedBy"] = DescribePrimitive(n.blocker, ctx);
        Json occ = Json::array();
        for (const render::ShadowOccluder& o : n.occluders)
            occ.push_back({{"object", DescribePrimitive(o.shape, ctx)},
                           {"t", o.t},
                           {"lightLeft", J(o.filter)}});
        j["occluders"] = occ;
        return j;
    }
    j["weight"] = n.weight;
    j["radiance"] = J(n.radiance);
    Json interiors = Json::array();
    for (const auto& [id, ior] : n.interiors) interiors.push_back({{"id", id}, {"ior", ior}});
    j["interiors"] = interiors;
    if (n.end == RayEnd::Hit) {
        j["t"] = n.t;
        j["object"] = DescribePrimitive(n.shape, ctx);
        j["point"] = J(n.point);
        j["normal"] = {{"geometric", J(n.geometricNormal)}, {"shading", J(n.shadingNormal)}};
        j["cosIncidence"] = n.cosI;
        if (n.hasFootprint)
            j["footprint"] = {{"dpdx", J(n.dpdx)}, {"dpdy", J(n.dpdy)}, {"width", FootprintWidth(n)}};
        if (n.lookupFootprint > 0) j["lookupFootprint"] = n.lookupFootprint;
        if (n.fresnel)
            j["fresnel"] = {{"mode", scene::FresnelModeName(n.fresnelMode)},
                            {"relativeIor", n.relativeIor},
                            {"Rs", n.rs},
                            {"Rp", n.rp},
                            {"R", n.r}};
        j["reflectivity"] = J(n.reflectivity);
        j["transmission"] = J(n.transmission);
        j["refractionEta"] = n.refractionEta;
    }
    Json children = Json::array();
    for (int k : kids[i]) children.push_back(JsonNode(rec, kids, k, ctx));
    j["children"] = children;
    return j;
}

/// Overlay and DOT colours by ray kind (linear RGB).
glm::vec3 KindColour(const RayNode& n) {
    switch (n.kind) {
        case RayKind::Camera:
            return {1.0f, 1.0f, 1.0f};
        case RayKind::Reflected:
            return {0.0f, 0.8f, 1.0f};
        case RayKind::Refracted:
            return {1.0f, 0.45f, 0.0f};
        case RayKind::Transmitted:
            return {1.0f, 0.9f, 0.1f};
        case RayKind::TotalInternal:
            return {1.0f, 0.0f, 0.9f};
        case RayKind::Shadow:
            return n.end == RayEnd::Blocked ? glm::vec3(1.0f, 0.0f, 0.0f)
                                            : glm::vec3(0.2f, 1.0f, 0.2f);
    }
    return glm::vec3(1.0f);
}

std::string DotColour(const RayNode& n) {
    glm::vec3 c = KindColour(n);
    auto b = [](float v) { return static_cast<int>(std::lround(std::clamp(v, 0.0f, 1.0f) * 200)); };
    return fmt::format("#{:02x}{:02x}{:02x}", b(c.x), b(c.y), b(c.z));
}

std::string DotEscape(const std::string& s) {
    std::string out;
    for (char c : s) {
        if (c == '"' || c == '\\') out += '\\';
        out += c;
    }
    return out;
}

}  // namespace

std::string DescribePrimitive(const render::Primitive* p, const RayTreeContext& ctx) {
    if (!p) return "";
    if (ctx.primitives && ctx.sources) {
        auto it = ctx.primitives->find(p);
        if (it != ctx.primitives->end() && it->second.IsValid()) {
            const support::SourceRange& r = it->second;
            std::string_view text = ctx.sources->Text(r.file).substr(r.begin);
            std::size_t len = 0;
            while (len < text.size() &&
                   (std::isalnum(static_cast<unsigned char>(text[len])) || text[len] == '_'))
                ++len;
            support::LineColumn lc = ctx.sources->Position(r.file, r.begin);
            std::string file = std::filesystem::path(ctx.sources->Path(r.file)).filename().string();
            return fmt::format("{} at {}:{}:{}", len > 0 ? std::string(text.substr(0, len))
                                                         : std::string("object"),
                               file, lc.line, lc.column);
        }
    }
    if (const auto* s = dynamic_cast<const render::Shape*>(p))
        return fmt::format("object #{}", s->objectId);
    return "a CSG object";
}

std::string RayTreeText(const RayTreeRecorder& rec, const RayTreeContext& ctx) {
    std::string out = fmt::format(
        "pixel ({}, {}) of {}x{} in {}: colour {}\n"
        "sum of the nodes' contributions {} ({} samples, {} rays)\n",
        ctx.x, ctx.y, ctx.width, ctx.height, ctx.sceneFile, V(ctx.pixel), V(rec.Sum()),
        rec.Samples().size(), rec.Nodes().size());
    std::vector<std::vector<int>> kids = ChildLists(rec);
    for (std::size_t s = 0; s < rec.Samples().size(); ++s) {
        const render::RaySample& sample = rec.Samples()[s];
        out += fmt::format("\nsample {} at ({:.4f}, {:.4f}), weight {:.6g}, colour {}{}\n", s + 1,
                           sample.x, sample.y, sample.weight, V(sample.colour),
                           sample.nonFinite ? " (non-finite radiance: black)" : "");
        if (sample.root >= 0) TextNode(rec, kids, sample.root, "  ", ctx, &out);
    }
    return out;
}

Json RayTreeJson(const RayTreeRecorder& rec, const RayTreeContext& ctx) {
    Json j;
    j["scene"] = ctx.sceneFile;
    j["pixel"] = {ctx.x, ctx.y};
    j["image"] = {ctx.width, ctx.height};
    j["colour"] = J(ctx.pixel);
    j["sum"] = J(rec.Sum());
    j["rays"] = rec.Nodes().size();
    std::vector<std::vector<int>> kids = ChildLists(rec);
    Json samples = Json::array();
    for (const render::RaySample& s : rec.Samples()) {
        Json js{{"x", s.x}, {"y", s.y}, {"weight", s.weight}, {"colour", J(s.colour)},
                {"nonFinite", s.nonFinite}};
        js["tree"] = s.root >= 0 ? JsonNode(rec, kids, s.root, ctx) : Json();
        samples.push_back(js);
    }
    j["samples"] = samples;
    return j;
}

std::string RayTreeDot(const RayTreeRecorder& rec, const RayTreeContext& ctx) {
    std::string out = "digraph raytree {\n  rankdir=TB;\n  node [shape=box, fontname=\"DejaVu Sans\", "
                      "fontsize=10, style=filled, fillcolor=\"#f4f4f4\"];\n";
    out += fmt::format("  label=\"{} pixel ({}, {}): colour {}\";\n  labelloc=t;\n",
                       DotEscape(ctx.sceneFile), ctx.x, ctx.y, DotEscape(V(ctx.pixel)));
    for (std::size_t i = 0; i < rec.Nodes().size(); ++i) {
        const RayNode& n = rec.Nodes()[i];
        std::string label = RayKindName(n.kind);
        if (IsShadow(n)) {
            label += fmt::format(" (light {})\\n{}", n.light + 1, RayEndName(n.end));
        } else {
            label += fmt::format(" L{}\\n{}", n.level, RayEndName(n.end));
            if (n.end == RayEnd::Hit) label += "\\n" + DescribePrimitive(n.shape, ctx);
            if (n.fresnel) label += fmt::format("\\nRs {:.3g} Rp {:.3g} R {:.3g}", n.rs, n.rp, n.r);
        }
        label += "\\ncontributes " + V(n.contribution);
        out += fmt::format("  n{} [label=\"{}\", color=\"{}\", penwidth=2];\n", i,
                           DotEscape(label), DotColour(n));
        if (n.parent >= 0)
            out += fmt::format("  n{} -> n{} [label=\"x {}\"];\n", n.parent, i,
                               DotEscape(V(n.factor)));
    }
    out += "}\n";
    return out;
}

bool DrawRayTreeOverlay(render::Image& image, const scene::Camera& camera,
                        const RayTreeRecorder& rec) {
    // Perspective projection: p - location = s (direction + a right + b up), u = a + 0.5,
    // v = 0.5 - b (the camera's own ray equation, inverted).
    glm::dmat3 basis(camera.direction, camera.right, camera.up);
    if (std::abs(glm::determinant(basis)) < 1e-300) return false;
    glm::dmat3 inv = glm::inverse(basis);
    auto camSpace = [&](const glm::dvec3& p) { return inv * (p - camera.location); };
    auto toPixel = [&](const glm::dvec3& c) {
        return glm::dvec2((c.y / c.x + 0.5) * image.width, (0.5 - c.z / c.x) * image.height);
    };
    constexpr double kNear = 1e-6;
    auto segment = [&](glm::dvec3 a, glm::dvec3 b, const glm::vec3& colour) {
        glm::dvec3 ca = camSpace(a), cb = camSpace(b);
        if (ca.x < kNear && cb.x < kNear) return;
        // Clip to the near plane s = kNear.
        if (ca.x < kNear) ca = ca + (cb - ca) * ((kNear - ca.x) / (cb.x - ca.x));
        if (cb.x < kNear) cb = cb + (ca - cb) * ((kNear - cb.x) / (ca.x - cb.x));
        glm::dvec2 pa = toPixel(ca), pb = toPixel(cb);
        DrawLine(image, pa.x, pa.y, pb.x, pb.y, colour);
    };
    // A far end for rays that hit nothing: far enough to leave the picture.
    double far = 0.0;
    for (const RayNode& n : rec.Nodes())
        far = std::max(far, glm::length(n.origin - camera.location) + (n.end == RayEnd::Hit ? n.t : 0));
    far = std::max(1.0, far) * 4.0;
    for (const RayNode& n : rec.Nodes()) {
        if (n.end == RayEnd::MaxTraceLevel || n.end == RayEnd::Bailout || n.end == RayEnd::Behind)
            continue;
        double len = n.end == RayEnd::Hit ? n.t
                     : IsShadow(n)        ? n.tMax
                                          : far;
        if (n.kind == RayKind::Camera) continue;  // it projects onto the pixel itself
        segment(n.origin, n.origin + n.direction * len, KindColour(n));
    }
    // The pixel: a small cross.
    for (const render::RaySample& s : rec.Samples()) {
        double x = s.x + 0.5, y = s.y + 0.5;
        DrawLine(image, x - 4, y, x + 4, y, glm::vec3(1.0f));
        DrawLine(image, x, y - 4, x, y + 4, glm::vec3(1.0f));
    }
    return true;
}

}  // namespace snell::app
