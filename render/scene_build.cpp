// Builds the render-side scene from scene::Scene: flattens unions into the aggregate,
// resolves inherited textures and interiors, folds transforms into shape parameters where
// that is exact enough (similarities for spheres, axis-aligned maps for boxes, all planes),
// deduplicates materials by content, and decides which subsystems the scene needs.

#include "render/render_scene.h"

#include "render/height_map.h"
#include "render/shapes/bicubic_patch.h"
#include "render/shapes/sphere_sweep.h"
#include "render/shapes/font.h"

#include <glm/gtc/matrix_inverse.hpp>

#include <cstring>
#include <string>
#include <unordered_map>

namespace snell::render {

bool InteriorStack::Contains(std::uint32_t id) const {
    for (int i = 0; i < count; ++i)
        if (entries[i].id == id) return true;
    return false;
}

void InteriorStack::Push(const InteriorEntry& e) {
    if (count < kCapacity) entries[count++] = e;
}

bool InteriorStack::Remove(std::uint32_t id) {
    for (int i = count - 1; i >= 0; --i) {
        if (entries[i].id != id) continue;
        for (int j = i; j + 1 < count; ++j) entries[j] = entries[j + 1];
        --count;
        return true;
    }
    return false;
}

std::size_t RenderScene::MemoryBytes() const {
    std::size_t bytes = sizeof(*this);
    bytes += spheres.size() * sizeof(Sphere) + planes.size() * sizeof(Plane) +
             boxes.size() * sizeof(Box) + cylinders.size() * sizeof(Cylinder) +
             cones.size() * sizeof(Cone) + discs.size() * sizeof(Disc) +
             tori.size() * sizeof(Torus) + affines.size() * sizeof(Affine) +
             prisms.size() * sizeof(Prism) + isosurfaces.size() * sizeof(Isosurface) +
             lathes.size() * sizeof(Lathe) + sors.size() * sizeof(Sor) +
             polys.size() * sizeof(Poly) + blobs.size() * sizeof(Blob);
    for (const TriangleMesh& m : meshes) bytes += m.MemoryBytes();
    bytes += meshShapes.size() * sizeof(MeshShape);
    for (const HeightField& h : heightFields) bytes += h.MemoryBytes();
    for (const Profile& p : profiles)
        bytes += sizeof(Profile) + p.Segments().capacity() * sizeof(ProfileSegment);
    for (const CsgNode& c : csgNodes)
        bytes += sizeof(CsgNode) + c.ChildCount() * (sizeof(void*) + sizeof(Bounds3) + 1);
    bytes += materials.capacity() * sizeof(Material) + interiorIor.capacity() * sizeof(double);
    bytes += aggregate.MemoryBytes();
    return bytes;
}

namespace {

using scene::Object;
using scene::Transform;

/// Appends the raw bytes of values to a key string (materials are deduplicated by content:
/// interpreters may give each of 600k spheres its own copy of one declared texture).
class KeyWriter {
  public:
    void Add(double v) { Append(&v, sizeof v); }
    void Add(const glm::dvec3& v) {
        Add(v.x);
        Add(v.y);
        Add(v.z);
    }
    void Add(const scene::Colour& c) {
        Add(c.rgb);
        Add(c.filter);
        Add(c.transmit);
    }
    void Add(const Transform& t) {
        if (t.IsIdentity()) {
            Add(1.0);
            return;
        }
        const glm::dmat4& m = t.Matrix();
        for (int c = 0; c < 4; ++c)
            for (int r = 0; r < 3; ++r) Add(m[c][r]);
    }
    void AddPointer(const void* p) { Append(&p, sizeof p); }
    std::string Take() { return std::move(key); }

  private:
    void Append(const void* p, std::size_t n) { key.append(static_cast<const char*>(p), n); }
    std::string key;
};

struct Context {
    std::shared_ptr<const scene::Texture> texture;
    Transform worldFromTexture;
    std::shared_ptr<const scene::Interior> interior;
    std::uint32_t interiorId = 0;
    bool noShadow = false;
    std::uint8_t hiddenFrom = 0;  ///< no_image / no_reflection (Shape::hiddenFrom)
    bool doubleIlluminate = false;
    std::uint32_t objectId = 0;  ///< the top-level object (Shape::objectId)
};

bool AnyPattern(const scene::ObjectList& objects) {
    for (const Object& o : objects) {
        if (o.texture && TextureVaries(*o.texture)) return true;
        if (const scene::Csg* csg = o.AsCsg())
            if (AnyPattern(csg->children)) return true;
    }
    return false;
}

/// Rays track their interiors only if some material refracts.
bool NeedsRefraction(const std::vector<Material>& materials) {
    for (const Material& m : materials)
        if (!m.opaque && m.ior != 1.0) return true;
    return false;
}

bool AnyTransparent(const scene::ObjectList& objects) {
    for (const Object& o : objects) {
        if (o.texture && !TextureOpaque(*o.texture)) return true;
        if (const scene::Csg* csg = o.AsCsg())
            if (AnyTransparent(csg->children)) return true;
    }
    return false;
}

/// glm matrix of the local frame x' = origin + a u + b v + c w (and its inverse).
void FrameMatrices(const dvec3& origin, const dvec3& u, const dvec3& v, const dvec3& w,
                   glm::dmat4* m, glm::dmat4* inv) {
    *m = glm::dmat4(1.0);
    (*m)[0] = glm::dvec4(u, 0);
    (*m)[1] = glm::dvec4(v, 0);
    (*m)[2] = glm::dvec4(w, 0);
    (*m)[3] = glm::dvec4(origin, 1);
    // Orthonormal frame: the inverse is the transpose with the rotated translation.
    glm::dmat4 r(1.0);
    r[0] = glm::dvec4(u.x, v.x, w.x, 0);
    r[1] = glm::dvec4(u.y, v.y, w.y, 0);
    r[2] = glm::dvec4(u.z, v.z, w.z, 0);
    r[3] = glm::dvec4(-glm::dot(u, origin), -glm::dot(v, origin), -glm::dot(w, origin), 1);
    *inv = r;
}

class Builder {
  public:
    /// With `consume`, the scene's object tree is emptied while the render objects are made
    /// (the caller gave the scene away), so the two are never held in full at once.
    Builder(const scene::Scene& scene, bool consume, const TraceOptions& options,
            support::Diagnostics& diags, RenderScene& out)
        : in(scene), consume(consume), options(options), diags(diags), out(out) {}

    bool Run();
    /// Builds one object alone, without materials or textures (parse-time queries).
    bool RunGeometry(const Object& o);

  private:
    /// Adds the primitives of `o` to prims (with their interior ids). Unions are flattened
    /// only outside CSG nodes: inside one, a union is a member whose solid matters.
    void Visit(const Object& o, const Transform& worldFromParent, Context ctx, bool inCsg,
               std::vector<const Primitive*>* prims, std::vector<std::uint32_t>* ids,
               bool clip = true);
    /// clipped_by / bounded_by: the object's primitives, each kept only inside the clip.
    void VisitClipped(const Object& o, const Transform& worldFromParent, const Context& ctx,
                      bool inCsg, std::vector<const Primitive*>* prims,
                      std::vector<std::uint32_t>* ids);
    /// Calls visit on each object of the list in order, releasing them if consuming.
    template <class F>
    void ForEach(const scene::ObjectList& list, F&& visit);
    Shape* MakeShape(const Object& o, const Transform& worldFromObject);
    /// Gives a leaf its material, flags and identity, and adds it to prims.
    void AddLeaf(Shape* shape, const Object& o, const Context& ctx,
                 std::vector<const Primitive*>* prims, std::vector<std::uint32_t>* ids);
    /// text { }: one prism per glyph.
    void VisitText(const Object& o, const Transform& worldFromObject, const Context& ctx,
                   bool inCsg, std::vector<const Primitive*>* prims,
                   std::vector<std::uint32_t>* ids);
    const Affine* StoreAffine(const glm::dmat4& m, const glm::dmat4& inv);
    const Affine* LocalFrame(const Transform& worldFromObject, const dvec3& origin,
                             const dvec3& axis);
    std::uint32_t MaterialFor(const Context& ctx);
    std::uint32_t NewInterior(double ior);

    const scene::Scene& in;
    const bool consume;
    const TraceOptions& options;
    support::Diagnostics& diags;
    RenderScene& out;
    bool needInteriorIds = false;
    bool geometryOnly = false;  ///< RunGeometry: every leaf gets material 0, never shaded
    std::unordered_map<std::string, std::uint32_t> materialIndex;
    /// Meshes already made, by their scene data (kept alive: the scene may be consumed).
    std::unordered_map<const scene::MeshData*, const TriangleMesh*> meshes;
    std::vector<std::shared_ptr<const scene::MeshData>> meshOwners;
    // One-entry cache: consecutive leaves usually share their texture object. Owning, so a
    // consumed object's texture cannot be freed and its address reused by another.
    std::shared_ptr<const scene::Texture> lastTexture;
    std::shared_ptr<const scene::Interior> lastInterior;
    std::uint32_t lastMaterial = 0;
    bool lastCacheable = false;
    bool anyShadowCaster = false;
};

template <class F>
void Builder::ForEach(const scene::ObjectList& list, F&& visit) {
    if (!consume) {
        for (const Object& o : list) visit(o);
        return;
    }
    // The scene was handed over (BuildRenderScene(Scene&&)): the list is not really const.
    const_cast<scene::ObjectList&>(list).Drain(visit);
}

std::uint32_t Builder::NewInterior(double ior) {
    if (!needInteriorIds) return 0;
    out.interiorIor.push_back(ior);
    return static_cast<std::uint32_t>(out.interiorIor.size() - 1);
}

const Affine* Builder::StoreAffine(const glm::dmat4& m, const glm::dmat4& inv) {
    out.affines.emplace_back(m, inv);
    return &out.affines.back();
}

const Affine* Builder::LocalFrame(const Transform& worldFromObject, const dvec3& origin,
                                  const dvec3& axis) {
    dvec3 w = axis, u, v;
    OrthonormalBasis(w, &u, &v);
    glm::dmat4 m, inv;
    FrameMatrices(origin, u, v, w, &m, &inv);
    return StoreAffine(worldFromObject.Matrix() * m, inv * worldFromObject.Inverse());
}

std::uint32_t Builder::MaterialFor(const Context& ctx) {
    if (geometryOnly) return 0;
    const scene::Texture* tex = ctx.texture.get();
    // A patterned pigment or a normal depends on where the texture sits.
    bool pattern = tex->pigment.kind != scene::PigmentKind::Solid || tex->normal || !tex->IsPlain();
    // Solid pigments do not depend on where the texture sits, so their leaves can share.
    if (lastCacheable && !pattern && tex == lastTexture.get() &&
        ctx.interior.get() == lastInterior.get())
        return lastMaterial;
    KeyWriter key;
    const scene::Pigment& pig = tex->pigment;
    key.Add(static_cast<double>(pig.kind));
    key.Add(pig.colour);
    key.Add(pig.checker[0]);
    key.Add(pig.checker[1]);
    key.AddPointer(pig.image.get());
    key.AddPointer(pig.pattern.get());
    key.AddPointer(pig.colourMap.get());
    key.AddPointer(tex->normal.get());
    // Layered and patterned textures are told apart by their node (their parts are shared).
    key.AddPointer(tex->IsPlain() ? nullptr : tex);
    const scene::Finish& f = tex->finish;
    key.Add(f.ambient);
    key.Add(f.emission);
    for (double v : {f.diffuse, f.brilliance, f.phong, f.phongSize, f.specular, f.roughness,
                     f.metallic, f.reflection.falloff, f.reflection.exponent, f.reflection.metallic,
                     f.reflection.fresnel ? 1.0 : 0.0, f.conserveEnergy ? 1.0 : 0.0,
                     static_cast<double>(f.fresnelMode)})
        key.Add(v);
    key.Add(f.reflection.min);
    key.Add(f.reflection.max);
    key.Add(ctx.interior ? ctx.interior->ior : 1.0);
    if (pattern) {
        key.Add(pig.textureFromPigment);
        if (tex->normal) key.Add(tex->normal->textureFromNormal);
        key.Add(tex->objectFromTexture);
        key.Add(ctx.worldFromTexture);
    }
    std::string k = key.Take();
    auto it = materialIndex.find(k);
    std::uint32_t index;
    if (it != materialIndex.end()) {
        index = it->second;
    } else {
        index = static_cast<std::uint32_t>(out.materials.size());
        out.materials.push_back(MakeMaterial(ctx.texture, ctx.worldFromTexture, ctx.interior));
        materialIndex.emplace(std::move(k), index);
    }
    lastTexture = ctx.texture;
    lastInterior = ctx.interior;
    lastMaterial = index;
    lastCacheable = !pattern;
    return index;
}

Shape* Builder::MakeShape(const Object& o, const Transform& worldFromObject) {
    const bool identity = worldFromObject.IsIdentity();
    auto affine = [&]() {
        return identity ? nullptr
                        : StoreAffine(worldFromObject.Matrix(), worldFromObject.Inverse());
    };
    auto degenerate = [&](const char* what) {
        diags.Warning(o.range, std::string("degenerate ") + what + " ignored by the renderer");
        return nullptr;
    };
    switch (o.Kind()) {
        case scene::ShapeKind::Sphere: {
            const auto& s = std::get<scene::Sphere>(o.shape);
            if (!(s.radius > 0) || !std::isfinite(s.radius)) return degenerate("sphere");
            if (identity) return &out.spheres.emplace_back(s.center, s.radius);
            Affine a(worldFromObject.Matrix(), worldFromObject.Inverse());
            double scale;
            if (a.IsSimilarity(&scale))
                return &out.spheres.emplace_back(a.Point(s.center), s.radius * scale);
            Shape* sh = &out.spheres.emplace_back(s.center, s.radius);
            sh->worldFromObject = affine();
            return sh;
        }
        case scene::ShapeKind::Plane: {
            const auto& p = std::get<scene::Plane>(o.shape);
            double len = glm::length(p.normal);
            if (!(len > 0) || !std::isfinite(len)) return degenerate("plane");
            // POV-Ray normalises the normal; the distance is along the unit normal.
            dvec3 n = p.normal / len;
            double d = p.distance;
            if (!identity) {
                dvec3 point = worldFromObject.ApplyPoint(n * d);
                dvec3 nw = worldFromObject.ApplyNormal(n);
                double lw = glm::length(nw);
                if (!(lw > 0)) return degenerate("plane");
                n = nw / lw;
                d = glm::dot(n, point);
            }
            return &out.planes.emplace_back(n, d);
        }
        case scene::ShapeKind::Box: {
            const auto& b = std::get<scene::Box>(o.shape);
            if (identity) return &out.boxes.emplace_back(b.corner1, b.corner2);
            Affine a(worldFromObject.Matrix(), worldFromObject.Inverse());
            if (a.IsAxisAligned())
                return &out.boxes.emplace_back(a.Point(b.corner1), a.Point(b.corner2));
            Shape* sh = &out.boxes.emplace_back(b.corner1, b.corner2);
            sh->worldFromObject = affine();
            return sh;
        }
        case scene::ShapeKind::Cylinder: {
            const auto& c = std::get<scene::Cylinder>(o.shape);
            dvec3 axis = c.cap - c.base;
            double len = glm::length(axis);
            if (!(len > 0) || !(c.radius > 0)) return degenerate("cylinder");
            Shape* sh = &out.cylinders.emplace_back(c.radius, len, c.open);
            sh->worldFromObject = LocalFrame(worldFromObject, c.base, axis / len);
            return sh;
        }
        case scene::ShapeKind::Cone: {
            const auto& c = std::get<scene::Cone>(o.shape);
            dvec3 axis = c.cap - c.base;
            double len = glm::length(axis);
            if (!(len > 0) || c.baseRadius < 0 || c.capRadius < 0 ||
                (c.baseRadius == 0 && c.capRadius == 0))
                return degenerate("cone");
            Shape* sh = &out.cones.emplace_back(c.baseRadius, c.capRadius, len, c.open);
            sh->worldFromObject = LocalFrame(worldFromObject, c.base, axis / len);
            return sh;
        }
        case scene::ShapeKind::Disc: {
            const auto& d = std::get<scene::Disc>(o.shape);
            double len = glm::length(d.normal);
            if (!(len > 0) || !(d.radius > 0)) return degenerate("disc");
            Shape* sh = &out.discs.emplace_back(d.radius, std::max(0.0, d.holeRadius));
            sh->worldFromObject = LocalFrame(worldFromObject, d.center, d.normal / len);
            return sh;
        }
        case scene::ShapeKind::Torus: {
            const auto& t = std::get<scene::Torus>(o.shape);
            if (!(t.minor > 0) || !(t.major >= 0)) return degenerate("torus");
            Shape* sh = &out.tori.emplace_back(t.major, t.minor);
            sh->worldFromObject = affine();
            return sh;
        }
        case scene::ShapeKind::Prism: {
            const auto& p = std::get<scene::Prism>(o.shape);
            Profile profile;
            AddSplineContours(static_cast<SplineKind>(p.spline), p.points, &profile);
            if (profile.Empty() || p.height1 == p.height2) return degenerate("prism");
            profile.Finish();
            const Profile* stored = &out.profiles.emplace_back(std::move(profile));
            Shape* sh = &out.prisms.emplace_back(stored, p.height1, p.height2, p.conic, p.open);
            sh->worldFromObject = affine();
            return sh;
        }
        case scene::ShapeKind::Lathe: {
            const auto& l = std::get<scene::Lathe>(o.shape);
            Profile profile;
            AddSplineChain(static_cast<SplineKind>(l.spline), l.points, &profile);
            if (profile.Empty()) return degenerate("lathe");
            profile.Finish();
            const Profile* stored = &out.profiles.emplace_back(std::move(profile));
            Shape* sh = &out.lathes.emplace_back(stored);
            sh->worldFromObject = affine();
            return sh;
        }
        case scene::ShapeKind::Sor: {
            const auto& r = std::get<scene::Sor>(o.shape);
            if (r.points.size() < 4) return degenerate("sor");
            Shape* sh = &out.sors.emplace_back(r.points, r.open);
            sh->worldFromObject = affine();
            return sh;
        }
        case scene::ShapeKind::Isosurface: {
            const auto& s = *std::get<scene::Boxed<scene::Isosurface>>(o.shape);
            if (!s.function) return degenerate("isosurface");
            Shape* sh = &out.isosurfaces.emplace_back(s, in.globals.isosurfaceMethod);
            sh->worldFromObject = affine();
            return sh;
        }
        case scene::ShapeKind::Mesh: {
            const auto& m = std::get<scene::Mesh>(o.shape);
            // One TriangleMesh per declaration: instances share its triangles and BVH.
            const TriangleMesh*& shared = meshes[m.data.get()];
            if (!shared) {
                const scene::MeshData& d = *m.data;
                shared = &out.meshes.emplace_back(d.vertices, d.faces, d.normals, d.normalIndices,
                                                  d.insideVector);
                meshOwners.push_back(m.data);
            }
            Shape* sh = &out.meshShapes.emplace_back(shared);
            sh->worldFromObject = affine();
            return sh;
        }
        case scene::ShapeKind::Polygon: {
            const auto& pts = std::get<scene::PolygonShape>(o.shape).points;
            // Newell's normal of the points; the polygon's frame has it as local z.
            dvec3 n(0.0);
            for (std::size_t i = 0; i < pts.size(); ++i) {
                const dvec3 &a = pts[i], &b = pts[(i + 1) % pts.size()];
                n += dvec3((a.y - b.y) * (a.z + b.z), (a.z - b.z) * (a.x + b.x),
                           (a.x - b.x) * (a.y + b.y));
            }
            double len = glm::length(n);
            if (pts.size() < 3 || !(len > 0)) return degenerate("polygon");
            dvec3 w = n / len, u, v;
            double size = 0, off = 0;
            for (const dvec3& p : pts) {
                size = std::max(size, MaxAbsComponent(p - pts[0]));
                off = std::max(off, std::abs(glm::dot(p - pts[0], w)));
            }
            if (off > 1e-9 * size) {
                // As POV-Ray: a polygon whose points are not in one plane is left out.
                diags.Warning(o.range, "the polygon's points are not in one plane; left out "
                                       "(as POV-Ray does)");
                return nullptr;
            }
            OrthonormalBasis(w, &u, &v);
            std::vector<dvec2> flat;
            for (const dvec3& p : pts) flat.emplace_back(glm::dot(p - pts[0], u), glm::dot(p - pts[0], v));
            Profile profile;
            AddSplineContours(SplineKind::Linear, flat, &profile);
            if (profile.Empty()) return degenerate("polygon");
            profile.Finish();
            const Profile* stored = &out.profiles.emplace_back(std::move(profile));
            Shape* sh = &out.polygons.emplace_back(stored);
            sh->worldFromObject = LocalFrame(worldFromObject, pts[0], w);
            return sh;
        }
        case scene::ShapeKind::Poly: {
            const auto& p = std::get<scene::Poly>(o.shape);
            Shape* sh = &out.polys.emplace_back(p.order, p.coefficients);
            sh->worldFromObject = affine();
            return sh;
        }
        case scene::ShapeKind::Superellipsoid: {
            const auto& s = std::get<scene::Superellipsoid>(o.shape);
            if (!(s.e > 0) || !(s.n > 0)) return degenerate("superellipsoid");
            Shape* sh = &out.isosurfaces.emplace_back(SuperellipsoidSurface(s),
                                                      scene::IsosurfaceMethod::Certified);
            sh->worldFromObject = affine();
            return sh;
        }
        case scene::ShapeKind::Blob: {
            const auto& b = std::get<scene::Blob>(o.shape);
            if (b.components.empty()) return degenerate("blob");
            Shape* sh = &out.blobs.emplace_back(b);
            sh->worldFromObject = affine();
            return sh;
        }
        case scene::ShapeKind::HeightField: {
            const auto& h = *std::get<scene::Boxed<scene::HeightField>>(o.shape);
            HeightGrid grid;
            std::string error;
            if (!LoadHeightGrid(h, &grid, &error)) {
                diags.Error(o.range, "height_field: " + error);
                return nullptr;
            }
            Shape* sh = &out.heightFields.emplace_back(grid.width, grid.depth, grid.values,
                                                       h.smooth, h.waterLevel);
            sh->worldFromObject = affine();
            return sh;
        }
        case scene::ShapeKind::BicubicPatch: {
            const auto& b = std::get<scene::BicubicPatch>(o.shape);
            const TriangleMesh* mesh = &out.meshes.emplace_back(BicubicPatchMesh(b));
            Shape* sh = &out.meshShapes.emplace_back(mesh);
            sh->worldFromObject = affine();
            return sh;
        }
        case scene::ShapeKind::SphereSweep:  // Visit: spheres and cones
        case scene::ShapeKind::Text:  // VisitText
        case scene::ShapeKind::Csg:
            break;
    }
    return nullptr;
}

void Builder::Visit(const Object& o, const Transform& worldFromParent, Context ctx, bool inCsg,
                    std::vector<const Primitive*>* prims, std::vector<std::uint32_t>* ids,
                    bool clip) {
    if (o.clipping && clip) return VisitClipped(o, worldFromParent, ctx, inCsg, prims, ids);
    Transform worldFromObject = worldFromParent * o.parentFromObject;
    if (!o.parentFromObject.IsIdentity() && !Transform::Invertible(worldFromObject.Matrix())) {
        diags.Error(o.range, "singular transform (a scale of 0?): the object cannot be rendered");
        return;
    }
    if (o.texture) {
        ctx.texture = o.texture;
        ctx.worldFromTexture = worldFromObject * o.objectFromTexture;
    }
    if (o.interior) {
        ctx.interior = o.interior;
        ctx.interiorId = NewInterior(o.interior->ior);
    }
    ctx.noShadow = ctx.noShadow || o.noShadow;
    if (o.noImage) ctx.hiddenFrom |= Shape::kHiddenFromCamera;
    if (o.noReflection) ctx.hiddenFrom |= Shape::kHiddenFromReflection;
    ctx.doubleIlluminate = ctx.doubleIlluminate || o.doubleIlluminate;
    if (const scene::Csg* csg = o.AsCsg()) {
        if (csg->op == scene::CsgOp::Union && !o.inverse && !inCsg) {
            // A union keeps all its members' surfaces: its members simply join the parent.
            ForEach(csg->children, [&](const Object& child) {
                Visit(child, worldFromObject, ctx, false, prims, ids);
            });
            return;
        }
        CsgKind kind = CsgKind::Merge;
        if (csg->op == scene::CsgOp::Intersection) kind = CsgKind::Intersection;
        if (csg->op == scene::CsgOp::Difference) kind = CsgKind::Difference;
        std::vector<const Primitive*> kids;
        std::vector<std::uint32_t> kidIds;
        bool empty = false;
        ForEach(csg->children, [&](const Object& child) {
            if (empty) return;
            std::size_t before = kids.size();
            Visit(child, worldFromObject, ctx, true, &kids, &kidIds);
            // Without its first member a difference (or an intersection without any member)
            // is empty; dropping a degenerate member silently would change the meaning.
            bool dropped = kids.size() == before;
            empty = dropped &&
                    (kind == CsgKind::Intersection || (kind == CsgKind::Difference && before == 0));
        });
        if (empty || kids.empty()) return;
        prims->push_back(&out.csgNodes.emplace_back(kind, std::move(kids), o.inverse));
        if (options.keepSources) out.sources.emplace(prims->back(), o.range);
        ids->push_back(ctx.interiorId);
        return;
    }
    if (o.Kind() == scene::ShapeKind::Text) return VisitText(o, worldFromObject, ctx, inCsg, prims, ids);
    if (o.Kind() == scene::ShapeKind::SphereSweep) {
        // A merge of spheres and cones in the sweep's place, with its texture and flags.
        scene::Object solid = SphereSweepSolid(std::get<scene::SphereSweep>(o.shape));
        solid.inverse = o.inverse;
        solid.range = o.range;
        return Visit(solid, worldFromObject, ctx, inCsg, prims, ids, false);
    }
    Shape* shape = MakeShape(o, worldFromObject);
    if (!shape) return;
    shape->inverse = o.inverse;
    AddLeaf(shape, o, ctx, prims, ids);
}

void Builder::VisitClipped(const Object& o, const Transform& worldFromParent, const Context& ctx,
                           bool inCsg, std::vector<const Primitive*>* prims,
                           std::vector<std::uint32_t>* ids) {
    const scene::Clipping& c = *o.clipping;
    Transform worldFromObject = worldFromParent * o.parentFromObject;
    std::vector<const Primitive*> own;
    std::vector<std::uint32_t> ownIds;
    Visit(o, worldFromParent, ctx, inCsg, &own, &ownIds, false);
    if (own.empty()) return;
    // The clipping and bounding objects are solids in the object's coordinates; as members
    // of a CSG node (inCsg) unions among them count by their solid.
    auto solids = [&](const scene::ObjectList& list) {
        std::vector<const Primitive*> made;
        std::vector<std::uint32_t> madeIds;
        for (const Object& m : list) Visit(m, worldFromObject, ctx, true, &made, &madeIds);
        return made;
    };
    // (With clipped_by as well, the clip does the cutting POV-Ray's bound would do.)
    if (!c.boundedBy.empty() && c.clippedBy.empty()) {
        Bounds3 bound, inner;
        for (const Primitive* p : solids(c.boundedBy)) bound.Extend(p->Bounds());
        for (const Primitive* p : own) inner.Extend(p->Bounds());
        Bounds3 both = Intersection(bound, inner);
        if (inner.IsFinite() && bound.IsFinite() &&
            (both.min != inner.min || both.max != inner.max))
            diags.Warning(c.boundRange, "bounded_by does not enclose the object: POV-Ray cuts "
                                        "the object off where the bound ends, snell renders "
                                        "all of it (use clipped_by to cut it)");
    }
    if (c.clippedBy.empty()) {
        prims->insert(prims->end(), own.begin(), own.end());
        ids->insert(ids->end(), ownIds.begin(), ownIds.end());
        return;
    }
    std::vector<const Primitive*> clips = solids(c.clippedBy);
    if (clips.empty()) return;  // nothing left to keep the surface inside
    const Primitive* clip = clips.size() == 1
                                ? clips[0]
                                : &out.csgNodes.emplace_back(CsgKind::Intersection,
                                                             std::move(clips), false);
    for (std::size_t i = 0; i < own.size(); ++i) {
        prims->push_back(&out.clipped.emplace_back(own[i], clip));
        ids->push_back(ownIds[i]);
    }
}

void Builder::AddLeaf(Shape* shape, const Object& o, const Context& ctx,
                      std::vector<const Primitive*>* prims, std::vector<std::uint32_t>* ids) {
    shape->material = MaterialFor(ctx);
    shape->interiorId = ctx.interiorId;
    shape->noShadow = ctx.noShadow;
    shape->hiddenFrom = ctx.hiddenFrom;
    shape->doubleIlluminate = ctx.doubleIlluminate;
    shape->objectId = ctx.objectId;
    if (options.keepSources) out.sources.emplace(shape, o.range);
    anyShadowCaster = anyShadowCaster || !ctx.noShadow;
    prims->push_back(shape);
    ids->push_back(ctx.interiorId);
}

void Builder::VisitText(const Object& o, const Transform& worldFromObject, const Context& ctx,
                        bool inCsg, std::vector<const Primitive*>* prims,
                        std::vector<std::uint32_t>* ids) {
    const scene::TextData& text = *std::get<scene::Text>(o.shape).data;
    std::vector<Profile> glyphs;
    std::string error;
    if (!TextProfiles(text, &glyphs, &error)) {
        diags.Error(o.range, error);
        return;
    }
    if (glyphs.empty()) return;
    // A glyph is a prism whose profile lies in the text's xy plane and whose sweep is z.
    glm::dmat4 swap(0.0);
    swap[0][0] = swap[1][2] = swap[2][1] = swap[3][3] = 1.0;
    const Affine* affine = StoreAffine(worldFromObject.Matrix() * swap,
                                       swap * worldFromObject.Inverse());
    // POV-Ray's text is a union of its glyphs: each one a leaf of its own, or a merge of them
    // where only the solid matters (inside CSG, or inverted).
    bool group = (inCsg || o.inverse) && glyphs.size() > 1;
    std::vector<const Primitive*> kids;
    std::vector<std::uint32_t> kidIds;
    for (Profile& g : glyphs) {
        const Profile* profile = &out.profiles.emplace_back(std::move(g));
        Shape* shape = &out.prisms.emplace_back(profile, 0.0, text.thickness, false, false);
        shape->worldFromObject = affine;
        shape->inverse = o.inverse && !group;
        AddLeaf(shape, o, ctx, group ? &kids : prims, group ? &kidIds : ids);
    }
    if (!group) return;
    prims->push_back(&out.csgNodes.emplace_back(CsgKind::Merge, std::move(kids), o.inverse));
    ids->push_back(ctx.interiorId);
}

bool Builder::Run() {
    const scene::GlobalSettings& g = in.globals;
    out.maxTraceLevel = std::clamp(g.maxTraceLevel, 1, 256);
    out.adcBailout = std::max(0.0, g.adcBailout);
    out.ambientLight = g.ambientLight;
    out.languageVersion = in.version;
    if (g.assumedGammaSet && g.assumedGamma > 0)
        out.gamma.power = g.assumedGamma;
    else if (in.versionSet && in.version < 3.7)
        out.gamma.legacy = true;
    out.background = in.background.rgb;
    if (in.skySphere) out.sky = std::make_unique<RenderSky>(RenderSky::From(*in.skySphere));
    out.fogs = in.fogs;
    out.camera = in.camera;
    out.offset.robust = g.rayOffset == scene::RayOffsetMode::Robust;
    out.offset.epsilon = std::max(0.0, g.rayOffsetEpsilon);
    for (const scene::Light& l : in.lights)
        out.lights.push_back(RenderLight::From(l));

    // Interior identities only matter when rays can enter objects.
    needInteriorIds = AnyTransparent(in.objects);
    out.interiorIor.push_back(1.0);  // id 0: the shared default when identities do not matter

    // Loads every image_map now (a missing file is an error at its range, not black pixels),
    // while the object tree that names them is still there.
    bool skyPattern = false;
    if (in.skySphere)
        for (const scene::Pigment& p : in.skySphere->pigments)
            skyPattern = skyPattern || p.kind != scene::PigmentKind::Solid;
    if (skyPattern || AnyPattern(in.objects)) {
        out.textures = TextureEvaluator::Create(in, diags);
        if (!out.textures) return false;
    }

    std::vector<const Primitive*> prims;
    std::vector<std::uint32_t> ids;
    // One primitive per leaf is the common case: reserving it avoids a doubling at the peak.
    std::size_t leaves = in.CountObjects();
    prims.reserve(leaves);
    ids.reserve(leaves);
    std::uint32_t objectCount = 0;
    ForEach(in.objects, [&](const Object& o) {
        Context ctx;
        ctx.objectId = ++objectCount;
        ctx.texture = scene::DefaultTexture();
        ctx.interior = scene::DefaultInterior();
        // Every top-level object has an interior of its own (POV-Ray copies it per object).
        ctx.interiorId = o.interior ? 0 : NewInterior(1.0);
        Visit(o, Transform(), ctx, false, &prims, &ids);
    });
    if (diags.ErrorCount() > 0 && prims.empty()) return false;
    out.interiorStack = NeedsRefraction(out.materials);
    if (out.interiorStack) {
        // A camera inside a glass object starts with its interior (POV-Ray tests Inside()).
        for (std::size_t i = 0; i < prims.size(); ++i) {
            if (ids[i] >= out.interiorIor.size()) continue;
            if (prims[i]->Inside(out.camera.location))
                out.cameraInteriors.Push(InteriorEntry{ids[i], out.interiorIor[ids[i]]});
        }
    }
    std::vector<std::uint32_t>().swap(ids);
    out.aggregate.Build(std::move(prims));

    FeatureReport& f = out.features;
    bool castsShadows = false;
    for (const RenderLight& l : out.lights) castsShadows = castsShadows || !l.shadowless;
    out.shadows = castsShadows && anyShadowCaster;
    for (const Material& m : out.materials) {
        if (!m.opaque) out.transparency = true;
        if (m.reflective) f.reflection = true;
        m.ForEachLayer([&](const Material& layer) {
            if (layer.HasPattern()) f.textures = true;
            if (layer.normal) f.normals = true;
        });
        if (m.patterned) f.textures = true;
    }
    out.transparentShadows = out.shadows && out.transparency;
    out.textureFilter = EffectiveTextureFilter(options.textureFilter, in.globals.textureFilter);
    f.sky = out.sky != nullptr;
    f.fog = !out.fogs.empty();
    if (!f.textures && !skyPattern) out.textures.reset();  // no material kept a pattern
    // Only rays that can meet a filtered pattern pay for differentials (or path lengths).
    out.differentials = false;
    for (const Material& m : out.materials) {
        m.ForEachLayer([&](const Material& layer) {
            if (!layer.HasPattern()) return;
            if (NeedsDifferentials(layer.Pigment(), out.textureFilter)) out.differentials = true;
            if (NeedsDistanceWidth(layer.Pigment(), out.textureFilter)) out.distanceWidths = true;
        });
    }
    double dirLength = glm::length(out.camera.direction);
    out.pixelAngle = dirLength > 0 ? glm::length(out.camera.right) / dirLength : 0.0;
    out.minSampleSpacing = dvec3(0.125 / std::max(1, options.width),
                                 0.125 / std::max(1, options.height), 0.0);
    if (!out.interiorStack) out.interiorIor.assign(1, 1.0);

    f.shadowRays = out.shadows;
    f.transparency = out.transparency;
    f.refraction = out.interiorStack;
    f.interiorStack = out.interiorStack;
    f.bvh = out.aggregate.HasBvh();
    f.csg = !out.csgNodes.empty();
    f.differentials = out.differentials;
    f.filteredTextures = out.differentials || out.distanceWidths;
    f.boundedPrimitives = out.aggregate.BoundedCount();
    f.unboundedPrimitives = out.aggregate.UnboundedCount();
    f.bvhNodes = out.aggregate.GetBvh().NodeCount();

    return true;
}

bool Builder::RunGeometry(const Object& o) {
    geometryOnly = true;
    out.interiorIor.push_back(1.0);
    std::vector<const Primitive*> prims;
    std::vector<std::uint32_t> ids;
    Context ctx;
    ctx.objectId = 1;
    ctx.texture = scene::DefaultTexture();
    ctx.interior = scene::DefaultInterior();
    Visit(o, Transform(), ctx, false, &prims, &ids);
    if (prims.empty()) return false;
    out.aggregate.Build(std::move(prims));
    return true;
}

}  // namespace

std::unique_ptr<RenderScene> BuildObjectGeometry(const scene::Object& object,
                                                 support::Diagnostics& diags) {
    static const scene::Scene empty;
    auto out = std::make_unique<RenderScene>();
    TraceOptions options;
    if (!Builder(empty, false, options, diags, *out).RunGeometry(object)) return nullptr;
    return out;
}

std::unique_ptr<RenderScene> BuildRenderScene(const scene::Scene& scene,
                                              const TraceOptions& options,
                                              support::Diagnostics& diags) {
    auto out = std::make_unique<RenderScene>();
    Builder builder(scene, false, options, diags, *out);
    if (!builder.Run()) return nullptr;
    return out;
}

std::unique_ptr<RenderScene> BuildRenderScene(scene::Scene&& scene, const TraceOptions& options,
                                              support::Diagnostics& diags) {
    auto out = std::make_unique<RenderScene>();
    bool built = Builder(scene, true, options, diags, *out).Run();
    scene = scene::Scene();  // empty whether or not the build got through the whole tree
    if (!built) return nullptr;
    return out;
}

}  // namespace snell::render
