#include "grammar_test_util.h"

#include <gtest/gtest.h>

namespace snell::grammar::testing {

Parsed::Parsed(std::string text, const ParseLimits& limits) {
    id = sources.AddBuffer("t.pov", std::move(text));
    file = Parse(sources, id, diags, limits);
}

std::string Parsed::Dump() const { return DumpAst(*file, sources); }

std::vector<std::string> Parsed::Messages() const {
    std::vector<std::string> out;
    for (const support::Diagnostic& d : diags.All()) {
        std::string text = diags.Format(d);
        text = text.substr(0, text.find('\n'));
        if (text.rfind("t.pov:", 0) == 0) text = text.substr(6);
        out.push_back(text);
    }
    return out;
}

std::string Parsed::FullText() const {
    std::string out;
    for (const support::Diagnostic& d : diags.All()) out += diags.Format(d);
    return out;
}

std::string DumpClean(const std::string& text) {
    Parsed p(text);
    EXPECT_EQ(p.FullText(), "") << "while parsing: " << text;
    return p.Dump();
}

}  // namespace snell::grammar::testing
