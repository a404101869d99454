"""Shared set-up of the Python tests: the build tree's leeway package and the CLI.

ctest sets PYTHONPATH to <build>/python and LEEWAY_BINARY to the CLI; run by hand:
    PYTHONPATH=build/python LEEWAY_BINARY=build/leeway /usr/bin/python3 -m pytest tests/python
"""

import os
import pathlib
import shutil

import pytest

SOURCE_DIR = pathlib.Path(os.environ.get("LEEWAY_SOURCE_DIR", pathlib.Path(__file__).resolve().parents[2]))


@pytest.fixture(scope="session")
def leeway_binary():
    b = os.environ.get("LEEWAY_BINARY") or shutil.which("leeway")
    if not b or not os.path.exists(b):
        pytest.fail("the leeway CLI is needed: set LEEWAY_BINARY (ctest does)")
    return b


@pytest.fixture(scope="session")
def source_dir():
    return SOURCE_DIR
