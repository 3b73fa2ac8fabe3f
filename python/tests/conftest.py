"""Shared fixtures of the bindings' tests: the source tree, the `mcid` executable to compare
against, and the TALOS model."""
import json
import os
import subprocess

import pytest

import mcid

SOURCE = os.environ.get("MCID_SOURCE_DIR") or mcid.data_root()


def source(*parts):
    return os.path.join(SOURCE, *parts)


def cli(*args):
    """`mcid ARGS` → (exit status, stdout, stderr)."""
    exe = os.environ.get("MCID_EXECUTABLE", "mcid")
    p = subprocess.run([exe, *map(str, args)], capture_output=True, text=True, timeout=600)
    return p.returncode, p.stdout, p.stderr


def cli_error(*args):
    """The message `mcid` prints after "mcid <command>: error: " (first line), and the status."""
    rc, _, err = cli(*args)
    line = err.strip().splitlines()[0]
    prefix = f"mcid {args[0]}: error: "
    assert line.startswith(prefix), err
    return rc, line[len(prefix):]


@pytest.fixture(scope="session")
def talos_urdf():
    return source("data", "robots", "talos", "talos_wbc.urdf")


@pytest.fixture(scope="session")
def talos(talos_urdf):
    return mcid.Model(talos_urdf)


@pytest.fixture(scope="session")
def cli_json():
    def run(*args):
        rc, out, err = cli(*args)
        assert rc == 0, err
        return json.loads(out)
    return run
