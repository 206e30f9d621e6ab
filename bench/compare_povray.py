#!/usr/bin/env python3
"""Issue 3's speed benchmark: snell against POV-Ray 3.7, side by side in one run.

Renders each scene with `snell render` and with `povray`, both with the same number of threads
(+WT2 by default), the same resolution and the same anti-aliasing, several times, and prints
the median wall time of each, their ratio, the peak RSS of each (/usr/bin/time %M) and snell's
rays per second per core (from `--stats-file`). Wall times are of whole commands: parse,
build, trace and write for both programs. Memory per object: each program's peak RSS above its
peak on a one-sphere scene at the same settings (the process baseline: binary, libraries,
image buffers), divided by the scene's object count (snell's, CSG nodes included).

Usage: bench/compare_povray.py [--snell build/release/snell] [--runs 3] [--width 640]
           [--height 480] [--threads 2] [--aa off|THRESHOLD] [--json OUT] [SCENE[:NAME=VALUE]...]
Without scenes: examples/whitted.pov, examples/csg.pov, bench/sphereflake.pov at Depth=4 and 6.
"""

import argparse
import json
import os
import shutil
import statistics
import subprocess
import sys
import tempfile
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
DEFAULT_SCENES = [
    "examples/whitted.pov",
    "examples/csg.pov",
    "bench/sphereflake.pov:Depth=4",
    "bench/sphereflake.pov:Depth=6",
]


def parse_scene(spec):
    """'path[:NAME=VALUE[,NAME=VALUE]]' -> (path, [(name, value)])."""
    path, _, decl = spec.partition(":")
    declares = [tuple(d.split("=", 1)) for d in decl.split(",") if "=" in d]
    return path, declares


def timed(cmd, tmp):
    """Runs cmd under /usr/bin/time; returns (wall seconds, peak RSS bytes). Exits on failure."""
    rss_file = os.path.join(tmp, "rss")
    start = time.monotonic()
    proc = subprocess.run(["/usr/bin/time", "-f", "%M", "-o", rss_file] + cmd,
                          stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
    wall = time.monotonic() - start
    if proc.returncode != 0:
        sys.stderr.write("command failed (%d): %s\n%s\n" % (
            proc.returncode, " ".join(cmd), proc.stderr.decode(errors="replace")[-2000:]))
        sys.exit(1)
    with open(rss_file) as f:
        kilobytes = int(f.read().split()[-1])
    return wall, kilobytes * 1024


def snell_command(args, scene, declares, out, stats):
    cmd = [args.snell, "render", scene, "-w", str(args.width), "-h", str(args.height),
           "--threads", str(args.threads), "-o", out, "--stats-file", stats,
           "--texture-filter", "none", "--no-progress"]
    if args.aa != "off":
        cmd += ["--aa", "adaptive=" + args.aa]
    for name, value in declares:
        cmd += ["--declare", "%s=%s" % (name, value)]
    return cmd


def povray_command(args, scene, declares, out):
    cmd = [args.povray, "+I" + scene, "+O" + out, "+W%d" % args.width, "+H%d" % args.height,
           "+WT%d" % args.threads, "-D", "-V", "-GA", "+FN"]
    cmd += ["-A"] if args.aa == "off" else ["+A" + args.aa, "+AM1", "+R3"]
    cmd += ["Declare=%s=%s" % (name, value) for name, value in declares]
    return cmd


BASELINE_SCENE = """camera { location <0, 0, -5> look_at 0 }
light_source { <5, 5, -5>, rgb 1 }
sphere { 0, 1 pigment { rgb 1 } }
"""


def per_object(peak, baseline, objects):
    """Bytes per object above the process baseline; None for small scenes, where the
    difference is noise of the baseline (a few hundred kilobytes)."""
    return (peak - baseline) / objects if objects >= 1000 else None


def main():
    parser = argparse.ArgumentParser(description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("scenes", nargs="*", default=DEFAULT_SCENES)
    parser.add_argument("--snell", default=os.path.join(ROOT, "build/release/snell"))
    parser.add_argument("--povray", default="povray")
    parser.add_argument("--runs", type=int, default=3)
    parser.add_argument("--width", type=int, default=640)
    parser.add_argument("--height", type=int, default=480)
    parser.add_argument("--threads", type=int, default=2)
    parser.add_argument("--aa", default="0.3", help="'off' or a +A threshold (default 0.3)")
    parser.add_argument("--json", help="also write the results as JSON to this file")
    args = parser.parse_args()

    if not os.access(args.snell, os.X_OK):
        sys.exit("compare_povray: no snell binary at %s (build it first)" % args.snell)
    if not shutil.which(args.povray):
        sys.exit("compare_povray: povray not found (scripts/install-deps installs it)")
    if not os.access("/usr/bin/time", os.X_OK):
        sys.exit("compare_povray: /usr/bin/time missing (Debian package 'time')")

    results = []
    with tempfile.TemporaryDirectory() as tmp:
        print("snell vs POV-Ray 3.7: %dx%d, %d threads, AA %s, median of %d runs" % (
            args.width, args.height, args.threads, args.aa, args.runs))
        baseline_scene = os.path.join(tmp, "baseline.pov")
        with open(baseline_scene, "w") as f:
            f.write(BASELINE_SCENE)
        stats_file = os.path.join(tmp, "stats.json")
        snell_base = timed(snell_command(args, baseline_scene, [], os.path.join(tmp, "s.png"),
                                         stats_file), tmp)[1]
        pov_base = timed(povray_command(args, baseline_scene, [], os.path.join(tmp, "p.png")),
                         tmp)[1]
        print("process baseline (one sphere): snell %.1f MB, povray %.1f MB" % (
            snell_base / 2**20, pov_base / 2**20))
        header = "%-28s %9s %9s %7s %9s %9s %7s %11s %11s %12s" % (
            "scene", "snell s", "povray s", "ratio", "snell MB", "pov MB", "ratio",
            "snell B/obj", "pov B/obj", "Mrays/s/core")
        print(header)
        print("-" * len(header))
        for spec in args.scenes:
            scene, declares = parse_scene(spec)
            path = scene if os.path.isabs(scene) else os.path.join(ROOT, scene)
            label = os.path.basename(scene) + "".join(" %s=%s" % d for d in declares)
            if not os.path.exists(path):
                print("%-28s (missing: %s)" % (label, scene))
                continue
            snell_runs, pov_runs, rates = [], [], []
            for _ in range(args.runs):
                snell_runs.append(timed(snell_command(args, path, declares,
                                                      os.path.join(tmp, "s.png"), stats_file),
                                        tmp))
                with open(stats_file) as f:
                    stats = json.load(f)
                rates.append(stats["rays_per_second_per_thread"])
                objects = stats["objects"]
                pov_runs.append(timed(povray_command(args, path, declares,
                                                     os.path.join(tmp, "p.png")), tmp))
            st = statistics.median(w for w, _ in snell_runs)
            pt = statistics.median(w for w, _ in pov_runs)
            sm = statistics.median(m for _, m in snell_runs)
            pm = statistics.median(m for _, m in pov_runs)
            rate = statistics.median(rates)
            sb, pb = per_object(sm, snell_base, objects), per_object(pm, pov_base, objects)
            fmt = lambda b: "%11.0f" % b if b is not None else "%11s" % "-"
            print("%-28s %9.3f %9.3f %6.2fx %9.1f %9.1f %6.2fx %s %s %12.2f" % (
                label, st, pt, st / pt, sm / 2**20, pm / 2**20, sm / pm, fmt(sb), fmt(pb),
                rate / 1e6))
            results.append({"scene": scene, "declares": dict(declares),
                            "snell_seconds": st, "povray_seconds": pt,
                            "time_ratio": st / pt, "snell_peak_rss_bytes": sm,
                            "povray_peak_rss_bytes": pm, "rss_ratio": sm / pm,
                            "objects": objects, "snell_bytes_per_object": sb,
                            "povray_bytes_per_object": pb,
                            "snell_rays_per_second_per_core": rate,
                            "snell_runs": snell_runs, "povray_runs": pov_runs})
    print("ratio = snell / POV-Ray (issue 3 targets: time <= 0.33x, memory <= 0.5x)")
    if args.json:
        with open(args.json, "w") as f:
            json.dump({"width": args.width, "height": args.height, "threads": args.threads,
                       "aa": args.aa, "runs": args.runs, "snell_baseline_rss_bytes": snell_base,
                       "povray_baseline_rss_bytes": pov_base, "results": results}, f, indent=1)


if __name__ == "__main__":
    main()
