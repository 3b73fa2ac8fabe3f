#!/usr/bin/env bash
# The closed-loop set (label `slow`): stands, pushes, walks. A walk that falls fails CI.
set -euo pipefail
ctest --test-dir "$MCID_BUILD_DIR" -L slow --output-on-failure -j"$MCID_JOBS" --timeout 1800
