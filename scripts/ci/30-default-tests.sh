#!/usr/bin/env bash
# The default test set: everything not labelled `slow` (unit, cli, install).
set -euo pipefail
ctest --test-dir "$MCID_BUILD_DIR" -LE slow --output-on-failure -j"$MCID_JOBS" --timeout 1500
