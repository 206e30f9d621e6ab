#pragma once

#include "scene/scene.h"

#include <glm/vec3.hpp>

#include <memory>
#include <string>

/// Parse-time questions about an object's geometry (POV-Ray's trace(), inside(), min_extent()
/// and max_extent()). The interpreter asks them while it evaluates a scene, so it needs
/// geometry without depending on the renderer: it sees only this interface, which render/
/// implements (render/geometry_query.h) and the application hands to the interpreter.
namespace snell::scene {

/// What trace() finds: the first intersection of a ray with an object.
struct TraceHit {
    bool hit = false;
    glm::dvec3 point{0.0};
    /// The unit outward normal of the solid at the point (inverse and CSG applied), as
    /// POV-Ray's trace() gives it: not turned towards the ray.
    glm::dvec3 normal{0.0};
};

/// One object made ready for queries (its shapes and bounding hierarchy built once, so a
/// loop of trace() calls on one object pays for the build once).
class PreparedGeometry {
  public:
    virtual ~PreparedGeometry() = default;
    /// The closest intersection of origin + t * direction, t > 0 (direction non-zero).
    virtual TraceHit Trace(const glm::dvec3& origin, const glm::dvec3& direction) const = 0;
    /// Whether the point is strictly inside the solid.
    virtual bool Inside(const glm::dvec3& point) const = 0;
    /// The object's axis-aligned bounding box, as POV-Ray's min_extent()/max_extent() report
    /// it: unbounded directions are +-1e10 (POV-Ray's BOUND_HUGE / 2).
    virtual void Extents(glm::dvec3* min, glm::dvec3* max) const = 0;
};

/// Makes PreparedGeometry from scene objects.
class GeometryQuery {
  public:
    virtual ~GeometryQuery() = default;
    /// Null, with a reason in *error, when the object has no geometry the queries can use.
    virtual std::unique_ptr<const PreparedGeometry> Prepare(const Object& object,
                                                            std::string* error) const = 0;
};

}  // namespace snell::scene
