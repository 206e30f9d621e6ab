#include "scene/scene.h"

#include <cstdio>

namespace snell::scene {

std::string Colour::ToString() const {
    char buf[160];
    std::snprintf(buf, sizeof buf, "rgbft <%.6g, %.6g, %.6g, %.6g, %.6g>", rgb.x, rgb.y, rgb.z,
                  filter, transmit);
    return buf;
}

namespace {
std::size_t CountTree(const std::vector<Object>& objects) {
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

}  // namespace snell::scene
