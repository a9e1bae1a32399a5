"""Shared fixtures of the module's tests: the `smarm` binary to compare with, and its CSVs.

ctest runs these with /usr/bin/python3 -m pytest, PYTHONPATH=build/python and SMARM_BIN the
binary (tests/CMakeLists.txt).
"""
import csv
import io
import os
import subprocess

import pytest


@pytest.fixture(scope="session")
def smarm_bin():
    path = os.environ.get("SMARM_BIN")
    if not path or not os.access(path, os.X_OK):
        pytest.fail("SMARM_BIN must name the smarm binary the module is compared with")
    return path


def run_cli(smarm_bin, *args, check=True):
    """The binary's standard output (text); its standard error in the error when it fails."""
    done = subprocess.run([smarm_bin, *args], capture_output=True, text=True)
    if check and done.returncode != 0:
        raise AssertionError(f"smarm {' '.join(args)} failed ({done.returncode}): {done.stderr}")
    return done


def read_csv_text(text):
    """(header, rows of cells as text): the cells exactly as the CSV writes them."""
    rows = list(csv.reader(io.StringIO(text)))
    return rows[0], rows[1:]


def cell_text(value):
    """A value as core/io/csv.cpp writes a cell: 10 significant digits (%.10g), or nan."""
    return "nan" if value != value else "%.10g" % value


def time_text(value):
    """A time as the CSV writes it: the shortest text that reads back as the same double
    (std::to_chars: "0", "1.5"; Python's repr writes a whole number as "1.0")."""
    text = repr(float(value))
    return text[:-2] if text.endswith(".0") else text
