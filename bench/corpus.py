#!/usr/bin/env python3
"""The breadth figure: snell over Debian's povray-examples corpus, against POV-Ray 3.7.

For every scene (*.pov under --scenes, default /usr/share/povray-3.7/scenes):
  1. POV-Ray renders it at WxH (default 160x120), anti-aliasing off, one thread. Its image and
     outcome are cached (--cache, keyed by the scene's bytes, the size and POV-Ray's version),
     so only the first run pays for POV-Ray. Scenes POV-Ray itself fails on (or that exceed
     --timeout) are excluded from every figure, as the issues ask.
  2. `snell check SCENE -L <scene folder> -L <POV-Ray include folder>`: exit 0 counts as
     "checks"; otherwise the first error is the scene's cause.
  3. For the scenes that check: `snell render` at the same size, --aa off, --texture-filter
     none (POV-Ray point-samples), and `snell image-diff` against POV-Ray's image: PSNR.
     ">= 40 dB" is the parity figure.

Prints the counts, the largest causes (first error messages with names and numbers folded)
and, with --baseline, what changed against an earlier --json result. Runs --jobs scenes at a
time (default 2); every command is niced.

With --povray-known OLD.json (an earlier --json result at the same size and POV-Ray version),
POV-Ray's outcome per scene is taken from there and POV-Ray runs only for the scenes snell
renders (for their images): a fresh machine gets the check figure in minutes.

Usage: bench/corpus.py [--snell build/release/snell] [--jobs 2] [--only REGEX] [--no-render]
                       [--json OUT] [--csv OUT] [--baseline OLD.json] [--cache DIR]
                       [--povray-known OLD.json]
Example: python3 bench/corpus.py --json /tmp/corpus.json   (then read /tmp/corpus.json)
"""

import argparse
import collections
import concurrent.futures
import csv
import hashlib
import json
import os
import re
import shutil
import subprocess
import sys
import tempfile
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
POV_INCLUDE = "/usr/share/povray-3.7/include"
POV_SCENES = "/usr/share/povray-3.7/scenes"
PARITY_DB = 40.0


def run(cmd, cwd, timeout, env=None):
    """Runs cmd niced; returns (exit code or 'timeout', seconds, stdout, stderr)."""
    start = time.monotonic()
    try:
        proc = subprocess.run(["nice", "-n", "10"] + cmd, cwd=cwd, timeout=timeout, env=env,
                              stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                              stdin=subprocess.DEVNULL)
        code = proc.returncode
        out, err = proc.stdout, proc.stderr
    except subprocess.TimeoutExpired as e:
        code = "timeout"
        out, err = e.stdout or b"", e.stderr or b""
    return (code, time.monotonic() - start, out.decode(errors="replace"),
            err.decode(errors="replace"))


def povray_version(povray):
    code, _, out, err = run([povray, "--version"], "/", 30)
    m = re.search(r"POV-Ray\s+([\d.]+\S*)", out + err)
    return m.group(1) if m else "unknown"


def cache_key(scene, args, version):
    h = hashlib.sha1()
    with open(scene, "rb") as f:
        h.update(f.read())
    h.update(("%s|%dx%d|%s" % (os.path.basename(scene), args.width, args.height,
                               version)).encode())
    return h.hexdigest()[:20]


def povray_reference(scene, args, version):
    """POV-Ray's image of the scene (cached): {'ok', 'seconds', 'error', 'image'}."""
    key = cache_key(scene, args, version)
    meta_path = os.path.join(args.cache, key + ".json")
    image = os.path.join(args.cache, key + ".png")
    if os.path.exists(meta_path):
        with open(meta_path) as f:
            meta = json.load(f)
        if not meta["ok"] or os.path.exists(image):
            meta["image"] = image
            return meta
    # POV-Ray writes stream files (and scenes' #write files) next to the image: a private
    # folder, removed afterwards.
    work = tempfile.mkdtemp(prefix="corpus-pov-")
    try:
        cmd = [args.povray, "+I" + scene, "+W%d" % args.width, "+H%d" % args.height, "-A",
               "-D", "-V", "+WT1", "+FN", "+Oref.png", "+L" + os.path.dirname(scene),
               "+L" + POV_INCLUDE]
        code, seconds, out, err = run(cmd, work, args.povray_timeout, dict(os.environ, HOME=work))
        ok = code == 0 and os.path.exists(os.path.join(work, "ref.png"))
        error = ""
        if not ok:
            lines = [l for l in (out + err).splitlines() if l.strip()]
            error = "timeout" if code == "timeout" else " | ".join(lines[-3:])
        else:
            shutil.copyfile(os.path.join(work, "ref.png"), image)
    finally:
        shutil.rmtree(work, ignore_errors=True)
    meta = {"ok": ok, "seconds": round(seconds, 3), "error": error[-600:]}
    # A timeout says as much about the machine's load as about the scene: not cached, so a
    # later run on a quieter machine tries again.
    if code != "timeout":
        with open(meta_path, "w") as f:
            json.dump(meta, f)
    meta["image"] = image
    return meta


ERROR_RE = re.compile(r"^(?P<loc>[^\n]*?):(?P<line>\d+):(?P<col>\d+): (?:fatal )?error: (?P<msg>.*)$",
                      re.M)


def first_error(text):
    m = ERROR_RE.search(text)
    if m:
        return m.group("msg").strip(), "%s:%s:%s" % (os.path.basename(m.group("loc")),
                                                     m.group("line"), m.group("col"))
    lines = [l for l in text.splitlines() if l.strip()]
    return (lines[0].strip() if lines else "no message"), ""


def fold(message):
    """A cause: the message with numbers folded and long tails cut, names kept (they are
    usually the feature: 'text', 'clipped_by')."""
    m = re.sub(r"\b\d+(\.\d+)?\b", "N", message)
    m = re.sub(r"; did you mean.*", "", m)
    return m[:110]


def snell_scene(scene, args, ref):
    """check (and render + diff) one scene with snell."""
    folder = os.path.dirname(scene)
    common = ["-L", folder, "-L", POV_INCLUDE]
    result = {"scene": os.path.relpath(scene, args.scenes), "povray_ok": ref["ok"],
              "povray_seconds": ref["seconds"], "povray_error": ref.get("error", "")}
    if not ref["ok"]:
        return result
    work = tempfile.mkdtemp(prefix="corpus-snell-")
    try:
        code, seconds, out, err = run([args.snell, "check", scene, "-q"] + common, work,
                                      args.timeout)
        result["check_exit"] = code
        result["check_seconds"] = round(seconds, 3)
        if code != 0:
            msg, where = first_error(err + out) if code != "timeout" else ("timeout", "")
            result["cause"] = msg
            result["where"] = where
            return result
        if args.no_render:
            return result
        image = os.path.join(work, "snell.png")
        code, seconds, out, err = run(
            [args.snell, "render", scene, "-q", "-w", str(args.width), "-h", str(args.height),
             "--aa", "off", "--texture-filter", "none", "--threads", "1", "--no-progress",
             "-o", image] + common, work, args.timeout)
        result["render_exit"] = code
        result["render_seconds"] = round(seconds, 3)
        if code != 0 or not os.path.exists(image):
            msg, where = first_error(err + out) if code != "timeout" else ("timeout", "")
            result["cause"] = "render: " + msg
            result["where"] = where
            return result
        if ref.get("lazy"):
            ref = povray_reference(scene, args, args.version)
            if not ref["ok"]:
                result["cause"] = "POV-Ray failed on this run: " + ref.get("error", "")[:100]
                return result
        code, _, out, err = run([args.snell, "image-diff", image, ref["image"], "--json"], work,
                                120)
        try:
            metrics = json.loads(out)
            result["psnr"] = float(metrics.get("psnr", metrics.get("psnr_db", 0.0)))
        except (ValueError, TypeError):
            result["cause"] = "image-diff failed: " + (err or out)[:200]
        return result
    finally:
        shutil.rmtree(work, ignore_errors=True)


def summarise(results):
    pov = [r for r in results if r["povray_ok"]]
    checks = [r for r in pov if r.get("check_exit") == 0]
    rendered = [r for r in checks if "psnr" in r]
    parity = [r for r in rendered if r["psnr"] >= PARITY_DB]
    return {"scenes": len(results), "povray_ok": len(pov), "check": len(checks),
            "rendered": len(rendered), "parity40": len(parity)}


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("--snell", default=os.path.join(ROOT, "build/release/snell"))
    p.add_argument("--povray", default="povray")
    p.add_argument("--scenes", default=POV_SCENES)
    p.add_argument("--cache", default=os.path.join(
        os.environ.get("XDG_CACHE_HOME", os.path.expanduser("~/.cache")), "snell-corpus"))
    p.add_argument("--width", type=int, default=160)
    p.add_argument("--height", type=int, default=120)
    p.add_argument("--jobs", type=int, default=2)
    p.add_argument("--timeout", type=float, default=300.0, help="seconds per snell command")
    p.add_argument("--povray-timeout", type=float, default=900.0,
                   help="seconds per POV-Ray render (timeouts are reported, not cached)")
    p.add_argument("--only", help="regular expression on the scene's path")
    p.add_argument("--no-render", action="store_true", help="check only")
    p.add_argument("--json", help="write every scene's result here")
    p.add_argument("--csv", help="write a table here")
    p.add_argument("--baseline", help="an earlier --json result: print what changed")
    p.add_argument("--causes", type=int, default=25, help="how many causes to list")
    p.add_argument("--povray-known", help="an earlier --json result: POV-Ray's outcomes from it")
    args = p.parse_args()
    args.scenes = os.path.realpath(args.scenes)
    # Commands run in private folders: a relative --snell would be found nowhere.
    args.snell = os.path.abspath(args.snell)
    os.makedirs(args.cache, exist_ok=True)
    if not os.path.exists(args.snell):
        sys.exit("corpus: no snell at %s (build it: cmake --build --preset release)" % args.snell)
    if shutil.which(args.povray) is None:
        sys.exit("corpus: povray not found (scripts/install-deps installs it)")

    scenes = []
    for folder, _, files in os.walk(args.scenes, followlinks=True):
        scenes += [os.path.join(folder, f) for f in files if f.endswith(".pov")]
    scenes.sort()
    if args.only:
        scenes = [s for s in scenes if re.search(args.only, s)]
    version = povray_version(args.povray)
    args.version = version
    known = {}
    if args.povray_known:
        with open(args.povray_known) as f:
            data = json.load(f)
        if (data.get("width"), data.get("height"), data.get("povray")) == (args.width,
                                                                           args.height, version):
            known = {r["scene"]: r for r in data["results"]}
        else:
            sys.stderr.write("corpus: --povray-known is for another size or POV-Ray; ignored\n")

    def one(scene):
        k = known.get(os.path.relpath(scene, args.scenes))
        if k is not None:
            ref = {"ok": k["povray_ok"], "seconds": k.get("povray_seconds", 0.0),
                   "error": k.get("povray_error", ""), "lazy": True}
            return snell_scene(scene, args, ref)
        return snell_scene(scene, args, povray_reference(scene, args, version))

    results = []
    with concurrent.futures.ThreadPoolExecutor(max_workers=args.jobs) as pool:
        for i, r in enumerate(pool.map(one, scenes)):
            results.append(r)
            status = ("povray failed" if not r["povray_ok"] else
                      "%.1f dB" % r["psnr"] if "psnr" in r else r.get("cause", "checks"))
            sys.stderr.write("[%d/%d] %s: %s\n" % (i + 1, len(scenes), r["scene"], status[:100]))

    s = summarise(results)
    print("povray-examples corpus (%s), %dx%d, POV-Ray %s" % (args.scenes, args.width,
                                                             args.height, version))
    timeouts = sum(1 for r in results if r["povray_error"] == "timeout")
    print("  scenes: %d, POV-Ray renders: %d (the base of every figure below), POV-Ray fails: %d"
          " (of them timeouts: %d)" % (s["scenes"], s["povray_ok"], s["scenes"] - s["povray_ok"],
                                       timeouts))
    base = max(s["povray_ok"], 1)
    print("  snell check: %d (%.0f %%)" % (s["check"], 100.0 * s["check"] / base))
    if not args.no_render:
        print("  snell renders: %d, >= %.0f dB against POV-Ray: %d (%.0f %%)" % (
            s["rendered"], PARITY_DB, s["parity40"], 100.0 * s["parity40"] / base))
        below = [r for r in results if "psnr" in r and r["psnr"] < PARITY_DB]
        bands = collections.Counter("%d-%d dB" % (10 * int(r["psnr"] // 10),
                                                  10 * int(r["psnr"] // 10) + 10)
                                    for r in below)
        print("  rendered below %.0f dB: %s" % (PARITY_DB, ", ".join(
            "%s: %d" % kv for kv in sorted(bands.items())) or "none"))
    causes = collections.Counter(fold(r["cause"]) for r in results
                                 if r["povray_ok"] and "cause" in r)
    print("  causes (first error of each scene that fails, %d scenes):" % sum(causes.values()))
    for cause, n in causes.most_common(args.causes):
        print("    %4d  %s" % (n, cause))

    if args.baseline:
        with open(args.baseline) as f:
            old = {r["scene"]: r for r in json.load(f)["results"]}
        olds = summarise(list(old.values()))
        print("  against %s: check %d -> %d, >= %.0f dB %d -> %d" % (
            args.baseline, olds["check"], s["check"], PARITY_DB, olds["parity40"],
            s["parity40"]))
        for r in results:
            o = old.get(r["scene"])
            if not o or not r["povray_ok"]:
                continue
            was = o.get("check_exit") == 0, o.get("psnr", 0.0) >= PARITY_DB
            now = r.get("check_exit") == 0, r.get("psnr", 0.0) >= PARITY_DB
            if was != now:
                print("    %-45s check %s->%s  parity %s->%s" % (r["scene"], *was, *now))

    if args.json:
        with open(args.json, "w") as f:
            json.dump({"summary": s, "width": args.width, "height": args.height,
                       "povray": version, "results": results}, f, indent=1)
    if args.csv:
        with open(args.csv, "w", newline="") as f:
            w = csv.writer(f)
            w.writerow(["scene", "povray_ok", "check_exit", "psnr", "cause", "where"])
            for r in results:
                w.writerow([r["scene"], r["povray_ok"], r.get("check_exit", ""),
                            r.get("psnr", ""), r.get("cause", ""), r.get("where", "")])


if __name__ == "__main__":
    main()
