// DumpAst (indented text, one node per line, used by golden tests: keep it stable) and
// DumpAstJson. Both recurse over the tree, which the parser keeps at most
// ParseLimits::maxDepth deep.

#include "grammar/parser.h"

#include <algorithm>
#include <charconv>
#include <string>

namespace snell::grammar {

namespace {

const char* UnarySpelling(UnaryOp op) {
    switch (op) {
        case UnaryOp::Negate:
            return "-";
        case UnaryOp::Plus:
            return "+";
        case UnaryOp::Not:
            return "!";
    }
    return "?";
}

const char* BinarySpelling(BinaryOp op) {
    switch (op) {
        case BinaryOp::Add:
            return "+";
        case BinaryOp::Sub:
            return "-";
        case BinaryOp::Mul:
            return "*";
        case BinaryOp::Div:
            return "/";
        case BinaryOp::Less:
            return "<";
        case BinaryOp::LessEqual:
            return "<=";
        case BinaryOp::Greater:
            return ">";
        case BinaryOp::GreaterEqual:
            return ">=";
        case BinaryOp::Equal:
            return "=";
        case BinaryOp::NotEqual:
            return "!=";
        case BinaryOp::And:
            return "&";
        case BinaryOp::Or:
            return "|";
    }
    return "?";
}

const char* ColourPartName(ColourPart part) {
    switch (part) {
        case ColourPart::Base:
            return "Base";
        case ColourPart::Rgb:
            return "Rgb";
        case ColourPart::Rgbf:
            return "Rgbf";
        case ColourPart::Rgbt:
            return "Rgbt";
        case ColourPart::Rgbft:
            return "Rgbft";
        case ColourPart::Red:
            return "Red";
        case ColourPart::Green:
            return "Green";
        case ColourPart::Blue:
            return "Blue";
        case ColourPart::Filter:
            return "Filter";
        case ColourPart::Transmit:
            return "Transmit";
    }
    return "?";
}

const char* ExprKindName(Expr::Kind kind) {
    switch (kind) {
        case Expr::Kind::Number:
            return "Number";
        case Expr::Kind::String:
            return "String";
        case Expr::Kind::Ident:
            return "Ident";
        case Expr::Kind::Vector:
            return "Vector";
        case Expr::Kind::Unary:
            return "Unary";
        case Expr::Kind::Binary:
            return "Binary";
        case Expr::Kind::Ternary:
            return "Ternary";
        case Expr::Kind::Call:
            return "Call";
        case Expr::Kind::Member:
            return "Member";
        case Expr::Kind::Colour:
            return "Colour";
        case Expr::Kind::Block:
            return "Block";
        case Expr::Kind::Index:
            return "Index";
        case Expr::Kind::Entry:
            return "Entry";
        case Expr::Kind::Array:
            return "Array";
        case Expr::Kind::List:
            return "List";
    }
    return "?";
}

const char* ItemKindName(const Item& item) {
    switch (item.kind) {
        case Item::Kind::Keyword:
            return "Keyword";
        case Item::Kind::Expr:
            return "Expr";
        case Item::Kind::Declare:
            return item.isLocal ? "Local" : "Declare";
        case Item::Kind::Undef:
            return "Undef";
        case Item::Kind::If:
            return "If";
        case Item::Kind::Ifdef:
            return "Ifdef";
        case Item::Kind::Ifndef:
            return "Ifndef";
        case Item::Kind::While:
            return "While";
        case Item::Kind::For:
            return "For";
        case Item::Kind::Switch:
            return "Switch";
        case Item::Kind::Break:
            return "Break";
        case Item::Kind::Macro:
            return "Macro";
        case Item::Kind::Include:
            return "Include";
        case Item::Kind::Version:
            return "Version";
        case Item::Kind::Debug:
            return "Debug";
        case Item::Kind::Warning:
            return "Warning";
        case Item::Kind::Error:
            return "Error";
        case Item::Kind::Default:
            return "Default";
    }
    return "?";
}

const char* BranchKindName(Branch::Kind kind) {
    switch (kind) {
        case Branch::Kind::If:
            return "If";
        case Branch::Kind::Case:
            return "Case";
        case Branch::Kind::Range:
            return "Range";
        case Branch::Kind::Else:
            return "Else";
    }
    return "?";
}

std::string FormatNumber(double value) {
    char buffer[64];
    auto [end, error] = std::to_chars(buffer, buffer + sizeof buffer, value);
    return error == std::errc() ? std::string(buffer, end) : std::string("?");
}

// Escapes for both outputs: JSON string rules, which are also readable in the text dump.
std::string Quote(std::string_view text) {
    std::string out = "\"";
    for (char c : text) {
        unsigned char u = static_cast<unsigned char>(c);
        switch (c) {
            case '"':
                out += "\\\"";
                break;
            case '\\':
                out += "\\\\";
                break;
            case '\n':
                out += "\\n";
                break;
            case '\t':
                out += "\\t";
                break;
            case '\r':
                out += "\\r";
                break;
            default:
                if (u < 0x20 || u == 0x7F) {
                    static constexpr char kHex[] = "0123456789abcdef";
                    out += "\\u00";
                    out += kHex[u >> 4];
                    out += kHex[u & 0xF];
                } else {
                    out += c;
                }
        }
    }
    return out + "\"";
}

// SourceManager::Position counts the column from the start of the line, which makes a dump of a
// long one-line file quadratic. Printers visit offsets mostly in increasing order, so this
// continues from the previous answer when it can.
class PositionCache {
  public:
    explicit PositionCache(const support::SourceManager& sources) : sources(sources) {}

    support::LineColumn Get(support::SourceRange range) {
        std::string_view text = sources.Text(range.file);
        std::uint32_t offset =
            std::min<std::uint32_t>(range.begin, static_cast<std::uint32_t>(text.size()));
        if (range.file == file && offset >= lastOffset && offset - lastOffset < 4096) {
            support::LineColumn pos = last;
            bool sameLine = true;
            for (std::uint32_t i = lastOffset; i < offset && sameLine; ++i) {
                if (text[i] == '\n') sameLine = false;
                if ((static_cast<unsigned char>(text[i]) & 0xC0) != 0x80) ++pos.column;
            }
            if (sameLine) return Remember(range.file, offset, pos);
        }
        return Remember(range.file, offset, sources.Position(range.file, offset));
    }

  private:
    support::LineColumn Remember(support::FileId f, std::uint32_t offset, support::LineColumn pos) {
        file = f;
        lastOffset = offset;
        last = pos;
        return pos;
    }

    const support::SourceManager& sources;
    support::FileId file = 0;
    std::uint32_t lastOffset = 0;
    support::LineColumn last;
};

class TextPrinter {
  public:
    TextPrinter(const support::SourceManager& sources, std::string& out)
        : positions(sources), out(out) {}

    void Items(const Body& body, int indent) {
        for (const Item& item : body) PrintItem(item, indent);
    }

  private:
    void Line(int indent, support::SourceRange range, const std::string& text) {
        out.append(static_cast<std::size_t>(indent) * 2, ' ');
        if (range.IsValid()) {
            support::LineColumn pos = positions.Get(range);
            out += std::to_string(pos.line) + ":" + std::to_string(pos.column) + " ";
        }
        out += text;
        out += '\n';
    }

    void Label(int indent, const char* label) {
        out.append(static_cast<std::size_t>(indent) * 2, ' ');
        out += label;
        out += ":\n";
    }

    void PrintExpr(const Expr& e, int indent) {
        std::string head = ExprKindName(e.kind);
        switch (e.kind) {
            case Expr::Kind::Number:
                head += " " + FormatNumber(e.number);
                break;
            case Expr::Kind::String:
                head += " " + Quote(e.text);
                break;
            case Expr::Kind::Ident:
            case Expr::Kind::Call:
            case Expr::Kind::Block:
                head += " " + e.text;
                break;
            case Expr::Kind::Member:
                head += " ." + e.text;
                break;
            case Expr::Kind::Unary:
                head += std::string(" ") + UnarySpelling(e.unaryOp);
                break;
            case Expr::Kind::Binary:
                head += std::string(" ") + BinarySpelling(e.binaryOp);
                break;
            default:
                break;
        }
        Line(indent, e.range, head);
        for (const ExprPtr& arg : e.args) PrintExpr(*arg, indent + 1);
        for (const ColourItem& c : e.colour) {
            Line(indent + 1, c.range, ColourPartName(c.part));
            if (c.value) PrintExpr(*c.value, indent + 2);
        }
        if (e.kind == Expr::Kind::Array && !e.body.empty()) {
            Label(indent + 1, "init");
            Items(e.body, indent + 2);
        } else {
            Items(e.body, indent + 1);
        }
    }

    void PrintItem(const Item& item, int indent) {
        if (item.kind == Item::Kind::Expr) {
            if (item.expr) PrintExpr(*item.expr, indent);
            return;
        }
        std::string head = ItemKindName(item);
        if (!item.name.empty()) head += " " + item.name;
        if (item.kind == Item::Kind::Macro) {
            head += "(";
            for (std::size_t i = 0; i < item.params.size(); ++i)
                head += (i ? ", " : "") + item.params[i].name;
            head += ")";
        }
        Line(indent, item.range, head);
        if (item.kind == Item::Kind::Declare && !item.exprs.empty()) {
            Label(indent + 1, "index");
            for (const ExprPtr& e : item.exprs) PrintExpr(*e, indent + 2);
        } else {
            for (const ExprPtr& e : item.exprs) PrintExpr(*e, indent + 1);
        }
        if (item.expr) PrintExpr(*item.expr, indent + 1);
        for (const Branch& b : item.branches) {
            Line(indent + 1, b.range, std::string("Branch ") + BranchKindName(b.kind));
            for (const ExprPtr& e : b.exprs) PrintExpr(*e, indent + 2);
            Label(indent + 2, "body");
            Items(b.body, indent + 3);
        }
        bool hasBody = item.kind == Item::Kind::Ifdef || item.kind == Item::Kind::Ifndef ||
                       item.kind == Item::Kind::While || item.kind == Item::Kind::For ||
                       item.kind == Item::Kind::Macro || item.kind == Item::Kind::Default;
        if (hasBody) {
            Label(indent + 1, "body");
            Items(item.body, indent + 2);
        }
        if (item.hasElse) {
            Label(indent + 1, "else");
            Items(item.elseBody, indent + 2);
        }
    }

    PositionCache positions;
    std::string& out;
};

class JsonPrinter {
  public:
    JsonPrinter(const support::SourceManager& sources, std::string& out)
        : positions(sources), out(out) {}

    void Items(const Body& body) {
        out += '[';
        for (std::size_t i = 0; i < body.size(); ++i) {
            if (i) out += ',';
            PrintItem(body[i]);
        }
        out += ']';
    }

  private:
    void Open(const char* node, support::SourceRange range) {
        out += "{\"node\":";
        out += Quote(node);
        Range("", range);
    }

    // Writes ,"<prefix>line":..,"<prefix>col":..,"<prefix>begin":..,"<prefix>end":..
    void Range(const char* prefix, support::SourceRange range) {
        support::LineColumn pos = positions.Get(range);
        const std::pair<const char*, std::uint32_t> fields[] = {
            {"line", pos.line}, {"col", pos.column}, {"begin", range.begin}, {"end", range.end}};
        for (const auto& [name, value] : fields) {
            out += ",\"";
            out += prefix;
            out += name;
            out += "\":";
            out += std::to_string(value);
        }
    }

    void Key(const char* key) {
        out += ",\"";
        out += key;
        out += "\":";
    }

    void Exprs(const char* key, const std::vector<ExprPtr>& list) {
        Key(key);
        out += '[';
        for (std::size_t i = 0; i < list.size(); ++i) {
            if (i) out += ',';
            PrintExpr(*list[i]);
        }
        out += ']';
    }

    void PrintExpr(const Expr& e) {
        Open(ExprKindName(e.kind), e.range);
        switch (e.kind) {
            case Expr::Kind::Number:
                Key("value");
                out += FormatNumber(e.number);
                break;
            case Expr::Kind::Unary:
                Key("op");
                out += Quote(UnarySpelling(e.unaryOp));
                break;
            case Expr::Kind::Binary:
                Key("op");
                out += Quote(BinarySpelling(e.binaryOp));
                break;
            case Expr::Kind::Call:
            case Expr::Kind::Block:
                Key("name");
                out += Quote(e.text);
                Range("name_", e.nameRange);
                break;
            case Expr::Kind::String:
            case Expr::Kind::Ident:
            case Expr::Kind::Member:
                Key(e.kind == Expr::Kind::Member ? "member" : "text");
                out += Quote(e.text);
                break;
            default:
                break;
        }
        if (!e.args.empty()) Exprs("args", e.args);
        if (e.kind == Expr::Kind::Colour) {
            Key("parts");
            out += '[';
            for (std::size_t i = 0; i < e.colour.size(); ++i) {
                const ColourItem& c = e.colour[i];
                if (i) out += ',';
                Open(ColourPartName(c.part), c.range);
                if (c.value) {
                    Key("value");
                    PrintExpr(*c.value);
                }
                out += '}';
            }
            out += ']';
        }
        if (!e.body.empty()) {
            Key("body");
            Items(e.body);
        }
        out += '}';
    }

    void PrintItem(const Item& item) {
        if (item.kind == Item::Kind::Expr && item.expr) {
            PrintExpr(*item.expr);
            return;
        }
        Open(ItemKindName(item), item.range);
        if (!item.name.empty()) {
            Key("name");
            out += Quote(item.name);
            Range("name_", item.nameRange);
        }
        if (item.kind == Item::Kind::Macro) {
            Key("params");
            out += '[';
            for (std::size_t i = 0; i < item.params.size(); ++i) {
                if (i) out += ',';
                out += Quote(item.params[i].name);
            }
            out += ']';
        }
        if (!item.exprs.empty()) Exprs("exprs", item.exprs);
        if (item.expr) {
            Key("expr");
            PrintExpr(*item.expr);
        }
        if (!item.branches.empty()) {
            Key("branches");
            out += '[';
            for (std::size_t i = 0; i < item.branches.size(); ++i) {
                const Branch& b = item.branches[i];
                if (i) out += ',';
                Open("Branch", b.range);
                Key("kind");
                out += Quote(BranchKindName(b.kind));
                Exprs("exprs", b.exprs);
                Key("body");
                Items(b.body);
                out += '}';
            }
            out += ']';
        }
        if (!item.body.empty()) {
            Key("body");
            Items(item.body);
        }
        if (item.hasElse) {
            Key("else");
            Items(item.elseBody);
        }
        out += '}';
    }

    PositionCache positions;
    std::string& out;
};

}  // namespace

std::string DumpAst(const File& file, const support::SourceManager& sources) {
    std::string out;
    TextPrinter(sources, out).Items(file.items, 0);
    return out;
}

std::string DumpAstJson(const File& file, const support::SourceManager& sources) {
    std::string out = "{\"items\":";
    JsonPrinter(sources, out).Items(file.items);
    out += "}\n";
    return out;
}

}  // namespace snell::grammar
