// A main() for the fuzz harness when libFuzzer is not available (gcc builds): replays every
// file of the corpus, then runs a fixed-seed mutation loop over it, so the test suite exercises
// the harness's invariants deterministically on every build.
//
//   fuzz_lang_smoke [CORPUS_DIR] [ITERATIONS]

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <random>
#include <string>
#include <vector>

extern "C" int LLVMFuzzerInitialize(int* argc, char*** argv);
extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

namespace {

// Fragments worth splicing in: they open and close constructs the parser treats specially.
const char* const kFragments[] = {
    "{",
    "}",
    "(",
    ")",
    "[",
    "]",
    "<",
    ">",
    ",",
    ";",
    "\"",
    "\\",
    "/*",
    "*/",
    "//",
    "\n",
    "#declare X = ",
    "#local ",
    "#if (1) ",
    "#else ",
    "#end ",
    "#while (0)",
    "#for (I, 0, 3)",
    "#switch (1) #case (1) ",
    "#range (0, 1)",
    "#macro M(A) ",
    "#include \"x\"",
    "# ",
    "sphere { ",
    "rgb ",
    "color ",
    "filter ",
    "<1,2,3>",
    "1e999",
    ".5",
    "array[2]",
    "x.y",
    "M(1,2)",
    "?",
    ":",
    "-",
    "!",
    "\x00",
    "\xff",
    "\xc3\xa9",
    "pigment { checker }",
};

void Run(const std::string& input) {
    LLVMFuzzerTestOneInput(reinterpret_cast<const std::uint8_t*>(input.data()), input.size());
}

// mt19937's output sequence is fixed by the standard; distributions are not, so this takes
// raw draws modulo n to stay identical across standard libraries.
struct Rng {
    std::mt19937 engine{20240607u};
    std::size_t Below(std::size_t n) { return n == 0 ? 0 : engine() % n; }
};

std::string Mutate(const std::vector<std::string>& corpus, Rng& rng) {
    std::string s = corpus[rng.Below(corpus.size())];
    int steps = 1 + static_cast<int>(rng.Below(6));
    for (int k = 0; k < steps; ++k) {
        std::size_t at = rng.Below(s.size() + 1);
        switch (rng.Below(7)) {
            case 0:  // flip a byte
                if (!s.empty())
                    s[std::min(at, s.size() - 1)] ^= static_cast<char>(1 + rng.Below(255));
                break;
            case 1:  // insert a random byte
                s.insert(at, 1, static_cast<char>(rng.Below(256)));
                break;
            case 2: {  // insert a fragment
                const char* f = kFragments[rng.Below(std::size(kFragments))];
                s.insert(at, f[0] ? std::string(f) : std::string(1, '\0'));
                break;
            }
            case 3: {  // erase a range
                std::size_t n = rng.Below(16);
                s.erase(at, n);
                break;
            }
            case 4: {  // splice a piece of another input
                const std::string& other = corpus[rng.Below(corpus.size())];
                std::size_t from = rng.Below(other.size() + 1);
                s.insert(at, other.substr(from, rng.Below(64)));
                break;
            }
            case 5: {  // repeat a piece many times (deep nesting, long chains)
                std::size_t n = 1 + rng.Below(8);
                std::string piece = s.substr(at, n);
                std::string repeated;
                std::size_t times = 1 + rng.Below(rng.Below(4) == 0 ? 300 : 20);
                for (std::size_t t = 0; t < times; ++t) repeated += piece;
                s.insert(at, repeated);
                break;
            }
            default:  // truncate
                s.resize(at);
                break;
        }
        if (s.size() > 2500) s.resize(2500);
    }
    return s;
}

}  // namespace

int main(int argc, char** argv) {
    // Absolute before the harness makes its scratch folder the current folder.
    std::filesystem::path dir =
        std::filesystem::absolute(argc > 1 ? argv[1] : SNELL_FUZZ_CORPUS_DIR);
    long iterations = argc > 2 ? std::strtol(argv[2], nullptr, 10) : 6000;
    LLVMFuzzerInitialize(&argc, &argv);

    std::vector<std::filesystem::path> files;
    std::error_code error;
    for (const auto& entry : std::filesystem::directory_iterator(dir, error))
        if (entry.is_regular_file()) files.push_back(entry.path());
    if (error || files.empty()) {
        std::fprintf(stderr, "fuzz_lang_smoke: no corpus files in %s\n", dir.c_str());
        return 2;
    }
    std::sort(files.begin(), files.end());  // directory order is not deterministic

    std::vector<std::string> corpus;
    for (const auto& path : files) {
        std::ifstream in(path, std::ios::binary);
        corpus.emplace_back(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
        Run(corpus.back());
    }
    Run("");

    Rng rng;
    for (long i = 0; i < iterations; ++i) Run(Mutate(corpus, rng));
    std::printf("fuzz_lang_smoke: %zu corpus files and %ld mutated inputs, no failure\n",
                corpus.size(), iterations);
    return 0;
}
