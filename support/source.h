#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace snell::support {

/// Identifies a loaded source file inside a SourceManager; 0 means "no file".
using FileId = std::uint32_t;

/// A half-open byte range [begin, end) inside one file. Line and column are computed only when
/// a diagnostic is printed, so ranges stay 12 bytes and cheap to copy into every AST/scene node.
struct SourceRange {
    FileId file = 0;
    std::uint32_t begin = 0;
    std::uint32_t end = 0;

    /// True when the range points into a real file.
    bool IsValid() const { return file != 0; }
    /// The smallest range covering both (same file assumed; otherwise returns *this).
    SourceRange Merge(const SourceRange& other) const;
    /// "file=N [begin,end)", for debugging.
    std::string ToString() const;
    bool operator==(const SourceRange&) const = default;
};

/// A 1-based line and column (column counted in UTF-8 code points).
struct LineColumn {
    std::uint32_t line = 0;
    std::uint32_t column = 0;
};

/// Owns the text of every file read during a run and maps byte offsets to lines.
class SourceManager {
public:
    SourceManager();
    ~SourceManager();
    SourceManager(const SourceManager&) = delete;
    SourceManager& operator=(const SourceManager&) = delete;

    /// Reads a file from disk. Returns 0 and sets *error when it cannot be read. `includedFrom`
    /// records the #include directive that asked for it (for "in file included from" notes).
    FileId Load(const std::string& path, SourceRange includedFrom, std::string* error);
    /// Registers text that does not come from disk (command line, tests, fuzzer input).
    FileId AddBuffer(std::string name, std::string text, SourceRange includedFrom = {});

    /// The file's text; empty view for an invalid id.
    std::string_view Text(FileId file) const;
    /// The name the file was opened with (as given, not canonicalised).
    const std::string& Path(FileId file) const;
    /// Where the file was included from; invalid range for a top-level file.
    SourceRange IncludedFrom(FileId file) const;
    /// Line and column of a byte offset.
    LineColumn Position(FileId file, std::uint32_t offset) const;
    /// The full text of the 1-based line, without its line terminator.
    std::string_view LineText(FileId file, std::uint32_t line) const;
    /// Byte offset where the 1-based line starts.
    std::uint32_t LineStart(FileId file, std::uint32_t line) const;
    /// Number of files loaded so far.
    std::size_t FileCount() const;

private:
    struct File;
    const File* Get(FileId file) const;
    std::vector<std::unique_ptr<File>> files;
};

}  // namespace snell::support
