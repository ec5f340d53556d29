"""The golden helper itself: tolerances, dropped keys, missing/extra keys, update mode."""

import pytest

from tests.golden import check_golden, flatten


def test_flatten_drops_big_arrays_and_globs():
    flat = flatten({"a": {"omega": list(range(50)), "x": [1, 2]}, "b": [{"c": 1}], "d": 3},
                   drop=["d"])
    assert flat == {"a.x": [1, 2], "b.0.c": 1}


def test_tolerances_missing_and_update(tmp_path, monkeypatch):
    monkeypatch.setenv("FQCHECK_UPDATE_GOLDEN", "1")
    golden = {"fit": {"omega": 20.4, "name": "col"}, "n": 3}
    with pytest.raises(AssertionError, match=r"golden file .*g\.json rewritten"):
        check_golden(golden, "g", directory=tmp_path)  # a rewrite fails, naming the file
    check_golden(golden, "g", directory=tmp_path)  # unchanged: nothing rewritten, passes
    with pytest.raises(AssertionError, match="rewritten"):
        check_golden({**golden, "n": 4}, "g", directory=tmp_path)  # changed: fails again
    with pytest.raises(AssertionError, match="rewritten"):
        check_golden(golden, "g", directory=tmp_path)  # and back
    monkeypatch.delenv("FQCHECK_UPDATE_GOLDEN")
    check_golden({"fit": {"omega": 20.41, "name": "col"}, "n": 3}, "g",
                 {"fit.omega": (1e-3, 0.0)}, directory=tmp_path)
    with pytest.raises(AssertionError, match=r"fit\.omega"):
        check_golden({"fit": {"omega": 20.5, "name": "col"}, "n": 3}, "g",
                     {"fit.*": (1e-3, 0.0)}, directory=tmp_path)
    with pytest.raises(AssertionError, match="missing key n"):
        check_golden({"fit": {"omega": 20.4, "name": "col"}}, "g", directory=tmp_path)
    with pytest.raises(AssertionError, match="no golden file"):
        check_golden({}, "absent", directory=tmp_path)
