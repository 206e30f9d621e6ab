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

/// `text` without one pair of matching surrounding quotes (POV-Ray accepts "..." and '...').
std::string Unquote(const std::string& text) {
    if (text.size() >= 2 && (text.front() == '"' || text.front() == '\'') &&
        text.back() == text.front())
        return text.substr(1, text.size() - 2);
    return text;
}

/// A line of switches split at blanks; quoted parts (+I"my file.pov") stay in one piece.
std::vector<std::string> SplitSwitches(const std::string& line) {
    std::vector<std::string> words;
    std::string word;
    char quote = 0;
    for (char c : line) {
        if (quote) {
            word += c;
            if (c == quote) quote = 0;
        } else if (c == '"' || c == '\'') {
            word += c;
            quote = c;
        } else if (c == ' ' || c == '\t') {
            if (!word.empty()) words.push_back(word);
            word.clear();
        } else {
            word += c;
        }
    }
    if (!word.empty()) words.push_back(word);
    return words;
}

/// POV-Ray INI keys (and Key=Value command-line options) that change nothing in snell: they
/// are accepted with a note. Any other key that snell does not translate is unknown: a
/// warning naming it (POV-Ray stops there; a misspelt key should not stop a render).
bool IsIgnoredPovKey(const std::string& key) {
    static const char* kKeys[] = {
        "all_console", "all_file", "antialias_gamma", "append_file", "bounding",
        "bounding_method", "bounding_threshold", "buffer_output", "buffer_size",
        "clockless_animation", "continue_trace", "create_continue_trace_log", "create_ini",
        "debug_console", "debug_file", "display", "display_gamma", "dither", "dither_method",
        "draw_vistas", "fatal_console", "fatal_error_command", "fatal_error_return", "fatal_file",
        "field_render", "file_gamma", "grayscale_output", "histogram_grid_size",
        "histogram_name", "histogram_type", "include_header", "light_buffer", "odd_field",
        "output_alpha", "output_to_file", "palette", "pause_when_done", "post_frame_command",
        "post_frame_return", "post_scene_command", "post_scene_return", "pre_frame_command",
        "pre_frame_return", "pre_scene_command", "pre_scene_return", "preview_end_size",
        "preview_start_size", "quality", "radiosity_file_name", "radiosity_from_file",
        "radiosity_to_file", "radiosity_vain_pretrace", "real_time_raytracing", "remove_bounds",
        "render_block_size", "render_block_step", "render_console", "render_file",
        "render_pattern", "split_unions", "statistic_console", "statistic_file", "test_abort",
        "test_abort_count", "user_abort_command", "user_abort_return", "verbose", "version",
        "video_mode", "vista_buffer", "warning_console", "warning_file", "warning_level"};
    for (const char* k : kKeys)
        if (key == k) return true;
    return false;
}

class Translator {
public:
    Translator(std::vector<std::string>& out, std::string& error, std::vector<std::string>& notes)
        : out(out), error(error), notes(notes) {}

    bool Argument(const std::string& arg, int iniDepth);
    bool Ini(const std::string& spec, int iniDepth);

private:
    void Emit(std::initializer_list<std::string> items) {
        out.insert(out.end(), items.begin(), items.end());
    }
    bool Switch(bool on, std::string body, const std::string& original);
    bool KeyValue(const std::string& key, const std::string& value, const std::string& original);
    bool IniLine(const std::string& line, int iniDepth);

    std::vector<std::string>& out;
    std::string& error;
    std::vector<std::string>& notes;
    std::string where;  ///< "file.ini:12: " while reading an .ini line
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
    if (eq != std::string::npos && eq > 0)
        return KeyValue(arg.substr(0, eq), Unquote(arg.substr(eq + 1)), arg);
    std::string file = arg, section;
    if (auto br = arg.find('['); br != std::string::npos && EndsWith(arg, "]")) {
        file = arg.substr(0, br);
        section = arg.substr(br + 1, arg.size() - br - 2);
    }
    if (EndsWith(file, ".ini")) return Ini(arg, iniDepth);
    out.push_back(Unquote(arg));  // the scene file
    return true;
}

bool Translator::Switch(bool on, std::string body, const std::string& original) {
    std::string upper = body;
    for (char& c : upper) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
    auto value = [&](std::size_t prefix) { return Unquote(body.substr(prefix)); };
    auto starts = [&](const char* p) { return upper.rfind(p, 0) == 0; };

    // Longest prefixes first: +AM before +A, +WT before +W, +SR before ...
    if (starts("AM")) return Emit({"--aa-method", value(2)}), true;
    if (starts("WT")) return Emit({"--threads", value(2)}), true;
    if (starts("SR")) return Emit({"--start-row", value(2)}), true;
    if (starts("ER")) return Emit({"--end-row", value(2)}), true;
    if (starts("SC")) return Emit({"--start-col", value(2)}), true;
    if (starts("EC")) return Emit({"--end-col", value(2)}), true;
    // The animation loop: +KFI +KFF +KI +KF +KC, +SF +EF +STP; +Kn.n is the clock.
    if (starts("KFI")) return Emit({"--initial-frame", value(3)}), true;
    if (starts("KFF")) return Emit({"--final-frame", value(3)}), true;
    if (starts("KI")) return Emit({"--initial-clock", value(2)}), true;
    if (starts("KF")) return Emit({"--final-clock", value(2)}), true;
    if (starts("KC")) return Emit({on ? "--cyclic" : "--cyclic=false"}), true;
    if (starts("SF")) return Emit({"--start-frame", value(2)}), true;
    if (starts("EF")) return Emit({"--end-frame", value(2)}), true;
    if (starts("STP")) return Emit({"--frame-step", value(3)}), true;
    if (starts("K") && body.size() > 1) return Emit({"--clock", value(1)}), true;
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
    if (starts("I")) return out.push_back(value(1)), true;  // the scene: the last one wins
    if (starts("L")) return Emit({"-L", value(1)}), true;
    // Display, verbosity, pause, quality, gamma and similar switches change nothing here.
    static const char* kIgnored[] = {"D", "V", "P", "Q", "GA", "GD", "GF", "GR", "GS", "GW",
                                     "X", "UA", "UV", "UL", "B", "C", "F"};
    for (const char* p : kIgnored) {
        if (starts(p)) {
            notes.push_back(where + "note: ignored POV-Ray option '" + original + "'");
            return true;
        }
    }
    error = where + "unknown POV-Ray option '" + original + "'";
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
    if (key == "initial_frame") return Emit({"--initial-frame", value}), true;
    if (key == "final_frame") return Emit({"--final-frame", value}), true;
    if (key == "initial_clock") return Emit({"--initial-clock", value}), true;
    if (key == "final_clock") return Emit({"--final-clock", value}), true;
    if (key == "cyclic_animation")
        return Emit({IsTrue(value) ? "--cyclic" : "--cyclic=false"}), true;
    if (key == "subset_start_frame") return Emit({"--start-frame", value}), true;
    if (key == "subset_end_frame") return Emit({"--end-frame", value}), true;
    if (key == "frame_step") return Emit({"--frame-step", value}), true;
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
    if (IsIgnoredPovKey(key)) {
        notes.push_back(where + "note: ignored POV-Ray option '" + original + "'");
        return true;
    }
    notes.push_back(where + "warning: unknown POV-Ray option '" + rawKey + "', ignored");
    return true;
}

bool Translator::Ini(const std::string& spec, int iniDepth) {
    if (iniDepth >= 10) {  // POV-Ray nests INI files up to ten levels deep
        error = where + "too deeply nested .ini files at '" + spec + "'";
        return false;
    }
    std::string path = spec, wanted;
    if (auto br = spec.find('['); br != std::string::npos && EndsWith(spec, "]")) {
        path = spec.substr(0, br);
        wanted = Lower(spec.substr(br + 1, spec.size() - br - 2));
    }
    std::ifstream in(path);
    if (!in) {
        error = where + "cannot open .ini file '" + path + "'";
        return false;
    }
    // POV-Ray 3.7 reads the options before the first [Section], plus the section asked for
    // (measured: its manual says a label skips the unlabelled part, the binary reads both).
    std::string line, section, sections;
    bool found = wanted.empty();
    std::string outer = where;
    for (int number = 1; std::getline(in, line); ++number) {
        if (auto c = line.find(';'); c != std::string::npos) line.erase(c);
        line.erase(0, line.find_first_not_of(" \t\r"));
        line.erase(line.find_last_not_of(" \t\r") + 1);
        if (line.empty()) continue;
        if (line.front() == '[') {
            std::string label = line.substr(1, line.find(']') - 1);
            section = Lower(label);
            sections += (sections.empty() ? "" : ", ") + label;
            found = found || section == wanted;
            continue;
        }
        if (!section.empty() && section != wanted) continue;
        where = path + ":" + std::to_string(number) + ": ";
        bool ok = IniLine(line, iniDepth);
        where = outer;
        if (!ok) return false;
    }
    if (!found) {
        error = where + "no section [" + spec.substr(path.size() + 1, wanted.size()) + "] in '" +
                path + "'" + (sections.empty() ? " (it has none)" : " (it has: " + sections + ")");
        return false;
    }
    return true;
}

/// One line of an .ini file: switches (several per line, and Key=Value words among them, as
/// in `+kff20 +kc declare=fp=0`), one `Key = Value`, or the name of another .ini file.
bool Translator::IniLine(const std::string& line, int iniDepth) {
    if (line.front() == '+' || line.front() == '-') {
        for (const std::string& word : SplitSwitches(line))
            if (!Argument(word, iniDepth + 1)) return false;
        return true;
    }
    auto eq = line.find('=');
    if (eq == std::string::npos) return Argument(line, iniDepth + 1);
    std::string key = line.substr(0, eq), value = line.substr(eq + 1);
    key.erase(key.find_last_not_of(" \t") + 1);
    value.erase(0, value.find_first_not_of(" \t"));
    return KeyValue(key, Unquote(value), line);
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

bool ExpandIniOptions(std::vector<std::string>& args, std::string& error,
                      std::vector<std::string>& notes) {
    if (args.empty() || args.front() != "render") return true;
    std::vector<std::string> expanded;
    Translator t(expanded, error, notes);
    for (std::size_t i = 0; i < args.size(); ++i) {
        const std::string& a = args[i];
        if (a == "--ini" || a.rfind("--ini=", 0) == 0) {
            std::string spec = a == "--ini" ? (i + 1 < args.size() ? args[++i] : "") : a.substr(6);
            if (spec.empty()) {
                error = "--ini needs a file: --ini FILE.ini[Section]";
                return false;
            }
            if (!t.Ini(spec, 0)) return false;
        } else {
            expanded.push_back(a);
        }
    }
    args = std::move(expanded);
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
