#include "interpreter/value.h"

#include <cstdio>

namespace snell::interp {

std::string_view KindName(ValueKind kind) {
    switch (kind) {
        case ValueKind::None:
            return "nothing";
        case ValueKind::Error:
            return "error";
        case ValueKind::Float:
            return "float";
        case ValueKind::Vector:
            return "vector";
        case ValueKind::Colour:
            return "colour";
        case ValueKind::String:
            return "string";
        case ValueKind::Matrix:
            return "matrix";
        case ValueKind::Macro:
            return "macro";
        case ValueKind::Object:
            return "object";
        case ValueKind::Light:
            return "light_source";
        case ValueKind::Camera:
            return "camera";
        case ValueKind::Texture:
            return "texture";
        case ValueKind::Pigment:
            return "pigment";
        case ValueKind::ColourMap:
            return "color_map";
        case ValueKind::SlopeMap:
            return "slope_map";
        case ValueKind::PigmentMap:
            return "pigment_map";
        case ValueKind::NormalMap:
            return "normal_map";
        case ValueKind::TextureMap:
            return "texture_map";
        case ValueKind::SkySphere:
            return "sky_sphere";
        case ValueKind::File:
            return "file";
        case ValueKind::Finish:
            return "finish";
        case ValueKind::Normal:
            return "normal";
        case ValueKind::Interior:
            return "interior";
        case ValueKind::Material:
            return "material";
        case ValueKind::Transform:
            return "transform";
        case ValueKind::Reflection:
            return "reflection";
        case ValueKind::ImageMap:
            return "image_map";
        case ValueKind::Array:
            return "array";
        case ValueKind::Deferred:
            return "unsupported value";
        case ValueKind::Function:
            return "function";
        case ValueKind::ObjectPart:
            return "object part";
    }
    return "value";
}

Value Value::Float(double f) {
    Value v;
    v.kind = ValueKind::Float;
    v.dims = 1;
    v.c[0] = f;
    return v;
}

Value Value::Vector(const double* components, int count) {
    Value v;
    v.kind = ValueKind::Vector;
    v.dims = static_cast<std::uint8_t>(count);
    for (int i = 0; i < count && i < 5; ++i) v.c[i] = components[i];
    return v;
}

Value Value::Vector3(const glm::dvec3& p) {
    double c3[3] = {p.x, p.y, p.z};
    return Vector(c3, 3);
}

Value Value::Colour(const scene::Colour& col) {
    double c5[5] = {col.rgb.r, col.rgb.g, col.rgb.b, col.filter, col.transmit};
    return Colour5(c5);
}

Value Value::Colour5(const double* rgbft) {
    Value v;
    v.kind = ValueKind::Colour;
    v.dims = 5;
    for (int i = 0; i < 5; ++i) v.c[i] = rgbft[i];
    return v;
}

Value Value::String(std::string text) {
    Value v;
    v.kind = ValueKind::String;
    v.ref = std::make_shared<StringValue>(StringValue{std::move(text)});
    return v;
}

Value Value::ErrorValue() {
    Value v;
    v.kind = ValueKind::Error;
    return v;
}

scene::Colour Value::AsColour() const {
    scene::Colour col;
    col.rgb = {c[0], c[1], c[2]};
    col.filter = c[3];
    col.transmit = c[4];
    return col;
}

std::string Value::ToString() const {
    char buf[64];
    switch (kind) {
        case ValueKind::Float:
            std::snprintf(buf, sizeof buf, "%.9g", c[0]);
            return buf;
        case ValueKind::Vector:
        case ValueKind::Colour: {
            std::string s = kind == ValueKind::Colour ? "rgbft <" : "<";
            for (int i = 0; i < dims; ++i) {
                std::snprintf(buf, sizeof buf, "%s%.9g", i ? ", " : "", c[i]);
                s += buf;
            }
            return s + ">";
        }
        case ValueKind::String:
            return "\"" + AsString() + "\"";
        default:
            return std::string(KindName(kind));
    }
}

}  // namespace snell::interp
