#include "render/ray_tree.h"

#include "render/render_scene.h"

namespace snell::render {

const char* RayKindName(RayKind kind) {
    switch (kind) {
        case RayKind::Camera:
            return "camera";
        case RayKind::Reflected:
            return "reflected";
        case RayKind::Refracted:
            return "refracted";
        case RayKind::Transmitted:
            return "transmitted";
        case RayKind::TotalInternal:
            return "total-internal";
        case RayKind::Shadow:
            return "shadow";
    }
    return "?";
}

const char* RayEndName(RayEnd end) {
    switch (end) {
        case RayEnd::Open:
            return "open";
        case RayEnd::Hit:
            return "hit";
        case RayEnd::Miss:
            return "miss";
        case RayEnd::MaxTraceLevel:
            return "max_trace_level";
        case RayEnd::Bailout:
            return "adc_bailout";
        case RayEnd::Lit:
            return "lit";
        case RayEnd::Filtered:
            return "filtered";
        case RayEnd::Blocked:
            return "blocked";
        case RayEnd::Unshadowed:
            return "unshadowed";
        case RayEnd::Behind:
            return "behind";
    }
    return "?";
}

void RayTreeRecorder::BeginSample(double x, double y) {
    RaySample s;
    s.x = x;
    s.y = y;
    samples.push_back(s);
    stack.clear();
}

void RayTreeRecorder::EndSample(const dvec3& colour) {
    RaySample& s = samples.back();
    s.colour = colour;
    s.nonFinite = s.root >= 0 && !IsFinite(nodes[s.root].radiance);
    stack.clear();
}

void RayTreeRecorder::BeginRay(RayKind kind, const Ray& ray, int level, double weight,
                               const InteriorStack& interiors) {
    RayNode n;
    n.parent = stack.empty() ? -1 : stack.back();
    n.sample = CurrentSample();
    n.kind = kind;
    n.level = level;
    n.weight = weight;
    n.origin = ray.o;
    n.direction = ray.d;
    n.tMax = ray.tMax;
    n.interiors.reserve(interiors.Size());
    for (int i = 0; i < interiors.Size(); ++i)
        n.interiors.emplace_back(interiors.At(i).id, interiors.At(i).ior);
    if (n.parent < 0) samples.back().root = static_cast<int>(nodes.size());
    stack.push_back(static_cast<int>(nodes.size()));
    nodes.push_back(std::move(n));
}

void RayTreeRecorder::BeginShadow(std::size_t light, const Ray& ray, const dvec3& lightColour) {
    RayNode n;
    n.parent = stack.back();
    n.sample = CurrentSample();
    n.kind = RayKind::Shadow;
    n.level = nodes[n.parent].level + 1;
    n.weight = 0.0;
    n.origin = ray.o;
    n.direction = ray.d;
    n.tMax = ray.tMax;
    n.light = static_cast<int>(light);
    n.lightColour = lightColour;
    stack.push_back(static_cast<int>(nodes.size()));
    nodes.push_back(std::move(n));
}

void RayTreeRecorder::EndRay(RayEnd end, const dvec3& radiance) {
    RayNode& n = nodes[stack.back()];
    n.end = end;
    if (n.kind == RayKind::Shadow)
        n.arriving = radiance;
    else
        n.radiance = radiance;
    lastEnded = stack.back();
    stack.pop_back();
}

void RayTreeRecorder::Resolve() {
    // Parents come before their children, so one pass in order carries the path weights down.
    std::vector<dvec3> path(nodes.size());
    for (std::size_t i = 0; i < nodes.size(); ++i) {
        RayNode& n = nodes[i];
        const RaySample& s = samples[n.sample];
        dvec3 above = n.parent < 0 ? dvec3(s.nonFinite ? 0.0 : s.weight) : path[n.parent];
        path[i] = above * n.factor;
        n.contribution = path[i] * n.local;
    }
}

dvec3 RayTreeRecorder::Sum() const {
    dvec3 sum(0.0);
    for (const RayNode& n : nodes) sum += n.contribution;
    return sum;
}

}  // namespace snell::render
