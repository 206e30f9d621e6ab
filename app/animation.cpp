#include "app/animation.h"

#include "app/os_util.h"

#include <CLI/CLI.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>

namespace snell::app {

void AnimationOptions::AddOptions(CLI::App& command) {
    command.add_option("--initial-frame", initialFrame, "First frame number (+KFI)")
        ->capture_default_str();
    command
        .add_option("--final-frame", finalFrame,
                    "Last frame number (+KFF); any value but -1 renders an animation, one image "
                    "per frame named <output><frame>.<ext>")
        ->capture_default_str();
    command.add_option("--initial-clock", initialClock, "Clock of the first frame (+KI)")
        ->capture_default_str();
    command.add_option("--final-clock", finalClock, "Clock of the last frame (+KF)")
        ->capture_default_str();
    command.add_flag("--cyclic", cyclic,
                     "Cyclic animation (+KC): the last frame stops one step short of the final "
                     "clock");
    command.add_option("--start-frame", startFrame,
                       "First frame of a subset (+SF): a frame number, or 0.n a fraction of the "
                       "animation");
    command.add_option("--end-frame", endFrame, "Last frame of a subset (+EF)");
    command.add_option("--frame-step", frameStep, "Render every n-th frame of the subset (+STP)")
        ->check(CLI::Range(1, 1 << 30))
        ->capture_default_str();
}

namespace {

/// A subset bound: a frame number, or (with a decimal point, below 1) a fraction of the frames.
/// POV-Ray 3.7 takes floor(fraction * frame count) as the frame, not counting from the initial
/// frame, then clamps it into the animation (measured: +KFI5 +KFF12 +SF0.99 starts at frame 7).
bool SubsetFrame(const std::string& text, int first, int count, const char* name, int* frame,
                 std::string* error) {
    double v = 0.0;
    if (!ParseNumber(text, &v)) {
        *error = std::string(name) + ": expected a frame number or a fraction, got '" + text + "'";
        return false;
    }
    if (text.find('.') != std::string::npos && v >= 0.0 && v < 1.0) {
        *frame = std::max(first, static_cast<int>(std::floor(v * count)));
        return true;
    }
    if (v != std::floor(v)) {
        *error = std::string(name) + ": a frame number must be whole, got '" + text + "'";
        return false;
    }
    *frame = static_cast<int>(v);
    return true;
}

int Digits(int n) {
    int digits = 1;
    for (n = std::abs(n); n >= 10; n /= 10) ++digits;
    return digits;
}

}  // namespace

bool PlanAnimation(const AnimationOptions& o, AnimationPlan* plan, std::string* error) {
    *plan = {};
    if (o.finalFrame == -1) {
        if (!o.startFrame.empty() || !o.endFrame.empty()) {
            *error = "--start-frame/--end-frame need an animation (--final-frame, +KFF)";
            return false;
        }
        return true;
    }
    // POV-Ray clamps a negative initial frame to 0 and a final frame below it to the initial
    // one. A cyclic animation counts one frame more for the clock (the last frame stops one
    // step short of the final clock) and reports that as final_frame.
    int first = std::max(0, o.initialFrame);
    int last = std::max(first, o.finalFrame);
    int reportedLast = o.cyclic ? last + 1 : last;
    int span = reportedLast - first;
    // POV-Ray divides by zero for a one-frame animation (clock is NaN); the initial clock and
    // a zero delta are what such a scene means.
    double delta = span > 0 ? (o.finalClock - o.initialClock) / span : 0.0;

    int from = first, to = last;
    int count = reportedLast - first + 1;
    if (!o.startFrame.empty() &&
        !SubsetFrame(o.startFrame, first, count, "--start-frame", &from, error))
        return false;
    if (!o.endFrame.empty() && !SubsetFrame(o.endFrame, first, count, "--end-frame", &to, error))
        return false;
    auto range = [&] {
        return std::to_string(from) + "-" + std::to_string(to) + " is outside the animation's "
               "frames " + std::to_string(first) + "-" + std::to_string(last);
    };
    if (from < first || from > last || to < first || to > last) {
        *error = "the frame range " + range();
        return false;
    }
    if (from > to) {
        *error = "the frame range " + std::to_string(from) + "-" + std::to_string(to) +
                 " is empty (--start-frame after --end-frame)";
        return false;
    }
    plan->active = true;
    plan->digits = Digits(reportedLast);
    plan->firstFrame = first;
    plan->lastFrame = last;
    for (int f = from; f <= to; f += std::max(1, o.frameStep)) {
        interp::AnimationValues v;
        v.clock = o.initialClock + (f - first) * delta;
        v.clockDelta = delta;
        v.clockOn = true;
        v.frameNumber = f;
        v.initialFrame = first;
        v.finalFrame = reportedLast;
        v.initialClock = o.initialClock;
        v.finalClock = o.finalClock;
        plan->frames.push_back(v);
    }
    return true;
}

bool ParseFrameRange(const std::string& text, int* first, int* last, std::string* error) {
    std::size_t dash = text.find('-', 1);
    bool ok = ParseInt(text.substr(0, dash), first);
    *last = *first;
    if (ok && dash != std::string::npos) ok = ParseInt(text.substr(dash + 1), last);
    if (!ok) {
        *error = "expected frames A-B, got '" + text + "'";
        return false;
    }
    if (*last < *first) {
        *error = "the frame range " + text + " is empty";
        return false;
    }
    return true;
}

std::string FrameOutputPath(const std::string& path, int frame, int digits) {
    namespace fs = std::filesystem;
    fs::path p(path);
    std::string number = std::to_string(frame);
    if (static_cast<int>(number.size()) < digits)
        number.insert(0, static_cast<std::size_t>(digits) - number.size(), '0');
    fs::path name = p.stem().string() + number + p.extension().string();
    return (p.parent_path() / name).string();
}

}  // namespace snell::app
