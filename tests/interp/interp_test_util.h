#pragma once

#include "interpreter/interpreter.h"
#include "scene/scene.h"
#include "support/diagnostics.h"
#include "support/source.h"

#include <filesystem>
#include <optional>
#include <sstream>
#include <string>
#include <string_view>

namespace snell::interp::testing {

/// Evaluates scene text (as file "test.pov") or a file on disk and keeps everything a test
/// looks at: the scene, the diagnostics and the #debug output.
struct OnDisk {
    std::filesystem::path path;
};

struct Eval {
    explicit Eval(std::string_view text, Options options = {});
    Eval(const OnDisk& file, Options options);

    support::SourceManager sources;
    support::Diagnostics diags{sources};
    std::ostringstream debug;
    std::optional<scene::Scene> scene;

    bool Ok() const { return scene.has_value(); }
    /// Every diagnostic, formatted exactly as the command line prints it.
    std::string Messages() const;
    /// Only the first line of each diagnostic ("test.pov:1:2: error: ...").
    std::string Headlines() const;
    std::string Debug() const { return debug.str(); }
    const scene::Object& Object(std::size_t i) const { return scene->objects.at(i); }
};

/// A temporary directory removed at the end of the test.
struct TempDir {
    TempDir();
    ~TempDir();
    std::filesystem::path Write(const std::string& name, const std::string& text) const;
    std::filesystem::path path;
};

/// The #debug output of `#debug <text>`, or "ERROR: ..." with the diagnostics' first lines.
std::string Print(std::string_view text);
/// A float expression printed with 6 decimals ("3.000000").
std::string Num(std::string_view expr);
/// The first `n` components of a vector or colour expression, "a, b, c" with 3 decimals.
std::string Vec(std::string_view expr, int n = 3);

}  // namespace snell::interp::testing
