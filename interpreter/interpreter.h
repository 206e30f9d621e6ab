#pragma once

#include "scene/geometry_query.h"
#include "scene/scene.h"
#include "support/diagnostics.h"
#include "support/source.h"

#include <cstdint>
#include <iosfwd>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace snell::interp {

/// Limits on evaluation. The language is Turing-complete (#while, recursive #macro), so every
/// run is bounded; hitting a limit is an error that names the limit and the option raising it.
struct Budget {
    std::uint64_t steps = 200'000'000;       ///< --max-steps: evaluated nodes
    int macroDepth = 1000;                   ///< --max-depth: nested macro calls
    int includeDepth = 10;                   ///< POV-Ray's limit for nested #include
    std::uint64_t objects = 20'000'000;      ///< --max-objects: objects created
    std::uint64_t memoryBytes = 8ull << 30;  ///< --max-memory: estimated bytes of values
};

/// What the animation identifiers evaluate to (POV-Ray 3.7's clock, clock_delta, clock_on,
/// frame_number, initial_frame, final_frame, initial_clock, final_clock). Without an
/// animation they are 0 (clock_on is 1 when a clock value was given, as +K does).
struct AnimationValues {
    double clock = 0.0;
    double clockDelta = 0.0;
    bool clockOn = false;
    int frameNumber = 0;
    int initialFrame = 0;
    int finalFrame = 0;
    double initialClock = 0.0;
    double finalClock = 0.0;
};

struct Options {
    /// Extra include directories (-L DIR, +LDIR), searched after the scene's own folder and
    /// before snell's stdlib.
    std::vector<std::string> libraryPaths;
    /// snell's own stdlib/ folder (searched last).
    std::string stdlibPath;
    /// --declare NAME=VALUE / Declare=NAME=VALUE, evaluated as expressions before the scene.
    std::vector<std::pair<std::string, std::string>> declares;
    AnimationValues animation;
    /// What `image_width` / `image_height` evaluate to: the render size. POV-Ray's defaults
    /// when no size is given, so `right x*image_width/image_height` checks cleanly.
    int imageWidth = 160;
    int imageHeight = 120;
    Budget budget;
    /// Folders `#fopen ... write|append` may write into besides the current folder and the
    /// scene's folder tree (--allow-write DIR).
    std::vector<std::string> allowWrite;
    /// Warn where snell accepts what POV-Ray 3.7 rejects (--pov-strict; `compare` always does).
    bool povStrict = false;
    /// Where #debug text goes (null: discarded). #warning/#error go to the diagnostics.
    std::ostream* debugOut = nullptr;
    /// Answers trace(), inside(), min_extent() and max_extent() (null: those are errors). The
    /// renderer implements it; the application hands it over (interpreter/ never sees render/).
    const scene::GeometryQuery* geometry = nullptr;
};

/// Evaluates the file into a scene. Errors and warnings go to `diags`; returns nullopt if any
/// error was reported. `sources` grows with every included file.
std::optional<scene::Scene> Evaluate(support::SourceManager& sources, support::FileId file,
                                     support::Diagnostics& diags, const Options& options);

}  // namespace snell::interp
