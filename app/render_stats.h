#pragma once

#include "render/render_driver.h"
#include "render/tracer.h"

#include <cstdint>
#include <string>

/// What `snell render --stats` prints: timings, ray counts, features and memory of one render,
/// as text for people or as JSON with stable keys for scripts and tests.
namespace snell::app {

/// Everything the report needs, gathered by the command.
struct RenderReport {
    std::string sceneFile;
    std::string outputFile;
    std::size_t objects = 0;
    std::size_t lights = 0;
    render::RenderSettings settings;
    double parseSeconds = 0.0;  ///< parse + evaluate
    double buildSeconds = 0.0;  ///< Tracer::Build
    double writeSeconds = 0.0;
    double totalSeconds = 0.0;
    const render::RenderResult* result = nullptr;
    const render::FeatureReport* features = nullptr;
    std::uint64_t peakRssBytes = 0;
    std::size_t sceneBytes = 0;  ///< Tracer::MemoryBytes()
};

/// Peak resident memory of this process so far (getrusage), in bytes.
std::uint64_t PeakRssBytes();

/// Human-readable report (several lines, ends with '\n').
std::string FormatStatsText(const RenderReport& report);
/// One JSON object with stable keys (documented in FormatStatsJson's definition).
std::string FormatStatsJson(const RenderReport& report);

/// "bvh: no (1 object)"-style lines saying which subsystems the render used and why.
std::string SubsystemSummary(const render::FeatureReport& features);

}  // namespace snell::app
