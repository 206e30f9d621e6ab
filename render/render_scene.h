#pragma once

#include "render/atmosphere.h"
#include "render/affine.h"
#include "render/bvh.h"
#include "render/clip.h"
#include "render/csg.h"
#include "render/interaction.h"
#include "render/material.h"
#include "render/shapes/blob.h"
#include "render/shapes/box.h"
#include "render/shapes/cone.h"
#include "render/shapes/cylinder.h"
#include "render/shapes/disc.h"
#include "render/shapes/height_field.h"
#include "render/shapes/isosurface.h"
#include "render/shapes/lathe.h"
#include "render/shapes/mesh.h"
#include "render/shapes/plane.h"
#include "render/shapes/poly.h"
#include "render/shapes/prism.h"
#include "render/shapes/sphere.h"
#include "render/shapes/torus.h"
#include "render/tracer.h"
#include "scene/scene.h"
#include "support/diagnostics.h"

#include <cstdint>
#include <deque>
#include <memory>
#include <vector>

namespace snell::render {

/// One interior a ray is inside: which object's interior (POV-Ray compares interiors by
/// identity) and its ior.
struct InteriorEntry {
    std::uint32_t id = 0;
    double ior = 1.0;
};

/// POV-Ray's per-ray list of interiors, only maintained for scenes that refract. A fixed
/// capacity keeps it on the stack; deeper nesting than that is ignored (never seen in
/// practice: max_trace_level bounds the depth of the ray tree anyway).
class InteriorStack {
  public:
    static constexpr int kCapacity = 16;
    bool Empty() const { return count == 0; }
    int Size() const { return count; }
    const InteriorEntry& Back() const { return entries[count - 1]; }
    const InteriorEntry& At(int i) const { return entries[i]; }
    bool Contains(std::uint32_t id) const;
    void Push(const InteriorEntry& e);
    /// Removes the most recent entry with this id; false if absent.
    bool Remove(std::uint32_t id);

  private:
    InteriorEntry entries[kCapacity];
    int count = 0;
};

struct RenderLight {
    dvec3 position{0.0};
    dvec3 colour{1.0};
    bool shadowless = false;
    bool spot = false;
    bool parallel = false;
    dvec3 axis{0, 0, 1};     ///< unit, from the light towards point_at
    double cosRadius = 1.0;  ///< spotlight: full intensity above this cosine
    double cosFalloff = 0.0;  ///< spotlight: dark below it
    double tightness = 0.0;
    double fadeDistance = 0.0;  ///< fading when both are positive
    double fadePower = 0.0;

    static RenderLight From(const scene::Light& l);
    /// The share of the light that reaches a point at `dist` along unit `toLight` from it
    /// (spotlight cone, distance fading); 1 for a plain point light.
    double Attenuation(const dvec3& toLight, double dist) const;
};

/// Everything the core traces: owns the render-side shapes (stored by type in deques so
/// addresses stay stable and 600k spheres cost no per-object allocation), the materials, the
/// aggregate, and the scene-wide settings the integrator reads.
struct RenderScene {
    std::deque<Sphere> spheres;
    std::deque<Plane> planes;
    std::deque<Box> boxes;
    std::deque<Cylinder> cylinders;
    std::deque<Cone> cones;
    std::deque<Disc> discs;
    std::deque<Torus> tori;
    std::deque<Profile> profiles;  ///< of prisms and text glyphs
    std::deque<Prism> prisms;
    std::deque<Isosurface> isosurfaces;
    std::deque<Polygon> polygons;
    std::deque<Lathe> lathes;
    std::deque<Sor> sors;
    std::deque<TriangleMesh> meshes;  ///< shared by the instances in meshShapes
    std::deque<MeshShape> meshShapes;
    std::deque<Poly> polys;
    std::deque<Blob> blobs;
    std::deque<HeightField> heightFields;
    std::deque<CsgNode> csgNodes;
    std::deque<ClippedPrimitive> clipped;  ///< clipped_by
    std::deque<Affine> affines;
    std::vector<Material> materials;
    /// Interior records by id (index = InteriorEntry::id).
    std::vector<double> interiorIor;
    Aggregate aggregate;

    scene::Camera camera;
    std::vector<RenderLight> lights;
    dvec3 background{0.0};
    /// The sky_sphere (null: rays that hit nothing see the background) and the fogs.
    std::unique_ptr<RenderSky> sky;
    std::vector<scene::Fog> fogs;
    int maxTraceLevel = 5;
    double adcBailout = 1.0 / 255.0;
    dvec3 ambientLight{1.0};
    double languageVersion = 3.7;
    OutputGamma gamma;
    RayOffset offset;

    bool shadows = false;             ///< some light casts shadows on something
    bool transparentShadows = false;  ///< some occluder lets light through (closest-hit loop)
    bool transparency = false;
    bool interiorStack = false;  ///< refraction: rays track the interiors they are in
    bool differentials = false;
    /// Some lookup uses TextureFilter::Distance: rays carry their path length and spread.
    bool distanceWidths = false;
    /// Camera spread angle per unit of image u (radians), for the distance filter.
    double pixelAngle = 0.0;
    /// Floor of the sample spacing (u, v) used for differentials: 1/8 pixel.
    dvec3 minSampleSpacing{0.0};
    /// Pattern lookups (checker, image_map); null when the scene has no non-solid pigment.
    std::unique_ptr<TextureEvaluator> textures;
    /// The texture filter in force (EffectiveTextureFilter of the options and the scene).
    scene::TextureFilter textureFilter = scene::TextureFilter::None;
    InteriorStack cameraInteriors;
    FeatureReport features;
    /// Where primitives came from (TraceOptions::keepSources only).
    PrimitiveSources sources;

    std::size_t MemoryBytes() const;
};

/// Builds the render-side scene. Returns null (with diagnostics) if it cannot be rendered.
std::unique_ptr<RenderScene> BuildRenderScene(const scene::Scene& scene,
                                              const TraceOptions& options,
                                              support::Diagnostics& diags);
/// The same, taking the scene apart while building (it is left empty), so the scene and the
/// render objects are not both held in full: about half the peak memory of a big scene.
std::unique_ptr<RenderScene> BuildRenderScene(scene::Scene&& scene, const TraceOptions& options,
                                              support::Diagnostics& diags);

/// The shapes of one object alone (its transform applied), without materials or textures:
/// only for geometric queries (render/geometry_query.h), never for shading. Null (with
/// diagnostics) when nothing of it can be built.
std::unique_ptr<RenderScene> BuildObjectGeometry(const scene::Object& object,
                                                 support::Diagnostics& diags);

}  // namespace snell::render
