#include "app/render_stats.h"

#include <algorithm>
#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <sys/resource.h>
#include <vector>

namespace snell::app {

namespace {

/// printf into a string, with the compiler checking the arguments against the format. Rows are
/// short: longer output (a huge file name) is cut at the buffer's end.
[[gnu::format(printf, 1, 2)]] std::string Printf(const char* format, ...) {
    char buf[512];
    va_list args;
    va_start(args, format);
    std::vsnprintf(buf, sizeof buf, format, args);
    va_end(args);
    return buf;
}

/// The argument type of %llu: std::uint64_t is `unsigned long` here, which -Wformat rejects.
using Ull = unsigned long long;

/// A JSON number; non-finite values (a zero-length trace, say) become 0 so the output parses.
std::string Number(double v) { return std::isfinite(v) ? Printf("%.9g", v) : "0"; }

std::string Quote(const std::string& s) {
    std::string out = "\"";
    for (unsigned char c : s) {
        if (c == '"' || c == '\\') {
            out += '\\';
            out += static_cast<char>(c);
        } else if (c < 0x20) {
            char buf[8];
            std::snprintf(buf, sizeof buf, "\\u%04x", c);
            out += buf;
        } else {
            out += static_cast<char>(c);
        }
    }
    return out + "\"";
}

/// Builds one JSON object with keys in insertion order (stable output for diffs and tests).
class JsonObject {
  public:
    JsonObject& Raw(const std::string& key, const std::string& value) {
        body += (body.empty() ? "" : ", ") + Quote(key) + ": " + value;
        return *this;
    }
    JsonObject& Add(const std::string& key, double v) { return Raw(key, Number(v)); }
    JsonObject& Add(const std::string& key, std::uint64_t v) { return Raw(key, std::to_string(v)); }
    JsonObject& Add(const std::string& key, int v) { return Raw(key, std::to_string(v)); }
    JsonObject& Add(const std::string& key, bool v) { return Raw(key, v ? "true" : "false"); }
    JsonObject& Add(const std::string& key, const std::string& v) { return Raw(key, Quote(v)); }
    JsonObject& Add(const std::string& key, const char* v) { return Raw(key, Quote(v)); }
    JsonObject& Add(const std::string& key, const std::vector<std::string>& items) {
        std::string list = "[";
        for (std::size_t i = 0; i < items.size(); ++i) list += (i ? ", " : "") + Quote(items[i]);
        return Raw(key, list + "]");
    }
    JsonObject& Add(const std::string& key, const JsonObject& o) { return Raw(key, o.Str()); }
    std::string Str() const { return "{" + body + "}"; }

  private:
    std::string body;
};

const char* ModeName(render::AntiAlias mode) {
    switch (mode) {
        case render::AntiAlias::Off:
            return "off";
        case render::AntiAlias::Adaptive:
            return "adaptive";
        case render::AntiAlias::Stratified:
            return "stratified";
    }
    return "off";
}

std::uint64_t TotalRays(const render::RayStats& s) {
    return s.cameraRays + s.shadowRays + s.reflectedRays + s.refractedRays + s.transmittedRays;
}

std::string Plural(std::size_t n, const char* word) {
    return std::to_string(n) + " " + word + (n == 1 ? "" : "s");
}

std::string Sampling(const render::RenderSettings& s) {
    switch (s.antiAlias) {
        case render::AntiAlias::Off:
            return "anti-aliasing off";
        case render::AntiAlias::Adaptive:
            return Printf("adaptive anti-aliasing +AM%d (threshold %g, depth %d, jitter %g)",
                          s.aaMethod, s.aaThreshold, s.aaDepth, s.jitter);
        case render::AntiAlias::Stratified: {
            int k = static_cast<int>(std::lround(std::sqrt(std::max(1, s.samplesPerPixel))));
            return Printf("stratified %dx%d = %d samples per pixel (jitter %g)", k, k, k * k,
                          s.jitter);
        }
    }
    return "";
}

std::string Millions(double v) {
    if (v >= 1e6) return Printf("%.2f M", v / 1e6);
    if (v >= 1e3) return Printf("%.1f k", v / 1e3);
    return Printf("%.0f ", v);
}

}  // namespace

std::uint64_t PeakRssBytes() {
    struct rusage usage {};
    if (getrusage(RUSAGE_SELF, &usage) != 0) return 0;
    return static_cast<std::uint64_t>(usage.ru_maxrss) * 1024u;  // Linux reports kilobytes
}

std::string SubsystemSummary(const render::FeatureReport& f) {
    auto yes = [](bool b) { return b ? "yes" : "no"; };
    std::size_t objects = f.boundedPrimitives + f.unboundedPrimitives;
    std::string out;
    out += std::string("shadow rays: ") + yes(f.shadowRays) + "; ";
    out += std::string("reflection: ") + yes(f.reflection) + "; ";
    out += std::string("refraction: ") + yes(f.refraction) + "; ";
    out += std::string("interior stack: ") + yes(f.interiorStack) + "; ";
    if (f.bvh)
        out += "bvh: yes (" + Plural(f.bvhNodes, "node") + " over " +
               Plural(f.boundedPrimitives, "bounded primitive") + ")";
    else
        out += "bvh: no (" + Plural(objects, "object") + ")";
    out += std::string("; csg: ") + yes(f.csg) + "; textures: " + yes(f.textures) +
           "; differentials: " + yes(f.differentials) +
           (f.differentialsForAov ? " (only for the footprint AOV)" : "");
    if (f.unboundedPrimitives)
        out += "; unbounded list: " + Plural(f.unboundedPrimitives, "object");
    return out;
}

std::string FormatStatsText(const RenderReport& r) {
    const render::RenderResult& res = *r.result;
    const render::RayStats& s = res.stats;
    double rays = static_cast<double>(TotalRays(s));
    double perSecond = res.traceSeconds > 0 ? rays / res.traceSeconds : 0.0;
    int threads = std::max(1, res.threadsUsed);
    std::string out = "snell render statistics\n";
    out += "  scene       " + r.sceneFile + ": " + Plural(r.objects, "object") + ", " +
           Plural(r.lights, "light") + "\n";
    out += Printf("  image       %d x %d -> %s, %s, %d thread%s%s\n", r.settings.width,
                  r.settings.height, r.outputFile.c_str(), Sampling(r.settings).c_str(), threads,
                  threads == 1 ? "" : "s", res.interrupted ? " (INTERRUPTED)" : "");
    out += Printf(
        "  time        parse %.3f s, build %.3f s, trace %.3f s, write %.3f s, total %.3f s\n",
        r.parseSeconds, r.buildSeconds, res.traceSeconds, r.writeSeconds, r.totalSeconds);
    out += Printf(
        "  rays        %llu camera, %llu shadow, %llu reflected, %llu refracted, "
        "%llu transmitted (%llu in all)\n",
        Ull(s.cameraRays), Ull(s.shadowRays), Ull(s.reflectedRays), Ull(s.refractedRays),
        Ull(s.transmittedRays), Ull(TotalRays(s)));
    out += "  speed       " + Millions(perSecond) + "rays/s, " + Millions(perSecond / threads) +
           "rays/s per thread\n";
    out += Printf("  work        %llu intersection tests, %llu BVH node visits\n",
                  Ull(s.intersectionTests), Ull(s.bvhNodeVisits));
    out += Printf(
        "  ray tree    max depth %d, %llu total internal reflections, %llu trace-level "
        "cutoffs, %llu adc bailouts\n",
        s.maxDepth, Ull(s.totalInternalReflections), Ull(s.traceLevelCutoffs), Ull(s.bailouts));
    out += Printf(
        "  samples     %llu camera samples, %llu pixels supersampled, %llu NaN/Inf "
        "samples\n",
        Ull(res.samples), Ull(res.supersampledPixels), Ull(s.nanSamples));
    if (s.filteredLookups > 0)
        out += Printf("  textures    %llu lookups, %llu filtered (mean footprint %.4g)\n",
                      Ull(s.textureLookups), Ull(s.filteredLookups),
                      s.footprintSum / static_cast<double>(s.filteredLookups));
    else
        out += Printf("  textures    %llu lookups, none filtered\n", Ull(s.textureLookups));
    if (s.normalPerturbations > 0)
        out += Printf("  normals     %llu perturbed\n", Ull(s.normalPerturbations));
    if (r.features) {
        std::vector<std::string> names = r.features->Names();
        std::string list;
        for (const std::string& n : names) list += (list.empty() ? "" : ", ") + n;
        out += "  features    " + (list.empty() ? std::string("(none)") : list) + "\n";
        out += "  subsystems  " + SubsystemSummary(*r.features) + "\n";
    }
    out += Printf("  memory      peak RSS %.1f MB, scene %.1f MB\n", r.peakRssBytes / 1048576.0,
                  r.sceneBytes / 1048576.0);
    return out;
}

// Keys (stable; tests and bench scripts read them):
//   scene, output, objects, lights, interrupted, threads,
//   image {width, height, antialias ("off"|"adaptive"|"stratified"), aa_method, aa_threshold,
//          aa_depth, jitter, samples_per_pixel},
//   time {parse_s, build_s, trace_s, write_s, total_s},
//   rays {camera, shadow, reflected, refracted, transmitted, total}, rays_per_second,
//   rays_per_second_per_thread, intersection_tests, bvh_node_visits,
//   total_internal_reflections, trace_level_cutoffs, adc_bailouts, max_depth, nan_samples,
//   samples, supersampled_pixels, tiles_done, tiles_total,
//   textures {lookups, filtered, mean_footprint},
//   features [names], subsystems {shadow_rays, reflection, refraction, transparency,
//   interior_stack, bvh, csg, textures, differentials, bounded_primitives,
//   unbounded_primitives, bvh_nodes}, scene_bytes (the built scene), peak_rss_bytes.
std::string FormatStatsJson(const RenderReport& r) {
    const render::RenderResult& res = *r.result;
    const render::RayStats& s = res.stats;
    const render::RenderSettings& st = r.settings;
    double rays = static_cast<double>(TotalRays(s));
    double perSecond = res.traceSeconds > 0 ? rays / res.traceSeconds : 0.0;
    int threads = std::max(1, res.threadsUsed);

    JsonObject image;
    image.Add("width", st.width)
        .Add("height", st.height)
        .Add("antialias", ModeName(st.antiAlias))
        .Add("aa_method", st.aaMethod)
        .Add("aa_threshold", st.aaThreshold)
        .Add("aa_depth", st.aaDepth)
        .Add("jitter", st.jitter)
        .Add("samples_per_pixel", st.samplesPerPixel);
    JsonObject time;
    time.Add("parse_s", r.parseSeconds)
        .Add("build_s", r.buildSeconds)
        .Add("trace_s", res.traceSeconds)
        .Add("write_s", r.writeSeconds)
        .Add("total_s", r.totalSeconds);
    JsonObject rayCounts;
    rayCounts.Add("camera", s.cameraRays)
        .Add("shadow", s.shadowRays)
        .Add("reflected", s.reflectedRays)
        .Add("refracted", s.refractedRays)
        .Add("transmitted", s.transmittedRays)
        .Add("total", TotalRays(s));
    JsonObject textures;
    textures.Add("lookups", s.textureLookups)
        .Add("filtered", s.filteredLookups)
        .Add("mean_footprint",
             s.filteredLookups ? s.footprintSum / static_cast<double>(s.filteredLookups) : 0.0)
        .Add("normal_perturbations", s.normalPerturbations);

    JsonObject root;
    root.Add("scene", r.sceneFile)
        .Add("output", r.outputFile)
        .Add("objects", static_cast<std::uint64_t>(r.objects))
        .Add("lights", static_cast<std::uint64_t>(r.lights))
        .Add("interrupted", res.interrupted)
        .Add("threads", threads)
        .Add("image", image)
        .Add("time", time)
        .Add("rays", rayCounts)
        .Add("rays_per_second", perSecond)
        .Add("rays_per_second_per_thread", perSecond / threads)
        .Add("intersection_tests", s.intersectionTests)
        .Add("bvh_node_visits", s.bvhNodeVisits)
        .Add("total_internal_reflections", s.totalInternalReflections)
        .Add("trace_level_cutoffs", s.traceLevelCutoffs)
        .Add("adc_bailouts", s.bailouts)
        .Add("max_depth", s.maxDepth)
        .Add("nan_samples", s.nanSamples)
        .Add("samples", res.samples)
        .Add("supersampled_pixels", res.supersampledPixels)
        .Add("tiles_done", static_cast<std::uint64_t>(res.tilesDone))
        .Add("tiles_total", static_cast<std::uint64_t>(res.tilesTotal))
        .Add("textures", textures);
    if (r.features) {
        const render::FeatureReport& f = *r.features;
        JsonObject sub;
        sub.Add("shadow_rays", f.shadowRays)
            .Add("reflection", f.reflection)
            .Add("refraction", f.refraction)
            .Add("transparency", f.transparency)
            .Add("interior_stack", f.interiorStack)
            .Add("bvh", f.bvh)
            .Add("csg", f.csg)
            .Add("textures", f.textures)
            .Add("differentials", f.differentials)
            .Add("bounded_primitives", static_cast<std::uint64_t>(f.boundedPrimitives))
            .Add("unbounded_primitives", static_cast<std::uint64_t>(f.unboundedPrimitives))
            .Add("bvh_nodes", static_cast<std::uint64_t>(f.bvhNodes));
        root.Add("features", f.Names()).Add("subsystems", sub);
    }
    root.Add("scene_bytes", static_cast<std::uint64_t>(r.sceneBytes))
        .Add("peak_rss_bytes", r.peakRssBytes);
    return root.Str() + "\n";
}

}  // namespace snell::app
