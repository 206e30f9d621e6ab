#include "support/diagnostics.h"

#include <algorithm>
#include <ostream>

namespace snell::support {

Diagnostic& Diagnostic::Note(SourceRange where, std::string text) {
    notes.push_back({Severity::Note, where, std::move(text), {}});
    return *this;
}

Diagnostics::Diagnostics(const SourceManager& sources, std::ostream* out)
    : sources(sources), out(out) {}

void Diagnostics::Error(SourceRange range, std::string message) {
    Report({Severity::Error, range, std::move(message), {}});
}

void Diagnostics::Warning(SourceRange range, std::string message) {
    Report({Severity::Warning, range, std::move(message), {}});
}

namespace {

bool SameDiagnostic(const Diagnostic& a, const Diagnostic& b) {
    if (a.severity != b.severity || a.range != b.range || a.message != b.message ||
        a.notes.size() != b.notes.size())
        return false;
    // Notes by place only: a "did you mean" may change as names get declared; a macro call
    // stack shows in its places.
    for (std::size_t i = 0; i < a.notes.size(); ++i)
        if (a.notes[i].range != b.notes[i].range) return false;
    return true;
}

}  // namespace

void Diagnostics::Report(Diagnostic d) {
    // Include stack: one note per enclosing #include, innermost first.
    if (d.range.IsValid()) {
        SourceRange from = sources.IncludedFrom(d.range.file);
        for (int depth = 0; from.IsValid() && depth < 64; ++depth) {
            d.Note(from, "in file included from here");
            from = sources.IncludedFrom(from.file);
        }
    }
    if (foldDepth > 0) {
        for (Held& h : held) {
            if (!SameDiagnostic(h.diagnostic, d)) continue;
            if (h.lastIteration != foldIteration) ++h.iterations;
            h.lastIteration = foldIteration;
            ++repeats;
            return;
        }
    }
    if (d.severity == Severity::Error) {
        if (errors >= errorLimit) {
            // Past the limit: count, but print one closing line only.
            ++errors;
            if (!limitAnnounced) FlushHeld(foldIteration);  // what came before, first
            if (!limitAnnounced && out) {
                *out << "snell: fatal error: too many errors emitted (" << errorLimit
                     << "), stopping now\n";
            }
            limitAnnounced = true;
            return;
        }
        ++errors;
    } else if (d.severity == Severity::Warning) {
        ++warnings;
    }
    if (foldDepth > 0)
        held.push_back({std::move(d), 1, foldIteration});
    else
        Emit(std::move(d));
}

void Diagnostics::Emit(Diagnostic d) {
    if (out && !(d.severity == Severity::Warning && warningsSuppressed)) *out << Format(d);
    all.push_back(std::move(d));
}

void Diagnostics::BeginFold() {
    if (foldDepth++ == 0) foldIteration = 1;
}

void Diagnostics::NextIteration() {
    if (foldDepth > 0) ++foldIteration;
}

void Diagnostics::EndFold() {
    if (foldDepth == 0 || --foldDepth > 0) return;
    FlushHeld(foldIteration);
}

void Diagnostics::FlushHeld(std::size_t iterations) {
    std::vector<Held> done = std::move(held);
    held.clear();
    std::string stopped = repeats >= kRepeatLimit ? ", then the loop was stopped" : "";
    repeats = 0;
    for (Held& h : done) {
        if (h.iterations > 1) {
            h.diagnostic.message +=
                h.iterations == iterations
                    ? " (in each of " + std::to_string(iterations) + " iterations" + stopped + ")"
                    : " (in " + std::to_string(h.iterations) + " of " +
                          std::to_string(iterations) + " iterations" + stopped + ")";
        }
        Emit(std::move(h.diagnostic));
    }
}

void Diagnostics::EndAllFolds() {
    if (foldDepth == 0) return;
    foldDepth = 1;
    EndFold();
}

std::string Diagnostics::Where(SourceRange range) const {
    if (!range.IsValid()) return "snell";
    LineColumn pos = sources.Position(range.file, range.begin);
    return sources.Path(range.file) + ":" + std::to_string(pos.line) + ":" +
           std::to_string(pos.column);
}

std::string Diagnostics::Format(const Diagnostic& d) const {
    std::string text;
    FormatOne(text, d, {});
    for (const Diagnostic& note : d.notes) FormatOne(text, note, d.range);
    return text;
}

namespace {

const char* SeverityName(Severity s) {
    switch (s) {
        case Severity::Error: return "error";
        case Severity::Warning: return "warning";
        case Severity::Note: return "note";
    }
    return "error";
}

// Replaces bytes that would garble a terminal (binary input) with '?', keeps tabs and UTF-8.
std::string Printable(std::string_view line) {
    std::string s;
    s.reserve(line.size());
    for (char c : line) {
        unsigned char u = static_cast<unsigned char>(c);
        s += (u < 0x20 && c != '\t') || u == 0x7F ? '?' : c;
    }
    return s;
}

}  // namespace

void Diagnostics::FormatOne(std::string& out, const Diagnostic& d, SourceRange fallback) const {
    SourceRange range = d.range.IsValid() ? d.range : fallback;
    out += Where(range);
    out += ": ";
    out += SeverityName(d.severity);
    out += ": ";
    out += d.message;
    out += '\n';
    // A note without its own place (a hint such as "did you mean") shows no snippet.
    if (!d.range.IsValid()) return;

    LineColumn begin = sources.Position(range.file, range.begin);
    std::string_view line = sources.LineText(range.file, begin.line);
    std::uint32_t lineStart = sources.LineStart(range.file, begin.line);
    out += ' ';
    out += Printable(line);
    out += '\n';
    // The underline: keep tabs so it lines up, one mark per code point, clipped to the line.
    std::string underline = " ";
    std::uint32_t lineEnd = lineStart + static_cast<std::uint32_t>(line.size());
    std::uint32_t markEnd = std::min(std::max(range.end, range.begin + 1), lineEnd);
    bool first = true;
    for (std::uint32_t i = lineStart; i < std::max(markEnd, range.begin + 1); ++i) {
        char c = i < lineEnd ? line[i - lineStart] : ' ';
        if ((static_cast<unsigned char>(c) & 0xC0) == 0x80) continue;
        if (i < range.begin) {
            underline += c == '\t' ? '\t' : ' ';
        } else {
            underline += first ? '^' : '~';
            first = false;
        }
    }
    out += underline;
    out += '\n';
}

}  // namespace snell::support
