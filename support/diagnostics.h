#pragma once

#include <cstddef>
#include <iosfwd>
#include <string>
#include <vector>

#include "support/source.h"

namespace snell::support {

enum class Severity { Error, Warning, Note };

/// One message with its location and attached notes (include stack, macro stack, hints).
struct Diagnostic {
    Severity severity = Severity::Error;
    SourceRange range;  ///< invalid for messages about no particular place
    std::string message;
    std::vector<Diagnostic> notes;

    /// Adds a note; a note with an invalid range prints with the parent's location, no snippet.
    Diagnostic& Note(SourceRange where, std::string text);
};

/// Collects diagnostics from every stage and prints them in GNU form:
///   file:line:col: error: message
///    source line
///        ^~~~~~
///   file:line:col: note: in file included from here
/// Stages never throw across their boundary; they report here and carry on (error recovery).
class Diagnostics {
public:
    /// `out` receives each diagnostic as it is reported (may be null: collect only).
    explicit Diagnostics(const SourceManager& sources, std::ostream* out = nullptr);

    /// Records and prints a diagnostic. Include-stack notes are added automatically.
    void Report(Diagnostic diagnostic);
    void Error(SourceRange range, std::string message);
    void Warning(SourceRange range, std::string message);

    std::size_t ErrorCount() const { return errors; }
    std::size_t WarningCount() const { return warnings; }
    /// True once the error limit is reached: stages should stop rather than cascade.
    /// Also true once a loop has repeated its diagnostics kRepeatLimit times: the loop would
    /// only repeat them (an endless #while whose body fails, say).
    bool ShouldStop() const { return errors >= errorLimit || repeats >= kRepeatLimit; }
    static constexpr std::size_t kRepeatLimit = 1000;
    void SetErrorLimit(std::size_t limit) { errorLimit = limit; }
    /// Warnings are still counted but not printed (`--quiet`/`-w`).
    void SetWarningsSuppressed(bool suppressed) { warningsSuppressed = suppressed; }
    /// Folding of repeated diagnostics in a loop: between BeginFold and the matching EndFold
    /// (nested pairs count as one), diagnostics are held back; one that repeats an earlier one
    /// (same severity, place, message and notes) is counted, not printed again, and not counted
    /// against the error limit. The outermost loop calls NextIteration at each repetition;
    /// EndFold prints each held diagnostic once, with "(in each of N iterations)" or "(in K of N
    /// iterations)" when it repeated.
    void BeginFold();
    void NextIteration();
    void EndFold();
    /// Ends every open fold (the end of an evaluation, however it ended).
    void EndAllFolds();

    /// Every diagnostic reported so far, in order.
    const std::vector<Diagnostic>& All() const { return all; }

    /// The full printed text of one diagnostic, notes included, ending in '\n'.
    std::string Format(const Diagnostic& diagnostic) const;
    /// "file:line:col" of a range's start (or "snell" when invalid).
    std::string Where(SourceRange range) const;

private:
    void FormatOne(std::string& out, const Diagnostic& d, SourceRange fallback) const;
    void Emit(Diagnostic d);
    void FlushHeld(std::size_t iterations);
    struct Held {
        Diagnostic diagnostic;
        std::size_t iterations = 1;  ///< distinct loop iterations it was reported in
        std::size_t lastIteration = 0;
    };

    const SourceManager& sources;
    std::ostream* out;
    std::vector<Diagnostic> all;
    std::size_t errors = 0;
    std::size_t warnings = 0;
    std::size_t errorLimit = 20;
    bool warningsSuppressed = false;
    bool limitAnnounced = false;
    int foldDepth = 0;
    std::size_t foldIteration = 0;
    std::size_t repeats = 0;  ///< folded repetitions in the open fold
    std::vector<Held> held;
};

}  // namespace snell::support
