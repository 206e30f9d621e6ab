#include "render/geometry_query.h"

#include "render/render_scene.h"
#include "render/shape.h"
#include "support/diagnostics.h"
#include "support/source.h"

#include <algorithm>
#include <vector>

namespace snell::render {

namespace {

/// POV-Ray's BOUND_HUGE / 2: what min_extent()/max_extent() report for unbounded directions.
constexpr double kUnbounded = 1e10;

class RenderGeometry final : public scene::PreparedGeometry {
  public:
    /// `built` may be null: an object with nothing to hit (a text of spaces).
    explicit RenderGeometry(std::unique_ptr<RenderScene> built) : built(std::move(built)) {
        if (this->built) prims = this->built->aggregate.All();
    }

    scene::TraceHit Trace(const glm::dvec3& origin, const glm::dvec3& direction) const override {
        scene::TraceHit result;
        double len = glm::length(direction);
        if (!(len > 0) || !std::isfinite(len)) return result;
        // POV-Ray traces along the unit direction.
        Ray ray(origin, direction / len);
        Hit hit;
        RayStats stats;
        if (!built || !built->aggregate.Intersect(ray, &hit, false, stats) || !hit.shape) return result;
        SurfaceInteraction si = hit.shape->Interact(ray, hit, false);
        if (!IsFinite(si.p) || !IsFinite(si.n)) return result;
        result.hit = true;
        result.point = si.p;
        result.normal = si.n;
        return result;
    }

    bool Inside(const glm::dvec3& point) const override {
        // The top level is a union: inside any member.
        return std::any_of(prims.begin(), prims.end(),
                           [&](const Primitive* p) { return p->Inside(point); });
    }

    void Extents(glm::dvec3* min, glm::dvec3* max) const override {
        Bounds3 b;
        for (const Primitive* p : prims) {
            // POV-Ray bounds a plane by the huge box whichever way it faces (snell's
            // half-space of an axis-aligned plane is bounded on one side).
            Bounds3 pb = p->Bounds();
            b.Extend(pb.IsFinite() ? pb : Bounds3::Infinite());
        }
        if (b.IsEmpty()) {
            *min = *max = glm::dvec3(0.0);
            return;
        }
        *min = glm::clamp(b.min, dvec3(-kUnbounded), dvec3(kUnbounded));
        *max = glm::clamp(b.max, dvec3(-kUnbounded), dvec3(kUnbounded));
    }

  private:
    std::unique_ptr<RenderScene> built;
    std::vector<const Primitive*> prims;
};

class RenderQuery final : public scene::GeometryQuery {
  public:
    std::unique_ptr<const scene::PreparedGeometry> Prepare(const scene::Object& object,
                                                           std::string* error) const override {
        support::SourceManager sources;
        support::Diagnostics diags(sources, nullptr);
        std::unique_ptr<RenderScene> built = BuildObjectGeometry(object, diags);
        for (const support::Diagnostic& d : diags.All()) {
            if (d.severity != support::Severity::Error) continue;
            *error = d.message;
            return nullptr;
        }
        return std::make_unique<RenderGeometry>(std::move(built));
    }
};

}  // namespace

const scene::GeometryQuery& RenderGeometryQuery() {
    static const RenderQuery query;
    return query;
}

}  // namespace snell::render
