#pragma once

#include "scene/scene.h"
#include "support/diagnostics.h"
#include "support/source.h"

#include <glm/vec3.hpp>

#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace snell::grammar {
struct Item;
}

/// Run-time values of the scene language. A Value is 64 bytes: a kind, up to five numbers
/// inline (floats, vectors and colours never touch the heap) and one shared pointer for
/// strings and block values (objects, textures...). Block values are immutable once shared;
/// a consumer that holds the only reference may move the payload out (see TakeObject).
namespace snell::interp {

enum class ValueKind : std::uint8_t {
    None,   ///< no value (a statement such as global_settings produced nothing)
    Error,  ///< the result of a failed evaluation: using it fails silently (no cascade)
    Float,
    Vector,  ///< 2 to 5 components
    Colour,  ///< 5 components: r g b filter transmit
    String,
    Matrix,  ///< the 12 numbers of `matrix <...>`
    Macro,
    Object,
    Light,
    Camera,
    Texture,
    Pigment,
    Finish,
    Normal,
    Interior,
    Material,
    Transform,
    Reflection,  ///< `reflection { ... }` inside a finish
    ImageMap,    ///< `image_map { ... }` inside a pigment
    Array,       ///< `array[n][m] { ... }`
    Deferred,    ///< declared from something snell does not support: an error when used
    ColourMap,   ///< `color_map { [v colour] ... }` (payload scene::ColourMap)
    Function,    ///< `function { ... }` (payload const fn::Program, function/program.h)
    SlopeMap,    ///< `slope_map { [v <height, slope>] ... }` (payload SlopeMapValue)
    SkySphere,   ///< `sky_sphere { ... }` (payload scene::SkySphere)
    ObjectPart,  ///< clipped_by, bounded_by, mesh2's lists: parts of an object block
    File,        ///< `#fopen F "name" read|write|append` (payload FileHandle, file_io.cpp)
    PigmentMap,  ///< `pigment_map { [v pigment] ... }` (payload scene::PigmentMap)
    NormalMap,   ///< `normal_map { [v normal] ... }` (payload scene::NormalMap)
    TextureMap,  ///< `texture_map { [v texture] ... }` (payload TextureMapValue)
};

/// "float", "vector", "object"... for messages.
std::string_view KindName(ValueKind kind);


/// An object block: the scene node plus light sources placed inside it (POV-Ray allows lights
/// in CSG; they move with it and end up in the scene's light list).
struct ObjectValue {
    scene::Object object;
    std::vector<scene::Light> lights;
};

/// A texture plus an ior that came from a finish inside it (applied to the object's interior).
struct TextureValue {
    scene::Texture texture;
    std::optional<double> finishIor;
};

struct FinishValue {
    scene::Finish finish;
    std::optional<double> ior;  ///< `ior` written in the finish
};

struct ReflectionValue {
    scene::Reflection reflection;
    std::optional<scene::FresnelMode> mode;  ///< `fresnel schlick|polarized` (extension)
};

/// `normal { ... }`.
struct NormalValue {
    scene::Normal normal;
    bool unsupported = false;  ///< held something snell does not render (it stays smooth)
};

struct TextureMapValue {
    std::vector<scene::TextureMapEntry> entries;
};

struct SlopeMapValue {
    std::vector<scene::SlopeEntry> entries;
};

struct MaterialValue {
    std::shared_ptr<const TextureValue> texture;
    std::shared_ptr<const scene::Interior> interior;
};

struct StringValue {
    std::string text;
};

class Value {
  public:
    Value() = default;

    static Value Float(double f);
    static Value Vector(const double* components, int count);
    static Value Vector3(const glm::dvec3& v);
    static Value Colour(const scene::Colour& c);
    static Value Colour5(const double* rgbft);
    static Value String(std::string text);
    static Value ErrorValue();
    /// A block value; `kind` says which payload type `data` holds.
    template <class T>
    static Value Block(ValueKind kind, std::shared_ptr<T> data) {
        Value v;
        v.kind = kind;
        v.ref = std::move(data);
        return v;
    }

    ValueKind Kind() const { return kind; }
    bool Is(ValueKind k) const { return kind == k; }
    bool IsNumeric() const {
        return kind == ValueKind::Float || kind == ValueKind::Vector || kind == ValueKind::Colour;
    }
    /// Number of components: 1 for floats, 2..5 for vectors, 5 for colours.
    int Dims() const { return dims; }
    double Num(int i) const { return c[i]; }
    double AsFloat() const { return c[0]; }
    const double* Components() const { return c.data(); }
    glm::dvec3 AsVec3() const { return {c[0], c[1], c[2]}; }
    scene::Colour AsColour() const;
    const std::string& AsString() const { return Payload<StringValue>().text; }

    template <class T>
    const T& Payload() const {
        return *static_cast<const T*>(ref.get());
    }
    /// The payload for modification: moved out if this value holds the only reference,
    /// copied otherwise (a declared object used twice).
    template <class T>
    T TakePayload() {
        if (ref.use_count() == 1) return std::move(*static_cast<T*>(ref.get()));
        return *static_cast<const T*>(ref.get());
    }

    /// The shared payload itself (to keep it alive beyond this value).
    const std::shared_ptr<void>& PayloadPtr() const { return ref; }
    /// True when this value holds the only reference to its payload.
    bool Unique() const { return ref.use_count() == 1; }

    /// Readable text for #debug and messages ("<1, 2, 3>", "object"...).
    std::string ToString() const;

  private:
    ValueKind kind = ValueKind::None;
    std::uint8_t dims = 0;
    std::array<double, 5> c{};
    std::shared_ptr<void> ref;
};

/// A #declare whose value uses features snell does not support (a POV-Ray include file's
/// marble texture, say). The errors are kept and reported where the name is first used, so
/// declarations nobody uses do no harm.
struct DeferredValue {
    std::vector<support::Diagnostic> diagnostics;
    bool reported = false;
};

/// `array[d1][d2]... { ... }`: row-major elements; an element never assigned is None.
struct ArrayValue {
    std::vector<int> dims;
    std::vector<Value> elements;
};

}  // namespace snell::interp
