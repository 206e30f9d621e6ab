#include "scene/scene.h"

#include <cstdio>

namespace snell::scene {

std::string Colour::ToString() const {
    char buf[160];
    std::snprintf(buf, sizeof buf, "rgbft <%.6g, %.6g, %.6g, %.6g, %.6g>", rgb.x, rgb.y, rgb.z,
                  filter, transmit);
    return buf;
}

ObjectList::ObjectList(std::initializer_list<Object> objects) {
    for (const Object& o : objects) push_back(o);
}

ObjectList::ObjectList(std::vector<Object>&& objects) {
    if (objects.size() <= kChunk) {
        first = std::move(objects);
        return;
    }
    for (Object& o : objects) push_back(std::move(o));
    objects.clear();
}

void ObjectList::push_back(const Object& o) { push_back(Object(o)); }

void ObjectList::push_back(Object&& o) {
    if (rest.empty() && first.size() < kChunk) {
        first.push_back(std::move(o));
        return;
    }
    if (rest.empty() || rest.back().size() == kChunk) {
        rest.emplace_back();
        rest.back().reserve(kChunk);
    }
    rest.back().push_back(std::move(o));
}

void ObjectList::clear() {
    first.clear();
    rest.clear();
}

namespace {
std::size_t CountTree(const ObjectList& objects) {
    std::size_t n = 0;
    for (const Object& o : objects) {
        ++n;
        if (const Csg* csg = o.AsCsg()) n += CountTree(csg->children);
    }
    return n;
}
}  // namespace

std::size_t Scene::CountObjects() const { return CountTree(objects); }

std::shared_ptr<const Texture> DefaultTexture() {
    static const auto texture = std::make_shared<const Texture>();
    return texture;
}

std::shared_ptr<const Interior> DefaultInterior() {
    static const auto interior = std::make_shared<const Interior>();
    return interior;
}

const char* TextureFilterName(TextureFilter f) {
    switch (f) {
        case TextureFilter::Default:
            return "default";
        case TextureFilter::None:
            return "none";
        case TextureFilter::Distance:
            return "distance";
        case TextureFilter::Differentials:
            return "differentials";
    }
    return "?";
}

const char* PatternKindName(PatternKind k) {
    static const char* const names[] = {
        "agate",       "boxed",   "bozo",     "brick",   "bumps",    "cells",     "crackle",
        "cylindrical", "dents",   "gradient", "granite", "hexagon",  "leopard",   "marble",
        "onion",       "planar",  "quilted",  "radial",  "ripples",  "spherical", "spiral1",
        "spiral2",     "spotted", "waves",    "wood",    "wrinkles", "checker",
        "mandel",      "julia",   "average"};
    auto i = static_cast<std::size_t>(k);
    return i < std::size(names) ? names[i] : "?";
}

const char* WaveTypeName(WaveType w) {
    switch (w) {
        case WaveType::Ramp:
            return "ramp_wave";
        case WaveType::Triangle:
            return "triangle_wave";
        case WaveType::Sine:
            return "sine_wave";
        case WaveType::Scallop:
            return "scallop_wave";
        case WaveType::Cubic:
            return "cubic_wave";
        case WaveType::Poly:
            return "poly_wave";
    }
    return "?";
}

const char* FresnelModeName(FresnelMode m) {
    switch (m) {
        case FresnelMode::Exact:
            return "exact";
        case FresnelMode::Schlick:
            return "schlick";
        case FresnelMode::Polarized:
            return "polarized";
        case FresnelMode::S:
            return "s";
        case FresnelMode::P:
            return "p";
        case FresnelMode::SchlickNaive:
            return "schlick_naive";
    }
    return "?";
}

}  // namespace snell::scene
