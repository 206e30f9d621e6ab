#include "scene/scene_printer.h"

#include <cmath>
#include <cstdio>
#include <string_view>

namespace snell::scene {

namespace {

std::string Num(double v) {
    if (!std::isfinite(v)) return v != v ? "nan" : (v > 0 ? "inf" : "-inf");
    if (v == 0) v = 0;  // no "-0"
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.6g", v);
    return buf;
}

std::string Vec(const glm::dvec3& v) {
    return "<" + Num(v.x) + ", " + Num(v.y) + ", " + Num(v.z) + ">";
}

std::string Col(const Colour& c) {
    return "rgbft <" + Num(c.rgb.r) + ", " + Num(c.rgb.g) + ", " + Num(c.rgb.b) + ", " +
           Num(c.filter) + ", " + Num(c.transmit) + ">";
}

std::string Where(const support::SourceManager& sources, support::SourceRange r) {
    if (!r.IsValid()) return "?";
    support::LineColumn p = sources.Position(r.file, r.begin);
    std::string lc = std::to_string(p.line) + ":" + std::to_string(p.column);
    return r.file == 1 ? lc : sources.Path(r.file) + ":" + lc;
}

std::string Matrix(const Transform& t) { return t.ToString(); }

const char* PigmentKindName(PigmentKind k) {
    switch (k) {
        case PigmentKind::Solid:
            return "solid";
        case PigmentKind::Checker:
            return "checker";
        case PigmentKind::ImageMap:
            return "image_map";
        case PigmentKind::Pattern:
            return "pattern";
    }
    return "?";
}

const char* CsgName(CsgOp op) {
    switch (op) {
        case CsgOp::Union:
            return "union";
        case CsgOp::Merge:
            return "merge";
        case CsgOp::Intersection:
            return "intersection";
        case CsgOp::Difference:
            return "difference";
    }
    return "?";
}

// ------------------------------------------------------------------------------ text

class TextPrinter {
  public:
    explicit TextPrinter(const support::SourceManager& sources) : sources(sources) {}

    void Line(int depth, const std::string& text) {
        out.append(static_cast<std::size_t>(depth) * 2, ' ');
        out += text;
        out += '\n';
    }

    void PrintPigment(int depth, const Pigment& p) {
        std::string s = "pigment " + std::string(PigmentKindName(p.kind));
        if (p.kind == PigmentKind::Solid) s += " " + Col(p.colour);
        if (p.kind == PigmentKind::Checker) s += " " + Col(p.checker[0]) + " " + Col(p.checker[1]);
        if (p.kind == PigmentKind::Pattern && p.pattern) {
            s += std::string(" ") + PatternKindName(p.pattern->kind);
            if (p.colourMap) s += " color_map[" + std::to_string(p.colourMap->entries.size()) + "]";
            if (p.pigmentMap)
                s += " pigment_map[" + std::to_string(p.pigmentMap->entries.size()) + "]";
        }
        if (p.kind == PigmentKind::ImageMap && p.image) {
            const ImageMap& im = *p.image;
            s += " " + im.format + " \"" + im.path + "\" map_type " + std::to_string(im.mapType) +
                 " interpolate " + std::to_string(im.interpolate) + (im.once ? " once" : "");
        }
        Line(depth, s);
        if (!p.textureFromPigment.IsIdentity())
            Line(depth + 1, "textureFromPigment " + Matrix(p.textureFromPigment));
        if (p.kind == PigmentKind::Pattern && p.pigmentMap)
            for (const PigmentMapEntry& e : p.pigmentMap->entries) {
                Line(depth + 1, "[" + Num(e.value) + "]");
                PrintPigment(depth + 2, e.pigment);
            }
    }

    void PrintFinish(int depth, const Finish& f) {
        const Finish d;
        std::string s = "finish";
        auto add = [&](const char* name, double v, double def) {
            if (v != def) s += std::string(" ") + name + " " + Num(v);
        };
        if (f.ambient != d.ambient) s += " ambient " + Vec(f.ambient);
        if (f.emission != d.emission) s += " emission " + Vec(f.emission);
        add("diffuse", f.diffuse, d.diffuse);
        add("brilliance", f.brilliance, d.brilliance);
        add("phong", f.phong, d.phong);
        add("phong_size", f.phongSize, d.phongSize);
        add("specular", f.specular, d.specular);
        add("roughness", f.roughness, d.roughness);
        add("metallic", f.metallic, d.metallic);
        if (f.conserveEnergy) s += " conserve_energy";
        if (f.fresnelMode != FresnelMode::Exact)
            s += std::string(" fresnel_mode ") + FresnelModeName(f.fresnelMode);
        const Reflection& r = f.reflection;
        if (r.min != glm::dvec3(0.0) || r.max != glm::dvec3(0.0) || r.fresnel) {
            s += " reflection { min " + Vec(r.min) + " max " + Vec(r.max);
            if (r.fresnel) s += " fresnel";
            if (r.falloff != 1) s += " falloff " + Num(r.falloff);
            if (r.exponent != 1) s += " exponent " + Num(r.exponent);
            if (r.metallic != 0) s += " metallic " + Num(r.metallic);
            s += " }";
        }
        if (s == "finish") s += " default";
        Line(depth, s);
    }

    void PrintTexture(int depth, const Texture& t) {
        if (!t.IsPlain()) {
            std::string s = "texture @" + Where(sources, t.range);
            if (t.pattern)
                s += std::string(" ") + PatternKindName(t.pattern->kind) + " texture_map[" +
                     std::to_string(t.map.size()) + "]";
            else
                s += " layers[" + std::to_string(t.layers.size()) + "]";
            Line(depth, s);
            if (!t.objectFromTexture.IsIdentity())
                Line(depth + 1, "objectFromTexture " + Matrix(t.objectFromTexture));
            for (const TextureMapEntry& e : t.map) {
                Line(depth + 1, "[" + Num(e.value) + "]");
                if (e.texture) PrintTexture(depth + 2, *e.texture);
            }
            for (const auto& layer : t.layers)
                if (layer) PrintTexture(depth + 1, *layer);
            return;
        }
        Line(depth, "texture @" + Where(sources, t.range));
        PrintPigment(depth + 1, t.pigment);
        PrintFinish(depth + 1, t.finish);
        if (t.normal)
            Line(depth + 1, std::string("normal ") + PatternKindName(t.normal->pattern->kind) +
                                " " + Num(t.normal->amount) +
                                (t.normal->normalMap
                                     ? " normal_map[" +
                                           std::to_string(t.normal->normalMap->entries.size()) + "]"
                                     : std::string()));
        if (!t.objectFromTexture.IsIdentity())
            Line(depth + 1, "objectFromTexture " + Matrix(t.objectFromTexture));
    }

    void PrintObject(int depth, const Object& o) {
        std::string s;
        struct Shape {
            std::string& s;
            void operator()(const Sphere& x) {
                s = "sphere center " + Vec(x.center) + " radius " + Num(x.radius);
            }
            void operator()(const Plane& x) {
                s = "plane normal " + Vec(x.normal) + " distance " + Num(x.distance);
            }
            void operator()(const Box& x) { s = "box " + Vec(x.corner1) + " " + Vec(x.corner2); }
            void operator()(const Cylinder& x) {
                s = "cylinder base " + Vec(x.base) + " cap " + Vec(x.cap) + " radius " +
                    Num(x.radius) + (x.open ? " open" : "");
            }
            void operator()(const Cone& x) {
                s = "cone base " + Vec(x.base) + " radius " + Num(x.baseRadius) + " cap " +
                    Vec(x.cap) + " radius " + Num(x.capRadius) + (x.open ? " open" : "");
            }
            void operator()(const Disc& x) {
                s = "disc center " + Vec(x.center) + " normal " + Vec(x.normal) + " radius " +
                    Num(x.radius) + (x.holeRadius != 0 ? " hole " + Num(x.holeRadius) : "");
            }
            void operator()(const Poly& x) {
                s = x.keyword + " order " + std::to_string(x.order) + " coefficients";
                for (double c : x.coefficients) s += " " + Num(c);
            }
            void operator()(const Blob& x) {
                s = "blob threshold " + Num(x.threshold);
                for (const BlobComponent& c : x.components)
                    s += c.cylinder ? " cylinder " + Vec(c.a) + " " + Vec(c.b) + " " +
                                          Num(c.radius) + " " + Num(c.strength)
                                    : " sphere " + Vec(c.a) + " " + Num(c.radius) + " " +
                                          Num(c.strength);
            }
            void operator()(const Superellipsoid& x) {
                s = "superellipsoid e " + Num(x.e) + " n " + Num(x.n);
            }
            /// The file's name without its folder: an export names it by its absolute path.
            static std::string FileName(const std::string& path) {
                std::size_t slash = path.find_last_of('/');
                return slash == std::string::npos ? path : path.substr(slash + 1);
            }
            void operator()(const SphereSweep& x) {
                static const char* kSplines[] = {"linear_spline", "b_spline", "cubic_spline"};
                s = std::string("sphere_sweep ") + kSplines[static_cast<int>(x.spline)] + " " +
                    std::to_string(x.spheres.size());
                for (const glm::dvec4& p : x.spheres) s += " " + Vec(glm::dvec3(p)) + " " + Num(p.w);
            }
            void operator()(const BicubicPatch& x) {
                s = "bicubic_patch type " + std::to_string(x.type) + " flatness " +
                    Num(x.flatness) + " u_steps " + std::to_string(x.uSteps) + " v_steps " +
                    std::to_string(x.vSteps);
                for (const glm::dvec3& p : x.points) s += " " + Vec(p);
            }
            void operator()(const Boxed<HeightField>& boxed) {
                const HeightField& x = *boxed;
                s = "height_field " +
                    (x.function ? "function " + std::to_string(x.functionWidth) + " " +
                                      std::to_string(x.functionHeight) + " { " +
                                      x.functionText + " }"
                                : x.format + " \"" + FileName(x.path) + "\"") +
                    (x.smooth ? " smooth" : "") + " water_level " + Num(x.waterLevel);
            }
            void operator()(const Boxed<Isosurface>& boxed) {
                const Isosurface& x = *boxed;
                s = "isosurface function { " + x.functionText + " } contained_by " +
                    (x.sphereContainer ? "sphere " + Vec(x.center) + " " + Num(x.radius)
                                       : "box " + Vec(x.corner1) + " " + Vec(x.corner2)) +
                    " threshold " + Num(x.threshold) + " accuracy " + Num(x.accuracy) +
                    " max_gradient " + Num(x.maxGradient) + (x.open ? " open" : "");
            }
            void operator()(const Torus& x) {
                s = "torus major " + Num(x.major) + " minor " + Num(x.minor) +
                    (x.sturm ? " sturm" : "");
            }
            void operator()(const Text& x) {
                s = "text font \"" + x.data->font + "\" string \"" + x.data->string +
                    "\" thickness " + Num(x.data->thickness) + " offset " + Vec(x.data->offset);
            }
            void operator()(const Lathe& x) {
                static const char* kSplines[] = {"linear", "quadratic", "cubic", "bezier"};
                s = std::string("lathe ") + kSplines[static_cast<int>(x.spline)] + " points " +
                    std::to_string(x.points.size());
            }
            void operator()(const PolygonShape& x) {
                s = "polygon points " + std::to_string(x.points.size());
            }
            void operator()(const Mesh& x) {
                s = "mesh vertices " + std::to_string(x.data->vertices.size()) + " faces " +
                    std::to_string(x.data->faces.size()) + " normals " +
                    std::to_string(x.data->normals.size()) +
                    (x.data->insideVector != glm::dvec3(0.0)
                         ? " inside_vector " + Vec(x.data->insideVector)
                         : std::string());
            }
            void operator()(const Sor& x) {
                s = "sor points " + std::to_string(x.points.size()) + (x.open ? " open" : "");
            }
            void operator()(const Prism& x) {
                static const char* kSplines[] = {"linear", "quadratic", "cubic", "bezier"};
                s = std::string("prism ") + kSplines[static_cast<int>(x.spline)] +
                    (x.conic ? " conic" : " linear") + " heights " + Num(x.height1) + " " +
                    Num(x.height2) + " points " + std::to_string(x.points.size()) +
                    (x.open ? " open" : "");
            }
            void operator()(const Csg& x) {
                s = std::string(CsgName(x.op)) + " (" + std::to_string(x.children.size()) +
                    " children)";
            }
        };
        std::visit(Shape{s}, o.shape);
        s += " @" + Where(sources, o.range);
        if (o.inverse) s += " inverse";
        if (o.noShadow) s += " no_shadow";
        if (o.hollow) s += " hollow";
        if (o.noImage) s += " no_image";
        if (o.noReflection) s += " no_reflection";
        if (o.doubleIlluminate) s += " double_illuminate";
        Line(depth, s);
        if (!o.parentFromObject.IsIdentity())
            Line(depth + 1, "parentFromObject " + Matrix(o.parentFromObject));
        if (o.texture) {
            PrintTexture(depth + 1, *o.texture);
            if (!o.objectFromTexture.IsIdentity())
                Line(depth + 2, "placed: objectFromTexture " + Matrix(o.objectFromTexture));
        }
        if (o.interior) {
            const Interior& i = *o.interior;
            std::string t = "interior @" + Where(sources, i.range) + " ior " + Num(i.ior);
            if (i.dispersion != 1) t += " dispersion " + Num(i.dispersion);
            if (i.fadeDistance != 0) t += " fade_distance " + Num(i.fadeDistance);
            if (i.fadePower != 0) t += " fade_power " + Num(i.fadePower);
            Line(depth + 1, t);
        }
        if (const Csg* c = o.AsCsg())
            for (const Object& child : c->children) PrintObject(depth + 1, child);
        if (o.clipping) {
            for (const Object& c : o.clipping->clippedBy) {
                Line(depth + 1, "clipped_by");
                PrintObject(depth + 2, c);
            }
            for (const Object& c : o.clipping->boundedBy) {
                Line(depth + 1, "bounded_by");
                PrintObject(depth + 2, c);
            }
        }
    }

    void Print(const Scene& scene) {
        const Camera& c = scene.camera;
        Line(0, scene.hasCamera ? "camera @" + Where(sources, c.range) : "camera (default)");
        Line(1, "location " + Vec(c.location));
        Line(1, "direction " + Vec(c.direction));
        Line(1, "right " + Vec(c.right));
        Line(1, "up " + Vec(c.up));
        for (const Light& l : scene.lights)
            Line(0, "light @" + Where(sources, l.range) + " position " + Vec(l.position) +
                        " colour " + Vec(l.colour) + (l.shadowless ? " shadowless" : ""));
        const GlobalSettings& g = scene.globals;
        Line(0, "global_settings");
        Line(1, "max_trace_level " + std::to_string(g.maxTraceLevel));
        Line(1, "adc_bailout " + Num(g.adcBailout));
        Line(1, "assumed_gamma " + Num(g.assumedGamma) + (g.assumedGammaSet ? "" : " (default)"));
        Line(1, "ambient_light " + Vec(g.ambientLight));
        if (g.rayOffset == RayOffsetMode::Fixed)
            Line(1, "ray_offset fixed " + Num(g.rayOffsetEpsilon));
        if (g.textureFilter != TextureFilter::Default)
            Line(1, std::string("texture_filter ") + TextureFilterName(g.textureFilter));
        Line(0, "background " + Col(scene.background));
        if (scene.version != 3.7) Line(0, "version " + Num(scene.version));
        if (scene.features.usesExtensions) {
            std::string e = "extensions";
            for (const std::string& x : scene.features.extensions) e += " " + x;
            Line(0, e);
        }
        Line(0, "objects " + std::to_string(scene.objects.size()) + " (" +
                    std::to_string(scene.CountObjects()) + " nodes)");
        for (const Object& o : scene.objects) PrintObject(1, o);
    }

    const support::SourceManager& sources;
    std::string out;
};

// ------------------------------------------------------------------------------ JSON

class JsonWriter {
  public:
    explicit JsonWriter(const support::SourceManager& sources) : sources(sources) {}

    static std::string Quote(std::string_view s) {
        std::string q = "\"";
        for (char c : s) {
            unsigned char u = static_cast<unsigned char>(c);
            if (c == '"' || c == '\\') {
                q += '\\';
                q += c;
            } else if (u < 0x20) {
                char buf[8];
                std::snprintf(buf, sizeof buf, "\\u%04x", u);
                q += buf;
            } else {
                q += c;
            }
        }
        return q + "\"";
    }
    static std::string N(double v) {
        if (!std::isfinite(v)) return "null";
        if (v == 0) v = 0;
        char buf[32];
        std::snprintf(buf, sizeof buf, "%.9g", v);
        return buf;
    }
    static std::string V(const glm::dvec3& v) {
        return "[" + N(v.x) + "," + N(v.y) + "," + N(v.z) + "]";
    }
    static std::string C(const Colour& c) {
        return "[" + N(c.rgb.r) + "," + N(c.rgb.g) + "," + N(c.rgb.b) + "," + N(c.filter) + "," +
               N(c.transmit) + "]";
    }
    static std::string B(bool b) { return b ? "true" : "false"; }
    static std::string M(const Transform& t) {
        if (t.IsIdentity()) return "null";
        const glm::dmat4& m = t.Matrix();
        std::string s = "[";
        for (int c = 0; c < 4; ++c)
            for (int r = 0; r < 3; ++r) s += (c || r ? "," : "") + N(m[c][r]);
        return s + "]";
    }
    std::string At(support::SourceRange r) const {
        if (!r.IsValid()) return "null";
        support::LineColumn p = sources.Position(r.file, r.begin);
        return "{\"file\":" + Quote(sources.Path(r.file)) + ",\"line\":" + std::to_string(p.line) +
               ",\"column\":" + std::to_string(p.column) + "}";
    }

    std::string PigmentJson(const scene::Pigment& p) {
        std::string s = "{\"kind\":" + Quote(PigmentKindName(p.kind)) +
                        ",\"colour\":" + C(p.colour) + ",\"checker\":[" + C(p.checker[0]) + "," +
                        C(p.checker[1]) + "]";
        if (p.image) {
            const ImageMap& im = *p.image;
            s += ",\"image\":{\"format\":" + Quote(im.format) + ",\"path\":" + Quote(im.path) +
                 ",\"resolvedPath\":" + Quote(im.resolvedPath) +
                 ",\"mapType\":" + std::to_string(im.mapType) +
                 ",\"interpolate\":" + std::to_string(im.interpolate) + ",\"once\":" + B(im.once) +
                 "}";
        }
        return s + ",\"textureFromPigment\":" + M(p.textureFromPigment) + ",\"at\":" + At(p.range) +
               "}";
    }
    std::string FinishJson(const scene::Finish& f) {
        const Reflection& r = f.reflection;
        return "{\"ambient\":" + V(f.ambient) + ",\"emission\":" + V(f.emission) +
               ",\"diffuse\":" + N(f.diffuse) + ",\"brilliance\":" + N(f.brilliance) +
               ",\"phong\":" + N(f.phong) + ",\"phongSize\":" + N(f.phongSize) +
               ",\"specular\":" + N(f.specular) + ",\"roughness\":" + N(f.roughness) +
               ",\"metallic\":" + N(f.metallic) + ",\"conserveEnergy\":" + B(f.conserveEnergy) +
               ",\"fresnelMode\":" + Quote(FresnelModeName(f.fresnelMode)) +
               ",\"reflection\":{\"min\":" + V(r.min) + ",\"max\":" + V(r.max) +
               ",\"fresnel\":" + B(r.fresnel) + ",\"falloff\":" + N(r.falloff) +
               ",\"exponent\":" + N(r.exponent) + ",\"metallic\":" + N(r.metallic) + "}" +
               ",\"at\":" + At(f.range) + "}";
    }
    std::string TextureJson(const scene::Texture& t) {
        std::string s = "{\"pigment\":" + PigmentJson(t.pigment) +
                        ",\"finish\":" + FinishJson(t.finish) +
                        ",\"hasNormal\":" + B(t.normal != nullptr);
        if (t.pattern) {
            s += ",\"pattern\":" + Quote(PatternKindName(t.pattern->kind)) + ",\"map\":[";
            for (std::size_t i = 0; i < t.map.size(); ++i)
                s += (i ? "," : "") + std::string("{\"value\":") + N(t.map[i].value) +
                     ",\"texture\":" + (t.map[i].texture ? TextureJson(*t.map[i].texture) : "null") +
                     "}";
            s += "]";
        }
        if (!t.layers.empty()) {
            s += ",\"layers\":[";
            for (std::size_t i = 0; i < t.layers.size(); ++i)
                s += (i ? "," : "") + (t.layers[i] ? TextureJson(*t.layers[i]) : "null");
            s += "]";
        }
        return s + ",\"objectFromTexture\":" + M(t.objectFromTexture) + ",\"at\":" + At(t.range) +
               "}";
    }
    std::string ObjectJson(const scene::Object& o) {
        std::string s = "{";
        struct Shape {
            std::string& s;
            JsonWriter& w;
            void operator()(const Sphere& x) {
                s += "\"kind\":\"sphere\",\"center\":" + V(x.center) + ",\"radius\":" + N(x.radius);
            }
            void operator()(const Plane& x) {
                s += "\"kind\":\"plane\",\"normal\":" + V(x.normal) +
                     ",\"distance\":" + N(x.distance);
            }
            void operator()(const Box& x) {
                s +=
                    "\"kind\":\"box\",\"corner1\":" + V(x.corner1) + ",\"corner2\":" + V(x.corner2);
            }
            void operator()(const Cylinder& x) {
                s += "\"kind\":\"cylinder\",\"base\":" + V(x.base) + ",\"cap\":" + V(x.cap) +
                     ",\"radius\":" + N(x.radius) + ",\"open\":" + B(x.open);
            }
            void operator()(const Cone& x) {
                s += "\"kind\":\"cone\",\"base\":" + V(x.base) +
                     ",\"baseRadius\":" + N(x.baseRadius) + ",\"cap\":" + V(x.cap) +
                     ",\"capRadius\":" + N(x.capRadius) + ",\"open\":" + B(x.open);
            }
            void operator()(const Disc& x) {
                s += "\"kind\":\"disc\",\"center\":" + V(x.center) + ",\"normal\":" + V(x.normal) +
                     ",\"radius\":" + N(x.radius) + ",\"holeRadius\":" + N(x.holeRadius);
            }
            void operator()(const Poly& x) {
                s += "\"kind\":" + Quote(x.keyword) + ",\"order\":" + std::to_string(x.order) +
                     ",\"coefficients\":[";
                for (std::size_t i = 0; i < x.coefficients.size(); ++i)
                    s += (i ? "," : "") + N(x.coefficients[i]);
                s += "]";
            }
            void operator()(const Blob& x) {
                s += "\"kind\":\"blob\",\"threshold\":" + N(x.threshold) + ",\"components\":[";
                for (std::size_t i = 0; i < x.components.size(); ++i) {
                    const BlobComponent& c = x.components[i];
                    s += std::string(i ? "," : "") + "{\"cylinder\":" + B(c.cylinder) +
                         ",\"a\":" + V(c.a) + ",\"b\":" + V(c.b) + ",\"radius\":" +
                         N(c.radius) + ",\"strength\":" + N(c.strength) + "}";
                }
                s += "]";
            }
            void operator()(const Superellipsoid& x) {
                s += "\"kind\":\"superellipsoid\",\"e\":" + N(x.e) + ",\"n\":" + N(x.n);
            }
            void operator()(const SphereSweep& x) {
                s += "\"kind\":\"sphere_sweep\",\"spline\":" +
                     std::to_string(static_cast<int>(x.spline)) + ",\"spheres\":[";
                for (std::size_t i = 0; i < x.spheres.size(); ++i)
                    s += (i ? "," : "") + V(glm::dvec3(x.spheres[i])) + "," + N(x.spheres[i].w);
                s += "]";
            }
            void operator()(const BicubicPatch& x) {
                s += "\"kind\":\"bicubic_patch\",\"type\":" + std::to_string(x.type) +
                     ",\"flatness\":" + N(x.flatness) + ",\"uSteps\":" + std::to_string(x.uSteps) +
                     ",\"vSteps\":" + std::to_string(x.vSteps) + ",\"points\":[";
                for (std::size_t i = 0; i < x.points.size(); ++i) s += (i ? "," : "") + V(x.points[i]);
                s += "]";
            }
            void operator()(const Boxed<HeightField>& boxed) {
                const HeightField& x = *boxed;
                s += "\"kind\":\"height_field\",\"format\":" + Quote(x.format) +
                     ",\"path\":" + Quote(x.path) + ",\"function\":" + Quote(x.functionText) +
                     ",\"functionWidth\":" + std::to_string(x.functionWidth) +
                     ",\"functionHeight\":" + std::to_string(x.functionHeight) +
                     ",\"smooth\":" + B(x.smooth) + ",\"waterLevel\":" + N(x.waterLevel);
            }
            void operator()(const Boxed<Isosurface>& boxed) {
                const Isosurface& x = *boxed;
                s += "\"kind\":\"isosurface\",\"function\":" + Quote(x.functionText) +
                     ",\"container\":" + Quote(x.sphereContainer ? "sphere" : "box") +
                     ",\"threshold\":" + N(x.threshold) + ",\"accuracy\":" + N(x.accuracy) +
                     ",\"maxGradient\":" + N(x.maxGradient) + ",\"open\":" + B(x.open);
            }
            void operator()(const Torus& x) {
                s += "\"kind\":\"torus\",\"major\":" + N(x.major) + ",\"minor\":" + N(x.minor) +
                     ",\"sturm\":" + B(x.sturm);
            }
            void operator()(const Text& x) {
                s += "\"kind\":\"text\",\"font\":" + Quote(x.data->font) +
                     ",\"string\":" + Quote(x.data->string) +
                     ",\"thickness\":" + N(x.data->thickness) + ",\"offset\":" + V(x.data->offset);
            }
            void operator()(const Lathe& x) {
                s += "\"kind\":\"lathe\",\"spline\":" + N(static_cast<int>(x.spline)) +
                     ",\"points\":" + Points(x.points);
            }
            void operator()(const PolygonShape& x) {
                s += "\"kind\":\"polygon\",\"points\":[";
                for (std::size_t i = 0; i < x.points.size(); ++i) s += (i ? "," : "") + V(x.points[i]);
                s += "]";
            }
            void operator()(const Mesh& x) {
                s += "\"kind\":\"mesh\",\"vertices\":" + std::to_string(x.data->vertices.size()) +
                     ",\"faces\":" + std::to_string(x.data->faces.size()) +
                     ",\"normals\":" + std::to_string(x.data->normals.size()) +
                     ",\"insideVector\":" + V(x.data->insideVector);
            }
            void operator()(const Sor& x) {
                s += "\"kind\":\"sor\",\"open\":" + B(x.open) + ",\"points\":" + Points(x.points);
            }
            std::string Points(const std::vector<glm::dvec2>& points) {
                std::string r = "[";
                for (std::size_t i = 0; i < points.size(); ++i)
                    r += (i ? "," : "") + V(glm::dvec3(points[i], 0.0));
                return r + "]";
            }
            void operator()(const Prism& x) {
                s += "\"kind\":\"prism\",\"spline\":" + N(static_cast<int>(x.spline)) +
                     ",\"conic\":" + B(x.conic) + ",\"open\":" + B(x.open) +
                     ",\"height1\":" + N(x.height1) + ",\"height2\":" + N(x.height2) +
                     ",\"points\":" + Points(x.points);
            }
            void operator()(const Csg& x) {
                s += "\"kind\":" + Quote(CsgName(x.op)) + ",\"children\":[";
                for (std::size_t i = 0; i < x.children.size(); ++i)
                    s += (i ? "," : "") + w.ObjectJson(x.children[i]);
                s += "]";
            }
        };
        std::visit(Shape{s, *this}, o.shape);
        s += ",\"parentFromObject\":" + M(o.parentFromObject);
        s += ",\"texture\":" + (o.texture ? TextureJson(*o.texture) : std::string("null"));
        s += ",\"objectFromTexture\":" + M(o.objectFromTexture);
        if (o.interior) {
            const Interior& i = *o.interior;
            s += ",\"interior\":{\"ior\":" + N(i.ior) + ",\"dispersion\":" + N(i.dispersion) +
                 ",\"fadeDistance\":" + N(i.fadeDistance) + ",\"fadePower\":" + N(i.fadePower) +
                 ",\"at\":" + At(i.range) + "}";
        } else {
            s += ",\"interior\":null";
        }
        s += ",\"inverse\":" + B(o.inverse) + ",\"noShadow\":" + B(o.noShadow) +
             ",\"hollow\":" + B(o.hollow) + ",\"at\":" + At(o.range) + "}";
        return s;
    }

    std::string SceneJson(const scene::Scene& sc) {
        const Camera& c = sc.camera;
        std::string s = "{\"camera\":{\"default\":" + B(!sc.hasCamera) +
                        ",\"location\":" + V(c.location) + ",\"direction\":" + V(c.direction) +
                        ",\"right\":" + V(c.right) + ",\"up\":" + V(c.up) +
                        ",\"at\":" + At(c.range) + "}";
        s += ",\"lights\":[";
        for (std::size_t i = 0; i < sc.lights.size(); ++i) {
            const Light& l = sc.lights[i];
            s += std::string(i ? "," : "") + "{\"position\":" + V(l.position) +
                 ",\"colour\":" + V(l.colour) + ",\"shadowless\":" + B(l.shadowless) +
                 ",\"at\":" + At(l.range) + "}";
        }
        const GlobalSettings& g = sc.globals;
        s += "],\"globals\":{\"maxTraceLevel\":" + std::to_string(g.maxTraceLevel) +
             ",\"adcBailout\":" + N(g.adcBailout) + ",\"assumedGamma\":" + N(g.assumedGamma) +
             ",\"assumedGammaSet\":" + B(g.assumedGammaSet) +
             ",\"ambientLight\":" + V(g.ambientLight) +
             ",\"rayOffset\":" + Quote(g.rayOffset == RayOffsetMode::Fixed ? "fixed" : "robust") +
             ",\"rayOffsetEpsilon\":" + N(g.rayOffsetEpsilon) +
             ",\"textureFilter\":" + Quote(TextureFilterName(g.textureFilter)) + "}";
        s += ",\"background\":" + C(sc.background) + ",\"version\":" + N(sc.version);
        s += ",\"extensions\":[";
        for (std::size_t i = 0; i < sc.features.extensions.size(); ++i)
            s += (i ? "," : "") + Quote(sc.features.extensions[i]);
        s += "],\"objects\":[";
        for (std::size_t i = 0; i < sc.objects.size(); ++i)
            s += (i ? "," : "") + ObjectJson(sc.objects[i]);
        return s + "]}\n";
    }

    const support::SourceManager& sources;
};

}  // namespace

std::string DumpScene(const Scene& scene, const support::SourceManager& sources) {
    TextPrinter p(sources);
    p.Print(scene);
    return p.out;
}

std::string DumpSceneJson(const Scene& scene, const support::SourceManager& sources) {
    JsonWriter w(sources);
    return w.SceneJson(scene);
}

}  // namespace snell::scene
