#pragma once

#include <string>
#include <vector>

#include "interpreter/interpreter.h"

namespace CLI {
class App;
}

/// POV-Ray 3.7's internal animation loop: which frames a render makes, the clock of each, and
/// the numbered names of their images. The values were measured against Debian's povray 3.7
/// (its #debug output of clock, clock_delta, frame_number... under +KFI/+KFF/+KI/+KF/+KC/+SF/
/// +EF/+STP); docs/render.md lists them.
namespace snell::app {

/// The animation options of `snell render` (POV-Ray's Initial_Frame, Final_Frame,
/// Initial_Clock, Final_Clock, Cyclic_Animation, Subset_Start_Frame, Subset_End_Frame,
/// Frame_Step). The loop runs when a final frame is given (POV-Ray: Final_Frame other than -1).
struct AnimationOptions {
    int initialFrame = 1;
    int finalFrame = -1;  ///< -1: no animation loop
    double initialClock = 0.0;
    double finalClock = 1.0;
    bool cyclic = false;
    std::string startFrame;  ///< a frame number, or with a decimal point 0.0..1.0 a fraction
    std::string endFrame;
    int frameStep = 1;

    /// Adds --initial-frame, --final-frame, --initial-clock, --final-clock, --cyclic,
    /// --start-frame, --end-frame and --frame-step to `command`.
    void AddOptions(CLI::App& command);
};

/// The frames to render, in order, with what the animation identifiers are in each.
struct AnimationPlan {
    bool active = false;  ///< false: one render, no frame number in the output name
    std::vector<interp::AnimationValues> frames;
    int digits = 0;  ///< zero-padded width of frame numbers in file names
    int firstFrame = 0, lastFrame = 0;  ///< the whole animation's frames (not just the subset)
};

/// "A-B" (or "A"): frames A to B. False + `error` when malformed or B < A.
bool ParseFrameRange(const std::string& text, int* first, int* last, std::string* error);

/// Works out the frames. False with `error` set when the subset is empty, reversed or outside
/// the animation, or a subset or step is given without an animation.
bool PlanAnimation(const AnimationOptions& options, AnimationPlan* plan, std::string* error);

/// `path` with the frame number, zero-padded to `digits`, before the file's extension
/// ("out/x.png", 7, 3 -> "out/x007.png"), as POV-Ray numbers its frames.
std::string FrameOutputPath(const std::string& path, int frame, int digits);

}  // namespace snell::app
