#pragma once

#include "grammar/parser.h"
#include "support/diagnostics.h"
#include "support/source.h"

#include <memory>
#include <string>
#include <vector>

namespace snell::grammar::testing {

/// Parses `text` as a file named "t.pov" and keeps everything a test wants to look at.
struct Parsed {
    support::SourceManager sources;
    support::Diagnostics diags{sources};
    support::FileId id = 0;
    std::unique_ptr<File> file;

    explicit Parsed(std::string text, const ParseLimits& limits = {});

    /// DumpAst of the result.
    std::string Dump() const;
    /// Each diagnostic as "line:col: severity: message" (first line of the GNU form, no path).
    std::vector<std::string> Messages() const;
    /// The full GNU text of every diagnostic (with source line and underline).
    std::string FullText() const;
};

/// DumpAst of `text`, asserting (via gtest) that it parsed without any diagnostic.
std::string DumpClean(const std::string& text);

}  // namespace snell::grammar::testing
