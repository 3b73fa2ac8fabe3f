#!/usr/bin/env bash
# Release build of everything (libraries, CLI, tests, benchmarks), warnings as errors.
set -euo pipefail
MCID_WERROR=ON bash scripts/build.sh
