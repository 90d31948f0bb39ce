#!/usr/bin/env python3
"""agpush.RandomForestClassifier against sklearn.ensemble.RandomForestClassifier
with the same settings, in one process: fit time, predict time, accuracy.

Usage: PYTHONPATH=build/python tools/scripts/bench/sklearn_forest.py [DATASET] [--trees 100] [--jobs 2] [--rounds 3]

Data: scikit-learn's digits (1 797 × 64, the first 1 200 rows train) and a
10 000 × 584 matrix: agosf-3 rows of DATASET's stored features (a tar dataset
from generate --features agosf-3; the next 5 000 rows test), or, without
DATASET, make_classification with 584 features. Times are the median of
`rounds`; the ratio is agpush / scikit-learn (below 1: agpush is faster)."""
import argparse
import statistics
import time

import numpy as np
from sklearn.datasets import load_digits, make_classification
from sklearn.ensemble import RandomForestClassifier as SkForest

import agpush


def timed(f, rounds):
    times, out = [], None
    for _ in range(rounds):
        start = time.perf_counter()
        out = f()
        times.append(time.perf_counter() - start)
    return statistics.median(times), out


def compare(name, X, y, Xt, yt, args):
    row = [name, f"{X.shape[0]}x{X.shape[1]}"]
    accuracy = []
    fits = []
    for make in (lambda: agpush.RandomForestClassifier(args.trees, random_state=1, n_jobs=args.jobs),
                 lambda: SkForest(args.trees, random_state=1, n_jobs=args.jobs)):
        fit_s, model = timed(lambda: make().fit(X, y), args.rounds)
        predict_s, predicted = timed(lambda: model.predict(Xt), args.rounds)
        fits.append((fit_s, predict_s))
        accuracy.append(float(np.mean(predicted == yt)))
        row += [f"{fit_s:.3f}", f"{predict_s:.3f}", f"{accuracy[-1]:.4f}"]
    row += [f"{fits[0][0] / fits[1][0]:.2f}", f"{fits[0][1] / fits[1][1]:.2f}", f"{100 * (accuracy[0] - accuracy[1]):+.2f}"]
    return row


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("dataset", nargs="?")
    p.add_argument("--trees", type=int, default=100)
    p.add_argument("--jobs", type=int, default=2)
    p.add_argument("--rounds", type=int, default=3)
    args = p.parse_args()
    rows = []
    X, y = load_digits(return_X_y=True)
    rows.append(compare("digits", X[:1200], y[:1200], X[1200:], y[1200:], args))
    if args.dataset:
        X, y, _ = agpush.Dataset(args.dataset).features("agosf-3")
        source = "agosf-3"
    else:
        X, y = make_classification(15000, 584, n_informative=40, n_classes=4, random_state=0)
        source = "synthetic"
    rows.append(compare(source, X[:10000], y[:10000], X[10000:15000], y[10000:15000], args))
    header = ["data", "train", "agpush fit s", "predict s", "accuracy", "sklearn fit s", "predict s", "accuracy",
              "fit x", "predict x", "accuracy diff (points)"]
    print("| " + " | ".join(header) + " |")
    print("|" + "---|" * len(header))
    for r in rows:
        print("| " + " | ".join(r) + " |")
    print(f"\n{args.trees} trees, n_jobs={args.jobs}, median of {args.rounds}; predict on the rows after the training ones")


if __name__ == "__main__":
    main()
