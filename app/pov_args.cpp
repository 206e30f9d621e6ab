#include "app/pov_args.h"

#include <algorithm>
#include <cctype>
#include <fstream>

namespace snell::app {

namespace {

std::string Lower(std::string s) {
    for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return s;
}

bool EndsWith(const std::string& s, const std::string& suffix) {
    return s.size() >= suffix.size() &&
           Lower(s.substr(s.size() - suffix.size())) == Lower(suffix);
}

bool IsTrue(const std::string& v) {
    std::string l = Lower(v);
    return l == "on" || l == "true" || l == "yes" || l == "1";
}

class Translator {
public:
    Translator(std::vector<std::string>& out, std::string& error, std::vector<std::string>& notes)
        : out(out), error(error), notes(notes) {}

    bool Argument(const std::string& arg, int iniDepth);

private:
    void Emit(std::initializer_list<std::string> items) {
        out.insert(out.end(), items.begin(), items.end());
    }
    bool Switch(bool on, std::string body, const std::string& original);
    bool KeyValue(const std::string& key, const std::string& value, const std::string& original);
    bool Ini(const std::string& path, int iniDepth);

    std::vector<std::string>& out;
    std::string& error;
    std::vector<std::string>& notes;
};

bool Translator::Argument(const std::string& arg, int iniDepth) {
    if (arg.size() >= 2 && arg[0] == '-' && arg[1] == '-') {
        out.push_back(arg);  // snell's own long option
        return true;
    }
    if (!arg.empty() && (arg[0] == '+' || arg[0] == '-') && arg.size() > 1 &&
        std::isalpha(static_cast<unsigned char>(arg[1])))
        return Switch(arg[0] == '+', arg.substr(1), arg);
    auto eq = arg.find('=');
    if (eq != std::string::npos && eq > 0) return KeyValue(arg.substr(0, eq), arg.substr(eq + 1), arg);
    std::string file = arg, section;
    if (auto br = arg.find('['); br != std::string::npos && EndsWith(arg, "]")) {
        file = arg.substr(0, br);
        section = arg.substr(br + 1, arg.size() - br - 2);
    }
    if (EndsWith(file, ".ini")) return Ini(arg, iniDepth);
    out.push_back(arg);  // the scene file
    return true;
}

bool Translator::Switch(bool on, std::string body, const std::string& original) {
    std::string upper = body;
    for (char& c : upper) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
    auto value = [&](std::size_t prefix) { return body.substr(prefix); };
    auto starts = [&](const char* p) { return upper.rfind(p, 0) == 0; };

    // Longest prefixes first: +AM before +A, +WT before +W, +SR before ...
    if (starts("AM")) return Emit({"--aa-method", value(2)}), true;
    if (starts("WT")) return Emit({"--threads", value(2)}), true;
    if (starts("SR")) return Emit({"--start-row", value(2)}), true;
    if (starts("ER")) return Emit({"--end-row", value(2)}), true;
    if (starts("SC")) return Emit({"--start-col", value(2)}), true;
    if (starts("EC")) return Emit({"--end-col", value(2)}), true;
    if (starts("FN")) {
        Emit({"--format", "png"});
        if (body.size() > 2) Emit({"--bits", value(2)});
        return true;
    }
    if (starts("FE")) return Emit({"--format", "exr"}), true;
    if (starts("FP")) return Emit({"--format", "ppm"}), true;
    if (starts("FT")) return Emit({"--format", "tiff"}), true;
    if (starts("A")) {
        if (!on) return Emit({"--aa", "off"}), true;
        std::string thr = value(1);
        return Emit({"--aa", thr.empty() ? "adaptive" : "adaptive=" + thr}), true;
    }
    if (starts("J")) {
        if (!on) return Emit({"--jitter", "0"}), true;
        std::string amount = value(1);
        return Emit({"--jitter", amount.empty() ? "1" : amount}), true;
    }
    if (starts("W")) return Emit({"-w", value(1)}), true;
    if (starts("H")) return Emit({"-h", value(1)}), true;
    if (starts("R")) return Emit({"--aa-depth", value(1)}), true;
    if (starts("O")) return Emit({"-o", value(1)}), true;
    if (starts("I")) return out.push_back(value(1)), true;
    if (starts("L")) return Emit({"-L", value(1)}), true;
    if (starts("K")) {
        if (upper.size() > 1 && std::isdigit(static_cast<unsigned char>(upper[1])))
            return Emit({"--clock", value(1)}), true;
    }
    // Display, verbosity, pause, quality, gamma and similar switches change nothing here.
    static const char* kIgnored[] = {"D", "V", "P", "Q", "GA", "GD", "GF", "GR", "GS", "GW",
                                     "X", "UA", "UV", "UL", "B", "C", "F"};
    for (const char* p : kIgnored) {
        if (starts(p)) {
            notes.push_back("ignored POV-Ray option '" + original + "'");
            return true;
        }
    }
    error = "unknown POV-Ray option '" + original + "'";
    return false;
}

bool Translator::KeyValue(const std::string& rawKey, const std::string& value,
                          const std::string& original) {
    std::string key = Lower(rawKey);
    if (key == "declare") return Emit({"--declare", value}), true;
    if (key == "width") return Emit({"-w", value}), true;
    if (key == "height") return Emit({"-h", value}), true;
    if (key == "input_file_name") return out.push_back(value), true;
    if (key == "output_file_name") return Emit({"-o", value}), true;
    if (key == "library_path") return Emit({"-L", value}), true;
    if (key == "work_threads") return Emit({"--threads", value}), true;
    if (key == "antialias") return Emit({"--aa", IsTrue(value) ? "adaptive" : "off"}), true;
    if (key == "antialias_threshold") return Emit({"--aa", "adaptive=" + value}), true;
    if (key == "antialias_depth") return Emit({"--aa-depth", value}), true;
    if (key == "sampling_method") return Emit({"--aa-method", value}), true;
    if (key == "jitter") return Emit({"--jitter", IsTrue(value) ? "1" : "0"}), true;
    if (key == "jitter_amount") return Emit({"--jitter", value}), true;
    if (key == "clock") return Emit({"--clock", value}), true;
    if (key == "start_row") return Emit({"--start-row", value}), true;
    if (key == "end_row") return Emit({"--end-row", value}), true;
    if (key == "start_column") return Emit({"--start-col", value}), true;
    if (key == "end_column") return Emit({"--end-col", value}), true;
    if (key == "bits_per_color") return Emit({"--bits", value}), true;
    if (key == "output_file_type") {
        std::string t = Lower(value);
        if (t == "n") return Emit({"--format", "png"}), true;
        if (t == "e") return Emit({"--format", "exr"}), true;
        if (t == "p") return Emit({"--format", "ppm"}), true;
        if (t == "t") return Emit({"--format", "tiff"}), true;
    }
    notes.push_back("ignored POV-Ray option '" + original + "'");
    return true;
}

bool Translator::Ini(const std::string& spec, int iniDepth) {
    if (iniDepth > 8) {
        error = "too deeply nested .ini files at '" + spec + "'";
        return false;
    }
    std::string path = spec, wanted;
    if (auto br = spec.find('['); br != std::string::npos) {
        path = spec.substr(0, br);
        wanted = Lower(spec.substr(br + 1, spec.size() - br - 2));
    }
    std::ifstream in(path);
    if (!in) {
        error = "cannot open .ini file '" + path + "'";
        return false;
    }
    // POV-Ray reads the options before the first [Section], plus the section asked for.
    std::string line, section;
    while (std::getline(in, line)) {
        if (auto c = line.find(';'); c != std::string::npos) line.erase(c);
        line.erase(0, line.find_first_not_of(" \t\r"));
        line.erase(line.find_last_not_of(" \t\r") + 1);
        if (line.empty()) continue;
        if (line.front() == '[') {
            section = Lower(line.substr(1, line.find(']') - 1));
            continue;
        }
        if (!section.empty() && section != wanted) continue;
        auto eq = line.find('=');
        if (eq != std::string::npos) {
            std::string key = line.substr(0, eq), value = line.substr(eq + 1);
            key.erase(key.find_last_not_of(" \t") + 1);
            value.erase(0, value.find_first_not_of(" \t"));
            if (!KeyValue(key, value, line)) return false;
        } else if (!Argument(line, iniDepth + 1)) {
            return false;
        }
    }
    return true;
}

}  // namespace

bool LooksLikePovCommandLine(const std::vector<std::string>& args,
                             const std::vector<std::string>& subcommands) {
    if (args.empty()) return false;
    const std::string& first = args.front();
    if (std::find(subcommands.begin(), subcommands.end(), first) != subcommands.end())
        return false;
    if (first.rfind("--", 0) == 0 || first == "-h") return false;
    return true;
}

bool TranslatePovArguments(const std::vector<std::string>& in, std::vector<std::string>& out,
                           std::string& error, std::vector<std::string>& notes) {
    Translator t(out, error, notes);
    for (const std::string& arg : in)
        if (!t.Argument(arg, 0)) return false;
    return true;
}

}  // namespace snell::app
