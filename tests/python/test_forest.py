"""agpush.RandomForestClassifier / RandomForestRegressor: scikit-learn's
conventions (check_estimator, cross_val_score, Pipeline, pickling), the same
forest as the C++ one, and scikit-learn-style errors, with and without
scikit-learn importable."""
import os
import pickle
import subprocess
import sys
import warnings

import numpy as np
import pytest

import agpush

sklearn = pytest.importorskip("sklearn")
from sklearn.datasets import load_digits, make_regression  # noqa: E402
from sklearn.model_selection import cross_val_score  # noqa: E402
from sklearn.pipeline import make_pipeline  # noqa: E402
from sklearn.preprocessing import StandardScaler  # noqa: E402
from sklearn.utils.estimator_checks import check_estimator  # noqa: E402


def failed_checks(estimator):
    failed = []
    for est, check in check_estimator(estimator, generate_only=True):
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            try:
                check(est)
            except Exception as e:  # noqa: BLE001 - the check's own report
                failed.append((getattr(check, "func", check).__name__, repr(e)[:300]))
    return failed


def test_every_check_estimator_check_passes():
    assert failed_checks(agpush.RandomForestClassifier(n_estimators=10)) == []
    assert failed_checks(agpush.RandomForestRegressor(n_estimators=10)) == []


def digits():
    X, y = load_digits(return_X_y=True)
    return X[:1200], y[:1200], X[1200:], y[1200:]


def test_classifier_learns_digits_and_is_deterministic_and_picklable():
    X, y, Xt, yt = digits()
    a = agpush.RandomForestClassifier(n_estimators=60, random_state=5, n_jobs=2).fit(X, y)
    assert a.n_features_in_ == 64
    assert list(a.classes_) == list(range(10))
    assert a.score(Xt, yt) > 0.85
    b = agpush.RandomForestClassifier(n_estimators=60, random_state=5, n_jobs=1).fit(X, y)
    np.testing.assert_array_equal(a.predict_proba(Xt), b.predict_proba(Xt))  # threads change nothing
    c = pickle.loads(pickle.dumps(a))
    np.testing.assert_array_equal(c.predict_proba(Xt), a.predict_proba(Xt))
    imp = a.feature_importances_
    assert imp.shape == (64,) and abs(imp.sum() - 1) < 1e-5 and imp[0] == 0  # digits' pixel 0 is always 0
    assert a.permutation_importances().shape == (64,)
    # String labels come back as they went in.
    names = np.array(["even", "odd"])[y % 2]
    s = agpush.RandomForestClassifier(n_estimators=20).fit(X, names)
    assert set(s.predict(Xt)) <= {"even", "odd"} and list(s.classes_) == ["even", "odd"]


def test_cross_val_score_and_pipeline():
    X, y, _, _ = digits()
    scores = cross_val_score(agpush.RandomForestClassifier(n_estimators=30, random_state=1), X, y, cv=3)
    assert scores.shape == (3,) and scores.min() > 0.8
    pipe = make_pipeline(StandardScaler(), agpush.RandomForestClassifier(n_estimators=30, random_state=1)).fit(X, y)
    assert pipe.score(X, y) > 0.95
    Xr, yr = make_regression(n_samples=300, n_features=8, noise=0.1, random_state=0)
    r2 = cross_val_score(agpush.RandomForestRegressor(n_estimators=40, random_state=1), Xr, yr, cv=3)
    assert r2.min() > 0.5


def test_parameters_map_to_the_forest_s():
    X, y, Xt, _ = digits()
    # max_features: sklearn's words become agpush's mtry; an int is the same forest as its fraction.
    a = agpush.RandomForestClassifier(n_estimators=10, max_features=16, random_state=2).fit(X, y)
    b = agpush.RandomForestClassifier(n_estimators=10, max_features=0.25, random_state=2).fit(X, y)
    np.testing.assert_array_equal(a.predict_proba(Xt), b.predict_proba(Xt))
    c = agpush.RandomForestClassifier(n_estimators=10, max_features="sqrt", random_state=2).fit(X, y)
    d = agpush.RandomForestClassifier(n_estimators=10, max_features=8, random_state=2).fit(X, y)
    np.testing.assert_array_equal(c.predict_proba(Xt), d.predict_proba(Xt))
    stump = agpush.RandomForestClassifier(n_estimators=5, max_depth=1, random_state=2).fit(X, y)
    assert (stump.predict_proba(Xt) > 0).sum(axis=1).max() <= 2 * 5  # a stump's leaf pair per tree
    assert agpush.RandomForestClassifier().get_params()["n_estimators"] == 100
    assert agpush.RandomForestRegressor().get_params()["max_features"] == 1.0


def test_bad_input_gets_scikit_learn_style_errors():
    X, y, _, _ = digits()
    clf = agpush.RandomForestClassifier(n_estimators=5)
    with pytest.raises(agpush.NotFittedError, match="not fitted yet"):
        clf.predict(X)
    with pytest.raises(ValueError, match="inconsistent numbers of samples: X has 1200, y has 1199"):
        clf.fit(X, y[:-1])
    bad = X.copy()
    bad[3, 4] = np.nan
    with pytest.raises(ValueError, match="Input X contains NaN"):
        clf.fit(bad, y)
    with pytest.raises(ValueError, match="Expected 2D array, got 1D"):
        clf.fit(X[0], y[:64])
    with pytest.raises(ValueError, match="Unknown label type"):
        clf.fit(X, y + 0.5)
    with pytest.raises(ValueError, match="Invalid parameter 'trees'"):
        clf.set_params(trees=3)
    with pytest.raises(ValueError, match="max_features must be"):
        agpush.RandomForestClassifier(max_features="most").fit(X, y)
    clf.fit(X, y)
    with pytest.raises(ValueError, match="X has 63 features, but RandomForestClassifier is expecting 64"):
        clf.predict(X[:, 1:])
    with pytest.raises(TypeError, match="argument must be a string or a"):
        clf.fit(np.array([[{"a": 1}]] * 4, dtype=object), [0, 1, 0, 1])


def test_without_scikit_learn_the_same_errors_and_forest():
    # A child python where `import sklearn` fails: the fallback base classes.
    code = """
import sys
sys.modules["sklearn"] = None
import numpy as np, agpush
from agpush import forest
assert not forest._HAVE_SKLEARN
rng = np.random.RandomState(0)
X = rng.rand(200, 5); y = (X[:, 0] > 0.5).astype(int)
c = agpush.RandomForestClassifier(n_estimators=20, random_state=3).fit(X, y)
print(c.score(X, y), repr(c))
try:
    agpush.RandomForestRegressor().predict(X)
except agpush.NotFittedError as e:
    print("NotFittedError", isinstance(e, ValueError), isinstance(e, AttributeError))
try:
    c.set_params(bogus=1)
except ValueError as e:
    print("ValueError", "bogus" in str(e))
np.save(sys.argv[1], c.predict_proba(X))
"""
    out = os.path.join(os.environ["AGPUSH_PYTEST_DIR"], "no_sklearn_proba.npy")
    r = subprocess.run([sys.executable, "-c", code, out], capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    lines = r.stdout.splitlines()
    assert float(lines[0].split()[0]) > 0.95
    assert "RandomForestClassifier(" in lines[0] and "random_state=3" in lines[0]
    assert lines[1] == "NotFittedError True True"
    assert lines[2] == "ValueError True"
    rng = np.random.RandomState(0)
    X = rng.rand(200, 5)
    y = (X[:, 0] > 0.5).astype(int)
    with_sklearn = agpush.RandomForestClassifier(n_estimators=20, random_state=3).fit(X, y)
    np.testing.assert_array_equal(np.load(out), with_sklearn.predict_proba(X))
