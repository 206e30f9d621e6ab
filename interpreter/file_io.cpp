// #fopen, #read, #write, #fclose: POV-Ray's text file I/O.
//
// Writes go to a temporary file next to the target, renamed over it at #fclose or when the
// evaluation ends without error: a failed or interrupted run never destroys an existing file.
// Writing is allowed only inside the current folder, the scene's folder tree and the folders
// given with --allow-write (POV-Ray's I/O restrictions have the same intent).
#include "interpreter/builder.h"
#include "interpreter/engine.h"
#include "interpreter/evaluator.h"

#include <fmt/format.h>

#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <unistd.h>

namespace snell::interp {

using grammar::Tok;
namespace fs = std::filesystem;

/// An open file: its whole text when reading (with the read position), or the temporary file
/// being written.
struct FileHandle {
    std::string name;  ///< as the scene wrote it
    std::string path;  ///< the file itself
    bool writing = false;
    std::string text;
    std::size_t pos = 0;
    std::string temp;  ///< writing: the temporary file
    std::FILE* out = nullptr;
    bool committed = false;

    ~FileHandle() {
        if (out) std::fclose(out);
        if (!temp.empty() && !committed) std::remove(temp.c_str());
    }
    /// Closes a written file and renames it over the target; false with errno on failure.
    bool Commit() {
        if (!writing || committed) return true;
        committed = true;
        bool ok = std::fflush(out) == 0;
        ok = std::fclose(out) == 0 && ok;
        out = nullptr;
        if (ok) ok = std::rename(temp.c_str(), path.c_str()) == 0;
        if (!ok) std::remove(temp.c_str());
        return ok;
    }
};

namespace {

std::string G(double v) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%g", v);
    return buf;
}

bool Inside(const fs::path& file, const fs::path& folder) {
    std::error_code ec;
    fs::path f = fs::weakly_canonical(file, ec);
    fs::path d = fs::weakly_canonical(folder, ec);
    auto [a, b] = std::mismatch(d.begin(), d.end(), f.begin(), f.end());
    return a == d.end() || (a != d.end() && a->empty());
}

grammar::Token TakeName(Engine& e, grammar::Parser& p, std::string_view what) {
    grammar::Token t = e.Take();
    if (t.kind != Tok::Ident) p.Unexpected(t, fmt::format("the file identifier {}", what));
    return t;
}

}  // namespace

void Interp::CommitFiles() {
    for (std::weak_ptr<FileHandle>& weak : openFiles) {
        std::shared_ptr<FileHandle> f = weak.lock();
        if (f && f->writing && !f->Commit())
            Error(support::SourceRange{},
                  fmt::format("cannot write '{}': {}", f->path, std::strerror(errno)));
    }
    openFiles.clear();
}

void Engine::FileIo(const grammar::Token& d) {
    switch (d.dir) {
        case grammar::Dir::Fopen: return Fopen(d);
        case grammar::Dir::Fclose: {
            grammar::Token name = TakeName(*this, parser, "after '#fclose'");
            const Value* v = BoundValue(name);
            if (!v) return;  // POV-Ray: closing a file already at its end (undefined) is fine
            if (!v->Is(ValueKind::File))
                in.Fail(name.range, fmt::format("'{}' is {}, not a file", name.text, Describe(*v)));
            auto f = std::static_pointer_cast<FileHandle>(v->PayloadPtr());
            if (f->writing && !f->Commit())
                in.Fail(name.range, fmt::format("cannot write '{}': {}", f->name, std::strerror(errno)));
            if (f->writing) {
                // A file written here may be included next (Parse_String): read it afresh.
                std::error_code ec;
                in.includeCache.erase(fs::weakly_canonical(f->path, ec).string());
            }
            in.symbols.Undef(in.symbols.Intern(name.text));
            return;
        }
        case grammar::Dir::Read: return Read(d);
        case grammar::Dir::Write: return Write(d);
        default: return;
    }
}

void Engine::Fopen(const grammar::Token& d) {
    grammar::Token name = TakeName(*this, parser, "after '#fopen'");
    std::string file;
    support::SourceRange at;
    {
        grammar::ExprPtr e = parser.ParseValue();
        at = e->range;
        Value v = in.Eval(*e);
        if (!v.Is(ValueKind::String))
            in.Fail(at, fmt::format("#fopen needs a file name string, not {}", Describe(v)));
        file = v.AsString();
    }
    grammar::Token mode = Take();
    if (mode.kind != Tok::Ident || (mode.text != "read" && mode.text != "write" && mode.text != "append"))
        parser.Unexpected(mode, "'read', 'write' or 'append'");
    auto h = std::make_shared<FileHandle>();
    h->name = file;
    std::error_code cwdError;
    fs::path scene = fs::absolute(fs::path(in.sources.Path(frames.front().file->file)), cwdError)
                         .parent_path();
    if (mode.text == "read") {
        // Searched as POV-Ray does: the current folder, the scene's folder, the -L folders.
        std::vector<fs::path> places{fs::path(file)};
        if (fs::path(file).is_relative()) {
            places.push_back(scene / file);
            for (const std::string& lib : in.options.libraryPaths) places.push_back(fs::path(lib) / file);
        }
        std::error_code ec;
        for (const fs::path& p : places)
            if (h->path.empty() && fs::is_regular_file(p, ec)) h->path = p.string();
        if (h->path.empty()) in.Fail(at, fmt::format("cannot find '{}' to read", file));
        std::ifstream stream(h->path, std::ios::binary);
        std::ostringstream text;
        text << stream.rdbuf();
        if (!stream) in.Fail(at, fmt::format("cannot read '{}'", file));
        h->text = text.str();
        in.CountBytes(h->text.size());
    } else {
        std::error_code ec;
        fs::path target = fs::absolute(fs::path(file), ec);
        bool allowed = Inside(target, fs::current_path(ec)) || Inside(target, scene);
        for (const std::string& dir : in.options.allowWrite) allowed = allowed || Inside(target, dir);
        if (!allowed) {
            support::Diagnostic diag{support::Severity::Error, at,
                                     fmt::format("writing '{}' is refused: it is outside the current "
                                                 "folder and the scene's folder",
                                                 file),
                                     {}};
            diag.Note({}, "allow a folder with --allow-write DIR");
            in.Fail(std::move(diag));
        }
        h->writing = true;
        h->path = target.string();
        h->temp = h->path + fmt::format(".snell-{}.tmp", static_cast<long>(::getpid()));
        if (mode.text == "append" && fs::exists(target, ec)) fs::copy_file(target, h->temp, fs::copy_options::overwrite_existing, ec);
        h->out = std::fopen(h->temp.c_str(), mode.text == "append" ? "ab" : "wb");
        if (!h->out) in.Fail(at, fmt::format("cannot open '{}' for writing: {}", file, std::strerror(errno)));
    }
    in.openFiles.push_back(h);
    in.symbols.Declare(in.symbols.Intern(name.text), Value::Block(ValueKind::File, std::move(h)));
}

namespace {

/// Reads one item of a #read file: a float, a vector `<a, b, ...>` or a string.
class FileScanner {
  public:
    explicit FileScanner(FileHandle& f) : f(f) {}
    void SkipSpace() {
        while (f.pos < f.text.size() && std::isspace(static_cast<unsigned char>(f.text[f.pos]))) ++f.pos;
    }
    bool AtEnd() {
        SkipSpace();
        return f.pos >= f.text.size();
    }
    /// Empty error = ok.
    std::string Item(Value& out) {
        SkipSpace();
        if (f.pos >= f.text.size()) return "past the end of the file";
        char c = f.text[f.pos];
        if (c == '"') {
            std::string s;
            for (++f.pos; f.pos < f.text.size() && f.text[f.pos] != '"'; ++f.pos) {
                char ch = f.text[f.pos];
                if (ch == '\\' && f.pos + 1 < f.text.size()) {
                    char n = f.text[++f.pos];
                    ch = n == 'n' ? '\n' : n == 't' ? '\t' : n;
                }
                s += ch;
            }
            if (f.pos >= f.text.size()) return "an unterminated string";
            ++f.pos;
            out = Value::String(std::move(s));
            return {};
        }
        if (c == '<') {
            ++f.pos;
            double comps[5];
            int n = 0;
            for (;;) {
                SkipSpace();
                if (f.pos < f.text.size() && f.text[f.pos] == '>') {
                    ++f.pos;
                    break;
                }
                if (n == 5) return "a vector with more than 5 components";
                if (!Number(comps[n++])) return "a vector component that is not a number";
                SkipSpace();
                if (f.pos < f.text.size() && f.text[f.pos] == ',') ++f.pos;
            }
            if (n < 2) return "a vector with fewer than 2 components";
            out = Value::Vector(comps, n);
            return {};
        }
        double v;
        if (!Number(v)) return fmt::format("'{}', which is not a number, vector or string", c);
        out = Value::Float(v);
        return {};
    }
    /// The ',' between items (optional before the end of the file).
    bool Separator() {
        SkipSpace();
        if (f.pos < f.text.size() && f.text[f.pos] == ',') {
            ++f.pos;
            return true;
        }
        return f.pos >= f.text.size();
    }

  private:
    bool Number(double& v) {
        const char* start = f.text.c_str() + f.pos;
        char* end = nullptr;
        v = std::strtod(start, &end);
        if (end == start || !std::isfinite(v)) return false;
        f.pos += static_cast<std::size_t>(end - start);
        return true;
    }
    FileHandle& f;
};

}  // namespace

void Engine::Read(const grammar::Token& d) {
    parser.Expect(Tok::LParen, "after '#read'");
    grammar::Token name = TakeName(*this, parser, "in '#read'");
    const Value* v = BoundValue(name);
    if (!v) in.Fail(name.range, fmt::format("'{}' is not an open file (or its end was reached)", name.text));
    if (!v->Is(ValueKind::File)) in.Fail(name.range, fmt::format("'{}' is {}, not a file", name.text, Describe(*v)));
    auto f = std::static_pointer_cast<FileHandle>(v->PayloadPtr());
    if (f->writing) in.Fail(name.range, fmt::format("'{}' is open for writing, not reading", name.text));
    std::vector<grammar::Token> targets;
    // POV-Ray's commas between the file and the names are optional.
    while (Peek().kind != Tok::RParen && Peek().kind != Tok::End) {
        if (Peek().kind == Tok::Comma) Take();
        grammar::Token t = Take();
        if (t.kind != Tok::Ident) parser.Unexpected(t, "a name to read into");
        targets.push_back(std::move(t));
    }
    parser.Expect(Tok::RParen, "to close '#read'");
    FileScanner scan(*f);
    for (const grammar::Token& t : targets) {
        Value item;
        std::string error = scan.Item(item);
        if (error.empty() && !scan.Separator()) error = "two items without a ',' between them";
        if (!error.empty()) {
            // As POV-Ray stops here, the file is done: `#while (defined(F))` loops end.
            in.symbols.Undef(in.symbols.Intern(name.text));
            in.Fail(t.range, fmt::format("#read of '{}' from '{}': {}", t.text, f->name, error));
        }
        in.symbols.Declare(in.symbols.Intern(t.text), std::move(item));
    }
    // At the end of the file the identifier becomes undefined (`#while (defined(F))`).
    if (scan.AtEnd()) in.symbols.Undef(in.symbols.Intern(name.text));
}

void Engine::Write(const grammar::Token& d) {
    parser.Expect(Tok::LParen, "after '#write'");
    grammar::Token name = TakeName(*this, parser, "in '#write'");
    const Value* v = BoundValue(name);
    if (!v || !v->Is(ValueKind::File))
        in.Fail(name.range, fmt::format("'{}' is not an open file", name.text));
    auto f = std::static_pointer_cast<FileHandle>(v->PayloadPtr());
    if (!f->writing) in.Fail(name.range, fmt::format("'{}' is open for reading, not writing", name.text));
    std::string text;
    // POV-Ray's commas between the file and the items are optional: `#write (F "a" X)`.
    while (Peek().kind != Tok::RParen && Peek().kind != Tok::End) {
        if (Peek().kind == Tok::Comma) Take();
        grammar::ExprPtr e = parser.ParseValue();
        Value item = in.Eval(*e);
        // POV-Ray's formats: strings as they are, numbers as %g, vectors as <a,b,c> and a space.
        if (item.Is(ValueKind::String)) {
            text += item.AsString();
        } else if (item.Is(ValueKind::Float)) {
            text += G(item.AsFloat());
        } else if (item.Is(ValueKind::Vector) || item.Is(ValueKind::Colour)) {
            text += "<";
            for (int i = 0; i < item.Dims(); ++i)
                text += (i ? "," : "") + G(item.Num(i));
            text += "> ";
        } else {
            in.Fail(e->range, fmt::format("#write writes strings, floats and vectors, not {}",
                                          Describe(item)));
        }
    }
    parser.Expect(Tok::RParen, "to close '#write'");
    in.CountBytes(text.size());
    if (std::fwrite(text.data(), 1, text.size(), f->out) != text.size())
        in.Fail(d.range, fmt::format("cannot write '{}': {}", f->name, std::strerror(errno)));
}

}  // namespace snell::interp
