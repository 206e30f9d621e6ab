#pragma once

#include <array>
#include <cstdint>
#include <cstddef>
#include <initializer_list>
#include <iterator>
#include <memory>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <variant>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "scene/transform.h"
#include "support/page_allocator.h"
#include "support/source.h"

namespace snell::fn {
class Program;  // function/program.h: a compiled function (the scene only holds it)
}

/// The evaluated scene: plain data, no behaviour beyond small helpers. The interpreter writes
/// it, the renderer, the dumper and the POV-Ray exporter read it. Every node keeps the source
/// range of the statement that made it, so later stages can report errors at the right place.
namespace snell::scene {

/// A POV-Ray colour: linear rgb plus filter (tinted transparency) and transmit (untinted).
struct Colour {
    glm::dvec3 rgb{0.0};
    double filter = 0.0;
    double transmit = 0.0;

    std::string ToString() const;
    bool operator==(const Colour&) const = default;
};

// ---------------------------------------------------------------------------------- textures

enum class PigmentKind { Solid, Checker, ImageMap, Pattern };

/// POV-Ray's procedural patterns (render/texture/pattern.h evaluates them).
enum class PatternKind {
    Agate,
    Boxed,
    Bozo,
    Brick,
    Bumps,
    Cells,
    Crackle,
    Cylindrical,
    Dents,
    Gradient,
    Granite,
    Hexagon,
    Leopard,
    Marble,
    Onion,
    Planar,
    Quilted,
    Radial,
    Ripples,
    Spherical,
    Spiral1,
    Spiral2,
    Spotted,
    Waves,
    Wood,
    Wrinkles,
    Checker,
    Mandel,
    Julia,
    Average  ///< the weighted average of a map's entries (their values are the weights)
};

/// How a pattern's value is shaped before the map lookup (`ramp_wave`...).
enum class WaveType { Ramp, Triangle, Sine, Scallop, Cubic, Poly };

/// A `warp { }` (or the classic turbulence of a pattern body, the first warp of the list).
struct Warp {
    enum class Kind { Turbulence, Repeat, BlackHole };
    Kind kind = Kind::Turbulence;
    glm::dvec3 turbulence{0.0};  ///< Turbulence: the amount per axis
    int octaves = 6;
    double omega = 0.5;      ///< kept in single precision, as POV-Ray
    double lambda = 2.0;     ///< kept in single precision, as POV-Ray
    glm::dvec3 repeat{0.0};  ///< Repeat: the step (one axis), offset and flip below
    glm::dvec3 offset{0.0};
    glm::dvec3 flip{0.0};
    glm::dvec3 centre{0.0};  ///< BlackHole
    double strength = 1.0, radius = 1.0, falloff = 2.0;
    bool inverse = false;
    /// Transforms among the warps of a pattern: a plain transform of the point.
    bool isTransform = false;
    Transform transform;
};

/// One colour_map entry: the colour at `value` (entries sorted by value).
struct MapEntry {
    double value = 0.0;
    Colour colour;
};

/// A procedural pattern and its modifiers: the value in [0, 1] that a map turns into a colour.
struct Pattern {
    PatternKind kind = PatternKind::Bozo;
    glm::dvec3 vector{1, 0, 0};  ///< gradient: the direction; brick: the size
    double mortar = 0.5;         ///< brick
    double param = 0.0;          ///< agate_turb, spiral arms, crackle metric, quilted c0...
    double param2 = 0.0;         ///< quilted c1
    WaveType wave = WaveType::Ramp;
    bool waveSet = false;
    double waveExponent = 1.0;  ///< poly_wave
    double frequency = 1.0;     ///< single precision, as POV-Ray
    double phase = 0.0;         ///< single precision, as POV-Ray
    int noiseGenerator = 2;
    /// Warps in the order written; the body's classic `turbulence` is the first.
    std::vector<Warp> warps;
    /// Index of the classic turbulence in `warps` (-1: none). Marble, wood, agate and the
    /// spirals read it themselves instead of warping the point.
    int classicTurbulence = -1;
    // crackle and cells
    glm::dvec3 form{-1, 1, 0};  ///< crackle: weights of the three nearest distances
    double offset = 0.0;        ///< crackle: added to every distance
    bool solid = false;         ///< crackle: one value per cell
    // mandel, julia, magnet
    int iterations = 0;
    double exponent = 2.0;
    glm::dvec2 juliaParam{0.0};  ///< julia: the complex constant
    int magnetType = 1;          ///< magnet 1 or 2
    int interiorType = 0, exteriorType = 1;
    double interiorFactor = 1.0, exteriorFactor = 1.0;
    // slope: the direction (unit) and optional altitude direction, each with its range
    glm::dvec3 slopeDirection{0, 1, 0};
    glm::dvec2 slopeRange{0, 1};
    glm::dvec3 altitudeDirection{0.0};  ///< zero: no altitude term
    glm::dvec2 altitudeRange{0, 1};
};

/// A colour_map.
struct ColourMap {
    std::vector<MapEntry> entries;
};

/// The pattern's keyword ("bozo", "gradient"...).
const char* PatternKindName(PatternKind k);
/// The wave type's keyword ("ramp_wave"...).
const char* WaveTypeName(WaveType w);

/// `image_map { png "file" map_type N interpolate N once }`.
struct ImageMap {
    std::string format;        ///< "png", "exr", "jpeg", "tiff", "ppm", "tga", "gif", "sys"
    std::string path;          ///< as written in the scene
    std::string resolvedPath;  ///< found through the library path; empty if not found
    int mapType = 0;           ///< 0 planar, 1 spherical, 2 cylindrical, 5 torus
    int interpolate = 0;       ///< 0 none, 2 bilinear, 4 normalized distance
    bool once = false;
    double filterAll = 0.0;
    double transmitAll = 0.0;
    support::SourceRange range;
};

struct PigmentMap;
struct Pigment {
    PigmentKind kind = PigmentKind::Solid;
    Colour colour;                          ///< Solid
    std::array<Colour, 2> checker{};        ///< Checker: the two colours
    std::shared_ptr<const ImageMap> image;  ///< ImageMap
    /// Pattern: the pattern, and its colour_map (null: the pattern's default map). Checker,
    /// brick and hexagon list their colours in `checker`/`listColours` instead.
    std::shared_ptr<const scene::Pattern> pattern;
    std::shared_ptr<const ColourMap> colourMap;
    std::array<Colour, 3> listColours{};
    int listCount = 0;             ///< colours given as a list (brick 2, hexagon 3)
    /// Pattern: a pigment_map, or the pigments of a checker/brick/hexagon list (entry i at
    /// value i), used instead of the colours: the entries' pigments are evaluated at the
    /// point after the pattern's warps, each in its own placement, and blended.
    std::shared_ptr<const PigmentMap> pigmentMap;
    /// uv_mapping: the pattern is evaluated at the surface's <u, v, 0> instead of the point.
    bool uvMapping = false;
    Transform textureFromPigment;  ///< the pigment's own modifiers
    support::SourceRange range;
};

/// One pigment_map entry: the pigment at `value` (entries sorted by value).
struct PigmentMapEntry {
    double value = 0.0;
    Pigment pigment;
};
struct PigmentMap {
    std::vector<PigmentMapEntry> entries;
};

/// `reflection { Cmin, Cmax fresnel falloff exponent metallic }` after POV-Ray's rules.
struct Reflection {
    glm::dvec3 min{0.0};
    glm::dvec3 max{0.0};
    bool fresnel = false;
    double falloff = 1.0;
    double exponent = 1.0;
    double metallic = 0.0;
    /// Where `fresnel` was turned on (for the interpreter's "fresnel without ior" warning).
    support::SourceRange fresnelRange;
};

/// How the Fresnel term is computed. Exact is POV-Ray's; the others are teaching extensions:
/// Schlick's approximation (with the transmitted angle when leaving the denser medium),
/// Polarized (the average of the s and p terms computed apart: equal to Exact), S and P (light
/// polarized perpendicular / parallel to the plane of incidence: Rp is 0 at Brewster's angle)
/// and SchlickNaive (R0 from the relative ior and the incident angle on both sides, without
/// the total-internal-reflection handling: the failure the lecture warns about).
enum class FresnelMode { Exact, Schlick, Polarized, S, P, SchlickNaive };
/// The mode as scene files spell it after `fresnel` ("exact" for Exact, which is `on`).
const char* FresnelModeName(FresnelMode m);

struct Finish {
    glm::dvec3 ambient{0.1};
    glm::dvec3 emission{0.0};
    double diffuse = 0.6;
    double brilliance = 1.0;
    double phong = 0.0;
    double phongSize = 40.0;
    double specular = 0.0;
    double roughness = 0.05;
    double metallic = 0.0;  ///< highlight tint by the pigment (finish-level `metallic`)
    Reflection reflection;
    bool conserveEnergy = false;
    FresnelMode fresnelMode = FresnelMode::Exact;
    support::SourceRange range;
};

/// One slope_map entry: at pattern value `value`, the bump height and its slope.
struct SlopeEntry {
    double value = 0.0;
    double height = 0.0;
    double slope = 0.0;
};

/// `normal { pattern [amount] bump_size accuracy slope_map transforms }`: perturbs the surface
/// normal (render/texture/normal.h). bumps, dents, ripples, waves and wrinkles have their own
/// formulas; any other pattern tilts the normal against its gradient, sampled as POV-Ray does.
struct NormalMap;
struct Normal {
    std::shared_ptr<const scene::Pattern> pattern;  ///< null: no perturbation
    double amount = 0.5;     ///< bump_size (the float after the pattern keyword)
    double accuracy = 0.02;  ///< the sampling distance of the gradient
    std::vector<SlopeEntry> slopeMap;  ///< empty: the pattern's value is the height
    /// A normal_map or a list of normals (entry i at value i): the entries' perturbed normals
    /// are blended by the pattern's value; `amount` and slopeMap are unused then.
    std::shared_ptr<const NormalMap> normalMap;
    bool uvMapping = false;
    Transform textureFromNormal;       ///< the normal's own modifiers
    support::SourceRange range;
};

struct NormalMapEntry {
    double value = 0.0;
    Normal normal;
};
struct NormalMap {
    std::vector<NormalMapEntry> entries;
};

struct Texture;
/// One texture_map entry (or the i-th texture of a block pattern, at value i).
struct TextureMapEntry {
    double value = 0.0;
    std::shared_ptr<const Texture> texture;
};

/// A texture is one of three things: a plain texture (pigment, finish, normal); a patterned
/// texture (`pattern` set: texture_map or a checker/brick/hexagon of textures), whose entries
/// are each shaded in full and their colours blended, as POV-Ray does; or a layered texture
/// (`layers` not empty: plain textures, the bottom one first). The transforms of a patterned
/// or layered texture apply to everything in it.
struct Texture {
    Pigment pigment;
    Finish finish;
    /// Null: the surface normal as it is.
    std::shared_ptr<const Normal> normal;
    std::shared_ptr<const Pattern> pattern;  ///< patterned texture
    std::vector<TextureMapEntry> map;        ///< patterned texture: entries sorted by value
    bool uvMapping = false;                  ///< patterned texture: the pattern at <u, v, 0>
    std::vector<std::shared_ptr<const Texture>> layers;  ///< layered texture, bottom first
    Transform objectFromTexture;  ///< the texture's own modifiers
    support::SourceRange range;

    bool IsPlain() const { return !pattern && layers.empty(); }
};

struct Interior {
    double ior = 1.0;
    double dispersion = 1.0;
    double fadeDistance = 0.0;
    double fadePower = 0.0;
    support::SourceRange range;
};

// ---------------------------------------------------------------------------------- shapes

struct Sphere {
    glm::dvec3 center{0.0};
    double radius = 1.0;
};
/// `plane { normal, distance }`: points with dot(p, normal) = distance; inside is below.
struct Plane {
    glm::dvec3 normal{0, 1, 0};
    double distance = 0.0;
};
struct Box {
    glm::dvec3 corner1{-1.0};
    glm::dvec3 corner2{1.0};
};
struct Cylinder {
    glm::dvec3 base{0.0};
    glm::dvec3 cap{0, 1, 0};
    double radius = 1.0;
    bool open = false;
};
struct Cone {
    glm::dvec3 base{0.0};
    double baseRadius = 1.0;
    glm::dvec3 cap{0, 1, 0};
    double capRadius = 0.0;
    bool open = false;
};
struct Disc {
    glm::dvec3 center{0.0};
    glm::dvec3 normal{0, 1, 0};
    double radius = 1.0;
    double holeRadius = 0.0;
};
/// In the xz plane around the y axis, as POV-Ray.
struct Torus {
    double major = 1.0;
    double minor = 0.25;
    bool sturm = false;
};

/// `text { ttf "font" "string" thickness, offset }`: the glyph outlines in the xy plane (one
/// em is one unit, the first glyph's left edge at x = 0), extruded from z = 0 to z = thickness,
/// each glyph after the first moved by its advance, the font's kerning and `offset`.
struct TextData {
    std::string font;          ///< as written in the scene
    std::string resolvedPath;  ///< found like an include file
    std::string string;
    double thickness = 1.0;
    glm::dvec3 offset{0.0};
};
/// Shared, so that the variant of Object stays small.
struct Text {
    std::shared_ptr<const TextData> data;
};

enum class PrismSpline { Linear, Quadratic, Cubic, Bezier };
/// `prism { [spline] [linear_sweep|conic_sweep] height1, height2, N, <u, v>... [open] }`:
/// a profile in the xz plane (u along x, v along z) swept along y between the two heights
/// (conic: scaled by y, from the apex at the origin). `points` are as written, control points
/// included; the interpreter has checked that every sub-profile closes.
struct Prism {
    PrismSpline spline = PrismSpline::Linear;
    bool conic = false;
    bool open = false;
    double height1 = 0.0, height2 = 1.0;
    std::vector<glm::dvec2> points;
};

/// `poly { order, <coefficients> }` (also cubic, quartic, quadric, which are written as
/// their poly): the solid P(x, y, z) < 0 of a polynomial of order 1..15; the coefficients in
/// POV-Ray's term order (x^order, x^(order-1) y, ... the constant last).
struct Poly {
    int order = 2;
    std::vector<double> coefficients;
    bool sturm = false;
    std::string keyword = "poly";  ///< as written: poly, cubic, quartic or quadric
};

/// One blob component: a sphere (centre a) or a cylinder (axis a to b, round ends) of this
/// radius and strength, already placed in the blob's coordinates.
struct BlobComponent {
    bool cylinder = false;
    glm::dvec3 a{0.0}, b{0.0};
    double radius = 1.0, strength = 1.0;
};
/// `blob { threshold T components... }`: the solid where the summed field exceeds T.
struct Blob {
    double threshold = 1.0;
    std::vector<BlobComponent> components;
};

/// `superellipsoid { <e, n> }`: |x|^(2/e) + |y|^(2/e))^(e/n) + |z|^(2/n) <= 1.
struct Superellipsoid {
    double e = 1.0, n = 1.0;
};

/// `isosurface { function { ... } contained_by { box | sphere } threshold accuracy
/// max_gradient evaluate open max_trace all_intersections }`: the points where the function is
/// below the threshold, inside the container.
struct Isosurface {
    std::shared_ptr<const fn::Program> function;
    std::string functionText;  ///< the function as a POV-Ray expression (printers, export)
    bool sphereContainer = false;
    glm::dvec3 corner1{-1.0}, corner2{1.0};  ///< box container
    glm::dvec3 center{0.0};                  ///< sphere container
    double radius = 1.0;
    double threshold = 0.0;
    double accuracy = 0.001;
    double maxGradient = 1.1;
    bool evaluate = false;
    glm::dvec3 evaluateParams{0.0};
    bool open = false;
    int maxTrace = 1;
    bool allIntersections = false;
};

/// `lathe { [spline] N, <r, y>... }`: the profile (r = distance from the y axis) turned
/// around the y axis; the spline types read the points as POV-Ray does (an open chain).
struct Lathe {
    PrismSpline spline = PrismSpline::Linear;
    std::vector<glm::dvec2> points;
};
/// `sor { N, <r, y>... [open] }`: r^2 a cubic in y through the points (y increasing), the
/// first and last point only shaping the end slopes; closed by discs unless open.
struct Sor {
    std::vector<glm::dvec2> points;
    bool open = false;
};

/// The triangles of `mesh`, `mesh2`, `triangle` and `smooth_triangle`, in the object's
/// coordinates. Shared by the objects made from one declaration.
struct MeshData {
    std::vector<glm::dvec3> vertices;
    std::vector<glm::dvec3> normals;
    std::vector<std::array<std::uint32_t, 3>> faces;
    /// Empty (all faces flat) or one entry per face; 0xffffffff marks a flat face.
    std::vector<std::array<std::uint32_t, 3>> normalIndices;
    glm::dvec3 insideVector{0.0};  ///< zero: a surface, not a solid
};
struct Mesh {
    std::shared_ptr<const MeshData> data;
};

/// `polygon { N, <p>... }`: coplanar points; sub-polygons close where a point repeats the
/// first one (even-odd inside). A surface.
struct PolygonShape {
    std::vector<glm::dvec3> points;
};

/// `height_field { [type] "file" | function W, H { f } [smooth] [water_level L] }`: the unit
/// square x, z in [0, 1] under heights y in [0, 1) from an image (its top row at z = 1) or
/// from f(x, 1 - z, 0) sampled on a W x H grid; POV-Ray's two triangles per grid cell. The
/// solid is what lies below the surface over the square (no bottom); hits below the water
/// level are left out.
struct HeightField {
    std::string format;        ///< image: "png", "pgm", "ppm", "tga"...
    std::string path;          ///< as written in the scene
    std::string resolvedPath;  ///< found like an include file
    std::shared_ptr<const fn::Program> function;  ///< instead of an image
    std::string functionText;
    int functionWidth = 0, functionHeight = 0;
    bool smooth = false;
    double waterLevel = 0.0;
    bool hierarchy = true;  ///< POV-Ray's bounding hierarchy switch (snell always has one)
};

/// `bicubic_patch { type T [flatness F] [u_steps U] [v_steps V] <p1> ... <p16> }`: a Bezier
/// patch (the points row by row), rendered as POV-Ray does: 2^U x 2^V cells of two smooth
/// triangles each, their corners on the surface. A surface, not a solid.
struct BicubicPatch {
    int type = 0;
    double flatness = 0.0;
    int uSteps = 0, vSteps = 0;
    /// The 16 control points, on the heap: inline they would make every Object (the shape
    /// variant is as large as its largest alternative) 400 bytes.
    std::vector<glm::dvec3> points = std::vector<glm::dvec3>(16);
};

enum class SweepSpline { Linear, BSpline, Cubic };
/// `sphere_sweep { linear_spline | b_spline | cubic_spline N, <c>, r, ... [tolerance T] }`:
/// the space a sphere of varying radius fills moving along the spline of centres and radii
/// (x, y, z, radius per entry).
struct SphereSweep {
    SweepSpline spline = SweepSpline::Linear;
    std::vector<glm::dvec4> spheres;
    double tolerance = 1e-6;  ///< POV-Ray's depth tolerance (snell needs none)
};

enum class CsgOp { Union, Merge, Intersection, Difference };

struct Object;

/// A list of objects (the scene's top level, a CSG's children) kept in fixed chunks. It grows
/// without copying (a doubling vector holds its old and new storage at once: up to twice the
/// size of a 600k-sphere union), and a stage that takes the scene apart can release it chunk
/// by chunk while it builds its own objects (Drain). A short list is one ordinary vector.
class ObjectList {
  public:
    /// Objects per chunk (about 0.6 MB); chunks past the first come straight from the kernel.
    static constexpr std::size_t kChunk = 4096;

    template <bool Const>
    class Iterator;
    using iterator = Iterator<false>;
    using const_iterator = Iterator<true>;

    ObjectList() = default;
    ObjectList(std::initializer_list<Object> objects);
    /// Takes the objects of a vector (implicit, so lists built as vectors assign naturally).
    ObjectList(std::vector<Object>&& objects);

    std::size_t size() const;
    bool empty() const;
    Object& operator[](std::size_t i);
    const Object& operator[](std::size_t i) const;
    /// Bounds-checked: throws std::out_of_range.
    const Object& at(std::size_t i) const;
    Object& front() { return (*this)[0]; }
    const Object& front() const { return (*this)[0]; }
    Object& back() { return (*this)[size() - 1]; }
    const Object& back() const { return (*this)[size() - 1]; }
    iterator begin();
    iterator end();
    const_iterator begin() const;
    const_iterator end() const;

    void push_back(const Object& o);
    void push_back(Object&& o);
    void clear();
    /// Calls visit(Object&) on every object in order and leaves the list empty; each chunk's
    /// storage is returned as soon as its objects have been visited.
    template <class Visit>
    void Drain(Visit&& visit);

  private:
    using Chunk = std::vector<Object, support::PageAllocator<Object>>;
    /// Grows as an ordinary vector up to kChunk objects; later ones go to `rest`.
    std::vector<Object> first;
    /// Chunks of kChunk objects, reserved once; all but the last are full.
    std::vector<Chunk> rest;
};

/// Random-access by index underneath; forward iteration is all the users need.
template <bool Const>
class ObjectList::Iterator {
  public:
    using iterator_category = std::forward_iterator_tag;
    using value_type = Object;
    using difference_type = std::ptrdiff_t;
    using pointer = std::conditional_t<Const, const Object*, Object*>;
    using reference = std::conditional_t<Const, const Object&, Object&>;
    using List = std::conditional_t<Const, const ObjectList, ObjectList>;

    Iterator() = default;
    Iterator(List* list, std::size_t index) : list(list), index(index) {}
    reference operator*() const { return (*list)[index]; }
    pointer operator->() const { return &(*list)[index]; }
    Iterator& operator++() {
        ++index;
        return *this;
    }
    Iterator operator++(int) {
        Iterator old = *this;
        ++index;
        return old;
    }
    bool operator==(const Iterator& other) const { return index == other.index; }

  private:
    List* list = nullptr;
    std::size_t index = 0;
};

struct Csg {
    CsgOp op = CsgOp::Union;
    ObjectList children;
};

/// `clipped_by { }` and `bounded_by { }` of an object. The objects are in the coordinates of
/// the object they clip (the interpreter folded in the transforms given before them).
struct Clipping {
    /// The surface is kept only inside all of these; the object is no longer closed.
    ObjectList clippedBy;
    /// A bounding hint: snell renders the object whole (a warning says when POV-Ray would
    /// cut it).
    ObjectList boundedBy;
    support::SourceRange clipRange, boundRange;
};

enum class ShapeKind {
    Sphere,
    Plane,
    Box,
    Cylinder,
    Cone,
    Disc,
    Torus,
    Text,
    Prism,
    Csg,
    Isosurface,
    Lathe,
    Sor,
    Mesh,
    Polygon,
    Poly,
    Superellipsoid,
    Blob,
    HeightField,
    BicubicPatch,
    SphereSweep
};

/// A shape alternative kept on the heap, with value semantics (a copy is a deep copy): the shape
/// variant is as large as its largest alternative, and every object pays for it.
template <class T>
class Boxed {
  public:
    Boxed() : p(std::make_unique<T>()) {}
    Boxed(T value) : p(std::make_unique<T>(std::move(value))) {}  // NOLINT: implicit on purpose
    Boxed(const Boxed& o) : p(std::make_unique<T>(*o.p)) {}
    Boxed(Boxed&&) noexcept = default;
    Boxed& operator=(const Boxed& o) {
        if (this != &o) p = std::make_unique<T>(*o.p);
        return *this;
    }
    Boxed& operator=(Boxed&&) noexcept = default;
    T& operator*() { return *p; }
    const T& operator*() const { return *p; }
    T* operator->() { return p.get(); }
    const T* operator->() const { return p.get(); }

  private:
    std::unique_ptr<T> p;
};

/// One node of the object tree: a primitive or a CSG of children.
struct Object {
    std::variant<Sphere, Plane, Box, Cylinder, Cone, Disc, Torus, Text, Prism, Csg,
                 Boxed<Isosurface>, Lathe, Sor, Mesh, PolygonShape, Poly, Superellipsoid, Blob,
                 Boxed<HeightField>, BicubicPatch, SphereSweep>
        shape;  ///< keep alternatives small (see the size check after Object): one per object
    /// Maps this object's own coordinates to its parent's (the world for top-level objects).
    Transform parentFromObject;
    /// Null: inherit from the enclosing CSG, or POV-Ray's default texture at the top.
    std::shared_ptr<const Texture> texture;
    /// Where the texture sits in this object's coordinates. A texture given after a transform
    /// is not moved by it, one given before is; the interpreter folds that into this transform.
    Transform objectFromTexture;
    /// Null: inherit from the enclosing CSG, or the default interior (ior 1).
    std::shared_ptr<const Interior> interior;
    bool inverse = false;
    bool noShadow = false;
    bool hollow = false;
    bool noImage = false;           ///< not seen by camera rays
    bool noReflection = false;      ///< not seen in reflections
    bool doubleIlluminate = false;  ///< lit from behind as well
    /// Null unless the object has clipped_by or bounded_by.
    std::shared_ptr<const Clipping> clipping;
    support::SourceRange range;

    ShapeKind Kind() const { return static_cast<ShapeKind>(shape.index()); }
    const Csg* AsCsg() const { return std::get_if<Csg>(&shape); }
    Csg* AsCsg() { return std::get_if<Csg>(&shape); }
};
// A scene holds one Object per primitive (the sphereflake: 600,000). The shape variant is as
// large as its largest alternative, so a shape with bulky data keeps it on the heap.
static_assert(sizeof(decltype(Object::shape)) <= 80, "a shape alternative grew: move its bulk to the heap");

inline std::size_t ObjectList::size() const {
    return rest.empty() ? first.size() : kChunk * rest.size() + rest.back().size();
}
inline bool ObjectList::empty() const { return first.empty(); }
inline Object& ObjectList::operator[](std::size_t i) {
    return i < kChunk ? first[i] : rest[i / kChunk - 1][i % kChunk];
}
inline const Object& ObjectList::operator[](std::size_t i) const {
    return i < kChunk ? first[i] : rest[i / kChunk - 1][i % kChunk];
}
inline const Object& ObjectList::at(std::size_t i) const {
    if (i >= size()) throw std::out_of_range("ObjectList::at");
    return (*this)[i];
}
inline ObjectList::iterator ObjectList::begin() { return {this, 0}; }
inline ObjectList::iterator ObjectList::end() { return {this, size()}; }
inline ObjectList::const_iterator ObjectList::begin() const { return {this, 0}; }
inline ObjectList::const_iterator ObjectList::end() const { return {this, size()}; }

template <class Visit>
void ObjectList::Drain(Visit&& visit) {
    for (Object& o : first) visit(o);
    std::vector<Object>().swap(first);
    for (Chunk& c : rest) {
        for (Object& o : c) visit(o);
        Chunk().swap(c);
    }
    std::vector<Chunk>().swap(rest);
}

// ---------------------------------------------------------------------------------- the rest

/// The camera after POV-Ray's rules were applied (look_at, angle, sky folded in): a ray through
/// image point (u, v) in [0,1]^2, u right and v down, has direction
///   direction + (u - 0.5) * right + (0.5 - v) * up
/// from `location`. The interpreter computes these; the renderer only uses them.
struct Camera {
    glm::dvec3 location{0.0};
    glm::dvec3 direction{0, 0, 1};
    glm::dvec3 right{1.33, 0, 0};
    glm::dvec3 up{0, 1, 0};
    /// Orthographic: parallel rays along `direction` from location + (u - 0.5) right +
    /// (0.5 - v) up (right and up span the whole image).
    bool orthographic = false;
    support::SourceRange range;
};

/// A light_source: a point light, optionally a spotlight (a cone around point_at with
/// POV-Ray's radius/falloff/tightness) and/or parallel (every ray along location - point_at),
/// dimmed with distance by fade_distance/fade_power.
struct Light {
    glm::dvec3 position{0.0};
    glm::dvec3 colour{1.0};
    bool shadowless = false;
    bool spotlight = false;
    bool parallel = false;
    glm::dvec3 pointAt{0, 0, 1};  ///< transforms applied, as the position
    double radius = 30.0;         ///< degrees: full intensity inside
    double falloff = 45.0;        ///< degrees: dark outside
    double tightness = 0.0;       ///< cos^tightness across the cone
    double fadeDistance = 0.0;    ///< 0: no fading
    double fadePower = 0.0;
    support::SourceRange range;
};

/// `sky_sphere { pigment { }... emission C transforms }`: what rays that hit nothing see.
struct SkySphere {
    std::vector<Pigment> pigments;  ///< layers, the first at the bottom
    glm::dvec3 emission{1.0};
    Transform worldFromSky;
    support::SourceRange range;
};

/// `fog { }`: constant (type 1) or ground fog (type 2) by depth.
struct Fog {
    int type = 1;
    double distance = 0.0;
    Colour colour;
    double offset = 0.0;         ///< ground fog: full density up to this height
    double alt = 0.0;            ///< ground fog: density 1/4 at offset + alt
    glm::dvec3 up{0, 1, 0};      ///< unit, transforms applied
    support::SourceRange range;
};

/// How spawned rays avoid re-hitting the surface they left. Robust is snell's default; the
/// other two reproduce naive ray tracers on purpose (teaching: self-shadowing acne).
enum class RayOffsetMode { Robust, Fixed };

/// How isosurfaces are intersected (`--isosurface-method`): Certified isolates the first root
/// with interval arithmetic (no max_gradient needed); Pov is POV-Ray's max_gradient bisection.
enum class IsosurfaceMethod { Certified, Pov };

/// Texture filtering over the ray footprint (`--texture-filter`, global_settings extension).
enum class TextureFilter { Default, None, Distance, Differentials };
/// The filter's name as scene files and the command line spell it ("default" for Default).
const char* TextureFilterName(TextureFilter f);

struct GlobalSettings {
    int maxTraceLevel = 5;
    double adcBailout = 1.0 / 255.0;
    double assumedGamma = 1.0;
    bool assumedGammaSet = false;
    glm::dvec3 ambientLight{1.0};
    // snell extensions (documented as such; export-pov warns about them)
    RayOffsetMode rayOffset = RayOffsetMode::Robust;
    double rayOffsetEpsilon = 0.0;  ///< for RayOffsetMode::Fixed; 0 = no offset at all
    TextureFilter textureFilter = TextureFilter::Default;
    IsosurfaceMethod isosurfaceMethod = IsosurfaceMethod::Certified;
    support::SourceRange range;
};

/// Which constructs a scene uses, so later stages can leave out what it does not need and
/// `--stats` can say so.
struct Features {
    bool usesExtensions = false;  ///< any snell-only construct (export-pov has to translate)
    std::vector<std::string> extensions;  ///< names of the snell-only constructs used
};

struct Scene {
    Camera camera;
    bool hasCamera = false;
    std::vector<Light> lights;
    Colour background;  ///< POV-Ray default: black
    std::shared_ptr<const SkySphere> skySphere;  ///< null: the background colour
    std::vector<Fog> fogs;
    GlobalSettings globals;
    ObjectList objects;
    Features features;
    double version = 3.7;     ///< from #version, if any
    bool versionSet = false;  ///< the main file has a #version (POV-Ray's gamma rules)

    /// Number of objects in the tree, CSG nodes included.
    std::size_t CountObjects() const;
};

/// POV-Ray's default texture: black pigment, default finish.
std::shared_ptr<const Texture> DefaultTexture();
/// POV-Ray's default interior: ior 1.
std::shared_ptr<const Interior> DefaultInterior();

}  // namespace snell::scene
