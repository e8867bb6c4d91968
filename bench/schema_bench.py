"""make bench: how long the preview's parameter schema takes to build (what
`limner serve` does after every edit, and what Scene.schema() returns).

    python3 bench/schema_bench.py build/python [OTHER_BUILD/python …]

Each module folder is timed in a process of its own, the folders taking turns
round after round, so that two builds (before and after a change) are compared
in one run under the same load: for the demo, the painterly still life and
the helmet with its styles, the best of a few calls of Scene.schema() after
one untimed one (the first loads the meshes), the median over the rounds.
"""
import json
import os
import statistics
import subprocess
import sys

SCENES = [None, "examples/painterly/still-life.json", "examples/assets/helmet-styles.json"]
ROUNDS = 7
CALLS = 5

CHILD = r"""
import json, sys, time
sys.path.insert(0, sys.argv[1])
import limner
out = {}
for source in json.loads(sys.argv[2]):
    scene = limner.Scene(source)
    scene.schema()
    times = []
    for _ in range(int(sys.argv[3])):
        start = time.perf_counter()
        entries = scene.schema()
        times.append(time.perf_counter() - start)
    out[str(source)] = {"ms": 1000 * min(times), "entries": len(entries)}
print(json.dumps(out))
"""


def main():
    folders = sys.argv[1:] or ["build/python"]
    root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    results = {folder: {} for folder in folders}
    for _ in range(ROUNDS):
        for folder in folders:
            output = subprocess.run([sys.executable, "-c", CHILD, os.path.abspath(folder), json.dumps(SCENES), str(CALLS)],
                                    cwd=root, check=True, capture_output=True, text=True).stdout
            for scene, figures in json.loads(output).items():
                results[folder].setdefault(scene, []).append(figures)
    print(f"{'scene':40} " + " ".join(f"{folder[-30:]:>30}" for folder in folders))
    for scene in results[folders[0]]:
        cells = []
        for folder in folders:
            runs = results[folder][scene]
            cells.append(f"{statistics.median(r['ms'] for r in runs):9.1f} ms, {runs[0]['entries']:4} entries")
        print(f"{scene[-40:]:40} " + " ".join(f"{cell:>30}" for cell in cells))
    if len(folders) == 2:
        for scene in results[folders[0]]:
            a = statistics.median(r["ms"] for r in results[folders[0]][scene])
            b = statistics.median(r["ms"] for r in results[folders[1]][scene])
            print(f"{scene[-40:]:40} {folders[0]} / {folders[1]}: {a / b:.1f}x")


if __name__ == "__main__":
    main()
