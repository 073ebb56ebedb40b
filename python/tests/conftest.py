# SPDX-License-Identifier: MIT
import os
import pathlib
import shutil

import numpy as np
import pytest
from hypothesis import HealthCheck, settings

# Arrays of floats make large examples; on a loaded shared machine generation is also slow.
# Neither says anything about the code under test.
settings.register_profile("splinekit", deadline=None, suppress_health_check=[
    HealthCheck.data_too_large, HealthCheck.too_slow, HealthCheck.filter_too_much])
settings.load_profile("splinekit")


@pytest.fixture
def rng():
    return np.random.default_rng(20261221)


def close(a, b, scale, ulps=64):
    """|a - b| <= ulps * eps * scale everywhere (NaN only where both are NaN)."""
    a, b = np.asarray(a, dtype=float), np.asarray(b, dtype=float)
    assert a.shape == b.shape, (a.shape, b.shape)
    assert np.array_equal(np.isnan(a), np.isnan(b))
    ok = ~np.isnan(a)
    err = np.abs(a[ok] - b[ok]).max(initial=0.0)
    assert err <= ulps * np.finfo(float).eps * scale, (err, scale)


def cli():
    """The splinekit CLI to cross-check against: $SPLINEKIT_CLI, the release or ci build of this
    checkout, or one on PATH; None when there is none (those tests skip)."""
    root = pathlib.Path(__file__).resolve().parents[2]
    for p in [os.environ.get("SPLINEKIT_CLI"), root / "build" / "release" / "bin" / "splinekit",
              root / "build" / "ci" / "bin" / "splinekit", shutil.which("splinekit")]:
        if p and pathlib.Path(p).exists():
            return str(p)
    return None
