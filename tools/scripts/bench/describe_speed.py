"""Describing against generating, before and after, in one run on one core.

  /usr/bin/python3 tools/scripts/bench/describe_speed.py [--before BUILD] [--after BUILD]
      [--samples 40] [--work DIR] [--paper]

BUILD is a build folder (its python/ and tools/agpush are used); --before is
optional: an older build, e.g. `git worktree add /tmp/old REV && cmake -S
/tmp/old -B /tmp/old/build -DCMAKE_BUILD_TYPE=Release && cmake --build
/tmp/old/build --target agpush agpush_python`. Each
build describes, on core 0 and in its own process, the first --samples valid
samples of two datasets: the one `agpush paper` writes and 200 samples of
scenarios/random.yaml (both made by the --after build unless WORK holds them).
Rows: each of the 17 Table II descriptors alone (its call includes the shared
normals and push), `action` alone (the shared part: kd-tree, normals, push),
and all 17 in one call, in ms per sample (median of the rounds). Generating is
timed as the whole `agpush generate --jobs 1` process with depth on the same
core, and the ratios are to it. --paper also times `agpush paper` (2 jobs).
"""
import argparse
import json
import os
import statistics
import subprocess
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.abspath(os.path.join(HERE, "..", "..", ".."))
PAPER = ["pfh-centroid+action", "pfh-contact", "gfpfh+action", "grsd+action", "vfh-origin", "vfh-origin+action",
         "vfh-contact", "vfh-contact+action", "agvfh", "non-agsf+action", "agsf", "omsegi-2", "omsegi-3",
         "non-agosf-2+action", "agosf-2", "non-agosf-3+action", "agosf-3"]
ROWS = PAPER + ["action", "all 17"]


def worker(dataset, samples, rounds):
    import agpush

    loaded = []
    for s in agpush.Dataset(dataset).iter_samples(valid_only=True):
        if s["cloud"] is None:
            continue
        loaded.append((s["cloud"][0], s["cloud"][1], s["trajectory"]))
        if len(loaded) == samples:
            break
    for points, viewpoint, trajectory in loaded[:2]:  # warm-up
        agpush.describe(points, viewpoint, trajectory=trajectory, descriptors=PAPER)
    out = {"points": sum(len(p) for p, _, _ in loaded) / len(loaded), "samples": len(loaded)}
    for row in ROWS:
        names = PAPER if row == "all 17" else [row]
        times = []
        for _ in range(rounds):
            start = time.perf_counter()
            for points, viewpoint, trajectory in loaded:
                agpush.describe(points, viewpoint, trajectory=trajectory, descriptors=names)
            times.append((time.perf_counter() - start) / len(loaded) * 1e3)
        out[row] = statistics.median(times)
    json.dump(out, sys.stdout)


def pinned(cmd, env=None):
    return subprocess.run(["taskset", "-c", "0"] + cmd, env=env, check=True, capture_output=True, text=True)


def measure(build, dataset, samples, rounds):
    env = dict(os.environ, PYTHONPATH=os.path.join(build, "python"), OMP_NUM_THREADS=os.environ.get("OMP_NUM_THREADS", ""))
    if not env["OMP_NUM_THREADS"]:
        del env["OMP_NUM_THREADS"]
    r = pinned([sys.executable, __file__, "--worker", dataset, str(samples), str(rounds)], env)
    return json.loads(r.stdout)


def timed(cmd, pin=True):
    start = time.perf_counter()
    (pinned if pin else lambda c: subprocess.run(c, check=True, capture_output=True, text=True))(cmd)
    return time.perf_counter() - start


def main():
    if len(sys.argv) > 1 and sys.argv[1] == "--worker":
        worker(sys.argv[2], int(sys.argv[3]), int(sys.argv[4]))
        return
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--before")
    ap.add_argument("--after", default=os.path.join(ROOT, "build"))
    ap.add_argument("--samples", type=int, default=40)
    ap.add_argument("--rounds", type=int, default=3)
    ap.add_argument("--work")
    ap.add_argument("--paper", action="store_true", help="also time `agpush paper` with each build")
    a = ap.parse_args()
    work = a.work or tempfile.mkdtemp(prefix="describe-speed-")
    after_bin = os.path.join(a.after, "tools", "agpush")
    paper_dir, random_dir = os.path.join(work, "paper"), os.path.join(work, "random")
    if not os.path.exists(os.path.join(paper_dir, "dataset", "dataset.complete")):
        subprocess.run([after_bin, "paper", "--out", paper_dir, "--no-cache", "--no-figures"], check=True,
                       capture_output=True)
    gen_dir = os.path.join(work, "gen")
    subprocess.run(["rm", "-rf", gen_dir], check=True)
    gen_s = timed([after_bin, "generate", os.path.join(ROOT, "scenarios", "random.yaml"), "--count", "200", "--jobs", "1",
                   "--out", gen_dir])
    if not os.path.exists(os.path.join(random_dir, "dataset.complete")):
        subprocess.run(["cp", "-r", gen_dir, random_dir], check=True)
    gen_ms = gen_s / 200 * 1e3

    builds = [("before", a.before)] if a.before else []
    builds.append(("after", a.after))
    results = {}
    for name, dataset in (("paper", os.path.join(paper_dir, "dataset")), ("random", random_dir)):
        for label, build in builds:
            results[(name, label)] = measure(build, dataset, a.samples, a.rounds)

    print(f"generating a sample of random.yaml with depth, one core: {gen_ms:.1f} ms (200 samples, whole process)")
    for name in ("paper", "random"):
        r = results[(name, "after")]
        print(f"\n{name}: first {r['samples']} valid samples, {r['points']:.0f} points on average; ms per sample "
              f"(x = ratio to generating)")
        head = f"{'descriptor':<22}"
        for label, _ in builds:
            head += f"{label + ' ms':>11}{label + ' x':>10}"
        if a.before:
            head += f"{'speed-up':>10}"
        print(head)
        for row in ROWS:
            line = f"{('(shared) ' if row == 'action' else '') + row:<22}"
            for label, _ in builds:
                v = results[(name, label)][row]
                line += f"{v:>11.2f}{v / gen_ms:>10.2f}"
            if a.before:
                line += f"{results[(name, 'before')][row] / results[(name, 'after')][row]:>10.2f}"
            print(line)
    if a.paper:
        print(f"\n{'agpush paper (2 jobs, --no-cache)':<36}{'seconds':>10}")
        for label, build in builds:
            out = os.path.join(work, "paper-" + label)
            subprocess.run(["rm", "-rf", out], check=True)
            s = timed([os.path.join(build, "tools", "agpush"), "paper", "--out", out, "--no-cache", "--no-figures"],
                      pin=False)
            print(f"{label:<36}{s:>10.1f}")


if __name__ == "__main__":
    main()
