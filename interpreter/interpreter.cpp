#include "interpreter/interpreter.h"

#include "grammar/parser.h"
#include "interpreter/engine.h"
#include "interpreter/builder.h"
#include "interpreter/evaluator.h"
#include "interpreter/registry.h"

#include <fmt/format.h>

#include <exception>
#include <filesystem>
#include <functional>
#include <new>
#include <pthread.h>

namespace snell::interp {

namespace {

// The evaluation runs on its own thread with a large stack: block nesting and expression-level
// macro recursion use native stack, and the macro-depth budget must trip long before it runs
// out, even under AddressSanitizer (whose frames are several times larger). Untouched stack
// pages cost no memory.
#if defined(__SANITIZE_ADDRESS__)
// AddressSanitizer cannot clean up after an exception on a stack larger than 64 MiB (it then
// reports false errors), so sanitized builds use a smaller stack; their depth limits still
// trip first (measured: the default macro depth needs well under half of it).
constexpr std::size_t kStackBytes = std::size_t{60} << 20;
#else
constexpr std::size_t kStackBytes = std::size_t{256} << 20;
#endif
constexpr std::size_t kStackReserve = std::size_t{4} << 20;  // kept free below the guard

struct ThreadJob {
    std::function<void(const char*, std::size_t)> work;
    std::size_t usable;
};

void* ThreadMain(void* arg) {
    auto* job = static_cast<ThreadJob*>(arg);
    job->work(static_cast<const char*>(__builtin_frame_address(0)), job->usable);
    return nullptr;
}

void RunWithLargeStack(const std::function<void(const char*, std::size_t)>& work) {
    pthread_attr_t attr;
    pthread_t thread;
    ThreadJob job{work, kStackBytes - kStackReserve};
    bool started = pthread_attr_init(&attr) == 0 &&
                   pthread_attr_setstacksize(&attr, kStackBytes) == 0 &&
                   pthread_create(&thread, &attr, ThreadMain, &job) == 0;
    pthread_attr_destroy(&attr);
    if (started) {
        pthread_join(thread, nullptr);
        return;
    }
    // No thread (resource limits): run here with a conservative guess of the usable stack.
    work(static_cast<const char*>(__builtin_frame_address(0)), std::size_t{4} << 20);
}

// Stands in for a block at top level, for messages ("not allowed in the scene").
const grammar::Expr& TopLevelBlock() {
    static const grammar::Expr top = [] {
        grammar::Expr e;
        e.kind = grammar::Expr::Kind::Block;
        e.text = "the scene";
        return e;
    }();
    return top;
}

/// Warns where a finish uses Fresnel reflection on a surface whose interior has ior 1: the
/// Fresnel term is then 0 and only the minimum reflection shows (a POV-Ray gotcha).
void CheckFresnel(Interp& in, const scene::Object& o, const scene::Texture* texture,
                  const scene::Interior* interior) {
    if (o.texture) texture = o.texture.get();
    if (o.interior) interior = o.interior.get();
    if (const scene::Csg* csg = o.AsCsg()) {
        for (const scene::Object& child : csg->children) CheckFresnel(in, child, texture, interior);
        return;
    }
    if (!texture || !texture->finish.reflection.fresnel) return;
    if (interior && interior->ior != 1.0) return;
    const scene::Reflection& r = texture->finish.reflection;
    support::Diagnostic d{support::Severity::Warning,
                          r.fresnelRange.IsValid() ? r.fresnelRange : texture->finish.range,
                          "'fresnel' reflection on an object without an interior ior: with ior 1 "
                          "the Fresnel term is 0 and only the minimum reflection shows",
                          {}};
    d.Note(o.range, "on this object; give it 'interior { ior 1.5 }' (or another ior)");
    in.Warn(std::move(d));
}

}  // namespace

void Interp::RunDeclares() {
    for (const auto& [name, value] : options.declares) {
        std::string text = fmt::format("#declare {} = {};\n", name, value);
        support::FileId id = sources.AddBuffer(fmt::format("--declare {}={}", name, value), text);
        std::shared_ptr<const grammar::TokenFile> tokens = grammar::LexFile(sources, id, diags);
        if (!tokens->ok) continue;
        engine->PushFile(tokens, Engine::FrameKind::Main);
        Stream s(*this, grammar::Tok::End, {});
        for (;;) {
            Token t = s.Take();
            if (t.kind == Token::Kind::End) break;
            Error(t.range, "--declare gives a value; this is something else");
        }
        while (!engine->frames.empty()) {
            engine->DropConds(engine->frames.back(), 0);
            engine->frames.pop_back();
        }
        engine->hasCurrent = false;
    }
}

void Interp::AddTopLevel(Token& t) {
    static BlockState top(0, TopLevelBlock());
    if (t.kind == Token::Kind::Keyword || t.kind == Token::Kind::Word)
        UnknownKeyword(*this, t, top);
    switch (t.value.Kind()) {
        case ValueKind::Error:
            return;  // reported already
        case ValueKind::Object: {
            ObjectValue v = t.value.TakePayload<ObjectValue>();
            if (!v.object.texture && defaultTexture) v.object.texture = defaultTexture;
            CheckFresnel(*this, v.object, nullptr, nullptr);
            for (scene::Light& l : v.lights) scene.lights.push_back(std::move(l));
            scene.objects.push_back(std::move(v.object));
            return;
        }
        case ValueKind::Light:
            scene.lights.push_back(t.value.Payload<scene::Light>());
            return;
        case ValueKind::SkySphere:  // the last one counts
            scene.skySphere = std::make_shared<scene::SkySphere>(t.value.Payload<scene::SkySphere>());
            return;
        case ValueKind::Camera:
            if (scene.hasCamera) {
                support::Diagnostic d{
                    support::Severity::Warning, t.range, "a second camera replaces the first", {}};
                d.Note(scene.camera.range, "the first camera");
                Warn(std::move(d));
            }
            scene.camera = t.value.Payload<scene::Camera>();
            scene.hasCamera = true;
            return;
        default:
            Fail(t.range, fmt::format("{} cannot stand at the top level of a scene", Describe(t)));
    }
}

void Interp::Run(support::FileId file) {
    try {
        std::shared_ptr<const grammar::TokenFile> tokens = grammar::LexFile(sources, file, diags);
        // Evaluating a file with lexical errors mostly adds confusing follow-on errors.
        if (!tokens->ok) return;
        std::error_code ec;
        std::string canonical = std::filesystem::weakly_canonical(sources.Path(file), ec).string();
        includeStack.push_back(ec ? sources.Path(file) : canonical);
        RunDeclares();
        engine->PushFile(tokens, Engine::FrameKind::Main);
        Stream s(*this, grammar::Tok::End, {});
        for (;;) {
            Token t = s.Take();
            if (t.kind == Token::Kind::End) break;
            try {
                AddTopLevel(t);
            } catch (const EvalError&) {
            }
        }
    } catch (const EvalFatal&) {
    } catch (const EvalError&) {
    }
}

std::optional<scene::Scene> Evaluate(support::SourceManager& sources, support::FileId file,
                                     support::Diagnostics& diags, const Options& options) {
    std::optional<scene::Scene> result;
    std::size_t errorsBefore = diags.ErrorCount();
    RunWithLargeStack([&](const char* stackBase, std::size_t usable) {
        try {
            Interp in(sources, diags, options);
            in.SetNativeStack(stackBase, usable);
            in.Run(file);
            // Files the scene wrote replace their targets only when the evaluation succeeded.
            if (diags.ErrorCount() == errorsBefore) in.CommitFiles();
            if (diags.ErrorCount() == errorsBefore) result = std::move(in.scene);
        } catch (const std::bad_alloc&) {
            diags.Error({}, "out of memory while evaluating the scene");
        } catch (const std::exception& e) {
            diags.Error({}, fmt::format("internal error while evaluating the scene: {}", e.what()));
        } catch (...) {
            diags.Error({}, "internal error while evaluating the scene");
        }
    });
    diags.EndAllFolds();  // a loop left open by an error that stopped the evaluation
    if (diags.ErrorCount() != errorsBefore) result.reset();
    return result;
}

}  // namespace snell::interp
