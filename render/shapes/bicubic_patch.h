#pragma once

#include "render/shapes/mesh.h"
#include "scene/scene.h"

namespace snell::render {

/// POV-Ray's bicubic_patch as triangles: the Bezier patch evaluated on a grid of 2^u_steps x
/// 2^v_steps cells (POV-Ray's subdivision with flatness 0; snell always subdivides fully, so
/// a flatness above 0 never opens cracks), two triangles per cell with the surface's unit
/// normals at their corners. Degenerate normals (collapsed edges, as at the teapot's lid)
/// take the neighbouring cells' normal.
TriangleMesh BicubicPatchMesh(const scene::BicubicPatch& patch);

}  // namespace snell::render
