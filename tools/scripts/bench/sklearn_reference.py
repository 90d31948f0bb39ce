"""Exports scikit-learn's bundled digits, breast_cancer and wine datasets
(UCI, see tests/data/sklearn/README.md) into tests/data/sklearn/, with the fold
assignment of 10 x 10 stratified cross-validation and the accuracy of
scikit-learn's RandomForestClassifier on exactly those folds. The agpush
forest's accuracy test (tests/learning/forest_accuracy_test.cc) trains on the
same folds and compares with the stored numbers, so CI needs no scikit-learn.

Run with Debian's /usr/bin/python3 (python3-sklearn):
  /usr/bin/python3 tools/scripts/bench/sklearn_reference.py [OUT_DIR] [--jobs N]
OUT_DIR defaults to tests/data/sklearn beside this checkout.

Files per dataset NAME:
  NAME.csv        label,f0,...,f{d-1}; features as scikit-learn ships them
                  (%.9g, so float32 reads them back exactly)
  NAME_folds.csv  trial0,...,trial9: the test fold (0..9) of each row in
                  each trial; StratifiedKFold(10, shuffle=True,
                  random_state=trial)
and reference.csv: dataset,rows,features,classes,trials,folds,
  sklearn_accuracy (correct / predictions pooled over all 100 fits),
  sklearn_fold_mean (mean of the 100 per-fold accuracies), sklearn_version.
"""
import os
import sys
import time

import numpy as np
import sklearn
from sklearn.datasets import load_breast_cancer, load_digits, load_wine
from sklearn.ensemble import RandomForestClassifier
from sklearn.model_selection import StratifiedKFold

TRIALS = 10
FOLDS = 10
TREES = 500


def export(name, data, out_dir, jobs):
    X = data.data.astype(np.float32)
    y = data.target.astype(np.int64)
    n, d = X.shape
    with open(os.path.join(out_dir, name + ".csv"), "w") as f:
        f.write("label," + ",".join("f%d" % j for j in range(d)) + "\n")
        for i in range(n):
            f.write("%d," % y[i] + ",".join("%.9g" % v for v in X[i]) + "\n")
    fold_of = np.zeros((n, TRIALS), dtype=np.int64)
    correct = 0
    fold_accuracies = []
    start = time.time()
    for trial in range(TRIALS):
        splitter = StratifiedKFold(n_splits=FOLDS, shuffle=True, random_state=trial)
        for fold, (train, test) in enumerate(splitter.split(X, y)):
            fold_of[test, trial] = fold
            forest = RandomForestClassifier(n_estimators=TREES, max_features="sqrt", bootstrap=True,
                                            min_samples_leaf=1, n_jobs=jobs,
                                            random_state=trial * FOLDS + fold)
            forest.fit(X[train], y[train])
            hits = int((forest.predict(X[test]) == y[test]).sum())
            correct += hits
            fold_accuracies.append(hits / len(test))
    with open(os.path.join(out_dir, name + "_folds.csv"), "w") as f:
        f.write(",".join("trial%d" % t for t in range(TRIALS)) + "\n")
        for i in range(n):
            f.write(",".join(str(v) for v in fold_of[i]) + "\n")
    accuracy = correct / (n * TRIALS)
    print("%s: %d x %d, %d classes: accuracy %.4f (fold mean %.4f), %.0f s" %
          (name, n, d, len(set(y)), accuracy, np.mean(fold_accuracies), time.time() - start), file=sys.stderr)
    return "%s,%d,%d,%d,%d,%d,%.6f,%.6f,%s\n" % (name, n, d, len(set(y)), TRIALS, FOLDS, accuracy,
                                               np.mean(fold_accuracies), sklearn.__version__)


def main():
    args = sys.argv[1:]
    jobs = 1
    if "--jobs" in args:
        i = args.index("--jobs")
        jobs = int(args[i + 1])
        del args[i:i + 2]
    here = os.path.dirname(os.path.abspath(__file__))
    out_dir = args[0] if args else os.path.join(here, "..", "..", "..", "tests", "data", "sklearn")
    os.makedirs(out_dir, exist_ok=True)
    rows = ["dataset,rows,features,classes,trials,folds,sklearn_accuracy,sklearn_fold_mean,sklearn_version\n"]
    for name, loader in (("wine", load_wine), ("breast_cancer", load_breast_cancer), ("digits", load_digits)):
        rows.append(export(name, loader(), out_dir, jobs))
    with open(os.path.join(out_dir, "reference.csv"), "w") as f:
        f.writelines(rows)


if __name__ == "__main__":
    main()
