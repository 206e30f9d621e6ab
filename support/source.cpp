#include "support/source.h"

#include <algorithm>
#include <fstream>
#include <sstream>

namespace snell::support {

SourceRange SourceRange::Merge(const SourceRange& other) const {
    if (!IsValid()) return other;
    if (!other.IsValid() || other.file != file) return *this;
    return {file, std::min(begin, other.begin), std::max(end, other.end)};
}

std::string SourceRange::ToString() const {
    return "file=" + std::to_string(file) + " [" + std::to_string(begin) + "," +
           std::to_string(end) + ")";
}

struct SourceManager::File {
    std::string path;
    std::string text;
    SourceRange includedFrom;
    std::vector<std::uint32_t> lineStarts;  // offset of each line's first byte
};

SourceManager::SourceManager() = default;
SourceManager::~SourceManager() = default;

FileId SourceManager::AddBuffer(std::string name, std::string text, SourceRange includedFrom) {
    auto file = std::make_unique<File>();
    file->path = std::move(name);
    file->text = std::move(text);
    file->includedFrom = includedFrom;
    file->lineStarts.push_back(0);
    const std::string& t = file->text;
    for (std::uint32_t i = 0; i < t.size(); ++i) {
        // A lone '\r' (old Mac files) also ends a line, so positions match what editors show.
        if (t[i] == '\n' || (t[i] == '\r' && (i + 1 >= t.size() || t[i + 1] != '\n')))
            file->lineStarts.push_back(i + 1);
    }
    files.push_back(std::move(file));
    return static_cast<FileId>(files.size());
}

FileId SourceManager::Load(const std::string& path, SourceRange includedFrom, std::string* error) {
    std::ifstream in(path, std::ios::binary);
    if (!in) {
        if (error) *error = "cannot open file '" + path + "'";
        return 0;
    }
    std::ostringstream buffer;
    buffer << in.rdbuf();
    if (in.bad()) {
        if (error) *error = "cannot read file '" + path + "'";
        return 0;
    }
    std::string text = buffer.str();
    // Offsets are 32-bit; refuse files that would overflow them rather than misreport.
    if (text.size() >= 0xFFFFFFF0u) {
        if (error) *error = "file '" + path + "' is too large";
        return 0;
    }
    return AddBuffer(path, std::move(text), includedFrom);
}

const SourceManager::File* SourceManager::Get(FileId file) const {
    if (file == 0 || file > files.size()) return nullptr;
    return files[file - 1].get();
}

std::string_view SourceManager::Text(FileId file) const {
    const File* f = Get(file);
    return f ? std::string_view(f->text) : std::string_view();
}

const std::string& SourceManager::Path(FileId file) const {
    static const std::string none = "<unknown>";
    const File* f = Get(file);
    return f ? f->path : none;
}

SourceRange SourceManager::IncludedFrom(FileId file) const {
    const File* f = Get(file);
    return f ? f->includedFrom : SourceRange{};
}

std::size_t SourceManager::FileCount() const { return files.size(); }

LineColumn SourceManager::Position(FileId file, std::uint32_t offset) const {
    const File* f = Get(file);
    if (!f) return {};
    offset = std::min<std::uint32_t>(offset, static_cast<std::uint32_t>(f->text.size()));
    auto it = std::upper_bound(f->lineStarts.begin(), f->lineStarts.end(), offset);
    std::uint32_t line = static_cast<std::uint32_t>(it - f->lineStarts.begin());
    std::uint32_t start = f->lineStarts[line - 1];
    std::uint32_t column = 1;
    for (std::uint32_t i = start; i < offset; ++i) {
        // Count code points: skip UTF-8 continuation bytes.
        if ((static_cast<unsigned char>(f->text[i]) & 0xC0) != 0x80) ++column;
    }
    return {line, column};
}

std::uint32_t SourceManager::LineStart(FileId file, std::uint32_t line) const {
    const File* f = Get(file);
    if (!f || line == 0 || line > f->lineStarts.size()) return 0;
    return f->lineStarts[line - 1];
}

std::string_view SourceManager::LineText(FileId file, std::uint32_t line) const {
    const File* f = Get(file);
    if (!f || line == 0 || line > f->lineStarts.size()) return {};
    std::uint32_t start = f->lineStarts[line - 1];
    std::uint32_t end = line < f->lineStarts.size() ? f->lineStarts[line]
                                                    : static_cast<std::uint32_t>(f->text.size());
    std::string_view text(f->text);
    std::string_view result = text.substr(start, end - start);
    while (!result.empty() && (result.back() == '\n' || result.back() == '\r'))
        result.remove_suffix(1);
    return result;
}

}  // namespace snell::support
