"""Actions and observations checked before they reach C++: a wrong shape,
a non-numeric dtype or a NaN is parkrl.InputError, never a crash."""
import numpy as np

from ._core import InputError


def float_array(x, shape, what):
    """`x` as a C-contiguous float32 array of `shape`, all finite."""
    a = np.asarray(x)
    if a.dtype.kind not in "fiub":
        raise InputError(f"{what} must be numbers, found dtype {a.dtype}")
    if a.shape != tuple(shape):
        raise InputError(f"{what} must have shape {tuple(shape)}, found {a.shape}")
    a = np.ascontiguousarray(a, dtype=np.float32)
    if not np.isfinite(a).all():
        raise InputError(f"{what} holds NaN or infinite values")
    return a
