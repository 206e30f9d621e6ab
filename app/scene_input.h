#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "interpreter/interpreter.h"
#include "scene/scene.h"
#include "support/diagnostics.h"
#include "support/source.h"

namespace CLI {
class App;
}

namespace snell::app {

/// The options every scene-reading command shares: the file, -L paths, --declare, budgets.
struct SceneInput {
    std::string file;
    std::vector<std::string> libraryPaths;
    std::vector<std::string> allowWrite;  ///< --allow-write DIR
    std::vector<std::string> declares;  ///< "NAME=VALUE"
    interp::Budget budget;
    /// The animation identifiers: --clock sets clock and clock_on (POV-Ray's +K); the render
    /// loop sets all of them for each frame of an animation.
    interp::AnimationValues animation;
    bool quiet = false;  ///< -q: suppress warnings
    bool povStrict = false;  ///< --pov-strict (compare sets it)
    int errorLimit = 20;

    /// Adds FILE, -L/--library-path, -D/--declare, --clock, --max-* and -q to `command`.
    void AddOptions(CLI::App& command);
    /// The -L folders, then those of $SNELL_INCLUDE and $POVRAY_INCLUDE (colon-separated).
    std::vector<std::string> LibraryPaths() const;
    /// Interpreter options built from these settings (stdlib path resolved).
    interp::Options InterpreterOptions() const;
    /// The same inputs as POV-Ray switches: +L for the scene's folder (POV-Ray does not search
    /// it for #include; snell does) and each -L path, +K for the clock.
    std::vector<std::string> PovrayArgs() const;
};

/// Loads and evaluates the scene; diagnostics go to `diags`. Nullopt on any error.
std::optional<scene::Scene> LoadScene(const SceneInput& input, support::SourceManager& sources,
                                      support::Diagnostics& diags);

/// LoadScene with `image_width` and `image_height` set to the render size (scenes write
/// `right x*image_width/image_height`; LoadScene leaves POV-Ray's 160x120 defaults).
std::optional<scene::Scene> LoadSceneAtSize(const SceneInput& input, int width, int height,
                                            support::SourceManager& sources,
                                            support::Diagnostics& diags);

/// The folders named by $SNELL_INCLUDE, then $POVRAY_INCLUDE (each a colon-separated list).
std::vector<std::string> IncludePathsFromEnvironment();

/// Where snell's stdlib/ lives: $SNELL_STDLIB, else next to the binary's install prefix, else
/// the source tree it was built from.
std::string StdlibPath();

}  // namespace snell::app
