"""Shared test setup: the mocap folder and @pytest.mark.needs("meo_fn", ...) for C functions that a
libmeo older than the binding's headers lacks (the test is skipped and says which are missing)."""
import os
import pathlib

import pytest

MOCAP = pathlib.Path(os.environ.get("MEO_MOCAP_DIR", pathlib.Path(__file__).resolve().parents[4] / "shared/data/mocap"))


def pytest_configure(config):
    config.addinivalue_line("markers", "needs(*functions): skip unless libmeo exports these C functions")


def pytest_collection_modifyitems(config, items):
    from meo import _lib

    for item in items:
        for mark in item.iter_markers("needs"):
            missing = [name for name in mark.args if not _lib.has(name)]
            if missing:
                item.add_marker(pytest.mark.skip(
                    reason=f"{_lib.LIBRARY_PATH} does not export {', '.join(missing)} (not implemented in this libmeo yet)"))


def strip_timings(report):
    """A report without its wall-clock "milliseconds" (the only field that differs between runs)."""
    return {k: v for k, v in report.items() if k != "milliseconds"}
