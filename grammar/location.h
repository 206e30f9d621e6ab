#pragma once

#include <cstdint>

namespace snell::grammar {

/// The parser's location type (bison `api.location.type`): byte offsets only. The file id is
/// the same for a whole parse, so ParseContext::Range() adds it when a node is built. The
/// member names `begin`/`end` are what bison's default YYLLOC_DEFAULT expects.
struct Location {
    std::uint32_t begin = 0;
    std::uint32_t end = 0;
};

}  // namespace snell::grammar
