#!/usr/bin/env python3
"""Compares the significant features of sparse samplings to the full sampling (issue 4).

Runs `isocurate features INPUT --spacing S --json` once with every marching-tetrahedra vertex
and once per sparse setting, matches every significant feature of the full run to one of the
sparse run (greedily by centroid distance among unused features) and prints a table: kept
fraction, guard, matched/unmatched, and the per-feature class, mouths and volume ratio.

A full feature is matched when a sparse significant feature has the same class and mouth count,
its centroid within --max-distance Å and its volume within --volume-tolerance. Unmatched
features are printed with their nearest sparse feature (noise included) and what differs.

  bench/compare_sampling.py --isocurate build/isocurate data/1GRM.pdb --sparse "" \
      --sparse "--decimate 3 --feature-sensitivity 0.3" --sparse "--decimate 4 --feature-sensitivity 0.3"
Exit status 1 when some sparse setting fails (guard, kept fraction above --max-kept or an
unmatched feature on either side), so the script can gate a parameter choice. --shift X,Y,Z
adds controls: the full sampling of the model moved by a fraction of a voxel, which should not
change any feature. Features that every control matches are "robust"; --gate robust asks a
sparse run to match those only, since no sampling is more faithful than the grid allows.
"""
import argparse
import json
import math
import os
import shlex
import subprocess
import sys
import tempfile
import time


# Every marching-tetrahedra vertex: the reference (grids of 0.5 A or finer default to the
# feature-sensitive sampling).
FULL = "--decimate 0"


def run(exe, inp, spacing, extra):
    cmd = [exe, "features", inp, "--spacing", str(spacing), "--json", "--quiet", "--all"] + shlex.split(extra)
    t0 = time.monotonic()
    out = subprocess.run(cmd, check=True, capture_output=True, text=True).stdout
    j = json.loads(out)
    j["wall_s"] = time.monotonic() - t0
    return j


def shifted_run(exe, inp, spacing, voxels):
    """Full sampling of the model translated by `voxels` (a fraction of a voxel per axis),
    centroids moved back: the same molecule on a shifted grid, i.e. how stable the features are
    under a change that should not matter."""
    shift = [v * spacing for v in voxels]
    with tempfile.NamedTemporaryFile("w", suffix=".pdb", delete=False) as out:
        for line in open(inp):
            if line.startswith(("ATOM", "HETATM")):
                xyz = [float(line[30 + 8 * a:38 + 8 * a]) + shift[a] for a in range(3)]
                line = line[:30] + "".join(f"{c:8.3f}" for c in xyz) + line[54:]
            out.write(line)
    j = run(exe, out.name, spacing, FULL)
    os.unlink(out.name)
    for f in j["features"]:
        f["centroid"] = [c - d for c, d in zip(f["centroid"], shift)]
    return j


def significant(j):
    return [f for f in j["features"] if not f["noise"]]


def ignore_narrow_mouths(j, radius):
    """Post-hoc reading (not what isocurate reports): mouths with opening radius below `radius`
    dropped and the class recomputed from the mouths left (0 void, 1 pocket, 2+ tunnel)."""
    for f in j["features"]:
        f["mouths"] = [m for m in f["mouths"] if m["opening_radius"] >= radius]
        f["type"] = ["void", "pocket"][len(f["mouths"])] if len(f["mouths"]) < 2 else "tunnel"
    return j


def dist(a, b):
    return math.dist(a["centroid"], b["centroid"])


def differences(f, g, max_distance, tol):
    """What keeps full feature f and sparse feature g from matching (empty: they match)."""
    why = []
    if f["type"] != g["type"]:
        why.append(f"class {f['type']}->{g['type']}")
    if len(f["mouths"]) != len(g["mouths"]):
        why.append(f"mouths {len(f['mouths'])}->{len(g['mouths'])}")
    if dist(f, g) > max_distance:
        why.append(f"centroid {dist(f, g):.1f} A")
    ratio = g["volume"] / f["volume"]
    if abs(ratio - 1) > tol:
        why.append(f"volume x{ratio:.2f}")
    if g["noise"]:
        why.append("noise")
    return why


def match(full, sparse, max_distance, tol):
    """Pairs (f, g or None, reasons) for every significant full feature, and the unused sparse ones."""
    pairs, used = [], set()
    cands = sorted(((dist(f, g), i, k) for i, f in enumerate(full) for k, g in enumerate(sparse)), key=lambda t: t[0])
    taken = {}
    for d, i, k in cands:
        if i in taken or k in used:
            continue
        if not differences(full[i], sparse[k], max_distance, tol):
            taken[i] = k
            used.add(k)
    return taken, [k for k in range(len(sparse)) if k not in used]


def summary(j):
    s = j["sampling"]
    return s["samples"] / s["isosurface_vertices"], s["initial_samples"] / s["isosurface_vertices"], s["ok"]


def report(label, full, fsig, sp, args, robust):
    """Prints one run against the full sampling; returns the indices of the full features it matched
    and whether it passes (guard, kept fraction unless a control, every feature matched both ways
    or, with --gate robust, every robust one)."""
    ssig = significant(sp)
    kept, initial, guard = summary(sp)
    taken, extra_sparse = match(fsig, ssig, args.max_distance, args.volume_tolerance)
    control = label.startswith("control")
    matched_robust = sum(1 for i in taken if i in robust)
    strict = len(taken) == len(fsig) and not extra_sparse
    good = guard and (control or kept <= args.max_kept) and (strict or (args.gate == "robust" and
                                                                        matched_robust == len(robust)))
    print(f"\n[{label}] kept {kept:.1%} (initial {initial:.1%}, +{sp['sampling']['inserted_points']} inserted "
          f"in {sp['sampling']['rounds']} rounds), guard {'ok' if guard else 'FAILED'}, matched {len(taken)}/"
          f"{len(fsig)} (robust {matched_robust}/{len(robust)}), unmatched sparse {len(extra_sparse)}, "
          f"{sp['wall_s']:.1f} s  {'PASS' if good else 'FAIL'}")
    if sp["sampling"].get("decimated_attempt_failed"):
        print(f"  (decimated attempt failed, full sampling used: {sp['sampling']['decimated_attempt_failed']})")
    print(f"  {'id':>3} {'class':7} {'m':>2} {'volume':>8} | {'id':>3} {'class':7} {'m':>2} {'volume':>8} "
          f"{'ratio':>6} {'dist':>5}  note")
    for i, f in enumerate(fsig):
        k = taken.get(i)
        g = ssig[k] if k is not None else min(sp["features"], key=lambda g: dist(f, g), default=None)
        note = "" if k is not None else "UNMATCHED: " + (
            ", ".join(differences(f, g, args.max_distance, args.volume_tolerance)) if g else "no sparse feature")
        if k is None and i not in robust:
            note += " (not robust)"
        right = (f"{g['id']:>3} {g['type']:7} {len(g['mouths']):>2} {g['volume']:8.1f} "
                 f"{g['volume'] / f['volume']:6.2f} {dist(f, g):5.1f}") if g else ""
        print(f"  {f['id']:>3} {f['type']:7} {len(f['mouths']):>2} {f['volume']:8.1f} | {right}  {note}")
    for k in extra_sparse:
        g = ssig[k]
        f = min(full["features"], key=lambda f: dist(f, g))
        print(f"  sparse-only #{g['id']} {g['type']} {len(g['mouths'])} mouths {g['volume']:.1f} A^3; nearest "
              f"full #{f['id']} {f['type']} {f['volume']:.1f}{' (noise)' if f['noise'] else ''} at "
              f"{dist(f, g):.1f} A")
    return set(taken), good


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("input")
    ap.add_argument("--isocurate", default="build/isocurate")
    ap.add_argument("--spacing", type=float, default=0.5)
    ap.add_argument("--sparse", action="append", default=[], help="options of one sparse run (repeatable)")
    ap.add_argument("--max-distance", type=float, default=2.0, help="centroid distance of a match (A)")
    ap.add_argument("--volume-tolerance", type=float, default=0.15, help="relative volume difference of a match")
    ap.add_argument("--max-kept", type=float, default=0.5, help="kept fraction (final samples / MT vertices)")
    ap.add_argument("--full-json", help="reuse this full-sampling JSON (run with --all) instead of running it")
    ap.add_argument("--sparse-json", action="append", default=[], help="compare this JSON (run with --all) too")
    ap.add_argument("--shift", action="append", default=[], metavar="X,Y,Z",
                    help="control (PDB input): the full sampling of the model moved by this many voxels; the "
                         "features every control matches are the robust ones (repeatable)")
    ap.add_argument("--gate", choices=["all", "robust"], default="all",
                    help="a sparse run passes when it matches all significant features, or all robust ones")
    ap.add_argument("--min-mouth-opening", type=float, default=0.0, metavar="A",
                    help="compare as if mouths narrower than this opening radius were walls (post-hoc; "
                         "shows whether sub-resolution openings are what differs)")
    args = ap.parse_args()
    load = lambda j: ignore_narrow_mouths(j, args.min_mouth_opening) if args.min_mouth_opening > 0 else j
    if args.full_json:
        full = json.load(open(args.full_json))
        full.setdefault("wall_s", float("nan"))
    else:
        full = run(args.isocurate, args.input, args.spacing, FULL)
    full = load(full)
    fsig = significant(full)
    _, _, ok = summary(full)
    print(f"{args.input} at {args.spacing} A: full sampling {full['sampling']['samples']} samples, guard "
          f"{'ok' if ok else 'FAILED'}, {len(fsig)} significant features, {full['wall_s']:.1f} s")
    robust = set(range(len(fsig)))
    for shift in args.shift:
        voxels = [float(c) for c in shift.split(",")]
        matched, _ = report(f"control: full sampling, model moved by {shift} voxels", full, fsig,
                            load(shifted_run(args.isocurate, args.input, args.spacing, voxels)), args, robust)
        robust &= matched
    if args.shift:
        print(f"\nrobust (matched under every shift): {len(robust)} of {len(fsig)}; not robust: "
              f"{sorted(fsig[i]['id'] for i in set(range(len(fsig))) - robust)}")
    failed = False
    runs = [(extra, None) for extra in args.sparse] + [(path, path) for path in args.sparse_json]
    for extra, path in runs or [("--decimate 3 --feature-sensitivity 0.3", None)]:
        if path:
            sp = json.load(open(path))
            sp.setdefault("wall_s", float("nan"))
        else:
            sp = run(args.isocurate, args.input, args.spacing, extra)
        _, good = report(extra, full, fsig, load(sp), args, robust)
        failed |= not good
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
