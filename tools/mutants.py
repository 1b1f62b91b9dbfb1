#!/usr/bin/env python3
"""mutants.py - plant each small bug of tests/mutants/list.txt, one at a
time, in a scratch copy of the tree; build; run every unit test (and the
golden cases the mutant names); print which tests catch it.

    tools/mutants.py [--only NAME]... [--markdown] [--keep]
    tools/mutants.py --check     every mutant's text found exactly once

A mutant is killed when at least one test fails (a failed check, a FAIL
line, a missing RESULT line, a crash, a non-zero status, a timeout).  One
that survives, or whose `from` text is not found exactly once, or that does
not build, makes the exit status 1.  The tree itself is never touched: the
copy lives in a temporary directory (--keep leaves it there).  Not part of
`make test`: it builds the library once per mutant (about half a minute a
mutant here)."""
import argparse
import fnmatch
import os
import re
import shutil
import subprocess
import sys
import tempfile
import time

TOP = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
LIST = os.path.join(TOP, "tests", "mutants", "list.txt")
UNIT_TIMEOUT_S = 300
GOLDEN_TIMEOUT_S = 120
SKIP_UNITS = {"test_plot"}  # 20 s of pictures; a mutant asks for it with `unit`


def parse(path):
    muts, cur = [], None
    with open(path, encoding="utf-8") as f:
        for n, line in enumerate(f, 1):
            line = line.rstrip("\n")
            if line.startswith("#"):
                continue
            if not line.strip():
                cur = None
                continue
            key, _, val = line.partition(" ")
            if key == "mutant":
                name, _, what = val.strip().partition(" ")
                cur = {"name": name, "what": what.strip(), "golden": [], "unit": [], "line": n}
                muts.append(cur)
            elif cur is None:
                sys.exit(f"{path}:{n}: '{key}' outside a mutant block")
            elif key in ("file", "from", "to"):
                cur[key] = val
            elif key in ("golden", "unit"):
                cur[key] += val.split()
            else:
                sys.exit(f"{path}:{n}: unknown key '{key}' (expected mutant, file, from, to, golden, unit)")
    for m in muts:
        for k in ("file", "from", "to"):
            if k not in m:
                sys.exit(f"{path}:{m['line']}: mutant {m['name']} has no '{k}' line")
    return muts


def run(cmd, cwd, timeout, env=None):
    try:
        p = subprocess.run(cmd, cwd=cwd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                           timeout=timeout, env=env)
        return p.returncode, p.stdout.decode("utf-8", "replace")
    except subprocess.TimeoutExpired as x:
        return "timeout", (x.stdout or b"").decode("utf-8", "replace")


def unit_failed(rc, out):
    """How a unit test's run failed, or None when it passed."""
    if rc == "timeout":
        return "timed out"
    res = re.findall(r"^RESULT (\d+) (\d+)", out, re.M)
    fails = len(re.findall(r"^FAIL", out, re.M))
    if not res:
        return f"no RESULT line (status {rc})"
    failed = max(int(res[-1][1]), fails)
    if failed:
        return f"{failed} failed"
    if rc != 0:
        return f"status {rc}"
    return None


def copy_tree(dst):
    def ignore(d, names):
        if os.path.samefile(d, TOP):
            return [n for n in names if n in (".git", "out")]
        return []
    shutil.copytree(TOP, dst, symlinks=True, ignore=ignore)


def main():
    ap = argparse.ArgumentParser(description="plant small bugs one at a time; report which tests catch them")
    ap.add_argument("--only", action="append", default=[], help="this mutant only (may repeat)")
    ap.add_argument("--markdown", action="store_true", help="also print the table as Markdown")
    ap.add_argument("--keep", action="store_true", help="keep the scratch tree")
    ap.add_argument("--check", action="store_true",
                    help="only check that every mutant's text is found exactly once (no build)")
    a = ap.parse_args()
    muts = parse(LIST)
    if a.check:
        stale = 0
        for m in muts:
            with open(os.path.join(TOP, m["file"]), encoding="utf-8") as f:
                n = f.read().count(m["from"])
            if n != 1:
                stale += 1
                print(f"{LIST}:{m['line']}: mutant {m['name']}: its `from` text is found {n} times "
                      f"in {m['file']} (expected once: update the list when the code moves)")
        print(f"mutants list: {len(muts) - stale} of {len(muts)} found once")
        return 1 if stale else 0
    if a.only:
        unknown = set(a.only) - {m["name"] for m in muts}
        if unknown:
            sys.exit(f"mutants.py: no mutant {', '.join(sorted(unknown))} in {LIST}")
        muts = [m for m in muts if m["name"] in a.only]
    scratch = tempfile.mkdtemp(prefix="trainsim-mutants-")
    tree = os.path.join(scratch, "tree")
    print(f"# scratch tree {tree}", flush=True)
    copy_tree(tree)
    rc, out = run(["make", "-j2", "all", "tests-bin"], tree, 1800)
    if rc != 0:
        print(out[-3000:])
        sys.exit("mutants.py: the unmutated tree does not build")
    goldens = sorted(d for d in os.listdir(os.path.join(tree, "tests", "golden"))
                     if os.path.isdir(os.path.join(tree, "tests", "golden", d)))
    rows, bad = [], 0
    t_all = time.time()
    for m in muts:
        t0 = time.time()
        path = os.path.join(tree, m["file"])
        with open(path, encoding="utf-8") as f:
            orig = f.read()
        count = orig.count(m["from"])
        if count != 1:
            rows.append((m, "STALE", f"`from` found {count} times in {m['file']}"))
            bad += 1
            print(f"{m['name']}: STALE ({count} matches)", flush=True)
            continue
        with open(path, "w", encoding="utf-8") as f:
            f.write(orig.replace(m["from"], m["to"]))
        killed = []
        try:
            rc, out = run(["make", "-j2", "all", "tests-bin"], tree, 1800)
            if rc != 0:
                rows.append((m, "NO BUILD", out.strip().splitlines()[-1] if out.strip() else ""))
                bad += 1
                print(f"{m['name']}: does not build", flush=True)
                continue
            bindir = os.path.join(tree, "build", "tests")
            units = sorted(n for n in os.listdir(bindir)
                           if n.startswith("test_") and not n.endswith(".d")
                           and os.access(os.path.join(bindir, n), os.X_OK))
            for u in units:
                if u in SKIP_UNITS and u not in m["unit"]:
                    continue
                rc, out = run([os.path.join(bindir, u)], tree, UNIT_TIMEOUT_S)
                why = unit_failed(rc, out)
                if why:
                    killed.append(f"{u} ({why})")
            want = [g for g in goldens if any(fnmatch.fnmatch(g, p) for p in m["golden"])]
            if want:
                nd = os.path.join(scratch, "numdiff")
                if not os.path.exists(nd):
                    subprocess.run(["cc", "-O2", "-o", nd, "tests/numdiff.c", "-lm"], cwd=tree, check=True)
                gk = []
                for g in want:
                    gs = os.path.join(scratch, "golden", g)
                    shutil.rmtree(gs, ignore_errors=True)
                    os.makedirs(gs)
                    rc, out = run(["sh", "tests/golden_case.sh", "build/trainsim", "", nd, gs,
                                   f"tests/golden/{g}/"], tree, GOLDEN_TIMEOUT_S)
                    if rc != 0:
                        gk.append(g)
                if gk:
                    killed.append("golden " + ", ".join(gk[:4]) + (f" (+{len(gk) - 4})" if len(gk) > 4 else ""))
        finally:
            with open(path, "w", encoding="utf-8") as f:
                f.write(orig)
        dt = time.time() - t0
        if killed:
            rows.append((m, "killed", "; ".join(killed)))
        else:
            rows.append((m, "SURVIVED", ""))
            bad += 1
        print(f"{m['name']}: {rows[-1][1]} in {dt:.0f} s  {rows[-1][2]}", flush=True)
    # restore the build of the unmutated tree is not needed: the copy goes away
    if not a.keep:
        shutil.rmtree(scratch, ignore_errors=True)
    nk = sum(1 for r in rows if r[1] == "killed")
    print(f"mutants: {nk} of {len(rows)} killed, {len(rows) - nk} not, in {time.time() - t_all:.0f} s")
    if a.markdown:
        print()
        print("| planted bug | file | caught by |")
        print("|---|---|---|")
        for m, status, by in rows:
            tests = by if status == "killed" else f"**{status}** {by}"
            print(f"| {m['what']} | `{m['file']}` | {tests} |")
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
