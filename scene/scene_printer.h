#pragma once

#include "scene/scene.h"
#include "support/source.h"

#include <string>

namespace snell::scene {

/// Readable, stable text of a scene for `snell dump-scene` and golden tests: camera, lights,
/// global settings, background, then the object tree with transforms, textures and interiors.
/// Every node shows where it was written (`line:col`, with the file name outside the first
/// file). Finishes list only what differs from POV-Ray's defaults.
std::string DumpScene(const Scene& scene, const support::SourceManager& sources);

/// The same scene as JSON (`snell dump-scene --json`): every field, valid JSON.
std::string DumpSceneJson(const Scene& scene, const support::SourceManager& sources);

}  // namespace snell::scene
