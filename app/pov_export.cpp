#include "app/pov_export.h"

#include <charconv>
#include <cmath>
#include <filesystem>
#include <map>
#include <set>
#include <span>
#include <unordered_map>

#include <glm/geometric.hpp>

namespace snell::app {

namespace {

void AppendNumber(std::string& out, double value) {
    // Scene data is finite (the interpreter diagnoses the rest); if something slipped through,
    // POV-Ray would stop at "inf", so write a large finite stand-in instead.
    if (!std::isfinite(value)) value = std::isnan(value) ? 0.0 : std::copysign(1e300, value);
    if (value == 0) value = 0;  // "-0" parses, but reads as noise in a scene file
    char buf[32];
    auto [end, ec] = std::to_chars(buf, buf + sizeof buf, value);
    out.append(buf, ec == std::errc() ? end : buf);
}

/// `<a, b, c...>`: POV-Ray's vector, colour and matrix literals.
void AppendAngled(std::string& out, std::span<const double> values) {
    out += '<';
    for (std::size_t i = 0; i < values.size(); ++i) {
        if (i) out += ", ";
        AppendNumber(out, values[i]);
    }
    out += '>';
}

void AppendVector(std::string& out, const glm::dvec3& v) {
    const double xyz[] = {v.x, v.y, v.z};
    AppendAngled(out, xyz);
}

void AppendMatrix(std::string& out, const glm::dmat4& m) {
    double rows[12];
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 3; ++r) rows[c * 3 + r] = m[c][r];
    out += "matrix ";
    AppendAngled(out, rows);
}

/// ` matrix <...>` unless the transform is the identity (which POV-Ray assumes anyway).
void AppendTransform(std::string& out, const scene::Transform& t) {
    if (t.IsIdentity()) return;
    out += ' ';
    AppendMatrix(out, t.Matrix());
}

void AppendRgb(std::string& out, const glm::dvec3& c) {
    out += "rgb ";
    AppendVector(out, c);
}

void AppendColour(std::string& out, const scene::Colour& c) {
    if (c.filter == 0 && c.transmit == 0) {
        AppendRgb(out, c.rgb);
        return;
    }
    const double values[] = {c.rgb.x, c.rgb.y, c.rgb.z, c.filter, c.transmit};
    out += "rgbft ";
    AppendAngled(out, values);
}

/// ` key value` when the value differs from `def`, snell's default and POV-Ray's alike, so
/// that only what the scene set is written.
void AppendIfSet(std::string& out, const char* key, double value, double def) {
    if (value == def) return;
    out += ' ';
    out += key;
    out += ' ';
    AppendNumber(out, value);
}

void AppendIfSet(std::string& out, const char* key, const glm::dvec3& colour,
                 const glm::dvec3& def) {
    if (colour == def) return;
    out += ' ';
    out += key;
    out += ' ';
    AppendRgb(out, colour);
}

void AppendParam(std::string& out, double value) { AppendNumber(out, value); }

/// A POV-Ray string literal.
void AppendString(std::string& out, const std::string& s) {
    out += '"';
    for (char ch : s) {
        if (ch == '"' || ch == '\\') out += '\\';
        out += ch;
    }
    out += '"';
}
void AppendParam(std::string& out, const glm::dvec3& value) { AppendVector(out, value); }

/// `keyword { p1, p2, ...`: a shape's opening and its comma-separated parameters.
template <typename First, typename... Rest>
void AppendShapeHead(std::string& out, const char* keyword, const First& first,
                     const Rest&... rest) {
    out += keyword;
    out += " { ";
    AppendParam(out, first);
    ((out += ", ", AppendParam(out, rest)), ...);
}

const char* CsgKeyword(scene::CsgOp op) {
    switch (op) {
        case scene::CsgOp::Union: return "union";
        case scene::CsgOp::Merge: return "merge";
        case scene::CsgOp::Intersection: return "intersection";
        case scene::CsgOp::Difference: return "difference";
    }
    return "union";
}

bool UsesInternalFunctions(const scene::ObjectList& objects) {
    for (const scene::Object& o : objects) {
        if (const auto* iso = std::get_if<scene::Boxed<scene::Isosurface>>(&o.shape))
            if ((*iso)->functionText.find("f_") != std::string::npos) return true;
        if (const scene::Csg* c = o.AsCsg())
            if (UsesInternalFunctions(c->children)) return true;
    }
    return false;
}

/// Writes one scene; keeps the names of shared textures and the warnings met on the way.
class PovWriter {
public:
    explicit PovWriter(const scene::Scene& scene) : scene(scene) {}

    PovExport Run(const PovExportOptions& options) {
        out.reserve(64 + scene.CountObjects() * 64);
        out += "// POV-Ray 3.7 scene exported by snell export-pov";
        if (!options.sourceName.empty()) out += " from " + options.sourceName;
        out += "\n// Flattened: macros, loops and includes are evaluated; transforms are matrices.\n";
        if (!scene.features.extensions.empty()) {
            out += "// snell extensions in the source:";
            for (const std::string& e : scene.features.extensions) out += " " + e;
            out += "\n";
        }
        // The scene's own #version: POV-Ray's gamma rules depend on it.
        out += "#version ";
        AppendNumber(out, scene.versionSet ? scene.version : 3.7);
        out += ";\n\n";
        // Isosurface functions call functions.inc's internal functions by name.
        if (UsesInternalFunctions(scene.objects)) out += "#include \"functions.inc\"\n\n";
        WriteGlobals();
        WriteCamera();
        for (const scene::Light& light : scene.lights) WriteLight(light);
        if (scene.background != scene::Colour{}) {
            out += "background { ";
            AppendColour(out, scene.background);
            out += " }\n";
        }
        WriteAtmosphere();
        out += '\n';
        DeclareSharedTextures();
        for (const scene::Object& object : scene.objects) WriteObject(object, 0);
        return PovExport{std::move(out), std::move(warnings)};
    }

private:
    void WriteAtmosphere() {
        if (const scene::SkySphere* sky = scene.skySphere.get()) {
            out += "sky_sphere {\n";
            for (const scene::Pigment& p : sky->pigments) {
                out += "  ";
                WritePigment(p);
                out += '\n';
            }
            if (sky->emission != glm::dvec3(1.0)) {
                out += "  emission ";
                AppendColour(out, scene::Colour{sky->emission, 0, 0});
                out += '\n';
            }
            WriteTransformLine(sky->worldFromSky, 1);
            out += "}\n";
        }
        for (const scene::Fog& f : scene.fogs) {
            out += "fog { fog_type ";
            AppendNumber(out, f.type);
            out += " distance ";
            AppendNumber(out, f.distance);
            out += ' ';
            AppendColour(out, f.colour);
            if (f.type == 2) {
                out += " fog_offset ";
                AppendNumber(out, f.offset);
                out += " fog_alt ";
                AppendNumber(out, f.alt);
                out += " up ";
                AppendVector(out, f.up);
            }
            out += " }\n";
        }
    }

    void Warn(std::string message) {
        if (warned.insert(message).second) warnings.push_back(std::move(message));
    }

    void Indent(int depth) { out.append(static_cast<std::size_t>(depth) * 2, ' '); }

    /// `matrix <...>` on a line of its own, unless the transform is the identity.
    void WriteTransformLine(const scene::Transform& t, int depth) {
        if (t.IsIdentity()) return;
        Indent(depth);
        AppendMatrix(out, t.Matrix());
        out += '\n';
    }

    void WriteGlobals() {
        const scene::GlobalSettings& g = scene.globals;
        out += "global_settings {\n";
        if (g.assumedGammaSet) {
            out += "  assumed_gamma ";
            AppendNumber(out, g.assumedGamma);
            out += '\n';
        }
        out += "  max_trace_level " + std::to_string(g.maxTraceLevel) + "\n  adc_bailout ";
        AppendNumber(out, g.adcBailout);
        out += "\n  ambient_light ";
        AppendRgb(out, g.ambientLight);
        out += "\n}\n";
        if (g.rayOffset == scene::RayOffsetMode::Fixed) {
            out += "// snell: global_settings ray_offset is not exported (POV-Ray has its own "
                   "fixed epsilons)\n";
            Warn("global_settings ray_offset has no POV-Ray equivalent (POV-Ray uses its own "
                 "fixed epsilons); not exported");
        }
        if (g.textureFilter != scene::TextureFilter::Default) {
            out += "// snell: global_settings texture_filter is not exported (POV-Ray "
                   "point-samples textures)\n";
            Warn("global_settings texture_filter has no POV-Ray equivalent (POV-Ray "
                 "point-samples textures); not exported");
        }
    }

    void WriteCamera() {
        if (!scene.hasCamera) return;
        // The scene holds the final vectors (look_at, angle and sky already applied). Without
        // look_at or angle POV-Ray uses location/direction/right/up exactly as written, so a
        // left- or right-handed basis survives as the sign of `right`.
        const scene::Camera& c = scene.camera;
        out += c.orthographic ? "camera {\n  orthographic\n  location "
                              : "camera {\n  perspective\n  location ";
        AppendVector(out, c.location);
        out += "\n  direction ";
        AppendVector(out, c.direction);
        out += "\n  right ";
        AppendVector(out, c.right);
        out += "\n  up ";
        AppendVector(out, c.up);
        out += "\n}\n";
    }

    void WriteLight(const scene::Light& light) {
        out += "light_source { ";
        AppendVector(out, light.position);
        out += ", ";
        AppendRgb(out, light.colour);
        if (light.shadowless) out += " shadowless";
        if (light.spotlight) {
            out += " spotlight radius ";
            AppendNumber(out, light.radius);
            out += " falloff ";
            AppendNumber(out, light.falloff);
            AppendIfSet(out, "tightness", light.tightness, 0.0);
        }
        if (light.parallel) out += " parallel";
        if (light.spotlight || light.parallel) {
            out += " point_at ";
            AppendVector(out, light.pointAt);
        }
        AppendIfSet(out, "fade_distance", light.fadeDistance, 0.0);
        AppendIfSet(out, "fade_power", light.fadePower, 0.0);
        out += " }\n";
    }

    // ------------------------------------------------------------------------- textures

    void CountTextures(const scene::ObjectList& objects,
                       std::vector<const scene::Texture*>& order) {
        for (const scene::Object& o : objects) {
            if (o.texture) {
                if (textureUses[o.texture.get()]++ == 0) order.push_back(o.texture.get());
            }
            if (const scene::Csg* csg = o.AsCsg()) CountTextures(csg->children, order);
        }
    }

    /// A layered texture inside a texture_map or a block pattern can only be written as an
    /// identifier: declares each (inner ones first) as SnellLayeredN.
    void DeclareLayeredEntries(const scene::Texture& t, int& next) {
        for (const scene::TextureMapEntry& e : t.map) {
            if (!e.texture) continue;
            DeclareLayeredEntries(*e.texture, next);
            if (e.texture->layers.empty() || textureNames.count(e.texture.get())) continue;
            std::string name = "SnellLayered" + std::to_string(next++);
            out += "#declare " + name + " =\n";
            WriteTextureBody(*e.texture, 0, {});
            out += "\n";
            textureNames.emplace(e.texture.get(), std::move(name));
        }
        for (const auto& layer : t.layers)
            if (layer) DeclareLayeredEntries(*layer, next);
    }

    /// Textures used more than once get a #declare, named in first-use order (deterministic).
    void DeclareSharedTextures() {
        std::vector<const scene::Texture*> order;
        CountTextures(scene.objects, order);
        int layered = 1;
        for (const scene::Texture* t : order) DeclareLayeredEntries(*t, layered);
        if (layered > 1) out += '\n';
        int next = 1;
        for (const scene::Texture* t : order) {
            if (textureUses[t] < 2) continue;
            std::string name = "SnellTexture" + std::to_string(next++);
            out += "#declare " + name + " = ";
            WriteTextureBody(*t, 0, {});
            out += ";\n";
            textureNames.emplace(t, std::move(name));
        }
        if (next > 1) out += '\n';
    }

    void WritePigment(const scene::Pigment& p) {
        out += "pigment { ";
        WritePigmentBody(p);
        out += " }";
    }

    /// What goes inside pigment { } (and into a pigment_map entry).
    void WritePigmentBody(const scene::Pigment& p) {
        switch (p.kind) {
            case scene::PigmentKind::Solid: AppendColour(out, p.colour); break;
            case scene::PigmentKind::Checker:
                out += "checker ";
                AppendColour(out, p.checker[0]);
                out += ", ";
                AppendColour(out, p.checker[1]);
                break;
            case scene::PigmentKind::ImageMap: WriteImageMap(p.image.get()); break;
            case scene::PigmentKind::Pattern: WritePattern(p); break;
        }
        AppendTransform(out, p.textureFromPigment);
    }

    /// A pattern pigment: the keyword, its modifiers, its warps and its colour_map or list.
    void WritePattern(const scene::Pigment& p) {
        if (!p.pattern) {
            AppendColour(out, p.colour);
            return;
        }
        const scene::Pattern& pat = *p.pattern;
        WritePatternHead(pat);
        bool block = pat.kind == scene::PatternKind::Checker ||
                     pat.kind == scene::PatternKind::Brick || pat.kind == scene::PatternKind::Hexagon;
        if (block && p.pigmentMap) {
            for (const scene::PigmentMapEntry& e : p.pigmentMap->entries) {
                out += ' ';
                WritePigment(e.pigment);
            }
        } else {
            for (int i = 0; i < p.listCount; ++i) {
                out += i ? ", " : " ";
                AppendColour(out, p.listColours[static_cast<std::size_t>(i)]);
            }
        }
        WritePatternModifiers(pat);
        if (p.pigmentMap && !block) {
            out += " pigment_map {";
            for (const scene::PigmentMapEntry& e : p.pigmentMap->entries) {
                out += " [";
                AppendNumber(out, e.value);
                out += ' ';
                WritePigmentBody(e.pigment);
                out += ']';
            }
            out += " }";
        }
        if (p.colourMap) {
            out += " color_map {";
            for (const scene::MapEntry& e : p.colourMap->entries) {
                out += " [";
                AppendNumber(out, e.value);
                out += ' ';
                AppendColour(out, e.colour);
                out += ']';
            }
            out += " }";
        }
    }

    /// The pattern keyword and its arguments (gradient's vector, spiral1's arms).
    void WritePatternHead(const scene::Pattern& pat) {
        out += scene::PatternKindName(pat.kind);
        if (pat.kind == scene::PatternKind::Gradient) {
            out += ' ';
            AppendVector(out, pat.vector);
        }
        if (pat.kind == scene::PatternKind::Spiral1) {
            out += ' ';
            AppendNumber(out, pat.param);
        }
        if (pat.kind == scene::PatternKind::Julia) {
            out += " <";
            AppendNumber(out, pat.juliaParam.x);
            out += ", ";
            AppendNumber(out, pat.juliaParam.y);
            out += ">,";
        }
        if (pat.kind == scene::PatternKind::Mandel || pat.kind == scene::PatternKind::Julia) {
            out += ' ' + std::to_string(pat.iterations);
            if (pat.exponent != 2) out += " exponent " + std::to_string(static_cast<int>(pat.exponent));
            for (bool exterior : {true, false}) {
                int type = exterior ? pat.exteriorType : pat.interiorType;
                double factor = exterior ? pat.exteriorFactor : pat.interiorFactor;
                if (type == (exterior ? 1 : 0) && factor == 1.0) continue;
                out += exterior ? " exterior " : " interior ";
                out += std::to_string(type) + ", ";
                AppendNumber(out, factor);
            }
        }
    }

    /// The pattern's modifiers: agate_turb, brick size, turbulence, frequency, phase, waves.
    void WritePatternModifiers(const scene::Pattern& pat) {
        if (pat.kind == scene::PatternKind::Agate) AppendIfSet(out, "agate_turb", pat.param, 1.0);
        if (pat.kind == scene::PatternKind::Brick) {
            out += " brick_size ";
            AppendVector(out, pat.vector);
            AppendIfSet(out, "mortar", pat.mortar, 0.5);
        }
        if (pat.classicTurbulence >= 0) {
            const scene::Warp& w = pat.warps[static_cast<std::size_t>(pat.classicTurbulence)];
            out += " turbulence ";
            AppendVector(out, w.turbulence);
            AppendIfSet(out, "octaves", static_cast<double>(w.octaves), 6.0);
            AppendIfSet(out, "omega", w.omega, 0.5);
            AppendIfSet(out, "lambda", w.lambda, 2.0);
        }
        AppendIfSet(out, "frequency", pat.frequency, 1.0);
        AppendIfSet(out, "phase", pat.phase, 0.0);
        AppendIfSet(out, "noise_generator", static_cast<double>(pat.noiseGenerator), 2.0);
        if (pat.waveSet) {
            out += ' ';
            out += scene::WaveTypeName(pat.wave);
            if (pat.wave == scene::WaveType::Poly) {
                out += ' ';
                AppendNumber(out, pat.waveExponent);
            }
        }
    }

    void WriteNormal(const scene::Normal& n) {
        out += "normal { ";
        WriteNormalBody(n);
        out += " }";
    }

    /// What goes inside normal { } (and into a normal_map entry).
    void WriteNormalBody(const scene::Normal& n) {
        WritePatternHead(*n.pattern);
        const scene::PatternKind k = n.pattern->kind;
        bool block = k == scene::PatternKind::Checker || k == scene::PatternKind::Brick ||
                     k == scene::PatternKind::Hexagon;
        if (n.normalMap && block) {
            for (const scene::NormalMapEntry& e : n.normalMap->entries) {
                out += ' ';
                WriteNormal(e.normal);
            }
        } else if (!n.normalMap) {
            // A head that ends in a value (gradient's vector, spiral1's arms, a fractal's
            // iterations) needs a comma, or a negative amount would be subtracted from it.
            bool valueLast = k == scene::PatternKind::Gradient || k == scene::PatternKind::Spiral1 ||
                             k == scene::PatternKind::Mandel || k == scene::PatternKind::Julia;
            out += valueLast ? ", " : " ";
            AppendNumber(out, n.amount);
        }
        WritePatternModifiers(*n.pattern);
        if (n.normalMap && !block) {
            out += " normal_map {";
            for (const scene::NormalMapEntry& e : n.normalMap->entries) {
                out += " [";
                AppendNumber(out, e.value);
                out += ' ';
                WriteNormalBody(e.normal);
                out += ']';
            }
            out += " }";
        }
        AppendIfSet(out, "accuracy", n.accuracy, 0.02);
        if (!n.slopeMap.empty()) {
            out += " slope_map {";
            for (const scene::SlopeEntry& e : n.slopeMap) {
                out += " [";
                AppendNumber(out, e.value);
                out += " <";
                AppendNumber(out, e.height);
                out += ", ";
                AppendNumber(out, e.slope);
                out += ">]";
            }
            out += " }";
        }
        AppendTransform(out, n.textureFromNormal);
    }

    void WriteImageMap(const scene::ImageMap* image) {
        if (!image) {
            out += "rgb <0, 0, 0>";
            return;
        }
        // POV-Ray runs in another folder than the scene; the resolved absolute path finds
        // the same file snell used.
        std::string path = image->resolvedPath.empty() ? image->path : image->resolvedPath;
        std::error_code ec;
        if (!image->resolvedPath.empty()) {
            std::filesystem::path abs = std::filesystem::absolute(path, ec);
            if (!ec) path = abs.lexically_normal().string();
        }
        out += "image_map { " + (image->format.empty() ? std::string("png") : image->format);
        out += " \"";
        for (char ch : path) {
            if (ch == '"' || ch == '\\') out += '\\';
            out += ch;
        }
        out += "\" map_type " + std::to_string(image->mapType) + " interpolate " +
               std::to_string(image->interpolate);
        if (image->once) out += " once";
        AppendIfSet(out, "filter all", image->filterAll, 0);
        AppendIfSet(out, "transmit all", image->transmitAll, 0);
        out += " }";
    }

    void WriteReflection(const scene::Reflection& r, scene::FresnelMode mode) {
        const scene::Reflection none;
        if (r.min == none.min && r.max == none.max && !r.fresnel) return;
        out += " reflection { ";
        // Two colours always when fresnel is on: POV-Ray's one-colour fresnel form sets min 0.
        if (r.min == r.max && !r.fresnel) {
            AppendRgb(out, r.max);
        } else {
            AppendRgb(out, r.min);
            out += ", ";
            AppendRgb(out, r.max);
        }
        if (r.fresnel) out += " fresnel on";
        AppendIfSet(out, "falloff", r.falloff, none.falloff);
        AppendIfSet(out, "exponent", r.exponent, none.exponent);
        AppendIfSet(out, "metallic", r.metallic, none.metallic);
        out += " }";
        if (r.fresnel && mode == scene::FresnelMode::Polarized)
            Warn("fresnel polarized has no POV-Ray equivalent; exported as POV-Ray's exact "
                 "(unpolarized) fresnel");
        else if (r.fresnel && mode != scene::FresnelMode::Exact)
            Warn(std::string("fresnel ") + scene::FresnelModeName(mode) +
                 " has no POV-Ray equivalent; exported as POV-Ray's exact (unpolarized) "
                 "fresnel");
    }

    void WriteFinish(const scene::Finish& f) {
        const scene::Finish d;
        std::size_t start = out.size();
        out += "finish {";
        AppendIfSet(out, "ambient", f.ambient, d.ambient);
        AppendIfSet(out, "emission", f.emission, d.emission);
        AppendIfSet(out, "diffuse", f.diffuse, d.diffuse);
        AppendIfSet(out, "brilliance", f.brilliance, d.brilliance);
        AppendIfSet(out, "phong", f.phong, d.phong);
        AppendIfSet(out, "phong_size", f.phongSize, d.phongSize);
        AppendIfSet(out, "specular", f.specular, d.specular);
        AppendIfSet(out, "roughness", f.roughness, d.roughness);
        AppendIfSet(out, "metallic", f.metallic, d.metallic);
        WriteReflection(f.reflection, f.fresnelMode);
        if (f.conserveEnergy) out += " conserve_energy";
        if (out.size() == start + 8) {
            out.resize(start);  // all defaults: POV-Ray's own defaults are the same
            return;
        }
        out += " }";
    }

    /// `texture { pigment {...} finish {...} matrix <...> }`: the texture's own transform,
    /// then `placement` (where the object puts it), as one matrix.
    void WriteTextureBody(const scene::Texture& t, int depth, const scene::Transform& placement) {
        if (!t.layers.empty()) {
            // A layered texture: its layers one after the other, the bottom one first.
            for (std::size_t i = 0; i < t.layers.size(); ++i) {
                if (i) {
                    out += '\n';
                    Indent(depth);
                }
                WriteTextureBody(*t.layers[i], depth, placement * t.objectFromTexture);
            }
            return;
        }
        out += "texture {\n";
        WriteTextureInner(t, depth, placement);
        Indent(depth);
        out += '}';
    }

    /// The lines inside texture { } (each indented, ending with a newline).
    void WriteTextureInner(const scene::Texture& t, int depth, const scene::Transform& placement) {
        Indent(depth + 1);
        if (t.pattern) {
            WritePatternedTexture(t, depth);
            WriteTransformLine(placement * t.objectFromTexture, depth + 1);
            return;
        }
        WritePigment(t.pigment);
        out += '\n';
        std::size_t before = out.size();
        Indent(depth + 1);
        std::size_t afterIndent = out.size();
        WriteFinish(t.finish);
        if (out.size() == afterIndent)
            out.resize(before);
        else
            out += '\n';
        if (t.normal) {
            Indent(depth + 1);
            WriteNormal(*t.normal);
            out += '\n';
        }
        WriteTransformLine(placement * t.objectFromTexture, depth + 1);
    }

    /// A texture_map or a block pattern of textures (layered entries by their declared name).
    void WritePatternedTexture(const scene::Texture& t, int depth) {
        const scene::Pattern& pat = *t.pattern;
        WritePatternHead(pat);
        bool block = pat.kind == scene::PatternKind::Checker ||
                     pat.kind == scene::PatternKind::Brick || pat.kind == scene::PatternKind::Hexagon;
        if (!block) {
            WritePatternModifiers(pat);
            out += " texture_map {";
        }
        for (const scene::TextureMapEntry& e : t.map) {
            const scene::Texture* entry = e.texture.get();
            out += '\n';
            Indent(depth + 2);
            auto named = textureNames.find(entry);
            if (named != textureNames.end() && !entry->layers.empty()) {
                if (block) {
                    out += "texture { " + named->second + " }";
                } else {
                    out += "[";
                    AppendNumber(out, e.value);
                    out += " " + named->second + "]";
                }
                continue;
            }
            if (block) {
                if (entry) WriteTextureBody(*entry, depth + 2, {});
                continue;
            }
            out += "[";
            AppendNumber(out, e.value);
            out += '\n';
            if (entry) WriteTextureInner(*entry, depth + 2, {});
            Indent(depth + 2);
            out += ']';
        }
        if (!block) out += " }";
        else WritePatternModifiers(pat);
        out += '\n';
    }

    void WriteTexture(const scene::Object& o, int depth) {
        Indent(depth);
        auto named = textureNames.find(o.texture.get());
        if (named == textureNames.end()) {
            WriteTextureBody(*o.texture, depth, o.objectFromTexture);
            out += '\n';
            return;
        }
        out += "texture { " + named->second;
        AppendTransform(out, o.objectFromTexture);
        out += " }\n";
    }

    void WriteInterior(const scene::Interior& i, int depth) {
        const scene::Interior d;
        Indent(depth);
        out += "interior { ior ";
        AppendNumber(out, i.ior);
        AppendIfSet(out, "dispersion", i.dispersion, d.dispersion);
        if (i.fadeDistance != d.fadeDistance || i.fadePower != d.fadePower) {
            out += " fade_distance ";
            AppendNumber(out, i.fadeDistance);
            out += " fade_power ";
            AppendNumber(out, i.fadePower);
        }
        out += " }\n";
    }

    // ------------------------------------------------------------------------- objects

    /// The shape's own parameters, e.g. `sphere { <0, 1, 0>, 2`, without the closing brace.
    void WriteShapeHead(const scene::Object& o) {
        struct Visitor {
            std::string& out;
            void operator()(const scene::Sphere& s) {
                AppendShapeHead(out, "sphere", s.center, s.radius);
            }
            void operator()(const scene::Plane& p) {
                // Unit normal, so POV-Ray's reading of the distance cannot differ from ours
                // (the scene's plane is dot(p, normal) = distance).
                double len = glm::length(p.normal);
                glm::dvec3 n = p.normal;
                double d = p.distance;
                if (len > 0 && len != 1) {
                    n /= len;
                    d /= len;
                }
                AppendShapeHead(out, "plane", n, d);
            }
            void operator()(const scene::Box& b) {
                AppendShapeHead(out, "box", b.corner1, b.corner2);
            }
            void operator()(const scene::Cylinder& c) {
                AppendShapeHead(out, "cylinder", c.base, c.cap, c.radius);
                if (c.open) out += " open";
            }
            void operator()(const scene::Cone& c) {
                AppendShapeHead(out, "cone", c.base, c.baseRadius, c.cap, c.capRadius);
                if (c.open) out += " open";
            }
            void operator()(const scene::Disc& d) {
                // The hole radius is optional in POV-Ray; 0 (none) is left out.
                if (d.holeRadius != 0)
                    AppendShapeHead(out, "disc", d.center, d.normal, d.radius, d.holeRadius);
                else
                    AppendShapeHead(out, "disc", d.center, d.normal, d.radius);
            }
            void operator()(const scene::Torus& t) {
                AppendShapeHead(out, "torus", t.major, t.minor);
                if (t.sturm) out += " sturm";
            }
            void operator()(const scene::Text& t) {
                // As written: POV-Ray finds its own fonts, and -L finds the scene's.
                out += "text { ttf ";
                AppendString(out, t.data->font);
                out += ' ';
                AppendString(out, t.data->string);
                out += ' ';
                AppendNumber(out, t.data->thickness);
                out += ", ";
                AppendVector(out, t.data->offset);
            }
            /// `N, <u, v>, ...` (after a comma when the shape has parameters before it).
            void AppendPoints(const std::vector<glm::dvec2>& points, bool comma = false) {
                out += (comma ? ", " : "") + std::to_string(points.size());
                for (const glm::dvec2& q : points) {
                    out += ", <";
                    AppendNumber(out, q.x);
                    out += ", ";
                    AppendNumber(out, q.y);
                    out += '>';
                }
            }
            void operator()(const scene::Lathe& l) {
                static const char* kSplines[] = {"linear_spline", "quadratic_spline",
                                                 "cubic_spline", "bezier_spline"};
                out += "lathe { ";
                out += kSplines[static_cast<int>(l.spline)];
                out += ' ';
                AppendPoints(l.points);
            }
            void operator()(const scene::PolygonShape& p) {
                out += "polygon { " + std::to_string(p.points.size());
                for (const glm::dvec3& q : p.points) {
                    out += ", ";
                    AppendVector(out, q);
                }
            }
            void operator()(const scene::Mesh& m) {
                const scene::MeshData& d = *m.data;
                auto vectors = [&](const char* name, const std::vector<glm::dvec3>& list) {
                    out += std::string(" ") + name + " { " + std::to_string(list.size());
                    for (const glm::dvec3& v : list) {
                        out += ", ";
                        AppendVector(out, v);
                    }
                    out += " }";
                };
                auto indices = [&](const char* name,
                                   const std::vector<std::array<std::uint32_t, 3>>& list) {
                    out += std::string(" ") + name + " { " + std::to_string(list.size());
                    for (const auto& f : list) {
                        // A flat face of a mixed mesh: its first normal three times.
                        std::uint32_t a = f[0] == 0xffffffffu ? 0 : f[0];
                        out += ", <" + std::to_string(a) + ", " +
                               std::to_string(f[0] == 0xffffffffu ? a : f[1]) + ", " +
                               std::to_string(f[0] == 0xffffffffu ? a : f[2]) + ">";
                    }
                    out += " }";
                };
                out += "mesh2 {";
                vectors("vertex_vectors", d.vertices);
                if (!d.normals.empty()) vectors("normal_vectors", d.normals);
                indices("face_indices", d.faces);
                if (!d.normalIndices.empty()) indices("normal_indices", d.normalIndices);
                if (d.insideVector != glm::dvec3(0.0)) {
                    out += " inside_vector ";
                    AppendVector(out, d.insideVector);
                }
            }
            void operator()(const scene::Sor& s) {
                out += "sor { ";
                AppendPoints(s.points);
                if (s.open) out += " open";
            }
            void operator()(const scene::Prism& p) {
                static const char* kSplines[] = {"linear_spline", "quadratic_spline",
                                                 "cubic_spline", "bezier_spline"};
                out += "prism { ";
                // The defaults (linear spline and sweep) are left out. After a word, a
                // negative height is written as 0 + h: snell's front end would read
                // `conic_sweep -1` as a subtraction.
                bool word = p.spline != scene::PrismSpline::Linear || p.conic;
                if (p.spline != scene::PrismSpline::Linear) {
                    out += kSplines[static_cast<int>(p.spline)];
                    out += ' ';
                }
                if (p.conic) out += "conic_sweep ";
                if (word && p.height1 < 0) out += "0 + ";
                AppendNumber(out, p.height1);
                out += ", ";
                AppendNumber(out, p.height2);
                AppendPoints(p.points, true);
                if (p.open) out += " open";
            }
            void operator()(const scene::Poly& p) {
                const std::vector<double>& c = p.coefficients;
                if (p.keyword == "quadric" && c.size() == 10) {
                    // poly order 2's terms x^2 xy xz x y^2 yz y z^2 z 1 as quadric's vectors.
                    AppendShapeHead(out, "quadric", glm::dvec3(c[0], c[4], c[7]),
                                    glm::dvec3(c[1], c[2], c[5]), glm::dvec3(c[3], c[6], c[8]),
                                    c[9]);
                } else {
                    bool poly = p.keyword != "cubic" && p.keyword != "quartic";
                    out += poly ? "poly { " + std::to_string(p.order) + ", <" : p.keyword + " { <";
                    for (std::size_t i = 0; i < c.size(); ++i) {
                        if (i) out += ", ";
                        AppendNumber(out, c[i]);
                    }
                    out += ">";
                }
                if (p.sturm) out += " sturm";
            }
            void operator()(const scene::Blob& b) {
                out += "blob { threshold ";
                AppendNumber(out, b.threshold);
                for (const scene::BlobComponent& c : b.components) {
                    if (c.cylinder)
                        AppendShapeHead(out, " cylinder", c.a, c.b, c.radius, c.strength);
                    else
                        AppendShapeHead(out, " sphere", c.a, c.radius, c.strength);
                    out += " }";
                }
            }
            void operator()(const scene::SphereSweep& w) {
                static const char* kSplines[] = {"linear_spline", "b_spline", "cubic_spline"};
                out += std::string("sphere_sweep { ") + kSplines[static_cast<int>(w.spline)] + " " +
                       std::to_string(w.spheres.size());
                for (const glm::dvec4& p : w.spheres) {
                    out += ", ";
                    AppendVector(out, glm::dvec3(p));
                    out += ", ";
                    AppendNumber(out, p.w);
                }
            }
            void operator()(const scene::BicubicPatch& b) {
                out += "bicubic_patch { type " + std::to_string(b.type) + " flatness ";
                AppendNumber(out, b.flatness);
                out += " u_steps " + std::to_string(b.uSteps) + " v_steps " +
                       std::to_string(b.vSteps);
                for (const glm::dvec3& p : b.points) {
                    out += " ";
                    AppendVector(out, p);
                }
            }
            void operator()(const scene::Boxed<scene::HeightField>& boxed) {
                const scene::HeightField& h = *boxed;
                if (h.function)
                    out += "height_field { function " + std::to_string(h.functionWidth) + ", " +
                           std::to_string(h.functionHeight) + " { " + h.functionText + " }";
                else
                    out += "height_field { " + h.format + " \"" +
                           (h.resolvedPath.empty() ? h.path : h.resolvedPath) + "\"";
                if (h.smooth) out += " smooth";
                if (h.waterLevel != 0) {
                    out += " water_level ";
                    AppendNumber(out, h.waterLevel);
                }
            }
            void operator()(const scene::Superellipsoid& s) {
                out += "superellipsoid { <";
                AppendNumber(out, s.e);
                out += ", ";
                AppendNumber(out, s.n);
                out += ">";
            }
            void operator()(const scene::Boxed<scene::Isosurface>& boxed) {
                const scene::Isosurface& s = *boxed;
                out += "isosurface { function { " + s.functionText + " } contained_by { ";
                if (s.sphereContainer)
                    AppendShapeHead(out, "sphere", s.center, s.radius);
                else
                    AppendShapeHead(out, "box", s.corner1, s.corner2);
                out += " } } threshold ";
                AppendNumber(out, s.threshold);
                out += " accuracy ";
                AppendNumber(out, s.accuracy);
                out += " max_gradient ";
                AppendNumber(out, s.maxGradient);
                if (s.open) out += " open";
            }
            void operator()(const scene::Csg& c) { out += CsgKeyword(c.op) + std::string(" {"); }
        };
        std::visit(Visitor{out}, o.shape);
    }

    void WriteFlags(const scene::Object& o) {
        if (o.inverse) out += " inverse";
        if (o.noShadow) out += " no_shadow";
        if (o.hollow) out += " hollow";
        if (o.noImage) out += " no_image";
        if (o.noReflection) out += " no_reflection";
        if (o.doubleIlluminate) out += " double_illuminate";
    }

    void WriteObject(const scene::Object& o, int depth) {
        Indent(depth);
        WriteShapeHead(o);
        const scene::Csg* csg = o.AsCsg();
        bool simple = !csg && !o.texture && !o.interior && !o.clipping;
        if (simple) {
            // One line per plain primitive keeps 600k-sphere scenes compact.
            AppendTransform(out, o.parentFromObject);
            WriteFlags(o);
            out += " }\n";
            return;
        }
        out += '\n';
        if (csg)
            for (const scene::Object& child : csg->children) WriteObject(child, depth + 1);
        // Texture and interior before the transform: the transform then moves the texture
        // with the object, which is what objectFromTexture is relative to.
        if (o.texture) WriteTexture(o, depth + 1);
        if (o.interior) WriteInterior(*o.interior, depth + 1);
        // In the object's coordinates: before the transform, which then moves them along.
        if (o.clipping) {
            for (int bounded = 0; bounded < 2; ++bounded) {
                const scene::ObjectList& list =
                    bounded ? o.clipping->boundedBy : o.clipping->clippedBy;
                if (list.empty()) continue;
                Indent(depth + 1);
                out += bounded ? "bounded_by {\n" : "clipped_by {\n";
                for (const scene::Object& c : list) WriteObject(c, depth + 2);
                Indent(depth + 1);
                out += "}\n";
            }
        }
        WriteTransformLine(o.parentFromObject, depth + 1);
        if (o.inverse || o.noShadow || o.hollow || o.noImage || o.noReflection ||
            o.doubleIlluminate) {
            Indent(depth);
            WriteFlags(o);
            out += '\n';
        }
        Indent(depth);
        out += "}\n";
    }

    const scene::Scene& scene;
    std::string out;
    std::vector<std::string> warnings;
    std::set<std::string> warned;
    std::unordered_map<const scene::Texture*, int> textureUses;
    std::unordered_map<const scene::Texture*, std::string> textureNames;
};

}  // namespace

PovExport ExportPov(const scene::Scene& scene, const PovExportOptions& options) {
    return PovWriter(scene).Run(options);
}

std::string FormatPovNumber(double value) {
    std::string s;
    AppendNumber(s, value);
    return s;
}

std::string FormatPovMatrix(const scene::Transform& transform) {
    std::string s;
    AppendMatrix(s, transform.Matrix());
    return s;
}

}  // namespace snell::app
