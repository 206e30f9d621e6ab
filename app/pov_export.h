#pragma once

#include <string>
#include <vector>

#include "scene/scene.h"

/// `snell export-pov`: writes an evaluated scene back out as a POV-Ray 3.7 scene file. The
/// output is flat (macros, loops and includes are already evaluated), uses explicit camera
/// vectors and `matrix` transforms, and is deterministic: the same scene gives the same bytes.
namespace snell::app {

struct PovExportOptions {
    /// Written as a comment at the top ("exported by snell from ...").
    std::string sourceName;
};

struct PovExport {
    std::string text;  ///< the POV-Ray scene
    /// One line per snell construct that POV-Ray cannot express (deduplicated, in the order
    /// first met), without the "snell: warning: " prefix.
    std::vector<std::string> warnings;
};

/// Writes `scene` as POV-Ray 3.7 scene text. Textures shared by several objects are declared
/// once (`#declare SnellTexture1 = texture {...}`) so large scenes stay small and fast to parse.
PovExport ExportPov(const scene::Scene& scene, const PovExportOptions& options = {});

/// Shortest decimal text that reads back as exactly `value` ("0.1", "1e-05", "-3").
std::string FormatPovNumber(double value);

/// POV-Ray's 12-value `matrix <...>` for an affine transform: the images of x, y, z, then the
/// translation (POV-Ray multiplies row vectors, so these are the rows of its 4x3 matrix).
std::string FormatPovMatrix(const scene::Transform& transform);

}  // namespace snell::app
