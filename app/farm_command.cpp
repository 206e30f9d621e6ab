// `snell farm slurm`: writes the Slurm batch scripts that render a scene or an animation as
// pieces (`snell render --tile K/N`, one job-array task per frame x tile) and merge them
// (`snell merge`, a job that waits for the whole array with --dependency=afterok).
// docs/scale.md says how to run it and what a task costs.

#include "app/animation.h"
#include "app/commands.h"
#include "app/os_util.h"

#include <CLI/CLI.hpp>

#include <filesystem>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

namespace snell::app {

namespace fs = std::filesystem;

namespace {

struct FarmOptions {
    std::string input;  ///< a scene, or an .ini file (with an optional [Section])
    std::string frames;
    int tiles = 1;
    std::string outputDir;
    std::string snell;  ///< the binary the tasks run (default: this one)
    std::string partition;
    std::string time;
    int cpusPerTask = 1;
    bool submit = false;
    std::vector<std::string> renderArgs;  ///< after `--`: passed to every `snell render`
};

/// `text` quoted for bash (single quotes; a single quote inside becomes '\'').
std::string Quote(const std::string& text) {
    std::string q = "'";
    for (char c : text) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return q + "'";
}

std::string Absolute(const std::string& path) {
    std::error_code ec;
    fs::path p = fs::absolute(path, ec);
    return ec ? path : p.lexically_normal().string();
}

/// The #SBATCH lines every job shares.
std::string Directives(const FarmOptions& o, const std::string& name, const std::string& log) {
    std::string s = "#!/bin/bash\n#SBATCH --job-name=" + name + "\n#SBATCH --output=" + log +
                    "\n#SBATCH --cpus-per-task=" + std::to_string(o.cpusPerTask) + "\n";
    if (!o.partition.empty()) s += "#SBATCH --partition=" + o.partition + "\n";
    if (!o.time.empty()) s += "#SBATCH --time=" + o.time + "\n";
    return s;
}

bool WriteScript(const std::string& path, const std::string& text, std::string* error) {
    if (!WriteFileAtomically(path, text, error)) return false;
    std::error_code ec;
    fs::permissions(path, fs::perms::owner_all | fs::perms::group_read | fs::perms::others_read,
                    ec);
    return true;
}

int RunFarm(const FarmOptions& o) {
    auto usage = [](const std::string& why) {
        std::cerr << "snell farm slurm: error: " << why << "\n";
        return kUsageError;
    };
    int first = 0, last = -1;
    std::string error;
    if (!o.frames.empty() && !ParseFrameRange(o.frames, &first, &last, &error))
        return usage("--frames: " + error);
    std::string file = o.input;
    std::string section;
    if (auto br = file.find('['); br != std::string::npos && file.back() == ']') {
        section = file.substr(br);
        file = file.substr(0, br);
    }
    std::error_code ec;
    if (!fs::is_regular_file(file, ec)) return usage("no such scene or .ini file '" + file + "'");
    bool ini = fs::path(file).extension() == ".ini";

    std::string dir = Absolute(o.outputDir);
    fs::create_directories(fs::path(dir) / "pieces", ec);
    fs::create_directories(fs::path(dir) / "logs", ec);
    if (ec) return usage("cannot create '" + dir + "': " + ec.message());
    std::string snell = Absolute(o.snell.empty() ? fs::read_symlink("/proc/self/exe", ec).string()
                                                 : o.snell);
    int frames = o.frames.empty() ? 1 : last - first + 1;
    int tasks = frames * o.tiles;

    // One task: frame FIRST + i / TILES, tile i % TILES + 1, a plain `snell render` run in the
    // folder farm was called from (so relative names in an .ini resolve as they do there).
    std::string render = Directives(o, "snell-render", dir + "/logs/render-%A_%a.log") +
                         "#SBATCH --array=0-" + std::to_string(tasks - 1) +
                         "\n#SBATCH --requeue\nset -euo pipefail\n"
                         "i=${SLURM_ARRAY_TASK_ID}\n" +
                         "frame=$((" + std::to_string(first) + " + i / " +
                         std::to_string(o.tiles) + "))\ntile=$((i % " + std::to_string(o.tiles) +
                         " + 1))\ncd " + Quote(fs::current_path(ec).string()) + "\nexec " +
                         Quote(snell) + " render";
    render += ini ? " --ini " + Quote(Absolute(file) + section) : " " + Quote(Absolute(file));
    for (const std::string& a : o.renderArgs) render += " " + Quote(a);
    if (!o.frames.empty()) render += " --start-frame \"$frame\" --end-frame \"$frame\"";
    render += " --tile \"$tile/" + std::to_string(o.tiles) + "\" -o " + Quote(dir + "/pieces/") +
              " --threads \"${SLURM_CPUS_PER_TASK:-1}\" --no-progress\n";

    std::string merge = Directives(o, "snell-merge", dir + "/logs/merge-%j.log") +
                        "set -euo pipefail\nexec " + Quote(snell) + " merge " +
                        Quote(dir + "/pieces") + " -o " + Quote(dir);
    if (!o.frames.empty()) merge += " --frames " + Quote(o.frames);
    merge += "\n";

    std::string submit =
        "#!/bin/bash\n# Submits the render array, then the merge job that waits for all of it.\n"
        "set -euo pipefail\narray=$(sbatch --parsable " + Quote(dir + "/render.sbatch") +
        ")\narray=${array%%;*}\nmerge=$(sbatch --parsable --dependency=afterok:$array " +
        Quote(dir + "/merge.sbatch") + ")\nmerge=${merge%%;*}\necho \"$array $merge\"\n";

    for (const auto& [name, text] : {std::pair<std::string, const std::string&>{"render.sbatch",
                                                                                 render},
                                     {"merge.sbatch", merge},
                                     {"submit.sh", submit}})
        if (!WriteScript(dir + "/" + name, text, &error)) {
            std::cerr << "snell farm slurm: error: " << error << "\n";
            return kSceneError;
        }
    std::cerr << "snell farm slurm: " << tasks << " render tasks (" << frames
              << (frames == 1 ? " frame" : " frames") << " x " << o.tiles
              << (o.tiles == 1 ? " tile" : " tiles") << ") and a merge job in " << dir
              << "/{render,merge}.sbatch; submit with " << dir << "/submit.sh\n";
    if (!o.submit) return kOk;
    int status = RunProcess({"/bin/bash", dir + "/submit.sh"}, ".", dir + "/logs/submit.log");
    std::cerr << LastLines(dir + "/logs/submit.log", 5) << "\n";
    return status == 0 ? kOk : kSceneError;
}

}  // namespace

void RegisterFarmCommand(CLI::App& app, CommandState& state) {
    CLI::App* farm = app.add_subcommand(
        "farm", "Write batch scripts that render a scene as pieces on a cluster and merge them");
    farm->require_subcommand(1);
    auto o = std::make_shared<FarmOptions>();
    CLI::App* slurm = farm->add_subcommand(
        "slurm",
        "Slurm: DIR/render.sbatch (a job array, one `snell render --tile K/N` task per frame x "
        "tile), DIR/merge.sbatch (`snell merge`, submitted with --dependency=afterok on the "
        "array) and DIR/submit.sh that submits both. A requeued task rewrites the same bits; "
        "one that finds its piece complete skips it. See docs/scale.md.");
    slurm->add_option("input", o->input, "Scene file, or FILE.ini[Section]")->required();
    slurm->add_option("--frames", o->frames,
                      "Frames A-B of the animation (the .ini's or the render options'); "
                      "default: one image");
    slurm->add_option("--tiles", o->tiles, "Pieces per frame (blocks of the 32x32 grid)")
        ->check(CLI::Range(1, 1 << 20))
        ->capture_default_str();
    slurm->add_option("-o,--output-dir", o->outputDir,
                      "Folder for the scripts, pieces/, logs/ and the merged images")
        ->required();
    slurm->add_option("--snell", o->snell, "The snell binary the tasks run (default: this one)");
    slurm->add_option("--partition", o->partition, "#SBATCH --partition");
    slurm->add_option("--time", o->time, "#SBATCH --time of each job");
    slurm->add_option("--cpus-per-task", o->cpusPerTask, "CPUs (render threads) per task")
        ->check(CLI::Range(1, 4096))
        ->capture_default_str();
    slurm->add_flag("--submit", o->submit, "Run submit.sh (sbatch) after writing the scripts");
    slurm->add_option("render-args", o->renderArgs,
                      "After --: options passed to every `snell render` (-w 640 -h 480 --aa "
                      "adaptive ...)");
    slurm->callback([o, &state] { state.exitCode = RunFarm(*o); });
}

}  // namespace snell::app
