#pragma once

#include "interpreter/interpreter.h"
#include "render/render_driver.h"
#include "render/tracer.h"
#include "support/diagnostics.h"
#include "support/source.h"

#include <gtest/gtest.h>

#include <memory>
#include <optional>
#include <string>

/// Helpers for the teaching instruments' tests: scenes written in the scene language (the
/// switches are scene-language extensions), built and rendered through the real driver.
namespace snell::teach::testing {

/// Evaluates scene text; fails the test (and returns nullopt) on any diagnostic error.
inline std::optional<scene::Scene> LoadText(const std::string& text) {
    support::SourceManager sources;
    std::string messages;
    support::Diagnostics diags(sources, nullptr);
    support::FileId file = sources.AddBuffer("test.scene", text);
    interp::Options options;
    std::optional<scene::Scene> s = interp::Evaluate(sources, file, diags, options);
    for (const support::Diagnostic& d : diags.All()) messages += diags.Format(d);
    EXPECT_TRUE(s.has_value()) << messages;
    return s;
}

/// A built tracer for scene text (point-sampled textures unless `filter` says otherwise).
inline std::unique_ptr<render::Tracer> TracerFor(const std::string& text, int width, int height,
                                                 render::TraceOptions options = {}) {
    std::optional<scene::Scene> s = LoadText(text);
    if (!s) return nullptr;
    options.width = width;
    options.height = height;
    support::SourceManager sources;
    support::Diagnostics diags(sources, nullptr);
    return render::Tracer::Build(*s, options, diags);
}

/// Renders scene text at width x height with one thread and no anti-aliasing by default.
inline render::RenderResult RenderText(const std::string& text, int width, int height,
                                       render::RenderSettings settings = {},
                                       render::TraceOptions options = {}) {
    settings.width = width;
    settings.height = height;
    if (settings.threads == 0) settings.threads = 1;
    options.aovs = settings.aovs;
    std::unique_ptr<render::Tracer> tracer = TracerFor(text, width, height, options);
    if (!tracer) return {};
    return render::RenderImage(*tracer, settings);
}

/// Pixels of two images of the same size that differ at all.
inline int DifferingPixels(const render::Image& a, const render::Image& b) {
    int n = 0;
    for (std::size_t i = 0; i < a.pixels.size(); ++i) n += a.pixels[i] != b.pixels[i];
    return n;
}

}  // namespace snell::teach::testing
