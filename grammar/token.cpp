#include "grammar/token.h"

#include "grammar/lexer.h"

namespace snell::grammar {

std::shared_ptr<const TokenFile> LexFile(const support::SourceManager& sources,
                                         support::FileId file, support::Diagnostics& diags,
                                         const ParseLimits& limits) {
    auto out = std::make_shared<TokenFile>();
    out->file = file;
    std::size_t errorsBefore = diags.ErrorCount();
    Lexer lexer(sources, file, diags, limits, out->strings);
    for (;;) {
        out->tokens.push_back(lexer.Next());
        if (out->tokens.back().kind == Tok::End) break;
    }
    out->ok = diags.ErrorCount() == errorsBefore;
    out->endedByError = lexer.EndedByError();
    return out;
}

std::string TokenName(Tok kind) {
    switch (kind) {
        case Tok::End: return "end of file";
        case Tok::Number: return "a number";
        case Tok::String: return "a string";
        case Tok::Ident: return "an identifier";
        case Tok::Keyword: return "a keyword";
        case Tok::Array: return "'array'";
        case Tok::Color: return "'color'";
        case Tok::Rgb: return "'rgb'";
        case Tok::Rgbf: return "'rgbf'";
        case Tok::Rgbt: return "'rgbt'";
        case Tok::Rgbft: return "'rgbft'";
        case Tok::Red: return "'red'";
        case Tok::Green: return "'green'";
        case Tok::Blue: return "'blue'";
        case Tok::Filter: return "'filter'";
        case Tok::Transmit: return "'transmit'";
        case Tok::Directive: return "a directive";
        case Tok::LBrace: return "'{'";
        case Tok::RBrace: return "'}'";
        case Tok::LParen: return "'('";
        case Tok::RParen: return "')'";
        case Tok::LBracket: return "'['";
        case Tok::RBracket: return "']'";
        case Tok::Lt: return "'<'";
        case Tok::Gt: return "'>'";
        case Tok::Comma: return "','";
        case Tok::Semi: return "';'";
        case Tok::Dot: return "'.'";
        case Tok::Question: return "'?'";
        case Tok::Colon: return "':'";
        case Tok::Plus: return "'+'";
        case Tok::Minus: return "'-'";
        case Tok::Star: return "'*'";
        case Tok::Slash: return "'/'";
        case Tok::Eq: return "'='";
        case Tok::Ne: return "'!='";
        case Tok::Le: return "'<='";
        case Tok::Ge: return "'>='";
        case Tok::Not: return "'!'";
        case Tok::And: return "'&'";
        case Tok::Or: return "'|'";
    }
    return "a token";
}

std::string DirectiveName(Dir dir) {
    switch (dir) {
        case Dir::None: return "a directive";
        case Dir::Declare: return "'#declare'";
        case Dir::Local: return "'#local'";
        case Dir::Undef: return "'#undef'";
        case Dir::If: return "'#if'";
        case Dir::Elseif: return "'#elseif'";
        case Dir::Else: return "'#else'";
        case Dir::Ifdef: return "'#ifdef'";
        case Dir::Ifndef: return "'#ifndef'";
        case Dir::While: return "'#while'";
        case Dir::For: return "'#for'";
        case Dir::Switch: return "'#switch'";
        case Dir::Case: return "'#case'";
        case Dir::Range: return "'#range'";
        case Dir::Break: return "'#break'";
        case Dir::Macro: return "'#macro'";
        case Dir::Include: return "'#include'";
        case Dir::Version: return "'#version'";
        case Dir::Debug: return "'#debug'";
        case Dir::Warning: return "'#warning'";
        case Dir::Error: return "'#error'";
        case Dir::End: return "'#end'";
        case Dir::Default: return "'#default'";
        case Dir::Fopen: return "'#fopen'";
        case Dir::Fclose: return "'#fclose'";
        case Dir::Read: return "'#read'";
        case Dir::Write: return "'#write'";
    }
    return "a directive";
}

bool OpensDirectiveBlock(Dir dir) {
    return dir == Dir::If || dir == Dir::Ifdef || dir == Dir::Ifndef || dir == Dir::While ||
           dir == Dir::For || dir == Dir::Switch || dir == Dir::Macro;
}

}  // namespace snell::grammar
