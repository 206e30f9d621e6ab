#include "interpreter/registry.h"

#include <algorithm>

namespace snell::interp {

const Registry& Registry::Get() {
    static const Registry registry;
    return registry;
}

Registry::Registry() {
    for (auto family : {ObjectKeywords(), MaterialKeywords(), SceneKeywords(), TransformKeywords(),
                        FunctionKeywords(), ImplicitKeywords(), SurfaceKeywords()})
        rows.insert(rows.end(), family.begin(), family.end());
    for (std::size_t i = 0; i < rows.size(); ++i) byName[rows[i].name].push_back(i);
}

const KeywordInfo* Registry::FindModifier(std::string_view name, CtxSet where) const {
    auto it = byName.find(name);
    if (it == byName.end()) return nullptr;
    for (std::size_t i : it->second)
        if (rows[i].modifier && (rows[i].where & where)) return &rows[i];
    return nullptr;
}

const KeywordInfo* Registry::FindBlock(std::string_view name) const {
    auto it = byName.find(name);
    if (it == byName.end()) return nullptr;
    for (std::size_t i : it->second)
        if (rows[i].block) return &rows[i];
    return nullptr;
}

std::vector<const KeywordInfo*> Registry::Named(std::string_view name) const {
    std::vector<const KeywordInfo*> out;
    auto it = byName.find(name);
    if (it != byName.end())
        for (std::size_t i : it->second) out.push_back(&rows[i]);
    return out;
}

std::vector<std::string_view> Registry::CandidatesIn(CtxSet where) const {
    std::vector<std::string_view> out;
    for (const KeywordInfo& k : rows)
        if (k.block || (k.where & where)) out.push_back(k.name);
    std::sort(out.begin(), out.end());
    out.erase(std::unique(out.begin(), out.end()), out.end());
    return out;
}

std::vector<std::string_view> Registry::BlockNames() const {
    std::vector<std::string_view> out;
    for (const KeywordInfo& k : rows)
        if (k.block) out.push_back(k.name);
    return out;
}

std::string KeywordHelp(std::string_view name) {
    std::string out;
    for (const KeywordInfo* k : Registry::Get().Named(name)) {
        out += std::string(k->syntax) + "\n  " + std::string(k->doc) + "\n";
        if (k->block) {
            out += "  a block\n";
            continue;
        }
        out += "  in:";
        for (CtxSet bit = 1; bit && bit <= k->where; bit <<= 1)
            if (k->where & bit) out += " " + std::string(ContextName(bit));
        out += "\n";
    }
    return out;
}

std::string_view ContextName(CtxSet c) {
    switch (c) {
        case ctx::Object:
            return "object";
        case ctx::Texture:
            return "texture";
        case ctx::Pigment:
            return "pigment";
        case ctx::Finish:
            return "finish";
        case ctx::Reflection:
            return "reflection";
        case ctx::Interior:
            return "interior";
        case ctx::Camera:
            return "camera";
        case ctx::Light:
            return "light_source";
        case ctx::Global:
            return "global_settings";
        case ctx::Transform:
            return "transform";
        case ctx::ImageMap:
            return "image_map";
        case ctx::Material:
            return "material";
        case ctx::Background:
            return "background";
        case ctx::Default:
            return "default";
        default:
            return "block";
    }
}

}  // namespace snell::interp
