#!/usr/bin/env bash
# Every tracked C++ file is clang-format 14 clean.
set -euo pipefail
bash scripts/format.sh --check
