"""scikit-learn's side of rf_compare.sh: median fit time of a
RandomForestClassifier on one CSV (label, f0..f583), single-threaded.

Run with Debian's /usr/bin/python3 (python3-sklearn).
usage: rf_sklearn.py FILE.csv TREES REPEATS
"""
import sys
import time

import numpy as np
from sklearn.ensemble import RandomForestClassifier


def main():
    path, trees, repeats = sys.argv[1], int(sys.argv[2]), int(sys.argv[3])
    data = np.loadtxt(path, delimiter=",", skiprows=1, dtype=np.float32)
    y, X = data[:, 0].astype(np.int64), data[:, 1:]
    seconds = []
    for r in range(repeats):
        # Breiman's forest, as agpush and ranger grow it: bootstrap, Gini,
        # floor(sqrt(d)) features per split, unlimited depth, 1-sample leaves.
        forest = RandomForestClassifier(n_estimators=trees, max_features="sqrt", max_depth=None,
                                        min_samples_leaf=1, bootstrap=True, n_jobs=1, random_state=r + 1)
        start = time.perf_counter()
        forest.fit(X, y)
        seconds.append(time.perf_counter() - start)
    print("%.4f" % sorted(seconds)[len(seconds) // 2])


if __name__ == "__main__":
    main()
