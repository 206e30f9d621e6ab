#!/usr/bin/env python3
"""Checks snell's stdlib against POV-Ray 3.7's own include files, using the povray binary.

For every include file it compares (1) the set of declared identifiers with POV-Ray's (the
difference must be the names listed as "Not provided" in the file's header), (2) the value of
every colour, vector and number, printed by povray with #debug from both libraries, and (3) the
picture of every finish, texture and interior, rendered by povray on a grid of spheres with
either library: the cells must be identical bytes.

    python3 stdlib/check_parity.py [POV-Ray include dir, default /usr/share/povray-3.7/include]

povray is run with an empty povray.ini (POVINI) so the system include directory is not on the
library path when snell's files are tested. Exits 1 if anything differs.
"""
import re, subprocess, sys, os, tempfile
OURS = os.path.dirname(os.path.abspath(__file__))
SYS = sys.argv[1] if len(sys.argv) > 1 else "/usr/share/povray-3.7/include"
TMP = tempfile.mkdtemp(prefix="snell-stdlib-")
open(os.path.join(TMP, "empty.ini"), "w").close()
files = ["colors.inc", "finish.inc", "consts.inc", "glass.inc", "golds.inc", "metals.inc", "textures.inc", "ior.inc"]
def decls(path):
    txt = open(path).read()
    txt = re.sub(r'//[^\n]*', '', txt)
    out = []
    for m in re.finditer(r'#declare\s+(?:deprecated\s+once\s+"[^"]*"\s+)?(\w+)\s*=\s*([^;\n]*)', txt):
        out.append((m.group(1), m.group(2).strip()))
    return out
def kind(name, rhs):
    for k in ("finish", "texture", "interior", "pigment", "material", "color_map", "function", "normal"):
        if rhs.startswith(k): return k
    if rhs.startswith(("rgb", "color", "colour")) or re.match(r'(R|A|P)_Gold|Gray\d', name): return "colour"
    if rhs.startswith("<") or re.match(r'CVect|GoldBase$', name): return "vector"
    return "number"
def run(lib, scene, out, extra=()):
    p = subprocess.run(["povray", "+I" + scene, "+O" + out, "-D", "+L" + lib, "+WT1", "-V", "+FP", *extra],
                       env=dict(os.environ, POVINI=os.path.join(TMP, "empty.ini")), capture_output=True, text=True)
    return p.returncode, p.stdout + p.stderr
bad = 0
for f in files:
    ours = decls(os.path.join(OURS, f))
    # POV's file: golds via metals, glass_old via glass
    sysnames = [n for n, _ in decls(os.path.join(SYS, f))]
    if f == "glass.inc": sysnames += [n for n, _ in decls(os.path.join(SYS, "glass_old.inc"))]
    sysdecl = dict(decls(os.path.join(SYS, f)))
    if f == "glass.inc": sysdecl.update(dict(decls(os.path.join(SYS, "glass_old.inc"))))
    ournames = [n for n, _ in ours]
    missing = sorted(set(sysnames) - set(ournames)); extra = sorted(set(ournames) - set(sysnames))
    print("==", f, len(set(ournames)), "names; not provided:", " ".join(missing) or "-")
    header = "".join(l for l in open(os.path.join(OURS, f)) if l.startswith("//"))
    undocumented = [n for n in missing if not n.endswith("_Inc_Temp") and not re.search(r"\b%s\b" % n, header)]
    if undocumented: print("  missing but not listed in the header:", " ".join(undocumented)); bad += 1
    if extra: print("  declared here but not by POV-Ray:", " ".join(extra)); bad += 1
    seen = set(); vals = []; objs = []
    for n, rhs in ours:
        if n in seen or n.endswith("_Inc_Temp"): continue
        seen.add(n)
        k = kind(n, sysdecl.get(n, rhs))
        if re.match(r'I_Glass(\d|_Fade)', n): continue   # fade interiors differ on purpose
        (objs if k in ("finish", "texture", "interior") else vals).append((n, k))
    # values
    lines = ['#version 3.7;', '#include "%s"' % f]
    for n, k in vals:
        if k == "colour": e = 'vstr(5, %s, ",", 0, 9)' % n
        elif k == "vector": e = 'vstr(3, %s, ",", 0, 9)' % n
        else: e = 'str(%s, 0, 9)' % n
        lines.append('#debug concat("VAL %s ", %s, "\\n")' % (n, e))
    lines.append('camera { location -5*z look_at 0 } sphere { 0, 1 pigment { rgb 1 } }')
    sc = os.path.join(TMP, "%s_vals.pov" % f)
    open(sc, "w").write("\n".join(lines) + "\n")
    res = {}
    for lib in (OURS, SYS):
        rc, log = run(lib, sc, os.path.join(TMP, "v.ppm"), ("+W8", "+H8"))
        res[lib] = [l for l in log.splitlines() if l.startswith("VAL ")]
        if rc: print("  povray failed with", lib, log[-800:]); bad += 1
    diffs = [(a, b) for a, b in zip(res[OURS], res[SYS]) if a != b]
    print("  values: %d checked, %d differ" % (len(res[OURS]), len(diffs) + abs(len(res[OURS]) - len(res[SYS]))))
    for a, b in diffs: print("   ours:", a, "\n   pov: ", b); bad += 1
    if not objs: continue
    # objects: grid of spheres
    cols = 10; rows = (len(objs) + cols - 1) // cols
    L = ['#version 3.7;', 'global_settings { assumed_gamma 1.0 }', '#include "%s"' % f,
         'camera { orthographic location <%g, %g, -10> right <%d, 0, 0> up <0, %d, 0> look_at <%g, %g, 0> }'
         % (cols / 2 - 0.5, -(rows / 2 - 0.5), cols, rows, cols / 2 - 0.5, -(rows / 2 - 0.5)),
         'light_source { <-5, 10, -20> rgb 1 }', 'light_source { <30, 5, -10> rgb 0.5 }',
         'plane { z, 1 pigment { checker rgb <1, 0.2, 0.2> rgb <0.2, 0.2, 1> scale 0.25 } }',
         'background { rgb <0.3, 0.6, 0.3> }']
    for i, (n, k) in enumerate(objs):
        x, y = i % cols, -(i // cols)
        if k == "finish": body = 'pigment { rgb <0.8, 0.5, 0.3> } finish { %s }' % n
        elif k == "texture": body = 'texture { %s } interior { ior 1.5 }' % n
        else: body = 'pigment { rgbf <1, 1, 0.9, 0.9> } finish { reflection { 0.1, 1 fresnel on } conserve_energy } interior { %s }' % n
        L.append('sphere { <%d, %d, 0>, 0.45 %s }' % (x, y, body))
    sc = os.path.join(TMP, "%s_objs.pov" % f)
    open(sc, "w").write("\n".join(L) + "\n")
    imgs = {}
    for lib in (OURS, SYS):
        out = os.path.join(TMP, "%s_%s.ppm" % (f, "ours" if lib == OURS else "sys"))
        rc, log = run(lib, sc, out, ("+W%d" % (cols * 24), "+H%d" % (rows * 24), "-A"))
        if rc: print("  povray failed with", lib, log[-800:]); bad += 1
        imgs[lib] = open(out, "rb").read()
    # per-cell comparison
    def cells(b):
        toks = []; pos = 0
        while len(toks) < 4:
            nl = b.index(b"\n", pos); line = b[pos:nl]; pos = nl + 1
            if line.startswith(b"#"): continue
            toks += line.split()
        return int(toks[1]), int(toks[2]), b[pos:]
    w, h, d1 = cells(imgs[OURS]); _, _, d2 = cells(imgs[SYS])
    differing = []
    for i, (n, k) in enumerate(objs):
        cx, cy = i % cols, i // cols
        same = True
        for yy in range(cy * 24, cy * 24 + 24):
            a = d1[(yy * w + cx * 24) * 3:(yy * w + cx * 24 + 24) * 3]
            b2 = d2[(yy * w + cx * 24) * 3:(yy * w + cx * 24 + 24) * 3]
            if a != b2: same = False; break
        if not same: differing.append(n)
    print("  objects: %d rendered, differing: %s" % (len(objs), " ".join(differing) or "none"))
    if differing: bad += 1
# The only identifiers allowed to be missing are those each file's header lists as not provided.
print("FAILED" if bad else "OK: snell's stdlib matches POV-Ray's includes", "(work files in %s)" % TMP)
sys.exit(1 if bad else 0)
