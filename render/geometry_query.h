#pragma once

#include "scene/geometry_query.h"

namespace snell::render {

/// The renderer's answer to parse-time geometry queries (trace(), inside(), min_extent(),
/// max_extent()): the object's render shapes, CSG and BVH built alone, so that the answers
/// are exactly what the renderer sees. Stateless; one instance serves every interpreter.
const scene::GeometryQuery& RenderGeometryQuery();

}  // namespace snell::render
