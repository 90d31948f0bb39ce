"""agpush's random forest on numpy matrices, with scikit-learn's conventions.

`RandomForestClassifier` and `RandomForestRegressor` take scikit-learn's
parameter names and defaults where they mean the same thing, and work inside
`sklearn.model_selection.cross_val_score` and `sklearn.pipeline.Pipeline`.
scikit-learn is not needed: when it is installed the estimators derive from
its `BaseEstimator` and mixins (so `clone`, `score`, tags and feature-name
checks are scikit-learn's own); without it they carry the same parameter
handling themselves.

What differs from scikit-learn, and why:

* ``random_state=None`` means seed 0, not a fresh seed each fit: agpush never
  seeds from the clock, so two fits of the same data give the same forest.
* Every tree is grown on a bootstrap sample (scikit-learn's ``bootstrap=True``)
  with the Gini criterion (classification) or variance reduction
  (regression); there are no ``bootstrap``, ``criterion`` or ``sample_weight``
  parameters.
* Features are float32 inside the forest, as in scikit-learn's trees.
"""

import numbers
import pickle  # noqa: F401  (pickling goes through __getstate__)
import warnings

import numpy as np

from . import _core

try:  # scikit-learn is optional; its base classes when present
    from sklearn.base import BaseEstimator as _Base
    from sklearn.base import ClassifierMixin as _ClassifierMixin
    from sklearn.base import RegressorMixin as _RegressorMixin
    from sklearn.exceptions import DataConversionWarning
    from sklearn.exceptions import NotFittedError

    _HAVE_SKLEARN = True
except ImportError:  # pragma: no cover - exercised by the no-sklearn test
    _HAVE_SKLEARN = False

    class NotFittedError(ValueError, AttributeError):
        """Raised when an estimator is used before `fit` (as scikit-learn's)."""

    class DataConversionWarning(UserWarning):
        """Warns that input data was converted (as scikit-learn's)."""

    class _Base:
        """get_params / set_params / repr from the __init__ signature."""

        @classmethod
        def _get_param_names(cls):
            import inspect

            signature = inspect.signature(cls.__init__)
            return sorted(p.name for p in signature.parameters.values() if p.name != "self")

        def get_params(self, deep=True):
            return {name: getattr(self, name) for name in self._get_param_names()}

        def set_params(self, **params):
            valid = self._get_param_names()
            for key, value in params.items():
                if key not in valid:
                    raise ValueError(
                        f"Invalid parameter {key!r} for estimator {type(self).__name__}. "
                        f"Valid parameters are: {valid!r}."
                    )
                setattr(self, key, value)
            return self

        def __repr__(self):
            args = ", ".join(f"{k}={v!r}" for k, v in self.get_params().items())
            return f"{type(self).__name__}({args})"

    class _ClassifierMixin:
        _estimator_type = "classifier"

        def score(self, X, y):
            return float(np.mean(self.predict(X) == np.asarray(y)))

    class _RegressorMixin:
        _estimator_type = "regressor"

        def score(self, X, y):
            y = np.asarray(y, dtype=float)
            residual = np.sum((y - self.predict(X)) ** 2)
            total = np.sum((y - y.mean()) ** 2)
            return float(1 - residual / total) if total > 0 else 0.0


__all__ = ["RandomForestClassifier", "RandomForestRegressor", "NotFittedError", "permutation_importances"]


def _check_X(estimator, X, reset):
    """X as a C-contiguous float32 (n, d) array, checked as scikit-learn does."""
    if hasattr(X, "toarray") or type(X).__module__.startswith("scipy.sparse"):
        raise TypeError(
            "A sparse matrix was passed, but dense data is required. Use X.toarray() to convert to a dense numpy array."
        )
    names = None
    columns = getattr(X, "columns", None)
    if columns is not None and all(isinstance(c, str) for c in columns):
        names = np.asarray(list(columns), dtype=object)
    array = np.asarray(X)
    if np.iscomplexobj(array):
        raise ValueError("Complex data not supported")
    if array.dtype == object or array.dtype.kind in "USV":
        array = array.astype(np.float64)  # a TypeError/ValueError naming the bad element
    if array.ndim != 2:
        raise ValueError(
            f"Expected 2D array, got {array.ndim}D array instead: X must be (n_samples, n_features). "
            "Reshape your data either using array.reshape(-1, 1) if your data has a single feature or "
            "array.reshape(1, -1) if it contains a single sample."
        )
    if array.shape[0] < 1:
        raise ValueError(f"Found array with 0 sample(s) (shape={array.shape}) while a minimum of 1 is required.")
    if array.shape[1] < 1:
        raise ValueError(f"Found array with 0 feature(s) (shape={array.shape}) while a minimum of 1 is required.")
    array = np.ascontiguousarray(array, dtype=np.float32)
    if not np.isfinite(array).all():
        raise ValueError("Input X contains NaN, infinity or a value too large for dtype('float32').")
    if reset:
        estimator.n_features_in_ = array.shape[1]
        if names is not None:
            estimator.feature_names_in_ = names
        elif hasattr(estimator, "feature_names_in_"):
            del estimator.feature_names_in_
    else:
        fitted_names = getattr(estimator, "feature_names_in_", None)
        if fitted_names is not None and names is not None and list(fitted_names) != list(names):
            raise ValueError("The feature names should match those that were passed during fit.")
        if fitted_names is not None and names is None:
            warnings.warn(f"X does not have valid feature names, but {type(estimator).__name__} was fitted with feature names")
        if fitted_names is None and names is not None:
            warnings.warn(f"X has feature names, but {type(estimator).__name__} was fitted without feature names")
        if array.shape[1] != estimator.n_features_in_:
            raise ValueError(
                f"X has {array.shape[1]} features, but {type(estimator).__name__} is expecting "
                f"{estimator.n_features_in_} features as input."
            )
    return array


def _check_y(y, n_samples):
    if y is None:
        raise ValueError("requires y to be passed, but the target y is None")
    y = np.asarray(y)
    if y.ndim == 2 and y.shape[1] == 1:
        warnings.warn(
            "A column-vector y was passed when a 1d array was expected. Please change the shape of y to "
            "(n_samples,), for example using ravel().",
            DataConversionWarning,
            stacklevel=3,
        )
        y = y.ravel()
    if y.ndim != 1:
        raise ValueError(f"y should be a 1d array, got an array of shape {y.shape} instead.")
    if y.shape[0] != n_samples:
        raise ValueError(f"Found input variables with inconsistent numbers of samples: X has {n_samples}, y has {y.shape[0]}")
    if n_samples < 2:
        raise ValueError(f"n_samples={n_samples}: a forest needs at least 2 samples")
    return y


def _seed(random_state):
    if random_state is None:
        return 0
    if isinstance(random_state, np.random.RandomState):
        return int(random_state.randint(np.iinfo(np.int32).max))
    if isinstance(random_state, numbers.Integral) and not isinstance(random_state, bool) and random_state >= 0:
        return int(random_state)
    raise ValueError(f"random_state must be None, a non-negative int or a numpy RandomState, got {random_state!r}")


def _threads(n_jobs):
    if n_jobs is None:
        return 1
    if isinstance(n_jobs, numbers.Integral) and not isinstance(n_jobs, bool):
        if n_jobs == -1:
            return 0  # every core
        if n_jobs >= 1:
            return int(n_jobs)
    raise ValueError(f"n_jobs must be None, -1 or a positive int, got {n_jobs!r}")


def _whole(value, name, minimum, allow_none=False):
    if value is None and allow_none:
        return 0
    if isinstance(value, numbers.Integral) and not isinstance(value, bool) and value >= minimum:
        return int(value)
    raise ValueError(f"{name} must be an int >= {minimum}{' or None' if allow_none else ''}, got {value!r}")


def _mtry(max_features, n_features):
    if max_features is None:
        return n_features
    if isinstance(max_features, str):
        if max_features == "sqrt":
            return max(1, int(np.sqrt(n_features)))
        if max_features == "log2":
            return max(1, int(np.log2(n_features)))
    elif isinstance(max_features, numbers.Integral) and not isinstance(max_features, bool):
        if 1 <= max_features <= n_features:
            return int(max_features)
    elif isinstance(max_features, numbers.Real) and 0.0 < max_features <= 1.0:
        return max(1, int(max_features * n_features))
    raise ValueError(
        f"max_features must be 'sqrt', 'log2', None, an int in [1, {n_features}] or a float in (0, 1], "
        f"got {max_features!r}"
    )


class _Forest(_Base):
    def _options(self, n_features):
        return dict(
            trees=_whole(self.n_estimators, "n_estimators", 1),
            max_depth=_whole(self.max_depth, "max_depth", 1, allow_none=True),
            min_samples_per_node=_whole(self.min_samples_split, "min_samples_split", 2),
            mtry=_mtry(self.max_features, n_features),
            threads=_threads(self.n_jobs),
            seed=_seed(self.random_state),
            importance=bool(self.compute_importances),
        )

    def _fitted(self):
        if getattr(self, "forest_", None) is None:
            raise NotFittedError(
                f"This {type(self).__name__} instance is not fitted yet. Call 'fit' with appropriate arguments "
                "before using this estimator."
            )
        return self.forest_

    @property
    def feature_importances_(self):
        """Impurity importance per feature (mean decrease in Gini or variance,
        normalised to sum 1, as scikit-learn's); needs compute_importances."""
        forest = self._fitted()
        if not self.compute_importances:
            raise AttributeError("feature_importances_ needs compute_importances=True")
        return forest.importance("impurity")

    def permutation_importances(self):
        """Breiman's out-of-bag permutation importance per feature.

        Returns
        -------
        numpy.ndarray of shape (n_features_in_,)
            The mean over trees of the increase in out-of-bag error when the
            feature is permuted (raw, not normalised; can be negative).
        """
        forest = self._fitted()
        if not self.compute_importances:
            raise AttributeError("permutation_importances needs compute_importances=True")
        return forest.importance("permutation")

    def __getstate__(self):
        state = dict(self.__dict__)
        if state.get("forest_") is not None:
            state["forest_"] = state["forest_"].to_bytes()
        return state

    def __setstate__(self, state):
        if isinstance(state.get("forest_"), bytes):
            state = dict(state)
            state["forest_"] = _core._forest_from_bytes(state["forest_"])
        self.__dict__.update(state)

    def _more_tags(self):
        return {"allow_nan": False, "requires_y": True}


class RandomForestClassifier(_ClassifierMixin, _Forest):
    """agpush's random-forest classifier (Gini splits on bootstrap samples).

    Parameters
    ----------
    n_estimators : int, default=100
        Trees in the forest.
    max_features : {"sqrt", "log2"}, int, float or None, default="sqrt"
        Features tried at each split, as in scikit-learn (None: all).
    max_depth : int or None, default=None
        Deepest level a tree may reach; None grows until the leaves are pure.
    min_samples_split : int, default=2
        A node with fewer (bootstrap) samples is not split.
    random_state : int, numpy.random.RandomState or None, default=None
        Seed of the forest; None is seed 0 (agpush never seeds from the clock).
    n_jobs : int or None, default=None
        Threads growing the trees and predicting: None is 1, -1 every core.
        The forest does not depend on it.
    compute_importances : bool, default=True
        Compute impurity and permutation importances while training (about
        1.1-1.5x the fit time); False makes `feature_importances_` unavailable.

    Attributes
    ----------
    classes_ : numpy.ndarray of shape (n_classes,)
        The class labels, sorted.
    n_features_in_ : int
    feature_names_in_ : numpy.ndarray of str, when X had string column names
    feature_importances_ : numpy.ndarray of shape (n_features_in_,)
    """

    def __init__(self, n_estimators=100, *, max_features="sqrt", max_depth=None, min_samples_split=2,
                 random_state=None, n_jobs=None, compute_importances=True):
        self.n_estimators = n_estimators
        self.max_features = max_features
        self.max_depth = max_depth
        self.min_samples_split = min_samples_split
        self.random_state = random_state
        self.n_jobs = n_jobs
        self.compute_importances = compute_importances

    def fit(self, X, y):
        """Grows the forest.

        Parameters
        ----------
        X : array-like of shape (n_samples, n_features)
            Finite real features.
        y : array-like of shape (n_samples,)
            Class labels (numbers or strings).

        Returns
        -------
        self
        """
        X = _check_X(self, X, reset=True)
        y = _check_y(y, X.shape[0])
        if y.dtype.kind == "f" and not np.all(np.mod(y, 1) == 0):
            raise ValueError("Unknown label type: 'continuous'. A classifier needs class labels, not real targets.")
        if y.dtype.kind == "O":
            y = y.astype(str)
        self.classes_, encoded = np.unique(y, return_inverse=True)
        if len(self.classes_) < 2:
            raise ValueError(
                f"Classifier can't train when only one class is present: y holds only {self.classes_[0]!r}."
            )
        options = self._options(X.shape[1])
        self.forest_ = _core._train_classifier(X, encoded.astype(np.int32).tolist(), len(self.classes_), **options)
        return self

    def predict_proba(self, X):
        """Vote fractions.

        Parameters
        ----------
        X : array-like of shape (n_samples, n_features_in_)

        Returns
        -------
        numpy.ndarray of shape (n_samples, n_classes)
            Per row, the fraction of trees voting for each class of `classes_`.
        """
        forest = self._fitted()
        return forest.predict_proba(_check_X(self, X, reset=False))

    def predict(self, X):
        """The class with the most votes (ties to the first in `classes_`).

        Parameters
        ----------
        X : array-like of shape (n_samples, n_features_in_)

        Returns
        -------
        numpy.ndarray of shape (n_samples,)
        """
        proba = self.predict_proba(X)
        return self.classes_[np.argmax(proba, axis=1)]


class RandomForestRegressor(_RegressorMixin, _Forest):
    """agpush's random-forest regressor (variance-reduction splits, leaves hold
    the mean target of their bootstrap rows).

    Parameters
    ----------
    n_estimators : int, default=100
    max_features : {"sqrt", "log2"}, int, float or None, default=1.0
        Features tried at each split; scikit-learn's regressor default, all.
    max_depth : int or None, default=None
    min_samples_split : int, default=2
    random_state : int, numpy.random.RandomState or None, default=None
        None is seed 0.
    n_jobs : int or None, default=None
    compute_importances : bool, default=True

    Attributes
    ----------
    n_features_in_ : int
    feature_importances_ : numpy.ndarray of shape (n_features_in_,)
    """

    def __init__(self, n_estimators=100, *, max_features=1.0, max_depth=None, min_samples_split=2,
                 random_state=None, n_jobs=None, compute_importances=True):
        self.n_estimators = n_estimators
        self.max_features = max_features
        self.max_depth = max_depth
        self.min_samples_split = min_samples_split
        self.random_state = random_state
        self.n_jobs = n_jobs
        self.compute_importances = compute_importances

    def fit(self, X, y):
        """Grows the forest.

        Parameters
        ----------
        X : array-like of shape (n_samples, n_features)
        y : array-like of shape (n_samples,)
            Finite real targets.

        Returns
        -------
        self
        """
        X = _check_X(self, X, reset=True)
        y = _check_y(y, X.shape[0]).astype(np.float64)
        if not np.isfinite(y).all():
            raise ValueError("Input y contains NaN, infinity or a value too large for dtype('float64').")
        self.forest_ = _core._train_regressor(X, y, **self._options(X.shape[1]))
        return self

    def predict(self, X):
        """The mean of the trees' predictions.

        Parameters
        ----------
        X : array-like of shape (n_samples, n_features_in_)

        Returns
        -------
        numpy.ndarray of shape (n_samples,)
        """
        forest = self._fitted()
        return forest.predict_value(_check_X(self, X, reset=False))


def permutation_importances(estimator):
    """An estimator's out-of-bag permutation importances (see
    RandomForestClassifier.permutation_importances).

    Parameters
    ----------
    estimator : RandomForestClassifier or RandomForestRegressor, fitted

    Returns
    -------
    numpy.ndarray of shape (n_features_in_,)
    """
    return estimator.permutation_importances()
